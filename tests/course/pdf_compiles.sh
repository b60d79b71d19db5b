#!/usr/bin/env bash
# pdf_compiles.sh PYTHON SOURCE_DIR WORK: the course as one LaTeX document (course/tools/md2tex.py: the index and
# every lesson, the SVG figures converted by rsvg-convert) compiles with the checks of tests/report/latex_check.sh
# (no LaTeX error, no box wider than the page by more than 5 pt, no undefined reference, every figure captioned).
# Exit 77 (ctest: skipped) without rsvg-convert or TeX (script/bootstrap installs them).
set -euo pipefail
python=$1 src=$2 work=$3
command -v rsvg-convert >/dev/null || {
  echo "SKIPPED: rsvg-convert not installed (librsvg2-bin)"
  exit 77
}
rm -rf "$work"
mkdir -p "$work"
"$python" "$src/course/tools/md2tex.py" --out "$work"
exec "$src/tests/report/latex_check.sh" "$work" course.tex
