#!/usr/bin/env python3
"""The project's function-length habit, checked: no C++ function (or test
body) longer than a screen, 80 lines from the line its declaration starts on
to its closing brace (docs/design-notes.md "Habits the build checks").

    scripts/function_lengths.py [--limit N] [--top K] PATH...

PATHs are files or folders (their *.cc, *.h, *.cpp searched). Prints each
function over the limit as FILE:LINE: NAME is N lines (limit L) and exits 1
if there is one; --top K also lists the K longest functions.

It reads the code, not a compiler's view of it: comments, string and
character literals (raw strings too) are blanked, then braces are matched.
A brace at namespace or class scope that follows a parameter list (its
declaration has a `)` and no `=`) opens a function; its lambdas and local
classes count in it. Braces of namespaces, classes, enums, `extern "C"` and
initialisers open no function.
"""
import argparse
import pathlib
import re
import sys

SOURCE_SUFFIXES = {".cc", ".h", ".cpp", ".hpp"}
SCOPE_KEYWORD = re.compile(r"\b(namespace|class|struct|union|enum|extern)\b")
INITIALISER_LIST = re.compile(r"(?<!:):(?!:)")
BODY_KEYWORDS = {"const", "override", "final", "noexcept", "mutable", "try"}
NAME_BEFORE_PARAMETERS = re.compile(r"([A-Za-z_~][A-Za-z_0-9:<>~]*)\s*\(")


def blank_literals(text):
    """The text with comments and literals replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
        elif c == "R" and text.startswith('R"', i) and not (i and text[i - 1].isalnum()):
            opening = text.find("(", i + 2)
            delimiter = text[i + 2:opening]
            j = text.find(")" + delimiter + '"', opening)
            j = n if j < 0 else j + len(delimiter) + 2
        elif c in "\"'" and not (c == "'" and i and text[i - 1].isalnum()):
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            j += 1
        else:
            out.append(c)
            i += 1
            continue
        out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
        i = j
    return "".join(out)


def initialises_member(declaration):
    """Whether a brace after `declaration` opens a member's initialiser of
    a constructor's list (`S() : x_{1} {`), not the constructor's body."""
    after_parameters = declaration[declaration.rfind(")") + 1:] if ")" in declaration else ""
    if not INITIALISER_LIST.search(after_parameters):
        return False
    last = re.search(r"([A-Za-z_][A-Za-z_0-9]*)\s*$", declaration)
    return bool(last) and last.group(1) not in BODY_KEYWORDS


def functions(text):
    """(name, first line, last line) of each function in C++ source text."""
    code = blank_literals(text)
    found = []
    # Each open brace: "scope" (namespace, class: functions may start in
    # it), "function" (with its name and first line) or "other".
    stack = []
    statement_start = 0  # where the declaration being read began
    line = 1
    for i, c in enumerate(code):
        if c == "\n":
            line += 1
            continue
        at_scope = all(kind == "scope" for kind, *_ in stack)
        if c == ";" and at_scope:
            statement_start = i + 1
        elif c == "{":
            if not at_scope:
                stack.append(("other",))
                continue
            declaration = code[statement_start:i]
            head = declaration.split("(", 1)[0]
            if SCOPE_KEYWORD.search(head) or "(" not in declaration:
                stack.append(("scope",) if SCOPE_KEYWORD.search(head) else ("other",))
                if stack[-1][0] == "scope":
                    statement_start = i + 1
                continue
            if "=" in head or initialises_member(declaration):
                stack.append(("other",))  # an initialiser (a lambda's too)
                continue
            offset = len(declaration) - len(declaration.lstrip())
            first = code.count("\n", 0, statement_start + offset) + 1
            match = NAME_BEFORE_PARAMETERS.search(declaration)
            name = match.group(1) if match else declaration.strip().split("\n")[0]
            stack.append(("function", name, first))
        elif c == "}" and stack:
            kind, *rest = stack.pop()
            if kind == "function":
                found.append((rest[0], rest[1], line))
            if kind in ("function", "scope") and all(k == "scope" for k, *_ in stack):
                statement_start = i + 1
    return found


def source_files(paths):
    for path in map(pathlib.Path, paths):
        if path.is_dir():
            yield from sorted(p for p in path.rglob("*") if p.suffix in SOURCE_SUFFIXES)
        else:
            yield path


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("paths", nargs="+")
    parser.add_argument("--limit", type=int, default=80, help="most lines a function may have")
    parser.add_argument("--top", type=int, default=0, help="also list the K longest functions")
    args = parser.parse_args()
    every, over = [], []
    for path in source_files(args.paths):
        for name, first, last in functions(path.read_text(encoding="utf-8")):
            length = last - first + 1
            every.append((length, f"{path}:{first}: {name} is {length} lines"))
            if length > args.limit:
                over.append(every[-1][1])
    for _, text in sorted(every, reverse=True)[:args.top]:
        print(text)
    for text in over:
        print(f"{text} (limit {args.limit})", file=sys.stderr)
    if over:
        print(f"{len(over)} function(s) longer than {args.limit} lines: split them "
              "(docs/design-notes.md)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
