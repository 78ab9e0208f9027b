"""Reading the YAML texts of a results file (/experiment/resolved, /merged,
text columns of /parameters) with the program's rules, not PyYAML's YAML
1.1 ones: PyYAML's safe_load reads 050 as octal 40, 1e-6 and 1.5e2 as text
(its floats need a dot and a signed exponent), yes/no/on/off as booleans,
1:30 as 90 and 2024-01-01 as a date, where the program (yaml-cpp and
src/config/number_text.cc) reads plain decimals and YAML 1.2's core schema.

Here, as in YAML 1.2's core schema: null is ~, null, Null, NULL or empty;
booleans are true/True/TRUE and false/False/FALSE; a number is a plain
decimal [-+]?(digits[.digits] | .digits)([eE][-+]?digits)? (an int when it
is only digits) or .inf, -.inf, .nan; everything else is text. What the
program refuses, and a reader could take two ways, is refused with
ResultsError: hexadecimal and octal (0x10, 0o17) and decimals with leading
zeros (050, 007.5).
"""
import math
import re

import yaml

from .files import ResultsError, text

_DECIMAL = re.compile(r"^[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?$")
_INTEGER = re.compile(r"^[-+]?[0-9]+$")
_LEADING_ZERO = re.compile(r"^[-+]?0[0-9]")
_SPECIAL = {".inf": math.inf, "+.inf": math.inf, "-.inf": -math.inf, ".nan": math.nan}
_SPECIAL_TEXT = re.compile(r"^(?:[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$")
_RADIX = re.compile(r"^[-+]?0(?:[xX][0-9a-fA-F]+|[oO][0-7]+)$")
_REFUSED = "tag:aquasim,2024:refused-number"


class ProgramLoader(yaml.SafeLoader):
    """PyYAML's safe loader with the program's scalar rules (see above)."""


ProgramLoader.yaml_implicit_resolvers = {}
ProgramLoader.add_implicit_resolver(
    "tag:yaml.org,2002:null", re.compile(r"^(?:~|null|Null|NULL|)$"), ["~", "n", "N", ""])
ProgramLoader.add_implicit_resolver(
    "tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
    list("tTfF"))
ProgramLoader.add_implicit_resolver("tag:yaml.org,2002:int", _INTEGER, list("-+0123456789"))
ProgramLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(_DECIMAL.pattern + "|" + _SPECIAL_TEXT.pattern), list("-+0123456789."))
ProgramLoader.add_implicit_resolver(_REFUSED, _RADIX, list("-+0"))


def _refuse(node, value, why):
    raise yaml.constructor.ConstructorError(
        None, None, f"'{value}' {why}: aquasim reads decimal numbers without leading zeros, so "
        "this script does not guess what it meant", node.start_mark)


def _number(loader, node):
    value = loader.construct_scalar(node)
    if _SPECIAL_TEXT.match(value):
        return _SPECIAL[value.lower()]
    if not _DECIMAL.match(value):
        _refuse(node, value, "is not a decimal number")
    if _LEADING_ZERO.match(value):
        _refuse(node, value, "has a leading zero (YAML 1.1 reads it as octal, YAML 1.2 as "
                             "decimal)")
    return int(value) if _INTEGER.match(value) else float(value)


def _radix(loader, node):
    _refuse(node, loader.construct_scalar(node), "is hexadecimal or octal")


def _boolean(loader, node):
    return loader.construct_scalar(node).lower() == "true"


ProgramLoader.add_constructor("tag:yaml.org,2002:int", _number)
ProgramLoader.add_constructor("tag:yaml.org,2002:float", _number)
ProgramLoader.add_constructor("tag:yaml.org,2002:bool", _boolean)
ProgramLoader.add_constructor(_REFUSED, _radix)


def load(source, what="YAML text"):
    """The value of a YAML text read with the program's rules; ResultsError
    naming `what` for text it cannot read."""
    try:
        return yaml.load(text(source), Loader=ProgramLoader)
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark
        where = f" line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        raise ResultsError(f"{what}{where}: {e.problem}") from e
    except yaml.YAMLError as e:
        raise ResultsError(f"{what}: {e}") from e


def experiment_text(f, path, name="resolved"):
    """/experiment/NAME of an open results file, read with load()."""
    if f"experiment/{name}" not in f:
        raise ResultsError(f"{path}: no /experiment/{name} (not a results file of this layout)")
    return load(f[f"experiment/{name}"][()], f"{path}: /experiment/{name}")
