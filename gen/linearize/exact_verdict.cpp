#include "linearize/exact_verdict.h"

#include <stdexcept>
#include <vector>

using namespace GiNaC;

namespace eomgen {

namespace {

int sign_of(const ex &v)
{
    const numeric n = ex_to<numeric>(v);
    return n.is_zero() ? 0 : (n.is_positive() ? 1 : -1);
}

// The polynomial with p's roots, each once.
ex squarefree_part(const ex &p, const symbol &s) { return quo(p, gcd(p, p.diff(s)), s); }

// Distinct real roots of the squarefree b in (-inf, 0), b(0) != 0: V(-inf) - V(0), the sign changes
// of its Sturm sequence b, b', -rem(...).
int negative_real_roots(const ex &b, const symbol &z)
{
    std::vector<ex> seq{b, b.diff(z)};
    while (seq.back().degree(z) > 0) {
        ex r = -rem(seq[seq.size() - 2], seq.back(), z).expand();
        if (r.is_zero()) break;
        seq.push_back(r);
    }
    auto changes = [&](bool at_minus_infinity) {
        int count = 0, last = 0;
        for (const ex &q : seq) {
            int sg = at_minus_infinity ? sign_of(q.lcoeff(z)) * (q.degree(z) % 2 ? -1 : 1) : sign_of(q.subs(z == 0));
            if (sg == 0) continue;
            if (last != 0 && sg != last) ++count;
            last = sg;
        }
        return count;
    };
    return changes(true) - changes(false);
}

// Every root of q in the open left half-plane: the Hurwitz criterion, with q's leading
// coefficient made positive, every leading principal minor of its Hurwitz matrix positive.
bool hurwitz(ex q, const symbol &s)
{
    const int n = q.degree(s);
    if (n <= 0) return true;
    if (sign_of(q.lcoeff(s)) < 0) q = -q;
    auto a = [&](int k) { return k < 0 || k > n ? ex(0) : q.coeff(s, n - k); };  // q = a0 s^n + a1 s^(n-1) + ...
    matrix H(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) H(i, j) = a(2 * (j + 1) - (i + 1));
    for (int k = 1; k <= n; ++k) {
        matrix minor(k, k);
        for (int i = 0; i < k; ++i)
            for (int j = 0; j < k; ++j) minor(i, j) = H(i, j);
        if (sign_of(minor.determinant()) <= 0) return false;
    }
    return true;
}

struct Location {
    bool right = false;  // a root with Re > 0
    ex axis = 1;         // the squarefree polynomial whose roots are the roots on the imaginary axis
};

// Where the roots of the squarefree r lie. a = gcd(r(s), r(-s)) holds the roots whose negatives
// are roots too (those on the axis, and pairs +-lambda off it, one of which has Re > 0); the
// rest, r / a, has no root on the axis, and the Hurwitz criterion decides it. a(s) = s^m b(s^2):
// its roots are all on the axis exactly when every root of b is real and negative.
Location locate(const ex &r, const symbol &s)
{
    Location out;
    ex a = gcd(r, r.subs(s == -s).expand()).expand();
    if (a.degree(s) > 0) a = (a / a.lcoeff(s)).expand();
    out.right = !hurwitz(quo(r, a, s), s);
    ex even = a;
    if (a.degree(s) > 0 && a.subs(s == 0).is_zero()) even = quo(a, s, s).expand();
    const symbol z("z");
    ex b = 0;
    for (int k = 0; 2 * k <= even.degree(s); ++k) b += even.coeff(s, 2 * k) * pow(z, k);
    const int nb = b.degree(z);
    if (nb > 0 && negative_real_roots(b, z) < nb) out.right = true;
    out.axis = a;
    return out;
}

matrix polynomial_of_matrix(const ex &a, const symbol &s, const matrix &A)
{
    const unsigned n = A.rows();
    matrix out(n, n), power = ex_to<matrix>(unit_matrix(n));
    for (int k = 0; k <= a.degree(s); ++k) {
        out = out.add(power.mul_scalar(a.coeff(s, k)));
        power = power.mul(A);
    }
    return out;
}

}  // namespace

ExactVerdict exact_verdict(const ex &p_in, const symbol &s, const matrix &A)
{
    const ex p = p_in.expand();
    const Location loc = locate(squarefree_part(p, s), s);
    ExactVerdict out;
    if (loc.right) {
        out.verdict = Stability::unstable;
        out.reason = "the exact characteristic polynomial has a root with a positive real part (Sturm sequence, Hurwitz determinants)";
        return out;
    }
    const int on_axis_distinct = loc.axis.degree(s);
    if (on_axis_distinct == 0) {
        out.verdict = Stability::asymptotically_stable;
        out.reason = "every root of the exact characteristic polynomial has a negative real part (Hurwitz determinants)";
        return out;
    }
    // the eigenvalues on the axis with their multiplicities: each gcd with the axis polynomial
    // removes one more of each that is left
    int on_axis = 0;
    ex rest = p;
    for (ex g = gcd(rest, loc.axis); g.degree(s) > 0; g = gcd(rest, loc.axis)) rest = quo(rest, g, s), on_axis += g.degree(s);
    // semisimple exactly when their eigenvectors span their generalized eigenspace: the kernel of
    // axis(A), as many dimensions as the eigenvalues on the axis
    const long kernel = static_cast<long>(A.rows()) - static_cast<long>(polynomial_of_matrix(loc.axis, s, A).rank());
    if (kernel < on_axis) {
        out.verdict = Stability::unstable;
        out.reason = "an eigenvalue on the imaginary axis is not semisimple (" + std::to_string(on_axis) +
                     " eigenvalues there, " + std::to_string(kernel) + " independent eigenvectors): the solution grows like a power of t";
        return out;
    }
    out.verdict = Stability::marginally_stable;
    out.reason = "no root of the exact characteristic polynomial has a positive real part, the " + std::to_string(on_axis) +
                 " eigenvalues on the imaginary axis are semisimple";
    return out;
}

}  // namespace eomgen
