#!/usr/bin/python3
"""Check verify/thesis-printed.json: the one data file of the values printed in the thesis.

Checks the form only, never the values (comparing them with the exact theory is the reports' job):
  * the file is JSON with a non-empty "source" and a list "entries";
  * every entry has the fields where, what, quantity, printed, and no field outside the schema
    (verify/thesis-printed.md);
  * "where" names an equation, table, figure or section number;
  * "quantity" is a '/'-separated path without empty segments or white space;
  * "printed" is a string, a vector of strings or a rectangular matrix of strings (null allowed
    only for the blank entries of a matrix);
  * every printed string parses with SymPy to a finite real number using only sqrt and pi, unless
    the entry is "kind": "label" (text such as a cell name or a face shape, compared verbatim);
  * no entry is repeated.

Usage: check_thesis_printed.py [FILE]      (default: thesis-printed.json beside this script)
       check_thesis_printed.py --self-test (feeds broken entries and requires each to be rejected)
Exit status 0 when the file passes, 1 with one line per problem otherwise.
"""
import json
import os
import re
import sys

import sympy
from sympy.parsing.sympy_parser import parse_expr, standard_transformations

REQUIRED = ("where", "what", "quantity", "printed")
OPTIONAL = ("units", "note", "match", "role", "kind", "compare_to")
ALLOWED_VALUES = {"match": {"member"}, "role": {"input"}, "kind": {"label"}}
WHERE_RULE = re.compile(r"(eq\.|Table|Fig\.|sec\.)\s*\d")
PATH_RULE = re.compile(r"^[^/\s]+(/[^/\s]+)*$")
NUMBER = re.compile(r"(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")
NAMES = re.compile(r"[A-Za-z_]\w*")
CHARS = re.compile(r"^[0-9A-Za-z_+\-*/(). ]+$")
FUNCTIONS = {"sqrt": sympy.sqrt, "pi": sympy.pi}


def expression_problem(text):
    """None if `text` is a printed number in SymPy syntax, else the rule it breaks."""
    if not text.strip():
        return "must not be empty"
    if "^" in text:
        return "must write powers as ** (SymPy reads ^ as xor)"
    if not CHARS.match(text):
        return "may contain only digits, letters, + - * / ( ) . and spaces"
    names = set(NAMES.findall(NUMBER.sub(" ", text)))
    unknown = names - set(FUNCTIONS)
    if unknown:
        return "may use only the names sqrt and pi, not %s" % ", ".join(sorted(unknown))
    try:
        expr = parse_expr(text, local_dict=dict(FUNCTIONS), transformations=standard_transformations)
    except Exception as err:  # SymPy raises several types for bad syntax
        return "does not parse with SymPy (%s)" % type(err).__name__
    if not isinstance(expr, sympy.Basic) or expr.free_symbols:
        return "must be a number, not an expression in symbols"
    value = sympy.N(expr, 30)
    if not (value.is_real and value.is_finite):
        return "must evaluate to a finite real number (got %s)" % value
    return None


def shape_problems(printed, is_label):
    """Yield (location, value, rule) for every malformed part of a printed value."""
    def leaf(loc, v, blank_ok):
        if v is None:
            if not blank_ok:
                yield loc, v, "null is allowed only for a blank matrix entry"
            return
        if not isinstance(v, str):
            yield loc, v, "must be a string"
            return
        if is_label:
            if not v.strip():
                yield loc, v, "a label must not be empty"
            return
        rule = expression_problem(v)
        if rule:
            yield loc, v, rule

    if isinstance(printed, list):
        if not printed:
            yield "printed", printed, "must not be an empty array"
            return
        if all(isinstance(r, list) for r in printed):
            widths = {len(r) for r in printed}
            if len(widths) != 1 or 0 in widths:
                yield "printed", printed, "matrix rows must all have the same non-zero length"
            for i, row in enumerate(printed):
                for j, v in enumerate(row):
                    yield from leaf("printed[%d][%d]" % (i, j), v, True)
            if all(v is None for row in printed for v in row):
                yield "printed", printed, "a matrix must have at least one printed entry"
        elif any(isinstance(r, list) for r in printed):
            yield "printed", printed, "must be a vector or a matrix, not a mix"
        else:
            for i, v in enumerate(printed):
                yield from leaf("printed[%d]" % i, v, False)
    else:
        yield from leaf("printed", printed, False)


def check(doc):
    """Return a list of problem lines for the parsed document."""
    problems = []
    if not isinstance(doc, dict):
        return ["top level: must be an object with 'source' and 'entries'"]
    extra = set(doc) - {"source", "entries"}
    if extra:
        problems.append("top level: unknown field(s) %s (rule: only 'source' and 'entries')" % sorted(extra))
    if not isinstance(doc.get("source"), str) or not doc.get("source", "").strip():
        problems.append("top level: field 'source' must be a non-empty string")
    entries = doc.get("entries")
    if not isinstance(entries, list) or not entries:
        problems.append("top level: field 'entries' must be a non-empty array")
        return problems
    seen = {}
    for n, entry in enumerate(entries):
        if not isinstance(entry, dict):
            problems.append("entry %d: must be an object" % n)
            continue
        tag = "entry %d (where %r)" % (n, entry.get("where"))
        for key in REQUIRED:
            if key not in entry:
                problems.append("%s: field '%s' is missing (rule: every entry has %s)" % (tag, key, ", ".join(REQUIRED)))
        for key in set(entry) - set(REQUIRED) - set(OPTIONAL):
            problems.append("%s: field '%s' is not in the schema (allowed: %s)" % (tag, key, ", ".join(REQUIRED + OPTIONAL)))
        for key in ("where", "what", "quantity", "units", "note", "match", "role", "kind", "compare_to"):
            if key in entry and (not isinstance(entry[key], str) or not entry[key].strip()):
                problems.append("%s: field '%s' value %r must be a non-empty string" % (tag, key, entry[key]))
        for key, allowed in ALLOWED_VALUES.items():
            if isinstance(entry.get(key), str) and entry[key] not in allowed:
                problems.append("%s: field '%s' value %r must be one of %s" % (tag, key, entry[key], sorted(allowed)))
        if isinstance(entry.get("where"), str) and not WHERE_RULE.search(entry["where"]):
            problems.append("%s: field 'where' value %r must name an eq./Table/Fig./sec. number" % (tag, entry["where"]))
        for key in ("quantity", "compare_to"):
            if isinstance(entry.get(key), str) and not PATH_RULE.match(entry[key]):
                problems.append("%s: field '%s' value %r must be a '/'-separated path without empty segments "
                                "or spaces" % (tag, key, entry[key]))
        if "printed" in entry:
            for loc, value, rule in shape_problems(entry["printed"], entry.get("kind") == "label"):
                problems.append("%s: field '%s' value %r %s" % (tag, loc, value, rule))
        key = json.dumps([entry.get(k) for k in ("where", "quantity", "printed")], sort_keys=True)
        if key in seen:
            problems.append("%s: repeats entry %d (same where, quantity and printed)" % (tag, seen[key]))
        else:
            seen[key] = n
    return problems


def self_test():
    """Every broken variant of a good entry must be rejected; the good one must pass."""
    good = {"where": "eq. 90", "what": "volume fraction", "quantity": "volume_fraction", "printed": "pi/(3*sqrt(2))"}
    assert check({"source": "s", "entries": [good]}) == [], check({"source": "s", "entries": [good]})
    broken = [
        dict(good, printed="pi/(3*sqrt(2)"),          # unbalanced parenthesis
        dict(good, printed="sqrt(2)^2"),              # ^ instead of **
        dict(good, printed="trapezoid"),              # a word but not a label
        dict(good, printed="1/0"),                    # not finite
        dict(good, printed="sqrt(-2)"),               # not real
        dict(good, printed=["1", None, "0"]),         # null in a vector
        dict(good, printed=[["1", "0"], ["1"]]),      # ragged matrix
        dict(good, printed=[]),                       # empty
        dict(good, printed=3),                        # not a string
        dict(good, where="Drummen p. 41"),            # no equation/table number
        dict(good, quantity="a//b"),                  # empty path segment
        dict(good, match="nearest"),                  # unknown match rule
        dict(good, unit="l^2"),                       # misspelt optional field
        {k: v for k, v in good.items() if k != "quantity"},  # missing field
    ]
    for bad in broken:
        if not check({"source": "s", "entries": [bad]}):
            print("self-test: broken entry was accepted: %r" % bad)
            return 1
    if not check({"source": "s", "entries": [good, dict(good)]}):
        print("self-test: a repeated entry was accepted")
        return 1
    label = dict(good, printed=["1-2-3-8", "1-8-9-10"], kind="label")
    if check({"source": "s", "entries": [label]}):
        print("self-test: a label entry was rejected")
        return 1
    print("self-test: ok (%d broken variants rejected)" % len(broken))
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    path = argv[1] if len(argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                      "thesis-printed.json")
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    except (OSError, ValueError) as err:
        print("%s: cannot read as JSON: %s" % (path, err))
        return 1
    problems = check(doc)
    for line in problems:
        print("%s: %s" % (path, line))
    if problems:
        print("%s: %d problem(s)" % (path, len(problems)))
        return 1
    print("%s: ok, %d entries" % (path, len(doc["entries"])))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
