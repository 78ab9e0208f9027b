"""The cluster path run for real: a single-node Slurm cluster (Debian's
slurm-wlm and munge, started by tests/slurm/cluster.sh in a temporary
directory) takes the project's own scripts/slurm/ jobs; GNU parallel and
Make run the README's recipes as written.

- submit.sh as a 3-task array plus the dependent merge job: the merged file
  is bit-identical (every dataset but the timings) to an unsharded run;
- a task asking for more cores than the node has is refused up front;
- preemption: a running task gets SIGTERM (scancel --signal=TERM), stops
  with its finished runs checkpointed, is requeued (scontrol requeue) and
  resumes: the merge has every run exactly once and equals the unsharded run;
- a task whose runs partly fail exits 1 and the merge still names the run;
- the README's GNU parallel and Make recipes, copied from the README.

Skipped, saying why, only where Slurm's programs are not installed (make
test installs them); daemons that are installed but do not start are a
failure."""
import os
import re
import shutil
import subprocess
import tempfile
import time
import unittest

from aquasim_test_support import AQUASIM, SOURCE_DIR, aquasim, datasets, experiment, temp_dir

CLUSTER = os.path.join(SOURCE_DIR, "tests", "slurm", "cluster.sh")
SUBMIT = os.path.join(SOURCE_DIR, "scripts", "slurm", "submit.sh")
SHARD = os.path.join(SOURCE_DIR, "scripts", "slurm", "aquasim-shard.sbatch")
README = os.path.join(SOURCE_DIR, "README.md")
PROGRAMS = ("munged", "slurmctld", "slurmd", "sbatch", "squeue", "scancel", "scontrol", "sinfo")
STUDY = experiment("studies", "drop_height.yaml")  # 11 runs
ENDED = ("COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY",
         "BOOT_FAIL", "DEADLINE", "PREEMPTED")
KILL_SWEEP = os.path.join(SOURCE_DIR, "tests", "data", "scale", "kill_sweep_quick.yaml")


def readme_block(after):
    """The first ```sh block of the README after the line containing `after`."""
    with open(README) as f:
        text = f.read()
    start = text.index(after)
    block = re.search(r"```sh\n(.*?)```", text[start:], re.S)
    return [line for line in block.group(1).splitlines() if line and not line.startswith("#")]


class SlurmCluster(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        missing = [p for p in PROGRAMS if shutil.which(p) is None]
        if missing:
            raise unittest.SkipTest(
                "Slurm is not installed (" + ", ".join(missing) + " missing): as root, "
                "AQUASIM_EXTRA_PACKAGES='slurm-wlm munge parallel' scripts/bootstrap.sh "
                "(make test does)")
        cls.dir = tempfile.mkdtemp(prefix="aquasim-slurm-")
        port = 20000 + 2 * (os.getpid() % 10000)
        env = dict(os.environ, AQUASIM_SLURMCTLD_PORT=str(port), AQUASIM_SLURMD_PORT=str(port + 1))
        started = subprocess.run([CLUSTER, "start", cls.dir], env=env, capture_output=True,
                                 text=True, timeout=120)
        if started.returncode != 0:
            shutil.rmtree(cls.dir, ignore_errors=True)
            raise AssertionError("the Slurm daemons are installed but did not start:\n" +
                                 started.stderr)
        cls.env = dict(os.environ, SLURM_CONF=os.path.join(cls.dir, "slurm.conf"), AQUASIM=AQUASIM)

    @classmethod
    def tearDownClass(cls):
        subprocess.run([CLUSTER, "stop", cls.dir], capture_output=True, timeout=60)
        shutil.rmtree(cls.dir, ignore_errors=True)

    def slurm(self, *args, check=True):
        result = subprocess.run(args, env=self.env, capture_output=True, text=True, timeout=120,
                                cwd=self.work)
        if check:
            self.assertEqual(result.returncode, 0, f"{' '.join(args)}: {result.stderr}")
        return result

    def setUp(self):
        self.work = temp_dir(self)

    def wait_until_done(self, *jobs, seconds=300):
        """Waits until the jobs have left the queue."""
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            queued = self.slurm("squeue", "-h", "-o", "%i %T", "-j", ",".join(jobs)).stdout
            if not queued.strip():
                return
            time.sleep(0.2)
        self.fail(f"jobs {jobs} still queued after {seconds} s:\n{queued}")

    def wait_for_state(self, job, state, seconds=300, log=None, **fields):
        """Waits until `job` is in `state` with the given fields (scontrol's
        view: a job just requeued may be between queue states in squeue's).
        A job that ends in another state fails at once, with its own log
        (`log`) and the daemons' log tails, so the failure explains itself."""
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            now = self.job_field(job, "JobState")
            if now == state and all(self.job_field(job, k) == v for k, v in fields.items()):
                return
            if now in ENDED and now != state and all(
                    self.job_field(job, k) == v for k, v in fields.items()):
                break
            time.sleep(0.2)
        self.fail(f"job {job} not {state} {fields} after at most {seconds} s:\n"
                  f"{self.slurm('scontrol', 'show', 'job', job).stdout}\n{self.logs(log)}")

    def wait_for_node_settled(self, seconds=120):
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            shown = self.slurm("scontrol", "show", "node").stdout
            if "COMPLETING" not in shown:
                return
            time.sleep(0.2)
        self.fail(f"the node still completing a job after {seconds} s:\n{shown}\n{self.logs(None)}")

    def logs(self, job_log):
        """The job's own output and the tails of the daemons' logs."""
        text = ""
        for path in ([job_log] if job_log else []) + [
                os.path.join(self.dir, n) for n in ("slurmctld.log", "slurmd.log")]:
            try:
                with open(path, errors="replace") as f:
                    text += f"--- {path}:\n" + "".join(f.readlines()[-40:])
            except OSError as error:
                text += f"--- {path}: {error}\n"
        return text

    def job_field(self, job, field):
        shown = self.slurm("scontrol", "show", "job", job).stdout
        return re.search(rf"\b{field}=(\S+)", shown).group(1)

    def unsharded(self, path, *options):
        out = os.path.join(self.work, "whole.h5")
        self.assertIn(aquasim("run", path, "-o", out, "-q", *options).returncode, (0, 1))
        return datasets(out)

    def test_a_submitted_array_and_its_merge_give_the_unsharded_results(self):
        merged = os.path.join(self.work, "study.h5")
        shards = os.path.join(self.work, "shards")
        submitted = self.slurm(SUBMIT, STUDY, "3", shards, merged)
        jobs = re.search(r"job (\d+) \(3 tasks\).*job (\d+)", submitted.stdout)
        self.assertIsNotNone(jobs, submitted.stdout)
        self.wait_until_done(*jobs.groups())
        self.assertEqual(sorted(os.listdir(shards)),
                         [f"shard-{k}-of-3.h5" for k in (1, 2, 3)])
        self.assertEqual(self.job_field(jobs.group(2), "JobState"), "COMPLETED")
        self.assertEqual(datasets(merged), self.unsharded(STUDY))

    def test_a_task_asking_for_more_cores_than_a_node_has_is_refused(self):
        env = dict(self.env, SBATCH_OPTIONS="--cpus-per-task=4096")
        refused = subprocess.run([SUBMIT, STUDY, "3", "shards", "study.h5"], env=env,
                                 capture_output=True, text=True, timeout=60, cwd=self.work)
        self.assertEqual(refused.returncode, 2)
        self.assertIn("asks for 4096 cores", refused.stderr)
        self.assertIn("would never start", refused.stderr)
        self.assertEqual(self.slurm("squeue", "-h").stdout.strip(), "")

    def test_a_preempted_task_is_requeued_and_resumes_without_losing_or_repeating_a_run(self):
        shards = os.path.join(self.work, "shards")
        # Each task's output appended across its restarts, kept for a failure.
        log = os.path.join(self.work, "task-%A_%a.out")
        array = self.slurm("sbatch", "--parsable", "--array=1-2", f"--output={log}",
                           "--open-mode=append", SHARD, KILL_SWEEP, shards,
                           "--checkpoint-every", "2").stdout.strip().split(";")[0]
        task = f"{array}_1"
        log = log.replace("%A", array).replace("%a", "1")
        partial = os.path.join(shards, "shard-1-of-2.h5.partial")
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:  # running, some runs checkpointed
            if os.path.isdir(partial) and any(n.startswith("runs-") for n in os.listdir(partial)):
                break
            time.sleep(0.005)
        else:
            self.fail("task 1 never checkpointed a run")
        # SIGTERM to the batch shell (the shard script execs aquasim; it has
        # no job steps, which plain --signal would address).
        self.slurm("scancel", "--signal=TERM", "--full", task)
        self.wait_until_done(task)
        # aquasim stops on SIGTERM with the finished runs kept (exit 143).
        self.assertEqual(self.job_field(task, "ExitCode"), "143:0", self.logs(log))
        self.assertFalse(os.path.exists(os.path.join(shards, "shard-1-of-2.h5")))
        self.assertTrue(os.path.isdir(partial))
        # The node done with the stopped task (its epilog run, no COMPLETING
        # flag) before it is requeued.
        self.wait_for_node_settled()
        self.slurm("scontrol", "requeue", task)
        # Slurm holds a requeued job back (BeginTime) for the credential
        # lifetime, cred_expire (tests/slurm/cluster.sh: 5 s): slurmd refuses
        # a job it killed for as long ("Job credential revoked"), so starting
        # it sooner (scontrol update StartTime=now, as this test once did)
        # makes it fail at once with ExitCode 1 and RunTime 0.
        self.wait_for_state(task, "COMPLETED", log=log, Restarts="1")
        self.wait_until_done(array)
        merged = os.path.join(self.work, "merged.h5")
        merge = aquasim("merge", os.path.join(shards, "shard-1-of-2.h5"),
                        os.path.join(shards, "shard-2-of-2.h5"), "-o", merged)
        self.assertEqual(merge.returncode, 0, merge.stderr)  # every run exactly once
        self.assertEqual(datasets(merged), self.unsharded(KILL_SWEEP))

    def test_a_failing_run_gives_exit_1_and_the_merge_names_it(self):
        # The C++ droptest's 50 ms update fails (Chapter VI): one run of four.
        study = os.path.join(self.work, "update_period.yaml")
        with open(study, "w") as f:
            f.write("extends: " + experiment("studies", "base", "droptest.yaml") + "\n"
                    "name: update_period\nstop: {time: 2}\n"
                    "sweep:\n  grid:\n    model.update_period: [0.01, 0.02, 0.025, 0.05]\n")
        merged = os.path.join(self.work, "study.h5")
        submitted = self.slurm(SUBMIT, study, "2", "shards", merged)
        jobs = re.search(r"job (\d+) \(2 tasks\).*job (\d+)", submitted.stdout).groups()
        self.wait_until_done(*jobs)
        codes = sorted(self.job_field(f"{jobs[0]}_{k}", "ExitCode") for k in (1, 2))
        self.assertEqual(codes, ["0:0", "1:0"])  # README: exit 1, some run failed
        self.assertEqual(self.job_field(jobs[1], "JobState"), "COMPLETED")
        info = aquasim("info", merged)
        self.assertEqual(info.returncode, 0, info.stderr)
        self.assertRegex(info.stdout, r"\n\s+3\s+\S+\s+failed\s.*foot out of reach")
        self.assertEqual(datasets(merged), self.unsharded(study))


class ReadmeRecipes(unittest.TestCase):
    """The README's GNU parallel and Make recipes, run as written (the
    program as `aquasim` on PATH, the study as `study.yaml`)."""

    def setUp(self):
        self.work = temp_dir(self)
        bin_dir = os.path.join(self.work, "bin")
        os.makedirs(bin_dir)
        os.symlink(AQUASIM, os.path.join(bin_dir, "aquasim"))
        self.env = dict(os.environ, PATH=bin_dir + os.pathsep + os.environ["PATH"])
        shutil.copy(STUDY, os.path.join(self.work, "study.yaml"))
        os.makedirs(os.path.join(self.work, "base"))
        shutil.copy(experiment("studies", "base", "droptest.yaml"), os.path.join(self.work, "base"))

    def run_lines(self, lines, cwd):
        for line in lines:
            done = subprocess.run(["bash", "-c", line], env=self.env, cwd=cwd, capture_output=True,
                                  text=True, timeout=300)
            self.assertEqual(done.returncode, 0, f"{line}: {done.stderr}")

    def test_the_gnu_parallel_recipe(self):
        if shutil.which("parallel") is None:
            self.skipTest("GNU parallel is not installed (Debian package parallel; make test "
                          "installs it)")
        os.makedirs(os.path.join(self.work, "shards"))
        lines = readme_block("**GNU parallel, or anything that gives a task index:**")
        self.assertTrue(lines[0].startswith("parallel "), lines)
        self.run_lines(lines, self.work)
        whole = os.path.join(self.work, "whole.h5")
        aquasim("run", os.path.join(self.work, "study.yaml"), "-o", whole, "-q")
        self.assertEqual(datasets(os.path.join(self.work, "study.h5")), datasets(whole))

    def test_the_make_recipe(self):
        lines = readme_block("**Make** (each shard a target")
        self.assertTrue(lines[0].startswith("make -f scripts/shards.mk"), lines)
        # Run from the source tree as written, with its output redirected
        # into the test's folder (the recipe's OUT is a results/ path).
        out = os.path.join(self.work, "tilt.h5")
        line = lines[0].replace("OUT=results/tilt.h5", "OUT=" + out)
        line += " AQUASIM=" + AQUASIM
        self.run_lines([line], SOURCE_DIR)
        whole = os.path.join(self.work, "whole.h5")
        aquasim("run", experiment("studies", "tilt.yaml"), "-o", whole, "-q")
        self.assertEqual(datasets(out), datasets(whole))


if __name__ == "__main__":
    unittest.main()
