// Tests of gen/linearize against references that do not come from it: eigenvalues and
// characteristic polynomials known in closed form (pendulum, double pendulum of equal links,
// damped pendulum, the sleeping top's stability criterion, the harmonic oscillator), A and B
// against central finite differences of the generated and compiled rhs and against its jac_x and
// jac_u, the symbolic M/C/K split against A, and the Newton equilibrium against bisection.
// Usage: linearize_test MODELS.def CASES.def
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "eom_model.h"
#include "lang/parser.h"
#include "linearize/exact_verdict.h"
#include "linearize/linearization.h"
#include "linearize/spectrum.h"

extern "C" {
extern const eom_model double_pendulum_model, damped_pendulum_model, top_kane_model, oscillator_model, tank_model, polaris_model;
extern const eom_model pendulum_model, sleeping_top_model, double_pendulum_input_mass_model;
}

using namespace eomgen;
using GiNaC::ex;
using GiNaC::numeric;
using GiNaC::matrix;
using GiNaC::pow;
using GiNaC::symbol;

namespace {

int failures = 0;

void check(bool ok, const std::string &what)
{
    if (!ok) {
        ++failures;
        std::printf("FAIL %s\n", what.c_str());
    }
}

void close(double got, double want, double tol, const std::string &what)
{
    char buf[160];
    std::snprintf(buf, sizeof buf, " (got %.15g, want %.15g, tolerance %.3g)", got, want, tol);
    check(std::fabs(got - want) <= tol, what + buf);
}

std::string slurp(const std::string &path)
{
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

struct Case {
    DerivedModel d;
    OperatingPoint pt;
    const eom_model *compiled;
};

Case load(const std::string &file, const std::string &name, const eom_model *compiled)
{
    FileAst f = parse_models(file, slurp(file));
    for (const auto &m : f.models)
        if (m.name == name) {
            Case c{derive_for_analysis(m), {}, compiled};
            c.pt = initial_point(c.d.sys());
            return c;
        }
    throw std::runtime_error("no model " + name);
}

size_t index_of(const std::vector<Variable> &v, const std::string &name)
{
    for (size_t i = 0; i < v.size(); ++i)
        if (v[i].name == name) return i;
    throw std::runtime_error("no variable " + name);
}

void set_state(Case &c, const std::string &name, const numeric &v) { c.pt.x[index_of(c.d.sys().states, name)] = v; }
void set_param(Case &c, const std::string &name, const numeric &v) { c.pt.p[index_of(c.d.sys().params, name)] = v; }
void set_input(Case &c, const std::string &name, const numeric &v) { c.pt.u[index_of(c.d.sys().inputs, name)] = v; }
numeric param(const Case &c, const std::string &name) { return c.pt.p[index_of(c.d.sys().params, name)]; }

void linearize(const Case &c, Eigen::VectorXd &xdot, Eigen::MatrixXd &A, Eigen::MatrixXd &B)
{
    NumericJacobians jac(c.d);
    jac.evaluate(doubles(c.pt.x), doubles(c.pt.u), doubles(c.pt.p), xdot, A, B);
}

// the compiled model's parameter struct at the point's values
std::vector<double> compiled_params(const Case &c)
{
    const eom_model *m = c.compiled;
    std::vector<double> p(m->params_size / sizeof(double) + 1);
    m->default_params(p.data());
    for (int i = 0; i < m->np; ++i) {
        double v = c.pt.p[index_of(c.d.sys().params, m->param_names[i])].to_double();
        std::memcpy(reinterpret_cast<char *>(p.data()) + m->param_offsets[i], &v, sizeof v);
    }
    return p;
}

// A, B against central differences of the compiled rhs, and against its jac_x, jac_u
void against_compiled(const Case &c, const std::string &what)
{
    Eigen::VectorXd xdot;
    Eigen::MatrixXd A, B;
    linearize(c, xdot, A, B);
    const eom_model *m = c.compiled;
    const int nx = m->nx, nu = m->nu;
    std::vector<double> p = compiled_params(c), x = doubles(c.pt.x), u = doubles(c.pt.u), f1(nx), f2(nx);
    std::vector<double> J(static_cast<size_t>(nx * nx)), Bc(static_cast<size_t>(nx * (nu ? nu : 1)));
    check(m->jac_x(0, x.data(), u.data(), p.data(), J.data()) == 0, what + ": jac_x");
    if (nu) check(m->jac_u(0, x.data(), u.data(), p.data(), Bc.data()) == 0, what + ": jac_u");
    const double scale = std::max(1.0, A.cwiseAbs().maxCoeff());
    auto fd = [&](std::vector<double> &v, size_t j, int col, bool input) {
        const double h = 1e-6 * std::max(1.0, std::fabs(v[j])), v0 = v[j];
        v[j] = v0 + h;
        m->rhs(0, x.data(), u.data(), p.data(), f1.data());
        v[j] = v0 - h;
        m->rhs(0, x.data(), u.data(), p.data(), f2.data());
        v[j] = v0;
        for (int i = 0; i < nx; ++i) {
            const double d = (f1[static_cast<size_t>(i)] - f2[static_cast<size_t>(i)]) / (2 * h);
            const double ours = input ? B(i, col) : A(i, col);
            const double emitted = input ? Bc[static_cast<size_t>(i * nu + col)] : J[static_cast<size_t>(i * nx + col)];
            const std::string at = what + (input ? " B[" : " A[") + std::to_string(i) + "," + std::to_string(col) + "]";
            // central differences: h^2 truncation and eps/h rounding, both far below 1e-6
            close(ours, d, 1e-6 * scale, at + " vs central difference");
            close(ours, emitted, 1e-12 * scale, at + " vs the emitted Jacobian");
        }
    };
    for (int j = 0; j < nx; ++j) fd(x, static_cast<size_t>(j), j, false);
    for (int j = 0; j < nu; ++j) fd(u, static_cast<size_t>(j), j, true);
    std::vector<double> r(static_cast<size_t>(nx));
    m->rhs(0, x.data(), u.data(), p.data(), r.data());
    for (int i = 0; i < nx; ++i) close(xdot(i), r[static_cast<size_t>(i)], 1e-12 * std::max(1.0, std::fabs(r[static_cast<size_t>(i)])), what + " xdot");
}

Eigen::MatrixXd numeric_matrix(const SymbolicLinearization &L, const GiNaC::matrix &a)
{
    Eigen::MatrixXd out(a.rows(), a.cols());
    for (unsigned i = 0; i < a.rows(); ++i)
        for (unsigned j = 0; j < a.cols(); ++j) out(i, j) = GiNaC::ex_to<numeric>(at_parameters(L, a(i, j))).to_double();
    return out;
}

// A = [[0, I], [-M^-1 K, -M^-1 C]] and B = [0; M^-1 Bu] from the symbolic split at the parameters
void split_against_A(const Case &c, const std::string &what)
{
    SymbolicLinearization L = symbolic_linearization(c.d, c.pt);
    check(L.second_order, what + ": second order");
    Eigen::VectorXd xdot;
    Eigen::MatrixXd A, B;
    linearize(c, xdot, A, B);
    const long n = static_cast<long>(L.M.rows());
    Eigen::MatrixXd M = numeric_matrix(L, L.M), C = numeric_matrix(L, L.C), K = numeric_matrix(L, L.K);
    Eigen::MatrixXd want = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    want.topRightCorner(n, n).setIdentity();
    want.bottomLeftCorner(n, n) = -M.lu().solve(K);
    want.bottomRightCorner(n, n) = -M.lu().solve(C);
    const double scale = std::max(1.0, A.cwiseAbs().maxCoeff());
    check((A - want).cwiseAbs().maxCoeff() <= 1e-12 * scale, what + ": A = [[0, I], [-M^-1 K, -M^-1 C]]");
    if (L.Bu.cols()) {
        Eigen::MatrixXd Bl = M.lu().solve(numeric_matrix(L, L.Bu));
        check((B.bottomRows(n) - Bl).cwiseAbs().maxCoeff() <= 1e-12 * scale, what + ": B = [0; M^-1 Bu]");
    }
}

// the coefficient of s^k of the characteristic polynomial at the parameters, exactly
numeric coefficient(const SymbolicLinearization &L, int k)
{
    return GiNaC::ex_to<numeric>(at_parameters(L, L.characteristic.expand().coeff(L.s, k)));
}

Spectrum spectrum_of(const Case &c)
{
    Eigen::VectorXd xdot;
    Eigen::MatrixXd A, B;
    linearize(c, xdot, A, B);
    return analyse_spectrum(A);
}

void pendulum(const std::string &cases)
{
    Case c = load(cases, "pendulum", &pendulum_model);
    set_state(c, "q", 0);
    const numeric m = param(c, "m"), l = param(c, "l"), g = param(c, "g");
    SymbolicLinearization L = symbolic_linearization(c.d, c.pt);
    check(coefficient(L, 2) == m * l * l && coefficient(L, 1) == 0 && coefficient(L, 0) == m * g * l,
          "pendulum: det = m l^2 s^2 + m g l exactly");
    Spectrum s = spectrum_of(c);
    const double w = std::sqrt(g.to_double() / l.to_double());
    check(s.eigenvalues.size() == 2, "pendulum: two eigenvalues");
    close(s.eigenvalues[0].value.imag(), w, 1e-12 * w, "pendulum: omega = sqrt(g/l)");
    close(s.eigenvalues[1].value.imag(), -w, 1e-12 * w, "pendulum: -omega");
    check(s.verdict == Stability::marginally_stable, "pendulum: marginally stable");
    set_state(c, "q", numeric(GiNaC::ex_to<numeric>(GiNaC::Pi.evalf())));  // hanging upside down
    check(spectrum_of(c).verdict == Stability::unstable, "pendulum upright: unstable");
    set_state(c, "q", numeric(2, 5));
    set_state(c, "q_dot", numeric(-3, 2));
    set_input(c, "tau", numeric(1, 3));
    against_compiled(c, "pendulum");
    split_against_A(c, "pendulum");
}

void double_pendulum(const std::string &models)
{
    Case c = load(models, "double_pendulum", &double_pendulum_model);
    const numeric m(3, 2), l(1, 2);  // equal links
    for (const char *p : {"m1", "m2"}) set_param(c, p, m);
    for (const char *p : {"l1", "l2"}) set_param(c, p, l);
    set_state(c, "q1", 0), set_state(c, "q2", 0);
    const numeric g = param(c, "g");
    // M = m l^2 [[5, 2], [2, 1]], K = m g l [[3, 1], [1, 1]]: det = m^2 l^4 (s^4 + 4 (g/l) s^2 + 2 (g/l)^2)
    SymbolicLinearization L = symbolic_linearization(c.d, c.pt);
    const numeric a = m * m * l * l * l * l, w = g / l;
    check(coefficient(L, 4) == a && coefficient(L, 2) == 4 * w * a && coefficient(L, 0) == 2 * w * w * a &&
              coefficient(L, 3) == 0 && coefficient(L, 1) == 0,
          "double pendulum: det(M s^2 + K) exactly");
    Spectrum s = spectrum_of(c);
    const double wd = w.to_double();
    const double hi = std::sqrt((2 + std::sqrt(2.0)) * wd), lo = std::sqrt((2 - std::sqrt(2.0)) * wd);
    check(s.eigenvalues.size() == 4, "double pendulum: four eigenvalues");
    close(s.eigenvalues[0].value.imag(), hi, 1e-12 * hi, "double pendulum: omega^2 = (2 + sqrt 2) g/l");
    close(s.eigenvalues[1].value.imag(), lo, 1e-12 * hi, "double pendulum: omega^2 = (2 - sqrt 2) g/l");
    for (const auto &e : s.eigenvalues) check(std::fabs(e.value.real()) <= s.tolerance, "double pendulum: on the axis");
    for (const auto &e : s.eigenvalues) check(e.condition >= 1 && e.condition < 10, "double pendulum: condition in [1, 10)");
    check(s.verdict == Stability::marginally_stable, "double pendulum: marginally stable");
    // away from equilibrium, with speeds: C != 0 (Coriolis), a0 != 0
    set_state(c, "q1", numeric(1, 2)), set_state(c, "q2", numeric(-3, 10));
    set_state(c, "q1_dot", numeric(7, 10)), set_state(c, "q2_dot", numeric(-6, 5));
    set_input(c, "tau1", numeric(1, 4));
    against_compiled(c, "double pendulum");
    split_against_A(c, "double pendulum");
}

void damped_pendulum(const std::string &models)
{
    Case c = load(models, "damped_pendulum", &damped_pendulum_model);
    against_compiled(c, "damped pendulum at its initial state");
    split_against_A(c, "damped pendulum at its initial state");
    set_state(c, "q", 0);
    const numeric m = param(c, "m"), l = param(c, "l"), J = param(c, "J"), k = param(c, "k"), cc = param(c, "c"), g = param(c, "g");
    // (m l^2 + J) s^2 + c s + k + m g l
    SymbolicLinearization L = symbolic_linearization(c.d, c.pt);
    check(coefficient(L, 2) == m * l * l + J && coefficient(L, 1) == cc && coefficient(L, 0) == k + m * g * l,
          "damped pendulum: det exactly");
    const double a2 = (m * l * l + J).to_double(), a1 = cc.to_double(), a0 = (k + m * g * l).to_double();
    const std::complex<double> root = (-a1 + std::sqrt(std::complex<double>(a1 * a1 - 4 * a2 * a0))) / (2 * a2);
    Spectrum s = spectrum_of(c);
    close(s.eigenvalues[0].value.real(), root.real(), 1e-12 * std::abs(root), "damped pendulum: Re of the root");
    close(s.eigenvalues[0].value.imag(), root.imag(), 1e-12 * std::abs(root), "damped pendulum: Im of the root");
    check(s.verdict == Stability::asymptotically_stable, "damped pendulum: asymptotically stable");
    check(L.C(0, 0).is_equal(c.d.mech->params[index_of(c.d.mech->params, "c")].sym), "damped pendulum: C = c");
    // equilibrium under a torque: m g l sin q + k q = tau, by bisection on [0, pi/2]
    Case e = load(models, "damped_pendulum", &damped_pendulum_model);
    set_input(e, "tau", 1);
    NumericJacobians jac(e.d);
    NewtonResult r = find_equilibrium(e.d, jac, e.pt);
    check(r.converged, "damped pendulum: Newton converges");
    double lo = 0, hi = 1.5707963267948966;
    auto h = [&](double q) { return (m * g * l).to_double() * std::sin(q) + k.to_double() * q - 1; };
    for (int i = 0; i < 200; ++i) (h((lo + hi) / 2) > 0 ? hi : lo) = (lo + hi) / 2;
    close(e.pt.x[0].to_double(), lo, 1e-14, "damped pendulum: the equilibrium under tau = 1");
    check(e.pt.x[1].is_zero(), "damped pendulum: the equilibrium's speed is 0");
    check(std::fabs(e.pt.x[0].to_double() - 0.3) > 0.1, "damped pendulum: the initial state is no equilibrium");
}

// Sleeping top: stable for I3^2 w^2 > 4 (I1 + m l^2) m g l
void sleeping_top(const std::string &cases)
{
    Case c = load(cases, "sleeping_top", &sleeping_top_model);
    const double m = param(c, "m").to_double(), l = param(c, "l").to_double(), I1 = param(c, "I1").to_double(),
                 I3 = param(c, "I3").to_double(), g = param(c, "g").to_double();
    const double critical = std::sqrt(4 * (I1 + m * l * l) * m * g * l) / I3;
    for (double factor : {1.01, 0.99}) {
        const numeric w(critical * factor);
        set_state(c, "c_dot", w);
        SymbolicLinearization L = symbolic_linearization(c.d, c.pt);
        check(L.cyclic.size() == 1 && L.cyclic[0] == 2, "sleeping top: the spin angle c is cyclic");
        // the gyroscopic coupling of the two tilts is the axial angular momentum I3 w, skew; no damping
        Eigen::MatrixXd C = numeric_matrix(L, L.C);
        close(C(0, 1), I3 * w.to_double(), 1e-12, "sleeping top: C[a,b] = I3 w");
        check((C + C.transpose()).cwiseAbs().maxCoeff() == 0, "sleeping top: C is skew (gyroscopic, no damping)");
        // the reduced matrix: the states without c
        Eigen::VectorXd xdot;
        Eigen::MatrixXd A, B;
        linearize(c, xdot, A, B);
        check(A.col(2).cwiseAbs().maxCoeff() == 0, "sleeping top: A's column of c is zero");
        check(cyclic_at_point(L.cyclic, A) == std::vector<size_t>{2}, "sleeping top: c stays cyclic at the point");
        // a column of A that is not zero is never dropped, whatever the proof over the box said
        Eigen::MatrixXd Ac = A;
        Ac(3, 2) = 1e-9 * A.norm();
        check(cyclic_at_point(L.cyclic, Ac).empty(), "sleeping top: c with a column of 1e-9 ||A|| is kept in A");
        std::vector<long> keep{0, 1, 3, 4, 5};
        Eigen::MatrixXd Ar(5, 5);
        for (int i = 0; i < 5; ++i)
            for (int j = 0; j < 5; ++j) Ar(i, j) = A(keep[static_cast<size_t>(i)], keep[static_cast<size_t>(j)]);
        Spectrum s = analyse_spectrum(Ar);
        const Stability want = factor > 1 ? Stability::marginally_stable : Stability::unstable;
        check(s.verdict == want, std::string("sleeping top at ") + (factor > 1 ? "1.01" : "0.99") + " times the critical spin: " +
                                     stability_name(want) + ", not " + stability_name(s.verdict));
    }
    set_state(c, "a", numeric(1, 10)), set_state(c, "b", numeric(-1, 5)), set_state(c, "a_dot", numeric(3, 10));
    against_compiled(c, "sleeping top tilted");
    split_against_A(c, "sleeping top tilted");
}

void first_order(const std::string &models)
{
    Case c = load(models, "oscillator", &oscillator_model);
    const numeric w0 = numeric(3, 2);
    set_param(c, "w0", w0);
    SymbolicLinearization L = symbolic_linearization(c.d, c.pt);
    check(!L.second_order, "oscillator: descriptor form");
    check(coefficient(L, 2) == 1 && coefficient(L, 1) == 0 && coefficient(L, 0) == w0 * w0,
          "oscillator: det(sI - A) = s^2 + w0^2");
    Spectrum s = spectrum_of(c);
    close(s.eigenvalues[0].value.imag(), 1.5, 1e-14, "oscillator: eigenvalue i w0");
    against_compiled(c, "oscillator");
    // the tank: its equilibrium level solves w1 = C u sqrt(h)
    Case t = load(models, "tank", &tank_model);
    NumericJacobians jac(t.d);
    NewtonResult r = find_equilibrium(t.d, jac, t.pt);
    check(r.converged, "tank: Newton converges");
    const double h = std::pow(2.0 / (4.0 * 0.5), 2);
    close(t.pt.x[0].to_double(), h, 1e-12, "tank: equilibrium level (w1 / (C u))^2");
    against_compiled(t, "tank at its equilibrium");
    // Kane's equations with body-frame speeds: the descriptor form, A against the compiled rhs
    Case k = load(models, "top_kane", &top_kane_model);
    against_compiled(k, "top_kane");
    SymbolicLinearization K = symbolic_linearization(k.d, k.pt);
    check(!K.second_order, "top_kane: descriptor form");
    // det(s E - F) = det(M) det(sI - A): compare det(s E - F) / det(M) at s = 1 + i with det(sI - A)
    Eigen::VectorXd xdot;
    Eigen::MatrixXd A, B;
    linearize(k, xdot, A, B);
    const std::complex<double> z(1, 1);
    Eigen::MatrixXcd zA = z * Eigen::MatrixXcd::Identity(A.rows(), A.cols()) - A.cast<std::complex<double>>();
    const ex p = at_parameters(K, K.characteristic.subs(K.s == GiNaC::numeric(1, 1) + GiNaC::I)).evalf();
    const ex detM = at_parameters(K, K.E.determinant());
    const std::complex<double> got(GiNaC::ex_to<numeric>(GiNaC::real_part(p)).to_double(), GiNaC::ex_to<numeric>(GiNaC::imag_part(p)).to_double());
    const std::complex<double> want = zA.determinant() * GiNaC::ex_to<numeric>(detM).to_double();
    check(std::abs(got - want) <= 1e-9 * std::abs(want), "top_kane: det(s E - F) = det(M) det(sI - A) at s = 1 + i");
}

// Eigenvalues on the imaginary axis close to each other only in absolute terms beside a fast
// mode (the gyrocompass: slow pairs at 0.0016i and 0.0063i, nutations at 2400 rad/s, so that
// 100 tol = 5e-3): distinct and well-conditioned, they are semisimple (marginally stable); a
// Jordan block at 0 beside the same fast mode stays not semisimple (unstable).
// The verdict does not depend on the time unit: A and c A (the same model with time in units
// 1/c) have the eigenvalues c lambda and the same verdict. The reference: the closed-form
// eigenvalues of x'' + 2 z w x' + s w^2 x = 0, -z w +- w sqrt(z^2 - s), at every scale.
void spectrum_time_scale()
{
    struct Oscillator { double w, z, sign; Stability want; const char *name; };
    const Oscillator cases[] = {{3.13, 0.1, 1.0, Stability::asymptotically_stable, "damped pendulum"},
                                {3.13, 0.0, -1.0, Stability::unstable, "inverted pendulum"},
                                {3.13, 0.0, 1.0, Stability::marginally_stable, "undamped pendulum"},
                                {3.13, -1e-3, 1.0, Stability::unstable, "negatively damped pendulum"}};
    for (const Oscillator &o : cases)
        for (double c : {1.0, 1e-20, 1e20}) {
            Eigen::MatrixXd A(2, 2);
            A << 0.0, 1.0, -o.sign * o.w * o.w, -2 * o.z * o.w;
            const Spectrum s = analyse_spectrum(c * A);
            char scale[32];
            std::snprintf(scale, sizeof scale, "%g", c);
            const std::string what = std::string(o.name) + " with A scaled by " + scale;
            check(s.verdict == o.want, what + ": " + stability_name(o.want) + ", not " + stability_name(s.verdict) + " (" + s.reason + ")");
            const std::complex<double> root = o.w * std::sqrt(std::complex<double>(o.z * o.z - o.sign));
            std::vector<std::complex<double>> want = {c * (-o.z * o.w + root), c * (-o.z * o.w - root)};
            for (const auto &e : s.eigenvalues) {
                double best = INFINITY;
                for (const auto &l : want) best = std::min(best, std::abs(e.value - l));
                check(best <= 1e-12 * c * o.w, what + ": eigenvalue c (-z w +- w sqrt(z^2 - s))");
            }
        }
    // A == 0: tolerance 0, every eigenvalue exactly 0 and semisimple
    const Spectrum z = analyse_spectrum(Eigen::MatrixXd::Zero(3, 3));
    check(z.tolerance == 0 && z.verdict == Stability::marginally_stable, "A = 0: marginally stable with tolerance 0");
}

void spectrum_clusters()
{
    auto rotation = [](Eigen::MatrixXd &A, int k, double w) { A(k, k + 1) = w, A(k + 1, k) = -w; };
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6, 6);
    rotation(A, 0, 0.0016), rotation(A, 2, 0.0063), rotation(A, 4, 2400.0);
    Spectrum s = analyse_spectrum(A);
    check(s.verdict == Stability::marginally_stable,
          std::string("slow distinct pairs beside a fast one: marginally stable, not ") + stability_name(s.verdict) + " (" + s.reason + ")");
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(4, 4);
    J(0, 1) = 1.0;
    rotation(J, 2, 2400.0);
    s = analyse_spectrum(J);
    check(s.verdict == Stability::unstable, std::string("a Jordan block at 0 beside a fast pair: unstable, not ") + stability_name(s.verdict));
    // The same spectra in the coordinates of a mechanical model's state [q; qdot], where a slow
    // oscillator's +-iw have the condition number (1 + w^2)/(2w): 25 at w = 0.02. The fast mode
    // makes the tolerance 0.09, so its conjugates (0.04 apart) may not count as one eigenvalue.
    auto oscillator = [](Eigen::MatrixXd &A, int k, double w) { A(k, k + 1) = 1.0, A(k + 1, k) = -w * w; };
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(4, 4);
    oscillator(S, 0, 0.02), oscillator(S, 2, 2400.0);
    s = analyse_spectrum(S);
    check(s.verdict == Stability::marginally_stable,
          std::string("a slow oscillator in [q; qdot] beside a fast one: marginally stable, not ") + stability_name(s.verdict) + " (" + s.reason + ")");
    // two equal oscillators coupled one way (circulatory) at resonance: a Jordan block at +-2i,
    // which rounding splits; beside the fast oscillator and alone
    for (double fast : {2400.0, 1.0}) {
        Eigen::MatrixXd R = Eigen::MatrixXd::Zero(6, 6);
        oscillator(R, 0, 2.0), oscillator(R, 2, 2.0), oscillator(R, 4, fast);
        R(1, 2) = 1e-3 * 0.7;  // q1'' gets a pull by q2, q2 none by q1
        s = analyse_spectrum(R);
        check(s.verdict == Stability::unstable,
              std::string("a one-way coupled resonant pair (defective at +-2i): unstable, not ") + stability_name(s.verdict));
    }
}

// A matrix with an entry that is not a finite number has no spectrum: analyse_spectrum throws
// rather than return eigenvalues the solver never set.
// exact_verdict against roots known in closed form, A the companion matrix of p (one eigenvector
// per eigenvalue: semisimple only where p is squarefree) or a block-diagonal A.
matrix companion(const ex &p, const symbol &s)
{
    const int n = p.degree(s);
    matrix A(n, n);
    for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 1;
    for (int j = 0; j < n; ++j) A(n - 1, j) = -p.coeff(s, j) / p.coeff(s, n);
    return A;
}

void exact_verdicts()
{
    const symbol s("s");
    struct Want {
        ex p;
        Stability verdict;
        const char *what;
    };
    const std::vector<Want> cases = {
        {(s + 1) * (s * s + s + 1), Stability::asymptotically_stable, "roots -1, (-1 +- i sqrt 3)/2"},
        // a1 a2 - a0 a3 = 1 - 2 < 0: a real root near -1.35 and a pair with Re = (1.35 - 1)/2 > 0
        {pow(s, 3) + s * s + s + 2, Stability::unstable, "s^3 + s^2 + s + 2"},
        {(s * s - 2 * s + 5) * (s * s + 2 * s + 5), Stability::unstable, "roots +-1 +- 2i (b with complex roots)"},
        {(s * s - numeric(1, 10000) * numeric(1, 10000)) * (s + 1), Stability::unstable, "roots +-1e-4, -1 (b with a positive root)"},
        {(s * s + 1) * (s + 1), Stability::marginally_stable, "roots +-i, -1"},
        {s * (s * s + 4) * (s * s + 4 + numeric(1, 1000000) * numeric(1, 1000000)), Stability::marginally_stable, "roots 0, +-2i, +-i sqrt(4 + 1e-12)"},
        {pow(s * s + 1, 2), Stability::unstable, "companion of (s^2 + 1)^2: one eigenvector for each double +-i"},
        {pow(s, 2) * (s + 2), Stability::unstable, "companion of s^2 (s + 2): a Jordan block at 0"},
        {pow(s + 1, 2) * (s * s + 9), Stability::marginally_stable, "companion of (s + 1)^2 (s^2 + 9): the Jordan block off the axis"},
    };
    for (const Want &w : cases) {
        const ExactVerdict v = exact_verdict(w.p, s, companion(w.p.expand(), s));
        check(v.verdict == w.verdict, std::string("exact verdict, ") + w.what + ": " + stability_name(w.verdict) + ", not " +
                                          stability_name(v.verdict) + " (" + v.reason + ")");
    }
    // (s^2 + 1)^2 from two uncoupled oscillators: the double +-i semisimple
    matrix A(4, 4);
    A(0, 1) = 1, A(1, 0) = -1, A(2, 3) = 1, A(3, 2) = -1;
    check(exact_verdict(pow(s * s + 1, 2), s, A).verdict == Stability::marginally_stable,
          "exact verdict, two uncoupled oscillators of frequency 1: marginally stable");
}

void spectrum_refuses_non_finite()
{
    for (double bad : {std::nan(""), HUGE_VAL}) {
        Eigen::MatrixXd A = Eigen::MatrixXd::Identity(3, 3);
        A(1, 2) = bad;
        bool threw = false;
        try {
            analyse_spectrum(A);
        } catch (const std::runtime_error &) {
            threw = true;
        }
        check(threw, "analyse_spectrum of a matrix holding " + std::to_string(bad) + ": an error, not a spectrum");
    }
}

}  // namespace

// Polaris (numerically solved kinematic blocks): the numeric A and B, whose W = B^-1 the numeric
// Jacobians invert at the point, against central differences of the compiled rhs and its
// jac_x, jac_u; no symbolic matrices; at the initial state and in flight away from it.
void polaris(const std::string &models)
{
    Case c = load(models, "polaris", &polaris_model);
    against_compiled(c, "polaris at the initial state");
    set_state(c, "u1", numeric(3, 100));
    set_state(c, "u2", numeric(-2, 100));
    set_state(c, "u6", numeric(5));
    set_input(c, "delta1", numeric(1, 50));
    set_input(c, "delta3", numeric(-1, 50));
    against_compiled(c, "polaris in flight");
    Spectrum s = spectrum_of(c);
    check(s.eigenvalues.size() == c.d.sys().states.size(), "polaris: one eigenvalue per state");
}

// An input in the mass matrix, away from rest (its operating_point line): B against central
// differences of the compiled rhs, and B = [0; M^-1 Bu] needs Bu = df/du - dM/du a0.
void input_in_mass(const std::string &cases)
{
    Case c = load(cases, "double_pendulum_input_mass", &double_pendulum_input_mass_model);
    model_operating_point(c.d.sys(), c.pt);
    check(symbolic_linearization(c.d, c.pt).accelerations.size() == 2, "input in M: the point is not at rest (a0 != 0)");
    against_compiled(c, "input in M");
    split_against_A(c, "input in M");
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        std::fprintf(stderr, "usage: linearize_test MODELS.def CASES.def\n");
        return 2;
    }
    try {
        pendulum(argv[2]);
        double_pendulum(argv[1]);
        damped_pendulum(argv[1]);
        sleeping_top(argv[2]);
        input_in_mass(argv[2]);
        first_order(argv[1]);
        polaris(argv[1]);
        spectrum_clusters();
        spectrum_time_scale();
        spectrum_refuses_non_finite();
        exact_verdicts();
    } catch (const std::exception &e) {
        std::printf("FAIL exception: %s\n", e.what());
        return 1;
    }
    std::printf("%s (%d failures)\n", failures ? "FAILED" : "all linearization checks pass", failures);
    return failures ? 1 : 0;
}
