#!/usr/bin/python3
"""Derives the weights of vern9's 9th-order dense output (eom_rk_vern9_dense in
runtime/eom_tableau.c) and prints them as that C array.

The interpolant is x(t + theta h) ~ x + h sum_i b_i(theta) k_i over stages 1, 8..15 (Verner's 16,
from runtime/tableaus.txt) and the ten extra stages 17..26 (eom_rk_vern9_extra_a and _extra_c in
runtime/eom_tableau.c), each b_i a polynomial of degree 9 with b_i(0) = 0. For every power p of
theta, Butcher's continuous order conditions

    sum_i [theta^p] b_i(theta) Phi_i(t) = (1 / gamma(t) if |t| = p else 0)   for all rooted trees t, |t| <= 9

form a linear system with 19 unknowns over 486 trees. It is solved here by least squares in
50-digit arithmetic; the script prints the residuals (consistent to rounding of the extra stages'
doubles when the data is right) and b_i(1) - b_i (zero: the interpolant ends at the solution).

The monomial coefficients reach 1e4 with alternating signs, which would cost four digits in double
precision, so the array holds another form of the same polynomials:

    b_i(theta) = theta (b_i + (theta - 1) sum_{j=0..7} e_ij (2 theta - 1)^j)

with |e_ij| <= 23; it ends at b_i exactly. eom_rk_vern9_dense[8 i + j] = e_ij for slots i = 0..25.

Needs mpmath (Debian's python3-mpmath, which python3-sympy pulls in; bench/setup.sh installs it).
Usage: /usr/bin/python3 scripts/derive_vern9_dense.py [> weights.c]
"""
import os
import re
import sys
from fractions import Fraction
from functools import lru_cache

import mpmath as mp

mp.mp.dps = 50
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def read_vern9():
    """c, a (16 x 16) and b of vern9 from runtime/tableaus.txt, as exact fractions."""
    rows, c, b, inside = [], None, None, False
    with open(os.path.join(ROOT, "runtime", "tableaus.txt")) as fh:
        for line in fh:
            words = line.split()
            if not words or words[0].startswith("#"):
                continue
            if words[0] == "method":
                inside = words[1] == "vern9"
            elif inside and words[0] == "c":
                c = [Fraction(w) for w in words[1:]]
            elif inside and words[0] == "a":
                rows.append([Fraction(w) for w in words[1:]])
            elif inside and words[0] == "b":
                b = [Fraction(w) for w in words[1:]]
    return c, rows, b


def read_c_array(name):
    with open(os.path.join(ROOT, "runtime", "eom_tableau.c")) as fh:
        text = fh.read()
    m = re.search(r"const double " + name + r"\[\d+\] = \{([^}]*)\}", text)
    return [mp.mpf(v) for v in m.group(1).replace("\n", " ").split(",") if v.strip()]


@lru_cache(None)
def trees(n):
    """Rooted trees with n nodes, each a sorted tuple of its root's subtrees."""
    if n == 1:
        return ((),)
    out = set()

    def forests(left, bound):
        if left == 0:
            yield ()
            return
        for k in range(min(left, bound[0]), 0, -1):
            for t in trees(k):
                if (k, t) > bound:
                    continue
                for rest in forests(left - k, (k, t)):
                    yield ((k, t),) + rest

    for f in forests(n - 1, (n, ())):
        out.add(tuple(t for _, t in f))
    return tuple(sorted(out))


def order(t):
    return 1 + sum(order(u) for u in t)


def gamma(t):
    g = order(t)
    for u in t:
        g *= gamma(u)
    return g


def main():
    c, rows, b = read_vern9()
    s = 26
    A = [[mp.mpf(0)] * s for _ in range(s)]
    for i in range(16):
        for j in range(16):
            A[i][j] = mp.mpf(rows[i][j].numerator) / rows[i][j].denominator
    extra = read_c_array("eom_rk_vern9_extra_a")
    for e in range(10):
        for j in range(26):
            A[16 + e][j] = extra[26 * e + j]

    @lru_cache(None)
    def phi(t):
        v = [mp.mpf(1)] * s
        for u in t:
            w = phi(u)
            v = [v[i] * mp.fsum(A[i][j] * w[j] for j in range(s)) for i in range(s)]
        return tuple(v)

    stages = [0] + list(range(7, 15)) + list(range(16, 26))  # stages 1, 8..15, 17..26
    all_trees = [t for n in range(1, 10) for t in trees(n)]
    M = mp.matrix([[phi(t)[i] for i in stages] for t in all_trees])
    d = {}
    for p in range(1, 10):
        rhs = mp.matrix([mp.mpf(1) / gamma(t) if order(t) == p else 0 for t in all_trees])
        d[p], residual = mp.qr_solve(M, rhs)
        print(f"/* power {p}: least-squares residual {mp.nstr(residual, 3)} */", file=sys.stderr)
    for k, i in enumerate(stages):
        end = mp.fsum(d[p][k] for p in range(1, 10))
        bi = mp.mpf(b[i].numerator) / b[i].denominator if i < 16 else 0
        print(f"/* stage {i + 1}: b_i(1) - b_i = {mp.nstr(end - bi, 3)} */", file=sys.stderr)
    values = []
    for i in range(s):
        if i not in stages:
            values += ["0.0"] * 8
            continue
        k = stages.index(i)
        bi = mp.mpf(b[i].numerator) / b[i].denominator if i < 16 else mp.mpf(0)
        # (b_i(theta) / theta - b_i) / (theta - 1), by synthetic division of the degree-8 quotient
        quotient = [d[p][k] for p in range(1, 10)]  # b_i(theta) / theta, ascending powers
        quotient[0] -= bi
        q, acc = [], mp.mpf(0)
        for c in reversed(quotient):
            acc = acc + c
            q.append(acc)
        q.pop()  # the remainder, b_i(1) - b_i
        q = q[::-1]  # ascending, degree 7
        # in powers of u = 2 theta - 1: theta^m = ((u + 1) / 2)^m
        e = [mp.mpf(0)] * 8
        for m, c in enumerate(q):
            for j in range(m + 1):
                e[j] += c / mp.mpf(2) ** m * mp.binomial(m, j)
        values += [repr(float(v)) for v in e]
    print("const double eom_rk_vern9_dense[208] = {")
    print(",\n".join("    " + ", ".join(values[k:k + 4]) for k in range(0, len(values), 4)) + "};")

if __name__ == "__main__":
    main()
