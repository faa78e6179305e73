#!/usr/bin/python3
"""Derives the weights of the dense output of Verner's pairs vern8 and vern9 (eom_rk_vern8_dense,
eom_rk_vern9_dense in runtime/eom_tableau.c) and prints them as that C array.

The interpolant is x(t + theta h) ~ x + h sum_i b_i(theta) k_i over the stages of the pair
(runtime/tableaus.txt) whose weights or extra-stage coefficients are not all zero, and its extra
stages (eom_rk_NAME_extra_a and _extra_c in runtime/eom_tableau.c; the first is f at the new
point), each b_i a polynomial of degree p (the pair's order) with b_i(0) = 0. For every power m of
theta, Butcher's continuous order conditions

    sum_i [theta^m] b_i(theta) Phi_i(t) = (1 / gamma(t) if |t| = m else 0)   for all rooted trees t, |t| <= p

form a linear system (vern9: 19 unknowns over 486 trees; vern8: 16 over 200). It is solved here by
least squares in 50-digit arithmetic; the script prints the residuals (consistent to rounding of
the extra stages' doubles when the data is right) and b_i(1) - b_i (zero: the interpolant ends at
the solution).

The monomial coefficients reach 1e4 with alternating signs, which would cost four digits in double
precision, so the array holds another form of the same polynomials:

    b_i(theta) = theta (b_i + (theta - 1) sum_{j=0..p-2} e_ij (2 theta - 1)^j)

with small |e_ij| (vern9: <= 23); it ends at b_i exactly. eom_rk_NAME_dense[(p - 1) i + j] = e_ij
for every slot i (stages and extra stages).

Needs mpmath (Debian's python3-mpmath, which python3-sympy pulls in; bench/setup.sh installs it).
Usage: /usr/bin/python3 scripts/derive_verner_dense.py vern8|vern9 [> weights.c]
"""
import os
import re
import sys
from fractions import Fraction
from functools import lru_cache

import mpmath as mp

mp.mp.dps = 50
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


# name: (stages of the pair, extra stages)
METHODS = {"vern8": (13, 8), "vern9": (16, 10)}


def read_pair(name):
    """c, a (s x s) and b of a pair from runtime/tableaus.txt, as exact fractions."""
    rows, c, b, inside = [], None, None, False
    with open(os.path.join(ROOT, "runtime", "tableaus.txt")) as fh:
        for line in fh:
            words = line.split()
            if not words or words[0].startswith("#"):
                continue
            if words[0] == "method":
                inside = words[1] == name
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
    if len(sys.argv) != 2 or sys.argv[1] not in METHODS:
        sys.exit("usage: derive_verner_dense.py " + "|".join(METHODS))
    name = sys.argv[1]
    st, extras = METHODS[name]
    c, rows, b = read_pair(name)
    p = int(name[-1])  # the pair's order
    s = st + extras
    A = [[mp.mpf(0)] * s for _ in range(s)]
    for i in range(st):
        for j in range(st):
            A[i][j] = mp.mpf(rows[i][j].numerator) / rows[i][j].denominator
    extra = read_c_array("eom_rk_" + name + "_extra_a")
    for e in range(extras):
        for j in range(s):
            A[st + e][j] = extra[s * e + j]

    @lru_cache(None)
    def phi(t):
        v = [mp.mpf(1)] * s
        for u in t:
            w = phi(u)
            v = [v[i] * mp.fsum(A[i][j] * w[j] for j in range(s)) for i in range(s)]
        return tuple(v)

    def weight(i):
        return mp.mpf(b[i].numerator) / b[i].denominator if i < st else mp.mpf(0)

    # the slots that enter: a nonzero weight, or a nonzero coefficient in an extra stage
    stages = [i for i in range(s)
              if i >= st or b[i] != 0 or any(A[st + e][i] != 0 for e in range(extras))]
    all_trees = [t for n in range(1, p + 1) for t in trees(n)]
    M = mp.matrix([[phi(t)[i] for i in stages] for t in all_trees])
    d = {}
    for m in range(1, p + 1):
        rhs = mp.matrix([mp.mpf(1) / gamma(t) if order(t) == m else 0 for t in all_trees])
        d[m], residual = mp.qr_solve(M, rhs)
        print(f"/* power {m}: least-squares residual {mp.nstr(residual, 3)} */", file=sys.stderr)
    for k, i in enumerate(stages):
        end = mp.fsum(d[m][k] for m in range(1, p + 1))
        print(f"/* stage {i + 1}: b_i(1) - b_i = {mp.nstr(end - weight(i), 3)} */", file=sys.stderr)
    values = []
    for i in range(s):
        if i not in stages:
            values += ["0.0"] * (p - 1)
            continue
        k = stages.index(i)
        # (b_i(theta) / theta - b_i) / (theta - 1), by synthetic division of the quotient
        quotient = [d[m][k] for m in range(1, p + 1)]  # b_i(theta) / theta, ascending powers
        quotient[0] -= weight(i)
        q, acc = [], mp.mpf(0)
        for coef in reversed(quotient):
            acc = acc + coef
            q.append(acc)
        q.pop()  # the remainder, b_i(1) - b_i
        q = q[::-1]  # ascending, degree p - 2
        # in powers of u = 2 theta - 1: theta^m = ((u + 1) / 2)^m
        e = [mp.mpf(0)] * (p - 1)
        for m, coef in enumerate(q):
            for j in range(m + 1):
                e[j] += coef / mp.mpf(2) ** m * mp.binomial(m, j)
        values += [repr(float(v)) for v in e]
    print(f"const double eom_rk_{name}_dense[{len(values)}] = {{")
    print(",\n".join("    " + ", ".join(values[k:k + 4]) for k in range(0, len(values), 4)) + "};")


if __name__ == "__main__":
    main()
