#!/usr/bin/env bash
# The main job: installs what is missing, builds eomgen, generates every model in models.def,
# simulates the default model and writes out/<model>.csv, its sidecar out/<model>.columns,
# the panels of scripts/eom-plot, out/<model>.png, and, for a mechanical model, out/<model>.html
# (the page that plays its motion, eomsim --html).
#   scripts/run-main.sh [MODEL]      (default: double_pendulum)
set -eu
cd "$(dirname "$0")/.."
model=${1:-double_pendulum}
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
mkdir -p out
./build/runtime/eomsim "$model" --method rk4 --h 0.001 --t-end 10 --every 10 --extra \
  --columns "out/$model.columns" > "out/$model.csv"
scripts/eom-plot "out/$model.csv" -o "out/$model.png"
echo "wrote out/$model.csv ($(($(wc -l < "out/$model.csv") - 1)) samples) and out/$model.png"
# The same run as a page playing the motion. Exit status 2 (the CSV run above took the same
# options): the model has no named points to draw, an ODE model.
status=0
./build/runtime/eomsim "$model" --method rk4 --h 0.001 --t-end 10 --every 10 --html "out/$model.html" >/dev/null || status=$?
case $status in
  0) echo "wrote out/$model.html" ;;
  2) echo "no out/$model.html: $model is not a mechanical model" ;;
  *) exit "$status" ;;
esac
