"""End-to-end tests of sweeps: bit-identical results whatever -j is, failed
runs isolated and reported (exit 1) while the sweep completes, plan, --set,
--allow-large, --depfile and the progress output."""
import os
import unittest

import h5py
import numpy as np

from aquasim_test_support import aquasim, datasets, experiment, temp_dir

UNSTABLE = """\
model: {type: joint_actuator}
command: {type: move_list, moves_rev: [0.25, -0.25], move_timeout: 5}
stop: {time: 12}
output: {sample_period: 0.01}
sweep:
  cases:
    - {model.driver.current_gain: 0.5}
    - {model.driver.current_gain: 6}
    - {model.driver.current_gain: 0.5, model.driver.velocity_gain: 3}
    - {model.motor.inertia: 1.0e-9, model.load.inertia: 0, model.load.viscous_friction: 0,
       model.load.coulomb_friction: 0}
"""


class Sweeps(unittest.TestCase):
    def write(self, directory, name, text):
        path = os.path.join(directory, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def test_results_are_bit_identical_whatever_the_thread_count(self):
        directory = temp_dir(self)
        source = experiment("thesis", "fig6_3.yaml")
        outputs = []
        for jobs in ("1", "2", "3"):
            out = os.path.join(directory, f"j{jobs}.h5")
            result = aquasim("run", source, "-o", out, "-j", jobs, "--quiet")
            self.assertEqual(result.returncode, 0, result.stderr)
            outputs.append(datasets(out))
        self.assertGreater(len(outputs[0]), 20)
        for other in outputs[1:]:
            self.assertEqual(sorted(other), sorted(outputs[0]))
            for name in outputs[0]:
                self.assertEqual(other[name], outputs[0][name], name)

    def test_failed_runs_are_isolated_and_reported(self):
        directory = temp_dir(self)
        path = self.write(directory, "unstable.yaml", UNSTABLE)
        out = os.path.join(directory, "out.h5")
        result = aquasim("run", path, "-o", out, "-j", "2")
        self.assertEqual(result.returncode, 1, result.stderr)
        self.assertIn("2 ok, 2 failed", result.stderr)
        with h5py.File(out, "r") as f:
            runs = f["runs"][:]
            self.assertEqual([s.decode() for s in runs["status"]], ["ok", "failed", "ok", "failed"])
            self.assertIn(b"not complete 5 s after it started", runs["message"][1])
            # The near-massless rotor diverges in its first Euler step: caught
            # there by the energy bound, with the last good time.
            self.assertIn(b"diverged: energy", runs["message"][3])
            self.assertIn(b"last good state at t = 0 s", runs["message"][3])
            self.assertAlmostEqual(float(runs["end_time"][3]), 0.001)
            # Failed runs keep their samples up to the failure; metrics of
            # what did not happen are NaN.
            self.assertGreater(int(runs["samples"][3]), 0)
            self.assertLess(float(runs["end_time"][3]), 1.0)
            self.assertTrue(np.isnan(f["metrics"]["sequence_time"][1]))
            self.assertFalse(np.isnan(f["metrics"]["sequence_time"][0]))
            self.assertEqual(list(f["parameters"]["model.driver.current_gain"]), [0.5, 6, 0.5, 0.5])

    def test_plan_lists_the_runs_with_their_ids(self):
        directory = temp_dir(self)
        source = experiment("thesis", "fig6_3.yaml")
        plan = aquasim("plan", source)
        self.assertEqual(plan.returncode, 0, plan.stderr)
        lines = plan.stdout.strip().splitlines()
        self.assertEqual(lines[-1], "fig6_3: 4 runs")
        self.assertIn("model.driver.velocity_gain", lines[0])
        planned = [line.split()[1] for line in lines[1:-1]]
        out = os.path.join(directory, "out.h5")
        self.assertEqual(aquasim("run", source, "-o", out, "-q").returncode, 0)
        with h5py.File(out, "r") as f:
            self.assertEqual([i.decode() for i in f["runs"]["id"]], planned)
        self.assertEqual(aquasim("plan", "--count", source).stdout.strip(), "fig6_3: 4 runs")

    def test_set_overrides_every_run_and_is_checked(self):
        directory = temp_dir(self)
        source = experiment("thesis", "fig6_3.yaml")
        out = os.path.join(directory, "out.h5")
        result = aquasim("run", source, "-o", out, "-q", "--set", "model.driver.error_gain=120",
                         "--set", "stop.time=10", "--set", "stop.at_completion=true")
        self.assertIn(result.returncode, (0, 1), result.stderr)
        with h5py.File(out, "r") as f:
            self.assertIn(b"error_gain: 120", f["experiment/resolved"][()])
            self.assertIn(b"error_gain: 120", f["experiment/merged"][()])
        bad = aquasim("run", source, "-o", out + "2", "--set", "model.driver.error_gain=lots")
        self.assertEqual(bad.returncode, 2)
        self.assertIn("--set model.driver.error_gain=lots", bad.stderr)
        self.assertIn("expected a number", bad.stderr)
        self.assertFalse(os.path.exists(out + "2"))

    def test_large_sweeps_need_allow_large(self):
        directory = temp_dir(self)
        path = self.write(directory, "large.yaml", """\
model: {type: joint_actuator}
command: {type: move_list}
stop: {time: 1}
sweep:
  grid:
    model.driver.error_gain: {linspace: [100, 200, 1001]}
    model.driver.velocity_gain: {linspace: [1, 10, 1000]}
""")
        for command in (["plan", "--count", path], ["run", path, "-o", os.path.join(directory, "x.h5")]):
            result = aquasim(*command)
            self.assertEqual(result.returncode, 2)
            self.assertIn("1001000 runs", result.stderr)
            self.assertIn("--allow-large", result.stderr)
        self.assertEqual(sorted(os.listdir(directory)), ["large.yaml"])

    def test_depfile_names_every_file_read(self):
        directory = temp_dir(self)
        out = os.path.join(directory, "fig.h5")
        dep = os.path.join(directory, "fig.d")
        source = experiment("thesis", "fig6_3.yaml")
        result = aquasim("run", source, "-o", out, "--depfile", dep, "-q")
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(dep) as f:
            text = f.read()
        first = text.splitlines()[0]
        self.assertTrue(first.startswith(out + ":"))
        self.assertIn(source, first)
        self.assertIn(os.path.join(os.path.dirname(source), "base", "joint_bench.yaml"), first)
        self.assertIn("\n" + source + ":\n", text)  # phony rule per file
        self.assertEqual(sorted(os.listdir(directory)), ["fig.d", "fig.h5"])  # no temp files left

    def test_progress_lines_and_quiet(self):
        directory = temp_dir(self)
        source = experiment("thesis", "fig6_3.yaml")
        loud = aquasim("run", source, "-o", os.path.join(directory, "a.h5"))
        self.assertIn("4/4 runs (100%)", loud.stderr)
        self.assertIn("runs/s", loud.stderr)
        self.assertNotIn("\r", loud.stderr)  # not a terminal: plain lines
        quiet = aquasim("run", source, "-o", os.path.join(directory, "b.h5"), "-q")
        self.assertEqual(quiet.stderr, "")


if __name__ == "__main__":
    unittest.main()
