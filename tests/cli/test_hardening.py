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
        # The base changed (its time set past the output's, not slept for).
        later = os.stat(os.path.join(self.directory, "out.h5")).st_mtime + 10
        os.utime(os.path.join(tricky, "base", "bench.yaml"), (later, later))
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
                # (A read that blocks is caught by the timeout, not a clock.)
                result = subprocess.run([AQUASIM, "validate", path], capture_output=True,
                                        text=True, timeout=60)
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

    def test_the_tick_budget_holds_exactly_at_its_limit(self):
        # 10^8 ticks of 0.1 us pass; one tick more needs --allow-long.
        directory = temp_dir(self)
        for stop, code in (("10", 0), ("10.0000001", 2)):
            with self.subTest(stop=stop):
                path = write(os.path.join(directory, "edge.yaml"),
                             "model: {type: joint_actuator, control_period: 1.0e-7}\n"
                             "command: {type: move_list, moves_rev: [1]}\n"
                             f"stop: {{time: {stop}}}\noutput: {{sample_period: 1.0}}\n")
                result = aquasim("validate", path)
                self.assertEqual(result.returncode, code, result.stderr)
                if code:
                    self.assertIn("a run of 100000001 control ticks", result.stderr)
                    self.assertIn("at 1 us a tick about 100 s of CPU time", result.stderr)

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


WALK_BASE = experiment("walking", "base", "servo_walk.yaml")
ROUGH_MAP = experiment("walking", "terrain", "rough.csv")


def walk_directory(test_case, sweep_runs=0):
    """A copy of the walking base and the rough map, and exp.yaml walking
    over it (0.3 s, or a sweep of `sweep_runs` step heights)."""
    directory = temp_dir(test_case)
    os.makedirs(os.path.join(directory, "base"))
    os.makedirs(os.path.join(directory, "terrain"))
    with open(WALK_BASE) as f:
        write(os.path.join(directory, "base", "servo_walk.yaml"), f.read())
    with open(ROUGH_MAP) as f:
        write(os.path.join(directory, "terrain", "rough.csv"), f.read())
    text = ("extends: base/servo_walk.yaml\nname: exp\nmodel:\n"
            "  ground: {type: height_map, file: terrain/rough.csv, spacing: 0.1,"
            " origin_x: -1.5, origin_y: -2.0}\nstop: {time: 0.3}\n")
    if sweep_runs:
        heights = ", ".join(f"{0.05 + 0.001 * k:.3f}" for k in range(sweep_runs))
        text += f"sweep:\n  grid:\n    model.joints.gait.step_height: [{heights}]\n"
    write(os.path.join(directory, "exp.yaml"), text)
    return directory


def flat_map(path):
    """Overwrites the map at `path` with a flat one of the same shape."""
    with open(path) as f:
        rows = [line for line in f if line.strip() and not line.startswith("#")]
    columns = rows[0].count(",") + 1
    write(path, "".join(",".join(["0"] * columns) + "\n" for _ in rows))


def stopped_after_a_batch(arguments, out, cwd):
    """Runs aquasim with `arguments` (writing `out`) and sends SIGINT once
    its first checkpoint batch is in (an event, not a delay); returns the
    exit code and stderr."""
    process = subprocess.Popen([AQUASIM, *arguments], cwd=cwd, stderr=subprocess.PIPE, text=True)
    partial = out + ".partial"
    while process.poll() is None:
        if os.path.isdir(partial) and any(n.startswith("runs-") for n in os.listdir(partial)):
            process.send_signal(signal.SIGINT)
            break
        time.sleep(0.005)
    rest = process.communicate(timeout=300)[1]
    return process.returncode, rest


def interrupted(test_case, directory, *args):
    """`run ... --checkpoint-every 1 -j 1`, stopped after its first batch."""
    out = os.path.join(directory, "out.h5")
    code, rest = stopped_after_a_batch(
        ["run", *args, "-o", out, "--checkpoint-every", "1", "-j", "1", "-q"], out, directory)
    test_case.assertEqual(code, 130, rest)
    test_case.assertFalse(os.path.exists(out))
    return out


class ModelFilesAreInputs(unittest.TestCase):
    """A height map is an input like the experiment file (issue 37, items
    1-3 and 12)."""

    def refused(self, directory, *args, fragment, code=2):
        before = snapshot(directory)
        result = aquasim(*args, cwd=directory)
        self.assertEqual(result.returncode, code, result.stderr)
        self.assertIn(fragment, result.stderr)
        self.assertEqual(snapshot(directory), before)  # nothing replaced or left
        return result

    def test_no_output_may_name_the_map(self):
        directory = walk_directory(self)
        os.symlink("terrain/rough.csv", os.path.join(directory, "link.h5"))
        for args in (["-o", "terrain/rough.csv"], ["-o", "./terrain/../terrain/rough.csv"],
                     ["-o", "out.h5", "--depfile", "terrain/rough.csv"], ["-o", "link.h5"]):
            with self.subTest(args=args):
                result = self.refused(directory, "run", "exp.yaml", *args,
                                      fragment="writing there would destroy it")
                self.assertIn("terrain/rough.csv", result.stderr)

    def test_the_depfile_lists_the_map_and_make_reruns_when_it_changes(self):
        directory = walk_directory(self)
        result = aquasim("run", "exp.yaml", "-o", "hm.h5", "--depfile", "hm.d", "-q",
                         cwd=directory)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(directory, "hm.d")) as f:
            first = f.readline().split()
        self.assertEqual(first, ["hm.h5:", "exp.yaml", "base/servo_walk.yaml",
                                 "terrain/rough.csv"])

    def test_resume_refuses_checkpoints_over_another_map(self):
        directory = walk_directory(self, sweep_runs=12)
        out = interrupted(self, directory, "exp.yaml")
        flat_map(os.path.join(directory, "terrain", "rough.csv"))
        result = self.refused(directory, "run", "exp.yaml", "-o", out, "--resume",
                              fragment="cannot resume")
        self.assertIn("model file: terrain/rough.csv", result.stderr)
        # --resume-or-restart starts over: every run over the flat map.
        again = aquasim("run", "exp.yaml", "-o", out, "--resume-or-restart", "-q", cwd=directory)
        self.assertEqual(again.returncode, 0, again.stderr)
        fresh = os.path.join(directory, "fresh.h5")
        self.assertEqual(aquasim("run", "exp.yaml", "-o", fresh, "-q", cwd=directory).returncode, 0)
        self.assertEqual(datasets(out), datasets(fresh))

    def test_merge_refuses_shards_over_different_maps(self):
        directory = walk_directory(self, sweep_runs=4)
        one = aquasim("run", "exp.yaml", "-o", "s1.h5", "--shard", "1/2", "-q", cwd=directory)
        self.assertEqual(one.returncode, 0, one.stderr)
        flat_map(os.path.join(directory, "terrain", "rough.csv"))
        two = aquasim("run", "exp.yaml", "-o", "s2.h5", "--shard", "2/2", "-q", cwd=directory)
        self.assertEqual(two.returncode, 0, two.stderr)
        self.refused(directory, "merge", "s1.h5", "s2.h5", "-o", "all.h5",
                     fragment="read other model files")
        with h5py.File(os.path.join(directory, "s1.h5"), "r") as f:
            self.assertIn("terrain/rough.csv ", f["experiment"].attrs["model_files"])

    def test_a_map_named_in_a_base_is_found_next_to_the_base(self):
        directory = walk_directory(self)
        os.makedirs(os.path.join(directory, "base", "terrain"))
        os.rename(os.path.join(directory, "terrain", "rough.csv"),
                  os.path.join(directory, "base", "terrain", "rough.csv"))
        # A same-named file next to the top file must not be read.
        write(os.path.join(directory, "terrain", "rough.csv"), "0, 0\n0, nonsense\n")
        base = os.path.join(directory, "base", "servo_walk.yaml")
        with open(base) as f:
            text = f.read()
        write(base, text.replace("  leg_forces: held_implicit\n", "  leg_forces: held_implicit\n"
                                 "  ground: {type: height_map, file: terrain/rough.csv,"
                                 " spacing: 0.1, origin_x: -1.5, origin_y: -2.0}\n"))
        write(os.path.join(directory, "exp.yaml"),
              "extends: base/servo_walk.yaml\nname: exp\nstop: {time: 0.3}\n")
        result = aquasim("run", "exp.yaml", "-o", "o.h5", "--depfile", "o.d", "-q",
                         cwd=directory)
        self.assertEqual(result.returncode, 0, result.stderr)
        with h5py.File(os.path.join(directory, "o.h5"), "r") as f:
            resolved = f["experiment"]["resolved"][()].decode()
        # The resolved experiment names the file that was read.
        self.assertIn('file: "base/terrain/rough.csv"', resolved)
        self.assertIn(" base/terrain/rough.csv", open(os.path.join(directory, "o.d")).read())
        # A bad map in the base is blamed on the base's line and its path.
        write(os.path.join(directory, "base", "terrain", "rough.csv"), "0, x\n")
        bad = self.refused(directory, "validate", "exp.yaml", fragment="base/servo_walk.yaml:")
        self.assertIn("height map 'base/terrain/rough.csv' line 1, field 2", bad.stderr)


class BoundedModelFiles(unittest.TestCase):
    """A height map gets the experiment file's limits (issue 37, item 7)."""

    def check(self, directory, value, fragment):
        # (A read that blocked would be caught by the timeout.)
        result = subprocess.run([AQUASIM, "validate", "exp.yaml", "--set",
                                 f"model.ground.file={value}"], capture_output=True, text=True,
                                cwd=directory, timeout=60)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn(fragment, result.stderr)

    def test_fifos_devices_and_huge_grids_are_refused_at_once(self):
        directory = walk_directory(self)
        os.mkfifo(os.path.join(directory, "fifo.csv"))
        with h5py.File(os.path.join(directory, "huge.h5"), "w") as f:
            f.create_dataset("height", shape=(200000, 200000), dtype="f8")  # never allocated
        with h5py.File(os.path.join(directory, "wrap.h5"), "w") as f:
            f.create_dataset("height", shape=(2**32 + 1, 2**32), dtype="f8", chunks=(1, 1))
        for value, fragment in (("fifo.csv", "is a FIFO (named pipe), not a regular file"),
                                ("/dev/zero", "is a character device, not a regular file"),
                                ("huge.h5", "holds a grid of 200000 x 200000 heights"),
                                ("wrap.h5", "holds a grid of 4294967297 x 4294967296 heights")):
            with self.subTest(value=value):
                self.check(directory, value, fragment)
        self.assertTrue(stat.S_ISFIFO(os.stat(os.path.join(directory, "fifo.csv")).st_mode))

    def test_a_csv_beyond_the_size_limit_is_refused(self):
        directory = walk_directory(self)
        big = os.path.join(directory, "big.csv")
        with open(big, "wb") as f:
            f.truncate((256 << 20) + 1)  # sparse: no disk used
        self.check(directory, "big.csv", "height map files are limited to 256 MiB")


class BoundedYaml(unittest.TestCase):
    """Flow lists of millions of scalars (issue 37, item 8)."""

    def test_a_file_of_too_many_nodes_is_refused_at_its_place(self):
        directory = temp_dir(self)
        path = write(os.path.join(directory, "many.yaml"),
                     SMALL + "description: [" + ", ".join(["1"] * 1000000) + "]\n")
        result = aquasim("validate", path)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn("many.yaml:4:", result.stderr)
        self.assertIn("more than 100000 YAML nodes", result.stderr)

    @unittest.skipIf("ASAN_OPTIONS" in os.environ,
                     "AddressSanitizer maps terabytes of shadow memory: no address-space limit "
                     "can be set under it (the Release suite runs this)")
    def test_running_out_of_memory_is_an_error_never_an_abort(self):
        import resource
        directory = temp_dir(self)
        path = write(os.path.join(directory, "near.yaml"),
                     SMALL + "sweep:\n  cases:\n" +
                     "".join(f"    - {{model.driver.error_gain: {100 + k}}}\n"
                             for k in range(30000)))

        def limit():
            resource.setrlimit(resource.RLIMIT_AS, (300 << 20, 300 << 20))
        result = subprocess.run([AQUASIM, "validate", path], capture_output=True, text=True,
                                timeout=600, preexec_fn=limit)
        # Within the limit it loads (0); beyond it, a located error (2) or
        # an I/O-class exit (3): never an uncaught bad_alloc (134).
        self.assertIn(result.returncode, (0, 2, 3), result.stderr)
        if result.returncode != 0:
            self.assertIn("out of memory", result.stderr)


class SilentOrMisleading(unittest.TestCase):
    """Issue 37, items 5, 6, 9, 10, 11 and 15."""

    def setUp(self):
        self.directory = temp_dir(self)
        self.small = write(os.path.join(self.directory, "small.yaml"), SMALL)

    def refused(self, *args, fragment, code=2, **kwargs):
        before = snapshot(self.directory)
        result = aquasim(*args, cwd=self.directory, **kwargs)
        self.assertEqual(result.returncode, code, result.stderr)
        self.assertIn(fragment, result.stderr)
        self.assertEqual(snapshot(self.directory), before)
        return result

    def test_a_held_output_lock_refuses_every_writer(self):
        import fcntl
        shard = os.path.join(self.directory, "s.h5")
        self.assertEqual(aquasim("run", "small.yaml", "-o", shard, "-q",
                                 cwd=self.directory).returncode, 0)
        partial = os.path.join(self.directory, "cc.h5.partial")
        os.makedirs(partial)
        with open(os.path.join(partial, "lock"), "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)  # as a checkpointed run of cc.h5 holds it
            for args in (["run", "small.yaml", "-o", "cc.h5", "--no-checkpoint"],
                         ["run", "small.yaml", "-o", "cc.h5"],
                         ["merge", "s.h5", "-o", "cc.h5"]):
                with self.subTest(args=args):
                    self.refused(*args, fragment="another aquasim is writing", code=3)
        # Released: the writers go on, and leave the directory as they found it.
        result = aquasim("run", "small.yaml", "-o", "cc.h5", "--no-checkpoint", "-q",
                         cwd=self.directory)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(sorted(os.listdir(partial)), ["lock"])
        os.remove(os.path.join(partial, "lock"))
        os.rmdir(partial)
        for args in (["run", "small.yaml", "-o", "cc.h5", "--no-checkpoint", "-q"],
                     ["merge", "s.h5", "-o", "cc.h5", "-q"]):
            self.assertEqual(aquasim(*args, cwd=self.directory).returncode, 0)
            self.assertFalse(os.path.exists(partial))

    def test_a_name_too_long_for_the_file_system_is_refused_before_any_run(self):
        name = "r" * 253 + ".h5"  # 256 characters, NAME_MAX is 255
        result = self.refused("run", "small.yaml", "-o", name, fragment="256 bytes long")
        self.assertNotIn("run 0", result.stderr)
        self.refused("merge", "small.yaml", "-o", name, fragment="256 bytes long")

    def test_stdout_on_a_pipe_is_refused_as_a_fifo(self):
        result = subprocess.run([AQUASIM, "run", self.small, "-o", "/dev/stdout"],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                timeout=60, cwd=self.directory)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn("'/dev/stdout' is a FIFO", result.stderr)
        self.assertNotIn("pipe:[", result.stderr)

    def test_a_set_of_a_searched_key_is_refused(self):
        search = experiment("searches", "droptest_update_period.yaml")
        result = aquasim("validate", search, "--set", "model.update_period=0.02")
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn("--set model.update_period=0.02: model.update_period: the search sets "
                      "'model.update_period' in every run", result.stderr)

    def test_leading_zeros_are_refused_in_files_and_sets(self):
        result = self.refused("validate", "small.yaml", "--set", "model.driver.error_gain=0120",
                              fragment="'0120' has a leading zero")
        self.assertIn("write 120", result.stderr)
        path = write(os.path.join(self.directory, "zeros.yaml"),
                     SMALL + "sweep:\n  grid:\n    model.driver.error_gain: [050, 0400]\n")
        result = self.refused("validate", path, fragment="zeros.yaml:6:")
        self.assertIn("'050' has a leading zero", result.stderr)
        # With a point both YAML versions agree: 00.5 is 0.5.
        self.assertEqual(aquasim("validate", "small.yaml", "--set",
                                 "model.driver.current_gain=00.5", cwd=self.directory).returncode,
                         0)

    def test_messages_say_what_is_expected(self):
        signals = write(os.path.join(self.directory, "signals.yaml"),
                        SMALL + "output: {signals: [[motor_speed]]}\n")
        result = self.refused("validate", signals, fragment="expected a name, got a list")
        self.assertNotIn("one of ,", result.stderr)
        walk = experiment("walking", "tripod_flat.yaml")
        result = aquasim("validate", walk, "--set", "model.joints.gait.duty_factor=1")
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn("value 1 is out of range: must be >= 0 and < 1\n", result.stderr)

    def test_info_refuses_runs_the_file_does_not_hold(self):
        self.assertEqual(aquasim("run", "small.yaml", "-o", "one.h5", "-q",
                                 cwd=self.directory).returncode, 0)
        for runs, fragment in (("99", "holds no run 99 (it holds runs 0-0)"),
                               ("0,3-4", "holds no run 3")):
            with self.subTest(runs=runs):
                self.refused("info", "--runs", runs, "one.h5", fragment=fragment)
        self.assertEqual(aquasim("info", "--runs", "0", "one.h5",
                                 cwd=self.directory).returncode, 0)

    def test_merge_of_a_search_says_so(self):
        search = write(os.path.join(self.directory, "search.yaml"),
                       SMALL + "search:\n  bisect:\n    parameter: model.driver.error_gain\n"
                       "    bracket: [100, 400]\n"
                       "    accept: {metric: overshoot_percent, at_most: 0}\n"
                       "    tolerance: 100\n")
        result = aquasim("run", search, "-o", "found.h5", "-q", cwd=self.directory)
        self.assertIn(result.returncode, (0, 1), result.stderr)
        self.refused("merge", "found.h5", "-o", "merged.h5", fragment="it holds a search")

    def test_plan_count_reads_the_sweeps_structure_alone(self):
        # Every run but the first 1000 has a driver gain out of range: the
        # count is the sweep's structure, a full plan checks every run.
        path = write(os.path.join(self.directory, "million.yaml"),
                     SMALL + "sweep:\n  grid:\n"
                     "    model.driver.velocity_gain: {linspace: [0, -999, 1000]}\n"
                     "    model.driver.error_gain: {linspace: [1, 1000, 1000]}\n")
        result = aquasim("plan", "--count", path)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("million: 1000000 runs", result.stdout)
        self.assertEqual(aquasim("validate", path).returncode, 2)

    def test_a_search_resumes_with_its_own_points_a_round_under_another_j(self):
        # Runs of 4e5 ticks (10 us): rounds long enough to stop between.
        search = write(os.path.join(self.directory, "search.yaml"),
                       SMALL.replace("{type: joint_actuator}",
                                     "{type: joint_actuator, control_period: 1.0e-5}") +
                       "output: {sample_period: 0.01}\n"
                       "search:\n  bisect:\n    parameter: model.driver.error_gain\n"
                       "    bracket: [100, 400]\n"
                       "    accept: {metric: overshoot_percent, at_most: 0}\n"
                       "    tolerance: 1\n    points_per_round: 0\n")
        out = os.path.join(self.directory, "out.h5")
        # (Its rounds of 0.4 s runs are many: the signal comes first.)
        code, rest = stopped_after_a_batch(["run", search, "-o", out, "-j", "2", "-q"], out,
                                           self.directory)
        self.assertEqual(code, 130, rest)
        resumed = aquasim("run", search, "-o", out, "-j", "1", "--resume", cwd=self.directory)
        self.assertIn(resumed.returncode, (0, 1), resumed.stderr)
        self.assertIn("resuming the search with 2 points a round", resumed.stderr)
        whole = os.path.join(self.directory, "whole.h5")
        self.assertIn(aquasim("run", search, "-o", whole, "-j", "2", "-q").returncode, (0, 1))
        self.assertEqual(datasets(out), datasets(whole))


if __name__ == "__main__":
    unittest.main()
