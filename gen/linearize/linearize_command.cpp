#include "linearize/linearize_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cfloat>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "check/expect_check.h"
#include "emit/emit.h"
#include "lang/diagnostics.h"
#include "lang/parser.h"
#include "linearize/exact_verdict.h"
#include "linearize/latex_report.h"
#include "linearize/linearization.h"
#include "linearize/spectrum.h"
#include "output/output_files.h"
#include "symbolic/scope.h"

namespace eomgen {

namespace {

using namespace GiNaC;

const char *const kUsage =
    "usage: eomgen linearize [--model NAME] [--at STATE=VALUE ...] [--u INPUT=VALUE ...]\n"
    "                        [--set PARAM=VALUE ...] [--equilibrium] [--format text|csv|latex] MODELS.def\n"
    "\n"
    "Linearizes a model about an operating point and prints A = df/dx and B = df/du (from the\n"
    "derivatives the emitted jac_x and jac_u are printed from), the symbolic matrices (for\n"
    "mechanical models whose speeds are the coordinate rates: M qdd + C qd + K q = Bu u, with C\n"
    "split into damping and gyroscopic parts and K into stiffness and circulatory parts), the\n"
    "characteristic polynomial with symbolic and exact coefficients, the eigenvalues of A with\n"
    "their condition numbers, and the stability verdict (docs/linearize.md).\n"
    "\n"
    "options:\n"
    "  --model NAME        the model (needed when the file has more than one)\n"
    "  --at STATE=VALUE    a state's value at the point (default: the initial state)\n"
    "  --u INPUT=VALUE     an input's value (default: its nominal value)\n"
    "  --set PARAM=VALUE   a parameter's value (default: its default)\n"
    "  --format text|csv|latex\n"
    "                      the report (default), one line per number (section,row,column,value),\n"
    "                      or a LaTeX document of the symbolic matrices and polynomial\n"
    "  --equilibrium       solve f(x) = 0 by Newton from that point, speeds zero (mechanical\n"
    "                      models: for the coordinates; explicit ODE models: for every state)\n"
    "  -h, --help          this text\n"
    "Without --at, a model's operating_point line gives the point.\n"
    "VALUE is a number literal with an optional sign, read exactly (0.1 is 1/10), within the\n"
    "range of a normal double (as eomsim reads numbers).\n"
    "\n"
    "Exit status: 0; 1 on an error in the model file, when Newton does not converge or when the\n"
    "model's equations are not real and finite at the point (file:line:col: message); 2 on bad\n"
    "usage or an I/O error; 3 when the verdict is undecided (the report is printed).\n";

[[noreturn]] void usage_error(const std::string &msg)
{
    std::cerr << "eomgen linearize: " << msg << "\n(see eomgen linearize --help)\n";
    std::exit(2);
}

struct NamedValue {
    std::string name, value;
};

struct Options {
    std::string input, model;
    std::vector<NamedValue> at, inputs, params;
    bool equilibrium = false;
    bool csv = false;    // --format csv
    bool latex = false;  // --format latex
};

// [+|-] digits[.digits][(e|E)[+|-]digits] or .digits[...], as the language writes a literal
bool is_number(const std::string &s)
{
    size_t i = (s.size() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
    size_t digits = 0;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
    if (i < s.size() && s[i] == '.') {
        ++i;
        while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
    }
    if (digits == 0) return false;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
        size_t e = 0;
        while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++e;
        if (e == 0 || e > 4) return false;
    }
    return i == s.size();
}

numeric number_of(const std::string &s)
{
    if (s[0] == '-') return -parse_number(s.substr(1));
    if (s[0] == '+') return parse_number(s.substr(1));
    return parse_number(s);
}

NamedValue split(const std::string &flag, const std::string &arg)
{
    const size_t eq = arg.find('=');
    if (eq == std::string::npos || eq == 0) usage_error(flag + " takes NAME=VALUE, not '" + arg + "'");
    NamedValue a{arg.substr(0, eq), arg.substr(eq + 1)};
    if (!is_number(a.value)) usage_error(flag + " " + a.name + ": '" + a.value + "' is not a number");
    // the range eomsim reads (eom_sim_parse_number): a normal double, or zero
    const double v = std::fabs(number_of(a.value).to_double());
    if (!(v <= DBL_MAX) || (v < DBL_MIN && !number_of(a.value).is_zero()))
        usage_error(flag + " " + a.name + ": '" + a.value + "' is outside the range of a double");
    return a;
}

Options parse_args(int argc, char **argv)
{
    Options o;
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) usage_error("option " + a + " needs a value");
            return argv[++i];
        };
        if (a == "-h" || a == "--help") {
            std::cout << kUsage;
            std::exit(0);
        } else if (a == "--model") {
            o.model = value();
        } else if (a == "--at") {
            o.at.push_back(split(a, value()));
        } else if (a == "--u") {
            o.inputs.push_back(split(a, value()));
        } else if (a == "--set") {
            o.params.push_back(split(a, value()));
        } else if (a == "--equilibrium") {
            o.equilibrium = true;
        } else if (a == "--format") {
            const std::string f = value();
            if (f != "text" && f != "csv" && f != "latex") usage_error("--format takes text, csv or latex, not '" + f + "'");
            o.csv = f == "csv";
            o.latex = f == "latex";
        } else if (!a.empty() && a[0] == '-') {
            usage_error("unknown option '" + a + "'");
        } else {
            files.push_back(a);
        }
    }
    if (files.size() != 1) usage_error(files.empty() ? "no model file given" : "more than one model file given");
    o.input = files[0];
    return o;
}

std::string names_of(const std::vector<Variable> &v)
{
    std::string s;
    for (const auto &x : v) s += (s.empty() ? "" : ", ") + x.name;
    return s.empty() ? "none" : s;
}

void assign(const std::vector<NamedValue> &given, const std::vector<Variable> &vars, const char *kind,
            const std::string &model, std::vector<numeric> &values)
{
    for (const auto &g : given) {
        size_t k = 0;
        while (k < vars.size() && vars[k].name != g.name) ++k;
        if (k == vars.size())
            usage_error("model " + model + " has no " + kind + " '" + g.name + "' (its " + kind + "s: " + names_of(vars) + ")");
        values[k] = number_of(g.value);
    }
}

std::string fmt(double v)
{
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", v == 0 ? 0.0 : v);  // no "-0"
    return buf;
}

std::string symbolic_text(const ex &e)
{
    std::string out;
    print_expression_sorted(e, 2000, &out);
    return out;
}

// "expr = exact (decimal)" with the parameters at their values
std::string entry_text(const SymbolicLinearization &L, const ex &e)
{
    const ex v = at_parameters(L, e);
    std::string s = symbolic_text(e);
    if (!is_a<numeric>(v)) return s + " = " + symbolic_text(v);
    const numeric n = ex_to<numeric>(v);
    if (is_a<numeric>(e) && !n.is_rational()) return fmt(n.to_double());  // a float: once
    if (n.is_rational() && !n.is_integer())
        return s + " = " + symbolic_text(v) + " (" + fmt(n.to_double()) + ")";
    if (n.is_integer()) return s == symbolic_text(v) ? s : s + " = " + symbolic_text(v);
    return s + " = " + fmt(n.to_double());
}

void print_table(const std::string &title, const Eigen::MatrixXd &a, const std::vector<std::string> &rows,
                 const std::vector<std::string> &cols)
{
    std::cout << title << "\n";
    if (a.cols() == 0) {
        std::cout << "  (no columns)\n";
        return;
    }
    size_t w = 12;
    for (const auto &c : cols) w = std::max(w, c.size() + 1);
    size_t rw = 0;
    for (const auto &r : rows) rw = std::max(rw, r.size());
    std::printf("  %-*s", static_cast<int>(rw), "");
    for (const auto &c : cols) std::printf(" %*s", static_cast<int>(w + 4), c.c_str());
    std::printf("\n");
    for (long i = 0; i < a.rows(); ++i) {
        std::printf("  %-*s", static_cast<int>(rw), rows[static_cast<size_t>(i)].c_str());
        for (long j = 0; j < a.cols(); ++j) std::printf(" %*s", static_cast<int>(w + 4), fmt(a(i, j)).c_str());
        std::printf("\n");
    }
}

void print_entries(const std::string &name, const matrix &a, const std::vector<std::string> &rows,
                   const std::vector<std::string> &cols, const SymbolicLinearization &L)
{
    bool any = false;
    for (unsigned i = 0; i < a.rows(); ++i)
        for (unsigned j = 0; j < a.cols(); ++j) {
            if (a(i, j).is_zero()) continue;
            any = true;
            std::cout << "  " << name << "[" << rows[i] << "," << cols[j] << "] = " << entry_text(L, a(i, j)) << "\n";
        }
    if (!any) std::cout << "  " << name << " = 0\n";
}

std::string eigen_text(std::complex<double> z)
{
    char buf[80];
    std::snprintf(buf, sizeof buf, "%.10g %c %.10gi", z.real(), z.imag() < 0 ? '-' : '+', std::fabs(z.imag()));
    return buf;
}

struct Report {
    const DerivedModel &d;
    const OperatingPoint &pt;
    std::string how;  // which point
    const Eigen::VectorXd &xdot;
    const Eigen::MatrixXd &A, &B;
    const SymbolicLinearization &L;
    const Spectrum &sp;  // of A without the cyclic coordinates
};

// A without the rows and columns of the cyclic coordinates
Eigen::MatrixXd without_cyclic(const Eigen::MatrixXd &A, const std::vector<size_t> &cyclic)
{
    std::vector<long> kept;
    for (long i = 0; i < A.rows(); ++i)
        if (std::find(cyclic.begin(), cyclic.end(), static_cast<size_t>(i)) == cyclic.end()) kept.push_back(i);
    Eigen::MatrixXd out(kept.size(), kept.size());
    for (size_t i = 0; i < kept.size(); ++i)
        for (size_t j = 0; j < kept.size(); ++j) out(static_cast<long>(i), static_cast<long>(j)) = A(kept[i], kept[j]);
    return out;
}

// e with the parameters at their values, into v: false unless that is a rational number
bool rational_at_point(const SymbolicLinearization &L, const ex &e, ex &v)
{
    v = at_parameters(L, e);
    return is_a<numeric>(v) && ex_to<numeric>(v).is_rational();
}

// The characteristic polynomial and the state matrix A in exact rationals, where the symbolic
// linearization has them (no cyclic coordinates left out, every coefficient and entry rational at
// the point): A = [0, I; -M^-1 K, -M^-1 C] in the second-order form, E^-1 F in the descriptor form.
bool exact_system(const SymbolicLinearization &L, ex &p, matrix &A)
{
    if (!L.unavailable.empty() || !L.cyclic.empty() || L.characteristic.is_zero()) return false;
    const ex poly = L.characteristic.expand();
    p = 0;
    for (int k = poly.degree(L.s); k >= 0; --k) {
        ex c;
        if (!rational_at_point(L, poly.coeff(L.s, k), c)) return false;
        p += c * pow(L.s, k);
    }
    auto exact = [&](const matrix &m, matrix &out) {
        out = matrix(m.rows(), m.cols());
        for (unsigned i = 0; i < m.rows(); ++i)
            for (unsigned j = 0; j < m.cols(); ++j)
                if (!rational_at_point(L, m(i, j), out(i, j))) return false;
        return true;
    };
    if (L.second_order) {
        matrix M, C, K;
        if (!exact(L.M, M) || !exact(L.C, C) || !exact(L.K, K)) return false;
        const unsigned n = M.rows();
        const matrix Mi = M.inverse(), MK = Mi.mul(K), MC = Mi.mul(C);
        A = matrix(2 * n, 2 * n);
        for (unsigned i = 0; i < n; ++i) {
            A(i, n + i) = 1;
            for (unsigned j = 0; j < n; ++j) A(n + i, j) = -MK(i, j), A(n + i, n + j) = -MC(i, j);
        }
        return true;
    }
    matrix E, F;
    if (!exact(L.E, E) || !exact(L.F, F)) return false;
    A = E.inverse().mul(F);
    return true;
}

// The verdict: exact where exact_system has the numbers; otherwise the numeric one, except that a
// numeric cluster on the axis with too few eigenvectors is undecided (a Jordan block and distinct
// eigenvalues closer than rounding resolves give the same doubles).
void decide(const SymbolicLinearization &L, Spectrum &sp)
{
    ex p;
    matrix A;
    if (exact_system(L, p, A)) {
        const ExactVerdict v = exact_verdict(p, L.s, A);
        sp.verdict = v.verdict, sp.reason = v.reason, sp.exact = true;
        return;
    }
    if (sp.defective_cluster) {
        sp.verdict = Stability::undecided;
        sp.reason += "; or distinct eigenvalues closer than double precision resolves: no exact characteristic polynomial decides";
    }
}

// A numeric verdict at an equilibrium found by Newton: the equilibrium is off the true one by
// about the last step (after linear convergence with ratio rho, by rho/(1 - rho) of it), and A
// there by about `band`, the change of A over that step scaled alike, and doubled since both
// estimates are first order (at a double root, rho = 1/2, the error is exactly the last step). An eigenvalue moves by at
// most its condition number times that. Where that could carry an eigenvalue across the
// tolerance band of the axis, the doubles cannot tell its side: undecided, unless another
// eigenvalue lies beyond the axis by more than its own move (unstable whatever the error).
void equilibrium_uncertainty(double band, Spectrum &sp)
{
    if (sp.exact || band <= 0) return;
    bool crosses = false;
    for (const Eigenvalue &e : sp.eigenvalues) {
        const double move = e.condition * band;
        if (e.value.real() > sp.tolerance + move) return;
        crosses = crosses || (move > sp.tolerance && std::fabs(e.value.real()) <= sp.tolerance + move);
    }
    if (!crosses) return;
    sp.verdict = Stability::undecided;
    sp.reason += "; but the equilibrium is known only to the last Newton step, and A's change over it (" + fmt(band) +
                 ", times each eigenvalue's condition number) could move an eigenvalue across the tolerance of the axis";
}

double equilibrium_band(const NumericJacobians &jac, const OperatingPoint &pt, const NewtonResult &r,
                        const std::vector<size_t> &cyclic, const Eigen::MatrixXd &A)
{
    if (r.previous.empty()) return 0;
    Eigen::VectorXd xdot;
    Eigen::MatrixXd A_previous, B;
    jac.evaluate(r.previous, doubles(pt.u), doubles(pt.p), xdot, A_previous, B);
    const double rho = std::min(r.contraction, 0.99);
    return 2 * (without_cyclic(A_previous, cyclic) - without_cyclic(A, cyclic)).norm() * std::max(1.0, rho / (1 - rho));
}

void print_symbolic(const DerivedModel &d, const SymbolicLinearization &L, const std::vector<std::string> &xs,
                    const std::vector<std::string> &us, const std::vector<std::string> &dxs);
void print_spectrum(const SymbolicLinearization &L, const Spectrum &sp, const std::vector<std::string> &xs);

void print_text(const Report &r)
{
    const DerivedModel &d = r.d;
    const SystemInterface &m = d.sys();
    const OperatingPoint &pt = r.pt;
    const SymbolicLinearization &L = r.L;
    const Spectrum &sp = r.sp;
    const Eigen::MatrixXd &A = r.A, &B = r.B;
    const std::string &how = r.how;
    const Eigen::VectorXd &xdot = r.xdot;
    std::vector<std::string> xs, us, dxs;
    for (const auto &v : m.states) xs.push_back(v.name), dxs.push_back("d" + v.name);
    for (const auto &v : m.inputs) us.push_back(v.name);

    std::cout << "model " << m.name << ": linearized about " << how << ", t = 0\n";
    std::cout << "point:\n";
    for (size_t i = 0; i < xs.size(); ++i)
        std::cout << "  " << xs[i] << " = " << fmt(pt.x[i].to_double()) << "   (xdot = " << fmt(xdot(static_cast<long>(i))) << ")\n";
    for (size_t i = 0; i < us.size(); ++i) std::cout << "  input " << us[i] << " = " << fmt(pt.u[i].to_double()) << "\n";
    for (size_t i = 0; i < m.params.size(); ++i)
        std::cout << "  parameter " << m.params[i].name << " = " << fmt(pt.p[i].to_double()) << "\n";
    print_table("A = df/dx (rows: the rates of the states, columns: the states):", A, dxs, xs);
    print_table("B = df/du (columns: the inputs):", B, dxs, us);

    if (!L.unavailable.empty()) {
        std::cout << "symbolic matrices and characteristic polynomial: not available (" << L.unavailable << ")\n";
    } else {
        print_symbolic(d, L, xs, us, dxs);
    }
    print_spectrum(L, sp, xs);
}

// The symbolic form and the characteristic polynomial.
void print_symbolic(const DerivedModel &d, const SymbolicLinearization &L, const std::vector<std::string> &xs,
                    const std::vector<std::string> &us, const std::vector<std::string> &dxs)
{
    if (!L.accelerations.empty()) {
        std::cout << "accelerations at the point (symbols in the entries below):\n";
        for (const auto &a : L.accelerations) std::cout << "  " << a.first.get_name() << " = " << entry_text(L, a.second) << "\n";
    }
    if (L.second_order) {
        std::vector<std::string> q(xs.begin(), xs.begin() + static_cast<long>(d.mech->coords.size()));
        std::cout << "second-order form M dqdd + C dqd + K dq = Bu du (the parameters as symbols = at their values;"
                     " entries not listed are zero):\n";
        std::cout << "M (mass):\n";
        print_entries("M", L.M, q, q, L);
        std::cout << "C = D + G, D = (C + C^T)/2 (damping), G = (C - C^T)/2 (gyroscopic):\n";
        print_entries("D", symmetric_part(L.C, 1), q, q, L);
        print_entries("G", symmetric_part(L.C, -1), q, q, L);
        std::cout << "K = S + N, S = (K + K^T)/2 (stiffness), N = (K - K^T)/2 (circulatory):\n";
        print_entries("S", symmetric_part(L.K, 1), q, q, L);
        print_entries("N", symmetric_part(L.K, -1), q, q, L);
        std::cout << "Bu (input):\n";
        print_entries("Bu", L.Bu, q, us, L);
        std::cout << "characteristic polynomial det(M s^2 + C s + K):\n";
    } else {
        std::cout << "descriptor form E dx' = F dx + G du (the parameters as symbols = at their values;"
                     " entries not listed are zero):\n";
        print_entries("E", L.E, dxs, xs, L);
        print_entries("F", L.F, dxs, xs, L);
        print_entries("G", L.G, dxs, us, L);
        std::cout << "characteristic polynomial det(s E - F)" << (d.mech ? " (= det(M) det(sI - A))" : " (= det(sI - A))") << ":\n";
    }
    const ex poly = L.characteristic.expand();
    if (!L.characteristic_is_symbolic)
        std::cout << "  (symbolic coefficients skipped: up to " << fmt(L.characteristic_terms_bound)
                  << " terms, beyond the budget of " << fmt(kMaxDeterminantTerms) << ")\n";
    if (poly.is_zero()) std::cout << "  (not computed: more than " << kMaxNumericDeterminant << " rows)\n";
    for (int k = poly.is_zero() ? -1 : poly.degree(L.s); k >= 0; --k) {
        ex c = poly.coeff(L.s, k).normal();
        std::cout << "  s^" << k << ": " << entry_text(L, c) << "\n";
    }
}

void print_spectrum(const SymbolicLinearization &L, const Spectrum &sp, const std::vector<std::string> &xs)
{
    if (!L.cyclic.empty()) {
        std::cout << "cyclic coordinates (no equation depends on them; each adds an eigenvalue 0 of A, left out below):";
        for (size_t c : L.cyclic) std::cout << " " << xs[c];
        std::cout << "\n";
    }
    std::cout << "eigenvalues of A" << (L.cyclic.empty() ? "" : " without the cyclic coordinates")
              << " (condition number ||y|| ||x|| / |y^H x| of left and right eigenvectors):\n";
    for (const auto &e : sp.eigenvalues) std::cout << "  " << eigen_text(e.value) << "   condition " << fmt(e.condition) << "\n";
    if (sp.exact)
        std::cout << "stability: " << stability_name(sp.verdict) << " (decided in exact rational arithmetic): " << sp.reason << "\n";
    else
        std::cout << "stability: " << stability_name(sp.verdict) << " (|Re| <= " << fmt(sp.tolerance)
                  << " counts as zero: 1.49e-08 * ||A||_F): " << sp.reason << "\n";
}

// One line per number, "section,row,column,value", values with 17 significant digits.
void print_csv(const Report &r)
{
    const SystemInterface &m = r.d.sys();
    auto line = [](const std::string &a, const std::string &b, const std::string &c, double v) {
        std::printf("%s,%s,%s,%.17g\n", a.c_str(), b.c_str(), c.c_str(), v == 0 ? 0.0 : v);
    };
    std::printf("section,row,column,value\n");
    for (size_t i = 0; i < m.states.size(); ++i) line("state", m.states[i].name, "", r.pt.x[i].to_double());
    for (size_t i = 0; i < m.inputs.size(); ++i) line("input", m.inputs[i].name, "", r.pt.u[i].to_double());
    for (size_t i = 0; i < m.params.size(); ++i) line("parameter", m.params[i].name, "", r.pt.p[i].to_double());
    for (long i = 0; i < r.A.rows(); ++i)
        for (long j = 0; j < r.A.cols(); ++j) line("A", m.states[static_cast<size_t>(i)].name, m.states[static_cast<size_t>(j)].name, r.A(i, j));
    for (long i = 0; i < r.B.rows(); ++i)
        for (long j = 0; j < r.B.cols(); ++j) line("B", m.states[static_cast<size_t>(i)].name, m.inputs[static_cast<size_t>(j)].name, r.B(i, j));
    const ex poly = r.L.characteristic.expand();
    for (int k = poly.is_zero() ? -1 : poly.degree(r.L.s); k >= 0; --k)
        line("characteristic", std::to_string(k), "", ex_to<numeric>(at_parameters(r.L, poly.coeff(r.L.s, k))).to_double());
    for (size_t c : r.L.cyclic) line("cyclic", m.states[c].name, "", 1);
    for (size_t i = 0; i < r.sp.eigenvalues.size(); ++i) {
        const Eigenvalue &e = r.sp.eigenvalues[i];
        line("eigenvalue", std::to_string(i + 1), "re", e.value.real());
        line("eigenvalue", std::to_string(i + 1), "im", e.value.imag());
        line("eigenvalue", std::to_string(i + 1), "condition", e.condition);
    }
    line("stability", "tolerance", "", r.sp.tolerance);
    std::printf("stability,verdict,,%s\n", stability_name(r.sp.verdict));
}

// The line state i's rate comes from: its der() line in an explicit ODE model, else the state's
// own line (a mechanical model's coordinate or speed, whose equation gives that rate).
SourcePos rate_position(const ModelAst &ast, const SystemInterface &m, size_t i)
{
    for (const Decl &d : ast.decls)
        if (d.keyword == "der" && d.name == m.states[i].name) return d.pos;
    return m.states[i].pos;
}

std::string point_text(const SystemInterface &m, const OperatingPoint &pt)
{
    std::string s;
    for (size_t i = 0; i < m.states.size(); ++i) s += (i ? ", " : "") + m.states[i].name + " = " + fmt(pt.x[i].to_double());
    return s;
}

// Refuses a point where a rate or a derivative of the model is not a finite number (a square root
// or logarithm of a negative number, a division by zero in double), at the first such row's line.
void require_finite(const ModelAst &ast, const SystemInterface &m, const OperatingPoint &pt, const std::string &how,
                    const Eigen::VectorXd &xdot, const Eigen::MatrixXd &A, const Eigen::MatrixXd &B)
{
    for (long i = 0; i < xdot.size(); ++i) {
        const std::string &x = m.states[static_cast<size_t>(i)].name;
        std::string bad;
        if (!std::isfinite(xdot(i))) bad = "its rate d" + x + " = " + fmt(xdot(i));
        for (long j = 0; bad.empty() && j < A.cols(); ++j)
            if (!std::isfinite(A(i, j))) bad = "A[d" + x + "," + m.states[static_cast<size_t>(j)].name + "] = " + fmt(A(i, j));
        for (long j = 0; bad.empty() && j < B.cols(); ++j)
            if (!std::isfinite(B(i, j))) bad = "B[d" + x + "," + m.inputs[static_cast<size_t>(j)].name + "] = " + fmt(B(i, j));
        if (!bad.empty())
            throw SourceError(rate_position(ast, m, static_cast<size_t>(i)),
                              "cannot linearize model " + m.name + " at " + how + " (" + point_text(m, pt) + "): the equation of " + x +
                                  " is not real and finite there (" + bad + ")");
    }
}

// Refuses symbolic matrices or coefficients whose exact value at the parameters is not real.
void require_real(const SystemInterface &m, const OperatingPoint &pt, const std::string &how, SourcePos pos,
                  const SymbolicLinearization &L)
{
    auto check = [&](const ex &e, const std::string &what) {
        const ex v = at_parameters(L, e);
        if (is_a<numeric>(v) && !ex_to<numeric>(v).is_real())
            throw SourceError(pos, "cannot linearize model " + m.name + " at " + how + " (" + point_text(m, pt) + "): " + what +
                                       " is not real there (" + symbolic_text(v) + ")");
    };
    for (const auto *a : {&L.M, &L.C, &L.K, &L.Bu, &L.E, &L.F, &L.G})
        for (unsigned i = 0; i < a->rows(); ++i)
            for (unsigned j = 0; j < a->cols(); ++j) check((*a)(i, j), "an entry of its symbolic matrices");
    const ex poly = L.characteristic.expand();
    for (int k = poly.is_zero() ? -1 : poly.degree(L.s); k >= 0; --k)
        check(poly.coeff(L.s, k), "the coefficient of s^" + std::to_string(k) + " of its characteristic polynomial");
}

// The most speeds in one set of states linked by nonzero entries of A (either direction; the
// speeds are the states from first_speed on): the symbolic matrices of a mechanical model are
// derived only up to kMaxCoupledSpeeds, as their normal() forms in the parameters grow about
// fivefold per link of a chain (a planar 7-link pendulum takes half a minute, 20 links exhaust
// memory), while decoupled parts (a slider on its own spring) add only a factor to the polynomial.
constexpr long kMaxCoupledSpeeds = 7;

long largest_coupled_speeds(const Eigen::MatrixXd &A, long first_speed)
{
    const long n = A.rows();
    std::vector<char> seen(static_cast<size_t>(n), 0);
    long largest = 0;
    for (long start = 0; start < n; ++start) {
        if (seen[static_cast<size_t>(start)]) continue;
        std::vector<long> part{start};
        seen[static_cast<size_t>(start)] = 1;
        long speeds = 0;
        for (size_t k = 0; k < part.size(); ++k) {
            speeds += part[k] >= first_speed;
            for (long j = 0; j < n; ++j)
                if (!seen[static_cast<size_t>(j)] && (A(part[k], j) != 0 || A(j, part[k]) != 0)) seen[static_cast<size_t>(j)] = 1, part.push_back(j);
        }
        largest = std::max(largest, speeds);
    }
    return largest;
}

int run(const Options &opt)
{
    std::string source;
    if (!read_whole_file(opt.input, &source)) {
        std::cerr << opt.input << ": cannot read the model file\n";
        return 2;
    }
    return run_reporting_errors("linearize", opt.input, [&] {
        FileAst file = parse_models(opt.input, source);
        const ModelAst *ast = nullptr;
        for (const auto &m : file.models)
            if (m.name == opt.model || (opt.model.empty() && file.models.size() == 1)) ast = &m;
        if (!ast && opt.model.empty()) usage_error(opt.input + " holds " + std::to_string(file.models.size()) + " models: choose one with --model");
        if (!ast) usage_error("no model named '" + opt.model + "' in " + opt.input);
        DerivedModel d = derive_for_analysis(*ast);
        const SystemInterface &m = d.sys();
        // A numerically solved kinematic block's W = B^-1 is a number at each point (the numeric
        // Jacobians invert B there); the symbolic matrices would hold W as opaque symbols.
        const bool numeric_blocks = d.mech && !emitted_inverse_blocks(*d.mech, d.eom).empty();
        const std::string no_symbolic = "model " + m.name + " has numerically solved kinematic blocks (kinematic_solve = numeric, or a "
                                        "speed block larger than 3x3), whose inverse is only known as numbers at the point";
        if (numeric_blocks && opt.latex) throw SourceError(m.pos, "no symbolic linearization to print: " + no_symbolic);
        OperatingPoint pt = initial_point(m);
        assign(opt.params, m.params, "parameter", m.name, pt.p);
        std::string how = opt.at.empty() ? "the initial state" : "the given state";
        const bool from_point = opt.at.empty() && m.operating_point;
        if (from_point) {
            model_operating_point(m, pt);
            how = "the operating point (line " + std::to_string(m.operating_point->pos.line) + ")";
        }
        assign(opt.inputs, m.inputs, "input", m.name, pt.u);
        if (!pt.exact_u.empty())  // --u overrides the operating point's inputs
            for (const auto &g : opt.inputs)
                for (size_t k = 0; k < m.inputs.size(); ++k)
                    if (m.inputs[k].name == g.name) pt.exact_u[k] = pt.u[k];
        assign(opt.at, m.states, "state", m.name, pt.x);
        NumericJacobians jac(d);
        NewtonResult newton;
        if (opt.equilibrium) {
            pt.exact_x.clear(), pt.exact_u.clear();
            newton = find_equilibrium(d, jac, pt);
            const NewtonResult &r = newton;
            if (!r.converged)
                throw SourceError(m.pos, "no equilibrium of model " + m.name + " found by Newton from " + how + ": " + r.failure +
                                             " (last max |f| = " + fmt(r.residual) + ")");
            how = "an equilibrium (Newton from " + how + ": " + std::to_string(r.iterations) + " iterations, max |f| = " +
                  fmt(r.residual) + ")";
        }
        Eigen::VectorXd xdot;
        Eigen::MatrixXd A, B;
        try {
            jac.evaluate(doubles(pt.x), doubles(pt.u), doubles(pt.p), xdot, A, B);
        } catch (const std::runtime_error &e) {
            throw SourceError(m.pos, std::string("cannot linearize model ") + m.name + ": " + e.what());
        }
        const SourcePos point_pos = from_point ? m.operating_point->pos : m.pos;
        SymbolicLinearization L;
        const long coupled = d.mech ? largest_coupled_speeds(A, static_cast<long>(d.mech->coords.size())) : 0;
        const std::string too_coupled = "model " + m.name + " couples " + std::to_string(coupled) +
                                        " speeds in A (linked by nonzero entries), more than the " + std::to_string(kMaxCoupledSpeeds) +
                                        " its symbolic matrices are derived for";
        if (coupled > kMaxCoupledSpeeds && opt.latex) throw SourceError(m.pos, "no symbolic linearization to print: " + too_coupled);
        if (numeric_blocks)
            L.unavailable = no_symbolic;
        else if (coupled > kMaxCoupledSpeeds)
            L.unavailable = too_coupled;
        else
            try {
                L = symbolic_linearization(d, pt);
            } catch (const GiNaC::pole_error &e) {  // a function at its pole there: "log_eval(): log(0)"
                throw SourceError(point_pos, "cannot linearize model " + m.name + " at " + how +
                                                 ": a function of its equations has a pole there (" + e.what() + ")");
            }
        require_finite(*ast, m, pt, how, xdot, A, B);
        require_real(m, pt, how, point_pos, L);
        L.cyclic = cyclic_at_point(L.cyclic, A);
        Spectrum sp;
        try {
            sp = analyse_spectrum(without_cyclic(A, L.cyclic));
        } catch (const std::runtime_error &e) {
            throw SourceError(point_pos, "cannot linearize model " + m.name + " at " + how + ": " + e.what());
        }
        decide(L, sp);
        if (opt.equilibrium) equilibrium_uncertainty(equilibrium_band(jac, pt, newton, L.cyclic, A), sp);
        const Report r{d, pt, how, xdot, A, B, L, sp};
        if (opt.latex)
            print_latex_report(std::cout, d, pt, how, L);
        else if (opt.csv)
            print_csv(r);
        else
            print_text(r);
        return sp.verdict == Stability::undecided ? 3 : 0;
    });
}

}  // namespace

int eomgen_linearize_command(int argc, char **argv) { return run(parse_args(argc, argv)); }

}  // namespace eomgen
