"""The analysis scripts draw figures from real results files and refuse
files that are not aquasim results."""
import os
import subprocess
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


if __name__ == "__main__":
    unittest.main()
