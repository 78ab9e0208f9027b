"""End-to-end tests of `aquasim run`, `info` and `validate`: the thesis
experiments' results files read back with h5py (layout and values), exit
codes, and bad input that must write nothing and clobber nothing."""
import math
import os
import subprocess
import sys
import unittest

import h5py
import numpy as np
import yaml

from aquasim_test_support import SOURCE_DIR, aquasim, experiment, temp_dir

RPM = math.pi / 30


class ThesisExperiments(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        import tempfile
        cls._dir = tempfile.TemporaryDirectory(prefix="aquasim-test-")
        cls.out = cls._dir.name
        cls.fig65b = os.path.join(cls.out, "fig6_5b.h5")
        cls.fig61 = os.path.join(cls.out, "fig6_1.h5")
        for source, target in ((experiment("thesis", "fig6_5b.yaml"), cls.fig65b),
                               (experiment("thesis", "fig6_1_no_load.yaml"), cls.fig61)):
            result = aquasim("run", source, "-o", target)
            assert result.returncode == 0, result.stderr

    @classmethod
    def tearDownClass(cls):
        cls._dir.cleanup()

    def test_the_mutation_checks_mutants_still_apply(self):
        # scripts/mutants.py --check: every mutant's text occurs exactly once
        # in its file, so a refactoring that moves a line says so here.
        result = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "scripts", "mutants.py"),
                                 "--check"], capture_output=True, text=True, timeout=60)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertRegex(result.stdout, r"^\d+ mutants, each applying once to its file")

    def test_layout(self):
        with h5py.File(self.fig65b, "r") as f:
            self.assertEqual(f.attrs["format"], "aquasim-results")
            self.assertEqual(int(f.attrs["layout_version"]), 1)
            for key in ("program_version", "git_revision", "command_line", "created_utc"):
                self.assertTrue(f.attrs[key], key)
            self.assertIn("fig6_5b.yaml", f.attrs["command_line"])
            # The experiment as given and resolved.
            with open(experiment("thesis", "fig6_5b.yaml")) as source:
                self.assertEqual(f["experiment/source"][()].decode(), source.read())
            resolved = yaml.safe_load(f["experiment/resolved"][()].decode())
            self.assertEqual(resolved["model"]["driver"]["error_gain"], 150)
            self.assertEqual(resolved["model"]["gear"]["viscous_reflection"], "listing")
            self.assertEqual(f["experiment"].attrs["name"], "fig6_5b")
            # The run table.
            runs = f["runs"][:]
            self.assertEqual(len(runs), 1)
            for field in ("index", "id", "status", "message", "samples", "end_time",
                          "steps", "rhs_evaluations"):
                self.assertIn(field, runs.dtype.names)
            self.assertEqual(runs["status"][0], b"ok")
            self.assertEqual(len(runs["id"][0]), 16)
            self.assertEqual(int(runs["steps"][0]), 60000)
            self.assertEqual(int(runs["samples"][0]), 6001)
            self.assertEqual(f["timing/wall_time"].shape, (1,))
            # Time and signals, each with its unit.
            t = f["time"][:]
            self.assertEqual(f["time"].attrs["unit"], "s")
            np.testing.assert_allclose(t, np.arange(6001) * 0.01, rtol=0, atol=1e-12)
            units = {name: f["signals"][name].attrs["unit"] for name in f["signals"]}
            self.assertEqual(units["motor_speed"], "rad/s")
            self.assertEqual(units["joint_position"], "rad")
            self.assertEqual(units["source_voltage"], "V")
            self.assertEqual(units["armature_current"], "A")
            self.assertEqual(units["developed_torque"], "N*m")
            self.assertEqual(len(units), 11)
            for name in f["signals"]:
                self.assertEqual(f["signals"][name].shape, (1, 6001))
                self.assertTrue(f["signals"][name].attrs["description"])

    def test_fig6_5b_completes_the_move_list(self):
        with h5py.File(self.fig65b, "r") as f:
            events = f["events"][:]
            kinds = [k.decode() for k in events["kind"]]
            self.assertEqual(kinds.count("move_complete"), 6)
            self.assertEqual(kinds[-1], "command_complete")
            self.assertEqual(list(events["index"][:6]), [0, 1, 2, 3, 4, 5])
            self.assertTrue(np.all(np.diff(events["time"]) >= 0))
            ordered = f["signals/ordered_position"][0]
            joint = f["signals/joint_position"][0]
            self.assertAlmostEqual(ordered[-1], 3.25 * 2 * math.pi, places=9)
            self.assertLess(abs(ordered[-1] - joint[-1]), 0.05)
            source = f["signals/source_voltage"][0]
            self.assertLessEqual(np.max(np.abs(source)), 75.0)
            self.assertTrue(np.all(np.isfinite(joint)))

    def test_fig6_1_reaches_the_closed_form_no_load_speed(self):
        # K_t (V_a - K_b w)/R = Fc + Fv w with the 75 V brush drop: the Euler
        # fixed point is the exact steady state; after 5 s (13 time
        # constants) the transient is 2e-6 of it.
        kt, kb, r, fc, fv = 0.005, 0.255, 1.0, 0.0075, 0.00004
        va = 75 - 2 * (1 - 0.5 ** 25)
        steady = (kt * va / r - fc) / (kt * kb / r + fv)
        with h5py.File(self.fig61, "r") as f:
            w = f["signals/motor_speed"][0]
            self.assertAlmostEqual(w[-1] / steady, 1.0, delta=1e-5)
            np.testing.assert_allclose(f["signals/joint_speed"][0], w / 200, rtol=1e-15)
            self.assertAlmostEqual(w[-1] / RPM, 2596, delta=1)
            self.assertEqual(f["runs"]["status"][0], b"ok")

    def test_info_prints_the_summary(self):
        result = aquasim("info", self.fig65b)
        self.assertEqual(result.returncode, 0, result.stderr)
        for fragment in ("fig6_5b", "1 ok", "motor_speed", "[rad/s]", "move_complete",
                         "layout version 1"):
            self.assertIn(fragment, result.stdout)
        with_experiment = aquasim("info", "--experiment", self.fig65b)
        self.assertIn("error_gain: 150", with_experiment.stdout)

    def test_info_selects_runs_and_metrics_and_prints_exact_numbers(self):
        # A 4-run sweep: --runs lists only those asked for (table, metrics,
        # items, events), --metrics-only only the metrics; numbers to 6
        # digits, or with --exact the file's exactly (shortest round-trip).
        directory = temp_dir(self)
        out = os.path.join(directory, "fig6_3.h5")
        self.assertEqual(aquasim("run", experiment("thesis", "fig6_3.yaml"), "-o", out,
                                 "-q").returncode, 0)
        chosen = aquasim("info", "--runs", "1-2", out)
        self.assertEqual(chosen.returncode, 0, chosen.stderr)
        self.assertIn("    run 1:", chosen.stdout)
        self.assertIn("    run 2:", chosen.stdout)
        self.assertNotIn("    run 0:", chosen.stdout)
        self.assertNotIn("    run 3:", chosen.stdout)
        self.assertIn("... 2 more runs", chosen.stdout)
        self.assertNotIn("run 0  t =", chosen.stdout)
        self.assertIn("... 2 more runs\n", chosen.stdout.split("  metrics")[0])  # the run table
        with h5py.File(out) as f:
            value = float(f["metrics"]["sequence_time"][1])
            first_id = f["runs"]["id"][0].decode()
        self.assertIn(f"sequence_time={value:g} ", chosen.stdout)
        exact = aquasim("info", "--runs", "1-2", "--exact", out)
        self.assertIn(f"sequence_time={value!r} ", exact.stdout)
        self.assertNotIn(first_id, chosen.stdout)
        metrics = aquasim("info", "--metrics-only", out)
        self.assertEqual(metrics.returncode, 0, metrics.stderr)
        self.assertIn("move_metrics", metrics.stdout)
        for absent in ("signals", "events", "written by", first_id):
            self.assertNotIn(absent, metrics.stdout)
        # Without --runs, the first 20 runs are listed, and the rest counted.
        study = os.path.join(directory, "gain_sweep.h5")
        self.assertEqual(aquasim("run", os.path.join(SOURCE_DIR, "tests", "data", "scale",
                                                     "gain_sweep.yaml"), "-o", study,
                                 "-q").returncode, 0)
        summary = aquasim("info", study).stdout
        table = summary.split("  metrics")[0]
        self.assertRegex(table, r"\n\s+19\s+[0-9a-f]{16}\s+ok")
        self.assertNotRegex(table, r"\n\s+20\s+[0-9a-f]{16}\s+ok")
        self.assertIn("... 4 more runs (--runs A,B-C lists others)", table)
        bad = aquasim("info", "--runs", "3-1", out)
        self.assertEqual(bad.returncode, 2)
        self.assertIn("runs backwards", bad.stderr)

    def test_selected_signals_only(self):
        directory = temp_dir(self)
        path = os.path.join(directory, "two_signals.yaml")
        with open(path, "w") as f:
            f.write("model: {type: joint_actuator}\n"
                    "command: {type: move_list, moves_rev: [0.25]}\n"
                    "stop: {time: 5, at_completion: true}\n"
                    "output: {signals: [joint_position, source_voltage], sample_period: 0.001}\n")
        out = os.path.join(directory, "out.h5")
        result = aquasim("run", path, "-o", out)
        self.assertEqual(result.returncode, 0, result.stderr)
        with h5py.File(out, "r") as f:
            self.assertEqual(sorted(f["signals"]), ["joint_position", "source_voltage"])
            n = int(f["runs"]["samples"][0])
            end = float(f["runs"]["end_time"][0])
            self.assertLess(end, 5.0)  # stopped at completion
            self.assertEqual(n, round(end / 0.001) + 1)
            row = f["signals/joint_position"][0]
            self.assertTrue(np.all(np.isfinite(row[:n])))
            self.assertTrue(np.all(np.isnan(row[n:])))  # padding after the end

    def test_incomplete_run_exits_1_and_is_recorded(self):
        directory = temp_dir(self)
        out = os.path.join(directory, "cut.h5")
        path = os.path.join(directory, "cut.yaml")
        with open(path, "w") as f:
            f.write("model: {type: joint_actuator}\n"
                    "command: {type: move_list}\n"
                    "stop: {time: 5}\n")
        result = aquasim("run", path, "-o", out)
        self.assertEqual(result.returncode, 1)
        self.assertIn("incomplete", result.stderr)
        with h5py.File(out, "r") as f:
            self.assertEqual(f["runs"]["status"][0], b"incomplete")
            self.assertIn(b"move 2 of 6", f["runs"]["message"][0])


GOOD = ("model:\n"
        "  type: joint_actuator\n"
        "  driver:\n"
        "    error_gain: 150\n"
        "command:\n"
        "  type: move_list\n"
        "  moves_rev: [0.25]\n"
        "stop:\n"
        "  time: 4\n")

# (name, file text, "line:column", key path, message fragment)
BAD_FILES = [
    ("unknown_key", GOOD.replace("error_gain", "eror_gain"), "4:5",
     "model.driver.eror_gain", "did you mean 'error_gain'?"),
    ("wrong_type", GOOD.replace("150", "lots"), "4:17", "model.driver.error_gain",
     "expected a number"),
    ("out_of_range", GOOD.replace("time: 4", "time: -4"), "9:9", "stop.time",
     "out of range"),
    ("missing_required", GOOD.replace("stop:\n  time: 4\n", ""), "1:1", "stop",
     "missing required key 'stop'"),
    ("yaml_syntax", GOOD.replace("[0.25]", "[0.25"), "8:5", "", "YAML syntax error"),
    ("unknown_model", GOOD.replace("joint_actuator", "hexapod_x"), "2:9", "model.type",
     "unknown value 'hexapod_x'"),
    ("duplicate_key", GOOD + "stop:\n  time: 3\n", "10:1", "stop", "duplicate key"),
]


class BadInput(unittest.TestCase):
    def check(self, text, where, key, fragment, command="run"):
        directory = temp_dir(self)
        path = os.path.join(directory, "bad.yaml")
        with open(path, "w") as f:
            f.write(text)
        out = os.path.join(directory, "out.h5")
        args = ["run", path, "-o", out] if command == "run" else ["validate", path]
        result = aquasim(*args)
        self.assertEqual(result.returncode, 2, result.stderr)
        expected = f"{path}:{where}: " + (f"{key}: " if key else "")
        self.assertIn(expected, result.stderr)
        self.assertIn(fragment, result.stderr)
        self.assertEqual(os.listdir(directory), ["bad.yaml"])  # nothing written

    def test_each_error_class_fails_run_and_validate(self):
        for name, text, where, key, fragment in BAD_FILES:
            for command in ("run", "validate"):
                with self.subTest(name=name, command=command):
                    self.check(text, where, key, fragment, command)

    def test_existing_output_is_left_untouched(self):
        directory = temp_dir(self)
        out = os.path.join(directory, "results.h5")
        good = os.path.join(directory, "good.yaml")
        with open(good, "w") as f:
            f.write(GOOD)
        self.assertEqual(aquasim("run", good, "-o", out).returncode, 0)
        before = open(out, "rb").read()
        stamp = os.stat(out).st_mtime_ns
        bad = os.path.join(directory, "bad.yaml")
        with open(bad, "w") as f:
            f.write(BAD_FILES[0][1])
        self.assertEqual(aquasim("run", bad, "-o", out).returncode, 2)
        self.assertEqual(open(out, "rb").read(), before)
        self.assertEqual(os.stat(out).st_mtime_ns, stamp)
        self.assertEqual(sorted(os.listdir(directory)), ["bad.yaml", "good.yaml", "results.h5"])

    def test_validate_accepts_every_shipped_experiment(self):
        import glob
        files = sorted(glob.glob(os.path.join(experiment(), "**", "*.yaml"), recursive=True))
        self.assertGreaterEqual(len(files), 2)
        result = aquasim("validate", *files)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stdout.count(": ok"), len(files))


class CommandLine(unittest.TestCase):
    def test_joint_actuator_needs_a_command(self):
        directory = temp_dir(self)
        path = os.path.join(directory, "bad.yaml")
        with open(path, "w") as f:
            f.write("model: {type: joint_actuator}\nstop: {time: 1}\n")
        result = aquasim("run", path, "-o", os.path.join(directory, "x.h5"))
        self.assertEqual(result.returncode, 2)
        self.assertIn("missing required key 'command'", result.stderr)

    def test_bad_usage_exits_2(self):
        good = experiment("thesis", "fig6_5b.yaml")
        for args in ([], ["frobnicate"], ["run", good], ["run", good, "-o"],
                     ["run", good, "-o", "x.h5", "--bogus"], ["validate"]):
            with self.subTest(args=args):
                directory = temp_dir(self)
                result = aquasim(*args, cwd=directory)
                self.assertEqual(result.returncode, 2, result.stderr)
                self.assertTrue(result.stderr.strip())
                self.assertEqual(os.listdir(directory), [])

    def test_unreadable_experiment_exits_3(self):
        # A file that cannot be read is exit code 3 (README), for the
        # experiment itself and for a base it extends; validate goes on.
        directory = temp_dir(self)
        child = os.path.join(directory, "child.yaml")
        with open(child, "w") as f:
            f.write("extends: gone.yaml\n")
        for args in (["run", "/nonexistent/experiment.yaml", "-o", "x.h5"],
                     ["run", child, "-o", "x.h5"], ["plan", child],
                     ["validate", child, experiment("thesis", "fig6_5b.yaml")]):
            with self.subTest(args=args):
                result = aquasim(*args, cwd=directory)
                self.assertEqual(result.returncode, 3, result.stderr)
                self.assertIn("cannot read", result.stderr)
                self.assertEqual(sorted(os.listdir(directory)), ["child.yaml"])
        result = aquasim("validate", child, experiment("thesis", "fig6_5b.yaml"))
        self.assertIn("fig6_5b.yaml: ok", result.stdout)
        self.assertIn(f"{child}:1:10: extends: cannot read", result.stderr)

    def test_unwritable_output_exits_3(self):
        directory = temp_dir(self)
        result = aquasim("run", experiment("thesis", "fig6_5b.yaml"), "-o",
                         os.path.join(directory, "missing", "out.h5"))
        self.assertEqual(result.returncode, 3)
        self.assertIn("does not exist", result.stderr)
        self.assertEqual(os.listdir(directory), [])

    def test_info_refuses_files_it_did_not_write(self):
        directory = temp_dir(self)
        text_file = os.path.join(directory, "notes.txt")
        with open(text_file, "w") as f:
            f.write("not hdf5\n")
        foreign = os.path.join(directory, "foreign.h5")
        with h5py.File(foreign, "w") as f:
            f["x"] = [1, 2, 3]
        future = os.path.join(directory, "future.h5")
        with h5py.File(future, "w") as f:
            f.attrs["format"] = "aquasim-results"
            f.attrs["layout_version"] = 99
        # A real results file cut in half, as a killed copy would leave it.
        whole = os.path.join(directory, "whole.h5")
        good = os.path.join(directory, "good.yaml")
        with open(good, "w") as f:
            f.write("model: {type: joint_actuator}\ncommand: {type: move_list, moves_rev: [0.25]}\n"
                    "stop: {time: 4}\n")
        self.assertEqual(aquasim("run", good, "-o", whole, "-q").returncode, 0)
        truncated = os.path.join(directory, "truncated.h5")
        with open(whole, "rb") as f:
            data = f.read()
        with open(truncated, "wb") as f:
            f.write(data[: len(data) // 2])
        for path, fragment in ((truncated, "cannot be opened as HDF5 (truncated or corrupted)"),
                               (text_file, "not an HDF5 file"),
                               (foreign, "not an aquasim results file"),
                               (future, "layout version 99"),
                               (os.path.join(directory, "absent.h5"), "no such results file")):
            with self.subTest(path=path):
                result = aquasim("info", path)
                self.assertEqual(result.returncode, 3)
                self.assertIn(fragment, result.stderr)

    def test_every_subcommand_has_teaching_help(self):
        for sub in ("run", "validate", "schema", "info", "merge", "plan"):
            with self.subTest(sub=sub):
                result = aquasim(sub, "--help")
                self.assertEqual(result.returncode, 0)
                self.assertIn(f"aquasim {sub}", result.stdout)
        top = aquasim("--help")
        self.assertEqual(top.returncode, 0)
        self.assertIn("Exit codes", top.stdout)

    def test_the_top_level_help_is_short_and_help_cmd_gives_a_commands_help(self):
        top = aquasim("--help")
        self.assertLessEqual(len(top.stdout.splitlines()), 30, top.stdout)
        self.assertEqual(aquasim("help").stdout, top.stdout)
        listed = top.stdout.split("Subcommands:")[1].splitlines()
        for sub in ("run", "validate", "schema", "info", "merge", "plan"):
            with self.subTest(sub=sub):
                line = [entry for entry in listed if entry.split()[:1] == [sub]]
                self.assertEqual(len(line), 1, listed)  # a line each
                self.assertNotIn("Exit codes", line[0])
                shown = aquasim("help", sub)
                self.assertEqual(shown.returncode, 0)
                self.assertEqual(shown.stdout, aquasim(sub, "--help").stdout)

    def test_a_mistyped_command_gets_a_did_you_mean(self):
        for args, message in (
                (["runn", "x.yaml"], "unknown command 'runn'; did you mean 'run'?"),
                (["mrege", "a.h5"], "unknown command 'mrege'; did you mean 'merge'?"),
                (["help", "inof"], "unknown command 'inof'; did you mean 'info'?"),
                (["help", "run", "info"], "help takes one command")):
            with self.subTest(args=args):
                result = aquasim(*args)
                self.assertEqual(result.returncode, 2)
                self.assertIn(message, result.stderr)
                self.assertEqual(result.stdout, "")


if __name__ == "__main__":
    unittest.main()


class Hexapod(unittest.TestCase):
    def test_drop_test_results(self):
        directory = temp_dir(self)
        out = os.path.join(directory, "lisp.h5")
        result = aquasim("run", experiment("thesis", "droptest_lisp.yaml"), "-o", out)
        self.assertEqual(result.returncode, 0, result.stderr)
        with h5py.File(out, "r") as f:
            self.assertEqual(f["signals/height"].attrs["unit"], "m")
            self.assertEqual(f["signals/roll"].attrs["unit"], "rad")
            self.assertEqual(f["signals/leg3_force_z"].attrs["unit"], "N")
            self.assertEqual(f["signals/leg6_torque2"].attrs["unit"], "N*m")
            self.assertEqual(len(f["signals"]), 13 + 6 * 13)
            kinds = {k.decode() for k in f["events"]["kind"]}
            self.assertIn("touchdown", kinds)
            legs = f["leg_metrics"][:]
            self.assertEqual(len(legs), 6)
            metrics = f["metrics"][0]
            # Dropped from 0.5498 m: touchdown of the lowest foot, rolled 9°,
            # comes before the level free-fall time √(2h/g) = 0.335 s.
            self.assertLess(metrics["first_touchdown_time"], math.sqrt(2 * 0.5498 / 9.8) + 0.01)
            self.assertGreater(metrics["sag"], 0)
        info = aquasim("info", out)
        self.assertIn("leg_metrics", info.stdout)
        self.assertIn("touchdown", info.stdout)

    def test_hexapod_takes_no_command(self):
        directory = temp_dir(self)
        path = os.path.join(directory, "bad.yaml")
        with open(path, "w") as f:
            f.write("model: {type: hexapod}\ncommand: {type: open_loop, source_voltage: 1}\n"
                    "stop: {time: 1}\n")
        result = aquasim("validate", path)
        self.assertEqual(result.returncode, 2)
        self.assertIn(f"{path}:2:", result.stderr)
        self.assertIn("takes no command", result.stderr)
