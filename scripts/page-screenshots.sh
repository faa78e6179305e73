#!/usr/bin/env bash
# The screenshots of eomsim --html pages that README.md and docs/runtime.md show, made from runs
# of a built tree (eomsim, the page template and web/node_modules: scripts/install-deps.sh and
# the main job's build) in headless chromium by web/screenshot.mjs, 900x600 each:
#   top_html.png              the heavy top (its body's ellipsoid on the fixed pivot) at t = 2 s
#   double_pendulum_html.png  the main job's run of the double pendulum at t = 3.1 s
#   helicopter_html.png       the helicopter tilted, travelling, unequal thrusts, at t = 2.6 s
# Regenerate the committed ones after a change to the page (web/src/) with
#   scripts/page-screenshots.sh            (writes docs/img/; then commit them)
#   scripts/page-screenshots.sh DIR        (writes DIR/ instead)
# Environment: EOMSIM (build/runtime/eomsim). Exit status: the first failing step's (a page
# that logs a console error fails web/screenshot.mjs).
set -eu
cd "$(dirname "$0")/.."
eomsim=${EOMSIM:-build/runtime/eomsim}
out=${1:-docs/img}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"

# NAME T EOMSIM-OPTIONS...: the page of one run and its screenshot at time T
shot() {
  local name=$1 t=$2
  shift 2
  "$eomsim" "$@" --html "$tmp/$name.html" > /dev/null
  node web/screenshot.mjs "$tmp/$name.html" "$t" "$out/${name}_html.png"
  echo "wrote $out/${name}_html.png"
}

shot top 2 top --method rk4 --h 0.001 --t-end 4 --every 10
shot double_pendulum 3.1 double_pendulum --method rk4 --h 0.001 --t-end 10 --every 10
shot helicopter 2.6 helicopter --method rk4 --h 0.001 --t-end 3 --every 10 \
  --x0 epsilon=0.3 --x0 p=0.5 --x0 lambda_dot=1.2 --u F_f=0.5
