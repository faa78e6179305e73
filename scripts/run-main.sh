#!/usr/bin/env bash
# The main job: installs what is missing, builds eomgen, generates every model in models.def,
# simulates the default model and writes out/<model>.csv, its sidecar out/<model>.columns and
# the panels of scripts/eom-plot, out/<model>.png.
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
