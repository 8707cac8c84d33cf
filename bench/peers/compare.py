#!/usr/bin/python3
"""Compares a scipy_peer RESULT.json with the toolkit's iterations.csv of the same scenario and
draws: per scheme and iteration, the relative difference |peer - toolkit| / |toolkit| of J,
max|q~_j|, max|dq~_j| (on [t_h, T]) and max|tau_j|, then the worst per metric and scheme.

    python3 bench/peers/compare.py RESULT.json ITERATIONS.csv [--iterations k,k,...] [--quiet]

Prints nothing but the comparison; exit 0 (it judges nothing: the caller reads the numbers).
"""

import csv
import json
import sys


def metrics(n=2):
    m = [("J", lambda r: r["J"], "J")]
    for key in ("max_abs_q_err", "max_abs_dq_err", "max_abs_tau"):
        for j in range(n):
            m.append((f"{key}_{j + 1}", lambda r, key=key, j=j: r[key][j], f"{key}_{j + 1}"))
    return m


def load_toolkit(path):
    out = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            out.setdefault(row["scheme"], {})[int(row["k"])] = row
    return out


def main(argv):
    quiet = "--quiet" in argv
    argv = [a for a in argv if a != "--quiet"]
    only = None
    if "--iterations" in argv:
        i = argv.index("--iterations")
        only = {int(x) for x in argv[i + 1].split(",")}
        del argv[i:i + 2]
    result_path, csv_path = argv[:2]
    with open(result_path) as f:
        peer = json.load(f)
    tk = load_toolkit(csv_path)
    ms = metrics()
    for scheme, res in peer["schemes"].items():
        worst = {name: (0.0, None) for name, _, _ in ms}
        if not quiet:
            print(f"{scheme} ({peer['method']}, rtol {peer['rtol']:g}): relative difference peer vs toolkit")
            print("  k  " + "  ".join(f"{name:>16s}" for name, _, _ in ms))
        for rec in res["iterations"]:
            k = rec["k"]
            if (only is not None and k not in only) or k not in tk.get(scheme, {}):
                continue
            row = tk[scheme][k]
            rels = []
            for name, get, col in ms:
                a, b = get(rec), float(row[col])
                rel = abs(a - b) / abs(b) if b != 0 else abs(a - b)
                rels.append(rel)
                if rel >= worst[name][0]:
                    worst[name] = (rel, k)
            if not quiet:
                print(f"  {k:<3d}" + "  ".join(f"{r:16.2e}" for r in rels))
        print(f"{scheme}: worst relative difference per metric [iteration]:")
        for name, _, _ in ms:
            w, k = worst[name]
            print(f"  {name:18s} {w:.2e} [k = {k}]")
        peer_time = res["wall_seconds"]
        tk_time = sum(float(tk[scheme][r["k"]]["wall_seconds"]) for r in res["iterations"]
                      if r["k"] in tk.get(scheme, {}))
        print(f"  wall time: peer {peer_time:.2f} s, toolkit {tk_time:.3f} s (sum of its iterations)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
