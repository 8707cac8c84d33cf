"""Compares ilc::identify::filtfilt_lowpass (through filtfilt_tool) with SciPy.

Usage: filtfilt_reference.py FILTFILT_TOOL

For each case, a deterministic signal (fixed seed: offset, trend, sines in and above the
passband, white noise) is filtered by the tool and by
scipy.signal.sosfiltfilt(butter(order, cutoff, fs=fs, output='sos'), x, padtype='odd',
padlen=3 * (order + 1)), the padding the C++ side uses (SciPy's default for these filters, passed
explicitly so a change of default cannot hide a difference).

Tolerance 1e-10 of the signal amplitude: both sides compute the same filter in double precision
and differ only by rounding (coefficients computed by different formulas, gain placed in each
section here and in the first by SciPy), amplified by the recursion of poles near the unit circle
to at most ~1e-12 in these cases (worst for the lowest cutoff). Real differences are far larger:
a padlen of 12 instead of 15 gives 4e-2, a cutoff 1e-4 off gives 2.5e-5.
"""
import os
import subprocess
import sys
import tempfile

import numpy as np
from scipy import signal

TOLERANCE = 1e-10

# (order, cutoff_hz, fs_hz, samples)
CASES = [
    (2, 20.0, 1000.0, 800),
    (4, 20.0, 1000.0, 1500),
    (4, 5.0, 1000.0, 3000),
    (6, 100.0, 1000.0, 500),
    (8, 20.0, 500.0, 1000),
    (8, 200.0, 1000.0, 400),
    (4, 2.0, 1000.0, 3000),
    (2, 0.45e3, 1000.0, 50),
]


def make_signal(rng, samples, fs, cutoff):
    t = np.arange(samples) / fs
    cols = []
    for _ in range(3):
        x = (rng.uniform(-1, 1) + rng.uniform(-2, 2) * t
             + np.sin(2 * np.pi * 0.3 * cutoff * t + rng.uniform(0, 2 * np.pi))
             + 0.5 * np.sin(2 * np.pi * 3.0 * min(cutoff, fs / 8) * t + rng.uniform(0, 2 * np.pi))
             + 0.2 * rng.standard_normal(samples))
        cols.append(x)
    return np.column_stack(cols)


def main():
    tool = sys.argv[1]
    rng = np.random.default_rng(20240611)
    worst = 0.0
    failed = False
    with tempfile.TemporaryDirectory(prefix="ilc_filtfilt_") as work:
        for k, (order, cutoff, fs, samples) in enumerate(CASES):
            x = make_signal(rng, samples, fs, cutoff)
            src, dst = os.path.join(work, f"in{k}.csv"), os.path.join(work, f"out{k}.csv")
            np.savetxt(src, x, delimiter=",", fmt="%.17g")  # 17 digits: exact doubles
            subprocess.run([tool, src, dst, repr(1.0 / fs), repr(cutoff), str(order)], check=True)
            y = np.loadtxt(dst, delimiter=",", ndmin=2)
            sos = signal.butter(order, cutoff, fs=fs, output="sos")
            ref = signal.sosfiltfilt(sos, x, axis=0, padtype="odd", padlen=3 * (order + 1))
            err = np.max(np.abs(y - ref)) / np.max(np.abs(x))
            worst = max(worst, err)
            ok = err <= TOLERANCE
            failed = failed or not ok
            print(f"order {order} cutoff {cutoff} Hz fs {fs} Hz samples {samples}: "
                  f"max |c++ - scipy| / max |x| = {err:.3e} {'ok' if ok else 'FAIL'}")
    print(f"worst {worst:.3e}, tolerance {TOLERANCE:g}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
