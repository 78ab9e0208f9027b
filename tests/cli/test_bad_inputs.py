"""The bad-input corpus (tests/data/bad/, expectations in expected.tsv): every
file gives its message with file:line:column and its exit code (2 for bad
input, 1 for runs that fail), writes no file and leaves an existing output
untouched. Also a 100 MiB file, bad --set values and bad command lines."""
import os
import shutil
import unittest

from aquasim_test_support import SOURCE_DIR, aquasim, temp_dir

CORPUS = os.path.join(SOURCE_DIR, "tests", "data", "bad")


def expectations():
    with open(os.path.join(CORPUS, "expected.tsv")) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                name, code, where, fragment = line.rstrip("\n").split("\t")
                yield name, int(code), where, fragment


class BadInputCorpus(unittest.TestCase):
    def test_corpus_is_complete(self):
        listed = {name for name, *_ in expectations()}
        files = {f[:-5] for f in os.listdir(CORPUS) if f.endswith(".yaml")}
        self.assertEqual(listed, files)
        self.assertGreaterEqual(len(files), 50)

    def test_every_file(self):
        for name, code, where, fragment in expectations():
            with self.subTest(name=name):
                directory = temp_dir(self)
                source = os.path.join(directory, f"{name}.yaml")
                shutil.copy(os.path.join(CORPUS, f"{name}.yaml"), source)
                out = os.path.join(directory, "out.h5")
                with open(out, "wb") as f:
                    f.write(b"previous results")
                result = aquasim("run", source, "-o", out, "-q")
                self.assertEqual(result.returncode, code, result.stderr)
                self.assertIn(fragment, result.stderr)
                if code in (2, 3):
                    self.assertIn(f"{source}:{where}: ", result.stderr)
                    with open(out, "rb") as f:
                        self.assertEqual(f.read(), b"previous results")  # not clobbered
                    self.assertEqual(sorted(os.listdir(directory)), sorted([f"{name}.yaml", "out.h5"]))
                    self.assertEqual(aquasim("validate", source).returncode, code)

    def test_a_100_mib_file_is_refused_quickly(self):
        directory = temp_dir(self)
        path = os.path.join(directory, "huge.yaml")
        with open(path, "w") as f:
            f.write("model: {type: joint_actuator}\n#" + "x" * (100 << 20) + "\n")
        result = aquasim("validate", path)
        self.assertEqual(result.returncode, 2)
        self.assertIn(f"{path}:1:1: ", result.stderr)
        self.assertIn("limited to 10 MiB", result.stderr)

    def test_bad_set_values(self):
        good = os.path.join(SOURCE_DIR, "experiments", "thesis", "fig6_5b.yaml")
        for argument, fragment in (("model.driver.error_gain=-1", "out of range"),
                                   ("model.driver.error_gain", "expected key.path=value"),
                                   ("model.drivr.error_gain=1", "did you mean 'driver'?"),
                                   ("stop.time=[1", "not valid YAML"),
                                   ("integrator.type=rk4", "unknown value 'rk4'")):
            with self.subTest(argument=argument):
                directory = temp_dir(self)
                result = aquasim("run", good, "-o", os.path.join(directory, "x.h5"),
                                 "--set", argument)
                self.assertEqual(result.returncode, 2, result.stderr)
                self.assertIn(f"--set {argument}", result.stderr)
                self.assertIn(fragment, result.stderr)
                self.assertEqual(os.listdir(directory), [])

    def test_every_error_of_a_file_is_reported_a_line_each(self):
        directory = temp_dir(self)
        path = os.path.join(directory, "several.yaml")
        with open(path, "w") as f:
            f.write("model:\n  type: joint_actuator\n  driver: {error_gain: -5, velocty_gain: 3}\n"
                    "command: {type: move_list, moves_rev: [0.25, x]}\n"
                    "stop: {time: -1}\noutput: {signalz: [a]}\n")
        for command in ("run", "validate"):
            with self.subTest(command=command):
                args = [command, path] + (["-o", os.path.join(directory, "x.h5")]
                                          if command == "run" else [])
                result = aquasim(*args)
                self.assertEqual(result.returncode, 2, result.stderr)
                lines = result.stderr.splitlines()
                self.assertEqual(len(lines), 5, result.stderr)
                for line, fragment in zip(lines, ("3:24: model.driver.error_gain",
                                                  "3:28: model.driver.velocty_gain",
                                                  "4:46: command.moves_rev[1]",
                                                  "5:14: stop.time",
                                                  "6:10: output.signalz")):
                    self.assertTrue(line.startswith(f"aquasim: error: {path}:"), line)
                    self.assertIn(fragment, line)
        self.assertEqual(os.listdir(directory), ["several.yaml"])

    def test_a_key_of_a_section_with_alternatives_needs_its_type(self):
        # --set and a sweep into a section the base lacks say the same: which
        # alternatives there are and that the type comes first.
        walk = os.path.join(SOURCE_DIR, "experiments", "walking", "tripod_flat.yaml")
        directory = temp_dir(self)
        swept = os.path.join(directory, "swept.yaml")
        with open(swept, "w") as f:
            f.write(f"extends: {walk}\nname: swept\nsweep:\n  grid:\n"
                    "    model.ground.angle_deg: [1, 2]\n")
        expected = ("model.ground.type: missing required key 'type': model.ground is one of "
                    "flat, slope, step, height_map")
        for args in (("run", walk, "--set", "model.ground.angle_deg=5"), ("run", swept)):
            with self.subTest(args=args):
                result = aquasim(*args, "-o", os.path.join(directory, "x.h5"))
                self.assertEqual(result.returncode, 2, result.stderr)
                self.assertIn(expected, result.stderr)
        self.assertEqual(sorted(os.listdir(directory)), ["swept.yaml"])
        fixed = aquasim("validate", walk, "--set", "model.ground={type: slope, angle_deg: 5}")
        self.assertEqual(fixed.returncode, 0, fixed.stderr)

    def test_bad_command_lines(self):
        good = os.path.join(SOURCE_DIR, "experiments", "thesis", "fig6_5b.yaml")
        for args in (["run", good, "-o", "x.h5", "-j", "0"], ["run", good, "-o", "x.h5", "-j", "x"],
                     ["plan"], ["info"], ["schema", "--format", "xml"], ["run", "--set"]):
            with self.subTest(args=args):
                directory = temp_dir(self)
                result = aquasim(*args, cwd=directory)
                self.assertEqual(result.returncode, 2, result.stderr)
                self.assertEqual(os.listdir(directory), [])


if __name__ == "__main__":
    unittest.main()
