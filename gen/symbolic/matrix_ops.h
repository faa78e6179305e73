// matrix_ops.h - products and sums of small GiNaC matrices, and dot and cross products of
// 3-vectors, that leave out every term with a zero operand.
//
// Kinematics of planar and single-axis chains are mostly zeros: a rotation about z has five
// nonzero entries of nine, a planar velocity one or two of three. GiNaC builds, evaluates and frees
// a node for every product and sum, 0 * x and 0 + 0 included (matrix::mul skips zeros only on its
// left, matrix::add not at all). The results are the same expressions GiNaC would give.
#ifndef EOMGEN_MATRIX_OPS_H
#define EOMGEN_MATRIX_OPS_H

#include <ginac/ginac.h>

#include <functional>
#include <vector>

namespace eomgen {

GiNaC::matrix product(const GiNaC::matrix &A, const GiNaC::matrix &B);  // A B; shapes must agree
GiNaC::matrix sum(const GiNaC::matrix &A, const GiNaC::matrix &B);      // same shapes
GiNaC::matrix difference(const GiNaC::matrix &A, const GiNaC::matrix &B);
GiNaC::matrix scaled(const GiNaC::matrix &A, const GiNaC::ex &s);
GiNaC::ex dot3(const GiNaC::matrix &a, const GiNaC::matrix &b);       // 3x1 columns
GiNaC::matrix cross3(const GiNaC::matrix &a, const GiNaC::matrix &b);

// The adjugate (n*n row-major, adj = det * A^-1) and the determinant of the n x n matrix whose
// entries are A(i, j), for n <= 3, the cofactors written out: GiNaC's matrix::inverse normalizes
// every pivot (gcd of multivariate trig polynomials), which takes minutes even at n = 3.
struct Adjugate {
    std::vector<GiNaC::ex> adj;
    GiNaC::ex det;
};
Adjugate small_adjugate(size_t n, const std::function<GiNaC::ex(size_t, size_t)> &A);

}  // namespace eomgen

#endif
