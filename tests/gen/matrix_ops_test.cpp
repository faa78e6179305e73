// matrix_ops_test.cpp - the zero-skipping matrix arithmetic (gen/matrix_ops.cpp) against GiNaC's
// own matrix::mul, add, sub and mul_scalar, on matrices with zeros in every pattern: each result
// must be the same expression (is_equal after GiNaC's canonical evaluation, no expansion).
#include "symbolic/matrix_ops.h"

#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>

namespace {

int failures = 0;

void expect_same(const GiNaC::matrix &got, const GiNaC::matrix &want, const std::string &what)
{
    bool same = got.rows() == want.rows() && got.cols() == want.cols();
    for (unsigned i = 0; same && i < got.rows(); ++i)
        for (unsigned j = 0; same && j < got.cols(); ++j) same = got(i, j).is_equal(want(i, j));
    if (!same) {
        std::printf("%s differs from GiNaC's result\n", what.c_str());
        ++failures;
    }
}

// Entries drawn from zero, small integers, symbols, products and sums: three in eight zero.
GiNaC::matrix random_matrix(std::mt19937 &rng, unsigned rows, unsigned cols, const GiNaC::symbol &x,
                            const GiNaC::symbol &y)
{
    GiNaC::matrix A(rows, cols);
    for (unsigned i = 0; i < rows; ++i)
        for (unsigned j = 0; j < cols; ++j) {
            switch (rng() % 8) {
            case 0: A(i, j) = 1; break;
            case 1: A(i, j) = -2; break;
            case 2: A(i, j) = x; break;
            case 3: A(i, j) = GiNaC::sin(x) * y; break;
            case 4: A(i, j) = x - y; break;
            default: break;  // zero
            }
        }
    return A;
}

}  // namespace

int main()
{
    GiNaC::symbol x("x"), y("y");
    std::mt19937 rng(12345);
    for (int trial = 0; trial < 400; ++trial) {
        const unsigned n = 1 + rng() % 4, k = 1 + rng() % 4, m = 1 + rng() % 4;
        GiNaC::matrix A = random_matrix(rng, n, k, x, y), B = random_matrix(rng, k, m, x, y);
        GiNaC::matrix C = random_matrix(rng, n, k, x, y);
        const std::string t = " (trial " + std::to_string(trial) + ")";
        expect_same(eomgen::product(A, B), A.mul(B), "product" + t);
        expect_same(eomgen::sum(A, C), A.add(C), "sum" + t);
        expect_same(eomgen::difference(A, C), A.sub(C), "difference" + t);
        expect_same(eomgen::scaled(A, y), A.mul_scalar(y), "scaled by y" + t);
        expect_same(eomgen::scaled(A, 0), A.mul_scalar(0), "scaled by 0" + t);
    }
    // x - x and similar: a sum that cancels must come out as GiNaC's zero
    GiNaC::matrix P(1, 1), Q(1, 1);
    P(0, 0) = x;
    Q(0, 0) = x;
    expect_same(eomgen::difference(P, Q), P.sub(Q), "x - x");
    // mismatched shapes are an internal error, as in GiNaC, not a silently wrong result
    bool threw = false;
    try {
        eomgen::product(GiNaC::matrix(2, 3), GiNaC::matrix(2, 2));
    } catch (const std::logic_error &) {
        threw = true;
    }
    if (!threw) {
        std::printf("product of a 2x3 and a 2x2 matrix did not throw\n");
        ++failures;
    }
    if (failures) std::printf("%d failures\n", failures);
    return failures ? 1 : 0;
}
