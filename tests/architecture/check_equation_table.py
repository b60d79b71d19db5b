#!/usr/bin/env python3
"""ARCHITECTURE.md's equation table is true: every row's function is defined in the file it names, and that file
cites the row's equation number (``eq. (N)`` or ``eqs. (N)-(M)``) so a reader with the thesis open finds it.

Rows look like ``| eq. (117) | contact time | `physics::contact_time` | `lib/physics/contact_time.hpp` |``.
Usage: check_equation_table.py ROOT | --self-test
"""
import os
import re
import sys
import tempfile

ROW = re.compile(r"^\|\s*((?:eqs?|sec)\.[^|]*?)\s*\|\s*([^|]*?)\s*\|\s*`([^`]+)`\s*\|\s*`([^`]+)`\s*\|\s*$")


def rows(architecture_text):
    out, inside = [], False
    for line in architecture_text.splitlines():
        if line.startswith("## "):
            inside = line.strip().lower().startswith("## equations")
            continue
        if inside:
            m = ROW.match(line)
            if m:
                out.append(m.groups())
    return out


def equation_numbers(cell):
    return re.findall(r"\(?(\d+)\)?", cell)


def defines(text, name):
    """A definition of `name` (a function or function template): name followed by ( or <...>( at a declaration."""
    pattern = re.compile(r"(^|[\s*&:>])" + re.escape(name) + r"\s*(<[^;{}()]*>)?\s*\([^;]*\)\s*(const\s*)?(noexcept\s*)?(->[^{;]*)?\{", re.M | re.S)
    return pattern.search(text) is not None


def check(root):
    path = os.path.join(root, "ARCHITECTURE.md")
    table = rows(open(path, encoding="utf-8").read())
    errors = []
    if len(table) < 5:
        errors.append(f"ARCHITECTURE.md: the '## Equations' table has {len(table)} rows (expected the table of equations)")
    for eq, what, function, file in table:
        full = os.path.join(root, file)
        if not os.path.isfile(full):
            errors.append(f"{eq} ({what}): file {file} does not exist")
            continue
        text = open(full, encoding="utf-8").read()
        name = function.split("::")[-1]
        if not defines(text, name):
            errors.append(f"{eq} ({what}): {file} defines no function {function}")
        if eq.startswith("sec."):
            section = eq.split()[1]
            cited = [section] if re.search(r"sec\.\s*" + re.escape(section) + r"\b", text) else []
        else:
            cited = [n for n in equation_numbers(eq) if re.search(r"eqs?\.\s*\(?[\d\s(),/-]*\b" + n + r"\b", text)]
        if not cited:
            errors.append(f"{eq} ({what}): {file} does not cite {eq} in a comment")
    return table, errors


def self_test():
    with tempfile.TemporaryDirectory() as d:
        os.makedirs(os.path.join(d, "lib"))
        with open(os.path.join(d, "lib", "f.hpp"), "w") as f:
            f.write("// eq. (11) stress\ntemplate <class T>\nT stress_sum(const T& a) {\n  return a;\n}\n")
        good = "| eq. (11) | stress | `physics::stress_sum` | `lib/f.hpp` |\n"
        bad_fn = "| eq. (11) | stress | `physics::missing` | `lib/f.hpp` |\n"
        bad_eq = "| eq. (117) | time | `physics::stress_sum` | `lib/f.hpp` |\n"
        bad_file = "| eq. (11) | stress | `physics::stress_sum` | `lib/nope.hpp` |\n"
        for body, expect in [(good * 5, None), (good * 4 + bad_fn, "defines no function"), (good * 4 + bad_eq, "does not cite"),
                             (good * 4 + bad_file, "does not exist"), (good, "expected the table")]:
            with open(os.path.join(d, "ARCHITECTURE.md"), "w") as f:
                f.write("# x\n\n## Equations\n\n| equation | what | function | file |\n|---|---|---|---|\n" + body + "\n## Next\n")
            _, errors = check(d)
            if expect is None and errors:
                sys.exit(f"self-test: a true table was rejected: {errors}")
            if expect is not None and not any(expect in e for e in errors):
                sys.exit(f"self-test: expected an error containing '{expect}', got {errors}")
    print("self-test: 5 tables judged as expected")


if __name__ == "__main__":
    if sys.argv[1:] == ["--self-test"]:
        self_test()
        sys.exit(0)
    table, errors = check(sys.argv[1])
    for e in errors:
        print("ARCHITECTURE.md equation table:", e, file=sys.stderr)
    print(f"{len(table)} equations, {len(errors)} errors")
    sys.exit(1 if errors else 0)
