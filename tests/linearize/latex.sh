#!/usr/bin/env bash
# `eomgen linearize --format latex` rendered for real: pdflatex -halt-on-error must typeset the
# document of op_names (operating_points.def), whose names must appear mapped as the design fixes
# them (lambda -> \lambda, m_f -> m_{f}, q_dot -> \dot{q}, theta_dot -> \dot{\theta}) and never
# raw; a second-order model must print M, D, G, S, N, B_u and the characteristic polynomial, and a
# descriptor-form model E, F, G.
# Usage: latex.sh EOMGEN OPERATING_POINTS.def
set -u
eomgen=$1 def=$2
fail=0
command -v pdflatex >/dev/null || { echo "pdflatex missing (scripts/install-deps.sh installs texlive-latex-base)"; exit 1; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
render() {  # model file-stem
  if ! "$eomgen" linearize --format latex --model "$1" "$def" > "$dir/$2.tex"; then echo "FAIL $1: eomgen linearize --format latex"; fail=1; return; fi
  if ! (cd "$dir" && pdflatex -halt-on-error -interaction=nonstopmode "$2.tex" > "$2.out" 2>&1); then
    echo "FAIL $1: pdflatex"; tail -20 "$dir/$2.out"; fail=1
  fi
  [ -s "$dir/$2.pdf" ] || { echo "FAIL $1: no PDF"; fail=1; }
}
has() {  # file pattern what
  grep -qF -- "$2" "$dir/$1.tex" || { echo "FAIL $1: no '$2' ($3)"; fail=1; }
}
render op_names names
for t in '\lambda' 'm_{f}' '\dot{q}' '\dot{\theta}' '\theta' 'M = \begin{pmatrix}' 'D = ' 'G = ' 'S = ' 'N = ' 'B_u = ' 'p(s) &='; do
  has names "$t" "mapping or section"
done
if grep -qE 'q_dot|theta_dot|m_f|lambda[^a-z]' <(sed 's/\\lambda//g' "$dir/names.tex"); then
  echo "FAIL op_names: a name left unmapped:"; grep -nE 'q_dot|theta_dot|m_f' "$dir/names.tex" | head -3; fail=1
fi
render op_top top
for t in 'E = \begin{pmatrix}' 'F = ' 'G = ' '\det(s E - F)' '\psi' '\theta' '\phi' 'w_{1}'; do has top "$t" "descriptor form"; done
[ "$fail" -eq 0 ] && echo "latex: rendered and mapped"
exit "$fail"
