#!/usr/bin/python3
"""The toolkit against the tools a user would otherwise pick, side by side in one run, on the
paper scenario (both schemes, 21 iterations, the same draws):

  toolkit      ilc simulate (CVODES BDF, rtol 1e-7), R runs
  RK4          the toolkit's own closed loop on a fixed-step RK4 plant (solver.method: rk4) at the
               largest step of 1, 1/2, 1/4, 1/8, 1/16 ms whose final-iteration error against the
               reference is no worse than the toolkit's, R runs
  SciPy        bench/peers/scipy_peer.py, solve_ivp LSODA and BDF at the toolkit's rtol/atol,
               S runs each

Accuracy is measured against a reference: the toolkit at rtol 1e-10, atol 1e-12. Agreement is
the relative difference of the final-iteration metrics (J_20, max|q~_j| on [t_h, T]) from the
toolkit's. Wall times are the integration loops' own (summary.json / the peer's JSON), not
process start-up; peak memory is each process's maximum resident set; right-hand-side
evaluations include those of the finite-difference Jacobians on both sides.

    sh bench/peers/setup.sh && python3 bench/peers/bench_peers.py [--build build] [--runs 5]
        [--scipy-runs 2] [--scenario FILE] [--out results/peers]

--scenario runs the same comparison on another scenario whose solver section has the paper
scenario's rtol/atol lines (e.g. an `ilc tune` output's tuned.yaml); --scipy-runs 0 leaves SciPy out.

Writes OUT/table.md and OUT/bench.json (atomically) and prints the table.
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


def scenario_with(text, solver_lines):
    """The paper scenario with extra lines at the top of its solver section."""
    marker = "\nsolver:"
    i = text.index(marker)
    j = text.index("\n", i + 1)
    return text[: j + 1] + "".join(f"  {l}\n" for l in solver_lines) + text[j + 1:]


def toolkit(ilc, yaml_path, out):
    # One thread: the schemes one after the other, as the peers run them (the sum of the two
    # schemes' wall times is the figure compared).
    mem = run([ilc, "simulate", yaml_path, "--no-plots", "--threads", "1", "--out", out])
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    res = {"wall": sum(s["schemes"][k]["wall_seconds"] for k in SCHEMES), "mem": mem, "final": {}, "rhs": 0}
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


def rel(a, b):
    return {key: abs(a[key] - b[key]) / abs(b[key]) for key in b}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--scipy-runs", type=int, default=2)
    ap.add_argument("--scenario", default=SCENARIO)
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "peers"))
    a = ap.parse_args()
    ilc = os.path.join(a.build, "app", "ilc")
    if not os.access(ilc, os.X_OK):
        sys.exit(f"bench_peers: {ilc} not found: build first (bash scripts/bootstrap.sh test)")
    with open(a.scenario) as f:
        text = f.read()
    # The reference is the scenario at rtol 1e-10, atol 1e-12, whatever its own tolerances.
    ref_text, nr = re.subn(r"(?m)^  rtol: .*$", "  rtol: 1.0e-10", text)
    ref_text, na = re.subn(r"(?m)^  atol: .*$", "  atol: 1.0e-12", ref_text)
    if nr != 1 or na != 1:
        sys.exit(f"bench_peers: {a.scenario}: needs exactly one '  rtol:' and one '  atol:' line in its solver section")
    tmp = tempfile.mkdtemp(prefix="ilc_peers_")
    paths = {}
    for name, t in (("default", text), ("reference", ref_text)):
        paths[name] = os.path.join(tmp, name + ".yaml")
        with open(paths[name], "w") as f:
            f.write(t)

    print("bench_peers: reference run (rtol 1e-10) ...", file=sys.stderr)
    ref = metrics(toolkit(ilc, paths["reference"], os.path.join(tmp, "ref"))["final"])
    rows = {}
    print(f"bench_peers: toolkit, {a.runs} runs ...", file=sys.stderr)
    tk = [toolkit(ilc, paths["default"], os.path.join(tmp, f"tk{r}")) for r in range(a.runs)]
    draws = os.path.join(tmp, "tk0", "draws.csv")
    rtol = re.search(r"(?m)^  rtol: (.*)$", text).group(1).strip()
    rows[f"toolkit (CVODES BDF, rtol {float(rtol):g})"] = tk
    tk_err = max(rel(metrics(tk[0]["final"]), ref).values())

    chosen = None
    notes = [f"toolkit: worst final-metric error {tk_err:.2e} against rtol 1e-10"]
    for ms in (1.0, 0.5, 0.25, 0.125, 0.0625, 0.03125):
        y = os.path.join(tmp, f"rk4_{ms}.yaml")
        with open(y, "w") as f:
            f.write(scenario_with(text, ["method: rk4", f"rk4_step: {ms / 1000!r}"]))
        try:
            r = toolkit(ilc, y, os.path.join(tmp, f"rk4_{ms}_probe"))
        except RuntimeError as e:
            print(f"bench_peers: RK4 at {ms} ms failed: {str(e).splitlines()[-1]}", file=sys.stderr)
            notes.append(f"RK4 probe at {ms} ms: failed ({str(e).splitlines()[-1][:100]})")
            continue
        err = max(rel(metrics(r["final"]), ref).values())
        print(f"bench_peers: RK4 at {ms} ms: worst final-metric error {err:.2e} (toolkit {tk_err:.2e})", file=sys.stderr)
        notes.append(f"RK4 probe at {ms} ms: worst final-metric error {err:.2e}, {r['wall']:.3f} s")
        if err <= tk_err:
            chosen = (ms, y)
            break
    if not chosen:
        notes.append(f"RK4: no step down to 1/32 ms reached the toolkit's error {tk_err:.2e}; no RK4 row")
    if chosen:
        print(f"bench_peers: RK4 at {chosen[0]} ms, {a.runs} runs ...", file=sys.stderr)
        rows[f"RK4, fixed step {chosen[0]} ms (toolkit loop)"] = [
            toolkit(ilc, chosen[1], os.path.join(tmp, f"rk4run{r}")) for r in range(a.runs)]
    for method in ("LSODA", "BDF") if a.scipy_runs > 0 else ():
        print(f"bench_peers: SciPy solve_ivp {method}, {a.scipy_runs} runs ...", file=sys.stderr)
        rows[f"SciPy solve_ivp {method}, rtol {float(rtol):g}"] = [
            peer(paths["default"], draws, method, os.path.join(tmp, f"{method}{r}.json")) for r in range(a.scipy_runs)]

    base = statistics.median(r["wall"] for r in tk)
    tk_m = metrics(tk[0]["final"])
    table = ["| implementation | runs | wall time median (min-max), both schemes | ratio to toolkit | RHS evaluations | peak memory | agreement with the toolkit, worst of J_20, max\\|q~_j\\| | error against rtol-1e-10 reference |",
             "|---|---|---|---|---|---|---|---|"]
    out = {"machine": platform.platform(), "cpus": os.cpu_count(), "rows": {}}
    for name, rs in rows.items():
        walls = [r["wall"] for r in rs]
        med = statistics.median(walls)
        m = metrics(rs[0]["final"])
        agree = rel(m, tk_m)
        err = rel(m, ref)
        wk = max(agree, key=agree.get)
        agreement = "" if rs is tk else f"{agree[wk]:.2e} ({wk})"
        table.append(f"| {name} | {len(rs)} | {med:.3f} s ({min(walls):.3f}-{max(walls):.3f}) | {med / base:.2f} | "
                     f"{rs[0]['rhs']:,} | {max(r['mem'] for r in rs):.1f} MiB | {agreement} | {max(err.values()):.2e} |")
        out["rows"][name] = {"walls": walls, "median": med, "ratio": med / base, "rhs": rs[0]["rhs"],
                             "peak_mib": max(r["mem"] for r in rs), "agreement": agree, "error": err}
    text_out = "\n".join(table + [""] + notes) + "\n"
    print(text_out)
    os.makedirs(a.out, exist_ok=True)
    for name, content in (("table.md", text_out), ("bench.json", json.dumps(out, indent=2) + "\n")):
        p = os.path.join(a.out, name)
        with open(p + ".tmp", "w") as f:
            f.write(content)
        os.replace(p + ".tmp", p)
    shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
