#!/usr/bin/env bash
# Prints an n-link pendulum model in the eomgen language: point masses at the ends of massless
# rods of length 1 (mass 1), relative joint angles, gravity 9.81 along -y (planar: every joint
# about z) or -z (3-D: each joint a rotation about the local x, then the local y axis, 2n
# coordinates; the same model as bench/sympy_nlink.py builds). Used by bench/ and the tests.
#   scripts/nlink.sh N planar|3d [MODEL_NAME [lagrange|kane]]
# The method (default lagrange) is the model's `method` line; with kane, the speeds are the
# coordinate rates (no speed lines), so both methods give the same states x = [q; qdot].
set -eu
n=${1:?usage: nlink.sh N planar|3d [name [lagrange|kane]]} kind=${2:-planar}
name=${3:-nlink_${kind}_$n} method=${4:-lagrange}
case "$kind" in planar|3d) ;; *) echo "nlink.sh: kind must be planar or 3d" >&2; exit 2 ;; esac
case "$method" in lagrange|kane) ;; *) echo "nlink.sh: method must be lagrange or kane" >&2; exit 2 ;; esac
[ "$n" -ge 1 ] 2>/dev/null || { echo "nlink.sh: N must be a positive integer" >&2; exit 2; }
echo "model $name \"$n-link $kind pendulum of point masses on massless rods, relative joint angles\""
if [ "$method" = kane ]; then echo "  method kane"; fi
echo "  parameter g = 9.81"
for i in $(seq 1 "$n"); do
  echo "  parameter m$i = 1"
  echo "  parameter l$i = 1"
done
if [ "$kind" = planar ]; then
  echo "  gravity = [0, -g, 0]"
  for i in $(seq 1 "$n"); do
    echo "  coordinate q$i = $(awk -v i="$i" 'BEGIN { printf "%.2f", 0.1 * i }')"
    if [ "$i" = 1 ]; then parent=""; else parent="link$((i - 1)) * trans(0, -l$((i - 1)), 0) * "; fi
    echo "  frame link$i = ${parent}rotz(q$i)"
    echo "  particle bob$i = link$i * [0, -l$i, 0], m$i"
  done
else
  echo "  gravity = [0, 0, -g]"
  for i in $(seq 1 "$n"); do
    echo "  coordinate a$i = $(awk -v i="$i" 'BEGIN { printf "%.2f", 0.1 * i }')"
    echo "  coordinate b$i = $(awk -v i="$i" 'BEGIN { printf "%.2f", -0.05 * i }')"
    if [ "$i" = 1 ]; then parent=""; else parent="link$((i - 1)) * trans(0, 0, -l$((i - 1))) * "; fi
    echo "  frame link$i = ${parent}rotx(a$i) * roty(b$i)"
    echo "  particle bob$i = link$i * [0, 0, -l$i], m$i"
  done
fi
echo "end"
