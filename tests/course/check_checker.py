"""A checker that cannot fail proves nothing: course/tools/check_lessons.py against planted lessons
(tests/course/CMakeLists.txt, `course.checker_fails`). A correct lesson passes; a wrong output line, a missing
output line, an extra output line, a wrong exit status, a command reading a missing file, an image of a missing
figure, a number typed into the prose and a malformed console block each fail, naming the lesson's line; --update
writes what the commands printed, after which the lesson passes. Standard library only.

    /usr/bin/python3 tests/course/check_checker.py GRAINPROOF WORKDIR"""
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CHECKER = ROOT / "course" / "tools" / "check_lessons.py"
failures = []


def check(ok, what):
    print(("ok   " + what.split("\n")[0]) if ok else ("FAIL " + what))
    if not ok:
        failures.append(what)


GOOD = """# A planted lesson

The snapshot has 0.25 of its 1.5e-3 in the prose, both printed below; 0.5 and 7 need no command, nor sec. 2.3.1;
an image in code, `![x](../figures/none.svg)`, is text.

```console
$ echo 0.25 1.5e-3
0.25 1.5e-3
$ printf 'a\\nb  \\n\\n'
a
b
$ grainproof --version | sed 's/[0-9.]*$/N/' \\
    | sed 's/^/lines: /'
lines: grainproof N
```

```console exit=3
$ echo refused; exit 3
refused
```

```toml
this = "is not run"
```
"""


def lesson(work, name, text):
    p = work / f"{name}.md"
    p.write_text(text)
    return p


def run(g, work, path, *extra):
    p = subprocess.run([sys.executable, str(CHECKER), "--grainproof", g, "--lesson", str(path), "--work", str(work / "scratch"),
                        *extra], capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def line_of(text, needle):
    """The 1-based number of the first line of text that starts with needle."""
    return next(k for k, l in enumerate(text.split("\n"), start=1) if l.startswith(needle))


def fails(g, work, name, text, at, needles):
    """The planted lesson fails (exit 1) with the report naming its line that starts with `at` (or, an int, that
    line number) and every needle."""
    no = at if isinstance(at, int) else line_of(text, at)
    needles = [f"{name}.md:{no}:"] + needles
    rc, out = run(g, work, lesson(work, name, text))
    check(rc == 1 and all(n in out for n in needles), f"{name}: exit 1 naming {needles}" + ("" if rc == 1 else f" (exit {rc})")
          + ("" if all(n in out for n in needles) else f"\n{out}"))


def main():
    g, work = sys.argv[1], Path(sys.argv[2])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    rc, out = run(g, work, lesson(work, "good", GOOD))
    check(rc == 0 and "ok good.md: 4 commands" in out, f"the correct lesson passes\n{out}")

    n = len(GOOD.split("\n"))
    fails(g, work, "wrong_line", GOOD.replace("0.25 1.5e-3\n$ printf", "0.25 1.6e-3\n$ printf"), "0.25 1.6e-3",
          ["expected: '0.25 1.6e-3'", "got:      '0.25 1.5e-3'"])
    fails(g, work, "missing_line", GOOD.replace("a\nb\n$ grainproof", "a\n$ grainproof"), "$ grainproof",
          ["expected: (nothing)", "got:      'b'"])
    fails(g, work, "extra_line", GOOD.replace("lines: grainproof N\n", "lines: grainproof N\nlines: 2\n"), "lines: 2",
          ["expected: 'lines: 2'", "got:      (nothing)"])
    fails(g, work, "wrong_exit", GOOD.replace("console exit=3", "console exit=2"), "$ echo refused",
          ["exited 3, the lesson expects 2"])
    fails(g, work, "exit_not_zero", GOOD.replace("$ echo 0.25 1.5e-3", "$ echo 0.25 1.5e-3; false"), "$ echo 0.25",
          ["exited 1, the lesson expects 0"])
    missing = GOOD.replace("```toml", "```console\n$ cat data/no-such-lesson/scene.toml\n```\n\n```toml")
    fails(g, work, "missing_file", missing, "$ cat data/no-such", ["exited 1", "No such file"])
    fails(g, work, "missing_figure", GOOD + "\n![A figure](../figures/no-such-figure.svg)\n", n + 1,
          ["no-such-figure.svg' does not exist"])
    fails(g, work, "typed_number", GOOD + "\nThe strain is 0.0123, typed by hand.\n", n + 1,
          ["the number 0.0123 in the prose occurs in no console block"])
    fails(g, work, "bad_info", GOOD.replace("console exit=3", "console exit=three"), "```console exit=three",
          ["'console exit=N'"])
    fails(g, work, "unclosed", GOOD + "\n```console\n$ echo x\n", n + 1, ["never closed"])
    fails(g, work, "output_first", GOOD.replace("```console\n$ echo 0.25", "```console\nstray\n$ echo 0.25"), "stray",
          ["output before the first command"])

    # --update writes what was printed; the lesson then passes, and a second update changes nothing
    p = lesson(work, "stale", GOOD.replace("0.25 1.5e-3\n$ printf", "0.25 1.6e-3\n$ printf").replace("a\nb\n$", "$"))
    rc, out = run(g, work, p, "--update")
    check(rc == 1 and "updated" in out and p.read_text() == GOOD,
          f"--update rewrites the expected outputs\n{out}\n{p.read_text()}")
    rc, out = run(g, work, p)
    check(rc == 0, f"the updated lesson passes\n{out}")

    rc, out = run(g, work, work / "no-such.md")
    check(rc == 2 and "no such file" in out, f"a missing --lesson file is a usage error (exit 2)\n{out}")
    if failures:
        print(f"course.checker_fails: {len(failures)} checks failed")
        return 1
    print("course.checker_fails: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
