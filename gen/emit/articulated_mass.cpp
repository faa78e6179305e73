#include "emit/articulated_mass.h"

// A test build may compile this file with EOMGEN_CRBA_MUTANT set, to show that the tests of
// tests/gen/articulated_mass_test.cpp fail on a wrong M: 1 leaves the last child out of each
// composite inertia, 2 skips the transform X_k^T on the walk to the base.
#ifndef EOMGEN_CRBA_MUTANT
#define EOMGEN_CRBA_MUTANT 0
#endif

namespace eomgen {

using namespace spatial;

namespace {

// X_c^T I X_c of a link's composite inertia I (articulated.h: X_c is diag(E, E) of a rotation or
// [[1, 0], [-[p]x, 1]] of a translation by p; an X that is both, the identity, either way).
M6 moved(Algebra &al, const M6 &I, const M6 &X)
{
    bool rotation = true;
    for (size_t i = 3; i < 6; ++i)
        for (size_t k = 0; k < 3; ++k) rotation = rotation && Algebra::zero(X[i * 6 + k]);
    // -[p]x = [[0, p3, -p2], [-p3, 0, p1], [p2, -p1, 0]]
    const std::array<Scaled, 3> p{X[4 * 6 + 2], X[5 * 6 + 0], X[3 * 6 + 1]};
    return al.moved_composite(I, X, rotation, p);
}

}  // namespace

SpelledSystem composite_mass_forcing(Dag &dag, const ArticulatedDynamics &d, size_t n)
{
    Algebra al(dag);
    const std::vector<ArticulatedLink> &links = d.links;
    const size_t nl = links.size();
    std::vector<M6> IC(nl);
    for (size_t i = 0; i < nl; ++i) IC[i] = links[i].inertia;
    std::vector<bool> added(nl, false);  // for the mutant: whether a link's parent has a child in it
    for (size_t r = nl; r-- > 0;) {
        const int up = links[r].parent;
        if (up < 0) continue;
        if (EOMGEN_CRBA_MUTANT == 1 && !added[static_cast<size_t>(up)]) {
            added[static_cast<size_t>(up)] = true;
            continue;
        }
        const M6 m = moved(al, IC[r], links[r].X);
        for (size_t k = 0; k < 36; ++k) IC[static_cast<size_t>(up)][k] = al.add(IC[static_cast<size_t>(up)][k], m[k]);
    }
    SpelledSystem out{std::vector<Scaled>(n * n, kZero), std::vector<Scaled>(n, kZero)};
    for (size_t i = 0; i < nl; ++i) {
        const int ci = links[i].coord;
        if (ci < 0) continue;
        V6 F = al.times(IC[i], links[i].S);
        out.M[static_cast<size_t>(ci) * n + static_cast<size_t>(ci)] = al.dot(links[i].S, F);
        for (size_t k = i; links[k].parent >= 0;) {
            if (EOMGEN_CRBA_MUTANT != 2) F = al.times(links[k].X, F, true);
            k = static_cast<size_t>(links[k].parent);
            const int ck = links[k].coord;
            if (ck < 0) continue;
            const Scaled Mik = al.dot(links[k].S, F);
            out.M[static_cast<size_t>(ci) * n + static_cast<size_t>(ck)] = out.M[static_cast<size_t>(ck) * n + static_cast<size_t>(ci)] = Mik;
        }
    }
    // the Newton-Euler loads at udot = 0, then carried inward
    std::vector<V6> a(nl), F(nl);
    for (size_t i = 0; i < nl; ++i) {
        const ArticulatedLink &l = links[i];
        a[i] = al.add(al.times(l.X, l.parent < 0 ? d.base : a[static_cast<size_t>(l.parent)]), l.c);
        F[i] = al.add(al.add(al.times(l.inertia, a[i]), al.cross_force(l.v, al.times(l.inertia, l.v))), al.scale(l.applied, {-1, Dag::kOne}));
    }
    for (size_t r = nl; r-- > 0;) {
        const ArticulatedLink &l = links[r];
        if (l.coord >= 0) out.f[static_cast<size_t>(l.coord)] = al.sub(d.tau[static_cast<size_t>(l.coord)], al.dot(l.S, F[r]));
        if (l.parent >= 0) F[static_cast<size_t>(l.parent)] = al.add(F[static_cast<size_t>(l.parent)], al.times(l.X, F[r], true));
    }
    return out;
}

}  // namespace eomgen
