"""Searches from the command line: the thesis questions answered (the answer
was run and is on the accepted side), identical datasets whatever -j, the
same answer from k-section, a search killed at random moments resumes to
identical datasets, bad searches end with a clear message."""
import os
import random
import signal
import subprocess
import time
import unittest

import h5py

from aquasim_test_support import AQUASIM, aquasim, datasets, experiment, temp_dir

ERROR_GAIN = experiment("searches", "error_gain_no_overshoot.yaml")
PERIOD = experiment("searches", "droptest_update_period.yaml")
PERIOD_VS_K = experiment("searches", "update_period_vs_stiffness.yaml")
GAINS = experiment("searches", "fig6_5b_gains.yaml")


def answers(path):
    with h5py.File(path, "r") as f:
        return f["search/answers"][()], f["search/evaluations"][()]


class Bisect(unittest.TestCase):
    def setUp(self):
        self.directory = temp_dir(self)

    def run_search(self, path, *args, name="out.h5"):
        out = os.path.join(self.directory, name)
        result = aquasim("run", path, "-o", out, *args)
        return result, out

    def test_the_error_gain_boundary_was_run_and_is_on_the_accepted_side(self):
        result, out = self.run_search(ERROR_GAIN, "-j", "2")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("model.driver.error_gain = ", result.stderr)
        found, rows = answers(out)
        answer = found[0]
        self.assertEqual(answer["found"], 1)
        self.assertLessEqual(answer["bracket_high"] - answer["bracket_low"], 0.5)
        with h5py.File(out, "r") as f:
            run = int(answer["run"])
            self.assertEqual(f["runs"]["status"][run], b"ok")
            self.assertEqual(f["parameters"]["model.driver.error_gain"][run],
                             answer["model.driver.error_gain"])
            moves = f["move_metrics"][()]
            # No move of the answer overshoots; one of the rejected end does.
            self.assertTrue(all(m["overshoot_percent"] <= 0 for m in moves if m["run"] == run))
            high = [r["run"] for r in rows
                    if r["model.driver.error_gain"] == answer["bracket_high"]]
            self.assertEqual(len(high), 1)
            self.assertTrue(any(m["overshoot_percent"] > 0 for m in moves if m["run"] == high[0]))
        # 2^10 cells of 300/1024 <= 0.5: both ends, then at most 10 rounds.
        self.assertLessEqual(answer["evaluations"], 12)
        info = aquasim("info", out)
        self.assertEqual(info.returncode, 0, info.stderr)
        self.assertIn("search       bisect: overshoot_percent of every move <= 0", info.stdout)
        self.assertIn("converged", info.stdout)

    def test_k_section_gives_the_same_answer_in_fewer_rounds(self):
        _, one = self.run_search(ERROR_GAIN, name="one.h5")
        result, three = self.run_search(ERROR_GAIN, "--set", "search.bisect.points_per_round=3",
                                        name="three.h5")
        self.assertEqual(result.returncode, 0, result.stderr)
        a, _ = answers(one)
        b, _ = answers(three)
        self.assertEqual(a[0]["model.driver.error_gain"], b[0]["model.driver.error_gain"])
        self.assertEqual(a[0]["bracket_high"], b[0]["bracket_high"])
        self.assertLess(b[0]["rounds"], a[0]["rounds"])

    def test_threads_do_not_change_the_datasets(self):
        _, one = self.run_search(PERIOD_VS_K, "-j", "1", name="j1.h5")
        result, three = self.run_search(PERIOD_VS_K, "-j", "3", name="j3.h5")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(datasets(one), datasets(three))
        found, _ = answers(one)
        self.assertEqual(len(found), 14)
        self.assertTrue(all(found["found"] == 1))

    def test_the_period_search_records_each_runs_own_times(self):
        result, out = self.run_search(PERIOD)
        self.assertEqual(result.returncode, 0, result.stderr)
        found, _ = answers(out)
        period = found[0]["model.update_period"]
        self.assertGreater(period, 0.025)
        self.assertLess(period, 0.05)
        with h5py.File(out, "r") as f:
            run = int(found[0]["run"])
            times = f["signals/time"][run]
            samples = int(f["runs"]["samples"][run])
            # Samples on the run's own ticks: every round(0.05 / period) ticks.
            step = max(1, round(0.05 / period)) * period
            self.assertAlmostEqual(times[1] - times[0], step, delta=1e-12)
            self.assertAlmostEqual(times[samples - 1], (samples - 1) * step, delta=1e-9)
            self.assertLess(f["metrics"]["energy_rise"][run], 1.0)

    def test_plan_says_what_the_search_does_and_its_worst_case(self):
        result = aquasim("plan", PERIOD_VS_K)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("bisect model.update_period in [0.01, 0.05]", result.stdout)
        self.assertIn("14 searches (one per run of the sweep above), at most 140 runs",
                      result.stdout)


class Minimize(unittest.TestCase):
    def test_the_gains_beat_the_thesis_gains_with_no_overshoot(self):
        directory = temp_dir(self)
        out = os.path.join(directory, "gains.h5")
        result = aquasim("run", GAINS, "-o", out, "--set", "search.minimize.budget=40")
        self.assertEqual(result.returncode, 0, result.stderr)
        found, rows = answers(out)
        answer = found[0]
        self.assertEqual(answer["found"], 1)
        # Evaluation 0 is the thesis's 150/5/0.5; the answer is no slower.
        self.assertEqual(rows[0]["model.driver.error_gain"], 150.0)
        self.assertLessEqual(answer["value"], rows[0]["value"])
        self.assertLessEqual(len(rows), 4 * 40)
        with h5py.File(out, "r") as f:
            run = int(answer["run"])
            self.assertEqual(f["metrics"]["sequence_time"][run], answer["value"])
            moves = f["move_metrics"][()]
            self.assertTrue(all(m["overshoot_percent"] <= 0 for m in moves if m["run"] == run))


class BadSearches(unittest.TestCase):
    def setUp(self):
        self.directory = temp_dir(self)
        self.out = os.path.join(self.directory, "out.h5")

    def test_a_criterion_that_holds_at_neither_end_exits_1_with_the_runs_kept(self):
        result = aquasim("run", ERROR_GAIN, "-o", self.out, "--set",
                         "search.bisect.bracket=[200, 400]")
        self.assertEqual(result.returncode, 1)
        self.assertIn("holds at neither end of the bracket [200, 400]", result.stderr)
        with h5py.File(self.out, "r") as f:
            self.assertEqual(len(f["runs"]), 2)

    def test_a_constraint_no_point_meets_exits_1(self):
        result = aquasim("run", GAINS, "-o", self.out, "--set", "search.minimize.starts=1",
                         "--set", "search.minimize.budget=5", "--set",
                         "search.minimize.constraints=[{metric: overshoot_percent, at_most: -1}]")
        self.assertEqual(result.returncode, 1, result.stderr)
        self.assertIn("no evaluated point met every constraint", result.stderr)

    def test_an_unknown_metric_is_bad_input_naming_the_place(self):
        result = aquasim("run", ERROR_GAIN, "-o", self.out, "--set",
                         "search.bisect.accept.metric=overshot_percent")
        self.assertEqual(result.returncode, 2)
        self.assertIn("unknown metric 'overshot_percent'; did you mean 'overshoot_percent'?",
                      result.stderr)
        self.assertFalse(os.path.exists(self.out))

    def test_a_bracket_end_that_is_no_valid_run_is_bad_input(self):
        result = aquasim("run", PERIOD, "-o", self.out, "--set",
                         "output.time_grid.rounding=exact", "--set",
                         "search.bisect.bracket=[0.013, 0.05]")
        self.assertEqual(result.returncode, 2)
        self.assertIn("the search's corner model.update_period = 0.013 is not a valid run",
                      result.stderr)
        self.assertIn("not a whole number of control periods", result.stderr)
        self.assertFalse(os.path.exists(self.out))

    def test_an_interior_point_that_is_no_valid_run_stops_the_search_naming_it(self):
        result = aquasim("run", PERIOD, "-o", self.out, "--set",
                         "output.time_grid.rounding=exact")
        self.assertEqual(result.returncode, 2)
        self.assertIn("stop time 20 s is not a whole number of control periods (0.03 s)",
                      result.stderr)
        self.assertFalse(os.path.exists(self.out))

    def test_a_search_is_not_sharded(self):
        result = aquasim("run", ERROR_GAIN, "-o", self.out, "--shard", "1/2")
        self.assertEqual(result.returncode, 2)
        self.assertIn("runs as one job", result.stderr)


def wait_for_a_batch(test, process, out):
    """Waits until the run `process` has committed a checkpoint batch into
    OUTPUT.partial/ (it must not end first)."""
    partial = out + ".partial"
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline:
        test.assertIsNone(process.poll(), "the search ended before it checkpointed a batch")
        if os.path.isdir(partial) and any(n.startswith("runs-") for n in os.listdir(partial)):
            return
        time.sleep(0.002)
    test.fail(f"no checkpoint batch in {partial} within 300 s")


class Resume(unittest.TestCase):
    def test_a_search_killed_at_random_moments_resumes_to_identical_datasets(self):
        directory = temp_dir(self)
        reference = os.path.join(directory, "reference.h5")
        started = time.monotonic()
        result = aquasim("run", PERIOD_VS_K, "-o", reference, "-j", "2")
        duration = time.monotonic() - started
        self.assertEqual(result.returncode, 0, result.stderr)
        expected = datasets(reference)
        moments = random.Random(18)
        kept = 0
        for trial in range(6):
            out = os.path.join(directory, f"kill{trial}.h5")
            process = subprocess.Popen([AQUASIM, "run", PERIOD_VS_K, "-o", out, "-j", "2"],
                                       stderr=subprocess.DEVNULL)
            if trial == 0:
                # Once its first batch is checkpointed (an event, not a
                # delay): one resume from checkpoints however fast the
                # machine. The other kills land anywhere.
                wait_for_a_batch(self, process, out)
            else:
                time.sleep(moments.uniform(0.1, 0.9) * duration)
            process.send_signal(signal.SIGKILL)
            process.wait()
            if os.path.exists(out):
                continue  # it finished first
            resumed = aquasim("run", PERIOD_VS_K, "-o", out, "-j", "2", "--resume")
            self.assertEqual(resumed.returncode, 0, resumed.stderr)
            if "kept from the checkpoints" in resumed.stderr:
                kept += 1
            self.assertEqual(datasets(out), expected, f"trial {trial}")
        self.assertGreater(kept, 0, "no kill left checkpoints to resume from")


if __name__ == "__main__":
    unittest.main()
