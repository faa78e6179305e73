#include "linearize/spectrum.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace eomgen {

const char *stability_name(Stability s)
{
    switch (s) {
    case Stability::asymptotically_stable: return "asymptotically stable";
    case Stability::marginally_stable: return "marginally stable";
    case Stability::unstable: return "unstable";
    case Stability::undecided: return "undecided";
    }
    return "";
}

namespace {

std::string text(std::complex<double> z)
{
    std::ostringstream o;
    o.precision(6);
    o << z.real() << (z.imag() < 0 ? " - " : " + ") << std::fabs(z.imag()) << "i";
    return o.str();
}

// Independent eigenvectors of lambda: singular values of A - lambda I at or below tol (the merge
// perturbation of analyse_spectrum: a double eigenvalue that rounding splits leaves two such).
long geometric_multiplicity(const Eigen::MatrixXd &A, std::complex<double> lambda, double tol)
{
    const long n = A.rows();
    Eigen::MatrixXcd shifted = A.cast<std::complex<double>>() - lambda * Eigen::MatrixXcd::Identity(n, n);
    Eigen::JacobiSVD<Eigen::MatrixXcd> svd(shifted);
    const Eigen::VectorXd sv = svd.singularValues();
    long k = 0;
    for (long i = 0; i < sv.size(); ++i) k += sv(i) <= tol ? 1 : 0;
    return k;
}

}  // namespace

Spectrum analyse_spectrum(const Eigen::MatrixXd &A)
{
    Spectrum out;
    const long n = A.rows();
    // relative to ||A|| alone, so that A and c A (the same model on another time scale) get the
    // same verdict; A == 0 gives tolerance 0, and its eigenvalues are exactly 0, semisimple
    out.tolerance = kRelativeTolerance * A.norm();
    if (n == 0) {
        out.verdict = Stability::asymptotically_stable;
        out.reason = "there are no states";
        return out;
    }
    if (!A.allFinite()) throw std::runtime_error("A has entries that are not finite numbers");
    Eigen::EigenSolver<Eigen::MatrixXd> es(A);
    // without convergence the eigenvalues are not set (not even to NaN)
    if (es.info() != Eigen::Success) throw std::runtime_error("the eigenvalue solver did not converge on A");
    const Eigen::VectorXcd lambda = es.eigenvalues();
    const Eigen::MatrixXcd V = es.eigenvectors();
    Eigen::FullPivLU<Eigen::MatrixXcd> lu(V);
    const bool invertible = lu.isInvertible();
    const Eigen::MatrixXcd W = invertible ? Eigen::MatrixXcd(lu.inverse()) : Eigen::MatrixXcd();
    for (long i = 0; i < n; ++i) {
        double kappa = std::numeric_limits<double>::infinity();
        if (invertible) kappa = W.row(i).norm() * V.col(i).norm();
        out.eigenvalues.push_back({lambda(i), kappa});
    }
    const double tol = out.tolerance;
    const double merge = kMergeTolerance * A.norm();
    // real parts within the tolerance of zero order as zero: rounding does not reorder the output
    auto re = [tol](const Eigenvalue &e) { return std::fabs(e.value.real()) <= tol ? 0.0 : e.value.real(); };
    std::sort(out.eigenvalues.begin(), out.eigenvalues.end(), [&](const Eigenvalue &a, const Eigenvalue &b) {
        if (re(a) != re(b)) return re(a) > re(b);
        return a.value.imag() > b.value.imag();
    });
    const Eigenvalue &top = out.eigenvalues.front();
    if (top.value.real() > tol) {
        out.verdict = Stability::unstable;
        out.reason = "the eigenvalue " + text(top.value) + " has a positive real part";
        return out;
    }
    bool on_axis = false;
    for (size_t i = 0; i < out.eigenvalues.size(); ++i) {
        const std::complex<double> li = out.eigenvalues[i].value;
        if (std::fabs(li.real()) > tol) continue;
        on_axis = true;
        // a cluster: the eigenvalues that a perturbation of A of the size rounding makes could merge
        // with li (each moves by about its condition number times the perturbation), at most
        // 100 tol away. The perturbation is merge = kMergeTolerance ||A||: the split pieces of a
        // defective eigenvalue (condition ~ 1/distance) stay together up to a split by a
        // perturbation of merge/2, while distinct slow modes beside fast ones stay apart: the
        // conjugates +-iw of an oscillator (condition ~ 1/(2w)) merge only for 2 w^2 <= merge, not
        // at the tolerance tol ~ sqrt(eps) ||A|| (the gyrocompass's 0.0016i beside 2400i)
        const double kappa_i = out.eigenvalues[i].condition;
        long cluster = 0;
        for (const auto &e : out.eigenvalues) {
            const double d = std::abs(e.value - li);
            cluster += d <= 100 * tol && d <= (kappa_i + e.condition) * merge ? 1 : 0;
        }
        if (cluster > 1 && geometric_multiplicity(A, li, merge) < cluster) {
            out.verdict = Stability::unstable;
            out.defective_cluster = true;
            out.reason = "the eigenvalue " + text(li) + " on the imaginary axis is not semisimple (" + std::to_string(cluster) +
                         " eigenvalues, fewer independent eigenvectors): the solution grows like a power of t";
            return out;
        }
    }
    if (on_axis) {
        out.verdict = Stability::marginally_stable;
        out.reason = "every eigenvalue has a real part <= tolerance, those on the imaginary axis are semisimple";
    } else {
        out.verdict = Stability::asymptotically_stable;
        out.reason = "every eigenvalue has a real part < -tolerance";
    }
    return out;
}

}  // namespace eomgen
