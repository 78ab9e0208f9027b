"""The results package (analysis/aquasim: `import aquasim`) gives the same
numbers as h5py reads of the file: runs() joins each run's status, swept keys
and metrics by run index, items() the per-leg/per-move table with the swept
keys, signal() an xarray array on the file's time axis with its unit,
events() the events; export.py writes the run table as CSV and JSON that read
back to the same values; files that are not results are refused."""
import json
import os
import subprocess
import sys
import unittest

import h5py
import numpy as np

from aquasim_test_support import PYTHON, SOURCE_DIR, aquasim, experiment, temp_dir

sys.path.insert(0, os.path.join(SOURCE_DIR, "analysis"))  # the package, as the scripts see it
import aquasim as package  # noqa: E402


class ResultsPackage(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        import tempfile
        holder = tempfile.TemporaryDirectory(prefix="aquasim-test-")
        cls.addClassCleanup(holder.cleanup)
        cls.path = os.path.join(holder.name, "inertia.h5")
        # A 6-run sweep with per-leg metrics and events, cut to 0.5 s.
        result = aquasim("run", experiment("studies", "servo_rotor_inertia.yaml"), "-o", cls.path,
                         "-q", "--set", "stop.time=0.5")
        assert result.returncode == 0, result.stderr

    def test_runs_join_status_parameters_and_metrics_by_run(self):
        with package.Results(self.path) as r, h5py.File(self.path) as f:
            runs = r.runs()
            self.assertEqual(list(runs.index), list(f["runs"]["index"]))
            key = "model.joints.rotor_inertia.scale"
            np.testing.assert_array_equal(runs[key].to_numpy(), f["parameters"][key])
            order = np.argsort(f["metrics"]["run"])
            np.testing.assert_array_equal(runs["impact_energy"].to_numpy(),
                                          f["metrics"]["impact_energy"][order])
            self.assertEqual(set(runs["status"]), {"ok"})
            self.assertEqual(runs.attrs["units"]["peak_vertical_force"], "N")
            self.assertEqual(r.name, "servo_rotor_inertia")

    def test_items_carry_their_runs_swept_keys(self):
        with package.Results(self.path) as r, h5py.File(self.path) as f:
            legs = r.items()
            self.assertEqual(len(legs), 6 * len(f["runs"]))
            self.assertEqual(list(legs.columns[:2]), ["run", "leg"])
            scale = dict(zip(f["runs"]["index"], f["parameters"]["model.joints.rotor_inertia.scale"]))
            for run, value in zip(legs["run"], legs["model.joints.rotor_inertia.scale"]):
                self.assertEqual(value, scale[run])

    def test_a_signal_is_an_array_on_the_files_time_axis(self):
        with package.Results(self.path) as r, h5py.File(self.path) as f:
            height = r.signal("height")
            self.assertEqual(height.dims, ("run", "time"))
            self.assertEqual(height.attrs["units"], "m")
            np.testing.assert_array_equal(height["time"].to_numpy(), f["time"][:])
            np.testing.assert_array_equal(height.sel(run=3).to_numpy(), f["signals/height"][3])
            both = r.signals(["height", "roll"])
            self.assertEqual(set(both.data_vars), {"height", "roll"})
            with self.assertRaises(package.ResultsError) as caught:
                r.signal("hieght")
            self.assertIn("recorded: ", str(caught.exception))

    def test_events_are_a_table(self):
        with package.Results(self.path) as r, h5py.File(self.path) as f:
            events = r.events()
            self.assertEqual(len(events), len(f["events"]))
            self.assertIn("touchdown", set(events["kind"]))

    def test_a_file_that_is_not_results_is_refused(self):
        directory = temp_dir(self)
        other = os.path.join(directory, "other.h5")
        with h5py.File(other, "w") as f:
            f["x"] = [1.0]
        with self.assertRaises(package.ResultsError):
            package.Results(other)

    def test_export_writes_the_run_table_as_csv_and_json(self):
        import pandas
        directory = temp_dir(self)
        script = os.path.join(SOURCE_DIR, "analysis", "export.py")
        csv = os.path.join(directory, "runs.csv")
        result = subprocess.run([PYTHON, script, self.path, "-o", csv], capture_output=True,
                                text=True, timeout=300)
        self.assertEqual(result.returncode, 0, result.stderr)
        table = pandas.read_csv(csv, float_precision="round_trip")
        with package.Results(self.path) as r:
            runs = r.runs()
        np.testing.assert_array_equal(table["impact_energy [J]"].to_numpy(),
                                      runs["impact_energy"].to_numpy())
        self.assertEqual(list(table["run"]), list(runs.index))
        result = subprocess.run([PYTHON, script, self.path, "--format", "json", "--table",
                                 "items"], capture_output=True, text=True, timeout=300)
        self.assertEqual(result.returncode, 0, result.stderr)
        document = json.loads(result.stdout)
        self.assertEqual(document["units"]["peak_vertical_force"], "N")
        self.assertEqual(len(document["rows"]), 6 * len(runs))
        bad = subprocess.run([PYTHON, script, os.path.join(directory, "missing.h5")],
                             capture_output=True, text=True, timeout=300)
        self.assertEqual(bad.returncode, 1)
        self.assertIn("error:", bad.stderr)


    def test_an_export_format_added_the_documented_way_is_offered_and_written(self):
        # One entry in export.FORMATS (docs/design-notes.md): --format takes
        # it and writes what it returns, with the table and its units.
        import contextlib
        import io
        sys.path.insert(0, os.path.join(SOURCE_DIR, "analysis"))
        import export
        seen = {}

        def as_tsv(frame, units):
            seen["units"] = units
            return frame.to_csv(index=False, sep="\t", lineterminator="\n")

        export.FORMATS["tsv"] = as_tsv
        self.addCleanup(export.FORMATS.pop, "tsv")
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            export.main([self.path, "--format", "tsv"])
        header = out.getvalue().splitlines()[0].split("\t")
        self.assertIn("impact_energy", header)
        self.assertEqual(seen["units"]["impact_energy"], "J")
        with package.Results(self.path) as r:
            self.assertEqual(len(out.getvalue().splitlines()), 1 + len(r.runs()))


if __name__ == "__main__":
    unittest.main()
