"""Habits the build enforces (docs/design-notes.md "Habits the build checks"):
no function longer than a screen, 80 lines, in the sources, tests,
benchmarks and fuzzers; and the checker itself finds what it is for."""
import json
import os
import re
import subprocess
import sys
import textwrap
import unittest

from aquasim_test_support import PYTHON, SOURCE_DIR, temp_dir

sys.path.insert(0, os.path.join(SOURCE_DIR, "scripts"))
import function_lengths  # noqa: E402

CHECKER = os.path.join(SOURCE_DIR, "scripts", "function_lengths.py")


def lengths(code):
    return {name: last - first + 1 for name, first, last in function_lengths.functions(code)}


def function_of(lines, name="Long", signature_lines=1):
    """A function NAME whose declaration and braces take `lines` lines."""
    head = f"int {name}(int a,\n" + "        int b,\n" * (signature_lines - 1)
    head = head.rstrip(",\n") + ") {\n" if signature_lines > 1 else f"int {name}(int a) {{\n"
    body = "  a += 1;\n" * (lines - 2 - signature_lines)
    return head + body + "  return a;\n}\n"


class FunctionLengthTest(unittest.TestCase):
    def test_every_function_of_the_tree_fits_a_screen(self):
        result = subprocess.run([PYTHON, CHECKER, "src", "tests", "bench", "fuzz"], cwd=SOURCE_DIR,
                                capture_output=True, text=True, timeout=120)
        self.assertEqual(result.returncode, 0, result.stderr)

    def test_a_function_of_81_lines_is_refused_and_one_of_80_is_not(self):
        directory = temp_dir(self)
        for lines, code in ((80, 0), (81, 1)):
            path = os.path.join(directory, f"f{lines}.cc")
            with open(path, "w") as f:
                f.write("namespace a {\nnamespace {\n" + function_of(lines) + "}\n}\n")
            with open(path) as f:
                self.assertEqual(lengths(f.read()), {"Long": lines})
            result = subprocess.run([PYTHON, CHECKER, path], capture_output=True, text=True,
                                    timeout=60)
            self.assertEqual(result.returncode, code, result.stderr)
            if code:
                self.assertIn(f"{path}:3: Long is 81 lines (limit 80)", result.stderr)

    def test_a_declaration_over_several_lines_counts_from_its_first(self):
        self.assertEqual(lengths(function_of(20, signature_lines=4)), {"Long": 20})

    def test_classes_namespaces_and_initialisers_are_no_functions_but_their_methods_are(self):
        code = textwrap.dedent("""\
            namespace n {
            struct S {
              int x{0};
              std::array<int, 2> y = {1, 2};
              S() : x{1}, y{} {
                x = 2;
              }
              int Get() const override { return x; }
            };
            enum class E { kA, kB };
            const auto kLambda = [](int v) {
              return v;
            };
            extern "C" {
            int C(void) {
              return 0;
            }
            }
            }  // namespace n
            """)
        self.assertEqual(lengths(code), {"S": 3, "Get": 1, "C": 3})

    def test_braces_in_comments_strings_and_lambdas_do_not_end_a_function(self):
        code = textwrap.dedent("""\
            void F() {
              // a } in a comment
              const char* s = "}";  /* } */
              const char c = '}';
              auto raw = R"x(})x";
              auto g = [&] {
                return 1;
              };
            }
            """)
        self.assertEqual(lengths(code), {"F": 9})


def virtuals_of(header, name):
    """The names of the virtual functions class NAME of HEADER declares."""
    with open(os.path.join(SOURCE_DIR, header)) as f:
        text = f.read()
    body = re.search(r"^class " + name + r"\b[^{]*\{(.*?)^\};", text, re.S | re.M).group(1)
    return sorted(re.findall(r"virtual [^;{(]*?\b(\w+)\(", body.replace("~", "DESTRUCTOR_")))


class ModelInterfaceTest(unittest.TestCase):
    """The model interface holds what differs between models, nothing an
    integrator or the simulator could own (docs/design-notes.md "Models as
    parts"): a new virtual is a decision, made here and in the notes."""

    def test_the_model_interface_is_its_sixteen_virtuals(self):
        system = virtuals_of("src/integrators/continuous_system.h", "ContinuousSystem")
        model = virtuals_of("src/sim/hybrid_model.h", "HybridModel")
        self.assertEqual(system, sorted(["DESTRUCTOR_ContinuousSystem", "StateSize", "Derivatives",
                                         "StateComponents", "HeldOverIntervals", "Guards",
                                         "AtStepEnd", "Mechanical"]))
        self.assertEqual(model, sorted(["InitialState", "ControlPeriod", "ControlTick", "Outputs",
                                        "Project", "DivergenceGuard", "MakeMetricsObserver",
                                        "SaveState", "RestoreState"]))
        self.assertEqual(len(system) - 1 + len(model), 16)


class RecipesKeptTrue(unittest.TestCase):
    """The touch points docs/design-notes.md's recipes name outside the
    C++ registration, checked so that none is forgotten."""

    def test_the_replays_ground_reader_knows_every_ground_of_the_program(self):
        sys.path.insert(0, os.path.join(SOURCE_DIR, "analysis"))
        from aquasim import ground  # noqa: E402
        with open(os.path.join(SOURCE_DIR, "schemas", "experiment.schema.json")) as f:
            schema = json.load(f)
        types = set()
        for model in schema["properties"]["model"]["oneOf"]:
            spec = model.get("properties", {}).get("ground")
            for variant in (spec or {}).get("oneOf", []):
                types.add(variant["properties"]["type"]["const"])
        self.assertIn("slope", types)
        self.assertEqual(types, set(ground.KNOWN_TYPES))


if __name__ == "__main__":
    unittest.main()
