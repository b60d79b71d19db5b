#!/usr/bin/env bash
# Compiles the theory report with latexmk; exit 77 (ctest: skipped) when TeX Live is not installed.
set -euo pipefail
bin=$1 work=$2
if ! command -v pdflatex >/dev/null || ! command -v latexmk >/dev/null; then
  echo "SKIPPED: pdflatex/latexmk not installed (apt-get install texlive-latex-base texlive-latex-recommended latexmk)"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$bin" theory --tex theory.tex
if ! latexmk -pdf -interaction=nonstopmode -halt-on-error theory.tex >latexmk.log 2>&1; then
  grep -E "^!" -A5 theory.log || tail -30 latexmk.log
  exit 1
fi
test -s theory.pdf
echo "theory.pdf: $(stat -c %s theory.pdf) bytes"
