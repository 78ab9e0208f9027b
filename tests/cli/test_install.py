"""An installed aquasim works from its prefix alone: `cmake --install` into a
temporary prefix, then an experiment shipped in PREFIX/share/aquasim run by
PREFIX/bin/aquasim and its figure drawn by PREFIX/bin/aquasim-analysis; the
bash completion offers exactly the options each subcommand's --help lists;
the Debian package (`make deb`'s cpack) holds the same files, names its
libraries' and Python's packages, and its program runs."""
import os
import re
import shutil
import subprocess
import tempfile
import unittest

from aquasim_test_support import AQUASIM, PYTHON, SOURCE_DIR, temp_dir

BUILD_DIR = os.environ.get("AQUASIM_BUILD_DIR",
                           os.path.dirname(os.path.dirname(os.path.abspath(AQUASIM))))
# Whether this build bundled the 3D replay's viewer (CTest says; by hand,
# whether the bundle is there).
VIEWER_BUILT = os.environ.get(
    "AQUASIM_VIEWER_BUILT",
    "1" if os.path.isfile(os.path.join(BUILD_DIR, "viewer", "aquasim-viewer.js")) else "0") == "1"
SUBCOMMANDS = ("run", "plan", "validate", "info", "merge", "schema")


def run(*args, env=None, cwd=None):
    return subprocess.run(list(args), capture_output=True, text=True, timeout=300, env=env,
                          cwd=cwd)


class Installed(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        directory = tempfile.TemporaryDirectory(prefix="aquasim-test-")
        cls.addClassCleanup(directory.cleanup)
        cls.prefix = directory.name
        result = run("cmake", "--install", BUILD_DIR, "--prefix", cls.prefix)
        if result.returncode != 0:
            raise RuntimeError(f"cmake --install failed: {result.stderr}")

    def test_an_experiment_and_its_figure_from_the_prefix(self):
        directory = temp_dir(self)
        program = os.path.join(self.prefix, "bin", "aquasim")
        experiment = os.path.join(self.prefix, "share", "aquasim", "experiments", "thesis",
                                  "fig6_5b.yaml")
        results = os.path.join(directory, "fig6_5b.h5")
        # Run from elsewhere, with nothing of the source tree on the paths.
        env = {"PATH": os.path.join(self.prefix, "bin") + ":/usr/bin:/bin",
               "AQUASIM_PYTHON": PYTHON}
        result = run(program, "run", experiment, "-o", results, "-q", env=env, cwd=directory)
        self.assertEqual(result.returncode, 0, result.stderr)
        figure = os.path.join(directory, "fig6_5b.png")
        result = run("aquasim-analysis", "plot_joint_response", results, "-o", figure, env=env,
                     cwd=directory)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(figure, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        # --list: a line per script, its name and its docstring's gist.
        listed = dict(line.split(None, 1) for line in
                      run("aquasim-analysis", "--list", env=env).stdout.splitlines())
        self.assertEqual(listed["plot_metrics"],
                         "Metrics-versus-parameter summary of a joint-actuator study")
        self.assertEqual(listed["view"], "A 3D replay of hexapod runs in the browser")
        self.assertIn("export", listed)
        # The run table for spreadsheets, and the package in the user's own
        # Python from the installed copy alone.
        exported = run("aquasim-analysis", "export", results, env=env, cwd=directory)
        self.assertEqual(exported.returncode, 0, exported.stderr)
        self.assertIn("sequence_time [s]", exported.stdout.splitlines()[0])
        packages = os.path.join(self.prefix, "lib", "python3", "dist-packages")
        code = ("import aquasim, sys; r = aquasim.Results(sys.argv[1]); "
                "print(aquasim.__file__); print(r.runs()['status'][0])")
        own = run(PYTHON, "-c", code, results, env=dict(env, PYTHONPATH=packages), cwd=directory)
        self.assertEqual(own.returncode, 0, own.stderr)
        self.assertTrue(own.stdout.startswith(packages), own.stdout)
        self.assertEqual(own.stdout.split()[-1], "ok")
        # The 3D replay from the installed copy: its bundled viewer is
        # installed next to view.py (no Node.js, no build tree).
        drop = os.path.join(directory, "drop.h5")
        shipped = os.path.join(self.prefix, "share", "aquasim", "experiments", "thesis",
                               "droptest_lisp.yaml")
        result = run(program, "run", shipped, "-o", drop, "-q", "--set", "stop.time=0.2",
                     env=env, cwd=directory)
        self.assertEqual(result.returncode, 0, result.stderr)
        page = os.path.join(directory, "drop.html")
        result = run("aquasim-analysis", "view", drop, "-o", page, env=env, cwd=directory)
        if VIEWER_BUILT:
            self.assertEqual(result.returncode, 0, result.stderr)
            with open(page, encoding="utf-8") as f:
                self.assertIn("aquasimReplay", f.read())
        else:  # a build without the viewer (-DAQUASIM_BUILD_VIEWER=OFF) says so
            self.assertEqual(result.returncode, 1)
            self.assertIn("the viewer is not built", result.stderr)
            self.assertFalse(os.path.exists(page))
        unknown = run("aquasim-analysis", "plot_nothing", env=env)
        self.assertEqual(unknown.returncode, 2)
        self.assertIn("no analysis script 'plot_nothing'", unknown.stderr)
        for part in (("share", "aquasim", "schemas", "experiment.schema.json"),
                     ("share", "doc", "aquasim", "README.md"),
                     ("share", "doc", "aquasim", "signals.md"),
                     ("share", "bash-completion", "completions", "aquasim")):
            self.assertTrue(os.path.isfile(os.path.join(self.prefix, *part)), part)

    def test_the_cluster_scripts_from_the_prefix(self):
        directory = temp_dir(self)
        slurm = os.path.join(self.prefix, "share", "aquasim", "slurm")
        for name in ("submit.sh", "aquasim-shard.sbatch", "aquasim-merge.sbatch"):
            self.assertTrue(os.access(os.path.join(slurm, name), os.X_OK), name)
        # submit.sh against a stand-in sbatch that records its arguments: the
        # array runs the installed shard script with SBATCH_OPTIONS, the
        # merge the installed merge script with SBATCH_MERGE_OPTIONS.
        shims = os.path.join(directory, "shims")
        os.makedirs(shims)
        calls = os.path.join(directory, "sbatch.calls")
        with open(os.path.join(shims, "sbatch"), "w") as f:
            f.write(f'#!/bin/bash\necho "$*" >> {calls}\necho 41\n')
        with open(os.path.join(shims, "sinfo"), "w") as f:
            f.write("#!/bin/bash\necho 8\n")
        for name in ("sbatch", "sinfo"):
            os.chmod(os.path.join(shims, name), 0o755)
        env = dict(PATH=shims + ":/usr/bin:/bin",
                   SBATCH_OPTIONS="--time=02:00:00 --mem=4G --cpus-per-task=4",
                   SBATCH_MERGE_OPTIONS="--time=00:10:00 --mem=1G")
        submitted = run(os.path.join(slurm, "submit.sh"), "study.yaml", "3", "shards", "study.h5",
                        env=env, cwd=directory)
        self.assertEqual(submitted.returncode, 0, submitted.stderr)
        with open(calls) as f:
            array, merge = f.read().splitlines()
        self.assertEqual(array, "--parsable --time=02:00:00 --mem=4G --cpus-per-task=4 "
                         f"--array=1-3 {slurm}/aquasim-shard.sbatch study.yaml shards")
        self.assertEqual(merge, "--parsable --time=00:10:00 --mem=1G --dependency=afterany:41 "
                         f"{slurm}/aquasim-merge.sbatch shards study.h5")
        # The Make recipe from the prefix, with the installed program on PATH.
        experiment = os.path.join(directory, "study.yaml")
        with open(experiment, "w") as f:
            f.write("extends: " + os.path.join(self.prefix, "share", "aquasim", "experiments",
                                               "thesis", "fig6_5b.yaml") +
                    "\nsweep:\n  grid:\n    model.driver.error_gain: [50, 100, 200]\n")
        made = run("make", "-s", "-f", os.path.join(self.prefix, "share", "aquasim", "shards.mk"),
                   f"EXPERIMENT={experiment}", "OUT=study.h5", "SHARDS=2",
                   env={"PATH": os.path.join(self.prefix, "bin") + ":/usr/bin:/bin"},
                   cwd=directory)
        self.assertEqual(made.returncode, 0, made.stdout + made.stderr)
        info = run(os.path.join(self.prefix, "bin", "aquasim"), "info",
                   os.path.join(directory, "study.h5"))
        self.assertRegex(info.stdout, r"\n  runs +3 \(")

    @unittest.skipUnless(shutil.which("help2man"), "help2man is not installed (make test's "
                         "bootstrap installs it)")
    def test_the_man_page_says_what_each_commands_help_says(self):
        page = os.path.join(self.prefix, "share", "man", "man1", "aquasim.1")
        self.assertTrue(os.path.isfile(page), "no man page installed")
        with open(page) as f:
            text = f.read().replace("\\-", "-").replace("\\e", "\\")
        self.assertIn(".TH AQUASIM", text)
        for sub in SUBCOMMANDS:
            with self.subTest(subcommand=sub):
                self.assertIn(f'.SS "aquasim {sub}"', text)
                helped = run(AQUASIM, "help", sub).stdout
                for line in helped.splitlines():
                    match = re.match(r"^\s+((?:-\w,)?--[\w-]+)", line)
                    if match:
                        self.assertIn(match.group(1), text)
                # The command's description, word for word.
                self.assertIn(helped.splitlines()[0], text)

    def test_the_completion_offers_each_subcommands_options(self):
        completion = os.path.join(self.prefix, "share", "bash-completion", "completions",
                                  "aquasim")
        for sub in SUBCOMMANDS:
            with self.subTest(subcommand=sub):
                helped = set()
                for line in run(AQUASIM, sub, "--help").stdout.splitlines():
                    match = re.match(r"^\s+((?:-\w,)?--[\w-]+)", line)
                    if match:
                        helped.update(match.group(1).split(","))
                script = (f"source {completion}; COMP_WORDS=(aquasim {sub} -); COMP_CWORD=2; "
                          "_aquasim; printf '%s\\n' \"${COMPREPLY[@]}\"")
                offered = set(run("bash", "-c", script).stdout.split())
                self.assertEqual(offered, helped)
        script = (f"source {completion}; COMP_WORDS=(aquasim ''); COMP_CWORD=1; _aquasim; "
                  "printf '%s\\n' \"${COMPREPLY[@]}\"")
        offered = set(run("bash", "-c", script).stdout.split())
        self.assertTrue(set(SUBCOMMANDS) | {"help"} <= offered, offered)
        script = (f"source {completion}; COMP_WORDS=(aquasim help ''); COMP_CWORD=2; _aquasim; "
                  "printf '%s\\n' \"${COMPREPLY[@]}\"")
        self.assertEqual(set(run("bash", "-c", script).stdout.split()), set(SUBCOMMANDS))
        # After --set: the experiment keys the program documents, with '='.
        program = os.path.join(self.prefix, "bin", "aquasim")
        script = (f"source {completion}; COMP_WORDS=({program} run x.yaml --set "
                  "model.driver.e); COMP_CWORD=4; _aquasim; printf '%s\\n' \"${COMPREPLY[@]}\"")
        self.assertEqual(run("bash", "-c", script).stdout.split(), ["model.driver.error_gain="])
        script = (f"source {completion}; COMP_WORDS=({program} plan x.yaml --set stop.); "
                  "COMP_CWORD=4; _aquasim; printf '%s\\n' \"${COMPREPLY[@]}\"")
        self.assertEqual(run("bash", "-c", script).stdout.split(),
                         ["stop.at_completion=", "stop.time="])


@unittest.skipUnless(os.geteuid() == 0 and shutil.which("runuser"),
                     "runs make as another user: needs root and runuser")
class BuildWithoutRootOrApt(unittest.TestCase):
    """The README's build for a machine without root or apt: make with the
    bootstrap skipped, run as a plain user whose apt-get, sudo and
    dpkg-query fail if called, configures the build from the dependencies
    present."""

    def test_make_configures_as_a_plain_user_with_the_bootstrap_skipped(self):
        directory = temp_dir(self)
        os.chmod(directory, 0o777)
        if run("runuser", "-u", "nobody", "--", "test", "-r",
               os.path.join(SOURCE_DIR, "Makefile")).returncode != 0:
            self.skipTest(f"user nobody cannot read {SOURCE_DIR}")
        shims = os.path.join(directory, "shims")
        os.makedirs(shims)
        called = os.path.join(directory, "called")
        for name in ("apt-get", "sudo", "dpkg-query"):
            with open(os.path.join(shims, name), "w") as f:
                f.write(f"#!/bin/sh\necho {name} >> {called}\nexit 1\n")
            os.chmod(os.path.join(shims, name), 0o755)
        build = os.path.join(directory, "build")
        made = run("runuser", "-u", "nobody", "--", "env", "-i", f"PATH={shims}:/usr/bin:/bin",
                   f"HOME={directory}", "AQUASIM_SKIP_BOOTSTRAP=1", "make", "-s", "-C",
                   SOURCE_DIR, "configure", f"BUILD={build}",
                   "CMAKE_OPTIONS=-DAQUASIM_BUILD_VIEWER=OFF -DAQUASIM_BUILD_TESTS=OFF "
                   "-DAQUASIM_BUILD_BENCHMARKS=OFF")
        self.assertEqual(made.returncode, 0, made.stdout + made.stderr)
        self.assertIn("bootstrap: skipped (AQUASIM_SKIP_BOOTSTRAP)", made.stderr)
        self.assertFalse(os.path.exists(called), "the bootstrap called apt-get, sudo or dpkg-query")
        with open(os.path.join(build, "CMakeCache.txt")) as f:
            cache = f.read()
        self.assertIn("AQUASIM_BUILD_VIEWER:BOOL=OFF", cache)
        self.assertEqual(os.stat(build).st_uid, 65534)
        # Without the skip, a machine without dpkg-query is told what to do.
        told = run("/bin/bash", os.path.join(SOURCE_DIR, "scripts", "bootstrap.sh"),
                   env={"PATH": "/nonexistent"})
        self.assertEqual(told.returncode, 1, told.stdout + told.stderr)
        self.assertIn("not a Debian system (no dpkg-query)", told.stderr)
        self.assertIn("AQUASIM_SKIP_BOOTSTRAP=1", told.stderr)


class DebianPackage(unittest.TestCase):
    def test_the_package_holds_the_install_and_names_its_dependencies(self):
        directory = temp_dir(self)
        config = os.path.join(BUILD_DIR, "CPackConfig.cmake")
        # The maintainer is whoever builds the package (DEBFULLNAME and
        # DEBEMAIL or git's user at configure time); here one given to cpack.
        maintainer = "Test Builder <builder@example.org>"
        result = run("cpack", "-G", "DEB", "--config", config, "-B", directory,
                     "-D", f"CPACK_DEBIAN_PACKAGE_MAINTAINER={maintainer}")
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        packages = [n for n in os.listdir(directory) if re.match(r"aquasim_.*\.deb$", n)]
        self.assertEqual(len(packages), 1, os.listdir(directory))
        deb = os.path.join(directory, packages[0])
        fields = run("dpkg-deb", "-f", deb, "Package", "Depends", "Maintainer").stdout
        self.assertIn("Package: aquasim", fields)
        self.assertIn(f"Maintainer: {maintainer}", fields)
        for needed in ("libhdf5", "libsundials-cvode", "libyaml-cpp", "python3-h5py",
                       "python3-matplotlib", "python3-numpy"):
            self.assertIn(needed, fields)
        contents = run("dpkg-deb", "-c", deb).stdout
        if VIEWER_BUILT:
            self.assertIn("./usr/share/aquasim/analysis/viewer/aquasim-viewer.js", contents)
        if shutil.which("help2man"):
            self.assertIn("./usr/share/man/man1/aquasim.1", contents)
        for path in ("./usr/bin/aquasim", "./usr/bin/aquasim-analysis",
                     "./usr/share/aquasim/analysis/plot_metrics.py",
                     "./usr/share/aquasim/experiments/thesis/fig6_5b.yaml",
                     "./usr/share/bash-completion/completions/aquasim",
                     "./usr/share/doc/aquasim/copyright", "./usr/share/doc/aquasim/LICENSE",
                     "./usr/share/doc/aquasim/CITATION.cff",
                     "./usr/share/aquasim/slurm/submit.sh",
                     "./usr/share/aquasim/slurm/aquasim-shard.sbatch",
                     "./usr/share/aquasim/shards.mk"):
            self.assertIn(path, contents)
        # apt accepts it: every dependency resolves against the archive
        # (simulated; on a fresh Debian `apt install ./aquasim_*.deb` pulls them).
        if shutil.which("apt-get"):
            simulated = run("apt-get", "install", "-s", deb)
            self.assertEqual(simulated.returncode, 0, simulated.stdout + simulated.stderr)
            self.assertIn("Inst aquasim", simulated.stdout)
        # Unpacked, its program runs and knows its experiments' keys.
        root = os.path.join(directory, "root")
        self.assertEqual(run("dpkg-deb", "-x", deb, root).returncode, 0)
        # Its copyright in Debian's machine-readable format: aquasim's licence
        # and the bundled viewer libraries'.
        with open(os.path.join(root, "usr", "share", "doc", "aquasim", "copyright")) as f:
            copyright_text = f.read()
        self.assertTrue(copyright_text.startswith(
            "Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/\n"))
        for needed in ("License: BSD-3-Clause\n", "License: MIT\n", "three.js", "uPlot"):
            self.assertIn(needed, copyright_text)
        program = os.path.join(root, "usr", "bin", "aquasim")
        version = run(program, "--version")
        self.assertEqual(version.returncode, 0, version.stderr)
        shipped = os.path.join(root, "usr", "share", "aquasim", "experiments", "thesis",
                               "fig6_5b.yaml")
        self.assertEqual(run(program, "validate", shipped).returncode, 0)


if __name__ == "__main__":
    unittest.main()
