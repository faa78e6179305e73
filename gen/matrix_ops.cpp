#include "matrix_ops.h"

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

}  // namespace

matrix product(const matrix &A, const matrix &B)
{
    need_shapes(A.cols() == B.rows(), "product");
    matrix C(A.rows(), B.cols());
    for (unsigned i = 0; i < A.rows(); ++i)
        for (unsigned j = 0; j < B.cols(); ++j) {
            GiNaC::exvector terms;
            for (unsigned k = 0; k < A.cols(); ++k)
                if (!A(i, k).is_zero() && !B(k, j).is_zero()) terms.push_back(A(i, k) * B(k, j));
            if (terms.size() == 1) C(i, j) = terms[0];
            else if (!terms.empty()) C(i, j) = GiNaC::add(terms);
        }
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

}  // namespace eomgen
