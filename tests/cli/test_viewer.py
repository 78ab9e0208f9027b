"""The 3D replay (analysis/view.py and viewer/) in a real browser: pages of
drop tests, walks and rough ground opened in headless Chromium and checked
through the page's test API (window.aquasimReplay) against the results file
itself: the drawn feet are the recorded foot positions (the page draws them
from the joint angles through the forward kinematics; 1e-6 m, where float64
kinematics agree to ~1e-15 m), foot colours and the timeline's marks follow
the events table, the controls move the time, screenshots show the robot
(pixels decoded here, against the background and against the scene without
the robot), nothing is fetched; and the refusals."""
import json
import os
import subprocess
import unittest

import h5py
import numpy as np

from aquasim_test_support import PYTHON, SOURCE_DIR, aquasim, experiment, temp_dir

VIEW = os.path.join(SOURCE_DIR, "analysis", "view.py")
PROBE = os.path.join(SOURCE_DIR, "viewer", "tools", "probe.mjs")
FOOT_TOLERANCE = 1e-6  # [m], the issue's; the kinematics agree to ~1e-15 m
PINNED, FREE = 0x00A651, 0xB8B8B8  # scene.js CONTACT_COLOURS
BACKGROUND = (0xEE, 0xF2, 0xF6)  # main.js BACKGROUND
CONTACT_EVENTS = {"touchdown": True, "release": False, "lift_off": False}


def view(results, page, *args, cwd=None):
    return subprocess.run([PYTHON, VIEW, results, "-o", page, *args], capture_output=True,
                          text=True, timeout=300, cwd=cwd)


def run_probe(test, page, plan, width=1280, height=900, virtual_clock=False):
    """Runs the plan's steps on the page: the steps' results and the
    problems the page reported (errors, fetches)."""
    plan_file = page + ".plan.json"
    with open(plan_file, "w") as f:
        json.dump(plan, f)
    clock = ["--virtual-clock"] if virtual_clock else []
    done = subprocess.run(["node", PROBE, page, plan_file, "--width", str(width), "--height",
                           str(height), *clock], capture_output=True, text=True, timeout=600)
    test.assertEqual(done.returncode, 0, done.stderr)
    out = json.loads(done.stdout)
    return out["results"][1:], out["problems"]


def probe(test, page, plan, width=1280, height=900, virtual_clock=False):
    """Runs the plan's steps on the page; the steps' results."""
    results, problems = run_probe(test, page, plan, width, height, virtual_clock)
    test.assertEqual(problems, [], "the page reported errors or fetched something")
    return results


def recorded(f, run):
    n = int(f["runs"]["samples"][run])
    feet = np.stack([np.stack([f["signals"][f"leg{leg}_foot_{a}"][run, :n] for a in "xyz"], -1)
                     for leg in range(1, 7)], 1)  # [sample, leg, xyz]
    time = f["time"][:n]
    return time, feet


def contact_from_events(f, run, times):
    """Each leg's contact at each time, replaying the events table (an
    event at a sample's time is in effect at that sample)."""
    events = [e for e in f["events"][:] if int(e["run"]) == run]
    state = np.zeros((len(times), 6), dtype=bool)
    for k, t in enumerate(times):
        legs = [False] * 6
        for e in events:
            kind = e["kind"].decode()
            if e["time"] <= t + 1e-12 and kind in CONTACT_EVENTS:
                legs[int(e["index"]) - 1] = CONTACT_EVENTS[kind]
        state[k] = legs
    return state


class ViewerCase(unittest.TestCase):
    def make(self, folder, name, *settings, runs=None, extra=()):
        directory = temp_dir(self)
        results = os.path.join(directory, f"{name}.h5")
        sets = [a for s in settings for a in ("--set", s)]
        done = aquasim("run", experiment(folder, f"{name}.yaml"), "-o", results, "-q", *sets)
        self.assertIn(done.returncode, (0, 1), done.stderr)
        page = os.path.join(directory, f"{name}.html")
        which = ["--runs", runs] if runs else []
        made = view(results, page, *which, *extra)
        self.assertEqual(made.returncode, 0, made.stderr)
        return results, page

    def check_feet_and_colours(self, results, page, runs, every=1):
        """Every `every`-th sample of each shown run: drawn feet, colours."""
        with h5py.File(results, "r") as f:
            plan, expected = [], []
            for position, run in enumerate(runs):
                time, feet = recorded(f, run)
                failed = f["runs"]["status"][run] != b"ok"
                keep = np.arange(0, len(time) - (1 if failed else 0), every)  # a failed run's
                # last sample is the state that failed (its angles not solved)
                plan.append({"call": "sample", "args": [position, time[keep].tolist()]})
                expected.append((time[keep], feet[keep], contact_from_events(f, run, time[keep]),
                                 f["signals"]["leg1_contact"][run, keep]))
        answers = probe(self, page, plan)
        for (time, feet, contact, _), drawn in zip(expected, answers):
            got = np.array([d["feet"] for d in drawn])
            self.assertEqual(got.shape, feet.shape)
            worst = np.max(np.abs(got - feet))
            self.assertLess(worst, FOOT_TOLERANCE, f"drawn feet off by {worst} m")
            colours = np.array([d["colours"] for d in drawn])
            self.assertTrue(np.all(colours == np.where(contact, PINNED, FREE)),
                            "foot colours differ from the events' contacts")
            np.testing.assert_array_equal([d["time"] for d in drawn], time)
        return answers


class FeetAndContacts(ViewerCase):
    def test_tilted_drops_side_by_side(self):
        # Two tilted drops (the Lisp prototype's 10 ms update) with releases
        # and re-touchdowns; every sample of both runs.
        results, page = self.make("studies", "tilt", "stop.time=4", "output.sample_period=0.01",
                                  runs="16,17")
        answers = self.check_feet_and_colours(results, page, [16, 17])
        # A footprint for every touchdown so far: at the end, one per
        # stretch of the recorded contact signals.
        with h5py.File(results, "r") as f:
            for position, run in enumerate([16, 17]):
                n = int(f["runs"]["samples"][run])
                contact = np.stack([f["signals"][f"leg{m}_contact"][run, :n] for m in
                                    range(1, 7)]) > 0.5
                stretches = int(contact[:, 0].sum() + (contact[:, 1:] & ~contact[:, :-1]).sum())
                self.assertGreaterEqual(stretches, 6)
                self.assertEqual(answers[position][-1]["footprints"], stretches)

    def test_tripod_walk_lifts_and_sets_down_feet(self):
        results, page = self.make("walking", "tripod_flat", "stop.time=6")
        answers = self.check_feet_and_colours(results, page, [0], every=2)
        colours = np.array([a["colours"] for a in answers[0]])
        self.assertTrue(np.any(colours == FREE) and np.any(colours == PINNED))

    def test_failed_cpp_droptest(self):
        # The C++ listing's 50 ms update fails at 1.95 s: the page shows the
        # run up to its failure and says it failed.
        results, page = self.make("thesis", "droptest_cpp")
        self.check_feet_and_colours(results, page, [0])
        status = probe(self, page, [{"eval": "document.querySelector('.failed').textContent"},
                                    {"eval": "document.querySelectorAll('.warned').length"}])
        self.assertEqual(status, ["failed", 0])  # and no warnings

    def test_a_run_with_warnings_is_marked(self):
        # The crouch's drivers sit at their clip (issue 31): the run's key
        # says "⚠ warning", its warnings' texts the tooltip.
        results, page = self.make("studies", "servo_crouch")
        with h5py.File(results, "r") as f:
            warnings = f["runs"]["warnings"][0].decode()
        self.assertIn("clipping:", warnings)
        mark = probe(self, page, [{"eval": "[...document.querySelectorAll('.run-key .warned')]"
                                           ".map((e) => [e.textContent, e.title])"}])
        self.assertEqual(mark, [[["⚠ warning", warnings]]])

    def test_rough_ground_is_the_runs_terrain(self):
        # The height map is read from the experiment's folder; the drawn
        # surface under every pinned foot is the foot's height (bilinear on
        # the map's own samples, stored as float32: 1e-6 m).
        folder = experiment("walking")
        results, page = self.make("walking", "rough_terrain", "stop.time=8",
                                  extra=["--experiment-dir", folder])
        with h5py.File(results, "r") as f:
            time, feet = recorded(f, 0)
            contact = np.stack([f["signals"][f"leg{n}_contact"][0, :len(time)] for n in
                                range(1, 7)], 1) > 0.5
        pinned = feet[contact]
        plan = [{"eval": "(" + json.dumps(pinned[:, :2].tolist()) +
                 ").map(([x, y]) => window.aquasimReplay.groundHeight(0, x, y))"}]
        heights = np.array(probe(self, page, plan)[0])
        self.assertLess(np.max(np.abs(heights + pinned[:, 2])), 1e-6)
        self.assertGreater(np.ptp(pinned[:, 2]), 0.005, "the feet stood on flat ground")
        self.check_feet_and_colours(results, page, [0], every=4)
        # Without the experiment's folder the map is not found: refused.
        moved = view(results, page + ".2.html", cwd=temp_dir(self))
        self.assertEqual(moved.returncode, 1)
        self.assertIn("terrain/rough.csv", moved.stderr)
        self.assertIn("--experiment-dir", moved.stderr)


class MarksControlsPixels(ViewerCase):
    def test_event_marks_match_the_events_table(self):
        results, page = self.make("walking", "tripod_flat", "stop.time=6")
        marks = probe(self, page, [{"call": "eventMarks"}])[0]
        with h5py.File(results, "r") as f:
            kinds = {"touchdown", "release", "lift_off", "counter_overflow", "touchdown_off_plan"}
            expected = sorted((float(e["time"]), e["kind"].decode(), int(e["index"]))
                              for e in f["events"][:] if e["kind"].decode() in kinds)
        drawn = sorted((m["time"], m["kind"], m["leg"]) for m in marks)
        self.assertEqual(drawn, expected)
        self.assertIn("lift_off", {m["kind"] for m in marks})
        lefts = [m["left"] for m in sorted(marks, key=lambda m: m["time"])]
        self.assertEqual(lefts, sorted(lefts), "marks out of time order on the timeline")

    def test_controls_change_the_time(self):
        # On the virtual clock, paused: time moves only by run_for, so a
        # virtual second of play is exactly a second of replay at 1x and
        # four at 4x, however slow the machine or the clicks.
        results, page = self.make("thesis", "droptest_lisp")
        r = probe(self, page, [
            {"call": "time"}, {"clock": "pause"},
            {"click": "#play"}, {"run_for": 1000}, {"click": "#play"}, {"call": "time"},
            {"select": ["#speed", "4"]}, {"call": "speed"},
            {"click": "#play"}, {"run_for": 1000}, {"click": "#play"}, {"call": "time"},
            {"slider": 12.5}, {"call": "playing"},
            {"call": "cameraPosition"}, {"click": "[data-camera=top]"}, {"call": "cameraPosition"},
            {"press": "ArrowRight"}, {"press": "ArrowRight"}, {"press": "ArrowLeft"},
            {"call": "setTime", "args": [3.005]}, {"press": "ArrowLeft"}, {"press": "End"},
            {"press": "Home"}, {"press": " "}, {"call": "playing"},
            # Playing (at 4x), the slider moves the replay and play goes on
            # from there; a change of speed keeps the time reached.
            {"slider": 10.0}, {"run_for": 500}, {"call": "setSpeed", "args": [0.5]},
            {"run_for": 2000}, {"call": "pause"}, {"call": "time"},
        ], virtual_clock=True)
        start, after_1x, speed, after_4x, slid, playing, before, top = (
            r[0], r[5], r[7], r[11], r[12], r[13], r[14], r[16])
        self.assertEqual(start, 0.0)
        self.assertEqual(after_1x, 1.0)
        self.assertEqual(speed, 4)
        self.assertEqual(after_4x, 5.0)
        self.assertAlmostEqual(slid, 12.5)
        self.assertFalse(playing)
        self.assertGreater(top[1], before[1], "the top view is not above")
        # The keys step sample by sample (10 ms here), from between two
        # samples to the one before, and jump to the ends; space plays.
        right, right2, left, _, between_left, end, home, _, playing = r[17:26]
        self.assertEqual((right, right2, left), (12.51, 12.52, 12.51))
        self.assertEqual(between_left, 3.0)
        self.assertEqual((end, home), (20.0, 0.0))
        self.assertTrue(playing)
        self.assertEqual(r[-1], 13.0)  # 10 s, 0.5 s at 4x, then 2 s at 0.5x

    def test_screenshots_show_the_robot(self):
        import matplotlib.image
        results, page = self.make("thesis", "droptest_lisp")
        directory = os.path.dirname(page)
        shown, hidden = os.path.join(directory, "shown.png"), os.path.join(directory, "hidden.png")
        probe(self, page, [{"call": "setTime", "args": [5.0]}, {"screenshot": shown},
                           {"call": "setRobotsVisible", "args": [False]}, {"screenshot": hidden}],
              width=800, height=600)
        a = (matplotlib.image.imread(shown)[..., :3] * 255).round().astype(int)
        b = (matplotlib.image.imread(hidden)[..., :3] * 255).round().astype(int)
        background = np.all(np.abs(a - BACKGROUND) <= 2, axis=-1)
        self.assertLess(background.mean(), 0.95, "the canvas is blank")
        robot = np.any(np.abs(a - b) > 24, axis=-1).mean()
        # The robot covers a few percent of the default oblique view.
        self.assertGreater(robot, 0.01, f"the robot covers {robot:.2%} of the picture")


class MarkupInTheData(ViewerCase):
    NAME = "drop <!--<script> & </script> -->\u2028 end"

    def test_a_name_that_is_markup_replays(self):
        # The JSON block holds no <, > or &: `<!--<script>` cannot make the
        # parser swallow the viewer's script, `</script>` cannot end it.
        results, page = self.make("thesis", "droptest_lisp", "stop.time=0.5",
                                  "name=" + json.dumps(self.NAME))
        with open(page, encoding="utf-8") as f:
            html = f.read()
        data = html[html.index('id="aquasim-replay">'):html.index("</script>")]
        for c in "<>&\u2028\u2029":
            self.assertNotIn(c, data.split(">", 1)[1])
        r = probe(self, page, [{"call": "info"},
                               {"eval": "document.querySelector('h1').textContent"},
                               {"eval": "document.scripts.length"},
                               {"call": "setTime", "args": [0.25]}])
        with h5py.File(results, "r") as f:
            name = f["experiment"].attrs["name"]
        self.assertIn("<!--<script> & </script> -->\u2028", name)
        self.assertEqual(r[0]["end"], 0.5)
        self.assertEqual(r[1], name)
        self.assertEqual(r[2], 2)
        self.assertEqual(r[3], 0.25)

    def test_an_error_is_shown_as_text(self):
        # A page whose data the viewer refuses: the error, which quotes the
        # data, is shown as text, never parsed as markup.
        results, page = self.make("thesis", "droptest_lisp", "stop.time=0.2")
        with open(page, encoding="utf-8") as f:
            html = f.read()
        markup = "\\u003cimg id=injected src=x onerror=window.injected=1\\u003e"
        self.assertIn('"format":"aquasim-replay"', html)
        with open(page, "w", encoding="utf-8") as f:
            f.write(html.replace('"format":"aquasim-replay"', f'"format":"{markup}"'))
        r, problems = run_probe(self, page, [
            {"eval": "document.getElementById('injected') === null && !window.injected"},
            {"eval": "document.querySelector('.replay-error').textContent"}])
        self.assertTrue(r[0], "the error's text was inserted as markup")
        self.assertIn("replay data of format <img id=injected", r[1])
        self.assertTrue(problems and all("fetched" not in p for p in problems), problems)
        self.assertIn("replay error: replay data of format <img", "\n".join(problems))


class Overlays(ViewerCase):
    def test_ten_run_overlay(self):
        results, page = self.make("studies", "drop_height", "stop.time=2", runs="0-9")
        r = probe(self, page, [{"call": "info"}, {"call": "layout"},
                               {"click": "[data-layout=overlay]"}, {"call": "layout"},
                               {"call": "setTime", "args": [1.0]}, {"call": "feet", "args": [9]}])
        self.assertEqual([x["index"] for x in r[0]["runs"]], list(range(10)))
        self.assertEqual((r[1], r[3]), ("side", "overlay"))
        with h5py.File(results, "r") as f:
            time, feet = recorded(f, 9)
        k = int(np.argmin(np.abs(time - 1.0)))
        self.assertLess(np.max(np.abs(np.array(r[5]) - feet[k])), FOOT_TOLERANCE)


class Video(ViewerCase):
    def test_a_short_video_has_its_frames_size_and_rate(self):
        # 1 s of replay at 2x and 10 frames/s: frames at 0, 0.2, ..., 1.0 s.
        results, page = self.make("thesis", "droptest_lisp", "stop.time=1.2")
        video = os.path.join(os.path.dirname(page), "drop.mp4")
        record = os.path.join(SOURCE_DIR, "viewer", "tools", "record.mjs")
        done = subprocess.run(["node", record, page, video, "--fps", "10", "--width", "320",
                               "--height", "240", "--speed", "2", "--end", "1"],
                              capture_output=True, text=True, timeout=600)
        self.assertEqual(done.returncode, 0, done.stderr)
        probe_video = subprocess.run(
            ["ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames", "-show_entries",
             "stream=codec_name,width,height,nb_read_frames,avg_frame_rate", "-of", "json", video],
            capture_output=True, text=True, timeout=120)
        self.assertEqual(probe_video.returncode, 0, probe_video.stderr)
        stream = json.loads(probe_video.stdout)["streams"][0]
        self.assertEqual((stream["codec_name"], stream["width"], stream["height"]),
                         ("h264", 320, 240))
        self.assertEqual(int(stream["nb_read_frames"]), 6)
        self.assertEqual(stream["avg_frame_rate"], "10/1")
        # Bad options: exit 1, a message, nothing written.
        bad = os.path.join(os.path.dirname(page), "bad.mp4")
        for option, message in ((["--fps", "0"], "--fps 0"), (["--width", "333"], "--width 333"),
                                (["--start", "5", "--end", "1"], "nothing to record")):
            with self.subTest(option=option):
                done = subprocess.run(["node", record, page, bad, *option], capture_output=True,
                                      text=True, timeout=300)
                self.assertEqual(done.returncode, 1)
                self.assertIn(message, done.stderr)
                self.assertFalse(os.path.exists(bad))


class SizeAndRefusals(unittest.TestCase):
    def test_twenty_second_drop_page_is_small(self):
        # 20 s sampled at 10 ms (droptest_lisp): under 5 MB.
        directory = temp_dir(self)
        results = os.path.join(directory, "d.h5")
        self.assertEqual(aquasim("run", experiment("thesis", "droptest_lisp.yaml"), "-o",
                                 results, "-q").returncode, 0)
        with h5py.File(results, "r") as f:
            self.assertEqual(int(f["runs"]["samples"][0]), 2001)
        page = os.path.join(directory, "d.html")
        self.assertEqual(view(results, page).returncode, 0)
        self.assertLess(os.path.getsize(page), 5e6)
        with open(page, encoding="utf-8") as f:
            html = f.read()
        for remote in ("http://", "https://", "src=\"", "import("):
            self.assertNotIn(remote, html.split("/*! Bundled license")[0].replace(
                "http://www.w3.org", ""), f"the page refers to something outside it: {remote}")

    def refused(self, results, *args, message):
        page = os.path.join(os.path.dirname(results), "refused.html")
        with open(page, "w") as f:
            f.write("keep me")
        done = view(results, page, *args)
        self.assertEqual(done.returncode, 1, done.stderr)
        self.assertIn(message, done.stderr)
        with open(page) as f:
            self.assertEqual(f.read(), "keep me", "a refused page clobbered the output")

    def test_refusals(self):
        directory = temp_dir(self)
        joint = os.path.join(directory, "joint.h5")
        self.assertIn(aquasim("run", experiment("thesis", "fig6_2.yaml"), "-o", joint, "-q",
                              "--set", "stop.time=0.05").returncode, (0, 1))
        self.refused(joint, message="the replay draws hexapod runs")
        drop = os.path.join(directory, "drop.h5")
        self.assertEqual(aquasim("run", experiment("thesis", "droptest_lisp.yaml"), "-o", drop,
                                 "-q", "--set", "stop.time=0.2").returncode, 0)
        self.refused(drop, "--run", "3", message="no run 3 (the file holds runs 0 to 0)")
        self.refused(drop, "--runs", "0,x", message="expected run indices")
        self.refused(drop, "--plot", "height,roll", message="one plot, one unit")
        self.refused(drop, "--plot", "leg7_force_z", message="'leg7_force_z' was not recorded")
        # The force scale is a finite positive number (inf would be Infinity
        # in the JSON, which is not JSON).
        for scale in ("inf", "nan", "-1", "0"):
            with self.subTest(scale=scale):
                before = sorted(os.listdir(directory))
                self.refused(drop, "--force-scale", scale,
                             message="must be a finite number > 0 [m/N]")
                self.assertEqual(sorted(os.listdir(directory)), before)
        few = os.path.join(directory, "few.h5")
        self.assertEqual(aquasim("run", experiment("thesis", "droptest_lisp.yaml"), "-o", few,
                                 "-q", "--set", "stop.time=0.2", "--set",
                                 "output.signals=[height]").returncode, 0)
        self.refused(few, message="were not recorded (body_x")
        other = os.path.join(directory, "other.h5")
        with h5py.File(other, "w") as f:
            f["x"] = [1.0]
        self.refused(other, message="not an aquasim results file")
        newer = os.path.join(directory, "newer.h5")
        with open(drop, "rb") as src, open(newer, "wb") as dst:
            dst.write(src.read())
        with h5py.File(newer, "r+") as f:
            f.attrs["layout_version"] = 2
        self.refused(newer, message="layout version 2")
        text = os.path.join(directory, "text.h5")
        with open(text, "w") as f:
            f.write("not hdf5")
        self.refused(text, message="cannot open as HDF5")


if __name__ == "__main__":
    unittest.main()
