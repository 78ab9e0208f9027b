"""The checked-in schema is exactly what `aquasim schema` generates from the
loader's declaration, and every shipped experiment validates against it;
the signal reference is what `aquasim schema --format signals` generates and
names every signal and metric the models record."""
import glob
import json
import os
import re
import unittest

import h5py
import jsonschema
import yaml

from aquasim_test_support import SOURCE_DIR, aquasim, experiment, temp_dir

SCHEMA_PATH = os.path.join(SOURCE_DIR, "schemas", "experiment.schema.json")


def load_merged(path):
    """The experiment with its `extends` chain merged under it, as documented:
    mappings merge key by key unless they select another `type` (then they
    replace the base's), any other value replaces."""
    with open(path) as f:
        document = yaml.safe_load(f)
    base_name = document.pop("extends", None)
    if base_name is None:
        return document
    base = load_merged(os.path.join(os.path.dirname(path), base_name))

    def merge(under, over):
        for key, value in over.items():
            base_value = under.get(key)
            switches = (isinstance(value, dict) and isinstance(base_value, dict)
                        and "type" in value and "type" in base_value
                        and value["type"] != base_value["type"])
            if isinstance(value, dict) and isinstance(base_value, dict) and not switches:
                merge(under[key], value)
            else:
                under[key] = value
        return under

    return merge(base, document)


class Schema(unittest.TestCase):
    def setUp(self):
        with open(SCHEMA_PATH) as f:
            self.text = f.read()
        self.schema = json.loads(self.text)

    def test_checked_in_schema_is_the_generated_one(self):
        result = aquasim("schema")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stdout, self.text,
                         "schemas/experiment.schema.json is stale: run `make schema`")

    def test_checked_in_key_reference_is_the_generated_one(self):
        result = aquasim("schema", "--format", "markdown")
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(SOURCE_DIR, "docs", "experiment-keys.md")) as f:
            self.assertEqual(result.stdout, f.read(),
                             "docs/experiment-keys.md is stale: run `make schema`")

    def test_checked_in_signal_reference_is_the_generated_one(self):
        result = aquasim("schema", "--format", "signals")
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(SOURCE_DIR, "docs", "signals.md")) as f:
            self.assertEqual(result.stdout, f.read(), "docs/signals.md is stale: run `make schema`")

    def test_signal_reference_names_every_recorded_signal(self):
        # Every signal a shipped experiment records (folded to legN_...J) and
        # every metric column is in the reference, with its unit.
        reference = aquasim("schema", "--format", "signals").stdout
        directory = temp_dir(self)
        for folder, name in (("thesis", "fig6_5b"), ("thesis", "droptest_servo_rotors"),
                             ("walking", "tripod_flat"), ("studies", "drop_height")):
            path = os.path.join(directory, f"{name}.h5")
            run = aquasim("run", experiment(folder, f"{name}.yaml"), "-o", path, "-q",
                          "--set", "stop.time=0.2")
            self.assertIn(run.returncode, (0, 1), run.stderr)  # 1: a move cut short
            with h5py.File(path) as f:
                for signal in f["signals"]:
                    folded = re.sub(r"^leg[1-6]_(.*?)([1-3])?$",
                                    lambda m: "legN_" + m[1] + ("J" if m[2] else ""), signal)
                    unit = f["signals"][signal].attrs["unit"]
                    unit = unit.decode() if isinstance(unit, bytes) else unit
                    self.assertIn(f"| `{folded}` | {unit} |", reference, f"{name}: {signal}")
                for column in f["metrics"].dtype.names:
                    if column != "run":
                        self.assertIn(f"| `{column}` |", reference, f"{name}: {column}")

    def test_schema_is_valid_draft7(self):
        jsonschema.Draft7Validator.check_schema(self.schema)

    def test_every_experiment_validates(self):
        files = sorted(glob.glob(os.path.join(experiment(), "**", "*.yaml"), recursive=True))
        self.assertGreaterEqual(len(files), 2)
        validator = jsonschema.Draft7Validator(self.schema)
        for path in files:
            with self.subTest(path=os.path.relpath(path, SOURCE_DIR)):
                document = load_merged(path)
                errors = [f"{list(e.path)}: {e.message}" for e in validator.iter_errors(document)]
                self.assertEqual(errors, [])

    def test_schema_rejects_what_the_loader_rejects(self):
        validator = jsonschema.Draft7Validator(self.schema)
        good = {"model": {"type": "joint_actuator"},
                "command": {"type": "move_list", "moves_rev": [0.25]},
                "stop": {"time": 2}}
        self.assertTrue(validator.is_valid(good))
        for bad in ({**good, "sweeep": {}},
                    {**good, "model": {"type": "joint_actuator", "motor": {"inertia": -1}}},
                    {**good, "command": {"type": "move_list", "moves_rev": []}},
                    {**good, "stop": {}},
                    {**good, "model": {"type": "joint_actuator", "gear": {"viscous_reflection": "x"}}}):
            self.assertFalse(validator.is_valid(bad), bad)


if __name__ == "__main__":
    unittest.main()
