#!/usr/bin/python3
"""Unit check of scipy_peer's closed-loop right-hand side against the toolkit's 400 reference
cases, tests/data/closed_loop_rhs_vectors.csv (columns: tests/data/README.md).

    python3 bench/peers/check_rhs.py [CSV] [-v]

Each row is rebuilt with the peer's own functions (Iteration.evaluate) on the paper scenario
(examples/paper_2link/scenario.yaml) with the row's alpha, draws, t, state and affine stored
signals, and every output column is compared. Exit 0 when every value of every row is within
tolerance, 1 otherwise.

The data's reading: `rectify` rows use the regressor as printed in (53) (v = q_r', v' = q_r''),
so the check sets rectify_regressor: as-printed for them; the peer's default (and the toolkit's)
is `sliding`, which only changes v, v' of the initial-rectifying scheme.
"""

import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import scipy_peer as peer  # noqa: E402  (re-executes under /usr/bin/python3 if numpy is missing)

import numpy as np  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(HERE))
DEFAULT_CSV = os.path.join(ROOT, "tests", "data", "closed_loop_rhs_vectors.csv")
SCENARIO = os.path.join(ROOT, "examples", "paper_2link", "scenario.yaml")
N_GRID = 4000  # learned-signal grid on [0, T]; the stored signals are affine, so any N works
# (PCHIP reproduces affine samples exactly: every slope is the common difference quotient)

# Tolerance on the mixed error |peer - data| / (1 + |data|), per column group. Why:
# - SMOOTH = 1e-12: references, tracked trajectory, z, dz, s, s_phi, d*, dhat, M, d, v, v' are
#   chains of a few to a few dozen floating-point operations on O(1..100) values (the quintic
#   of (51) has 1/t_h^5 ~ 13 coefficients; the interpolated stored signals an O(eps) error).
#   Their rounding is a few hundred eps ~ 1e-14 at most; 1e-12 leaves two orders of margin and
#   is still nine orders below any modelling difference (a wrong sign, a swapped cos q1/cos q2
#   or chi chi' term changes these values at 1e-3 or more).
# - THETA = 1e-11: (18) multiplies s_phi, which carries s's absolute rounding (~alpha * eps
#   ~ 1e-14 for alpha <= 20, a difference of nearly equal O(1) numbers), by gamma1 |W| with
#   |W| up to ~1e2: ~1e-12 absolute.
# - SAT = 1e-12 / phi = 2e-9: sat_1(s/phi) divides that absolute rounding of s by phi = 5e-4
#   inside the boundary layer.
# - TAU_ACC = 1e-9: tau contains dhat sat_1(s/phi) (dhat <= dbar = 5 times SAT's error, ~1e-8
#   worst-case absolute but typically far less) and W theta; ddq = M^{-1}(...) amplifies by
#   ||M^{-1}|| <= tr M / det M ~ 16 (det M >= m1 m2 r1^2 r2^2 = 0.16), relative to O(10) values.
# These are the tolerances tests/unit/test_closed_loop_data.cpp uses for the C++ on the same
# data, so the peer and the toolkit are held to the same standard.
SMOOTH, THETA, SAT, TAU_ACC = 1e-12, 1e-11, 1e-12 / 5e-4, 1e-9


def columns():
    """(file column, how to read it from the peer's signals, tolerance)."""
    c = []

    def vec(base, key, tol, count=2):
        for j in range(count):
            c.append((f"{base}{j + 1}", lambda p, key=key, j=j: p[key][j], tol))

    vec("ddq", "ddq", TAU_ACC)
    vec("qd", "qd", SMOOTH)
    vec("dqd", "dqd", SMOOTH)
    vec("qr", "qr", SMOOTH)
    vec("dqr", "dqr", SMOOTH)
    vec("z", "z", SMOOTH)
    vec("dz", "dz", SMOOTH)
    vec("s", "s", SMOOTH)
    vec("sphi", "s_phi", SMOOTH)
    vec("sat", "sat_s", SAT)
    vec("theta", "theta", THETA, 3)
    vec("thetahat", "thetahat", THETA, 3)
    vec("dstar", "dstar", SMOOTH)
    vec("dhat", "dhat", SMOOTH)
    vec("tau", "tau", TAU_ACC)
    c.append(("m11", lambda p: p["M"][0], SMOOTH))
    c.append(("m12", lambda p: p["M"][1], SMOOTH))
    c.append(("m22", lambda p: p["M"][2], SMOOTH))
    vec("dist", "dist", SMOOTH)
    vec("v", "v", SMOOTH)
    vec("dv", "dv", SMOOTH)
    return c


def read_rows(path):
    with open(path, newline="") as f:  # the file has CRLF line ends
        lines = [ln.rstrip("\r\n") for ln in f if ln.strip()]
    header = lines[0].split(",")
    rows = []
    for ln in lines[1:]:
        cells = ln.split(",")
        if len(cells) != len(header):
            raise ValueError(f"{path}: a row has {len(cells)} cells, the header {len(header)}")
        row = {"scheme": cells[0]}
        row.update({h: float(v) for h, v in zip(header[1:], cells[1:])})
        rows.append(row)
    return rows


def evaluate_row(base, row):
    scn = dict(base)
    scn["gains"] = dict(base["gains"], alpha=row["alpha"], rectify_as_printed=True)
    scheme = {"error": peer.ERROR_TRACKING, "rectify": peer.INITIAL_RECTIFYING}[row["scheme"]]
    parity = int(row["parity"])
    r = np.array([row[f"r{i}"] for i in range(1, 7)])
    T = scn["T"]
    ti = peer.learned_nodes(T, N_GRID, scn["layer_levels"])  # t = 0, the t = 0+ layer, the grid
    theta = np.stack([row[f"pth{i}_0"] + row[f"pth{i}_1"] * ti for i in (1, 2, 3)], axis=-1)
    d = np.stack([row[f"pd{j}_0"] + row[f"pd{j}_1"] * ti for j in (1, 2)], axis=-1)
    learned = peer.LearnedSignals(ti, theta, d)
    it = peer.Iteration(scn, scheme, parity, r, learned)  # k = parity picks (46)-(47)
    q = np.array([row["q1"], row["q2"]])
    dq = np.array([row["dq1"], row["dq2"]])
    return it.evaluate(row["t"], q, dq)


def main(argv):
    verbose = "-v" in argv
    args = [a for a in argv if a != "-v"]
    path = args[0] if args else DEFAULT_CSV
    base = peer.load_scenario(SCENARIO)
    if (base["T"], base["t_h"]) != (4.0, 0.6):
        raise SystemExit(f"{SCENARIO}: expected the data's T = 4, t_h = 0.6")
    rows = read_rows(path)
    cols = columns()
    worst = {name: (0.0, -1) for name, _, _ in cols}
    failures = 0
    for ri, row in enumerate(rows):
        p = evaluate_row(base, row)
        for name, get, tol in cols:
            ours, data = float(get(p)), row[name]
            mixed = abs(ours - data) / (1.0 + abs(data))
            if not mixed <= tol:  # NaN fails too
                failures += 1
                if failures <= 20:
                    print(f"row {ri} ({row['scheme']}, parity {int(row['parity'])}, t {row['t']}) "
                          f"{name}: peer {ours!r}, data {data!r}, mixed {mixed:.3e} > {tol:.0e}")
            if not mixed <= worst[name][0]:
                worst[name] = (mixed, ri)
    if verbose or failures:
        for name, _, tol in cols:
            print(f"  {name:10s} worst mixed error {worst[name][0]:.3e} [row {worst[name][1]}]"
                  f"  tolerance {tol:.0e}")
    overall = max(w for w, _ in worst.values())
    n_err = sum(r["scheme"] == "error" for r in rows)
    print(f"check_rhs: {len(rows)} cases ({n_err} error-tracking, {len(rows) - n_err} "
          f"initial-rectifying), {len(cols)} columns each: "
          f"{'all within tolerance' if not failures else f'{failures} values out of tolerance'}; "
          f"largest mixed error {overall:.2e}")
    return 0 if failures == 0 and len(rows) > 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
