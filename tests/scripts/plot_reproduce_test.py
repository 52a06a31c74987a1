"""scripts/plot_reproduce.py's Fig. 8 input: the statistics at the n it draws are those of every row at
those n, whether it draws every n or log-spaced n (docs/reproduce.md, "Fig. 8 at large n")."""

import csv
import os
import random
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
try:
    import numpy as np
    import plot_reproduce
except ImportError as e:  # the figures need numpy and matplotlib; without them there is nothing to test
    raise unittest.SkipTest(f"no numpy or matplotlib: {e}")


def write_dn(path, runs, max_n, short_run_max_n=None):
    """A dn.csv of `runs` runs per algorithm with D random; run 0 of communicative stops early."""
    rng = random.Random(7)
    exact = {}
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["algorithm", "run", "n", "d", "width", "height"])
        for alg in ("inert", "communicative"):
            for run in range(runs):
                top = short_run_max_n if (alg == "communicative" and run == 0 and short_run_max_n) else max_n
                for n in range(1, top + 1):
                    d = rng.randrange(0, 3 * n + 1)
                    w.writerow([alg, run, n, d, 1, 1])
                    exact.setdefault(alg, {}).setdefault(n, []).append(float(d))
    return exact


class DnCurve(unittest.TestCase):
    def check(self, curves, exact):
        for alg, by_n in exact.items():
            ns, mean, q1, med, q3 = curves[alg]
            for i, n in enumerate(ns):
                v = by_n[int(n)]
                self.assertAlmostEqual(mean[i], np.mean(v), places=9)
                for got, q in ((q1, 25), (med, 50), (q3, 75)):
                    self.assertAlmostEqual(got[i], np.percentile(v, q), places=9)

    def test_every_n_below_the_threshold_is_every_row(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "dn.csv")
            exact = write_dn(path, 4, 300, short_run_max_n=120)
            curves = plot_reproduce.dn_curve(path, every_n_up_to=300)
            self.assertEqual(list(curves["inert"][0]), list(range(1, 301)))
            self.check(curves, exact)

    def test_log_spaced_n_keep_the_exact_statistics_at_the_n_drawn(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "dn.csv")
            exact = write_dn(path, 3, 3000, short_run_max_n=1000)
            curves = plot_reproduce.dn_curve(path, every_n_up_to=100, per_decade=20)
            ns = curves["inert"][0]
            # every n at the start, about 20 a decade after, and the last n
            self.assertEqual(list(ns[:10]), list(range(1, 11)))
            self.assertEqual(int(ns[-1]), 3000)
            self.assertLess(len(ns), 90)
            self.check(curves, exact)


if __name__ == "__main__":
    unittest.main()
