#!/usr/bin/python3
"""The toolkit against the tools a user would otherwise pick, side by side in one run, on the
paper scenario (both schemes, 21 iterations, the same draws):

  toolkit      ilc simulate (CVODES BDF, the scenario's rtol/atol, 1e-7/1e-9 for the paper)
  RK4          the toolkit's own closed loop on a fixed-step RK4 plant (solver.method: rk4) at the
               largest step of 1, 1/2, 1/3, 1/4, ... ms whose final-iteration error against the
               reference is no worse than the toolkit's
  SciPy        bench/peers/scipy_peer.py, solve_ivp LSODA and BDF at the toolkit's rtol/atol

and, since "equal accuracy" is a point on two curves, the work-precision ladders of both plants:
the toolkit at rtol 1e-5 ... 1e-9 (atol in the scenario's ratio to rtol) and RK4 at 1, 1/2, 1/3,
1/4, ... 1/32 ms (steps that divide the 1 ms grid), each point's error and median wall time, and
for each point of one ladder the cheapest point of the other that is at least as accurate
(measured points, no interpolation).

Accuracy is measured against a reference: the toolkit at rtol 1e-12, atol 1e-14 (rtol 1e-10 was
itself off by 1e-7 on the paper run's final metrics); the run at rtol 1e-11 against it is printed
as an estimate of the reference's own error. Agreement is the relative difference of the
final-iteration metrics (J_20, max|q~_j| on [t_h, T]) from the toolkit's; the ladder also gives
the worst relative error of those metrics over every iteration. Wall times are the integration
loops' own (summary.json / the peer's JSON), not process start-up; peak memory is each process's
maximum resident set; right-hand-side evaluations include those of the finite-difference
Jacobians on both sides. The toolkit and RK4 runs are interleaved (one run of every setting, then
the next round), so machine noise falls on all alike.

    sh bench/peers/setup.sh && python3 bench/peers/bench_peers.py [--build build] [--runs 5]
        [--scipy-runs 2] [--scenario FILE] [--gains mu=..,phi=..] [--out results/peers]

--scenario runs the comparison on another scenario whose solver section has the paper scenario's
rtol/atol lines (e.g. an `ilc tune` output's tuned.yaml); --gains replaces controller gains of
the scenario (e.g. those a tuning found); --scipy-runs 0 leaves SciPy out.

Writes OUT/table.md and OUT/bench.json (atomically) and prints the tables.
"""

import argparse
import csv
import json
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCENARIO = os.path.join(ROOT, "examples", "paper_2link", "scenario.yaml")
SCHEMES = ("error-tracking", "initial-rectifying")
RTOL_LADDER = (1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 3e-8, 1e-8, 3e-9, 1e-9)
RK4_STEPS_MS = (1.0, 0.5, 1 / 3, 0.25, 0.125, 0.0625, 0.03125)  # each divides the 1 ms grid


def run(cmd):
    """Runs cmd; returns its peak RSS in MiB. Raises on a non-zero exit."""
    with tempfile.TemporaryFile() as errf:  # a file, not a pipe: a chatty child cannot block
        p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=errf)
        _, status, usage = os.wait4(p.pid, 0)
        errf.seek(0)
        err = errf.read().decode(errors="replace")
    if os.waitstatus_to_exitcode(status) != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{err[-2000:]}")
    return usage.ru_maxrss / 1024.0


def section_body(text, section):
    """(start, end) of the lines of a top-level YAML section: those after 'section:' that are
    indented, comments or blank."""
    m = re.search(rf"(?m)^{re.escape(section)}:.*\n((?:[ #].*\n|\n)*)", text)
    if not m:
        raise ValueError(f"the scenario has no '{section}:' section")
    return m.start(1), m.end(1)


def set_key(text, section, key, value, insert=False):
    """The scenario with the section's line '  key: ...' given value (its comment kept). A key
    the section lacks is an error, or with insert=True a new first line of the section; a key
    given twice is an error."""
    a, b = section_body(text, section)
    body = text[a:b]
    body, n = re.subn(rf"(?m)^(  {re.escape(key)}: )[^#\n]*?(\s*#.*)?$",
                      lambda m: m.group(1) + repr(value) + (m.group(2) or ""), body)
    if n == 0 and insert:
        body, n = f"  {key}: {value!r}\n" + body, 1
    if n != 1:
        raise ValueError(f"the {section} section has {'no' if n == 0 else str(n)} lines '  {key}: ...'")
    return text[:a] + body + text[b:]


def get_key(text, section, key):
    """The value of the section's line '  key: value' (comment stripped) as a float."""
    a, b = section_body(text, section)
    m = re.findall(rf"(?m)^  {re.escape(key)}: ([^#\n]*)", text[a:b])
    if len(m) != 1:
        raise ValueError(f"the {section} section has {len(m) or 'no'} lines '  {key}: ...'")
    try:
        return float(m[0])
    except ValueError:
        raise ValueError(f"{section}.{key} is not a number: {m[0].strip()!r}") from None


def with_tolerances(text, rtol, atol):
    """The scenario with its solver's rtol and atol replaced."""
    return set_key(set_key(text, "solver", "rtol", rtol), "solver", "atol", atol)


def with_rk4(text, step):
    """The scenario on the fixed-step RK4 plant, step in seconds."""
    return set_key(set_key(text, "solver", "method", "rk4", insert=True), "solver", "rk4_step", step, insert=True)


def with_gains(text, gains):
    """The scenario with controller lines '  key: value' replaced; gains: {key: value}."""
    for key, value in gains.items():
        text = set_key(text, "controller", key, value)
    return text


def parse_gains(spec):
    """'mu=38.9,phi=2.41e-6' -> {'mu': 38.9, 'phi': 2.41e-6}; a clear error otherwise."""
    gains = {}
    for item in filter(None, (x.strip() for x in spec.split(","))):
        key, sep, value = item.partition("=")
        try:
            v = float(value)
        except ValueError:
            v = None
        if not sep or not key or v is None or v != v or v in (float("inf"), float("-inf")):
            raise ValueError(f"--gains: '{item}' is not NAME=NUMBER")
        gains[key] = v
    return gains


def toolkit(ilc, yaml_path, out):
    # One thread: the schemes one after the other, as the peers run them (the sum of the two
    # schemes' wall times is the figure compared).
    mem = run([ilc, "simulate", yaml_path, "--no-plots", "--threads", "1", "--out", out])
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    res = {"wall": sum(s["schemes"][k]["wall_seconds"] for k in SCHEMES), "mem": mem, "final": {}, "rhs": 0,
           "iterations": {k: s["schemes"][k]["iterations"] for k in SCHEMES}}
    for k in SCHEMES:
        res["final"][k] = s["schemes"][k]["iterations"][-1]
    with open(os.path.join(out, "iterations.csv"), newline="") as f:  # with the Jacobian's evaluations
        res["rhs"] = sum(int(r["rhs_evals"]) + int(r["rhs_evals_jac"]) for r in csv.DictReader(f))
    return res


def peer(yaml_path, draws, method, out):
    mem = run([sys.executable, os.path.join(HERE, "scipy_peer.py"), yaml_path, draws, "--scheme", "both",
               "--method", method, "--out", out])
    with open(out) as f:
        s = json.load(f)
    schemes = s["schemes"] if "schemes" in s else s
    res = {"wall": 0.0, "mem": mem, "final": {}, "rhs": 0}
    for k in SCHEMES:
        its = schemes[k]["iterations"] if isinstance(schemes[k], dict) else schemes[k]
        res["wall"] += sum(i["wall_seconds"] for i in its)
        res["rhs"] += sum(i["rhs_points"] for i in its)  # every state evaluated, the Jacobian's too
        res["final"][k] = its[-1]
    return res


def metrics(final):
    """The final-iteration metrics compared: J and max|q~_j| per scheme."""
    m = {}
    for k in SCHEMES:
        m[f"{k} J"] = final[k]["J"]
        for j, v in enumerate(final[k]["max_abs_q_err"]):
            m[f"{k} max|q~_{j + 1}|"] = v
    return m


def metrics_all(iterations):
    """The same metrics at every iteration k."""
    m = {}
    for k in SCHEMES:
        for it in iterations[k]:
            m[f"{k} J k={it['k']}"] = it["J"]
            for j, v in enumerate(it["max_abs_q_err"]):
                m[f"{k} max|q~_{j + 1}| k={it['k']}"] = v
    return m


def rel(a, b):
    return {key: abs(a[key] - b[key]) / abs(b[key]) for key in b}


def cheapest_as_accurate(err, points):
    """Of points [(name, error, wall)], the one of least wall whose error is at most err, or None."""
    ok = [p for p in points if p[1] <= err]
    return min(ok, key=lambda p: p[2]) if ok else None


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            return next((l.split(":", 1)[1].strip() for l in f if l.startswith("model name")), "unknown")
    except OSError:
        return "unknown"


def equal_accuracy(ladder):
    """For every point of each ladder ({name: {"kind": "toolkit"|"rk4", "error", "median"}}), the
    cheapest point of the other at least as accurate: rows (point, counterpart or None, toolkit
    time / RK4 time or None), RK4's points first."""
    pts = {kind: [(n, p["error"], p["median"]) for n, p in ladder.items() if p["kind"] == kind]
           for kind in ("toolkit", "rk4")}
    rows = []
    for kind, other in (("rk4", "toolkit"), ("toolkit", "rk4")):
        for point in pts[kind]:
            c = cheapest_as_accurate(point[1], pts[other])
            tk, rk = (c, point) if kind == "rk4" else (point, c)
            rows.append((point, c, tk[2] / rk[2] if c else None))
    return rows


def write_atomically(path, content):
    with open(path + ".tmp", "w") as f:
        f.write(content)
    os.replace(path + ".tmp", path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--scipy-runs", type=int, default=2)
    ap.add_argument("--scenario", default=SCENARIO)
    ap.add_argument("--gains", default="", help="controller gains to replace, e.g. mu=38.9,phi=2.41e-6")
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "peers"))
    a = ap.parse_args()
    if a.runs < 1 or a.scipy_runs < 0:
        sys.exit("bench_peers: --runs must be >= 1 and --scipy-runs >= 0")
    ilc = os.path.join(a.build, "app", "ilc")
    if not os.access(ilc, os.X_OK):
        sys.exit(f"bench_peers: {ilc} not found: build first (bash scripts/bootstrap.sh test)")
    with open(a.scenario) as f:
        text = f.read()
    try:
        gains = parse_gains(a.gains)
        if gains:
            text = with_gains(text, gains)
        rtol, atol = get_key(text, "solver", "rtol"), get_key(text, "solver", "atol")
        # The reference is the scenario at rtol 1e-12, atol 1e-14, whatever its own tolerances;
        # rtol 1e-11 estimates its error.
        ref_text = with_tolerances(text, 1.0e-12, 1.0e-14)
        check_text = with_tolerances(text, 1.0e-11, 1.0e-13)
    except ValueError as e:
        sys.exit(f"bench_peers: {a.scenario}: {e}")
    tmp = tempfile.mkdtemp(prefix="ilc_peers_")
    try:
        bench(a, ilc, text, ref_text, check_text, rtol, atol, gains, tmp)
    except (RuntimeError, ValueError) as e:  # a run that failed: its command and stderr's end; no table
        sys.exit(f"bench_peers: {e}")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def bench(a, ilc, text, ref_text, check_text, rtol, atol, gains, tmp):
    def write(name, content):
        path = os.path.join(tmp, name + ".yaml")
        with open(path, "w") as f:
            f.write(content)
        return path

    default_path = write("default", text)
    print("bench_peers: reference runs (rtol 1e-12 and 1e-11) ...", file=sys.stderr)
    ref_run = toolkit(ilc, write("reference", ref_text), os.path.join(tmp, "ref"))
    ref, ref_all = metrics(ref_run["final"]), metrics_all(ref_run["iterations"])

    def worst_errors(run):  # against the reference: (final iteration, every iteration)
        return (max(rel(metrics(run["final"]), ref).values()),
                max(rel(metrics_all(run["iterations"]), ref_all).values()))

    ref_err = worst_errors(toolkit(ilc, write("reference_check", check_text), os.path.join(tmp, "run")))

    # The settings of both ladders; the scenario's own rtol is the toolkit's row of the main table.
    settings = {}  # name -> (kind, parameter, yaml path)
    for r in sorted(set(RTOL_LADDER) | {rtol}, reverse=True):
        t = text if r == rtol else with_tolerances(text, r, r * atol / rtol)  # the scenario's own, exactly
        settings[f"toolkit rtol {r:g}"] = ("toolkit", r, write(f"tk_{len(settings)}", t))
    for ms in RK4_STEPS_MS:
        settings[f"RK4 {ms:.4g} ms"] = ("rk4", ms, write(f"rk4_{len(settings)}", with_rk4(text, ms / 1000)))
    if len(settings) != len(set(RTOL_LADDER) | {rtol}) + len(RK4_STEPS_MS):
        raise ValueError(f"the scenario's rtol {rtol!r} prints as a ladder point's name")
    main_tk = f"toolkit rtol {rtol:g}"
    results = {name: [] for name in settings}
    failed = {}
    for rnd in range(a.runs):
        print(f"bench_peers: toolkit and RK4 ladders, round {rnd + 1} of {a.runs} ...", file=sys.stderr)
        for name, (_, _, path) in settings.items():
            if name in failed:
                continue
            try:
                results[name].append(toolkit(ilc, path, os.path.join(tmp, "run")))
            except RuntimeError as e:
                if rnd > 0 or name == main_tk:
                    raise  # the same input failing only later, or the toolkit's own setting: no table
                failed[name] = str(e).strip().splitlines()[-1][:160]
                print(f"bench_peers: {name} failed: {failed[name]}", file=sys.stderr)

    ladder = {}
    for name, rs in results.items():
        if name in failed:
            continue
        walls = [r["wall"] for r in rs]
        err, err_all = worst_errors(rs[0])
        ladder[name] = {"kind": settings[name][0], "parameter": settings[name][1], "walls": walls,
                        "median": statistics.median(walls), "rhs": rs[0]["rhs"],
                        "peak_mib": max(r["mem"] for r in rs), "error": err, "error_all": err_all}
    tk = results[main_tk]
    tk_err = ladder[main_tk]["error"]
    notes = [f"reference: the toolkit at rtol 1e-12; rtol 1e-11 differs from it by {ref_err[0]:.2e} (final "
             f"iteration), {ref_err[1]:.2e} (worst over all iterations)",
             f"toolkit at the scenario's rtol {rtol:g}: worst final-metric error {tk_err:.2e} against the reference"]

    # Main table: RK4 at the largest step at least as accurate as the toolkit, then SciPy.
    rows = {f"toolkit (CVODES BDF, rtol {rtol:g})": tk}
    chosen = next((n for n in settings if settings[n][0] == "rk4" and n in ladder and ladder[n]["error"] <= tk_err), None)
    if chosen:
        rows[f"RK4, fixed step {settings[chosen][1]:.4g} ms (toolkit loop)"] = results[chosen]  # as in the ladder
    else:
        notes.append(f"RK4: no step down to {RK4_STEPS_MS[-1]:g} ms reached the toolkit's error {tk_err:.2e}; no RK4 row")
    draws = os.path.join(tmp, "ref", "draws.csv")  # the same draws at every tolerance
    for method in ("LSODA", "BDF") if a.scipy_runs > 0 else ():
        print(f"bench_peers: SciPy solve_ivp {method}, {a.scipy_runs} runs ...", file=sys.stderr)
        rows[f"SciPy solve_ivp {method}, rtol {rtol:g}"] = [
            peer(default_path, draws, method, os.path.join(tmp, f"{method}{r}.json")) for r in range(a.scipy_runs)]

    base = statistics.median(r["wall"] for r in tk)
    tk_m = metrics(tk[0]["final"])
    table = ["| implementation | runs | wall time median (min-max), both schemes | ratio to toolkit | RHS evaluations | peak memory | agreement with the toolkit, worst of J_20, max\\|q~_j\\| | error against the reference |",
             "|---|---|---|---|---|---|---|---|"]
    machine = f"{platform.platform()}, {cpu_model()}, {os.cpu_count()} CPUs"
    out = {"machine": machine, "cpus": os.cpu_count(), "scenario": a.scenario, "gains": gains,
           "runs": a.runs, "reference_error_estimate": ref_err, "rows": {}, "ladder": ladder, "failed": failed, "equal_accuracy": []}
    for name, rs in rows.items():
        walls = [r["wall"] for r in rs]
        med = statistics.median(walls)
        m = metrics(rs[0]["final"])
        agree = rel(m, tk_m)
        err = rel(m, ref)
        wk = max(agree, key=agree.get)
        agreement = "" if rs is tk else f"{agree[wk]:.2e} ({wk})".replace("|", "\\|")  # inside a table cell
        table.append(f"| {name} | {len(rs)} | {med:.3f} s ({min(walls):.3f}-{max(walls):.3f}) | {med / base:.2f} | "
                     f"{rs[0]['rhs']:,} | {max(r['mem'] for r in rs):.1f} MiB | {agreement} | {max(err.values()):.2e} |")
        out["rows"][name] = {"walls": walls, "median": med, "ratio": med / base, "rhs": rs[0]["rhs"],
                             "peak_mib": max(r["mem"] for r in rs), "agreement": agree, "error": err}

    # Work-precision ladders, and each point's cheapest counterpart at least as accurate.
    wp = ["", "Work-precision (both schemes, median of the interleaved runs):", "",
          "| setting | wall time median (min-max) | RHS evaluations | final-iteration error | worst error over all iterations |",
          "|---|---|---|---|---|"]
    for name in settings:
        if name in failed:
            msg = failed[name].replace("|", "\\|")  # inside a table cell
            wp.append(f"| {name} | failed: {msg} | | | |")
            continue
        p = ladder[name]
        wp.append(f"| {name} | {p['median']:.3f} s ({min(p['walls']):.3f}-{max(p['walls']):.3f}) | {p['rhs']:,} | "
                  f"{p['error']:.2e} | {p['error_all']:.2e} |")
    eq = ["", "At equal accuracy (final-iteration error; the cheapest measured point of the other ladder at least as accurate):", "",
          "| point | its error | its wall time | cheapest at least as accurate | its error | its wall time | toolkit time / RK4 time |",
          "|---|---|---|---|---|---|---|"]
    for (name, err, wall), c, ratio in equal_accuracy(ladder):
        if c is None:
            eq.append(f"| {name} | {err:.2e} | {wall:.3f} s | none in the measured ladder | | | |")
            continue
        eq.append(f"| {name} | {err:.2e} | {wall:.3f} s | {c[0]} | {c[1]:.2e} | {c[2]:.3f} s | {ratio:.2f} |")
        out["equal_accuracy"].append({"point": name, "counterpart": c[0], "toolkit_over_rk4": ratio})
    text_out = "\n".join([f"Machine: {machine}", ""] + table + [""] + notes + wp + eq) + "\n"
    print(text_out)
    os.makedirs(a.out, exist_ok=True)
    write_atomically(os.path.join(a.out, "table.md"), text_out)
    write_atomically(os.path.join(a.out, "bench.json"), json.dumps(out, indent=2) + "\n")


if __name__ == "__main__":
    main()
