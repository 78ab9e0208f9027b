"""The user's levers on a study's cost and size (docs/performance.md,
"Levers"): signal selection by pattern records exactly the datasets the
names would; float32 storage holds every sample rounded to the nearest
float, whatever the compression and through checkpoint merges, with metrics
untouched; the compression level changes the file's size, never a value."""
import os
import unittest

import h5py
import numpy as np

from aquasim_test_support import aquasim, datasets, experiment, temp_dir

DROPS = os.path.join(os.path.dirname(experiment()), "bench", "peers", "drops_euler.yaml")
SMALL = "sweep.grid={model.initial.drop_height: {linspace: [0, 1, 6]}}"


class Levers(unittest.TestCase):
    def setUp(self):
        self.directory = temp_dir(self)

    def run_drops(self, name, *settings, extra=()):
        out = os.path.join(self.directory, name)
        arguments = ["run", DROPS, "-o", out, "-q", "--set", SMALL, *extra]
        for setting in settings:
            arguments += ["--set", setting]
        result = aquasim(*arguments)
        self.assertEqual(result.returncode, 0, result.stderr)
        return out

    def test_patterns_record_what_the_names_would(self):
        names = ("output.signals=[body_x, body_y, body_z, leg1_force_z, leg2_force_z, "
                 "leg3_force_z, leg4_force_z, leg5_force_z, leg6_force_z]")
        by_name = self.run_drops("names.h5", names)
        by_pattern = self.run_drops("patterns.h5", "output.signals=[leg*_force_z, 'body_?']")
        with h5py.File(by_pattern, "r") as f:
            self.assertEqual(len(f["signals"]), 9)
        # The same datasets; only the experiment text (the list) differs, and
        # with it the run ids and those datasets' checksums.
        a, b = datasets(by_name), datasets(by_pattern)
        differing = {k.split("@")[0] for k in a.keys() | b.keys() if a.get(k) != b.get(k)}
        self.assertTrue(differing <= {"experiment/merged", "experiment/resolved", "runs"},
                        differing)
        with h5py.File(by_name, "r") as f, h5py.File(by_pattern, "r") as g:
            for signal in f["signals"]:
                self.assertEqual(f["signals"][signal][()].tobytes(),
                                 g["signals"][signal][()].tobytes())

    def test_float32_storage_is_the_rounded_float64_run(self):
        full = self.run_drops("f64.h5")
        stored = {
            "compressed": self.run_drops("f32.h5", "output.storage.samples=float32"),
            "uncompressed": self.run_drops("f32_0.h5", "output.storage.samples=float32",
                                           "output.compression=0"),
            "merged batches": self.run_drops("f32_m.h5", "output.storage.samples=float32",
                                             extra=("--checkpoint-every", "2", "-j", "2")),
        }
        with h5py.File(full, "r") as f:
            for how, path in stored.items():
                with h5py.File(path, "r") as g:
                    self.assertEqual(list(g["signals"]), list(f["signals"]))
                    for signal in f["signals"]:
                        single = g["signals"][signal]
                        self.assertEqual(single.dtype, np.float32, f"{how} {signal}")
                        self.assertEqual(single.attrs["unit"], f["signals"][signal].attrs["unit"])
                        np.testing.assert_array_equal(
                            single[()], f["signals"][signal][()].astype(np.float32),
                            err_msg=f"{how} {signal}")
                    # Metrics come from the full-precision run.
                    self.assertEqual(g["metrics"][()].tobytes(), f["metrics"][()].tobytes())
        self.assertLess(os.path.getsize(stored["compressed"]), 0.6 * os.path.getsize(full))
        info = aquasim("info", stored["compressed"])
        self.assertEqual(info.returncode, 0, info.stderr)

    def test_the_compression_level_changes_the_size_not_the_values(self):
        level = {n: self.run_drops(f"c{n}.h5", f"output.compression={n}") for n in (0, 1, 6)}
        with h5py.File(level[0], "r") as f:
            for n in (1, 6):
                with h5py.File(level[n], "r") as g:
                    for signal in f["signals"]:
                        self.assertEqual(f["signals"][signal][()].tobytes(),
                                         g["signals"][signal][()].tobytes())
        self.assertLess(os.path.getsize(level[1]), os.path.getsize(level[0]))
        self.assertLessEqual(os.path.getsize(level[6]), os.path.getsize(level[1]))

    def test_a_storage_that_is_not_a_type_is_refused(self):
        out = os.path.join(self.directory, "bad.h5")
        result = aquasim("run", DROPS, "-o", out, "--set", "output.storage.samples=float16")
        self.assertEqual(result.returncode, 2)
        self.assertIn("output.storage.samples", result.stderr)
        self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()
