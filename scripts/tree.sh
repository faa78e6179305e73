#!/usr/bin/env bash
# Prints a branched, humanoid-like tree of rigid bodies in the eomgen language, a marionette hung
# by its head: the head on a fixed ball joint (rotations about z, x, y), below it chest, abdomen
# and pelvis (one revolute joint each), and four limbs of S segments each, two legs hanging from
# the pelvis and two arms reaching sideways from the chest, whose joint axes cycle through x, y, z. Every body has a
# centre of mass off its joint axes and a full (non-diagonal, positive definite) inertia tensor;
# gravity 9.81 along -z; no other forces, so T + U is conserved. 4 + 4 S bodies, 6 + 4 S
# coordinates. Used by bench/aba_bench.sh (S = 9: 40 bodies) and tests/mech (S = 1).
#   scripts/tree.sh [S [MODEL_NAME]]      (default S = 9, name tree_<bodies>)
set -eu
s=${1:-9}
[ "$s" -ge 1 ] 2>/dev/null || { echo "tree.sh: S must be a positive integer" >&2; exit 2; }
name=${2:-tree_$((4 + 4 * s))}
awk -v s="$s" -v name="$name" '
# body NAME on FRAME: mass m, length len along the unit direction (dx, dy, dz); the centre of
# mass halfway along, shifted sideways; the inertia of a slender segment about its centre, with
# products of inertia of 4 % of the smallest moment.
function body(nm, fr, m, len, dx, dy, dz, seed,    ix, iy, iz, lo, p1, p2, p3) {
  ix = m * len * len / 12 * (1 - dx * dx) + 0.002 * m
  iy = m * len * len / 12 * (1 - dy * dy) + 0.002 * m
  iz = m * len * len / 12 * (1 - dz * dz) + 0.002 * m
  lo = ix < iy ? ix : iy
  lo = lo < iz ? lo : iz
  p1 = 0.04 * lo * sin(seed); p2 = 0.04 * lo * cos(seed); p3 = 0.04 * lo * sin(2 * seed + 1)
  printf "  body %s = %s, %.6g, [%.6g, %.6g, %.6g], [[%.6g, %.6g, %.6g], [%.6g, %.6g, %.6g], [%.6g, %.6g, %.6g]]\n", \
    nm, fr, m, dx * len / 2 + 0.01 * cos(seed), dy * len / 2 + 0.01 * sin(seed), dz * len / 2 - 0.005, \
    ix, p1, p2, p1, iy, p3, p2, p3, iz
}
function coord(q, k) { printf "  coordinate %s = %.4f\n", q, 0.3 * sin(1.7 * k + 0.4) }
BEGIN {
  printf "model %s \"humanoid-like tree of %d rigid bodies with full inertia hung by its head: ball-jointed head, trunk, four limbs of %d segments\"\n", name, 4 + 4 * s, s
  print "  parameter g = 9.81"
  print "  gravity = [0, 0, -g]"
  k = 0
  coord("head_z", ++k); coord("head_x", ++k); coord("head_y", ++k)
  print "  frame head = rotz(head_z) * rotx(head_x) * roty(head_y)"
  body("head_b", "head", 5, 0.2, 0, 0, -1, k)
  coord("chest_q", ++k)
  print "  frame chest = head * trans(0, 0, -0.2) * rotx(chest_q)"
  body("chest_b", "chest", 12, 0.3, 0, 0, -1, k)
  coord("abdomen_q", ++k)
  print "  frame abdomen = chest * trans(0, 0, -0.3) * roty(abdomen_q)"
  body("abdomen_b", "abdomen", 8, 0.25, 0, 0, -1, k)
  coord("pelvis_q", ++k)
  print "  frame pelvis = abdomen * trans(0, 0, -0.25) * rotz(pelvis_q)"
  body("pelvis_b", "pelvis", 10, 0.2, 0, 0, -1, k)
  split("leg_l leg_r arm_l arm_r", limb, " ")
  split("pelvis pelvis chest chest", root, " ")
  split("0.1 -0.1 0.2 -0.2", ax, " ")
  split("-0.2 -0.2 -0.05 -0.05", az, " ")
  split("0 0 1 -1", ddx, " ")
  split("-1 -1 0 0", ddz, " ")
  split("x y z", axis, " ")
  for (j = 1; j <= 4; ++j) {
    parent = root[j]; plen = 0
    for (i = 1; i <= s; ++i) {
      len = 0.35 * 0.85 ^ (i - 1); m = (j <= 2 ? 6 : 3) * 0.75 ^ (i - 1)
      q = limb[j] "_" i; f = limb[j] "_f" i
      coord(q, ++k)
      if (i == 1) off = sprintf("trans(%s, 0, %s)", ax[j], az[j])
      else off = sprintf("trans(%.6g, 0, %.6g)", ddx[j] * plen, ddz[j] * plen)
      printf "  frame %s = %s * %s * rot%s(%s)\n", f, parent, off, axis[(i + j) % 3 + 1], q
      body(limb[j] "_b" i, f, m, len, ddx[j], 0, ddz[j], k)
      parent = f; plen = len
    }
  }
  print "end"
}'
