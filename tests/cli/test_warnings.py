"""A run's warnings reach every reader (issue 31): the /runs `warnings`
column (what a run that ended did that its numbers should be read with) is
given by the package (aquasim.warnings, warnings_by_run, Results.warnings,
the runs() column), written by export.py, marked in every figure that draws
runs ("⚠ warning (KINDS)" in a title, a ring in summary plots, the texts in
the footnote and on stderr), carried by the replay page's data, and marked
⚠N with a footnote in the generated tables of docs/walking.md and
docs/reproduction.md. Files of aquasim versions before warnings (no such
column) read as having none. The runs are the program's own (servo_crouch
clips, slope.yaml's 35° run overflows a counter); where an experiment has no
warnings to give (the joint-actuator bench), a copy of its file is given
some, as the program writes them."""
import csv
import io
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest
from unittest import mock

import h5py
import numpy as np

from aquasim_test_support import PYTHON, SOURCE_DIR, aquasim, experiment, temp_dir

ANALYSIS = os.path.join(SOURCE_DIR, "analysis")
sys.path.insert(0, ANALYSIS)  # the package and the scripts, as the scripts see them
import aquasim as package  # noqa: E402

CLIPPING = "clipping: the drivers were at their 75 V clip in"
OVERFLOW = "counter overflow: 1 pulse counters ran out of range"
# Warnings as the program writes them, for files whose runs have none.
GIVEN = ("clipping: the drivers were at their 75 V clip in 2.58 % of their updates "
         "(more than 1 %); energy balance: 3 J of the 500 J the drivers delivered over "
         "the run went to none of its lines")
SWEEP = ("model: {type: joint_actuator}\n"
         "command: {type: move_list, moves_rev: [0.25, -0.25]}\n"
         "stop: {time: 6}\n"
         "sweep:\n  grid:\n    model.driver.velocity_gain: [3, 5, 7]\n")


def rewrite_runs(path, change):
    """Replaces /runs by change(its rows) (keeping its attributes)."""
    with h5py.File(path, "r+") as f:
        rows = f["runs"][()]
        attrs = dict(f["runs"].attrs)
        del f["runs"]
        f["runs"] = change(rows)
        for key, value in attrs.items():
            f["runs"].attrs[key] = value


def with_warnings(source, target, given):
    """A copy of `source` whose runs (rows) in `given` have those warnings."""
    shutil.copyfile(source, target)

    def change(rows):
        rows = rows.copy()
        for row, line in given.items():
            rows["warnings"][row] = line.encode()
        return rows
    rewrite_runs(target, change)
    return target


def without_warnings_column(source, target, replacement=None):
    """A copy of `source` as aquasim wrote it before warnings: /runs without
    the column (or, with `replacement`, the column as that dtype)."""
    shutil.copyfile(source, target)

    def change(rows):
        names = [n for n in rows.dtype.names if n != "warnings"]
        fields = [(n, rows.dtype[n]) for n in names]
        if replacement is not None:
            fields.insert(names.index("message") + 1, ("warnings", replacement))
        out = np.zeros(rows.shape, dtype=fields)
        for name in names:
            out[name] = rows[name]
        return out
    rewrite_runs(target, change)
    return target


def run_script(script, *args, cwd=None, env=None):
    return subprocess.run([PYTHON, os.path.join(ANALYSIS, script), *args], capture_output=True,
                          text=True, timeout=300, cwd=cwd, env=env)


def notes(stderr):
    """The warning notes a figure script printed: [(run, text)]."""
    return re.findall(r"^note: (.+?) has a warning: (.+)$", stderr, re.M)


def footnote_of(fig):
    """The figure's footnote of warnings (a text of the figure), or None."""
    return next((t for t in fig.texts if t.get_text().startswith("⚠")), None)


class Warnings(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        holder = tempfile.TemporaryDirectory(prefix="aquasim-test-")
        cls.addClassCleanup(holder.cleanup)
        folder = holder.name
        cls.folder = folder

        def run(name, *args, ok=(0,)):
            path = os.path.join(folder, name)
            done = aquasim("run", *args, "-o", path, "-q", "-j", "2")
            assert done.returncode in ok, done.stderr
            return path
        # One run whose drivers clip (0.4 s), the slope walks (run 7 fails
        # and warns of a counter overflow; 2 s), a joint-actuator sweep, a
        # servo drop study and a spring-damper one, cut short.
        cls.crouch = run("crouch.h5", experiment("studies", "servo_crouch.yaml"))
        cls.slope = run("slope.h5", experiment("walking", "slope.yaml"), ok=(1,))
        sweep_yaml = os.path.join(folder, "sweep.yaml")
        with open(sweep_yaml, "w") as f:
            f.write(SWEEP)
        cls.sweep = with_warnings(run("sweep_plain.h5", sweep_yaml),
                                  os.path.join(folder, "sweep.h5"), {1: GIVEN})
        cls.drops = with_warnings(
            run("drops_plain.h5", experiment("studies", "servo_drop_height.yaml"),
                "--set", "stop.time=0.3"), os.path.join(folder, "drops.h5"), {2: GIVEN})
        cls.springs = run("springs.h5", experiment("studies", "spring_damper_drops.yaml"),
                          "--set", "stop.time=0.3")
        cls.rotor_drops = run("rotor_drops.h5", experiment("studies", "servo_rotor_drops.yaml"),
                              "--set", "stop.time=0.3")
        cls.rotor_sweep = run("rotor_sweep.h5",
                              experiment("studies", "servo_rotor_inertia.yaml"),
                              "--set", "stop.time=0.3")
        cls.search = with_warnings(
            run("search_plain.h5", experiment("searches", "error_gain_no_overshoot.yaml")),
            os.path.join(folder, "search.h5"), {3: GIVEN})
        # Cut to 1 s the integrator study's runs are incomplete (exit 1).
        cls.integrators = with_warnings(
            run("integrators_plain.h5", experiment("studies", "integrators.yaml"),
                "--set", "stop.time=1", ok=(1,)), os.path.join(folder, "integrators.h5"),
            {5: GIVEN})
        cls.env = dict(os.environ, AQUASIM_VIEWER_JS=os.path.join(folder, "viewer.js"))
        with open(cls.env["AQUASIM_VIEWER_JS"], "w") as f:
            f.write("/* viewer */\n")

    def setUp(self):
        self.directory = temp_dir(self)

    def script(self, script, *args, code=0):
        done = run_script(script, *args, cwd=self.directory, env=self.env)
        self.assertEqual(done.returncode, code, done.stderr)
        self.assertNotIn("Traceback", done.stderr)
        return done

    # The package.

    def test_the_package_gives_each_runs_warnings(self):
        with h5py.File(self.crouch) as f:
            column = f["runs"]["warnings"][0].decode()
        self.assertIn(CLIPPING, column)
        with package.Results(self.crouch) as r:
            self.assertEqual(r.warnings(0), [column])
            self.assertEqual(r.warnings(), {0: [column]})
            runs = r.runs()
            self.assertEqual(runs.loc[0, "warnings"], column)
            self.assertEqual(list(runs.columns[:4]), ["id", "status", "message", "warnings"])
        with package.Results(self.slope) as r:
            by_run = r.warnings()
            self.assertEqual(list(by_run), list(range(8)))
            self.assertEqual([run for run, texts in by_run.items() if texts], [7])
            self.assertIn(OVERFLOW, by_run[7])
            self.assertEqual(r.runs().loc[7, "status"], "failed")
        with package.open_results(self.sweep) as f:
            # Several warnings, split where the program joined them.
            self.assertEqual(package.warnings(f, 1), GIVEN.split("; "))
            self.assertEqual(package.warnings(f, 0), [])
            self.assertEqual(package.warnings_by_run(f), {0: [], 1: GIVEN.split("; "), 2: []})
            with self.assertRaises(package.ResultsError) as caught:
                package.warnings(f, 9)
            self.assertIn("no run 9 in the file (runs 0-2)", str(caught.exception))
            # runs() keeps its four fields for existing callers.
            self.assertEqual([len(row) for row in package.runs(f)], [4, 4, 4])

    def test_files_without_the_column_read_as_no_warnings(self):
        old = without_warnings_column(self.crouch, os.path.join(self.directory, "old.h5"))
        with package.Results(old) as r:
            self.assertEqual(r.warnings(0), [])
            self.assertEqual(r.warnings(), {0: []})
            runs = r.runs()
            self.assertEqual(list(runs["warnings"]), [""])
            self.assertEqual(list(runs.columns[:4]), ["id", "status", "message", "warnings"])
        with package.open_results(old) as f:
            self.assertEqual(package.warnings(f, 0), [])
        exported = self.script("export.py", old).stdout
        self.assertEqual([row["warnings"] for row in csv.DictReader(io.StringIO(exported))], [""])
        done = self.script("plot_droptest.py", old, "-o", "old.png")
        self.assertEqual(notes(done.stderr), [])
        self.assertNotIn("⚠", done.stderr)
        # A warnings column that is not text is a damaged file.
        bad = without_warnings_column(self.crouch, os.path.join(self.directory, "bad.h5"),
                                      replacement="<i4")
        with self.assertRaises(package.ResultsError) as caught:
            package.Results(bad)
        self.assertIn("/runs' 'warnings' column is not text", str(caught.exception))
        done = self.script("export.py", bad, code=1)
        self.assertIn("bad.h5: /runs' 'warnings' column is not text (corrupted)", done.stderr)

    # export.py

    def test_export_writes_the_warnings(self):
        with package.Results(self.slope) as r:
            expected = list(r.runs()["warnings"])
        self.assertIn(OVERFLOW, expected[7])
        rows = list(csv.DictReader(io.StringIO(self.script("export.py", self.slope).stdout)))
        self.assertEqual([row["warnings"] for row in rows], expected)
        self.script("export.py", self.sweep, "--format", "json", "-o", "runs.json")
        with open(os.path.join(self.directory, "runs.json")) as f:
            document = json.load(f)
        self.assertEqual([row["warnings"] for row in document["rows"]], ["", GIVEN, ""])

    # The figures.

    def notes_of(self, cases):
        for script, inputs, expected in cases:
            with self.subTest(script=script):
                done = self.script(script, *inputs, "-o", "figure.png")
                self.assertEqual(notes(done.stderr), expected)

    def test_the_plots_of_runs_note_their_warned_runs(self):
        with package.Results(self.crouch) as r:
            crouch_only = [("run 0", line) for line in r.warnings(0)]
        given = GIVEN.split("; ")
        # (plot_walk.py's are checked below, in its figure.)
        self.notes_of([
            ("plot_droptest.py", [self.crouch], crouch_only),
            ("plot_joint_response.py", [self.sweep], [("run 1 (G_v = 5)", g) for g in given]),
        ])
        # (Files without warnings have no notes:
        # test_files_without_the_column_read_as_no_warnings.)

    def test_the_summary_plots_ring_and_note_their_warned_runs(self):
        import matplotlib.pyplot as plt
        given = GIVEN.split("; ")
        cases = [
            ("plot_metrics.py", [self.sweep], [("run 1 (G_v = 5)", g) for g in given]),
            ("plot_drop_study.py", [self.drops],
             [("run 2 (drop height = 0.2 m)", g) for g in given]),
            ("plot_joint_models.py", [self.drops, self.springs],
             [("servo_drop_height run 2 (drop height = 0.2 m)", g) for g in given]),
            ("plot_rotor_inertia.py", [self.drops, self.rotor_drops, self.rotor_sweep],
             [("servo_drop_height run 2 (drop height = 0.2 m)", g) for g in given]),
            ("plot_search.py", [self.search], [("run 3 (G_e = 175)", g) for g in given]),
            ("plot_work_precision.py", [self.integrators],
             [("run 5 (cvode rtol 1.0e-06)", g) for g in given]),
        ]
        # In this process (the scripts' command lines are those above):
        # each prints the notes, rings the runs' points and has the footnote.
        for script, inputs, expected in cases:
            with self.subTest(script=script):
                fig, stderr = self.drawn(script[:-3], *inputs)
                self.assertEqual(notes(stderr), expected)
                rings = [line for ax in fig.axes for line in ax.get_lines()
                         if line.get_marker() == "o" and line.get_markerfacecolor() == "none"]
                self.assertTrue(rings, "no ring around the warned run's points")
                footnote = footnote_of(fig).get_text()
                for who, line in expected:
                    self.assertIn(f"{who}: {line}", footnote)
                plt.close(fig)

    def drawn(self, module_name, *args):
        """The figure a script draws (in this process, matplotlib's objects
        instead of its file) and its stderr."""
        import importlib
        module = importlib.import_module(module_name)
        figures = []
        stderr = io.StringIO()
        argv = [module_name + ".py", *args, "-o", os.path.join(self.directory, "figure.png")]
        with mock.patch.object(module, "save_figure", lambda fig, *a: figures.append(fig)), \
                mock.patch.object(sys, "argv", argv), mock.patch.object(sys, "stderr", stderr), \
                mock.patch.object(sys, "stdout", io.StringIO()):
            module.main()
        self.assertEqual(len(figures), 1)
        return figures[0], stderr.getvalue()

    def test_a_warned_run_is_marked_in_its_title_and_the_footnote(self):
        import matplotlib.pyplot as plt
        fig, stderr = self.drawn("plot_walk", self.slope, "--max-runs", "2")  # runs 0 and 7
        self.assertEqual(notes(stderr), [("run 7 (slope = 35 deg)", OVERFLOW)])
        # (A long title wraps to the figure's width.)
        titles = [ax.get_title(loc="left").replace("\n", " ") for ax in fig.axes]
        marked = [t for t in titles if "⚠" in t]
        self.assertEqual(len(marked), 1, titles)
        self.assertTrue(marked[0].startswith("angle_deg = 35 - run 7: failed"), marked[0])
        self.assertTrue(marked[0].endswith("⚠ warning (counter overflow)"), marked[0])
        footnote = footnote_of(fig).get_text()
        self.assertIn("⚠ 1 run with warnings", footnote)
        self.assertIn(f"run 7 (slope = 35 deg): {OVERFLOW}", footnote)
        # The footnote sits below the panels, inside the figure, and the
        # marked title within it (nothing clipped).
        fig.canvas.draw()
        renderer = fig.canvas.get_renderer()
        box = footnote_of(fig).get_window_extent(renderer)
        figure_box = fig.bbox
        self.assertGreaterEqual(box.x0, figure_box.x0)
        self.assertLessEqual(box.x1, figure_box.x1)
        self.assertGreaterEqual(box.y0, figure_box.y0)
        lowest_panel = min(ax.get_tightbbox(renderer).y0 for ax in fig.axes)
        self.assertLessEqual(box.y1, lowest_panel + 1)
        title = next(ax for ax in fig.axes if "⚠" in ax.get_title(loc="left"))
        title_box = title._left_title.get_window_extent(renderer)
        self.assertLessEqual(title_box.x1, figure_box.x1)
        plt.close(fig)
        # A warned run left out is named (plot_walk.py honours --runs).
        fig, stderr = self.drawn("plot_walk", self.slope, "--runs", "0,3")
        self.assertEqual(notes(stderr), [])
        self.assertIn("note: runs with warnings not drawn here: 7 (--runs to draw them", stderr)
        self.assertIn("runs with warnings not drawn here: 7", footnote_of(fig).get_text())
        self.assertEqual(len(fig.axes), 2 * 6)  # two runs, two rows of three panels
        plt.close(fig)
        # A summary plot rings the warned run's points, named in the legend.
        fig, _ = self.drawn("plot_metrics", self.sweep)
        for ax in fig.axes[:4]:
            legend = ax.get_legend()
            self.assertIsNotNone(legend, ax.get_title())
            self.assertIn("⚠ warning (note below)", [t.get_text() for t in legend.get_texts()])
            rings = [line for line in ax.get_lines() if line.get_label().startswith("⚠")]
            self.assertEqual(len(rings), 1)
            self.assertEqual(list(rings[0].get_xdata()), [5.0])  # run 1, G_v = 5
        self.assertIn("run 1 (G_v = 5): energy balance: 3 J", footnote_of(fig).get_text())
        plt.close(fig)
        # Without warnings, no footnote.
        fig, stderr = self.drawn("plot_droptest", without_warnings_column(
            self.crouch, os.path.join(self.directory, "old.h5")))
        self.assertIsNone(footnote_of(fig))
        self.assertNotIn("⚠", " ".join(ax.get_title() for ax in fig.axes))
        plt.close(fig)

    # The replay page's data.

    def test_the_replay_data_carries_the_warnings(self):
        self.script("view.py", self.slope, "--runs", "6,7", "-o", "view.html")
        with open(os.path.join(self.directory, "view.html"), encoding="utf-8") as f:
            page = f.read()
        data = re.search(r'<script type="application/json" id="aquasim-replay">(.*?)</script>',
                         page, re.S).group(1)
        runs = json.loads(data)["runs"]
        self.assertEqual([r["index"] for r in runs], [6, 7])
        self.assertEqual(runs[0]["warnings"], [])
        self.assertIn(OVERFLOW, runs[1]["warnings"])

    # The generated tables.

    def test_the_walking_tables_mark_warned_runs_with_footnotes(self):
        results = os.path.join(self.directory, "walking")
        os.mkdir(results)
        shutil.copyfile(self.slope, os.path.join(results, "slope.h5"))
        doc = os.path.join(self.directory, "walking.md")
        with open(doc, "w") as f:
            f.write("# Walks\n\n<!-- generated: slope -->\n| old |\n<!-- end generated -->\n")
        self.script("walking_report.py", "--results", results, "--update", doc)
        with open(doc, encoding="utf-8") as f:
            text = f.read()
        rows = [line for line in text.splitlines() if line.startswith("| ")]
        self.assertEqual(len(rows), 10)  # the header, its rule and the eight slopes
        self.assertEqual([r for r in rows if "⚠" in r],
                         [r for r in rows if r.startswith("| 35 |")])
        self.assertIn("| 35 | failed ⚠1: at t = 29.046 s: leg 1:", text)
        self.assertIn(f"\n- ⚠1 run 7 (slope 35 deg) warns: {OVERFLOW}\n<!-- end generated -->",
                      text)
        self.script("walking_report.py", "--results", results, "--check", doc)
        # Written before warnings: the same table without marks.
        without_warnings_column(self.slope, os.path.join(results, "slope.h5"))
        done = self.script("walking_report.py", "--results", results, "--check", doc, code=1)
        self.assertIn("out of date: slope", done.stderr)
        self.script("walking_report.py", "--results", results, "--update", doc)
        with open(doc, encoding="utf-8") as f:
            self.assertNotIn("⚠", f.read())

    def test_the_reproduction_tables_mark_warned_runs_with_footnotes(self):
        results = os.path.join(self.directory, "results")
        os.mkdir(results)
        shutil.copyfile(self.sweep, os.path.join(results, "sweep.h5"))
        shutil.copyfile(self.crouch, os.path.join(results, "droptest_crouch.h5"))
        doc = os.path.join(self.directory, "reproduction.md")
        with open(doc, "w") as f:
            f.write("<!-- generated: sweep -->\n<!-- end generated -->\n\n"
                    "<!-- generated: droptest_crouch -->\n<!-- end generated -->\n")
        self.script("reproduction.py", "--results", results, "--update", doc)
        with open(doc, encoding="utf-8") as f:
            text = f.read()
        sweep, drop = text.split("<!-- generated: droptest_crouch -->")
        marked = [line for line in sweep.splitlines() if "⚠" in line]
        self.assertEqual(marked[0][:14], "| 5 | ok ⚠1 | ")
        self.assertEqual(marked[1], f"- ⚠1 run 1 (G_v = 5) warns: {GIVEN}")
        self.assertEqual(len(marked), 2)
        self.assertIn("| ok ⚠1 | - |", drop)
        self.assertRegex(drop, r"\n- ⚠1 run 0 warns: " + re.escape(CLIPPING) + r" [\d.]+ % of "
                         r"their updates \(more than 1 %\)\n<!-- end generated -->")
        self.script("reproduction.py", "--results", results, "--check", doc)


if __name__ == "__main__":
    unittest.main()
