#!/usr/bin/env bash
# The main job: installs what is missing, builds eomgen, generates every model in models.def,
# simulates the default model and writes out/<model>.csv, out/<model>.png and, for a mechanical
# model, out/<model>.html (the page that plays its motion, eomsim --html).
#   scripts/run-main.sh [MODEL]      (default: double_pendulum)
set -eu
cd "$(dirname "$0")/.."
model=${1:-double_pendulum}
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
mkdir -p out
./build/runtime/eomsim "$model" --method rk4 --h 0.001 --t-end 10 --every 10 > "out/$model.csv"
columns=$(head -n 1 "out/$model.csv" | awk -F, '{print NF}')
plot=""
for ((c = 2; c <= columns; c++)); do
  title=$(head -n 1 "out/$model.csv" | cut -d, -f"$c")
  plot="$plot${plot:+, }'out/$model.csv' using 1:$c with lines title '$title'"
done
gnuplot <<GNUPLOT
set datafile separator ','
set key autotitle columnhead outside right
set terminal pngcairo size 1000,600
set output 'out/$model.png'
set title "eomsim $model (rk4, h = 0.001)" noenhanced
set xlabel 't [s]'
set key noenhanced
plot $plot
GNUPLOT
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
