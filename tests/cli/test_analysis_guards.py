"""The analysis tools' guards (issue 37): every script that writes a file
(view.py, export.py, the plot_*.py figures, reproduction.py and
walking_report.py --update) and the video recorder (viewer/tools/record.mjs,
what `make video` runs) refuse an output that is one of their inputs (by
path, through hard and symbolic links) or is not a regular file (a
directory, /dev/null, a FIFO), write atomically (a temporary next to the
target, renamed; through a symbolic link the target is replaced and the link
stays); the readers refuse files whose tables disagree on the runs; the
package reads YAML texts with the program's number rules, and plot_search.py
takes a search's box from the /search tables. Every refusal is checked to
exit 1 with a message naming the option and the path, without a traceback,
and to leave the directory as it was."""
import os
import shlex
import shutil
import stat
import subprocess
import sys
import unittest

import h5py
import numpy as np

from aquasim_test_support import PYTHON, SOURCE_DIR, aquasim, experiment, temp_dir

ANALYSIS = os.path.join(SOURCE_DIR, "analysis")
RECORD = os.path.join(SOURCE_DIR, "viewer", "tools", "record.mjs")
sys.path.insert(0, ANALYSIS)  # the package, as the scripts see it
import aquasim as package  # noqa: E402
from aquasim import yaml_text  # noqa: E402

# The joint actuator bench, four error gains, 4 s: a move-list sweep with
# run, move and event tables.
SWEEP = ("model: {type: joint_actuator}\n"
         "command: {type: move_list, moves_rev: [0.25]}\n"
         "stop: {time: 4}\n"
         "sweep:\n  grid:\n    model.driver.error_gain: [100, 150, 200, 250]\n")
# Every script with a RESULTS... -o OUTPUT command line (the document
# generators, with --update DOC, are tested apart).
WRITERS = ["plot_drop_study.py", "plot_droptest.py", "plot_joint_response.py", "plot_metrics.py",
           "plot_search.py", "plot_walk.py", "plot_work_precision.py", "plot_joint_models.py",
           "plot_rotor_inertia.py", "export.py", "view.py"]


def script_arguments(script, results, output):
    """The script's arguments for one results file and an output."""
    if script == "plot_joint_models.py":
        return [results, results, "-o", output]
    if script == "plot_rotor_inertia.py":
        return [results, results, results, "-o", output]
    return [results, "-o", output]


def snapshot(directory):
    """Every entry below `directory` with its kind, inode and, for files,
    bytes (a file replaced by another of the same bytes shows too)."""
    entries = {}
    for root, dirs, files in os.walk(directory):
        for name in dirs + files:
            path = os.path.join(root, name)
            info = os.lstat(path)
            content = None
            if stat.S_ISREG(info.st_mode):
                with open(path, "rb") as f:
                    content = f.read()
            elif stat.S_ISLNK(info.st_mode):
                content = os.readlink(path)
            entries[os.path.relpath(path, directory)] = (stat.S_IFMT(info.st_mode), info.st_ino,
                                                         content)
    return entries


def write(path, text):
    with open(path, "w") as f:
        f.write(text)
    return path


def run_script(script, *args, cwd=None, env=None):
    return subprocess.run([PYTHON, os.path.join(ANALYSIS, script), *args], capture_output=True,
                          text=True, timeout=300, cwd=cwd, env=env)


def make_sweep(directory, name="in.h5"):
    path = os.path.join(directory, name)
    result = aquasim("run", write(os.path.join(directory, "sweep.yaml"), SWEEP), "-o", path,
                     "-q")
    assert result.returncode == 0, result.stderr
    os.remove(os.path.join(directory, "sweep.yaml"))
    return path


def rewrite_table(path, name, rows=None, change=None):
    """Replaces the table /NAME by its first `rows` rows, or by change(rows),
    keeping its attributes: a file whose tables disagree."""
    with h5py.File(path, "r+") as f:
        data = f[name][()]
        attrs = dict(f[name].attrs)
        del f[name]
        data = data[:rows] if rows is not None else change(data)
        f[name] = data
        for key, value in attrs.items():
            f[name].attrs[key] = value


class Case(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        import tempfile
        holder = tempfile.TemporaryDirectory(prefix="aquasim-test-")
        cls.addClassCleanup(holder.cleanup)
        cls.sweep = make_sweep(holder.name)
        # view.py embeds the viewer bundle: a small stand-in, so that these
        # tests do not need the bundled viewer (the sanitizer builds leave
        # it out); test_viewer.py opens real pages.
        cls.viewer = write(os.path.join(holder.name, "viewer.js"), "/* viewer */\n")
        cls.env = dict(os.environ, AQUASIM_VIEWER_JS=cls.viewer)

    def setUp(self):
        self.directory = temp_dir(self)
        self.results = os.path.join(self.directory, "in.h5")
        shutil.copyfile(self.sweep, self.results)

    def refused(self, script, args, fragment, code=1):
        """Runs the script in the directory: refused with `fragment`, no
        traceback, nothing changed."""
        before = snapshot(self.directory)
        result = run_script(script, *args, cwd=self.directory, env=self.env)
        self.assertEqual(result.returncode, code, result.stderr)
        self.assertIn(fragment, result.stderr)
        self.assertNotIn("Traceback", result.stderr)
        self.assertEqual(snapshot(self.directory), before, "a refused output changed the folder")
        return result


class OutputsAreNeverInputs(Case):
    def test_every_writer_refuses_its_results_file_as_output(self):
        for script in WRITERS:
            with self.subTest(script=script):
                self.refused(script, script_arguments(script, "in.h5", "in.h5"),
                             "--output: 'in.h5' is the input file 'in.h5': writing there would "
                             "destroy it")

    def test_the_same_file_by_another_name_is_refused(self):
        os.makedirs(os.path.join(self.directory, "sub"))
        os.link(self.results, os.path.join(self.directory, "hard.csv"))
        os.symlink("in.h5", os.path.join(self.directory, "link.csv"))
        os.symlink(os.path.join("..", "in.h5"), os.path.join(self.directory, "sub", "up.png"))
        for output in ("./in.h5", self.results, "sub/../in.h5", "hard.csv", "link.csv"):
            for script in ("export.py", "view.py"):
                with self.subTest(script=script, output=output):
                    self.refused(script, ["in.h5", "-o", output],
                                 f"--output: '{output}' is the input file 'in.h5'")
        self.refused("plot_metrics.py", ["in.h5", "-o", "sub/up.png"],
                     "--output: 'sub/up.png' is the input file 'in.h5'")
        # view.py also reads the viewer bundle.
        self.refused("view.py", ["in.h5", "-o", self.viewer],
                     f"'{self.viewer}' is the input file '{self.viewer}'")

    def test_devices_fifos_and_directories_are_never_replaced(self):
        os.mkfifo(os.path.join(self.directory, "fifo"))
        os.makedirs(os.path.join(self.directory, "adir"))
        cases = (("/dev/null", "'/dev/null' is a character device"),
                 ("fifo", "'fifo' is a FIFO (named pipe)"),
                 ("adir", "'adir' is a directory"),
                 ("missing/out", "cannot write 'missing/out': directory 'missing' does not exist"),
                 ("", "the path is empty"))
        for output, fragment in cases:
            for script in ("export.py", "view.py"):
                with self.subTest(script=script, output=output):
                    self.refused(script, ["in.h5", "-o", output], f"--output: {fragment}")
        self.refused("plot_metrics.py", ["in.h5", "-o", "/dev/null"], "is a character device")
        self.refused("plot_metrics.py", ["in.h5", "-o", "fifo"], "is a FIFO")
        # A figure's format is its extension (matplotlib would add .png).
        self.refused("plot_metrics.py", ["in.h5", "-o", "figure"],
                     "'figure': the figure's format is its extension")
        self.assertTrue(stat.S_ISCHR(os.stat("/dev/null").st_mode))

    def test_documents_updated_in_place_are_never_devices(self):
        os.mkfifo(os.path.join(self.directory, "fifo.md"))
        for script in ("reproduction.py", "walking_report.py"):
            for document, fragment in (("fifo.md", "is a FIFO"), ("/dev/null", "is a character "
                                       "device"), (".", "is a directory")):
                with self.subTest(script=script, document=document):
                    self.refused(script, ["--results", ".", "--update", document],
                                 f"--update: '{document}' {fragment}")


class AtomicWrites(Case):
    def test_outputs_are_renamed_into_place_and_links_written_through(self):
        figures = os.path.join(self.directory, "figures")
        os.makedirs(figures)
        drop = os.path.join(self.directory, "drop.h5")  # view.py replays hexapods
        self.assertEqual(aquasim("run", experiment("thesis", "droptest_lisp.yaml"), "-o", drop,
                                 "-q", "--set", "stop.time=0.2").returncode, 0)
        for script, results, name in (("export.py", "in.h5", "runs.csv"),
                                      ("view.py", "drop.h5", "page.html"),
                                      ("plot_metrics.py", "in.h5", "metrics.png")):
            with self.subTest(script=script):
                # An existing output is replaced by a new file (a rename, not
                # rewritten in place), with the mode open() would give it.
                target = write(os.path.join(self.directory, name), "old\n")
                os.chmod(target, 0o600)
                inode = os.stat(target).st_ino
                result = run_script(script, results, "-o", name, cwd=self.directory, env=self.env)
                self.assertEqual(result.returncode, 0, result.stderr)
                info = os.stat(target)
                self.assertNotEqual(info.st_ino, inode)
                umask = os.umask(0)
                os.umask(umask)
                self.assertEqual(stat.S_IMODE(info.st_mode), 0o666 & ~umask)
                with open(target, "rb") as f:
                    self.assertNotEqual(f.read(), b"old\n")
                # Through a symbolic link (dangling here): the link stays, its
                # target in figures/ is made, and no temporary is left.
                link = os.path.join(self.directory, "link-" + name)
                os.symlink(os.path.join("figures", name), link)
                result = run_script(script, results, "-o", link, cwd=self.directory, env=self.env)
                self.assertEqual(result.returncode, 0, result.stderr)
                self.assertTrue(os.path.islink(link))
                self.assertTrue(os.path.isfile(os.path.join(figures, name)))
        self.assertEqual(sorted(os.listdir(figures)), ["metrics.png", "page.html", "runs.csv"])
        self.assertEqual(sorted(os.listdir(self.directory)),
                         ["drop.h5", "figures", "in.h5", "link-metrics.png", "link-page.html",
                          "link-runs.csv", "metrics.png", "page.html", "runs.csv"])

    def test_the_package_writer_leaves_nothing_when_writing_fails(self):
        target = os.path.join(self.directory, "out.txt")

        def broken(stream):
            stream.write(b"half")
            raise OSError(28, "No space left on device")

        with self.assertRaises(package.OutputError) as caught:
            package.write_output("--output", target, broken)
        self.assertIn("cannot write", str(caught.exception))
        self.assertIn("No space left on device", str(caught.exception))
        self.assertEqual(sorted(os.listdir(self.directory)), ["in.h5"])


@unittest.skipUnless(shutil.which("node") and os.path.isdir(
    os.path.join(SOURCE_DIR, "viewer", "node_modules", "playwright-core")),
    "needs Node.js and viewer/node_modules")
class VideoRecorder(Case):
    def record(self, page, out, *args):
        before = snapshot(self.directory)
        result = subprocess.run(["node", RECORD, page, out, *args], capture_output=True, text=True,
                                timeout=300, cwd=self.directory)
        self.assertEqual(result.returncode, 1, result.stderr)
        self.assertEqual(snapshot(self.directory), before, "a refused video changed the folder")
        return result.stderr

    def test_the_recorder_refuses_inputs_and_devices(self):
        # The refusals come before the browser starts: the page need not be
        # a real one.
        page = write(os.path.join(self.directory, "page.html"), "<!DOCTYPE html>\n")
        os.link(page, os.path.join(self.directory, "hard.mp4"))
        os.symlink("page.html", os.path.join(self.directory, "link.mp4"))
        os.mkfifo(os.path.join(self.directory, "fifo.mp4"))
        os.makedirs(os.path.join(self.directory, "adir"))
        for out, args, fragment in (
                ("page.html", [], "OUT: 'page.html' is the input file 'page.html'"),
                ("./page.html", [], "is the input file 'page.html'"),
                ("hard.mp4", [], "OUT: 'hard.mp4' is the input file 'page.html'"),
                ("link.mp4", [], "OUT: 'link.mp4' is the input file 'page.html'"),
                ("in.h5", ["--input", "in.h5"], "OUT: 'in.h5' is the input file 'in.h5'"),
                ("/dev/null", [], "OUT: '/dev/null' is a character device"),
                ("fifo.mp4", [], "OUT: 'fifo.mp4' is a FIFO"),
                ("adir", [], "OUT: 'adir' is a directory"),
                ("missing/v.mp4", [], "directory 'missing' does not exist")):
            with self.subTest(out=out):
                self.assertIn(fragment, self.record("page.html", out, *args))
        self.assertTrue(stat.S_ISCHR(os.stat("/dev/null").st_mode))

    def test_make_video_names_the_results_file_to_the_recorder(self):
        # `make video VIDEO=` the results file: the recorder's command, as
        # make runs it, refuses it (the page view.py made beside it stays).
        page = write(os.path.join(self.directory, "in.html"), "<!DOCTYPE html>\n")
        dry = subprocess.run(["make", "-n", "-s", "-C", SOURCE_DIR, "video",
                              f"RESULTS={self.results}", f"VIDEO={self.results}"],
                             capture_output=True, text=True, timeout=120)
        self.assertEqual(dry.returncode, 0, dry.stderr)
        line = next(x for x in dry.stdout.splitlines() if "record.mjs" in x)
        command = shlex.split(line)
        self.assertEqual(command[1:4], ["viewer/tools/record.mjs", page, self.results])
        self.assertIn(["--input", self.results], [command[i:i + 2] for i in range(len(command))])
        before = snapshot(self.directory)
        result = subprocess.run(command, capture_output=True, text=True, timeout=300,
                                cwd=SOURCE_DIR)
        self.assertEqual(result.returncode, 1, result.stderr)
        self.assertIn(f"'{self.results}' is the input file '{self.results}'", result.stderr)
        self.assertEqual(snapshot(self.directory), before)


class TablesAgreeOnTheRuns(Case):
    def damaged(self, table, rows=None, change=None, name="bad.h5"):
        """A copy of the results with /TABLE cut to `rows` or changed."""
        path = os.path.join(self.directory, name)
        shutil.copyfile(self.results, path)
        rewrite_table(path, table, rows, change)
        return path

    def test_every_reader_refuses_a_metrics_table_of_the_wrong_length(self):
        # 3 metrics rows for 4 runs: export.py wrote blank metrics, exit 0;
        # plot_metrics.py raised an IndexError.
        self.damaged("metrics", rows=3)
        message = "bad.h5: /metrics has 3 rows for 4 runs"
        for script in WRITERS:
            output = "out.txt" if script in ("export.py", "view.py") else "out.png"
            with self.subTest(script=script):
                self.refused(script, script_arguments(script, "bad.h5", output), message)
        self.refused("export.py", ["bad.h5", "--format", "json", "--table", "items"], message)
        # The document generators, from a results folder holding the file.
        write(os.path.join(self.directory, "doc.md"),
              "<!-- generated: bad -->\n| old |\n<!-- end generated -->\n")
        self.refused("reproduction.py", ["--results", ".", "--check", "doc.md"], message)
        self.refused("reproduction.py", ["--results", ".", "--update", "doc.md"], message)
        os.rename(os.path.join(self.directory, "bad.h5"),
                  os.path.join(self.directory, "gains_walking.h5"))
        write(os.path.join(self.directory, "walk.md"),
              "<!-- generated: gains_walking -->\n| old |\n<!-- end generated -->\n")
        self.refused("walking_report.py", ["--results", ".", "--check", "walk.md"],
                     "gains_walking.h5: /metrics has 3 rows for 4 runs")

    def test_the_package_refuses_each_disagreement_on_open(self):
        def later(rows):
            rows = rows.copy()
            rows["run"][-1] = 9
            return rows

        def swapped(rows):
            return rows[[1, 0, 2, 3]]

        def too_many_samples(rows):
            rows = rows.copy()
            rows["samples"][2] = 10 ** 6
            return rows

        cases = (("parameters", dict(rows=2), "/parameters has 2 rows for 4 runs"),
                 ("timing/wall_time", dict(rows=3), "/timing/wall_time has 3 rows for 4 runs"),
                 ("signals/motor_speed", dict(change=lambda rows: np.vstack([rows, rows[:1]])),
                  "/signals/motor_speed is 5 x 401 for 4 runs"),
                 ("signals/joint_speed", dict(rows=3), "/signals/joint_speed is 3 x 401 for 4 "
                  "runs of 401 samples"),
                 ("metrics", dict(change=swapped), "/metrics row 0 is of run 1, /runs row 0 of "
                  "run 0"),
                 ("events", dict(change=later), "/events row 7 names run 9, which the file does "
                  "not hold"),
                 ("move_metrics", dict(change=swapped), "/move_metrics row 1 names run 0"),
                 ("runs", dict(change=too_many_samples), "says run 2 recorded 1000000 samples"))
        for table, change, fragment in cases:
            with self.subTest(table=table):
                path = self.damaged(table, **change)
                with self.assertRaises(package.ResultsError) as caught:
                    package.Results(path)
                self.assertIn(fragment, str(caught.exception))
                with self.assertRaises(package.ResultsError):
                    package.open_results(path)
        with package.Results(self.results) as r:  # the undamaged file reads
            self.assertEqual(len(r.runs()), 4)


class ProgramYaml(Case):
    def test_yaml_texts_are_read_with_the_programs_number_rules(self):
        read = yaml_text.load(
            "{a: 1.5e2, b: 1e-6, c: 5.0e-04, d: 1.0e+20, e: .inf, f: -.inf, g: 5., h: .5, "
            "i: +3, j: 0, k: 0.25, l: -0e1, m: yes, n: on, o: 1:30, p: 2024-01-01, q: 0b11, "
            "r: 1_000, s: \"050\", t: ~, u: True, v: false, w: name}")
        self.assertEqual(read, {"a": 150.0, "b": 1e-6, "c": 5e-4, "d": 1e20, "e": np.inf,
                                "f": -np.inf, "g": 5.0, "h": 0.5, "i": 3, "j": 0, "k": 0.25,
                                "l": 0.0, "m": "yes", "n": "on", "o": "1:30", "p": "2024-01-01",
                                "q": "0b11", "r": "1_000", "s": "050", "t": None, "u": True,
                                "v": False, "w": "name"})
        self.assertIsInstance(read["i"], int)
        self.assertTrue(np.isnan(yaml_text.load("x: .nan")["x"]))
        # What YAML 1.1 and 1.2 read differently, and the program refuses.
        for bad, why in (("[050, 0400]", "'050' has a leading zero"),
                         ("x: -007.5", "'-007.5' has a leading zero"),
                         ("x: 0x10", "'0x10' is hexadecimal or octal"),
                         ("x: 0o17", "'0o17' is hexadecimal or octal"),
                         ("x: !!int 010", "'010' has a leading zero")):
            with self.subTest(text=bad):
                with self.assertRaises(package.ResultsError) as caught:
                    yaml_text.load(bad, "f.h5: /experiment/merged")
                self.assertIn("f.h5: /experiment/merged line 1", str(caught.exception))
                self.assertIn(why, str(caught.exception))

    def test_plot_search_takes_the_box_from_the_search_tables(self):
        # A minimisation over G_e in [50, 400]. Its merged YAML rewritten
        # with [050, 0400] (what a YAML 1.1 reader took for [40, 256]) draws
        # the same figure: the box comes from /search, as the program ran it.
        search = os.path.join(self.directory, "gains.h5")
        result = aquasim("run", experiment("searches", "fig6_5b_gains.yaml"), "-o", search, "-q",
                         "--set", "search.minimize.starts=1", "--set",
                         "search.minimize.budget=6")
        self.assertEqual(result.returncode, 0, result.stderr)
        leading = os.path.join(self.directory, "leading.h5")
        shutil.copyfile(search, leading)
        with h5py.File(leading, "r+") as f:
            merged = f["experiment/merged"][()].decode()
            self.assertIn("model.driver.error_gain: [50, 400]", merged)
            del f["experiment/merged"]
            f["experiment/merged"] = merged.replace("[50, 400]", "[050, 0400]")
        for name in ("gains", "leading"):
            done = run_script("plot_search.py", f"{name}.h5", "-o", f"{name}.png",
                              cwd=self.directory)
            self.assertEqual(done.returncode, 0, done.stderr)
        with open(os.path.join(self.directory, "gains.png"), "rb") as a, \
                open(os.path.join(self.directory, "leading.png"), "rb") as b:
            self.assertTrue(a.read() == b.read(), "the figure read the box from the YAML text")


if __name__ == "__main__":
    unittest.main()
