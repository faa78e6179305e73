#!/usr/bin/env bash
# `eomgen latex` rendered for real and read back: pdflatex -halt-on-error must typeset the document
# of each model with no overfull line wider than 5 pt (the printer cuts lines by an estimate of
# their width); pdftotext's text of the equations must equal the transcriptions by hand
# (check_equations.cpp: the pendulum by Lagrange and by Kane, an explicit ODE model, the
# helicopter's M, U and generalized forces as docs/helicopter.md derives them); the names must be
# mapped (lambda, epsilon, m_f, lambda_dot, q_dot as \lambda, \epsilon, m_{f}, \dot{\lambda},
# \dot{q}) and never left raw in the text; the whole models.def must typeset too, its helicopter
# section the same as the helicopter's document alone (determinism); no pair of parentheses in any
# document holds only another pair (check_equations --doubled-parentheses); with --name-above, the named
# subexpressions defined once each and read back as their definitions; errors (an
# unknown model, a model error, an unreadable file) exit as the other subcommands do and write
# nothing.
# Usage: render.sh EOMGEN CHECK_EQUATIONS MODELS.def CASES.def
set -u
eomgen=$1 check=$2 models=$3 cases=$4
fail=0
for tool in pdflatex pdftotext; do
  command -v $tool >/dev/null || { echo "$tool missing (scripts/install-deps.sh installs texlive-latex-base and poppler-utils)"; exit 1; }
done
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
render() {  # def model stem [option...]: the document, the PDF, its text; 0 when all is well
  local def=$1 model=$2 stem=$3 wide
  shift 3
  if ! "$eomgen" latex --model "$model" -o "$dir/$stem.tex" "$@" "$def"; then echo "FAIL $model: eomgen latex"; fail=1; return 1; fi
  if ! (cd "$dir" && pdflatex -halt-on-error -interaction=nonstopmode "$stem.tex" > "$stem.out" 2>&1); then
    echo "FAIL $model: pdflatex"; grep -A5 '^!' "$dir/$stem.log" | head -20; fail=1; return 1
  fi
  wide=$(grep -oE 'Overfull \\hbox \(([0-9.]+)pt too wide' "$dir/$stem.log" | grep -oE '[0-9.]+' | awk '$1 > 5' | head -3)
  [ -z "$wide" ] || { echo "FAIL $model: overfull lines of $(echo $wide) pt (limit 5 pt)"; fail=1; }
  pdftotext "$dir/$stem.pdf" "$dir/$stem.txt" || { echo "FAIL $model: pdftotext"; fail=1; return 1; }
}
for m in pendulum pendulum_kane prey; do
  render "$cases" $m $m && { "$check" "$dir/$m.txt" $m || fail=1; }
done
if render "$models" helicopter heli; then
  "$check" "$dir/heli.txt" helicopter || fail=1
  for t in '\lambda' '\epsilon' 'm_{f}' '\dot{\lambda}' '\dot{\epsilon}' 'F_{f}'; do
    grep -qF -- "$t" "$dir/heli.tex" || { echo "FAIL helicopter: no '$t' in the TeX"; fail=1; }
  done
  if grep -nE 'lambda|epsilon|m_f|_dot' "$dir/heli.txt"; then echo "FAIL helicopter: a name left raw in the text"; fail=1; fi
fi
# named subexpressions (forced on the small helicopter): each used one defined once, after
# "where"; the definitions parse and the checked entries still match
if render "$models" helicopter named --name-above 30; then
  "$check" "$dir/named.txt" helicopter || fail=1
  used=$(grep -oE '\\chi_\{[0-9]+\}' "$dir/named.tex" | sort -u)
  [ -n "$used" ] || { echo "FAIL helicopter --name-above 30: no subexpression named"; fail=1; }
  for n in $used; do
    [ "$(grep -cF -- "  $n &= " "$dir/named.tex")" -eq 1 ] || { echo "FAIL helicopter --name-above 30: $n not defined once"; fail=1; }
  done
  grep -qF '\intertext{where}' "$dir/named.tex" || { echo "FAIL helicopter --name-above 30: no 'where'"; fail=1; }
fi
grep -qF '\dot{q}' "$dir/pendulum.tex" || { echo "FAIL pendulum: q_dot is not \\dot{q}"; fail=1; }
# every model of models.def in one document
if "$eomgen" latex -o "$dir/all.tex" "$models"; then
  if (cd "$dir" && pdflatex -halt-on-error -interaction=nonstopmode all.tex > all.out 2>&1); then
    wide=$(grep -oE 'Overfull \\hbox \(([0-9.]+)pt too wide' "$dir/all.log" | grep -oE '[0-9.]+' | awk '$1 > 5' | head -3)
    [ -z "$wide" ] || { echo "FAIL models.def: overfull lines of $(echo $wide) pt (limit 5 pt)"; fail=1; }
    # the helicopter derived after every model before it (other GiNaC symbols, another order of
    # GiNaC's terms) prints as when derived alone: the DAG's order is the document's
    section() { awk '/^\\section\{Model \\texttt\{helicopter\}\}/ {on = 1; print; next} /^\\(section|end\{document\})/ {on = 0} on' "$1"; }
    [ -n "$(section "$dir/heli.tex")" ] && cmp -s <(section "$dir/heli.tex") <(section "$dir/all.tex") \
      || { echo "FAIL models.def: the helicopter's section differs from its document alone"; fail=1; }
    for m in $(awk '/^model / {print $2}' "$models"); do
      grep -qF "\\section{Model \\texttt{${m//_/\\_}}}" "$dir/all.tex" || { echo "FAIL models.def: no section of $m"; fail=1; }
    done
  else
    echo "FAIL models.def: pdflatex"; grep -A5 '^!' "$dir/all.log" | head -20; fail=1
  fi
else
  echo "FAIL models.def: eomgen latex"; fail=1
fi
# the reciprocal of a sum too wide for \frac: one pair of parentheses around the sum, here and in
# every document above (the TeX is read: pdftotext drops the large delimiters)
if render "$cases" reciprocal reciprocal; then
  grep -qF '+ s)^{-1}' "$dir/reciprocal.tex" || { echo "FAIL reciprocal: not printed as a power -1"; fail=1; }
fi
"$check" --doubled-parentheses "$dir"/*.tex || fail=1
# errors: exit status, message, and nothing written over an existing output
echo keep > "$dir/out.tex"
expect_error() {  # status pattern args...
  local want=$1 pattern=$2; shift 2
  "$eomgen" latex -o "$dir/out.tex" "$@" > "$dir/err.txt" 2>&1
  local got=$?
  [ "$got" -eq "$want" ] || { echo "FAIL eomgen latex $*: exit $got, not $want"; fail=1; }
  grep -qE -- "$pattern" "$dir/err.txt" || { echo "FAIL eomgen latex $*: no '$pattern' in: $(cat "$dir/err.txt")"; fail=1; }
  [ "$(cat "$dir/out.tex")" = keep ] || { echo "FAIL eomgen latex $*: the output was written"; fail=1; }
}
expect_error 2 "no model named 'nosuch'" --model nosuch "$models"
expect_error 2 "cannot read the model file" "$dir/missing.def"
printf 'model bad "a model error"\n  coordinate q = 0\n  parameter m = 1\n  particle p = [0, 0, 0] * rotz(q), m + zz\nend\n' > "$dir/bad.def"
expect_error 1 "bad.def:[0-9]+:[0-9]+: " "$dir/bad.def"
expect_error 2 "unknown option" --frobnicate "$models"
expect_error 2 "takes a whole number" --name-above x "$models"
[ "$fail" -eq 0 ] && echo "latex: rendered, read back and matched"
exit "$fail"
