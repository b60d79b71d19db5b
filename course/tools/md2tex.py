"""The course as one LaTeX document for printing: course/README.md (the introduction) and course/lessons/*.md, in
order, into OUT/course.tex, with every SVG figure converted to PDF by `rsvg-convert -f pdf` into OUT/figures/.

    /usr/bin/python3 course/tools/md2tex.py --out build/course && (cd build/course && latexmk -pdf course.tex)

It reads the Markdown subset of the lesson convention (course/README.md) and nothing else: headings (#, ##, ###),
paragraphs, **bold**, *italic*, `code`, fenced blocks (console blocks as printed terminal sessions), pipe tables,
bullet and numbered lists, images ![caption](../figures/x.svg) on a line of their own (a figure with that caption),
links (their text), inline and display math ($...$, $$...$$, passed to LaTeX as written), and
<details><summary>Solution</summary> ... </details>, whose contents go to a "Solutions" section at the end of the
lesson (the exercise points to it). Anything else -- an HTML tag, a non-ASCII character without a LaTeX
spelling, an image without its file, a heading level 4 -- is an error naming the file and line (exit 1), so the
PDF never silently drops text. Standard library only (rsvg-convert for the figures)."""
import argparse
import re
import shutil
import subprocess
import sys
from pathlib import Path

COURSE = Path(__file__).resolve().parents[1]

UNICODE = {"\u2014": "---", "\u2013": "--", "\u2212": "$-$", "\u2264": "$\\le$", "\u2265": "$\\ge$", "\u00d7": "$\\times$",
           "\u2192": "$\\to$", "\u2248": "$\\approx$", "\u2026": "\\ldots{}", "\u00b7": "$\\cdot$", "\u2018": "`", "\u2019": "'",
           "\u201c": "``", "\u201d": "''", "\u00e9": "\\'e", "\u00e8": "\\`e", "\u00fc": "\\\"u", "\u00f6": "\\\"o", "\u00e4": "\\\"a",
           "\u00b1": "$\\pm$", "\u00b2": "$^2$", "\u00b3": "$^3$", "\u00a0": "~", "\u03b4": "$\\delta$", "\u03b5": "$\\varepsilon$"}
SPECIAL = {"\\": "\\textbackslash{}", "{": "\\{", "}": "\\}", "$": "\\$", "&": "\\&", "#": "\\#", "%": "\\%", "_": "\\_",
           "^": "\\textasciicircum{}", "~": "\\textasciitilde{}", "<": "\\textless{}", ">": "\\textgreater{}", "|": "\\textbar{}"}


class Error(Exception):
    pass


def escape(text, where, code=False):
    out = []
    for ch in text:
        if ch in SPECIAL:
            out.append(SPECIAL[ch])
        elif ord(ch) < 128 or ch in "\x01\x02":
            out.append(ch)
        elif ch in UNICODE:
            out.append(UNICODE[ch])
        else:
            raise Error(f"{where}: the character {ch!r} (U+{ord(ch):04X}) has no LaTeX spelling in md2tex.py")
        if code and ch in "/_-.,=:":
            out.append("\\allowbreak{}")
    return "".join(out)


def check_math(math, where):
    for ch in math:
        if ord(ch) >= 128:
            raise Error(f"{where}: the character {ch!r} in math: write it as a LaTeX command")
    return math


def inline(text, where):
    """Markdown inline markup of one paragraph -> LaTeX."""
    out, i, n = [], 0, len(text)
    plain = []

    def flush():
        if plain:
            out.append(emphasis("".join(plain), where))
            plain.clear()

    while i < n:
        c = text[i]
        if c == "`":
            m = re.match(r"(`+)(.+?)\1", text[i:], re.S)
            if not m:
                raise Error(f"{where}: an unclosed code span")
            flush()
            out.append("\\texttt{" + escape(m.group(2).strip(), where, code=True) + "}")
            i += m.end()
        elif c == "$":
            if text.startswith("$$", i):
                j = text.find("$$", i + 2)
                if j < 0:
                    raise Error(f"{where}: an unclosed $$")
                flush()
                out.append("\\[" + check_math(text[i + 2:j], where) + "\\]")
                i = j + 2
            else:
                j = i + 1
                while j < n and (text[j] != "$" or text[j - 1] == "\\"):
                    j += 1
                if j >= n:
                    raise Error(f"{where}: an unclosed $ (write a dollar sign in code)")
                flush()
                math = check_math(text[i + 1:j], where)
                # an environment (a matrix) inside inline math cannot break across lines: display it
                out.append(f"\\[{math}\\]" if "\\begin{" in math else "$" + math + "$")
                i = j + 1
        elif c == "!" and text.startswith("![", i):
            raise Error(f"{where}: an image inside a paragraph: put it on a line of its own")
        elif c == "[":
            m = re.match(r"\[([^\]]*)\]\(([^)\s]+)\)", text[i:])
            if m:
                flush()
                label = inline(m.group(1), where)
                url = m.group(2)
                out.append(f"\\href{{{escape_url(url)}}}{{{label}}}" if re.match(r"^https?:", url) else label)
                i += m.end()
            else:
                plain.append(c)
                i += 1
        elif c == "<":
            m = re.match(r"<[^>]*>", text[i:])
            if m and re.match(r"</?[a-zA-Z]", m.group(0)):
                raise Error(f"{where}: the HTML tag {m.group(0)} (only <details><summary>Solution</summary> blocks)")
            plain.append(c)
            i += 1
        else:
            plain.append(c)
            i += 1
    flush()
    return "".join(out)


def escape_url(url):
    return url.replace("\\", "/").replace("%", "\\%").replace("#", "\\#")


def emphasis(text, where):
    """**bold** and *italic* in text free of code and math; straight double quotes as TeX's ``...''."""
    text = re.sub(r'(^|[\s(\[])"', "\\1\x01", text).replace('"', "\x02")
    parts = re.split(r"(\*\*[^*]+\*\*|(?<![\w*])\*[^*\s][^*]*(?<!\s)\*(?![\w*]))", text)
    out = []
    for p in parts:
        if p.startswith("**") and p.endswith("**") and len(p) > 4:
            out.append("\\textbf{" + escape(p[2:-2], where) + "}")
        elif p.startswith("*") and p.endswith("*") and len(p) > 2:
            out.append("\\emph{" + escape(p[1:-1], where) + "}")
        else:
            out.append(escape(p, where))
    return "".join(out).replace("\x01", "``").replace("\x02", "''")


class Converter:
    def __init__(self, out_dir, tag):
        self.out_dir = out_dir
        self.tag = tag  # label prefix of this file
        self.solutions = []
        self.figures = []

    def figure(self, caption, target, src, where):
        svg = ((COURSE.parent / src).parent / target).resolve()  # src: relative to the checkout (or absolute)
        if not svg.exists():
            raise Error(f"{where}: the image {target} does not exist")
        if svg.suffix == ".svg":
            pdf = self.out_dir / "figures" / (svg.stem + ".pdf")
            pdf.parent.mkdir(parents=True, exist_ok=True)
            if not pdf.exists() or pdf.stat().st_mtime < svg.stat().st_mtime:
                p = subprocess.run(["rsvg-convert", "-f", "pdf", "-o", str(pdf), str(svg)], capture_output=True, text=True)
                if p.returncode != 0:
                    raise Error(f"{where}: rsvg-convert {svg}: {p.stderr.strip()}")
        else:
            pdf = self.out_dir / "figures" / svg.name
            pdf.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(svg, pdf)
        return ("\\begin{figure}[htbp]\n\\centering\n"
                f"\\includegraphics[width=\\linewidth,height=0.42\\textheight,keepaspectratio]{{figures/{pdf.name}}}\n"
                f"\\caption{{{inline(caption, where)}}}\n\\end{{figure}}\n")

    def table(self, rows, where):
        cells = [[c.strip() for c in r.strip().strip("|").split("|")] for r in rows]
        if len(cells) < 2 or not all(re.match(r"^:?-+:?$", c) for c in cells[1]):
            raise Error(f"{where}: a table needs a header row and a |---| row")
        head, body = cells[0], cells[2:]
        ncol = len(head)
        for k, r in enumerate(body):
            if len(r) != ncol:
                raise Error(f"{where}: table row {k + 1} has {len(r)} cells, the header {ncol}")
        # column widths in characters of \small text (~80 to a line): each column at least its longest word (which
        # cannot break; header words are bold, ~10 % wider), the rest of the line shared by how much more each wants
        word = [max([int(len(w) * 1.1) + 1 for w in head[c].split()] + [len(w) + 1 for r in body for w in r[c].split()] + [4])
                for c in range(ncol)]
        want = [min(max(len(r[c]) for r in [head] + body), 40) for c in range(ncol)]
        extra = max(0, 80 - sum(word))
        more = [max(0, want[c] - word[c]) for c in range(ncol)]
        width = [word[c] + (extra * more[c] / sum(more) if sum(more) else extra / ncol) for c in range(ncol)]
        total = sum(width)
        spec = "".join(f">{{\\raggedright\\arraybackslash}}p{{{0.98 * w / total:.3f}\\dimexpr\\linewidth-{2 * ncol}\\tabcolsep\\relax}}"
                       for w in width)
        lines = [f"{{\\small\n\\begin{{longtable}}{{@{{}}{spec}@{{}}}}", "\\toprule",
                 " & ".join("\\textbf{" + inline(h, where) + "}" for h in head) + " \\\\", "\\midrule", "\\endhead"]
        for r in body:
            lines.append(" & ".join(inline(c, where) for c in r) + " \\\\")
        lines += ["\\bottomrule", "\\end{longtable}}"]
        return "\n".join(lines) + "\n"

    def verbatim(self, lines, info, where):
        body = "\n".join(l.rstrip() for l in lines)
        for ch in body:
            if ord(ch) >= 128:
                raise Error(f"{where}: the character {ch!r} (U+{ord(ch):04X}) in a fenced block")
        frame = "frame=leftline,framerule=1pt" if info.startswith("console") else "frame=single,framerule=0.4pt"
        return (f"\\begin{{Verbatim}}[fontsize=\\footnotesize,breaklines,breakanywhere,{frame}]\n"
                + body + "\n\\end{Verbatim}\n")

    def convert(self, src, text, top):
        """Markdown text of file src -> LaTeX. top: the sectioning command of '#'."""
        levels = {1: top, 2: "subsection" if top == "section" else "subsubsection",
                  3: "subsubsection" if top == "section" else "paragraph"}
        lines = text.split("\n")
        out, i, n = [], 0, len(lines)
        para = []
        details = None  # list of LaTeX pieces while inside <details>
        target = out

        def where(k):
            return f"{src}:{k + 1}"

        def flush(k):
            if para:
                target.append(inline(" ".join(para), where(k)) + "\n")
                para.clear()

        while i < n:
            line = lines[i]
            s = line.strip()
            fence = re.match(r"^(`{3,}|~{3,})\s*(.*?)\s*$", line)
            if fence:
                flush(i)
                j = i + 1
                while j < n and not (lines[j].startswith(fence.group(1)) and lines[j].strip() == fence.group(1)):
                    j += 1
                if j >= n:
                    raise Error(f"{where(i)}: the fence is never closed")
                target.append(self.verbatim(lines[i + 1:j], fence.group(2), where(i)))
                i = j + 1
                continue
            if s == "":
                flush(i)
                i += 1
                continue
            if s.startswith("<details>"):
                flush(i)
                m = re.match(r"^<details>\s*<summary>(.*?)</summary>\s*$", s)
                if not m or details is not None:
                    raise Error(f"{where(i)}: write '<details><summary>Solution</summary>' on a line of its own")
                details = [m.group(1)]
                target = []
                i += 1
                continue
            if s == "</details>":
                flush(i)
                if details is None:
                    raise Error(f"{where(i)}: </details> without <details>")
                k = len(self.solutions) + 1
                label = f"{self.tag}:sol{k}"
                self.solutions.append((details[0], label, "".join(target)))
                details = None
                target = out
                target.append(f"\\emph{{{escape(self.solutions[-1][0], where(i))} {k}: page~\\pageref{{{label}}}.}}\n")
                i += 1
                continue
            h = re.match(r"^(#{1,6})\s+(.*)$", line)
            if h:
                flush(i)
                level = len(h.group(1))
                if level > 3:
                    raise Error(f"{where(i)}: heading level {level}: use #, ## or ###")
                title = re.sub(r"^\d\d\s+", "", h.group(2)) if level == 1 else h.group(2)  # "01 Title": LaTeX numbers it
                target.append(f"\\{levels[level]}{{{inline(title, where(i))}}}\n")
                if level == 1:
                    target.append(f"\\label{{{self.tag}}}\n")
                i += 1
                continue
            img = re.match(r"^!\[([^\]]*)\]\(([^)\s]+)\)\s*$", s)
            if img:
                flush(i)
                target.append(self.figure(img.group(1), img.group(2), src, where(i)))
                i += 1
                continue
            if s.startswith("$$"):
                flush(i)
                j, math = i, []
                rest = s[2:]
                if rest.endswith("$$") and len(rest) >= 2:
                    math = [rest[:-2]]
                else:
                    math = [rest]
                    j = i + 1
                    while j < n and "$$" not in lines[j]:
                        math.append(lines[j])
                        j += 1
                    if j >= n:
                        raise Error(f"{where(i)}: an unclosed $$")
                    math.append(lines[j].strip()[:-2] if lines[j].strip().endswith("$$") else lines[j])
                    if lines[j].strip() != "$$" and not lines[j].strip().endswith("$$"):
                        raise Error(f"{where(j)}: close display math with $$ at the end of a line")
                    i = j
                target.append("\\[\n" + check_math("\n".join(m for m in math if m.strip()), where(i)) + "\n\\]\n")
                i += 1
                continue
            if s.startswith("|"):
                flush(i)
                j = i
                while j < n and lines[j].strip().startswith("|"):
                    j += 1
                target.append(self.table(lines[i:j], where(i)))
                i = j
                continue
            item = re.match(r"^(\s*)([-*]|\d+\.)\s+(.*)$", line)
            if item and not para:
                flush(i)
                env = "itemize" if item.group(2) in "-*" else "enumerate"
                items = []
                j = i
                while j < n:
                    m = re.match(r"^(\s*)([-*]|\d+\.)\s+(.*)$", lines[j])
                    if m and len(m.group(1)) <= len(item.group(1)) + 1:
                        if (m.group(2) in "-*") != (env == "itemize"):
                            break
                        items.append([m.group(3)])
                    elif lines[j].strip() and (lines[j].startswith("  ") or lines[j].startswith("\t")) and items:
                        items[-1].append(lines[j].strip())
                    else:
                        break
                    j += 1
                body = "".join("\\item " + inline(" ".join(it), where(i)) + "\n" for it in items)
                target.append(f"\\begin{{{env}}}\n{body}\\end{{{env}}}\n")
                i = j
                continue
            if s.startswith("<") and re.match(r"</?[a-zA-Z]", s):
                raise Error(f"{where(i)}: the HTML {s[:40]} (only <details><summary>Solution</summary> blocks)")
            para.append(s)
            i += 1
        flush(n)
        if details is not None:
            raise Error(f"{src}: a <details> block is never closed")
        return "".join(out)

    def solutions_section(self, sub):
        if not self.solutions:
            return ""
        out = [f"\\{sub}*{{Solutions}}\n"]
        for k, (summary, label, body) in enumerate(self.solutions, start=1):
            out.append(f"\\paragraph{{{escape(summary, label)} {k}.}}\\label{{{label}}}\n{body}")
        return "".join(out)


PREAMBLE = r"""\documentclass[10pt,a4paper]{article}
\usepackage[T1]{fontenc}
\usepackage[utf8]{inputenc}
\usepackage[margin=2.2cm]{geometry}
\usepackage{amsmath,amssymb}
\usepackage{graphicx}
\usepackage{booktabs,longtable,array}
\usepackage{xcolor}
\usepackage{fvextra}
\usepackage[justification=raggedright,singlelinecheck=true]{caption}
\usepackage[hidelinks]{hyperref}
\setlength{\parindent}{0pt}
\setlength{\parskip}{0.5em}
\sloppy
\title{A course on strain definitions for granular packings\\\large with grainproof, after Drummen (2006), chapter 2}
\date{}
\begin{document}
\maketitle
\tableofcontents
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True, help="output folder (course.tex, figures/)")
    ap.add_argument("--lesson", action="append", help="only these lessons (default course/lessons/*.md)")
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    lessons = [Path(p).resolve() for p in a.lesson] if a.lesson else sorted((COURSE / "lessons").glob("*.md"))
    parts = [PREAMBLE]
    try:
        intro = Converter(out, "intro")
        readme = COURSE / "README.md"
        body = intro.convert(readme.relative_to(COURSE.parent), readme.read_text(encoding="utf-8"), "section")
        # the introduction unnumbered (the lessons are sections 1, 2, ...), its parts still in the contents
        body = re.sub(r"\\(section|subsection)\{(.*)\}\n",
                      lambda m: f"\\{m.group(1)}*{{{m.group(2)}}}\n\\addcontentsline{{toc}}{{{m.group(1)}}}{{{m.group(2)}}}\n", body)
        parts.append(body.replace("\\label{intro}\n", "", 1))
        for k, lesson in enumerate(lessons, start=1):
            c = Converter(out, f"lesson{k}")
            text = lesson.read_text(encoding="utf-8")
            rel = lesson.relative_to(COURSE.parent) if COURSE.parent in lesson.parents else lesson
            parts.append("\\clearpage\n" + c.convert(rel, text, "section") + c.solutions_section("subsection"))
    except Error as e:
        print(f"md2tex: {e}", file=sys.stderr)
        return 1
    parts.append("\\end{document}\n")
    (out / "course.tex").write_text("".join(parts), encoding="utf-8")
    print(out / "course.tex")
    return 0


if __name__ == "__main__":
    sys.exit(main())
