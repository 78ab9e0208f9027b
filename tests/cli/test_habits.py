"""Habits the build enforces (docs/design-notes.md "Habits the build checks"):
no function longer than a screen, 80 lines, in the sources, tests,
benchmarks and fuzzers; and the checker itself finds what it is for."""
import os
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


if __name__ == "__main__":
    unittest.main()
