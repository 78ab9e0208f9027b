"""docs/reproduction.md's tables are the numbers the current code gives:
run every thesis experiment and search, regenerate the tables, compare."""
import re
import os
import subprocess
import unittest

from aquasim_test_support import PYTHON, SOURCE_DIR, aquasim, experiment, temp_dir

SCRIPT = os.path.join(SOURCE_DIR, "analysis", "reproduction.py")
DOC = os.path.join(SOURCE_DIR, "docs", "reproduction.md")


class Reproduction(unittest.TestCase):
    def test_document_tables_match_the_current_results(self):
        directory = temp_dir(self)
        with open(DOC) as f:
            names = re.findall(r"<!-- generated: ([\w/]+) -->", f.read())
        self.assertGreaterEqual(len(names), 11)
        for name in names:
            # A thesis experiment by its name; a search by searches/NAME.
            folder, base = os.path.split(name)
            path = experiment(folder or "thesis", f"{base}.yaml")
            os.makedirs(os.path.join(directory, folder), exist_ok=True)
            result = aquasim("run", path, "-o", os.path.join(directory, f"{name}.h5"), "-q")
            # Exit 1 (a run that failed) is a result too: the C++ droptest fails.
            self.assertIn(result.returncode, (0, 1), f"{name}: {result.stderr}")
        check = subprocess.run([PYTHON, SCRIPT, "--results", directory, "--check", DOC],
                               capture_output=True, text=True, timeout=300)
        self.assertEqual(check.returncode, 0, check.stderr)
        self.assertIn("every table matches", check.stdout)

    def test_check_notices_a_changed_number(self):
        directory = temp_dir(self)
        for name in ("fig6_1_no_load",):
            aquasim("run", experiment("thesis", f"{name}.yaml"), "-o",
                    os.path.join(directory, f"{name}.h5"), "-q")
        doc = os.path.join(directory, "doc.md")
        with open(doc, "w") as f:
            f.write("<!-- generated: fig6_1_no_load -->\n| stale |\n<!-- end generated -->\n")
        check = subprocess.run([PYTHON, SCRIPT, "--results", directory, "--check", doc],
                               capture_output=True, text=True, timeout=300)
        self.assertEqual(check.returncode, 1)
        self.assertIn("fig6_1_no_load", check.stderr)


if __name__ == "__main__":
    unittest.main()
