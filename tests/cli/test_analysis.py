"""The analysis scripts draw figures from real results files and refuse
files that are not aquasim results."""
import os
import shutil
import subprocess
import tempfile
import unittest

import h5py

from aquasim_test_support import PYTHON, SOURCE_DIR, aquasim, experiment, temp_dir

PLOT = os.path.join(SOURCE_DIR, "analysis", "plot_joint_response.py")
ANALYSIS = os.path.join(SOURCE_DIR, "analysis")


def draw(script, results, figure):
    return subprocess.run([PYTHON, os.path.join(ANALYSIS, script), results, "-o", figure],
                          capture_output=True, text=True, timeout=300)


class StudyPlots(unittest.TestCase):
    def check_png(self, path):
        with open(path, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")

    def test_metrics_and_drop_plots(self):
        directory = temp_dir(self)
        cases = [("thesis", "fig6_3", "plot_metrics.py"),
                 ("studies", "drop_height", "plot_drop_study.py"),
                 ("studies", "stiffness_damping", "plot_drop_study.py"),
                 ("studies", "omega_cross_r", "plot_droptest.py"),
                 ("studies", "integrators", "plot_work_precision.py"),
                 ("studies", "integrators_droptest", "plot_work_precision.py"),
                 ("studies", "servo_gains", "plot_drop_study.py"),
                 ("studies", "servo_crouch", "plot_droptest.py")]
        for folder, name, script in cases:
            with self.subTest(name=name):
                results = os.path.join(directory, f"{name}.h5")
                run = aquasim("run", experiment(folder, f"{name}.yaml"), "-o", results, "-q")
                self.assertIn(run.returncode, (0, 1), run.stderr)
                figure = os.path.join(directory, f"{name}.png")
                result = draw(script, results, figure)
                self.assertEqual(result.returncode, 0, result.stderr)
                self.check_png(figure)



class FigureStyle(unittest.TestCase):
    def test_runs_are_chosen_or_announced_and_vector_output_works(self):
        # tilt.yaml has 18 runs: by default 12 are drawn with a note saying
        # so; --runs draws those asked for (and refuses one not in the file);
        # .svg and .pdf outputs are vector files.
        directory = temp_dir(self)
        results = os.path.join(directory, "tilt.h5")
        run = aquasim("run", experiment("studies", "tilt.yaml"), "-o", results, "-q",
                      "--set", "stop.time=0.3")
        self.assertEqual(run.returncode, 0, run.stderr)
        script = os.path.join(ANALYSIS, "plot_droptest.py")
        default = subprocess.run([PYTHON, script, results, "-o", os.path.join(directory, "a.png")],
                                 capture_output=True, text=True, timeout=300)
        self.assertEqual(default.returncode, 0, default.stderr)
        self.assertIn("note: drawing 12 of 18 runs", default.stderr)
        chosen = subprocess.run([PYTHON, script, results, "--runs", "0,17", "-o",
                                 os.path.join(directory, "b.svg")],
                                capture_output=True, text=True, timeout=300)
        self.assertEqual(chosen.returncode, 0, chosen.stderr)
        self.assertNotIn("note:", chosen.stderr)
        with open(os.path.join(directory, "b.svg")) as f:
            svg = f.read()
        self.assertTrue(svg.startswith("<?xml"))
        # The panel titles name the swept settings by symbol, no run hashes.
        self.assertIn("initial roll", svg)
        missing = subprocess.run([PYTHON, script, results, "--runs", "18", "-o",
                                  os.path.join(directory, "c.png")],
                                 capture_output=True, text=True, timeout=300)
        self.assertEqual(missing.returncode, 1)
        self.assertIn("no run 18", missing.stderr)
        pdf = os.path.join(directory, "study.pdf")
        study = subprocess.run([PYTHON, os.path.join(ANALYSIS, "plot_drop_study.py"), results,
                                "-o", pdf], capture_output=True, text=True, timeout=300)
        self.assertEqual(study.returncode, 0, study.stderr)
        with open(pdf, "rb") as f:
            self.assertEqual(f.read(5), b"%PDF-")

    def test_symbols_and_units_of_settings_and_metrics(self):
        import sys
        sys.path.insert(0, ANALYSIS)
        from aquasim import style
        self.assertEqual(style.parameter_label("model.driver.velocity_gain"), "G_v")
        self.assertEqual(style.setting("model.driver.current_gain", 0.5), "G_i = 0.5 V/A")
        self.assertEqual(style.parameter_label("model.joints.knee1.error_gain"), "G_e (knee 1)")
        self.assertEqual(style.parameter_label("model.initial.drop_height"), "drop height [m]")
        self.assertEqual(style.metric_label("overshoot_percent", {"overshoot_percent": "%"}),
                         "overshoot [%]")
        self.assertEqual(style.metric_label("clipped_fraction", {"clipped_fraction": "1"}),
                         "fraction of ticks clipped")


class PlotJointModels(unittest.TestCase):
    def test_servo_against_springs_side_by_side(self):
        directory = temp_dir(self)
        files = []
        for name in ("servo_drop_height", "spring_damper_drops"):
            path = os.path.join(directory, f"{name}.h5")
            run = aquasim("run", experiment("studies", f"{name}.yaml"), "-o", path, "-q")
            self.assertEqual(run.returncode, 0, run.stderr)
            files.append(path)
        figure = os.path.join(directory, "joint_models.png")
        script = os.path.join(SOURCE_DIR, "analysis", "plot_joint_models.py")
        result = subprocess.run([PYTHON, script, *files, "-o", figure],
                                capture_output=True, text=True, timeout=300)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(figure, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        # A file without a drop-height sweep is refused with a message.
        bad = subprocess.run([PYTHON, script, files[0],
                              os.path.join(directory, "missing.h5"), "-o", figure],
                             capture_output=True, text=True, timeout=300)
        self.assertEqual(bad.returncode, 1)
        self.assertIn("error:", bad.stderr)


class PlotRotorInertia(unittest.TestCase):
    def test_the_rotors_against_the_inertialess_servos(self):
        # The three rotor-inertia studies of docs/reproduction.md run and are
        # drawn; with rotors the touchdown absorbs energy and the peak force
        # falls (the inertialess robot absorbs nothing: no impact).
        directory = temp_dir(self)
        files = []
        for name in ("servo_drop_height", "servo_rotor_drops", "servo_rotor_inertia"):
            path = os.path.join(directory, f"{name}.h5")
            run = aquasim("run", experiment("studies", f"{name}.yaml"), "-o", path, "-q")
            self.assertEqual(run.returncode, 0, run.stderr)
            files.append(path)
        with h5py.File(files[0]) as bare, h5py.File(files[1]) as rotors:
            self.assertNotIn("impact_energy", bare["metrics"].dtype.names)
            drop = bare["parameters"]["model.initial.drop_height"][:]
            self.assertEqual(list(drop), list(rotors["parameters"]["model.initial.drop_height"][:]))
            for run in range(1, len(drop)):  # every drop from above the ground
                fall = 500 * 9.8 * drop[run]
                self.assertGreater(rotors["metrics"]["impact_energy"][run], 0.5 * fall)
                self.assertLess(rotors["metrics"]["impact_energy"][run], fall)
                self.assertLess(rotors["metrics"]["peak_vertical_force"][run],
                                bare["metrics"]["peak_vertical_force"][run])
        figure = os.path.join(directory, "rotor_inertia.png")
        script = os.path.join(ANALYSIS, "plot_rotor_inertia.py")
        result = subprocess.run([PYTHON, script, *files, "-o", figure],
                                capture_output=True, text=True, timeout=300)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(figure, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        # The studies in the wrong places are refused with a message.
        bad = subprocess.run([PYTHON, script, files[2], files[1], files[0], "-o", figure],
                             capture_output=True, text=True, timeout=300)
        self.assertEqual(bad.returncode, 1)
        self.assertIn("error:", bad.stderr)


class PlotSearch(unittest.TestCase):
    """plot_search.py draws a bisection, a boundary across a sweep and a
    minimisation from their /search tables, and refuses a file without."""

    def draw(self, results):
        figure = os.path.join(os.path.dirname(results), "search.png")
        result = subprocess.run([PYTHON, os.path.join(ANALYSIS, "plot_search.py"), results,
                                 "-o", figure], capture_output=True, text=True, timeout=300)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(figure, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        os.remove(figure)
        return result

    def search(self, name, *settings):
        out = os.path.join(temp_dir(self), f"{name}.h5")
        run = aquasim("run", experiment("searches", f"{name}.yaml"), "-o", out, "-q",
                      *[a for s in settings for a in ("--set", s)])
        self.assertEqual(run.returncode, 0, run.stderr)
        return out

    def test_a_bisection_a_boundary_and_a_minimisation(self):
        self.draw(self.search("droptest_update_period"))
        self.draw(self.search("update_period_vs_stiffness",
                              "sweep.grid={model.joints.stiffness: [300, 900]}"))
        self.draw(self.search("fig6_5b_gains", "search.minimize.starts=2",
                              "search.minimize.budget=12"))

    def test_a_file_without_a_search_is_refused(self):
        directory = temp_dir(self)
        out = os.path.join(directory, "plain.h5")
        aquasim("run", experiment("thesis", "fig6_1_no_load.yaml"), "-o", out, "-q")
        result = subprocess.run([PYTHON, os.path.join(ANALYSIS, "plot_search.py"), out, "-o",
                                 os.path.join(directory, "x.png")],
                                capture_output=True, text=True, timeout=300)
        self.assertEqual(result.returncode, 1)
        self.assertIn("no /search tables", result.stderr)
        self.assertFalse(os.path.exists(os.path.join(directory, "x.png")))


class PlotJointResponse(unittest.TestCase):
    def test_draws_the_four_trace_view(self):
        directory = temp_dir(self)
        results = os.path.join(directory, "fig6_5b.h5")
        self.assertEqual(aquasim("run", experiment("thesis", "fig6_5b.yaml"), "-o",
                                 results).returncode, 0)
        for extra in ([], ["--thesis-scales"]):
            figure = os.path.join(directory, f"fig{len(extra)}.png")
            result = subprocess.run([PYTHON, PLOT, results, "-o", figure, *extra],
                                    capture_output=True, text=True, timeout=300)
            self.assertEqual(result.returncode, 0, result.stderr)
            with open(figure, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            self.assertGreater(os.path.getsize(figure), 20000)

    def test_refuses_a_foreign_file(self):
        directory = temp_dir(self)
        foreign = os.path.join(directory, "foreign.h5")
        with h5py.File(foreign, "w") as f:
            f["x"] = [1.0]
        result = subprocess.run([PYTHON, PLOT, foreign, "-o", os.path.join(directory, "x.png")],
                                capture_output=True, text=True, timeout=300)
        self.assertEqual(result.returncode, 1)
        self.assertIn("not an aquasim results file", result.stderr)
        self.assertFalse(os.path.exists(os.path.join(directory, "x.png")))


def drawn(test_case, module_name, *args):
    """The figure a script draws (in this process: matplotlib's objects
    instead of its file)."""
    import importlib
    import io
    import sys
    from unittest import mock
    if ANALYSIS not in sys.path:
        sys.path.insert(0, ANALYSIS)
    module = importlib.import_module(module_name)
    figures = []
    argv = [module_name + ".py", *args, "-o", os.path.join(temp_dir(test_case), "figure.png")]
    stderr = io.StringIO()
    with mock.patch.object(module, "save_figure", lambda fig, *a: figures.append(fig)), \
            mock.patch.object(sys, "argv", argv), mock.patch.object(sys, "stderr", stderr), \
            mock.patch.object(sys, "stdout", io.StringIO()):
        module.main()
    test_case.assertEqual(len(figures), 1)
    fig = figures[0]
    fig.stderr_text = stderr.getvalue()
    test_case.addCleanup(__import__("matplotlib.pyplot").pyplot.close, fig)
    fig.canvas.draw()
    return fig


def texts_outside(fig):
    """The titles, axis labels and figure texts of a drawn figure that reach
    past its edges."""
    renderer = fig.canvas.get_renderer()
    box = fig.bbox
    texts = [fig._suptitle] + list(fig.texts)
    for ax in fig.axes:
        texts += [ax.title, ax._left_title, ax._right_title, ax.xaxis.label, ax.yaxis.label]
    outside = []
    for text in texts:
        if text is None or not text.get_text() or not text.get_visible():
            continue
        extent = text.get_window_extent(renderer)
        if extent.x0 < box.x0 - 1 or extent.x1 > box.x1 + 1:
            outside.append(text.get_text())
    return outside


def suptitle(fig):
    return fig._suptitle.get_text() if fig._suptitle is not None else ""


class ReviewedFigures(unittest.TestCase):
    """A reviewer's pass over the figures (issue 38): what each title claims
    is what the run did, no title runs off the figure, no panel is empty or
    hides a line behind another, units on every axis."""

    @classmethod
    def setUpClass(cls):
        directory = tempfile.mkdtemp(prefix="aquasim-test-")
        cls.addClassCleanup(shutil.rmtree, directory)
        cls.results = {}
        for group, name, extra in (("thesis", "fig6_1_no_load", []), ("thesis", "fig6_5b", []),
                                   ("thesis", "droptest_cpp", []),
                                   ("walking", "tripod_flat", ["--set", "stop.time=6"])):
            out = os.path.join(directory, name + ".h5")
            result = aquasim("run", experiment(group, name + ".yaml"), "-o", out, "-q", *extra)
            assert result.returncode in (0, 1), result.stderr
            cls.results[name] = out

    def test_the_open_loops_title_gives_its_voltage_not_driver_gains(self):
        fig = drawn(self, "plot_joint_response", self.results["fig6_1_no_load"])
        self.assertEqual(suptitle(fig), "fig6_1_no_load: open loop, V_s = 75 V")
        closed = drawn(self, "plot_joint_response", self.results["fig6_5b"])
        self.assertEqual(suptitle(closed), "fig6_5b: G_e = 150, G_v = 5, G_i = 0.5 V/A")

    def test_a_rigid_gears_motor_and_joint_traces_are_one_line_on_two_scales(self):
        fig = drawn(self, "plot_joint_response", self.results["fig6_5b"])
        panels = [ax for ax in fig.axes if ax.get_lines()]
        self.assertEqual(len(panels), 2)  # position, speed: no twin axes
        for ax in panels:
            self.assertEqual(len(ax.get_lines()), 1)
            right = [child for child in ax.get_children()
                     if type(child).__name__ == "SecondaryAxis"]
            self.assertEqual(len(right), 1)
            self.assertIn("/ 200 [", right[0].get_ylabel())
            # The right scale is the left one divided by the gear ratio.
            self.assertAlmostEqual(right[0]._functions[0](400.0), 2.0)
        # The thesis's wrapped scales wrap the two differently: two traces.
        wrapped = drawn(self, "plot_joint_response", self.results["fig6_5b"], "--thesis-scales")
        self.assertEqual(sum(len(ax.get_lines()) for ax in wrapped.axes), 4)

    def test_a_single_runs_metrics_fill_their_figure(self):
        fig = drawn(self, "plot_metrics", self.results["fig6_5b"])
        self.assertEqual(len(fig.axes), 3)
        self.assertLess(fig.get_figheight(), 5)
        self.assertIn("driver clipped 50.6 % of the time", suptitle(fig))
        overshoot = fig.axes[0]
        self.assertIn("no overshoot: 0 in every move", [t.get_text() for t in overshoot.texts])
        for ax in fig.axes[1:]:
            self.assertGreater(max(p.get_height() for p in ax.patches), 1.0)

    def test_a_failed_runs_message_stays_inside_the_figure(self):
        fig = drawn(self, "plot_droptest", self.results["droptest_cpp"])
        titles = [ax.get_title() for ax in fig.axes if ax.get_title()]
        self.assertEqual(len(titles), 1)
        self.assertIn("foot out of reach", titles[0])
        self.assertEqual(texts_outside(fig), [])

    def test_a_walks_panels_each_have_one_unit_and_the_figure_a_page_shape(self):
        fig = drawn(self, "plot_walk", self.results["tripod_flat"])
        self.assertLessEqual(fig.get_figwidth() / fig.get_figheight(), 2.5)
        labels = [ax.get_ylabel() for ax in fig.axes]
        self.assertIn("body height - start [mm]", labels)
        self.assertIn("body attitude [deg]", labels)
        self.assertFalse([label for label in labels if "0.01 deg" in label])
        self.assertEqual(texts_outside(fig), [])


class RunsSelection(unittest.TestCase):
    """Every figure script draws exactly the runs --runs lists and names on
    stderr those it leaves out; a search's figure, drawn from all its
    evaluations, refuses it."""

    @classmethod
    def setUpClass(cls):
        directory = tempfile.mkdtemp(prefix="aquasim-test-")
        cls.addClassCleanup(shutil.rmtree, directory)
        cls.results = {}
        for group, name in (("studies", "drop_height"), ("thesis", "error_gain"),
                            ("studies", "integrators")):
            out = os.path.join(directory, name + ".h5")
            result = aquasim("run", experiment(group, name + ".yaml"), "-o", out, "-q")
            assert result.returncode in (0, 1), result.stderr
            cls.results[name] = out
        with h5py.File(cls.results["error_gain"], "r") as f:
            cls.error_gains = list(f["parameters"]["model.driver.error_gain"][:])

    def test_a_drop_studys_lines_have_the_chosen_runs_points(self):
        fig = drawn(self, "plot_drop_study", self.results["drop_height"], "--runs", "0,2-3")
        for ax in fig.axes:
            self.assertEqual(len(ax.get_lines()[0].get_xdata()), 3)
        self.assertIn("note: drawing 3 of 11 runs (--runs); left out: 1, 4-10", fig.stderr_text)
        self.assertIn("(runs 0, 2-3 of 11)", suptitle(fig))

    def test_a_joint_studys_metrics_have_the_chosen_runs_points(self):
        fig = drawn(self, "plot_metrics", self.results["error_gain"], "--runs", "1,5")
        first = fig.axes[0].get_lines()[0]
        self.assertEqual(sorted(first.get_xdata()), sorted(self.error_gains[i] for i in (1, 5)))
        for line in fig.axes[4].get_lines():  # overshoot per move, a line a move
            self.assertLessEqual(len(line.get_xdata()), 2)
        self.assertIn("left out: 0, 2-4, 6", fig.stderr_text)

    def test_a_work_precision_diagram_draws_the_chosen_runs_against_the_reference(self):
        fig = drawn(self, "plot_work_precision", self.results["integrators"], "--runs", "0,5")
        points = sum(len(line.get_xdata()) for line in fig.axes[0].get_lines()
                     if line.get_linestyle() != "None")
        self.assertEqual(points, 2)
        self.assertIn("left out: 1-4, 6-8", fig.stderr_text)

    def test_run_by_run_figures_draw_the_chosen_runs(self):
        fig = drawn(self, "plot_joint_response", self.results["error_gain"], "--runs", "2-3")
        titles = [ax.get_title() for ax in fig.axes if ax.get_title()]
        self.assertEqual(len(titles), 2)
        self.assertTrue(all("G_e" in title for title in titles), titles)
        fig = drawn(self, "plot_droptest", self.results["drop_height"], "--runs", "4")
        self.assertEqual(len(fig.axes), 3)

    def test_a_run_not_in_the_file_and_a_search_are_refused(self):
        figure = os.path.join(temp_dir(self), "x.png")
        missing = subprocess.run([PYTHON, os.path.join(ANALYSIS, "plot_drop_study.py"),
                                  self.results["drop_height"], "-o", figure, "--runs", "11"],
                                 capture_output=True, text=True, timeout=300)
        self.assertEqual(missing.returncode, 1)
        self.assertIn("no run 11 in the file (runs 0-10)", missing.stderr)
        search = subprocess.run([PYTHON, os.path.join(ANALYSIS, "plot_search.py"),
                                 self.results["drop_height"], "-o", figure, "--runs", "1"],
                                capture_output=True, text=True, timeout=300)
        self.assertEqual(search.returncode, 2)
        self.assertIn("a search's figure draws every evaluation", search.stderr)
        self.assertFalse(os.path.exists(figure))


if __name__ == "__main__":
    unittest.main()
