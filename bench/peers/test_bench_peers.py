#!/usr/bin/python3
"""Unit tests of bench_peers.py's own logic: how it rewrites a scenario (gains, tolerances) and
how it picks the counterpart "at least as accurate". The timings themselves are a benchmark, not
a test.

    python3 bench/peers/test_bench_peers.py      (exit 0 pass, 1 fail)
"""

import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_peers as bp  # noqa: E402

with open(bp.SCENARIO) as f:
    PAPER = f.read()


def line(text, key, section):
    """The value text of '  key:' inside the top-level section, comment stripped."""
    inside = False
    for ln in text.splitlines():
        if not ln.startswith(" ") and ln.strip():
            inside = ln.startswith(section + ":")
        elif inside and ln.startswith(f"  {key}:"):
            return ln.split(":", 1)[1].split("#")[0].strip()
    return None


class Gains(unittest.TestCase):
    def test_replaces_only_the_named_controller_lines(self):
        out = bp.with_gains(PAPER, {"mu": 38.9, "phi": 2.41e-6})
        self.assertEqual(line(out, "mu", "controller"), "38.9")
        self.assertEqual(line(out, "phi", "controller"), "2.41e-06")
        self.assertEqual(line(out, "gamma1", "controller"), line(PAPER, "gamma1", "controller"))
        self.assertIn("# boundary layer of (8)", out)  # the comment is kept
        changed = [a for a, b in zip(PAPER.splitlines(), out.splitlines()) if a != b]
        self.assertEqual(len(changed), 2)
        self.assertEqual(len(PAPER.splitlines()), len(out.splitlines()))

    def test_refuses_a_key_the_controller_section_lacks_or_repeats(self):
        with self.assertRaisesRegex(ValueError, "controller section has no lines '  T: ...'"):
            bp.with_gains(PAPER, {"T": 2})  # time's key, not the controller's
        twice = PAPER.replace("  mu: 5\n", "  mu: 5\n  mu: 6\n")
        self.assertNotEqual(twice, PAPER)
        with self.assertRaisesRegex(ValueError, "has 2 lines '  mu: ...'"):
            bp.with_gains(twice, {"mu": 1})

    def test_parse(self):
        self.assertEqual(bp.parse_gains("mu=38.9, alpha=49.9"), {"mu": 38.9, "alpha": 49.9})
        self.assertEqual(bp.parse_gains(""), {})
        for bad in ("mu", "mu=", "=3", "mu=abc", "mu=nan", "mu=inf"):
            with self.assertRaises(ValueError, msg=bad):
                bp.parse_gains(bad)


class Tolerances(unittest.TestCase):
    def test_replaces_rtol_and_atol(self):
        out = bp.with_tolerances(PAPER, 1e-12, 1e-14)
        self.assertEqual(float(line(out, "rtol", "solver")), 1e-12)
        self.assertEqual(float(line(out, "atol", "solver")), 1e-14)

    def test_refuses_a_scenario_without_exactly_one_each(self):
        with self.assertRaisesRegex(ValueError, "no lines '  rtol: ...'"):
            bp.with_tolerances(PAPER.replace("  rtol:", "  # rtol:"), 1e-8, 1e-10)
        twice = PAPER.replace("  atol: 1.0e-9", "  atol: 1.0e-9\n  atol: 1.0e-9")
        self.assertNotEqual(twice, PAPER)
        with self.assertRaisesRegex(ValueError, "has 2 lines '  atol: ...'"):
            bp.with_tolerances(twice, 1e-8, 1e-10)

    def test_reads_the_solver_section_only(self):
        self.assertEqual(bp.get_key(PAPER, "solver", "rtol"), 1e-7)
        with self.assertRaisesRegex(ValueError, "no lines '  T: ...'"):
            bp.get_key(PAPER, "solver", "T")
        self.assertEqual(bp.get_key(PAPER, "time", "T"), 4.0)


class Rk4(unittest.TestCase):
    def test_inserted_when_absent_replaced_when_present(self):
        once = bp.with_rk4(PAPER, 5e-4)
        self.assertEqual(line(once, "method", "solver"), "'rk4'")
        self.assertEqual(float(line(once, "rk4_step", "solver")), 5e-4)
        twice = bp.with_rk4(bp.set_key(once, "solver", "method", "bdf"), 2.5e-4)  # no duplicate keys
        self.assertEqual(twice.count("  method:"), 1)
        self.assertEqual(twice.count("  rk4_step:"), 1)
        self.assertEqual(float(line(twice, "rk4_step", "solver")), 2.5e-4)


class Counterpart(unittest.TestCase):
    PTS = [("a", 2e-5, 0.10), ("b", 5e-6, 0.50), ("c", 1e-6, 0.30)]

    def test_least_wall_among_those_at_least_as_accurate(self):
        self.assertEqual(bp.cheapest_as_accurate(1e-5, self.PTS)[0], "c")  # b is accurate but dearer
        self.assertEqual(bp.cheapest_as_accurate(2e-5, self.PTS)[0], "a")  # equal error counts
        self.assertIsNone(bp.cheapest_as_accurate(1e-7, self.PTS))


class EqualAccuracy(unittest.TestCase):
    def test_pairs_both_ways_and_divides_toolkit_by_rk4(self):
        ladder = {"tk a": {"kind": "toolkit", "error": 1e-5, "median": 0.4},
                  "tk b": {"kind": "toolkit", "error": 1e-3, "median": 0.1},
                  "rk4 a": {"kind": "rk4", "error": 2e-5, "median": 0.2},
                  "rk4 b": {"kind": "rk4", "error": 1e-8, "median": 0.8}}
        rows = {point[0]: (c[0] if c else None, ratio) for point, c, ratio in bp.equal_accuracy(ladder)}
        self.assertEqual(rows["rk4 a"], ("tk a", 2.0))  # RK4 faster: the ratio is above 1
        self.assertEqual(rows["tk a"], ("rk4 b", 0.5))  # the toolkit faster: below 1
        self.assertEqual(rows["tk b"], ("rk4 a", 0.5))
        self.assertEqual(rows["rk4 b"], (None, None))
        self.assertEqual(list(rows)[:2], ["rk4 a", "rk4 b"])  # RK4's points first


class Metrics(unittest.TestCase):
    def test_every_iteration_and_joint(self):
        its = {s: [{"k": k, "J": 1.0 + k, "max_abs_q_err": [2.0, 3.0]} for k in range(3)] for s in bp.SCHEMES}
        m = bp.metrics_all(its)
        self.assertEqual(len(m), 2 * 3 * 3)
        self.assertEqual(m["error-tracking J k=2"], 3.0)
        self.assertEqual(m["initial-rectifying max|q~_2| k=0"], 3.0)
        self.assertEqual(bp.metrics({s: its[s][-1] for s in bp.SCHEMES})["error-tracking max|q~_1|"], 2.0)


if __name__ == "__main__":
    unittest.main()
