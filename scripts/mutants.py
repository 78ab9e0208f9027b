#!/usr/bin/env python3
"""The mutation check: does the test suite notice a small wrong change?

Applies a curated list of mutants (single small changes to the models, the
integrators, the checksums and merge, the loader and the safety limits), one
at a time, to a scratch copy of the source tree, rebuilds it and runs the
suite (ctest, stopping at the first failure). A mutant the suite fails on
is killed; one it passes survived, and a test is missing. Not part of
`make test` (a full pass takes hours on two cores: a mutant in a header
rebuilds most of the program, 8-10 min for friction.h): a habit before
a release (docs/design-notes.md, The mutation check).

  scripts/mutants.py                  # every mutant, the whole suite
  scripts/mutants.py --list           # what each mutant changes
  scripts/mutants.py --check          # every mutant still applies (fast)
  scripts/mutants.py --only counter_limit_widened,rotor_at_motor_unsquared
  scripts/mutants.py --tests 'Limits|cli.walking_trust'   # ctest -R

Exit 0 when every mutant was killed, 1 when one survived, 2 when the scratch
build or the unmutated suite fails (nothing can be concluded then)."""
import argparse
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass

SOURCE_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


@dataclass(frozen=True)
class Mutant:
    name: str
    path: str  # relative to the source tree
    old: str   # occurs exactly once in the file
    new: str
    what: str


MUTANTS = [
    # The joint actuator and the motors.
    Mutant("coulomb_friction_dropped", "src/models/joint_actuator/friction.h",
           "if (speed != 0.0) return f.viscous * speed + std::copysign(f.coulomb, speed);",
           "if (speed != 0.0) return f.viscous * speed;",
           "a turning motor loses its Coulomb friction"),
    Mutant("back_emf_sign", "src/models/joint_actuator/dc_motor.h",
           "return (applied_voltage - motor.back_emf_constant * motor_speed) / "
           "motor.armature_resistance;",
           "return (applied_voltage + motor.back_emf_constant * motor_speed) / "
           "motor.armature_resistance;",
           "the back-EMF adds to the armature voltage"),
    Mutant("brush_drop_exp", "src/models/joint_actuator/brush_drop.h",
           "(1.0 - std::exp2(-magnitude / motor.brush_drop_half_voltage));",
           "(1.0 - std::exp(-magnitude / motor.brush_drop_half_voltage));",
           "the brush drop's half voltage read as a 1/e voltage"),
    # The servo robot's drivers and limits.
    Mutant("counter_limit_widened", "src/models/hexapod/servo_actuator.cc",
           "std::abs(s.raw_count) > counter_limit_;", "std::abs(s.raw_count) > 1.1 * counter_limit_;",
           "the pulse counter overflows 10 % late"),
    Mutant("voltage_clip_flag_late", "src/models/hexapod/servo_actuator.cc",
           "s.clipped = std::abs(demand) > voltage_limit_;",
           "s.clipped = std::abs(demand) > 1.1 * voltage_limit_;",
           "a driver at its clip is flagged only 10 % beyond it"),
    Mutant("fv_clip_doubled", "src/models/hexapod/servo_actuator.cc",
           "std::clamp(fv_gain_ * rate, -fv_limit_, fv_limit_);\n  const double demand =",
           "std::clamp(fv_gain_ * rate, -2.0 * fv_limit_, 2.0 * fv_limit_);\n"
           "  const double demand =",
           "the F/V converter clips at twice its limit"),
    Mutant("rotor_at_motor_unsquared", "src/models/hexapod/servo_params.h",
           "return given * joint.TotalRatio() * joint.TotalRatio();",
           "return given * joint.TotalRatio();",
           "rotor inertia given at the motor reflected by the ratio, not its square"),
    Mutant("gait_top_speed_loosened", "src/models/hexapod/gait_check.cc",
           "if (peak.ratio > 1.0 && gait.motor_limits",
           "if (peak.ratio > 1.1 && gait.motor_limits",
           "a gait 10 % beyond the motors' top rates accepted"),
    Mutant("angle_limit_open", "src/models/hexapod/servo_joints.cc",
           "if (angle < joint.min_angle_deg || angle > joint.max_angle_deg) {",
           "if (angle < joint.min_angle_deg - 1.0 || angle > joint.max_angle_deg + 1.0) {",
           "a keyframe a degree past a joint's limit accepted"),
    # The body and the ground.
    Mutant("omega_cross_v_dropped", "src/models/hexapod/rigid_body.cc",
           "const Vector3d linear = -w.cross(v) + force / mass_ + gravity_ * down;",
           "const Vector3d linear = force / mass_ + gravity_ * down;",
           "the body frame's ω×v term left out"),
    Mutant("gyroscopic_term_dropped", "src/models/hexapod/rigid_body.cc",
           "((inertia_[1] - inertia_[2]) * w[1] * w[2] + moment[0]) / inertia_[0]",
           "(moment[0]) / inertia_[0]",
           "Euler's equations without the gyroscopic term about x"),
    # (A foot beyond l2 + l3 also fails the knee's cosine check, so widening
    # that bound alone is an equivalent mutant: no test can tell.)
    Mutant("gait_angle_limit_open", "src/models/hexapod/gait_check.cc",
           "if (deg < limits.min_angle_deg[k] || deg > limits.max_angle_deg[k]) {",
           "if (deg < limits.min_angle_deg[k] - 1.0 || deg > limits.max_angle_deg[k] + 1.0) {",
           "a gait that turns a joint a degree past its limit accepted"),
    # The walk's metrics and warnings.
    Mutant("unsupported_margin_skipped", "src/models/hexapod/gait_metrics.cc",
           "min_margin_ = std::min(min_margin_, std::isnan(margin) ? -kInfinity : margin);",
           "if (!std::isnan(margin)) min_margin_ = std::min(min_margin_, margin);",
           "moments with no foot down left out of the minimum margin"),
    Mutant("servo_metric_unwritten", "src/models/hexapod/servo_drive.cc",
           "row[at_.tracking_max] = tracking_max_;", "(void)row;",
           "a declared metric (the servos' largest tracking error) left unwritten, NaN"),
    Mutant("chatter_needs_six", "src/models/hexapod/hexapod_metrics.h",
           "static constexpr int kChatterChanges = 5;", "static constexpr int kChatterChanges = 6;",
           "chatter needs six contact changes in 0.1 s"),
    Mutant("friction_out_of_energy", "src/models/hexapod/energy_balance.cc",
           "friction_ += friction * speed * dt;", "friction_ += 0.0 * friction * speed * dt;",
           "the motors' friction left out of the energy balance"),
    # The integrators and the simulator.
    Mutant("euler_half_step", "src/integrators/explicit_euler.cc",
           "state[j] += h * rate[j];", "state[j] += (1.0 - 1e-6) * h * rate[j];",
           "Euler's step a millionth short"),
    Mutant("semi_implicit_step", "src/integrators/semi_implicit_euler.cc",
           "x[first + k] += h * rates_[k];", "x[first + k] += (1.0 + 1e-6) * h * rates_[k];",
           "the listing's update a millionth long"),
    Mutant("root_directions_ignored", "src/integrators/cvode_integrator.cc",
           "directions.push_back(static_cast<int>(guard->crossing()));",
           "directions.push_back(0);",
           "CVODE stops at guard crossings in either direction"),
    Mutant("divergence_unnoticed", "src/sim/simulator.cc",
           "if (!std::isfinite(x[i])) {", "if (false && !std::isfinite(x[i])) {",
           "a state gone to NaN or infinity is not a failed run"),
    # Checksums, shards and merge.
    Mutant("fletcher_halves_swapped", "src/io/chunk_encoder.cc",
           "return (sum2 << 16) | sum1;", "return (sum1 << 16) | sum2;",
           "Fletcher-32's two sums stored in each other's place"),
    Mutant("merge_other_model_files", "src/io/results_merge.cc",
           "if (a.model_files != b.model_files) {", "if (false) {",
           "shards over different height maps merged"),
    Mutant("merge_other_sweep_size", "src/io/results_merge.cc",
           "if (a.total_runs != b.total_runs) {", "if (false) {",
           "shards of sweeps of different sizes merged"),
    Mutant("merge_interleaved", "src/io/results_merge.cc",
           "if (!ordered.empty() && ordered.back().runs.back() > part.runs.front()) {",
           "if (false) {", "shards whose runs interleave merged"),
    Mutant("shard_bounds_rounded_up", "src/runner/shard.cc",
           "return k * q + k * r / shard.n;", "return k * q + (k * r + shard.n - 1) / shard.n;",
           "the shards' blocks rounded up instead of down"),
    Mutant("map_digest_rows_only", "src/config/model_files.cc",
           "hash.Add(grid.heights.data(), grid.heights.size() * sizeof(double));", "",
           "a height map's digest blind to its heights"),
    # The loader and its limits.
    Mutant("leading_zero_accepted", "src/config/number_text.cc",
           "      std::isdigit(static_cast<unsigned char>(text[sign + 1])) &&\n",
           "      false && std::isdigit(static_cast<unsigned char>(text[sign + 1])) &&\n",
           "numbers with a leading zero (octal to YAML 1.1) accepted"),
    Mutant("yaml_node_limit_raised", "src/config/yaml_shape.cc",
           "if (nodes_ > kMaxYamlNodes) {", "if (nodes_ > 100 * kMaxYamlNodes) {",
           "a YAML document a hundred times the node limit read"),
    Mutant("tick_budget_doubled", "src/config/experiment_loader.cc",
           "if (ticks <= kMaxTicksWithoutAllowLong) return;",
           "if (ticks <= 2 * kMaxTicksWithoutAllowLong) return;",
           "runs of twice the tick budget allowed without --allow-long"),
    Mutant("output_may_be_an_input", "src/io/output_paths.cc",
           "return a.st_dev == b.st_dev && a.st_ino == b.st_ino;", "return false;",
           "an output path naming an input file accepted (the input overwritten)"),
]


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def write(path, text):
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def check(tree):
    """Problems with the list against the tree at `tree` (empty: all apply)."""
    problems, names = [], set()
    for m in MUTANTS:
        if m.name in names:
            problems.append(f"{m.name}: the name is used twice")
        names.add(m.name)
        path = os.path.join(tree, m.path)
        if not os.path.isfile(path):
            problems.append(f"{m.name}: {m.path} does not exist")
            continue
        count = read(path).count(m.old)
        if count != 1:
            problems.append(f"{m.name}: its text occurs {count} times in {m.path} (must be once)")
    return problems


def copy_tree(scratch):
    """The source tree's tracked files (as they are in the working tree)."""
    listed = subprocess.run(["git", "ls-files", "-z"], cwd=SOURCE_DIR, capture_output=True,
                            check=True).stdout.decode().split("\0")
    for name in filter(None, listed):
        source = os.path.join(SOURCE_DIR, name)
        if not os.path.isfile(source):
            continue  # deleted in the working tree
        target = os.path.join(scratch, name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copy2(source, target)


def build(tree, build_dir, jobs):
    result = subprocess.run(["cmake", "--build", build_dir, "-j", str(jobs)], cwd=tree,
                            capture_output=True, text=True)
    return result.returncode == 0, result.stdout[-4000:] + result.stderr[-4000:]


def suite(build_dir, args, timeout):
    """(passed, first failing test or why, seconds) of one ctest pass."""
    command = ["ctest", "-j", str(args.jobs), "--stop-on-failure", "--timeout", "900"]
    if args.tests:
        command += ["-R", args.tests]
    if args.exclude:
        command += ["-E", args.exclude]
    start = time.monotonic()
    try:
        result = subprocess.run(command, cwd=build_dir, capture_output=True, text=True,
                                timeout=timeout)
    except subprocess.TimeoutExpired:
        return False, f"the suite ran beyond {timeout:.0f} s", time.monotonic() - start
    seconds = time.monotonic() - start
    if result.returncode == 0:
        return True, "", seconds
    failed = re.findall(r"^\s*\d+ - (\S+) \(", result.stdout, re.M)
    return False, (failed[0] if failed else result.stdout[-300:].strip()), seconds


def configure(tree, build_dir):
    result = subprocess.run(
        ["cmake", "-S", tree, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release",
         "-DAQUASIM_BUILD_BENCHMARKS=OFF", "-DAQUASIM_BUILD_VIEWER=OFF"],
        capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit("mutants.py: cmake failed in the scratch copy:\n" + result.stderr[-4000:])


def run_mutant(m, tree, build_dir, args, timeout):
    path = os.path.join(tree, m.path)
    original = read(path)
    write(path, original.replace(m.old, m.new, 1))
    try:
        built, log = build(tree, build_dir, args.jobs)
        if not built:
            return "stillborn", "does not build:\n" + log[-1500:], 0.0
        passed, why, seconds = suite(build_dir, args, timeout)
        return ("survived", "", seconds) if passed else ("killed", why, seconds)
    finally:
        write(path, original)


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog=__doc__.split("\n\n", 1)[1])
    parser.add_argument("--list", action="store_true", help="print the mutants and exit")
    parser.add_argument("--check", action="store_true",
                        help="check that every mutant applies to the sources, and exit")
    parser.add_argument("--only", help="comma-separated mutant names")
    parser.add_argument("--tests", help="ctest -R: run only the tests matching this")
    parser.add_argument("--exclude", help="ctest -E: leave out the tests matching this")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--scratch", help="scratch directory (default: a temporary one, "
                        "removed afterwards); kept when given")
    return parser.parse_args()


def chosen(args):
    if not args.only:
        return MUTANTS
    names = [n.strip() for n in args.only.split(",") if n.strip()]
    unknown = sorted(set(names) - {m.name for m in MUTANTS})
    if unknown:
        sys.exit(f"mutants.py: no mutant named {', '.join(unknown)} (--list shows them)")
    return [m for m in MUTANTS if m.name in names]


def main():
    # SIGTERM unwinds like Ctrl-C: the mutated file is restored, the
    # temporary scratch copy removed.
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))
    args = parse_arguments()
    if args.list:
        for m in MUTANTS:
            print(f"{m.name:28} {m.path}: {m.what}")
        return 0
    problems = check(SOURCE_DIR)
    if problems or args.check:
        for problem in problems:
            print("mutants.py: " + problem, file=sys.stderr)
        if not problems:
            print(f"{len(MUTANTS)} mutants, each applying once to its file")
        return 2 if problems else 0
    mutants = chosen(args)
    scratch = args.scratch or tempfile.mkdtemp(prefix="aquasim-mutants-")
    try:
        tree, build_dir = os.path.join(scratch, "src"), os.path.join(scratch, "build")
        copy_tree(tree)
        configure(tree, build_dir)
        built, log = build(tree, build_dir, args.jobs)
        if not built:
            print("mutants.py: the unmutated scratch copy does not build:\n" + log, file=sys.stderr)
            return 2
        passed, why, baseline = suite(build_dir, args, None)
        if not passed:
            print(f"mutants.py: the suite fails without a mutant ({why}): fix that first",
                  file=sys.stderr)
            return 2
        print(f"unmutated suite passed in {baseline:.0f} s; {len(mutants)} mutants", flush=True)
        counts = {"killed": 0, "survived": 0, "stillborn": 0}
        for m in mutants:
            outcome, why, seconds = run_mutant(m, tree, build_dir, args, 3 * baseline + 60)
            counts[outcome] += 1
            detail = f" by {why}" if outcome == "killed" else (f": {why}" if why else "")
            print(f"{outcome:9} {m.name:28} ({seconds:.0f} s){detail}", flush=True)
        print(f"{counts['killed']} killed, {counts['survived']} survived, "
              f"{counts['stillborn']} did not build, of {len(mutants)}")
        return 1 if counts["survived"] else (2 if counts["stillborn"] else 0)
    finally:
        if not args.scratch:
            shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
