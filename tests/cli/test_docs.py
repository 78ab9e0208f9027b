"""The project's documents stand on their own: no file points outside the
repository (a user's clone has only the repository), every relative link in
the README and docs/ resolves, and every source file the model reference
(docs/model.md) and the design notes name exists."""
import os
import re
import unittest

from aquasim_test_support import SOURCE_DIR

# What the product's files must not point to: the development notes that
# live beside the repository, not in it.
OUTSIDE = re.compile(r"\.\./shared|\bMODEL\.md|\bDESIGN\.md")
CHECKED = ["src", "tests", "bench", "docs", "experiments", "schemas", "analysis", "scripts",
           "fuzz", "README.md", "Makefile", "CMakeLists.txt"]
TEXT = (".h", ".cc", ".py", ".md", ".yaml", ".json", ".sh", ".txt", ".mk", ".tsv", ".dict",
        "Makefile")


def product_files():
    for entry in CHECKED:
        path = os.path.join(SOURCE_DIR, entry)
        if os.path.isfile(path):
            yield path
        for directory, _, names in os.walk(path):
            for name in names:
                if name.endswith(TEXT):
                    yield os.path.join(directory, name)


def source_basenames():
    names = set()
    for tree in ("src", "tests", "bench"):
        for directory, _, files in os.walk(os.path.join(SOURCE_DIR, tree)):
            names.update(files)
    return names


def read(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        return f.read()


class Documents(unittest.TestCase):
    def test_nothing_points_outside_the_repository(self):
        this = os.path.abspath(__file__)
        found = []
        for path in product_files():
            if os.path.abspath(path) == this:
                continue
            for number, line in enumerate(read(path).split("\n"), 1):
                if OUTSIDE.search(line):
                    found.append(f"{os.path.relpath(path, SOURCE_DIR)}:{number}: {line.strip()}")
        self.assertEqual(found, [], "\n".join(found))

    def test_relative_links_resolve(self):
        pages = [os.path.join(SOURCE_DIR, "README.md")] + [
            os.path.join(SOURCE_DIR, "docs", name)
            for name in os.listdir(os.path.join(SOURCE_DIR, "docs")) if name.endswith(".md")]
        broken = []
        for page in pages:
            for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", read(page)):
                if re.match(r"[a-z]+:", target):
                    continue  # a URL
                if not os.path.exists(os.path.join(os.path.dirname(page), target)):
                    broken.append(f"{os.path.relpath(page, SOURCE_DIR)} -> {target}")
        self.assertEqual(broken, [], "\n".join(broken))

    def test_the_source_files_the_references_name_exist(self):
        sources = source_basenames()
        missing = []
        for name in ("model.md", "design-notes.md"):
            page = os.path.join(SOURCE_DIR, "docs", name)
            # Table rows of the design notes name the files a new part would add.
            text = "\n".join(line for line in read(page).split("\n") if not line.startswith("|"))
            for file in set(re.findall(r"`(?:[\w/]+/)?(\w+\.(?:h|cc))`", text)):
                if file not in sources:
                    missing.append(f"docs/{name}: {file}")
        self.assertEqual(missing, [], "\n".join(missing))


if __name__ == "__main__":
    unittest.main()
