"""End-to-end tests of scale-out and crash safety: --shard K/N and merge
(bit-identical to an unsharded run for N = 1, 2, 3, 7; missing, duplicated
and foreign parts refused), the Slurm array scripts and the Makefile
pattern run as local processes, SIGKILL at 20 random moments (the output
untouched or complete, --resume finishing bit-identical), SIGINT/SIGTERM
(130/143, checkpoints kept) and the lock against two writers."""
import hashlib
import os
import random
import shutil
import signal
import subprocess
import sys
import time
import unittest

import h5py

from aquasim_test_support import AQUASIM, SOURCE_DIR, aquasim, datasets, temp_dir

DATA = os.path.join(SOURCE_DIR, "tests", "data", "scale")
GAIN_SWEEP = os.path.join(DATA, "gain_sweep.yaml")  # 24 runs, fast
KILL_SWEEP = os.path.join(DATA, "kill_sweep.yaml")  # 800 runs, ~1 s at -j 2
# Under the sanitizers (make sanitizers) everything is ten times slower:
# there a fifth of the kill sweep (160 runs) and 5 kill moments; the Release
# pass runs all 800 runs and 20 moments.
QUICK = bool(os.environ.get("AQUASIM_QUICK_TESTS"))
KILL_MOMENTS = 5 if QUICK else 20
KILL = [os.path.join(DATA, "kill_sweep_quick.yaml") if QUICK else KILL_SWEEP]


def sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def leftovers(directory, name):
    """Files aquasim may leave next to `name`: temporaries and checkpoints."""
    return sorted(entry for entry in os.listdir(directory)
                  if entry != name and name in entry)


def batch_files(partial):
    """The committed checkpoint batches in an OUTPUT.partial/ directory, in
    run order (temporaries start with a dot)."""
    return sorted(name for name in os.listdir(partial)
                  if name.startswith("runs-") and name.endswith(".h5"))


def corrupt_a_signal_chunk(source, target, signal="motor_speed", row=5):
    """A copy of `source` with one byte flipped inside a stored signal chunk
    (what a bad disk or a botched copy does); returns `target`."""
    shutil.copy(source, target)
    with h5py.File(target, "r") as f:
        info = f["signals"][signal].id.get_chunk_info_by_coord((row, 0))
    with open(target, "r+b") as f:
        f.seek(info.byte_offset + info.size // 2)
        byte = f.read(1)
        f.seek(info.byte_offset + info.size // 2)
        f.write(bytes([byte[0] ^ 0x20]))
    return target


class Shards(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.directory = temp_dir(cls)
        cls.whole = os.path.join(cls.directory, "whole.h5")
        run = aquasim("run", GAIN_SWEEP, "-o", cls.whole, "-q")
        assert run.returncode == 0, run.stderr
        cls.reference = datasets(cls.whole)

    @classmethod
    def addClassCleanup(cls, function, *args):  # temp_dir() calls addCleanup
        super().addClassCleanup(function, *args)

    addCleanup = addClassCleanup

    def shard_files(self, n, directory):
        files = []
        for k in range(1, n + 1):
            path = os.path.join(directory, f"part-{k}.h5")
            run = aquasim("run", GAIN_SWEEP, "-o", path, "--shard", f"{k}/{n}", "-q", "-j", "1",
                          "--allow-empty-shard")
            self.assertEqual(run.returncode, 0, run.stderr)
            files.append(path)
        return files

    def test_merged_shards_are_bit_identical_to_an_unsharded_run(self):
        for n in (1, 2, 3, 7):
            with self.subTest(shards=n):
                directory = os.path.join(self.directory, f"n{n}")
                os.makedirs(directory)
                files = self.shard_files(n, directory)
                # Shards hold contiguous, count-balanced blocks with their
                # global indices.
                sizes = []
                expected = 0
                for path in files:
                    with h5py.File(path, "r") as f:
                        index = list(f["runs"]["index"])
                        self.assertEqual(index, list(range(expected, expected + len(index))))
                        expected += len(index)
                        sizes.append(len(index))
                        self.assertEqual(int(f.attrs["total_runs"]), 24)
                        if n > 1:
                            self.assertIn("shard", f.attrs)
                self.assertEqual(expected, 24)
                self.assertLessEqual(max(sizes) - min(sizes), 1)
                merged = os.path.join(directory, "merged.h5")
                # Given in any order.
                run = aquasim("merge", *reversed(files), "-o", merged)
                self.assertEqual(run.returncode, 0, run.stderr)
                self.assertIn("24 runs (24 ok", run.stderr)
                self.assertEqual(datasets(merged), self.reference)

    def test_more_shards_than_runs_gives_empty_shards_that_merge(self):
        directory = os.path.join(self.directory, "many")
        os.makedirs(directory)
        files = self.shard_files(30, directory)
        with h5py.File(files[0], "r") as f:
            self.assertEqual(len(f["runs"]), 0)
        merged = os.path.join(directory, "merged.h5")
        self.assertEqual(aquasim("merge", *files, "-o", merged, "-q").returncode, 0)
        self.assertEqual(datasets(merged), self.reference)
        # An empty shard is refused unless asked for (a fixed-size cluster
        # array), and then said.
        out = os.path.join(directory, "empty.h5")
        refused = aquasim("run", GAIN_SWEEP, "-o", out, "--shard", "1/30", "-q")
        self.assertEqual(refused.returncode, 2, refused.stderr)
        self.assertIn("--shard 1/30: shard 1/30 of a 24-run sweep holds no runs", refused.stderr)
        self.assertIn("use at most 24 shards, or --allow-empty-shard", refused.stderr)
        self.assertFalse(os.path.exists(out))
        empty = aquasim("run", GAIN_SWEEP, "-o", out, "--shard", "1/30", "-q",
                        "--allow-empty-shard")
        self.assertEqual(empty.returncode, 0, empty.stderr)
        self.assertIn("shard 1/30 of a 24-run sweep holds no runs", empty.stderr)

    def test_merge_names_missing_and_duplicated_runs_and_writes_nothing(self):
        directory = os.path.join(self.directory, "bad")
        os.makedirs(directory)
        files = self.shard_files(3, directory)
        out = os.path.join(directory, "out.h5")
        missing = aquasim("merge", files[0], files[2], "-o", out)
        self.assertEqual(missing.returncode, 2)
        self.assertIn("8 of 24 runs are missing: runs 8-15", missing.stderr)
        duplicated = aquasim("merge", *files, files[1], "-o", out)
        self.assertEqual(duplicated.returncode, 2)
        self.assertIn("8 runs are in more than one file: runs 8-15", duplicated.stderr)
        self.assertIn(files[1], duplicated.stderr)
        self.assertFalse(os.path.exists(out))
        self.assertEqual(leftovers(directory, "out.h5"), [])

    def test_merge_refuses_parts_of_another_experiment(self):
        directory = os.path.join(self.directory, "other")
        os.makedirs(directory)
        first = os.path.join(directory, "a.h5")
        second = os.path.join(directory, "b.h5")
        self.assertEqual(aquasim("run", GAIN_SWEEP, "-o", first, "--shard", "1/2", "-q").returncode, 0)
        self.assertEqual(aquasim("run", GAIN_SWEEP, "-o", second, "--shard", "2/2", "-q",
                                 "--set", "model.driver.current_gain=0.4").returncode, 0)
        run = aquasim("merge", first, second, "-o", os.path.join(directory, "out.h5"))
        self.assertEqual(run.returncode, 2)
        self.assertIn("different experiment", run.stderr)

    def test_merge_refuses_unreadable_foreign_and_newer_files(self):
        directory = os.path.join(self.directory, "foreign")
        os.makedirs(directory)
        out = os.path.join(directory, "out.h5")
        foreign = os.path.join(directory, "foreign.h5")
        with h5py.File(foreign, "w") as f:
            f["x"] = [1, 2, 3]
        newer = os.path.join(directory, "newer.h5")
        shutil.copy(self.whole, newer)
        with h5py.File(newer, "r+") as f:
            f.attrs["layout_version"] = 99
        truncated = os.path.join(directory, "truncated.h5")
        with open(self.whole, "rb") as f:
            data = f.read()
        with open(truncated, "wb") as f:
            f.write(data[: len(data) // 2])
        text = os.path.join(directory, "text.h5")
        with open(text, "w") as f:
            f.write("not hdf5\n")
        corrupted = corrupt_a_signal_chunk(self.whole, os.path.join(directory, "corrupted.h5"))
        older = os.path.join(directory, "older.h5")
        shutil.copy(self.whole, older)
        with h5py.File(older, "r+") as f:  # as written before shards existed
            del f.attrs["total_runs"]
        cases = {
            foreign: "not an aquasim results file",
            newer: "layout version 99 was written by a newer aquasim",
            truncated: "truncated",
            text: "not an HDF5 file",
            os.path.join(directory, "absent.h5"): "no such results file",
            corrupted: "is corrupted at run row 5 (Fletcher-32 checksum mismatch)",
            older: "from before shards and merging",
        }
        for path, message in cases.items():
            with self.subTest(path=os.path.basename(path)):
                run = aquasim("merge", path, "-o", out)
                self.assertEqual(run.returncode, 3, run.stderr)
                self.assertIn(message, run.stderr)
                self.assertIn(path, run.stderr)
                self.assertFalse(os.path.exists(out))
        # The older file is still read by info; the corrupted one is found
        # by info --verify, naming the dataset and row.
        self.assertEqual(aquasim("info", older).returncode, 0)
        verify = aquasim("info", "--verify", corrupted)
        self.assertEqual(verify.returncode, 3)
        self.assertIn("/signals/motor_speed is corrupted at run row 5", verify.stderr)
        clean = aquasim("info", "--verify", self.whole)
        self.assertEqual(clean.returncode, 0, clean.stderr)
        self.assertIn("every checksum matches", clean.stdout)

    def test_bad_shard_arguments(self):
        out = os.path.join(self.directory, "never.h5")
        for shard in ("0/3", "4/3", "1/0", "a/b", "3", "-1/2", "1/2/3"):
            with self.subTest(shard=shard):
                run = aquasim("run", GAIN_SWEEP, "-o", out, "--shard", shard)
                self.assertEqual(run.returncode, 2)
                self.assertIn(f"'{shard}' is not a shard", run.stderr)
                self.assertFalse(os.path.exists(out))

    def test_slurm_array_and_merge_jobs_as_local_processes(self):
        directory = os.path.join(self.directory, "slurm")
        os.makedirs(directory)
        # A stand-in sbatch: runs an array's tasks concurrently as separate
        # processes with Slurm's variables, other jobs directly; logs the
        # dependency it was given.
        fake = os.path.join(directory, "sbatch")
        log = os.path.join(directory, "sbatch.log")
        with open(fake, "w") as f:
            f.write(f"""#!/bin/bash
array=""; dependency=""
while [[ $1 == --* ]]; do
  case $1 in
    --array=*) array=${{1#--array=}} ;;
    --dependency=*) dependency=${{1#--dependency=}} ;;
  esac
  shift
done
script=$1; shift
echo "dependency=$dependency array=$array" >> {log}
if [[ -n $array ]]; then
  first=${{array%-*}}; last=${{array#*-}}; pids=()
  for ((task = first; task <= last; task++)); do
    SLURM_ARRAY_TASK_ID=$task SLURM_ARRAY_TASK_MIN=$first SLURM_ARRAY_TASK_MAX=$last \\
      SLURM_ARRAY_TASK_COUNT=$((last - first + 1)) SLURM_CPUS_PER_TASK=1 bash "$script" "$@" &
    pids+=($!)
  done
  for pid in "${{pids[@]}}"; do wait "$pid" || true; done
  echo 4242
else
  bash "$script" "$@" >&2
  echo 4243
fi
""")
        os.chmod(fake, 0o755)
        shards = os.path.join(directory, "shards")
        merged = os.path.join(directory, "merged.h5")
        environment = dict(os.environ, PATH=directory + os.pathsep + os.environ["PATH"],
                           AQUASIM=AQUASIM)
        run = subprocess.run(
            [os.path.join(SOURCE_DIR, "scripts", "slurm", "submit.sh"), GAIN_SWEEP, "5", shards,
             merged], capture_output=True, text=True, env=environment, timeout=300)
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertIn("job 4242 (5 tasks)", run.stdout)
        with open(log) as f:
            self.assertEqual(f.read().split("\n")[:2],
                             ["dependency= array=1-5", "dependency=afterany:4242 array="])
        self.assertEqual(sorted(os.listdir(shards)),
                         sorted(f"shard-{k}-of-5.h5" for k in range(1, 6)))
        self.assertEqual(datasets(merged), self.reference)
        # A task outside the array range is refused.
        task = subprocess.run(
            [os.path.join(SOURCE_DIR, "scripts", "slurm", "aquasim-shard.sbatch"), GAIN_SWEEP,
             shards], capture_output=True, text=True, timeout=60,
            env=dict(environment, SLURM_ARRAY_TASK_ID="9", SLURM_ARRAY_TASK_COUNT="5",
                     SLURM_ARRAY_TASK_MIN="1"))
        self.assertEqual(task.returncode, 2)

    def test_makefile_pattern_rule_with_parallel_make(self):
        directory = os.path.join(self.directory, "make")
        os.makedirs(directory)
        out = os.path.join(directory, "study.h5")
        command = ["make", "-s", "-f", os.path.join(SOURCE_DIR, "scripts", "shards.mk"), "-j", "3",
                   f"AQUASIM={AQUASIM}", f"EXPERIMENT={GAIN_SWEEP}", f"OUT={out}", "SHARDS=4"]
        run = subprocess.run(command, capture_output=True, text=True, timeout=300)
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertEqual(datasets(out), self.reference)
        # Nothing to do the second time.
        again = subprocess.run(command + ["--question"], capture_output=True, text=True)
        self.assertEqual(again.returncode, 0, again.stderr)


class CrashSafety(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.directory = temp_dir(cls)
        cls.complete = os.path.join(cls.directory, "complete.h5")
        started = time.monotonic()
        run = aquasim("run", *KILL, "-o", cls.complete, "-q", "-j", "2", "--no-checkpoint")
        cls.duration = time.monotonic() - started
        assert run.returncode == 0, run.stderr
        cls.reference = datasets(cls.complete)
        # Something else already at the target: a previous complete file.
        cls.previous = os.path.join(cls.directory, "previous.h5")
        assert aquasim("run", GAIN_SWEEP, "-o", cls.previous, "-q").returncode == 0

    addCleanup = classmethod(lambda cls, function, *args: cls.addClassCleanup(function, *args))

    def start(self, out, *extra):
        return subprocess.Popen([AQUASIM, "run", *KILL, "-o", out, "-q", "-j", "2",
                                 "--checkpoint-every", "40", *extra],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)

    def wait_for_batches(self, process, out, count):
        """Waits until the run `process` has committed `count` checkpoint
        batches (of its 20) into OUTPUT.partial/. A condition, not a time:
        a sleep of a fraction of a measured run's length misses the run
        when the machine's load changes between the measurement and the
        test (the run is then already complete)."""
        partial = out + ".partial"
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:
            self.assertIsNone(process.poll(), "the run ended before it was interrupted")
            if os.path.isdir(partial) and len(batch_files(partial)) >= count:
                return
            time.sleep(0.002)
        self.fail(f"no {count} checkpoint batches in {partial} within 120 s")

    def interrupted_run(self, name, batches):
        """A checkpointed run into a fresh directory `name`, stopped by
        SIGTERM once it has committed `batches` batches; returns its output
        path."""
        directory = os.path.join(self.directory, name)
        os.makedirs(directory)
        out = os.path.join(directory, "out.h5")
        process = self.start(out)
        self.wait_for_batches(process, out, batches)
        process.send_signal(signal.SIGTERM)
        process.communicate(timeout=120)
        self.assertEqual(process.returncode, 143)
        return out

    def resume(self, out):
        run = aquasim("run", *KILL, "-o", out, "-q", "-j", "2", "--resume",
                      "--checkpoint-every", "40")
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertEqual(datasets(out), self.reference)
        self.assertEqual(leftovers(os.path.dirname(out), os.path.basename(out)), [])

    def test_sigkill_at_random_moments_leaves_the_output_whole_and_resume_completes(self):
        moments = random.Random(20261214)
        previous_hash = sha256(self.previous)
        outcomes = {"untouched": 0, "complete": 0}
        for trial in range(KILL_MOMENTS):
            # Up to 30 % past the uncheckpointed run's length, so some kills
            # come during or after the final merge.
            delay = moments.uniform(0.0, 1.3 * self.duration)
            with self.subTest(trial=trial, delay=round(delay, 3)):
                directory = os.path.join(self.directory, f"kill{trial}")
                os.makedirs(directory)
                out = os.path.join(directory, "out.h5")
                shutil.copy(self.previous, out)
                process = self.start(out)
                time.sleep(delay)
                process.send_signal(signal.SIGKILL)
                process.communicate()
                # Untouched (the previous file, byte for byte) or complete.
                if sha256(out) == previous_hash:
                    outcomes["untouched"] += 1
                else:
                    self.assertEqual(datasets(out), self.reference)
                    outcomes["complete"] += 1
                self.resume(out)
        print(f"\n{KILL_MOMENTS} kills over {self.duration:.2f} s: {outcomes}", file=sys.stderr)

    def test_sigint_and_sigterm_stop_gracefully_and_keep_the_runs(self):
        for name, number, code in (("SIGINT", signal.SIGINT, 130),
                                   ("SIGTERM", signal.SIGTERM, 143)):
            with self.subTest(signal=name):
                directory = os.path.join(self.directory, name)
                os.makedirs(directory)
                out = os.path.join(directory, "out.h5")
                process = self.start(out)
                self.wait_for_batches(process, out, 2)
                process.send_signal(number)
                _, stderr = process.communicate(timeout=120)
                self.assertEqual(process.returncode, code, stderr)
                self.assertIn(f"stopped by {name}", stderr)
                self.assertIn("run again with --resume", stderr)
                self.assertFalse(os.path.exists(out))
                self.assertTrue(os.path.isdir(out + ".partial"))
                # Without --resume the checkpoints are not thrown away.
                again = aquasim("run", *KILL, "-o", out, "-q")
                self.assertEqual(again.returncode, 2)
                self.assertIn("pass --resume", again.stderr)
                self.resume(out)

    def test_resume_reruns_the_runs_of_a_damaged_checkpoint(self):
        out = self.interrupted_run("damaged", 2)
        partial = out + ".partial"
        batches = batch_files(partial)
        self.assertGreaterEqual(len(batches), 2)
        # One batch truncated (a disk that lost its tail), one corrupted.
        first = os.path.join(partial, batches[0])
        with open(first, "r+b") as f:
            f.truncate(os.path.getsize(first) // 3)
        second = os.path.join(partial, batches[1])
        corrupt_a_signal_chunk(second, second + ".bad", row=0)
        os.replace(second + ".bad", second)
        run = aquasim("run", *KILL, "-o", out, "-j", "2", "--resume", "--checkpoint-every",
                      "40")
        # Both are found (the truncated one when opened, the corrupted one
        # by its checksum), discarded with a note, and their runs run again.
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertEqual(run.stderr.count("discarding an unreadable checkpoint"), 2, run.stderr)
        self.assertIn("is corrupted at run row 0", run.stderr)
        self.assertEqual(datasets(out), self.reference)

    def test_resume_reruns_a_checkpoint_with_a_flipped_string(self):
        # Strings live outside HDF5's chunk checksums; the content checksum
        # finds a flipped run id, and the batch is run again.
        out = self.interrupted_run("flipped", 1)
        partial = out + ".partial"
        batch = os.path.join(partial, batch_files(partial)[0])
        with h5py.File(batch, "r") as f:
            run_id = f["runs"]["id"][0]
        with open(batch, "rb") as f:
            data = f.read()
        at = data.find(run_id)
        with open(batch, "r+b") as f:
            f.seek(at)
            f.write(bytes([run_id[0] ^ 1]))
        run = aquasim("run", *KILL, "-o", out, "-j", "2", "--resume", "--checkpoint-every", "40")
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertEqual(run.stderr.count("discarding an unreadable checkpoint"), 1, run.stderr)
        self.assertIn("/runs is corrupted (content checksum mismatch", run.stderr)
        self.assertEqual(datasets(out), self.reference)

    def test_files_a_user_put_into_the_checkpoints_survive_the_run(self):
        out = self.interrupted_run("notes", 1)
        notes = os.path.join(out + ".partial", "notes.txt")
        with open(notes, "w") as f:
            f.write("mine\n")
        run = aquasim("run", *KILL, "-o", out, "-j", "2", "--resume", "--checkpoint-every", "40")
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertIn("left '" + out + ".partial' in place: it holds files aquasim did not write "
                      "(notes.txt)", run.stderr)
        self.assertEqual(os.listdir(out + ".partial"), ["notes.txt"])
        self.assertEqual(datasets(out), self.reference)

    def test_resume_refuses_checkpoints_of_another_experiment(self):
        out = self.interrupted_run("changed", 1)
        run = aquasim("run", *KILL, "-o", out, "--resume",
                      "--set", "model.driver.current_gain=0.4")
        self.assertEqual(run.returncode, 2)
        self.assertIn("cannot resume", run.stderr)
        self.assertFalse(os.path.exists(out))
        # For Make rules: resume when they match, else discard them and start over.
        fresh = aquasim("run", *KILL, "-o", out, "--resume-or-restart", "-j", "2",
                        "--set", "model.driver.current_gain=0.4")
        self.assertEqual(fresh.returncode, 0, fresh.stderr)
        self.assertIn("discarding the checkpoints", fresh.stderr)
        with h5py.File(out, "r") as f:
            self.assertIn("current_gain: 0.4", f["experiment/resolved"][()].decode())
            self.assertEqual(len(f["runs"]), len(h5py.File(self.complete, "r")["runs"]))
        self.assertFalse(os.path.exists(out + ".partial"))

    def test_a_second_writer_of_the_same_output_is_refused(self):
        directory = os.path.join(self.directory, "lock")
        os.makedirs(directory)
        out = os.path.join(directory, "out.h5")
        process = self.start(out)
        try:
            # Once the first holds the lock (its manifest is written), it is
            # stopped while the second tries: a condition, not a race with
            # the first's end, however fast or slow either is.
            manifest = os.path.join(out + ".partial", "manifest")
            deadline = time.monotonic() + 120
            while not os.path.exists(manifest):
                self.assertIsNone(process.poll(), "the run ended before it wrote its manifest")
                self.assertLess(time.monotonic(), deadline, f"no {manifest} within 120 s")
                time.sleep(0.002)
            process.send_signal(signal.SIGSTOP)
            try:
                second = aquasim("run", *KILL, "-o", out, "--resume")
            finally:
                process.send_signal(signal.SIGCONT)
            self.assertEqual(second.returncode, 3)
            self.assertIn("another aquasim is writing", second.stderr)
        finally:
            process.communicate(timeout=300)
        self.assertEqual(process.returncode, 0)
        self.assertEqual(datasets(out), self.reference)


if __name__ == "__main__":
    unittest.main()
