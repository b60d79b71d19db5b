#!/usr/bin/env bash
# Compiles every page `grainproof report` writes for the fixed results document (figures included) with
# latexmk; exit 77 (ctest: skipped) when TeX Live is not installed.
set -euo pipefail
bin=$1 fixture=$2 plot=$3 work=$4
if ! command -v pdflatex >/dev/null || ! command -v latexmk >/dev/null; then
  echo "SKIPPED: pdflatex/latexmk not installed (apt-get install texlive-latex-base texlive-latex-recommended latexmk)"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$bin" report --results "$fixture" --out . --plot "$plot"
n=0
for tex in *.tex; do
  if ! latexmk -pdf -interaction=nonstopmode -halt-on-error "$tex" >"${tex%.tex}.latexmk.log" 2>&1; then
    echo "$tex does not compile:"
    grep -E "^!" -A5 "${tex%.tex}.log" || tail -30 "${tex%.tex}.latexmk.log"
    exit 1
  fi
  test -s "${tex%.tex}.pdf"
  echo "${tex%.tex}.pdf: $(stat -c %s "${tex%.tex}.pdf") bytes"
  n=$((n + 1))
done
test "$n" -ge 5
