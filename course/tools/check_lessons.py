"""Run the course's lessons and compare what every command prints with the lesson text (course/README.md,
"The lesson convention").

    /usr/bin/python3 course/tools/check_lessons.py --grainproof build/release/lib/cli/grainproof
    /usr/bin/python3 course/tools/check_lessons.py --grainproof G --lesson course/lessons/02-bestfit.md
    /usr/bin/python3 course/tools/check_lessons.py --grainproof G --lesson L --update   # write what was printed

A lesson is a Markdown file course/lessons/NN-<slug>.md. Every fenced block whose info string is `console` (or
`console exit=N`) is run: a line starting with "$ " is a command (bash; a command line ending in a backslash
continues on the next line, as in bash), the lines after it up to the next "$ " line or the end of the block are
its expected standard output, compared verbatim (trailing whitespace of each line and trailing empty lines
stripped; standard error is not compared, `2>&1` puts it in). The exit status must be 0, or N for a block
`console exit=N`. All console blocks of one lesson run in order, in one scratch directory that starts as a copy
of course/ (the folder whose lessons/ holds the lesson; else the one beside this checker), with the directory of --grainproof first on PATH. Besides the commands, a lesson fails on:
- an image or link to a relative path that does not exist (from the lesson's folder in the source tree);
- a fence that is not closed, or an info string `console ...` other than `console` and `console exit=N`;
- a number in the prose (outside fenced blocks) written with a decimal point and at least two significant
  digits, or with an exponent (1.5, 0.25, 2e-3), that occurs nowhere in the lesson's console blocks: the
  numbers of a lesson come from commands the reader can run, never typed by hand (section numbers, "sec. 2.3",
  are not numbers).
`--index` also checks (`--index-only`: only checks) course/README.md: every lesson is linked from it and every link in it exists.

Reports the first difference of each lesson as `FILE:LINE: expected ... / got ...`. Exit 0 when every lesson
passed, 1 when one failed, 2 on a usage error. --update rewrites each console block's expected output with
what the commands printed (read the diff before committing it). Standard library only."""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

COURSE = Path(__file__).resolve().parents[1]
FENCE = re.compile(r"^(`{3,}|~{3,})\s*(.*?)\s*$")
CONSOLE = re.compile(r"^console(?:\s+exit=(\d+))?$")
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
# a decimal number (1.5, -0.25, 3.0e-4) or one with an exponent (2e-3), not part of a dotted section number
NUMBER = re.compile(r"(?<![\w.])[-+]?(?:\d+\.\d+(?:[eE][-+]?\d+)?|\d+[eE][-+]?\d+)(?![\w]|\.\d)")
CODE = re.compile(r"(`+)[^`].*?\1")  # a code span: a link inside it is text
SECTION = re.compile(r"\b(?:secs?|sections?|ch|chapters?)\.?\s*(?:\d+(?:\.\d+)*\s*(?:,|and|-|to)\s*)*$", re.I)


class Command:
    def __init__(self, line, text, exit_status):
        self.line = line  # 1-based line of the "$ " line in the lesson
        self.text = text  # the bash command
        self.exit = exit_status
        self.expected = []  # (line number, text)


class Lesson:
    def __init__(self, path):
        self.path = path
        self.lines = path.read_text(encoding="utf-8").split("\n")
        self.blocks = []  # list of (first line index of content, last line index exclusive, [Command])
        self.errors = []
        self.prose = []  # (line number, text) outside fenced blocks
        self.console_text = []
        self.parse()

    def error(self, line, msg):
        self.errors.append(f"{self.path}:{line}: {msg}")

    def parse(self):
        i, n = 0, len(self.lines)
        while i < n:
            m = FENCE.match(self.lines[i])
            if not m:
                self.prose.append((i + 1, self.lines[i]))
                i += 1
                continue
            fence, info = m.group(1), m.group(2)
            j = i + 1
            while j < n:
                c = FENCE.match(self.lines[j])
                if c and c.group(1)[0] == fence[0] and len(c.group(1)) >= len(fence) and c.group(2) == "":
                    break
                j += 1
            if j == n:
                self.error(i + 1, f"the fence {fence}{info} is never closed")
                return
            if info.split()[:1] == ["console"]:
                c = CONSOLE.match(info)
                if not c:
                    self.error(i + 1, f"info string '{info}': a console block is 'console' or 'console exit=N'")
                else:
                    self.blocks.append((i + 1, j, self.commands(i + 1, j, int(c.group(1) or 0))))
                    self.console_text.extend(self.lines[i + 1:j])
            i = j + 1

    def commands(self, first, end, exit_status):
        cmds = []
        k = first
        while k < end:
            line = self.lines[k]
            if line.startswith("$ "):
                text, start = line[2:], k
                while text.endswith("\\") and k + 1 < end:
                    k += 1
                    text += "\n" + self.lines[k]
                cmds.append(Command(start + 1, text, exit_status))
            elif not cmds:
                if line.strip():
                    self.error(k + 1, f"output before the first command of the block: '{line}'")
            else:
                cmds[-1].expected.append((k + 1, line))
            k += 1
        if not cmds:
            self.error(first, "a console block without a command ('$ ' line)")
        return cmds

    def check_links(self):
        for no, text in self.prose:
            for target in LINK.findall(CODE.sub("", text)):
                if re.match(r"^[a-z]+:", target) or target.startswith("#"):
                    continue
                path = (self.path.parent / target.split("#")[0]).resolve()
                if not path.exists():
                    self.error(no, f"'{target}' does not exist ({path})")

    def check_numbers(self):
        console = "\n".join(self.console_text)
        for no, text in self.prose:
            for m in NUMBER.finditer(text):
                num = m.group(0)
                if SECTION.search(text[max(0, m.start() - 40):m.start()]):
                    continue  # a section number: sec. 2.3, secs. 2.2 and 2.4
                digits = re.sub(r"[eE].*$", "", num).lstrip("+-").replace(".", "").lstrip("0")
                if ("e" not in num.lower() and len(digits) < 2) or num in console:
                    continue
                self.error(no, f"the number {num} in the prose occurs in no console block of the lesson "
                               "(numbers come from commands shown in the lesson)")


def course_of(path):
    """The course folder a lesson belongs to: the parent of its lessons/ folder (so a lesson of another checkout
    runs with that checkout's data/ and figures/), else the course/ beside this checker."""
    return path.parent.parent if path.parent.name == "lessons" else COURSE


def tail(text, lines=6):
    """The last lines of a command's standard error (a Python traceback ends with its message)."""
    return "\n  ".join(text.strip().split("\n")[-lines:])


def normalise(lines):
    out = [s.rstrip() for s in lines]
    while out and out[-1] == "":
        out.pop()
    return out


def run_lesson(lesson, grainproof, work, timeout, update):
    """Runs every command of the lesson in `work`; returns (errors, seconds, new lines if update)."""
    if work.exists():
        shutil.rmtree(work)
    shutil.copytree(course_of(lesson.path), work, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    env = dict(os.environ)
    env["PATH"] = str(Path(grainproof).resolve().parent) + os.pathsep + env.get("PATH", "/usr/bin:/bin")
    env["LC_ALL"] = "C"
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    env.pop("GRAINPROOF_OUT", None)
    errors, replace = [], {}
    t0 = time.monotonic()
    for _first, _end, cmds in lesson.blocks:
        for cmd in cmds:
            try:
                p = subprocess.run(["bash", "-o", "pipefail", "-c", cmd.text], cwd=work, env=env, capture_output=True,
                                   text=True, timeout=timeout)
            except subprocess.TimeoutExpired:
                errors.append(f"{lesson.path}:{cmd.line}: '{cmd.text}' did not finish in {timeout} s")
                return errors, time.monotonic() - t0, None
            got = normalise(p.stdout.split("\n"))
            replace[cmd.line] = got
            if p.returncode != cmd.exit:
                errors.append(f"{lesson.path}:{cmd.line}: '{cmd.text}' exited {p.returncode}, the lesson expects "
                              f"{cmd.exit}" + (f"\n  stderr: {tail(p.stderr)}" if p.stderr.strip() else ""))
            exp = normalise([t for _, t in cmd.expected])
            for k in range(max(len(exp), len(got))):
                e = exp[k] if k < len(exp) else None
                g = got[k] if k < len(got) else None
                if e != g:
                    line = cmd.expected[k][0] if k < len(cmd.expected) else (
                        cmd.expected[-1][0] + 1 if cmd.expected else cmd.line + 1)
                    errors.append(f"{lesson.path}:{line}: output of '{cmd.text}' differs at its line {k + 1}:\n"
                                  f"  expected: {'(nothing)' if e is None else repr(e)}\n"
                                  f"  got:      {'(nothing)' if g is None else repr(g)}"
                                  + (f"\n  stderr: {tail(p.stderr)}" if p.stderr.strip() else ""))
                    break
            if errors and not update:
                return errors, time.monotonic() - t0, None
    return errors, time.monotonic() - t0, replace


def rewrite(lesson, replace):
    """The lesson's text with each command's expected output replaced by what it printed."""
    out, skip = [], set()
    for _first, _end, cmds in lesson.blocks:
        for cmd in cmds:
            skip.update(no for no, _ in cmd.expected)
    insert = {}
    for _first, _end, cmds in lesson.blocks:
        for cmd in cmds:
            last = cmd.line + cmd.text.count("\n")
            insert[last] = replace.get(cmd.line, [t for _, t in cmd.expected])
    for no, text in enumerate(lesson.lines, start=1):
        if no in skip:
            continue
        out.append(text)
        if no in insert:
            out.extend(insert[no])
    return "\n".join(out)


def lesson_files(args):
    if args.lesson:
        return [Path(p) for p in args.lesson]
    return sorted((COURSE / "lessons").glob("*.md"))


def check_index(lessons):
    readme = COURSE / "README.md"
    errors = []
    if not readme.exists():
        return [f"{readme}: the course index does not exist"]
    text = readme.read_text(encoding="utf-8")
    linked = set()
    for no, line in enumerate(text.split("\n"), start=1):
        for target in LINK.findall(CODE.sub("", line)):
            if re.match(r"^[a-z]+:", target) or target.startswith("#"):
                continue
            path = (readme.parent / target.split("#")[0]).resolve()
            linked.add(path)
            if not path.exists():
                errors.append(f"{readme}:{no}: '{target}' does not exist")
    for lesson in lessons:
        if lesson.resolve() not in linked:
            errors.append(f"{readme}: the lesson {lesson.name} is not linked from the index")
    return errors


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--grainproof", required=True, help="the built grainproof executable")
    ap.add_argument("--lesson", action="append", help="a lesson file (repeatable; default: course/lessons/*.md)")
    ap.add_argument("--work", help="scratch root (one folder per lesson; default: a temporary folder, removed)")
    ap.add_argument("--timeout", type=float, default=600.0,
                    help="seconds per command (default 600: the slowest, theory --json, takes ~10 s; a loaded machine ran it 25x slower)")
    ap.add_argument("--update", action="store_true", help="rewrite the expected outputs with what was printed")
    ap.add_argument("--index", action="store_true", help="also check that course/README.md links every lesson")
    ap.add_argument("--index-only", action="store_true", help="check only course/README.md, run no lesson")
    args = ap.parse_args()
    g = Path(args.grainproof)
    if not (g.is_file() and os.access(g, os.X_OK)):
        print(f"check_lessons: --grainproof {args.grainproof}: not an executable file", file=sys.stderr)
        return 2
    files = [] if args.index_only else lesson_files(args)
    if not files and not args.index_only:
        print(f"check_lessons: no lesson in {COURSE / 'lessons'}", file=sys.stderr)
        return 2
    for f in files:
        if not f.is_file():
            print(f"check_lessons: --lesson {f}: no such file", file=sys.stderr)
            return 2
    root = Path(args.work) if args.work else Path(tempfile.mkdtemp(prefix="course-"))
    failed = 0
    for f in files:
        lesson = Lesson(f.resolve())
        lesson.check_links()
        lesson.check_numbers()
        errors = list(lesson.errors)
        seconds = 0.0
        if not lesson.errors or args.update:
            run_errors, seconds, replace = run_lesson(lesson, g, root / f.stem, args.timeout, args.update)
            errors += run_errors
            if args.update and replace is not None:
                new = rewrite(lesson, replace)
                if new != "\n".join(lesson.lines):
                    f.write_text(new, encoding="utf-8")
                    print(f"updated {f}")
        ncmd = sum(len(c) for _, _, c in lesson.blocks)
        if errors:
            failed += 1
            print(f"FAIL {f.name} ({ncmd} commands, {seconds:.1f} s):")
            for e in errors:
                print("  " + e.replace("\n", "\n  "))
        else:
            print(f"ok {f.name}: {ncmd} commands, {seconds:.1f} s")
    if args.index or args.index_only:
        errors = check_index([f.resolve() for f in sorted((COURSE / "lessons").glob("*.md"))])
        if errors:
            failed += 1
            print("FAIL course/README.md:")
            for e in errors:
                print("  " + e)
        else:
            print("ok course/README.md: every lesson linked, every link exists")
    if not args.work:
        shutil.rmtree(root, ignore_errors=True)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
