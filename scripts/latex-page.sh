#!/usr/bin/env bash
# latex-page.sh - one page of a model's equations as `eomgen latex` typesets them, as a PNG:
# docs/img/helicopter_equations.png (docs/latex.md) is its first page of the helicopter.
#   scripts/latex-page.sh [MODEL [PAGE [OUT.png]]]   (defaults: helicopter 1 docs/img/MODEL_equations.png)
# Environment (defaults): EOMGEN (build/gen/eomgen), MODELS (models.def), DPI (110).
# Needs pdflatex (texlive-latex-base) and pdftoppm (poppler-utils): scripts/install-deps.sh.
# Exit status: eomgen's or pdflatex's when it fails, else 0.
set -eu
cd "$(dirname "$0")/.."
model=${1:-helicopter}
page=${2:-1}
out=${3:-docs/img/${model}_equations.png}
eomgen=${EOMGEN:-build/gen/eomgen}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$eomgen" latex --model "$model" -o "$dir/eq.tex" "${MODELS:-models.def}"
(cd "$dir" && pdflatex -halt-on-error -interaction=nonstopmode eq.tex > eq.out) || { tail -20 "$dir/eq.log" >&2; exit 1; }
pdftoppm -png -r "${DPI:-110}" -f "$page" -l "$page" -singlefile "$dir/eq.pdf" "$dir/page"
mv "$dir/page.png" "$out"
echo "latex-page: wrote $out (page $page of $(pdfinfo "$dir/eq.pdf" | awk '/^Pages:/ {print $2}') of model $model)"
