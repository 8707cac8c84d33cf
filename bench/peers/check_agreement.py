#!/usr/bin/python3
"""End-to-end check that the SciPy peer and the toolkit run the same closed loop: a short
version of the paper scenario (T = 1 s, t_h = 0.3 s, 2 ms grid, 4 iterations), both schemes,
both at rtol 1e-10, atol 1e-12, the peer on the toolkit's draws.csv. Every iteration's J,
max|q~_j|, max|dq~_j| (on [t_h, T]) and max|tau_j| must agree to 1e-6 relative.

Why 1e-6: at rtol 1e-10 the two agree to 1.1e-7 at worst (measured), the solvers' own error;
a difference in the loop itself (a sign, an index, a saturation) shows at 1e-3 or more. At the
default rtol 1e-7 the solver error alone reaches 4e-5, too close to a meaningful threshold.

    python3 bench/peers/check_agreement.py ILC_BINARY      (exit 0 agree, 1 not)
"""

import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TOL = 1e-6


def main(ilc):
    with open(os.path.join(ROOT, "examples", "paper_2link", "scenario.yaml")) as f:
        text = f.read()
    for old, new in (("  T: 4 ", "  T: 1 "), ("  t_h: 0.6 ", "  t_h: 0.3 "), ("grid_step: 0.001 ", "grid_step: 0.002 "),
                     ("  rtol: 1.0e-7", "  rtol: 1.0e-10"), ("  atol: 1.0e-9", "  atol: 1.0e-12"),
                     ("  iterations: 21 ", "  iterations: 4 "), ("  store: [19, 20]", "  store: [3]")):
        if old not in text:
            sys.exit(f"check_agreement: the paper scenario has no '{old.strip()}' line to change")
        text = text.replace(old, new, 1)
    tmp = tempfile.mkdtemp(prefix="ilc_agree_")
    yaml_path = os.path.join(tmp, "short.yaml")
    with open(yaml_path, "w") as f:
        f.write(text)
    subprocess.run([ilc, "simulate", yaml_path, "--no-plots", "--out", os.path.join(tmp, "tk")], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    subprocess.run([sys.executable, os.path.join(HERE, "scipy_peer.py"), yaml_path, os.path.join(tmp, "tk", "draws.csv"),
                    "--scheme", "both", "--method", "LSODA", "--out", os.path.join(tmp, "peer.json"), "--quiet"],
                   check=True)
    with open(os.path.join(tmp, "peer.json")) as f:
        peer = json.load(f)
    with open(os.path.join(tmp, "tk", "iterations.csv"), newline="") as f:
        tk = {(r["scheme"], int(r["k"])): r for r in csv.DictReader(f)}
    worst, where, count = 0.0, "", 0
    for scheme, res in peer["schemes"].items():
        for rec in res["iterations"]:
            row = tk[(scheme, rec["k"])]
            pairs = [("J", rec["J"], row["J"])]
            for key in ("max_abs_q_err", "max_abs_dq_err", "max_abs_tau"):
                pairs += [(f"{key}_{j + 1}", v, row[f"{key}_{j + 1}"]) for j, v in enumerate(rec[key])]
            for name, a, b in pairs:
                rel = abs(a - float(b)) / abs(float(b)) if float(b) != 0 else abs(a)
                count += 1
                if not rel <= worst:  # a NaN counts as the worst
                    if not rel == rel:
                        rel = float("inf")
                    worst, where = rel, f"{scheme} k = {rec['k']} {name}"
    if count != 2 * 4 * 7:
        sys.exit(f"check_agreement: compared {count} values, expected {2 * 4 * 7}")
    print(f"check_agreement: {count} values, worst relative difference {worst:.2e} ({where}), tolerance {TOL:g}")
    shutil.rmtree(tmp, ignore_errors=True)
    return 0 if worst <= TOL else 1


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
