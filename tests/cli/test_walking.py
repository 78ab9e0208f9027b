"""The walking experiments from the command line: each loads and runs,
docs/walking.md's tables are what the current code gives, the walking
figures are drawn, and a gait the legs cannot walk is refused with its file
position, key and limit, writing nothing."""
import os
import re
import subprocess
import unittest

from aquasim_test_support import PYTHON, SOURCE_DIR, aquasim, experiment, temp_dir

REPORT = os.path.join(SOURCE_DIR, "analysis", "walking_report.py")
PLOT = os.path.join(SOURCE_DIR, "analysis", "plot_walk.py")
DOC = os.path.join(SOURCE_DIR, "docs", "walking.md")


# The sanitizer builds check one experiment's table (the Release suite
# checks them all): the flat tripod walk.
QUICK = bool(os.environ.get("AQUASIM_QUICK_TESTS"))
QUICK_TABLES = ("tripod_flat",)
BLOCK = re.compile(r"<!-- generated: (\w+) -->\n.*?<!-- end generated -->\n", re.S)


class Walking(unittest.TestCase):
    def test_document_tables_match_the_current_results_and_figures_are_drawn(self):
        directory = temp_dir(self)
        with open(DOC) as f:
            document = f.read()
        names = re.findall(r"<!-- generated: (\w+) -->", document)
        shipped = sorted(n[:-5] for n in os.listdir(os.path.join(SOURCE_DIR, "experiments", "walking"))
                         if n.endswith(".yaml"))
        self.assertEqual(sorted(names), shipped)  # every walking experiment is reported
        doc = DOC
        if QUICK:
            names = list(QUICK_TABLES)
            doc = os.path.join(directory, "walking.md")
            with open(doc, "w") as f:
                f.write("".join(m.group(0) for m in BLOCK.finditer(document)
                                if m.group(1) in QUICK_TABLES))
        for name in names:
            result = aquasim("run", experiment("walking", f"{name}.yaml"), "-o",
                             os.path.join(directory, f"{name}.h5"), "-q", "-j", "2")
            # Exit 1 is a result too: the steepest slope and the highest step fail.
            self.assertIn(result.returncode, (0, 1), f"{name}: {result.stderr}")
        check = subprocess.run([PYTHON, REPORT, "--results", directory, "--check", doc],
                               capture_output=True, text=True, timeout=300)
        self.assertEqual(check.returncode, 0, check.stderr)
        self.assertIn("every table matches", check.stdout)
        drawn = "tripod_flat" if QUICK else "step"
        figure = os.path.join(directory, f"{drawn}.png")
        plot = subprocess.run([PYTHON, PLOT, os.path.join(directory, f"{drawn}.h5"), "-o", figure],
                              capture_output=True, text=True, timeout=300)
        self.assertEqual(plot.returncode, 0, plot.stderr)
        self.assertGreater(os.path.getsize(figure), 50_000)

    def test_an_unwalkable_gait_is_refused_with_its_place_and_limit(self):
        directory = temp_dir(self)
        path = os.path.join(directory, "too_fast.yaml")
        with open(path, "w") as f:
            f.write("extends: " + experiment("walking", "base", "servo_walk.yaml") + "\n"
                    "name: too_fast\n"
                    "model:\n"
                    "  joints:\n"
                    "    gait: {pattern: wave, forward_speed: 0.1, stride_length: 0.3}\n")
        out = os.path.join(directory, "out.h5")
        result = aquasim("run", path, "-o", out)
        self.assertEqual(result.returncode, 2, result.stderr)
        # The wave's transfers are a sixth of its cycle: their lift turns
        # knee 1 fastest, and the step height is blamed where it is set (the
        # base), with the speed at which this gait can be walked.
        self.assertRegex(result.stderr, r"servo_walk\.yaml:\d+:\d+: model\.joints\.gait\.step_height: "
                                        r"the gait is faster than the joints can turn: .* beyond the "
                                        r"knee1's 0\.719 rad/s .* mostly in the transfer's lift; .* "
                                        r"it can be walked up to 0\.05\d+ m/s; or set "
                                        r"joints\.gait\.motor_limits: lag")
        self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()
