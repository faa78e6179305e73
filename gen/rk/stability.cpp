// stability.cpp - see stability.h.
#include "rk/stability.h"
#include "rk/stability_plot.h"
#include "rk/tableau_file.h"

#include <ginac/ginac.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using GiNaC::ex;
using GiNaC::numeric;

// Polynomial with exact rational coefficients, ascending powers.
using Poly = std::vector<numeric>;

Poly to_poly(const ex &e, const GiNaC::symbol &z)
{
    ex p = GiNaC::expand(e);
    int deg = p.degree(z);
    Poly out;
    for (int k = 0; k <= deg; ++k) {
        ex c = GiNaC::expand(p.coeff(z, k));
        if (!GiNaC::is_a<numeric>(c))
            throw std::runtime_error("coefficient is not a rational number");
        out.push_back(GiNaC::ex_to<numeric>(c));
    }
    while (out.size() > 1 && out.back().is_zero())
        out.pop_back();
    return out;
}

// Coefficients are printed exactly when short. The long ones come from tableaus given as
// decimals (DOP853, Verner's pairs) and run to thousands of digits; they are printed as
// decimals of kDecimalDigits significant digits, correctly rounded, unless --exact.
const size_t kShortRational = 20;
const int kDecimalDigits = 20;
bool g_exact = false;

numeric power10(long k)
{
    return numeric(10).power(numeric(k));
}

// a > 0 as d.ddd...e+N with `digits` significant digits, rounded to nearest (ties up).
std::string decimal_str(const numeric &a, int digits)
{
    std::ostringstream n, d;
    n << a.numer();
    d << a.denom();
    long e = (long)n.str().size() - (long)d.str().size(); // a in [10^(e-1), 10^(e+1))
    while (a >= power10(e))
        ++e;
    while (a < power10(e - 1))
        --e;
    long exp10 = e - 1; // a in [10^exp10, 10^(exp10 + 1))
    numeric x = a * power10(digits - 1 - exp10);
    numeric m = GiNaC::iquo(2 * x.numer() + x.denom(), 2 * x.denom());
    if (m >= power10(digits)) {
        m = GiNaC::iquo(m, numeric(10));
        ++exp10;
    }
    std::ostringstream ms;
    ms << m;
    std::string mant = ms.str();
    while (mant.size() > 1 && mant.back() == '0')
        mant.pop_back();
    std::string out = mant.substr(0, 1);
    if (mant.size() > 1)
        out += "." + mant.substr(1);
    return out + "e" + (exp10 < 0 ? "-" : "+") + std::to_string(exp10 < 0 ? -exp10 : exp10);
}

// a >= 0 exactly, or as a decimal when its rational form is long (and not --exact).
std::string coeff_str(const numeric &a)
{
    std::ostringstream os;
    os << a;
    if (g_exact || os.str().size() <= kShortRational)
        return os.str();
    return decimal_str(a, kDecimalDigits);
}

std::string poly_str(const Poly &p, const char *var)
{
    std::ostringstream os;
    bool first = true;
    for (size_t k = 0; k < p.size(); ++k) {
        numeric c = p[k];
        if (c.is_zero())
            continue;
        bool neg = c < 0;
        numeric a = neg ? -c : c;
        os << (first ? (neg ? "-" : "") : (neg ? " - " : " + "));
        if (k == 0 || a != 1) {
            os << coeff_str(a);
            if (k > 0)
                os << "*";
        }
        if (k == 1)
            os << var;
        else if (k > 1)
            os << var << "^" << k;
        first = false;
    }
    if (first)
        os << "0";
    return os.str();
}

numeric peval(const Poly &p, const numeric &x)
{
    numeric acc = 0;
    for (size_t k = p.size(); k-- > 0;)
        acc = acc * x + p[k];
    return acc;
}

Poly prem(Poly a, const Poly &b) // remainder of a / b
{
    while (a.size() >= b.size() && !(a.size() == 1 && a[0].is_zero())) {
        numeric f = a.back() / b.back();
        size_t sh = a.size() - b.size();
        for (size_t k = 0; k < b.size(); ++k)
            a[k + sh] -= f * b[k];
        a.pop_back();
        while (a.size() > 1 && a.back().is_zero())
            a.pop_back();
        if (a.size() < b.size())
            break;
    }
    return a;
}

bool is_zero_poly(const Poly &p) { return p.size() == 1 && p[0].is_zero(); }

Poly deriv(const Poly &p)
{
    Poly d;
    for (size_t k = 1; k < p.size(); ++k)
        d.push_back(p[k] * numeric((int)k));
    if (d.empty())
        d.push_back(0);
    return d;
}

// p times the positive rational that makes its coefficients coprime integers. Sign counts are
// unchanged, and the remainder sequence below stays small: without it, the coefficients of a
// tableau published as long decimals (Verner's 9(8) pair) grow to thousands of digits.
Poly primitive(Poly p)
{
    numeric den = 1, num = 0;
    for (const auto &c : p)
        den = GiNaC::lcm(den, c.denom());
    for (auto &c : p) {
        c = c * den;
        num = GiNaC::gcd(num, c.numer());
    }
    if (!num.is_zero())
        for (auto &c : p)
            c = c / abs(num);
    return p;
}

std::vector<Poly> sturm(const Poly &p)
{
    std::vector<Poly> s{primitive(p), primitive(deriv(p))};
    while (!is_zero_poly(s.back()) && s.back().size() > 1) {
        Poly r = prem(s[s.size() - 2], s.back());
        for (auto &c : r)
            c = -c;
        if (is_zero_poly(r))
            break;
        s.push_back(primitive(r));
    }
    return s;
}

int sign_changes(const std::vector<Poly> &s, const numeric &x)
{
    int n = 0, last = 0;
    for (const auto &p : s) {
        numeric v = peval(p, x);
        int sg = v > 0 ? 1 : v < 0 ? -1 : 0;
        if (sg != 0) {
            if (last != 0 && sg != last)
                ++n;
            last = sg;
        }
    }
    return n;
}

// Distinct real roots of p in (a, b].
int count_roots(const std::vector<Poly> &s, const numeric &a, const numeric &b)
{
    return sign_changes(s, a) - sign_changes(s, b);
}

// Isolate the roots of p in (a, b] to intervals of width < tol (bisection with Sturm counts).
void isolate(const std::vector<Poly> &s, numeric a, numeric b, const numeric &tol,
             std::vector<std::pair<numeric, numeric>> &out)
{
    int n = count_roots(s, a, b);
    if (n == 0)
        return;
    if (n == 1 && b - a < tol) {
        out.push_back({a, b});
        return;
    }
    numeric m = (a + b) / 2;
    isolate(s, a, m, tol, out);
    isolate(s, m, b, tol, out);
}

// All roots of Q (Q(0) = 1) strictly in Re z > 0: Routh-Hurwitz on q(w) = Q(-w).
bool poles_in_right_half_plane(const Poly &Q)
{
    size_t n = Q.size() - 1;
    if (n == 0)
        return true;
    std::vector<numeric> q(n + 1); // descending powers of w
    for (size_t k = 0; k <= n; ++k)
        q[n - k] = (k % 2 ? -Q[k] : Q[k]);
    if (q[0] < 0)
        for (auto &c : q)
            c = -c;
    std::vector<std::vector<numeric>> rows(2);
    for (size_t k = 0; k <= n; ++k)
        rows[k % 2].push_back(q[k]);
    while (rows.back().size() < rows.front().size())
        rows.back().push_back(0);
    for (size_t r = 2; r <= n; ++r) {
        const auto &p = rows[r - 2], &c = rows[r - 1];
        if (c[0].is_zero())
            return false; // a root on the imaginary axis or a sign problem: not strictly inside
        std::vector<numeric> nr;
        for (size_t k = 0; k + 1 < p.size(); ++k)
            nr.push_back((c[0] * p[k + 1] - p[0] * (k + 1 < c.size() ? c[k + 1] : 0)) / c[0]);
        nr.push_back(0);
        rows.push_back(nr);
    }
    for (size_t r = 0; r <= n; ++r)
        if (!(rows[r][0] > 0))
            return false;
    return true;
}

// A tableau published as long decimals (Verner's pairs, DOP853) satisfies its order conditions
// only to the decimals' rounding, so the coefficients of z^k, k <= order, of its R(z) miss 1/k! by
// about 1e-38. That noise decides the sign of |R(iy)|^2 - 1 near y = 0 (vern8's comes out
// negative: "interval 0"), though the method the decimals round has those coefficients exactly.
// So differences below 1e-20 relative are taken as rounding and the coefficients as 1/k!; larger
// ones (a tableau of too few digits, or of lower order than declared) are left alone. Returns the
// largest relative difference snapped (0: none).
numeric snap_taylor_coefficients(Poly &P, int order)
{
    numeric worst = 0, factorial = 1;
    const numeric limit = numeric(1) / numeric(10).power(20); // 1e-20
    for (int k = 1; k <= order; ++k) {
        if (k >= (int)P.size())
            return 0; // a coefficient of z^k, k <= order, is zero: not a rounding
        factorial *= k;
        const numeric exact = numeric(1) / factorial;
        const numeric rel = abs(P[k] - exact) / exact;
        if (rel.is_zero())
            continue;
        if (rel >= limit)
            return 0;
        worst = rel > worst ? rel : worst;
    }
    factorial = 1;
    for (int k = 1; k <= order && !worst.is_zero(); ++k) {
        factorial *= k;
        P[k] = numeric(1) / factorial;
    }
    return worst;
}

// Prints the analysis of t; P and Q receive R's numerator and denominator (Q(0) = 1).
int analyse(const Tableau &t, Poly &P, Poly &Q)
{
    GiNaC::symbol z("z"), y("y"), w("w");
    const int s = t.stages;
    GiNaC::matrix IA(s, s), IAeb(s, s);
    for (int i = 0; i < s; ++i)
        for (int j = 0; j < s; ++j) {
            ex d = i == j ? 1 : 0;
            IA(i, j) = d - z * t.a[i * s + j];
            IAeb(i, j) = d - z * t.a[i * s + j] + z * t.b[j];
        }
    bool explicit_method = true;
    for (int i = 0; i < s; ++i)
        for (int j = i; j < s; ++j)
            if (!t.a[i * s + j].is_zero())
                explicit_method = false;
    P.clear();
    Q.clear();
    numeric snapped = 0;
    if (explicit_method) {
        // A is nilpotent: R = 1 + sum_k z^(k+1) b^T A^k 1, exact in rationals.
        std::vector<ex> v(s, 1);
        P.push_back(1);
        for (int k = 0; k < s; ++k) {
            ex acc = 0;
            for (int i = 0; i < s; ++i)
                acc += t.b[i] * v[i];
            P.push_back(GiNaC::ex_to<numeric>(GiNaC::expand(acc)));
            std::vector<ex> nv(s, 0);
            for (int i = 0; i < s; ++i)
                for (int j = 0; j < s; ++j)
                    nv[i] += t.a[i * s + j] * v[j];
            for (auto &e : nv)
                e = GiNaC::expand(e);
            v = nv;
        }
        while (P.size() > 1 && P.back().is_zero())
            P.pop_back();
        Q.push_back(1);
        snapped = snap_taylor_coefficients(P, t.order);
    } else {
        // R = det(I - zA + z 1 b^T) / det(I - zA)  (matrix determinant lemma)
        ex num = GiNaC::expand(IAeb.determinant(GiNaC::determinant_algo::bareiss));
        ex den = GiNaC::expand(IA.determinant(GiNaC::determinant_algo::bareiss));
        ex g = GiNaC::gcd(num, den);
        if (GiNaC::expand(g).degree(z) > 0) {
            num = GiNaC::quo(num, g, z);
            den = GiNaC::quo(den, g, z);
        }
        P = to_poly(num, z);
        Q = to_poly(den, z);
    }
    {
        numeric q0 = Q[0];
        for (auto &c : P)
            c = c / q0;
        for (auto &c : Q)
            c = c / q0;
    }
    std::cout << "method " << t.name << " (" << s << " stages, order " << t.order << ")\n";
    if (!snapped.is_zero())
        std::cout << "  coefficients of z^1..z^" << t.order << " within "
                  << GiNaC::evalf(ex(snapped)) << " of 1/k! (relative), the rounding of the "
                  << "tableau's decimals: taken as 1/k! exactly\n";
    if (Q.size() == 1)
        std::cout << "  R(z) = " << poly_str(P, "z") << "\n";
    else
        std::cout << "  R(z) = (" << poly_str(P, "z") << ") / (" << poly_str(Q, "z") << ")\n";
    std::cout << "  numerator:   " << poly_str(P, "z") << "\n";
    std::cout << "  denominator: " << poly_str(Q, "z") << "\n";

    // E(w) = |Q(iy)|^2 - |P(iy)|^2 with w = y^2.
    auto at_iy = [&](const Poly &p, int sign) {
        ex acc = 0;
        for (size_t k = 0; k < p.size(); ++k)
            acc += p[k] * GiNaC::pow(sign * GiNaC::I * y, (int)k);
        return acc;
    };
    ex E = GiNaC::expand(at_iy(Q, 1) * at_iy(Q, -1) - at_iy(P, 1) * at_iy(P, -1));
    Poly Ew;
    for (int k = 0; k <= E.degree(y); k += 2)
        Ew.push_back(GiNaC::ex_to<numeric>(GiNaC::expand(E.coeff(y, k))));
    while (Ew.size() > 1 && Ew.back().is_zero())
        Ew.pop_back();
    {
        Poly Ey;
        for (const auto &c : Ew) {
            Ey.push_back(c);
            Ey.push_back(0);
        }
        Ey.pop_back();
        std::cout << "  |Q(iy)|^2 - |P(iy)|^2 = " << poly_str(Ey, "y") << "\n";
    }

    bool axis_ok = true;
    numeric first_bad = -1; // smallest w > 0 where E turns negative
    if (!is_zero_poly(Ew)) {
        // E = w^m E1(w) with E1(0) != 0: same sign as E for w > 0, and Sturm-friendly at 0.
        size_t m = 0;
        while (Ew[m].is_zero())
            ++m;
        Ew.erase(Ew.begin(), Ew.begin() + (long)m);
        numeric bound = 1;
        for (const auto &c : Ew)
            bound += abs(c / Ew.back());
        auto st = sturm(Ew);
        std::vector<std::pair<numeric, numeric>> roots;
        isolate(st, 0, bound, numeric(1, 1000000000), roots);
        // sign just right of 0 and between/after the roots
        std::vector<numeric> probes;
        numeric left = 0;
        for (const auto &r : roots) {
            probes.push_back((left + r.first) / 2);
            left = r.second;
        }
        probes.push_back(left + 1);
        for (size_t k = 0; k < probes.size(); ++k) {
            numeric v = peval(Ew, probes[k]);
            if (v < 0) {
                axis_ok = false;
                first_bad = k == 0 ? numeric(0) : (roots[k - 1].first + roots[k - 1].second) / 2;
                break;
            }
        }
    }
    bool poles_ok = poles_in_right_half_plane(Q);
    bool a_stable = axis_ok && poles_ok;
    bool l_stable = a_stable && P.size() < Q.size();
    std::cout << "  every pole in Re z > 0: " << (poles_ok ? "yes" : "no") << (Q.size() <= 1 ? " (no poles)" : "") << "\n";
    std::cout << "  A-stable: " << (a_stable ? "yes" : "no") << "\n";
    std::cout << "  L-stable: " << (l_stable ? "yes" : "no") << "\n";
    if (axis_ok) {
        std::cout << "  imaginary-axis stability interval: unbounded\n";
    } else if (first_bad.is_zero()) {
        std::cout << "  imaginary-axis stability interval: 0\n";
    } else {
        // exact when the root is rational (a linear factor of E(w))
        ex Ewx = 0;
        for (size_t k = 0; k < Ew.size(); ++k)
            Ewx += Ew[k] * GiNaC::pow(w, (int)k);
        ex fac = GiNaC::factor(Ewx);
        ex exact;
        bool found = false;
        GiNaC::exvector factors;
        if (GiNaC::is_a<GiNaC::mul>(fac))
            for (size_t k = 0; k < fac.nops(); ++k)
                factors.push_back(fac.op(k));
        else
            factors.push_back(fac);
        for (ex f : factors) {
            if (GiNaC::is_a<GiNaC::power>(f))
                f = f.op(0);
            if (f.degree(w) == 1) {
                ex r = -f.coeff(w, 0) / f.coeff(w, 1);
                if (GiNaC::is_a<numeric>(r) &&
                    abs(GiNaC::ex_to<numeric>(r) - first_bad) < numeric(1, 1000000)) {
                    exact = GiNaC::sqrt(r);
                    found = true;
                }
            }
        }
        double approx = std::sqrt(first_bad.to_double());
        if (found)
            std::cout << "  imaginary-axis stability interval: |y| <= " << exact << " = "
                      << GiNaC::evalf(exact) << "\n";
        else
            std::cout << "  imaginary-axis stability interval: |y| <= " << approx
                      << " (numerical)\n";
    }
    return 0;
}

} // namespace

int eomgen_stability_command(int argc, char **argv)
{
    std::string path = EOM_TABLEAUS_DEFAULT, method;
    bool all = false;
    StabilityPlot plot;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--all")
            all = true;
        else if (a == "--exact")
            g_exact = true;
        else if ((a == "--method" || a == "--tableaus") && i + 1 < argc)
            (a == "--method" ? method : path) = argv[++i];
        else if ((a == "--plot" || a == "--contour") && i + 1 < argc)
            (a == "--plot" ? plot.png : plot.contour) = argv[++i];
        else if (a == "--grid" && i + 1 < argc) {
            char *end = nullptr;
            long n = std::strtol(argv[++i], &end, 10);
            if (*end != '\0' || n < 11 || n > 4001) {
                std::cerr << "eomgen stability: --grid needs a whole number in [11, 4001], got " << argv[i] << "\n";
                return 2;
            }
            plot.grid = (int)n;
        }
        else if (a == "--help") {
            std::cout << "usage: eomgen stability [--method NAME | --all] [--tableaus FILE] [--exact]\n"
                         "                        [--plot FILE.png [--contour FILE] [--grid N]]\n"
                         "Prints the exact stability function R(z) of Runge-Kutta tableaus, its\n"
                         "numerator and denominator, A-/L-stability and the imaginary-axis\n"
                         "stability interval. --plot (with --method) draws the stability region\n"
                         "{|R(z)| <= 1} shaded and its boundary |R(z)| = 1 with gnuplot on an N x N\n"
                         "grid (default 301); --contour keeps the boundary's points (\"Re Im\" rows).\n"
                         "Coefficients whose rational form is longer than 20 characters (tableaus\n"
                         "given as decimals: dop853, vern8, vern9) are printed as 20-digit decimals;\n"
                         "--exact prints every coefficient as its exact rational.\n"
                         "Exit status: 0; 1 on an error in the tableau file (FILE:LINE: message) or a\n"
                         "failed plot; 2 on bad usage or an unreadable tableau file.\n";
            return 0;
        } else {
            std::cerr << "eomgen stability: unknown or incomplete option " << a << "\n";
            return 2;
        }
    }
    if (all == !method.empty()) {
        std::cerr << "eomgen stability: give --method NAME or --all\n";
        return 2;
    }
    if ((!plot.png.empty() && all) || (plot.png.empty() && !plot.contour.empty())) {
        std::cerr << "eomgen stability: --plot FILE.png takes one --method; --contour needs --plot\n";
        return 2;
    }
    std::vector<Tableau> tabs;
    if (const int rc = read_tableaus(path, tabs))
        return rc;
    bool any = false;
    try {
        for (const auto &t : tabs)
            if (all || t.name == method) {
                Poly P, Q;
                analyse(t, P, Q);
                any = true;
                if (!plot.png.empty()) {
                    std::vector<double> p, q;
                    for (const auto &c : P)
                        p.push_back(c.to_double());
                    for (const auto &c : Q)
                        q.push_back(c.to_double());
                    if (stability_plot(t.name, p, q, plot) != 0)
                        return 1;
                }
            }
    } catch (const std::exception &e) {
        std::cerr << "eomgen stability: " << e.what() << "\n";
        return 1;
    }
    if (!any) {
        std::cerr << "eomgen stability: no method " << method << " in " << path << "\n";
        return 2;
    }
    return 0;
}
