"""The analysis scripts draw figures from real results files and refuse
files that are not aquasim results."""
import os
import subprocess
import unittest

import h5py

from aquasim_test_support import PYTHON, SOURCE_DIR, aquasim, experiment, temp_dir

PLOT = os.path.join(SOURCE_DIR, "analysis", "plot_joint_response.py")


class PlotJointResponse(unittest.TestCase):
    def test_draws_the_four_trace_view(self):
        directory = temp_dir(self)
        results = os.path.join(directory, "fig6_5b.h5")
        self.assertEqual(aquasim("run", experiment("thesis", "fig6_5b.yaml"), "-o",
                                 results).returncode, 0)
        for extra in ([], ["--thesis-scales"]):
            figure = os.path.join(directory, f"fig{len(extra)}.png")
            result = subprocess.run([PYTHON, PLOT, results, "-o", figure, *extra],
                                    capture_output=True, text=True, timeout=300)
            self.assertEqual(result.returncode, 0, result.stderr)
            with open(figure, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            self.assertGreater(os.path.getsize(figure), 20000)

    def test_refuses_a_foreign_file(self):
        directory = temp_dir(self)
        foreign = os.path.join(directory, "foreign.h5")
        with h5py.File(foreign, "w") as f:
            f["x"] = [1.0]
        result = subprocess.run([PYTHON, PLOT, foreign, "-o", os.path.join(directory, "x.png")],
                                capture_output=True, text=True, timeout=300)
        self.assertEqual(result.returncode, 1)
        self.assertIn("not an aquasim results file", result.stderr)
        self.assertFalse(os.path.exists(os.path.join(directory, "x.png")))


if __name__ == "__main__":
    unittest.main()
