#include "symbolic/matrix_ops.h"

#include <stdexcept>
#include <string>

namespace eomgen {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

// GiNaC's own operations throw for mismatched shapes; these must not quietly read past an edge
void need_shapes(bool ok, const char *what)
{
    if (!ok) throw std::logic_error(std::string("internal error: ") + what + " of matrices of mismatched shapes");
}

// a + b with a zero operand left out
ex plus(const ex &a, const ex &b)
{
    if (b.is_zero()) return a;
    if (a.is_zero()) return b;
    return a + b;
}

// a*b - c*d, with the products of a zero factor left out: most components of planar and
// single-axis kinematics are zero, and GiNaC builds and evaluates a node for every product and sum
ex product_difference(const ex &a, const ex &b, const ex &c, const ex &d)
{
    bool left = !a.is_zero() && !b.is_zero(), right = !c.is_zero() && !d.is_zero();
    if (left && right) return a * b - c * d;
    if (left) return a * b;
    if (right) return -(c * d);
    return 0;
}

// sum over k < n of x(k) * y(k), the products with a zero factor left out
template <class X, class Y>
ex sum_of_products(unsigned n, X x, Y y)
{
    GiNaC::exvector terms;
    for (unsigned k = 0; k < n; ++k)
        if (!x(k).is_zero() && !y(k).is_zero()) terms.push_back(x(k) * y(k));
    if (terms.empty()) return 0;
    return terms.size() == 1 ? terms[0] : GiNaC::add(terms);
}

}  // namespace

matrix product(const matrix &A, const matrix &B)
{
    need_shapes(A.cols() == B.rows(), "product");
    matrix C(A.rows(), B.cols());
    for (unsigned i = 0; i < A.rows(); ++i)
        for (unsigned j = 0; j < B.cols(); ++j)
            C(i, j) = sum_of_products(A.cols(), [&](unsigned k) { return A(i, k); }, [&](unsigned k) { return B(k, j); });
    return C;
}

matrix sum(const matrix &A, const matrix &B)
{
    need_shapes(A.rows() == B.rows() && A.cols() == B.cols(), "sum");
    matrix C(A.rows(), A.cols());
    for (unsigned i = 0; i < A.rows(); ++i)
        for (unsigned j = 0; j < A.cols(); ++j) C(i, j) = plus(A(i, j), B(i, j));
    return C;
}

matrix difference(const matrix &A, const matrix &B)
{
    need_shapes(A.rows() == B.rows() && A.cols() == B.cols(), "difference");
    matrix C(A.rows(), A.cols());
    for (unsigned i = 0; i < A.rows(); ++i)
        for (unsigned j = 0; j < A.cols(); ++j) C(i, j) = B(i, j).is_zero() ? A(i, j) : plus(A(i, j), -B(i, j));
    return C;
}

matrix scaled(const matrix &A, const ex &s)
{
    matrix C(A.rows(), A.cols());
    for (unsigned i = 0; i < A.rows(); ++i)
        for (unsigned j = 0; j < A.cols(); ++j)
            if (!A(i, j).is_zero()) C(i, j) = A(i, j) * s;
    return C;
}

ex dot3(const matrix &a, const matrix &b)
{
    return sum_of_products(3, [&](unsigned k) { return a(k, 0); }, [&](unsigned k) { return b(k, 0); });
}

matrix cross3(const matrix &a, const matrix &b)
{
    matrix c(3, 1);
    c(0, 0) = product_difference(a(1, 0), b(2, 0), a(2, 0), b(1, 0));
    c(1, 0) = product_difference(a(2, 0), b(0, 0), a(0, 0), b(2, 0));
    c(2, 0) = product_difference(a(0, 0), b(1, 0), a(1, 0), b(0, 0));
    return c;
}

Adjugate small_adjugate(size_t n, const std::function<GiNaC::ex(size_t, size_t)> &A)
{
    Adjugate out;
    out.adj.assign(n * n, GiNaC::ex(0));
    if (n == 1) {
        out.adj[0] = 1;
        out.det = A(0, 0);
    } else if (n == 2) {
        out.adj = {A(1, 1), -A(0, 1), -A(1, 0), A(0, 0)};
        out.det = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);
    } else {
        for (size_t i = 0; i < 3; ++i)  // adj[i][j] = cofactor C[j][i]
            for (size_t j = 0; j < 3; ++j) {
                size_t r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
                out.adj[i * 3 + j] = A(r0, c0) * A(r1, c1) - A(r0, c1) * A(r1, c0);
            }
        out.det = A(0, 0) * out.adj[0] + A(0, 1) * out.adj[3] + A(0, 2) * out.adj[6];
    }
    return out;
}

}  // namespace eomgen
