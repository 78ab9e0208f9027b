"""Walking you can trust (issue 31), end to end:
- every shipped walking and servo experiment's energy balance closes (the
  electrical energy the drivers delivered is its lines to 1e-6 of it), no
  free foot is ever below the ground under it (more than 1e-6 m), and every
  off-plan touchdown is a landing (at most one per lift-off);
- the rotor walks step without chatter (at most two contact changes per
  foot per cycle), Euler and CVODE agree on the tripod's stability margin;
- a gait beyond the motors' top rates is refused naming the key that makes
  it so and the fastest speed it can be walked at (which then loads), or,
  with motor_limits: lag, runs with its free legs no faster than their
  motors turn them;
- a run's warnings say what it did (chatter, support lost, a negative
  margin, clipping), in /runs, on stderr and in `info`.
"""
import math
import os
import re
import sys
import unittest

import h5py
import numpy as np

from aquasim_test_support import SOURCE_DIR, aquasim, experiment, temp_dir

sys.path.insert(0, os.path.join(SOURCE_DIR, "analysis"))
from aquasim import ground as grounds  # noqa: E402
from aquasim import replay  # noqa: E402

QUICK = bool(os.environ.get("AQUASIM_QUICK_TESTS"))
WALKING = os.path.join(SOURCE_DIR, "experiments", "walking")
# The motors' top joint rates [rad/s], unloaded at the 75 V clip against
# their friction (ServoActuator::TopRate): knee1 0.7191, knee2 1.0786,
# shoulder 2.1791 — the rates a saturated free joint was measured at.
TOP_RATES = {1: 2.1791, 2: 0.7191, 3: 1.0786}
TRIPOD = "experiments/walking/tripod_flat.yaml"


def servo_experiments():
    if QUICK:
        # The sanitizer build: a walk, a lift and a drop with rotors (the
        # Release suite runs all).
        return [os.path.join(WALKING, "tripod_flat.yaml"),
                experiment("studies", "servo_lift_leg.yaml"),
                experiment("thesis", "droptest_servo_rotors.yaml")]
    names = sorted(os.path.join(WALKING, n) for n in os.listdir(WALKING) if n.endswith(".yaml"))
    studies = os.path.join(SOURCE_DIR, "experiments", "studies")
    names += sorted(os.path.join(studies, n) for n in os.listdir(studies)
                    if n.startswith("servo_") and n.endswith(".yaml"))
    names += [experiment("thesis", "droptest_servo.yaml"),
              experiment("thesis", "droptest_servo_rotors.yaml")]
    return names


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def run(test_case, path, out, *args, codes=(0, 1)):
    result = aquasim("run", path, "-o", out, "-j", "2", *args)
    test_case.assertIn(result.returncode, codes, result.stderr)
    return result


def ground_of(f, path, experiment_text, index):
    """The run's ground, its swept keys applied, its map from the walking folder."""
    resolved, _ = replay.run_experiment(f, path, experiment_text, index)
    spec = resolved["model"].get("ground")
    if spec and spec.get("type") == "height_map":
        return grounds.Ground(spec, grounds.read_height_map(os.path.join(WALKING, spec["file"])))
    return grounds.Ground(spec)


def deepest_free_foot(f, path, index, ground):
    """The largest depth [m] below the surface of a foot with contact 0."""
    samples = int(f["runs"]["samples"][index])
    signal = lambda name: f["signals"][name][index, :samples]  # noqa: E731
    worst = 0.0
    for leg in range(1, 7):
        free = signal(f"leg{leg}_contact") < 0.5
        # World z points down: the surface is at z = -height.
        depth = signal(f"leg{leg}_foot_z") + ground.height(signal(f"leg{leg}_foot_x"),
                                                           signal(f"leg{leg}_foot_y"))
        if free.any():
            worst = max(worst, float(depth[free].max()))
    return worst


def assert_free_joints_within_their_motors(test_case, f):
    """No free leg's joint of run 0 faster than its motor turns it unloaded."""
    fastest = fastest_free_joints(f)
    for joint, top in TOP_RATES.items():
        test_case.assertLessEqual(fastest[joint], top * 1.0001, f"joint {joint}")
    return fastest


def fastest_free_joints(f, index=0):
    """{joint: the largest |rate| of a free leg's joint [rad/s]} of a run."""
    n = int(f["runs"]["samples"][index])
    fastest = {joint: 0.0 for joint in TOP_RATES}
    for leg in range(1, 7):
        free = f["signals"][f"leg{leg}_contact"][index, :n] < 0.5
        for joint in TOP_RATES:
            rate = np.abs(f["signals"][f"leg{leg}_rate{joint}"][index, :n][free])
            fastest[joint] = max(fastest[joint], float(rate.max(initial=0.0)))
    return fastest


class ShippedRuns(unittest.TestCase):
    """Every shipped walking and servo experiment, every run."""

    def test_energy_closes_and_free_feet_stay_above_the_ground(self):
        directory = temp_dir(self)
        for path in servo_experiments():
            name = os.path.splitext(os.path.basename(path))[0]
            with self.subTest(experiment=name):
                out = os.path.join(directory, name + ".h5")
                run(self, path, out, "-q")
                with h5py.File(out, "r") as f:
                    metrics = f["metrics"][:]
                    experiment_text = replay.resolved_experiment(f, out)
                    for index in range(len(metrics)):
                        row = metrics[index]
                        # The balance: rounding of the sums, 1e-6 of E at most.
                        energy = float(row["electrical_energy"])
                        self.assertLessEqual(abs(float(row["energy_residual"])),
                                             1e-6 * abs(energy) + 1e-9, f"run {index}")
                        depth = deepest_free_foot(f, out, index,
                                                  ground_of(f, out, experiment_text, index))
                        self.assertLessEqual(depth, 1e-6, f"run {index}")
                        if "lift_offs" in metrics.dtype.names:
                            # An off-plan touchdown is a landing from a lift-off.
                            off_plan = row["early_touchdowns"] + row["late_touchdowns"]
                            self.assertLessEqual(off_plan, row["lift_offs"], f"run {index}")
                os.remove(out)


@unittest.skipIf(QUICK, "walks of 20-30 s, with rotors and CVODE (the Release suite runs them)")
class Chatter(unittest.TestCase):
    def test_the_rotor_walks_change_contact_at_most_twice_per_foot_per_cycle(self):
        directory = temp_dir(self)
        out = os.path.join(directory, "rotor_walks.h5")
        run(self, experiment("walking", "rotor_walks.yaml"), out, "-q",
            "--set", "output.signals=[height]")
        with h5py.File(out, "r") as f:
            events = f["events"][:]
            runs = f["runs"][:]
            # Tripod 0.3 m at 0.1 m/s (3 s cycles, 20 s); wave at 0.05 m/s (6 s, 30 s).
            for index, (cycle, stop) in enumerate(((3.0, 20.0), (6.0, 30.0))):
                cycles = math.ceil((stop - 0.5) / cycle)
                mine = events[events["run"] == index]
                for leg in range(1, 7):
                    kinds = [text(k) for k in mine[mine["index"] == leg]["kind"]]
                    changes = sum(k in ("touchdown", "lift_off", "release") for k in kinds)
                    # The first touchdown, and a lift-off and landing a cycle.
                    self.assertLessEqual(changes, 1 + 2 * cycles, f"run {index} leg {leg}")
                self.assertNotIn("chatter", text(runs["warnings"][index]))

    def test_euler_and_cvode_agree_on_the_tripods_stability_margin(self):
        directory = temp_dir(self)
        stop = "13.5" if QUICK else "20"
        shared = ["--set", f"stop.time={stop}", "--set", "output.signals=[height]", "-q"]
        cvode = ["--set", "model.leg_forces=continuous", "--set",
                 "integrator={type: cvode, rtol: 1.0e-6}"]
        found = {}
        for label, extra in (("euler", []), ("cvode", cvode)):
            out = os.path.join(directory, label + ".h5")
            run(self, os.path.join(SOURCE_DIR, TRIPOD), out, *shared, *extra, codes=(0,))
            with h5py.File(out, "r") as f:
                found[label] = f["metrics"][0]
        # The same margin (it was +0.388 against -0.388 while stance feet
        # chattered as the other tripod landed), and the knee-2 currents.
        euler, cvode_row = found["euler"], found["cvode"]
        self.assertGreater(euler["min_stability_margin"], 0.3)
        self.assertAlmostEqual(euler["min_stability_margin"], cvode_row["min_stability_margin"],
                               delta=1e-3)
        self.assertLess(abs(euler["peak_current_knee2"] / cvode_row["peak_current_knee2"] - 1),
                        0.05)
        self.assertEqual(euler["contact_changes"], cvode_row["contact_changes"])
        for row in (euler, cvode_row):
            self.assertLessEqual(abs(row["energy_residual"]), 1e-6 * abs(row["electrical_energy"]))

    def test_the_continuous_scheme_balances_the_rotors_energy_too(self):
        # (Released between updates, a leg's rotors turn under their motors
        # alone from the update on: their inertial torque is that.)
        directory = temp_dir(self)
        out = os.path.join(directory, "rotors_cvode.h5")
        run(self, os.path.join(SOURCE_DIR, TRIPOD), out, "-q", "--set",
            "model.joints.rotor_inertia={}", "--set", "model.leg_forces=continuous", "--set",
            "integrator={type: cvode, rtol: 1.0e-6}", "--set", "stop.time=8",
            "--set", "output.signals=[height]", codes=(0,))
        with h5py.File(out, "r") as f:
            row = f["metrics"][0]
            self.assertGreater(row["lift_offs"], 6)
            self.assertLessEqual(abs(row["energy_residual"]), 1e-6 * abs(row["electrical_energy"]))
            self.assertEqual(text(f["runs"]["warnings"][0]), "")

    def test_euler_converges_to_cvodes_peak_currents_with_the_same_drivers(self):
        # The drivers stay at the walks' 1 ms. CVODE locates each touchdown
        # between the drivers' samples; the held scheme finds it at the end
        # of an update, so at 1 ms updates it lands on a driver's sample,
        # which answers at once: knee 1's peak 8.39 A against CVODE's 10.50.
        # The gap closes with the update period (9.66 A at 0.1 ms, 10.31 at
        # 20 us: first order in the touchdown's timing, not a contact
        # decision), to within 5 % at 20 us for every joint.
        directory = temp_dir(self)
        shared = ["--set", "stop.time=13.5", "--set", "output.signals=[height]", "-q"]
        cvode = ["--set", "model.leg_forces=continuous", "--set",
                 "integrator={type: cvode, rtol: 1.0e-6}"]
        rows = {}
        for label, extra in (("euler_1ms", []), ("euler_20us", ["--set", "model.update_period=2e-5"]),
                             ("cvode", cvode)):
            out = os.path.join(directory, label + ".h5")
            run(self, os.path.join(SOURCE_DIR, TRIPOD), out, *shared, *extra, codes=(0,))
            with h5py.File(out, "r") as f:
                rows[label] = f["metrics"][0]
        for joint in ("shoulder", "knee1", "knee2"):
            key = f"peak_current_{joint}"
            fine = abs(rows["euler_20us"][key] / rows["cvode"][key] - 1)
            coarse = abs(rows["euler_1ms"][key] / rows["cvode"][key] - 1)
            self.assertLess(fine, 0.05, joint)
            self.assertLessEqual(fine, coarse + 1e-3, joint)  # closer, never farther


class MotorLimits(unittest.TestCase):
    def refused(self, gait):
        result = aquasim("validate", os.path.join(SOURCE_DIR, TRIPOD), "--set",
                         f"model.joints.gait={gait}")
        self.assertEqual(result.returncode, 2, result.stderr)
        return result.stderr

    def accepted(self, gait):
        result = aquasim("validate", os.path.join(SOURCE_DIR, TRIPOD), "--set",
                         f"model.joints.gait={gait}")
        self.assertEqual(result.returncode, 0, result.stderr)

    def test_the_refusal_names_the_key_and_the_fastest_speed_that_walks(self):
        for gait, key, where in (
                ("{pattern: wave, forward_speed: 0.1, stride_length: 0.3, step_height: 0.08}",
                 "step_height", "the transfer's lift"),
                ("{pattern: tripod, forward_speed: 0.25, stride_length: 0.4, step_height: 0.08}",
                 "forward_speed", "the transfer's stroke")):
            with self.subTest(gait=gait):
                message = self.refused(gait)
                self.assertIn(f"model.joints.gait.{key}: the gait is faster than the joints",
                              message)
                self.assertIn(f"mostly in {where}", message)
                self.assertIn("motor_limits: lag", message)
                self.assertNotIn("a longer cycle, a shorter stride or a higher duty factor",
                                 message)
                fastest = float(re.search(r"walked up to ([0-9.e-]+) m/s", message).group(1))
                speed = float(re.search(r"forward_speed: ([0-9.]+)", gait).group(1))
                self.assertLess(fastest, speed)
                # The speed said walks; a little faster does not.
                self.accepted(gait.replace(f"forward_speed: {speed}",
                                           f"forward_speed: {fastest * 0.995:.6f}"))
                self.refused(gait.replace(f"forward_speed: {speed}",
                                          f"forward_speed: {fastest * 1.02:.6f}"))

    def test_the_fastest_speed_said_is_where_the_drivers_begin_to_clip(self):
        # The check samples the plan; the run turns real motors. Just below
        # the speed the refusal names (0.198 m/s), a 6 s walk never clips and
        # its free knee2 turns within 2 % of its top rate; just above it,
        # with the legs let lag, the drivers clip.
        directory = temp_dir(self)
        message = self.refused("{pattern: tripod, forward_speed: 0.25, stride_length: 0.4, "
                               "step_height: 0.08}")
        fastest = float(re.search(r"walked up to ([0-9.e-]+) m/s", message).group(1))
        clipped = {}
        for name, factor, lag in (("below", 0.99, ""), ("above", 1.02, ", motor_limits: lag")):
            out = os.path.join(directory, name + ".h5")
            run(self, os.path.join(SOURCE_DIR, TRIPOD), out, "--set",
                f"model.joints.gait={{pattern: tripod, forward_speed: {fastest * factor:.6f}, "
                f"stride_length: 0.4, step_height: 0.08{lag}}}", "--set", "stop.time=6",
                "--set", "output.sample_period=0.001", codes=(0,))
            with h5py.File(out, "r") as f:
                clipped[name] = float(f["metrics"][0]["clipped_fraction"])
                if name == "below":
                    knee2 = fastest_free_joints(f)[3]
                    self.assertGreater(knee2, 0.98 * TOP_RATES[3])
                    self.assertLessEqual(knee2, TOP_RATES[3])
        self.assertEqual(clipped["below"], 0.0)
        self.assertGreater(clipped["above"], 0.0)

    def test_a_gait_beyond_the_motors_runs_with_lagging_legs_when_asked(self):
        directory = temp_dir(self)
        out = os.path.join(directory, "fast.h5")
        gait = ("{pattern: tripod, forward_speed: 0.25, stride_length: 0.4, step_height: 0.08,"
                " motor_limits: lag}")
        result = run(self, os.path.join(SOURCE_DIR, TRIPOD), out, "--set",
                     f"model.joints.gait={gait}", "--set", "stop.time=6",
                     "--set", "output.sample_period=0.001", codes=(0,))
        self.assertIn("clipping: the drivers were at their 75 V clip", result.stderr)
        with h5py.File(out, "r") as f:
            row = f["metrics"][0]
            self.assertGreater(row["clipped_fraction"], 0.01)
            self.assertGreater(row["tracking_max"], 0.01)  # the legs lag their orders
            self.assertLessEqual(abs(row["energy_residual"]),
                                 1e-6 * abs(row["electrical_energy"]))
            self.assertIn("clipping", text(f["runs"]["warnings"][0]))
            fastest = assert_free_joints_within_their_motors(self, f)
            # The knees reach their top rates: that is where the lag comes from.
            self.assertGreater(fastest[2], TOP_RATES[2] * 0.999)

    def test_the_reproducers_balance_their_energy(self):
        directory = temp_dir(self)
        cases = {
            # A 3.48 s tripod cycle at 0.2 m/s: its knees just beyond the clip.
            "cycle": ["--set", "model.joints.gait={pattern: tripod, forward_speed: 0.2, "
                      "cycle_time: 3.48, stride_length: 0, step_height: 0.08, "
                      "motor_limits: lag}"],
            # The 1 m ditch, sampled every 1 ms: 2 850 A at 48 rad/s before.
            "ditch": ["--set", "model.ground={type: step, height: -1.0, distance: 1.3, "
                      "direction_deg: 0, width: 3.0}", "--set", "output.sample_period=0.001"],
        }
        for name, extra in cases.items():
            with self.subTest(case=name):
                out = os.path.join(directory, name + ".h5")
                run(self, os.path.join(SOURCE_DIR, TRIPOD), out, *extra)
                with h5py.File(out, "r") as f:
                    row = f["metrics"][0]
                    self.assertLessEqual(abs(row["energy_residual"]),
                                         1e-6 * abs(row["electrical_energy"]) + 1e-9)
                    # No free joint faster than its motor (48 rad/s before).
                    assert_free_joints_within_their_motors(self, f)


class Warnings(unittest.TestCase):
    def test_a_run_that_loses_support_and_chatters_says_so(self):
        directory = temp_dir(self)
        out = os.path.join(directory, "short_duty.h5")
        # A tripod at duty factor 0.3: both tripods in the air at once.
        gait = ("{pattern: free, duty_factor: 0.3, phases: [0, 0.5, 0, 0.5, 0, 0.5],"
                " forward_speed: 0.05, stride_length: 0.2, step_height: 0.08}")
        result = run(self, os.path.join(SOURCE_DIR, TRIPOD), out, "--set",
                     f"model.joints.gait={gait}", "--set", "stop.time=6", codes=(0,))
        self.assertIn("ok, warning: ", result.stderr)
        self.assertIn("1 with warnings", result.stderr)
        with h5py.File(out, "r") as f:
            row = f["metrics"][0]
            warnings = text(f["runs"]["warnings"][0])
            self.assertEqual(text(f["runs"]["status"][0]), "ok")
            # No foot down is no support: the margin is -inf, not skipped.
            self.assertEqual(row["min_stability_margin"], -math.inf)
            self.assertGreater(row["unsupported_time"], 0.03)
        for what in ("support lost: no foot on the ground for", "chatter: leg",
                     "statically unstable"):
            self.assertIn(what, warnings)
        info = aquasim("info", out)
        self.assertEqual(info.returncode, 0, info.stderr)
        self.assertIn("1 ok; 1 with warnings", info.stdout)
        self.assertIn("warning: chatter: leg", info.stdout)
        self.assertIn("; support lost", info.stdout)

    def test_a_clean_walk_has_no_warnings(self):
        directory = temp_dir(self)
        out = os.path.join(directory, "tripod.h5")
        result = run(self, os.path.join(SOURCE_DIR, TRIPOD), out, "--set", "stop.time=8",
                     codes=(0,))
        self.assertNotIn("warning", result.stderr)
        with h5py.File(out, "r") as f:
            self.assertEqual(text(f["runs"]["warnings"][0]), "")
            row = f["metrics"][0]
            self.assertGreater(row["min_stability_margin"], 0.3)
            self.assertEqual(row["unsupported_time"], 0.0)
            self.assertEqual(row["late_touchdowns"], 0)


if __name__ == "__main__":
    unittest.main()
