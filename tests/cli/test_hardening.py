"""End-to-end tests of the edges where data could be lost or a command could
crash or hang: outputs that name an input, a device, a FIFO, a directory or
nothing; outputs through symbolic links; an OUTPUT.partial/ aquasim did not
make; long output names; Make dependency files with ':' '%' and spaces;
unbounded and non-regular inputs; --set extends; corruption that only the
content checksums see (strings, /time, a table cut short) in info --verify
and merge; a full disk; runs beyond the tick budget, progress inside a long
run and a signal that stops a run in flight. Every refused command is
checked to leave the directory as it was."""
import os
import signal
import stat
import struct
import subprocess
import sys
import time
import unittest

import h5py

from aquasim_test_support import AQUASIM, aquasim, datasets, experiment, temp_dir

QUICK = bool(os.environ.get("AQUASIM_QUICK_TESTS"))

SMALL = ("model: {type: joint_actuator}\n"
         "command: {type: move_list, moves_rev: [0.25]}\n"
         "stop: {time: 4}\n")
SWEEP = (SMALL +
         "sweep:\n  grid:\n    model.driver.error_gain: [100, 150, 200, 250]\n")


def write(path, text):
    with open(path, "w") as f:
        f.write(text)
    return path


def snapshot(directory):
    """Every entry below `directory` with its kind and, for files, bytes."""
    entries = {}
    for root, dirs, files in os.walk(directory):
        for name in dirs + files:
            path = os.path.join(root, name)
            mode = os.lstat(path).st_mode
            content = None
            if stat.S_ISREG(mode):
                with open(path, "rb") as f:
                    content = f.read()
            elif stat.S_ISLNK(mode):
                content = os.readlink(path)
            entries[os.path.relpath(path, directory)] = (stat.S_IFMT(mode), content)
    return entries


def flip_bytes(path, old, new):
    """Replaces the first `old` in the file's bytes by `new` (same length)."""
    with open(path, "rb") as f:
        data = f.read()
    at = data.find(old)
    assert at >= 0, f"{old!r} not in {path}"
    with open(path, "r+b") as f:
        f.seek(at)
        f.write(new)


class OutputPaths(unittest.TestCase):
    def setUp(self):
        self.directory = temp_dir(self)
        os.makedirs(os.path.join(self.directory, "base"))
        self.base = write(os.path.join(self.directory, "base", "bench.yaml"), SMALL)
        self.child = write(os.path.join(self.directory, "child.yaml"),
                           "extends: base/bench.yaml\nname: child\n")

    def refused(self, *args, fragment, code=2):
        before = snapshot(self.directory)
        result = aquasim(*args, cwd=self.directory)
        self.assertEqual(result.returncode, code, result.stderr)
        self.assertIn(fragment, result.stderr)
        self.assertEqual(snapshot(self.directory), before)  # nothing replaced or left
        return result

    def test_an_output_naming_an_input_is_refused_before_any_run(self):
        os.link(self.base, os.path.join(self.directory, "hard.yaml"))
        os.symlink("child.yaml", os.path.join(self.directory, "link.yaml"))
        for output in ("child.yaml", "./child.yaml", self.child, "base/bench.yaml",
                       "base/../base/bench.yaml", "hard.yaml", "link.yaml"):
            with self.subTest(output=output):
                result = self.refused("run", "child.yaml", "-o", output,
                                      fragment="writing there would destroy it")
                self.assertNotIn("run 0", result.stderr)
        self.refused("run", "child.yaml", "-o", "out.h5", "--depfile", "base/bench.yaml",
                     fragment="writing there would destroy it")
        # merge: an input named as the output.
        shard = os.path.join(self.directory, "s.h5")
        self.assertEqual(aquasim("run", self.child, "-o", shard, "-q").returncode, 0)
        self.refused("merge", "s.h5", "-o", "s.h5", fragment="writing there would destroy it")

    def test_devices_fifos_and_directories_are_never_replaced(self):
        fifo = os.path.join(self.directory, "fifo")
        os.mkfifo(fifo)
        os.makedirs(os.path.join(self.directory, "adir"))
        for args, fragment in ((["-o", "/dev/null"], "is a character device"),
                               (["-o", "fifo"], "is a FIFO"),
                               (["-o", "adir"], "is a directory"),
                               (["-o", "out.h5", "--depfile", "/dev/full"],
                                "is a character device"),
                               (["-o", "out.h5", "--depfile", "out.h5"],
                                "is also the --output file")):
            with self.subTest(args=args):
                self.refused("run", "child.yaml", *args, fragment=fragment)
        self.assertTrue(stat.S_ISCHR(os.stat("/dev/null").st_mode))
        self.assertTrue(stat.S_ISCHR(os.stat("/dev/full").st_mode))
        self.assertTrue(stat.S_ISFIFO(os.stat(fifo).st_mode))
        shard = os.path.join(self.directory, "s.h5")
        self.assertEqual(aquasim("run", self.child, "-o", shard, "-q").returncode, 0)
        self.refused("merge", "s.h5", "-o", "/dev/null", fragment="is a character device")

    def test_empty_paths_are_refused_before_any_run(self):
        for args, fragment in ((["-o", ""], "--output: the path is empty"),
                               (["-o", "out.h5", "--depfile", ""], "--depfile: the path is empty"),
                               (["-o", "out.h5", "--shard", ""], "'' is not a shard")):
            with self.subTest(args=args):
                self.refused("run", "child.yaml", *args, fragment=fragment)
        # The next run of anything is not blocked by a leftover .partial.
        self.assertEqual(aquasim("run", "child.yaml", "-o", "out.h5", "-q",
                                 cwd=self.directory).returncode, 0)
        shard = os.path.join(self.directory, "out.h5")
        self.refused("merge", shard, "-o", "", fragment="--output: the path is empty")

    def test_an_output_through_a_symbolic_link_writes_its_target(self):
        os.makedirs(os.path.join(self.directory, "results"))
        link = os.path.join(self.directory, "results", "link.h5")
        os.symlink("real.h5", link)  # dangling until written
        result = aquasim("run", self.child, "-o", link, "-q")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertTrue(os.path.islink(link))
        self.assertEqual(os.readlink(link), "real.h5")
        direct = os.path.join(self.directory, "direct.h5")
        self.assertEqual(aquasim("run", self.child, "-o", direct, "-q").returncode, 0)
        self.assertEqual(datasets(link), datasets(direct))
        self.assertEqual(sorted(os.listdir(os.path.join(self.directory, "results"))),
                         ["link.h5", "real.h5"])

    def test_a_partial_directory_aquasim_did_not_make_is_left_alone(self):
        partial = os.path.join(self.directory, "out.h5.partial")
        os.makedirs(partial)
        write(os.path.join(partial, "notes.txt"), "mine\n")
        for extra in ([], ["--resume"], ["--resume-or-restart"], ["--no-checkpoint"]):
            with self.subTest(extra=extra):
                if extra == ["--no-checkpoint"]:
                    # Not used at all without checkpoints.
                    result = aquasim("run", "child.yaml", "-o", "out.h5", "-q", *extra,
                                     cwd=self.directory)
                    self.assertEqual(result.returncode, 0, result.stderr)
                    os.remove(os.path.join(self.directory, "out.h5"))
                else:
                    self.refused("run", "child.yaml", "-o", "out.h5", *extra,
                                 fragment="is not an aquasim checkpoint directory")
        with open(os.path.join(partial, "notes.txt")) as f:
            self.assertEqual(f.read(), "mine\n")
        os.remove(os.path.join(partial, "notes.txt"))
        os.rmdir(partial)
        write(partial, "a file where the checkpoints would go\n")
        self.refused("run", "child.yaml", "-o", "out.h5", fragment="is not a directory")

    def test_a_long_output_name_fits_its_checkpoints_and_temporaries(self):
        name = "r" * 250 + ".h5"  # 253 characters, NAME_MAX is 255
        result = aquasim("run", "child.yaml", "-o", name, "-q", "--checkpoint-every", "1",
                         cwd=self.directory)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(sorted(os.listdir(self.directory)), sorted(["base", "child.yaml", name]))

    def test_depfiles_escape_colons_percents_and_spaces_for_make(self):
        tricky = os.path.join(self.directory, "a:b c%d")
        os.makedirs(os.path.join(tricky, "base"))
        write(os.path.join(tricky, "base", "bench.yaml"), SMALL)
        write(os.path.join(tricky, "e x.yaml"), "extends: base/bench.yaml\n")
        write(os.path.join(self.directory, "Makefile"),
              "out.h5:\n"
              f"\t{AQUASIM} run 'a:b c%d/e x.yaml' -o out.h5 --depfile out.d -q\n"
              "-include out.d\n")
        make = ["make", "--no-print-directory", "-C", self.directory, "out.h5"]
        first = subprocess.run(make, capture_output=True, text=True)
        self.assertEqual(first.returncode, 0, first.stderr)
        self.assertIn("a\\:b\\ c%d/e\\ x.yaml", open(os.path.join(self.directory, "out.d")).read())
        again = subprocess.run(make, capture_output=True, text=True)
        self.assertEqual(again.returncode, 0, again.stderr)
        self.assertIn("is up to date", again.stdout)
        time.sleep(1.1)
        os.utime(os.path.join(tricky, "base", "bench.yaml"))
        rerun = subprocess.run(make, capture_output=True, text=True)
        self.assertEqual(rerun.returncode, 0, rerun.stderr)
        self.assertIn(" run ", rerun.stdout)


class Inputs(unittest.TestCase):
    def test_devices_and_fifos_as_experiments_are_refused_at_once(self):
        directory = temp_dir(self)
        fifo = os.path.join(directory, "fifo.yaml")
        os.mkfifo(fifo)
        child = write(os.path.join(directory, "child.yaml"), "extends: /dev/zero\n")
        for path, fragment in (("/dev/zero", "'/dev/zero' is a character device"),
                               ("/dev/urandom", "is a character device"),
                               (fifo, "is a FIFO"),
                               (child, "child.yaml:1:10: extends: '/dev/zero' is a character")):
            with self.subTest(path=path):
                started = time.monotonic()
                result = subprocess.run([AQUASIM, "validate", path], capture_output=True,
                                        text=True, timeout=20)
                self.assertLess(time.monotonic() - started, 10)
                self.assertEqual(result.returncode, 2, result.stderr)
                self.assertIn(fragment, result.stderr)

    def test_set_cannot_change_extends(self):
        good = experiment("thesis", "fig6_5b.yaml")
        for value in ("nothere.yaml", "/dev/zero", "[a, b]"):
            with self.subTest(value=value):
                result = aquasim("validate", good, "--set", f"extends={value}")
                self.assertEqual(result.returncode, 2, result.stderr)
                self.assertIn(f"--set extends={value}: extends: extends cannot be set",
                              result.stderr)

    def test_set_values_are_blamed_on_the_set_and_shape_checked(self):
        good = experiment("thesis", "fig6_5b.yaml")
        for argument, fragment in (("sweep.grid.x=[1]", "unknown key 'x'"),
                                   ("model.driver.error_gain=&a [*a]", "recursive alias"),
                                   ("model.driver.error_gain=!!str 5", "explicit YAML tags"),
                                   ("model.driver.error_gain=0x10", "hexadecimal")):
            with self.subTest(argument=argument):
                result = aquasim("validate", good, "--set", argument)
                self.assertEqual(result.returncode, 2, result.stderr)
                self.assertTrue(result.stderr.startswith(f"aquasim: error: --set {argument}: "),
                                result.stderr)
                self.assertIn(fragment, result.stderr)


class Corruption(unittest.TestCase):
    """Corruption that HDF5's chunk checksums cannot see."""

    @classmethod
    def setUpClass(cls):
        cls.directory = temp_dir(cls)
        # Two of four runs fail (a move that cannot finish in its time-out).
        cls.source = write(os.path.join(cls.directory, "sweep.yaml"),
                           SMALL.replace("[0.25]", "[0.25], move_timeout: 3") +
                           "sweep:\n  grid:\n    model.driver.error_gain: [2, 3, 150, 250]\n")
        cls.whole = os.path.join(cls.directory, "whole.h5")
        run = aquasim("run", cls.source, "-o", cls.whole, "-q")
        assert run.returncode == 1, run.stderr
        cls.shards = []
        for k in (1, 2):
            shard = os.path.join(cls.directory, f"shard{k}.h5")
            assert aquasim("run", cls.source, "-o", shard, "-q", "--shard",
                           f"{k}/2").returncode in (0, 1)
            cls.shards.append(shard)

    addCleanup = classmethod(lambda cls, function, *args: cls.addClassCleanup(function, *args))

    def copy(self, source, name):
        target = os.path.join(temp_dir(self), name)
        with open(source, "rb") as f, open(target, "wb") as g:
            g.write(f.read())
        return target

    def test_the_intact_files_verify(self):
        for path in [self.whole, *self.shards]:
            result = aquasim("info", "--verify", path)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn("every checksum matches", result.stdout)

    def test_flipped_strings_and_times_are_found_by_verify(self):
        with h5py.File(self.whole, "r") as f:
            statuses = [s.decode() for s in f["runs"]["status"]]
            time_offset = f["time"].id.get_offset()
            second_sample = struct.pack("<d", float(f["time"][1]))
            run_id = f["runs"]["id"][2]
        self.assertIn("failed", statuses)
        cases = (("status", b"failed", b"Failed", "/runs is corrupted"),
                 ("id", run_id, bytes([run_id[0] ^ 1]) + run_id[1:], "/runs is corrupted"),
                 ("kind", b"move_complete", b"Move_complete", "/events is corrupted"),
                 ("source", b"move_timeout", b"move_timeouT", "/experiment/source is corrupted"))
        for name, old, new, fragment in cases:
            with self.subTest(name=name):
                path = self.copy(self.whole, f"{name}.h5")
                flip_bytes(path, old, new)
                result = aquasim("info", "--verify", path)
                self.assertEqual(result.returncode, 3, result.stdout + result.stderr)
                self.assertIn(fragment, result.stderr)
        path = self.copy(self.whole, "time.h5")
        with open(path, "r+b") as f:
            data = f.read()
            at = data.find(second_sample, time_offset)
            f.seek(at)
            f.write(struct.pack("<d", 327680.0))
        result = aquasim("info", "--verify", path)
        self.assertEqual(result.returncode, 3)
        self.assertIn("/time is corrupted", result.stderr)

    def test_merge_refuses_a_flipped_string_or_a_shortened_table(self):
        flipped = self.copy(self.shards[0], "flipped.h5")
        flip_bytes(flipped, b"failed", b"Failed")
        shortened = self.copy(self.shards[1], "short.h5")
        with h5py.File(shortened, "r+") as f:
            f["metrics"].resize((1,))
        for bad, other, fragment in ((flipped, self.shards[1], "/runs is corrupted"),
                                     (shortened, self.shards[0], "/metrics has 1 rows for 2 runs")):
            with self.subTest(bad=os.path.basename(bad)):
                out = os.path.join(os.path.dirname(bad), "merged.h5")
                result = aquasim("merge", other, bad, "-o", out)
                self.assertEqual(result.returncode, 3, result.stderr)
                self.assertIn(fragment, result.stderr)
                self.assertFalse(os.path.exists(out))
        result = aquasim("info", shortened)
        self.assertEqual(result.returncode, 3)
        self.assertIn("/metrics has 1 rows for 2 runs", result.stderr)


class DiskFull(unittest.TestCase):
    def test_a_full_disk_is_reported_with_the_reason_and_no_crash(self):
        mount = temp_dir(self)
        if os.geteuid() != 0 or subprocess.run(
                ["mount", "-t", "tmpfs", "-o", "size=1400k", "tmpfs", mount],
                capture_output=True).returncode != 0:
            self.skipTest("cannot mount a small tmpfs here (needs root): the disk-full case "
                          "is not tested")
        self.addCleanup(subprocess.run, ["umount", mount])
        study = experiment("studies", "drop_height.yaml")
        for jobs in ("1", "2"):
            with self.subTest(jobs=jobs):
                out = os.path.join(mount, "o.h5")
                result = aquasim("run", study, "-o", out, "--checkpoint-every", "1", "-j", jobs,
                                 "-q")
                self.assertEqual(result.returncode, 3, result.stderr)  # not a signal
                self.assertIn("No space left on device", result.stderr)
                self.assertFalse(os.path.exists(out))
                partial = out + ".partial"
                self.assertFalse([n for n in os.listdir(partial) if ".tmp-" in n])
                subprocess.run(["rm", "-rf", partial])


class LongRuns(unittest.TestCase):
    def test_a_run_beyond_the_tick_budget_needs_allow_long(self):
        directory = temp_dir(self)
        path = write(os.path.join(directory, "long.yaml"),
                     "model: {type: joint_actuator, control_period: 1.0e-7}\n"
                     "command: {type: move_list, moves_rev: [1]}\n"
                     "stop: {time: 1.0e4}\noutput: {sample_period: 1.0}\n")
        for command in (["run", path, "-o", os.path.join(directory, "x.h5")], ["plan", path],
                        ["validate", path]):
            with self.subTest(command=command[0]):
                result = aquasim(*command)
                self.assertEqual(result.returncode, 2, result.stderr)
                self.assertIn(f"{path}:3:8: stop.time: a run of 1.0e+11 control ticks",
                              result.stderr)
        self.assertEqual(aquasim("validate", path, "--allow-long").returncode, 0)
        self.assertEqual(sorted(os.listdir(directory)), ["long.yaml"])

    def test_a_signal_stops_a_run_in_flight_and_resume_finishes_it(self):
        directory = temp_dir(self)
        # One run of 1-2 s (10^7 ticks at 10 us); sanitizers: a tenth.
        seconds = 10 if QUICK else 100
        path = write(os.path.join(directory, "long.yaml"),
                     "model: {type: joint_actuator, control_period: 1.0e-5}\n"
                     "command: {type: move_list, moves_rev: [0.25]}\n"
                     f"stop: {{time: {seconds}}}\noutput: {{sample_period: 0.5}}\n")
        out = os.path.join(directory, "out.h5")
        process = subprocess.Popen([AQUASIM, "run", path, "-o", out, "--progress-every", "0.05"],
                                   stderr=subprocess.PIPE, text=True)
        # Wait for the first progress line of the one run, then stop it.
        line = process.stderr.readline()
        self.assertIn("0/1 runs (", line)
        process.send_signal(signal.SIGTERM)
        rest = process.stderr.read()
        process.wait(timeout=60)
        self.assertEqual(process.returncode, 143, rest)
        # Stopped in flight, not at its end: a run that had finished would
        # have been written ("1 of 1 runs kept"), as it was before runs
        # read the stop flag.
        self.assertIn("stopped by SIGTERM; 0 of 1 runs kept", rest)
        self.assertFalse(os.path.exists(out))
        resumed = aquasim("run", path, "-o", out, "--resume", "-q")
        self.assertEqual(resumed.returncode, 0, resumed.stderr)
        direct = os.path.join(directory, "direct.h5")
        self.assertEqual(aquasim("run", path, "-o", direct, "-q").returncode, 0)
        self.assertEqual(datasets(out), datasets(direct))

    def test_progress_counts_incomplete_runs_apart_from_failed_ones(self):
        directory = temp_dir(self)
        path = write(os.path.join(directory, "s.yaml"),
                     SMALL.replace("stop: {time: 4}", "stop: {time: 0.2}") +
                     "sweep:\n  grid:\n    model.driver.error_gain: [100, 150, 200]\n")
        result = aquasim("run", path, "-o", os.path.join(directory, "o.h5"))
        self.assertEqual(result.returncode, 1, result.stderr)
        self.assertIn("3/3 runs (100%)", result.stderr)
        self.assertIn("0 failed, 3 incomplete", result.stderr)


if __name__ == "__main__":
    unittest.main()
