// spatial_algebra.h - spatial vectors (angular; linear) and 6x6 matrices of DAG nodes, and the
// operations of the articulated-body recursion (articulated.h) on them; a term with a zero factor
// is never built.
#ifndef EOMGEN_SPATIAL_ALGEBRA_H
#define EOMGEN_SPATIAL_ALGEBRA_H

#include <array>
#include <vector>

#include "ir/dag.h"

namespace eomgen {
namespace spatial {

using V6 = std::array<Scaled, 6>;   // (angular; linear)
using M6 = std::array<Scaled, 36>;  // row-major

const Scaled kZero{0, Dag::kOne};

class Algebra {
public:
    explicit Algebra(Dag &d) : d_(d) {}
    static bool zero(const Scaled &s) { return s.c == 0; }
    Scaled mul(const Scaled &a, const Scaled &b) { return zero(a) || zero(b) ? kZero : d_.product(a, b); }
    Scaled sum(std::vector<Scaled> terms)
    {
        std::vector<Scaled> kept;
        for (const Scaled &t : terms)
            if (!zero(t)) kept.push_back(t);
        if (kept.empty()) return kZero;
        if (kept.size() == 1) return kept[0];
        return d_.sum(kept);
    }
    Scaled add(const Scaled &a, const Scaled &b) { return sum({a, b}); }
    Scaled sub(const Scaled &a, const Scaled &b) { return sum({a, {-b.c, b.node}}); }
    // 1 / a as a factor that products keep whole: a product node of coefficient 1 is flattened
    // into the products it enters (dag.h), so every product with a^-1 would print its own
    // division (planar 10 links: 53 divisions where the recursion needs 10). Wrapped as -(-a^-1)
    // in a node of coefficient -1, the reciprocal is computed once and multiplied.
    Scaled inverse(const Scaled &a)
    {
        if (a.node == Dag::kOne) return {1 / a.c, Dag::kOne};
        Scaled r = d_.raised(a.node, -1);
        return {-r.c / a.c, d_.node_of({-1, r.node})};
    }
    // a b / D with Dinv = inverse(D). Where D divides a b as products (U's entry on a joint about
    // a frame axis is D itself; m l m l / (m l^2) = m at a point mass), the flattened product
    // cancels it exactly, and has no division: taken then.
    Scaled times_over(const Scaled &a, const Scaled &b, const Scaled &D, const Scaled &Dinv)
    {
        if (zero(a) || zero(b)) return kZero;
        const Scaled flat = d_.product(d_.product(a, b), {1 / D.c, d_.raised(D.node, -1).node});
        const Node &n = d_.at(flat.node);
        bool divides = true;
        if (n.op == NodeOp::Mul)
            for (int e : n.exps) divides = divides && e > 0;
        return divides ? flat : mul(mul(a, b), Dinv);
    }
    Scaled over(const Scaled &a, const Scaled &D, const Scaled &Dinv) { return times_over(a, {1, Dag::kOne}, D, Dinv); }
    V6 add(const V6 &a, const V6 &b)
    {
        V6 r;
        for (size_t i = 0; i < 6; ++i) r[i] = add(a[i], b[i]);
        return r;
    }
    V6 scale(const V6 &a, const Scaled &s)
    {
        V6 r;
        for (size_t i = 0; i < 6; ++i) r[i] = mul(a[i], s);
        return r;
    }
    Scaled dot(const V6 &a, const V6 &b)
    {
        std::vector<Scaled> t;
        for (size_t i = 0; i < 6; ++i) t.push_back(mul(a[i], b[i]));
        return sum(t);
    }
    // A v, or A^T v
    V6 times(const M6 &A, const V6 &v, bool transposed = false)
    {
        V6 r;
        for (size_t i = 0; i < 6; ++i) {
            std::vector<Scaled> t;
            for (size_t j = 0; j < 6; ++j) t.push_back(mul(transposed ? A[j * 6 + i] : A[i * 6 + j], v[j]));
            r[i] = sum(t);
        }
        return r;
    }
    // X^T I X of a symmetric I, its upper triangle computed and mirrored
    M6 congruence(const M6 &X, const M6 &I)
    {
        M6 P, R;
        for (size_t i = 0; i < 6; ++i)
            for (size_t j = 0; j < 6; ++j) {
                std::vector<Scaled> t;
                for (size_t k = 0; k < 6; ++k) t.push_back(mul(I[i * 6 + k], X[k * 6 + j]));
                P[i * 6 + j] = sum(t);
            }
        for (size_t i = 0; i < 6; ++i)
            for (size_t j = i; j < 6; ++j) {
                std::vector<Scaled> t;
                for (size_t k = 0; k < 6; ++k) t.push_back(mul(X[k * 6 + i], P[k * 6 + j]));
                R[i * 6 + j] = R[j * 6 + i] = sum(t);
            }
        return R;
    }
    std::array<Scaled, 3> cross(const Scaled *a, const Scaled *b)
    {
        return {sub(mul(a[1], b[2]), mul(a[2], b[1])), sub(mul(a[2], b[0]), mul(a[0], b[2])), sub(mul(a[0], b[1]), mul(a[1], b[0]))};
    }
    // v x m of motion vectors: (w x mw, w x mv + vo x mw)
    V6 cross_motion(const V6 &v, const V6 &m)
    {
        auto a = cross(&v[0], &m[0]), b = cross(&v[0], &m[3]), c = cross(&v[3], &m[0]);
        return {a[0], a[1], a[2], add(b[0], c[0]), add(b[1], c[1]), add(b[2], c[2])};
    }
    // v x* f of a force: (w x n + vo x f, w x f)
    V6 cross_force(const V6 &v, const V6 &f)
    {
        auto a = cross(&v[0], &f[0]), b = cross(&v[3], &f[3]), c = cross(&v[0], &f[3]);
        return {add(a[0], b[0]), add(a[1], b[1]), add(a[2], b[2]), c[0], c[1], c[2]};
    }

    // X^T I X of a composite inertia [[J, [h]x], [[h]x^T, m 1]] (J about the origin, h the first
    // moment) by its blocks, where the congruence would build m E^T E and such from E's entries: a
    // rotation, X = diag(E, E), gives J' = E^T J E and h' = E^T h; a translation by p, X = [[1, 0],
    // [-[p]x, 1]], gives J' = J + m (p.p 1 - p p^T) + 2 (p.h) 1 - h p^T - p h^T and h' = h + m p.
    M6 moved_composite(const M6 &I, const M6 &X, bool rotation, const std::array<Scaled, 3> &p)
    {
        const Scaled m = I[3 * 6 + 3];
        std::array<Scaled, 3> h{neg(I[1 * 6 + 5]), I[0 * 6 + 5], neg(I[0 * 6 + 4])}, h2;
        std::array<Scaled, 9> J, J2;
        for (size_t i = 0; i < 3; ++i)
            for (size_t k = 0; k < 3; ++k) J[i * 3 + k] = I[i * 6 + k];
        if (rotation) {
            std::array<Scaled, 9> P;  // J E
            for (size_t i = 0; i < 3; ++i)
                for (size_t k = 0; k < 3; ++k) P[i * 3 + k] = sum({mul(J[i * 3 + 0], X[0 * 6 + k]), mul(J[i * 3 + 1], X[1 * 6 + k]), mul(J[i * 3 + 2], X[2 * 6 + k])});
            for (size_t i = 0; i < 3; ++i) {
                h2[i] = sum({mul(X[0 * 6 + i], h[0]), mul(X[1 * 6 + i], h[1]), mul(X[2 * 6 + i], h[2])});
                for (size_t k = i; k < 3; ++k)
                    J2[i * 3 + k] = J2[k * 3 + i] = sum({mul(X[0 * 6 + i], P[0 * 3 + k]), mul(X[1 * 6 + i], P[1 * 3 + k]), mul(X[2 * 6 + i], P[2 * 3 + k])});
            }
        } else {
            const Scaled pp = sum({mul(p[0], p[0]), mul(p[1], p[1]), mul(p[2], p[2])});
            const Scaled ph = sum({mul(p[0], h[0]), mul(p[1], h[1]), mul(p[2], h[2])});
            const Scaled diagonal = add(mul(m, pp), {2 * ph.c, ph.node});
            for (size_t i = 0; i < 3; ++i) {
                h2[i] = add(h[i], mul(m, p[i]));
                for (size_t k = i; k < 3; ++k)
                    J2[i * 3 + k] = J2[k * 3 + i] = sum({J[i * 3 + k], i == k ? diagonal : kZero, neg(mul(m, mul(p[i], p[k]))),
                                                         neg(mul(h[i], p[k])), neg(mul(p[i], h[k]))});
            }
        }
        M6 R;
        R.fill(kZero);
        for (size_t i = 0; i < 3; ++i) {
            for (size_t k = 0; k < 3; ++k) R[i * 6 + k] = J2[i * 3 + k];
            R[(3 + i) * 6 + 3 + i] = m;
        }
        // [h]x in the upper right, its transpose in the lower left
        const Scaled hx[9] = {kZero, neg(h2[2]), h2[1], h2[2], kZero, neg(h2[0]), neg(h2[1]), h2[0], kZero};
        for (size_t i = 0; i < 3; ++i)
            for (size_t k = 0; k < 3; ++k) R[i * 6 + 3 + k] = R[(3 + k) * 6 + i] = hx[i * 3 + k];
        return R;
    }
    static Scaled neg(const Scaled &a) { return {-a.c, a.node}; }

private:
    Dag &d_;
};

inline V6 zero6()
{
    V6 r;
    r.fill(kZero);
    return r;
}

inline M6 zero36()
{
    M6 r;
    r.fill(kZero);
    return r;
}

}  // namespace spatial
}  // namespace eomgen

#endif
