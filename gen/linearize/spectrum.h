// spectrum.h - the eigenvalues of a state matrix A (Eigen's real Schur-based EigenSolver, from the
// matrix, not from the roots of its characteristic polynomial), their condition numbers, and the
// stability verdict of the linear system x' = A x.
#ifndef EOMGEN_SPECTRUM_H
#define EOMGEN_SPECTRUM_H

#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

namespace eomgen {

struct Eigenvalue {
    std::complex<double> value;
    // ||y|| ||x|| / |y^H x| for the right and left eigenvectors x, y (the rows of V^-1): the
    // first-order sensitivity of the eigenvalue to a perturbation of A of norm 1; infinite
    // (or huge) where A is defective
    double condition;
};

// undecided: the numbers at hand cannot tell (linearize_command.cpp: a numeric cluster on the
// imaginary axis where no exact polynomial decides)
enum class Stability { asymptotically_stable, marginally_stable, unstable, undecided };

struct Spectrum {
    // by decreasing real part (those within the tolerance of 0 as 0), then decreasing imaginary part
    std::vector<Eigenvalue> eigenvalues;
    // |Re| <= tolerance counts as on the imaginary axis: kRelativeTolerance * ||A||_F
    // (0 for A == 0, whose eigenvalues are exactly 0 and semisimple)
    double tolerance = 0;
    Stability verdict = Stability::unstable;
    std::string reason;  // one sentence: which eigenvalues decide the verdict
    // the verdict is unstable because a cluster on the imaginary axis has fewer independent
    // eigenvectors than members: a Jordan block, or distinct eigenvalues closer than rounding
    // resolves
    bool defective_cluster = false;
    // decided in exact arithmetic (exact_verdict.h), not from the double eigenvalues
    bool exact = false;
};

// sqrt(machine epsilon): eigenvalues of a Jordan block of size 2 computed in double scatter by
// about that much relative to ||A||, semisimple ones by far less.
constexpr double kRelativeTolerance = 1.4901161193847656e-08;
// The perturbation of A, relative to ||A||_F, that decides which eigenvalues on the imaginary axis
// could be one defective eigenvalue: 1e4 times the machine epsilon, above what rounding the
// entries and the QR iteration's backward error make (spectrum.cpp)
constexpr double kMergeTolerance = 1e4 * 2.220446049250313e-16;

// Asymptotically stable: every Re < -tol. Marginally stable: every Re <= tol, and each eigenvalue
// with |Re| <= tol semisimple (its cluster, the eigenvalues within 100 tol of it and within the
// sum of the two condition numbers times tol, has as many independent eigenvectors as members:
// singular values of A - lambda I below tol). Unstable
// otherwise. An empty A (no states) is asymptotically stable. Throws std::runtime_error if A has
// an entry that is not finite or the QR iteration does not converge.
Spectrum analyse_spectrum(const Eigen::MatrixXd &A);

const char *stability_name(Stability s);

}  // namespace eomgen

#endif
