// expect_check_test.cpp - unit test of the expect comparison engine (gen/expect_check.*).
// Plain main(): prints every failed check and returns nonzero if any failed.
// Run with --dump to print the texts of one failing check (used to compare two processes).
#include "check/expect_check.h"
#include "symbolic/functions.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

using namespace GiNaC;
using eomgen::check_expect;
using eomgen::ExpectError;
using eomgen::ExpectResult;
using eomgen::ExpectVariable;

DECLARE_FUNCTION_1P(opaque)
REGISTER_FUNCTION(opaque, dummy())  // no evalf: never becomes a number

namespace {

int failures = 0;
int checks = 0;

#define CHECK(cond, what)                                                                    \
    do {                                                                                     \
        ++checks;                                                                            \
        if (!(cond)) {                                                                       \
            ++failures;                                                                      \
            std::cerr << "FAILED " << __LINE__ << ": " << (what) << "   [" #cond "]\n";      \
        }                                                                                    \
    } while (0)

std::string describe(const ExpectResult &r)
{
    std::string s = "equal=" + std::to_string(r.equal) + " method='" + r.method + "' component='" + r.component +
                    "' residual='" + r.residual_text + "' shape_error='" + r.shape_error + "'";
    if (!r.equal && r.shape_error.empty())
        s += "\n    derived:  " + r.derived_text + "\n    expected: " + r.expected_text;
    return s;
}

void expect_equal(const char *name, const ExpectResult &r, const char *method_part)
{
    CHECK(r.equal && r.shape_error.empty(), std::string(name) + ": should be equal: " + describe(r));
    CHECK(r.method.find(method_part) != std::string::npos,
          std::string(name) + ": method should contain '" + method_part + "': " + describe(r));
}

// "d.de[-]N at name=value, ..." or "d.de[-]N (at every point)"
bool residual_form(const std::string &s)
{
    size_t i = 0;
    auto digit = [&](size_t k) { return k < s.size() && s[k] >= '0' && s[k] <= '9'; };
    if (i < s.size() && s[i] == '-') ++i;
    if (!digit(i) || s.compare(i + 1, 1, ".") != 0 || !digit(i + 2) || s.compare(i + 3, 1, "e") != 0) return false;
    i += 4;
    if (i < s.size() && s[i] == '-') ++i;
    if (!digit(i)) return false;
    while (digit(i)) ++i;
    std::string rest = s.substr(i);
    if (rest == " (at every point)") return true;
    return rest.rfind(" at ", 0) == 0 && rest.find('=') != std::string::npos;
}

void expect_unequal(const char *name, const ExpectResult &r, const std::string &component)
{
    CHECK(!r.equal, std::string(name) + ": should differ: " + describe(r));
    CHECK(r.shape_error.empty(), std::string(name) + ": no error expected: " + describe(r));
    CHECK(r.component == component, std::string(name) + ": component should be '" + component + "': " + describe(r));
    CHECK(residual_form(r.residual_text),
          std::string(name) + ": residual text: " + describe(r));
    CHECK(!r.derived_text.empty() && !r.expected_text.empty(), std::string(name) + ": both sides printed");
}

void expect_error(const char *name, const ExpectResult &r, ExpectError kind, const std::string &needle)
{
    CHECK(!r.equal, std::string(name) + ": should not be equal: " + describe(r));
    CHECK(r.error == kind, std::string(name) + ": wrong error kind: " + describe(r));
    CHECK(r.shape_error.find(needle) != std::string::npos,
          std::string(name) + ": message should mention '" + needle + "': " + describe(r));
}

matrix col(const ex &x, const ex &y, const ex &z)
{
    matrix v(3, 1);
    v(0, 0) = x, v(1, 0) = y, v(2, 0) = z;
    return v;
}

matrix m33(std::initializer_list<ex> e)
{
    matrix m(3, 3);
    unsigned k = 0;
    for (const ex &x : e) m(k / 3, k % 3) = x, ++k;
    return m;
}

matrix Rx(const ex &a) { return m33({1, 0, 0, 0, cos(a), -sin(a), 0, sin(a), cos(a)}); }
matrix Ry(const ex &a) { return m33({cos(a), 0, sin(a), 0, 1, 0, -sin(a), 0, cos(a)}); }
matrix Rz(const ex &a) { return m33({cos(a), -sin(a), 0, sin(a), cos(a), 0, 0, 0, 1}); }

matrix homogeneous(const matrix &R, const matrix &r)
{
    matrix T(4, 4);
    for (unsigned i = 0; i < 3; ++i) {
        for (unsigned j = 0; j < 3; ++j) T(i, j) = R(i, j);
        T(i, 3) = r(i, 0);
    }
    T(3, 3) = 1;
    return T;
}
matrix Hrot(const matrix &R) { return homogeneous(R, col(0, 0, 0)); }
matrix Htrans(const ex &x, const ex &y, const ex &z) { return homogeneous(m33({1, 0, 0, 0, 1, 0, 0, 0, 1}), col(x, y, z)); }
matrix origin(const matrix &T) { return col(T(0, 3), T(1, 3), T(2, 3)); }

// The exam helicopter (docs/helicopter.md): q = (lambda, epsilon, p), lengths La, Lh, Lw.
struct Heli {
    symbol l{"lambda"}, e{"epsilon"}, p{"p"}, La{"La"}, Lh{"Lh"}, Lw{"Lw"};
    std::vector<ExpectVariable> vars() const
    {
        return {{l, -3.1, 3.1}, {e, -1.5, 1.5}, {p, -1.5, 1.5}, {La, 0.1, 1.0}, {Lh, 0.1, 0.5}, {Lw, 0.1, 1.0}};
    }
    matrix T_elev() const { return Hrot(Rz(l)).mul(Hrot(Rx(e))); }
    matrix r_c() const { return origin(T_elev().mul(Htrans(0, -Lw, 0))); }
    matrix r_rotor(const ex &h) const
    {
        return origin(T_elev().mul(Htrans(0, La, 0)).mul(Hrot(Ry(p))).mul(Htrans(h, 0, 0)));
    }
    // as printed in the exam solution
    matrix r_c_printed() const { return col(Lw * sin(l) * cos(e), -Lw * cos(l) * cos(e), -Lw * sin(e)); }
    matrix r_f_printed() const
    {
        ex cl = cos(l), sl = sin(l), ce = cos(e), se = sin(e), cp = cos(p), sp = sin(p);
        return col(Lh * cl * cp - Lh * sl * se * sp - La * sl * ce, Lh * sl * cp + Lh * cl * se * sp + La * cl * ce,
                   -Lh * ce * sp + La * se);
    }
    matrix r_b_printed(bool with_typo) const
    {
        ex cl = cos(l), sl = sin(l), ce = cos(e), se = sin(e), cp = cos(p), sp = sin(p);
        ex y = (with_typo ? Lh * sl * cp : -Lh * sl * cp) - Lh * cl * se * sp + La * cl * ce;
        return col(-Lh * cl * cp + Lh * sl * se * sp - La * sl * ce, y, Lh * ce * sp + La * se);
    }
};

ExpectResult back_rotor_typo()
{
    Heli h;
    return check_expect(h.r_rotor(-h.Lh), h.r_b_printed(true), h.vars());
}

std::string texts(const ExpectResult &r)
{
    return r.method + "\n" + r.component + "\n" + r.derived_text + "\n" + r.expected_text + "\n" + r.residual_text +
           "\n" + r.point_text + "\n";
}

std::string run_self(const char *argv0)
{
    std::string cmd = std::string("'") + argv0 + "' --dump";
    FILE *f = popen(cmd.c_str(), "r");
    if (!f) return "<popen failed>";
    std::string out;
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0) out.append(buf, n);
    int rc = pclose(f);
    if (rc != 0) out += "<exit " + std::to_string(rc) + ">";
    return out;
}

double seconds_since(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc > 1 && std::strcmp(argv[1], "--dump") == 0) {
        std::cout << texts(back_rotor_typo());
        return 0;
    }
    auto t_start = std::chrono::steady_clock::now();
    const long digits_before = GiNaC::Digits;

    symbol x("x"), y("y"), t("t"), L("L"), a("a"), b("b"), m("m"), v("v");

    // --- true identities the symbolic stage proves -------------------------------------------
    {
        matrix d = col(x, pow(sin(t), 2) + pow(cos(t), 2), L * cos(t));
        matrix e = col(x, 1, L * cos(t));
        ExpectResult r = check_expect(d, e, {{x, -1, 1}, {t, -3, 3}, {L, 0.1, 2}});
        expect_equal("sin^2+cos^2 in a vector", r, "simplification");
        CHECK(r.proved_symbolically == 3 && r.points == 0, "all three components by simplification");
    }
    {
        Heli h;
        matrix R = Rz(h.l).mul(Rx(h.e)).mul(Ry(h.p));
        matrix I = m33({1, 0, 0, 0, 1, 0, 0, 0, 1});
        expect_equal("R^T R = I", check_expect(R.transpose().mul(R), I, h.vars()), "simplification");
        expect_equal("R R^T = I", check_expect(R.mul(R.transpose()), I, h.vars()), "simplification");
        // an unevaluated product of matrices is evaluated first
        ex product = ex(Rz(h.l)) * ex(Rx(h.e));
        matrix printed = m33({cos(h.l), -sin(h.l) * cos(h.e), sin(h.l) * sin(h.e), sin(h.l), cos(h.l) * cos(h.e),
                              -cos(h.l) * sin(h.e), 0, sin(h.e), cos(h.e)});
        expect_equal("Rz Rx as unevaluated product", check_expect(product, printed, h.vars()), "simplification");
        // the same matrix, wrong at [2,3] (sign of cl se flipped)
        matrix wrong = printed;
        wrong(1, 2) = cos(h.l) * sin(h.e);
        ExpectResult w = check_expect(product, wrong, h.vars());
        expect_unequal("Rz Rx wrong at [2,3]", w, "[2,3]");
        CHECK(w.failing_components.size() == 1, "only [2,3] fails: " + describe(w));
    }
    {
        Heli h;
        expect_equal("helicopter counterweight r_c", check_expect(h.r_c(), h.r_c_printed(), h.vars()), "simplification");
        expect_equal("helicopter front rotor r_f", check_expect(h.r_rotor(h.Lh), h.r_f_printed(), h.vars()),
                     "simplification");
        expect_equal("helicopter back rotor r_b (corrected)",
                     check_expect(h.r_rotor(-h.Lh), h.r_b_printed(false), h.vars()), "simplification");
        // the printed r_b has +Lh sl cp in y: component 2 differs
        ExpectResult r = back_rotor_typo();
        expect_unequal("helicopter back rotor r_b as printed", r, "[2]");
        CHECK(r.failing_components.size() == 1, "only [2] fails: " + describe(r));
        CHECK(r.method == "12 random points at 50 digits", "method on failure: " + r.method);
        CHECK(r.point_text.find("lambda=") != std::string::npos && r.point_text.find("Lh=") != std::string::npos &&
                  r.point_text.find("Lw=") == std::string::npos,
              "point names the variables of [2] only: " + r.point_text);
        std::cout << "example failure report: component " << r.component << "\n  derived:  " << r.derived_text
                  << "\n  expected: " << r.expected_text << "\n  residual: " << r.residual_text << "\n";
    }
    {
        // rational functions and tan: normal() on small expressions
        expect_equal("1/(x+1) + x/(x+1) = 1", check_expect(1 / (x + 1) + x / (x + 1), 1, {{x, 0, 2}}), "simplification");
        expect_equal("tan^2 + 1 = 1/cos^2", check_expect(pow(tan(t), 2) + 1, 1 / pow(cos(t), 2), {{t, -1.5, 1.5}}),
                     "simplification");
        expect_equal("cosh^2 - sinh^2 = 1", check_expect(pow(cosh(x), 2) - pow(sinh(x), 2), 1, {{x, -2, 2}}),
                     "simplification");
        ExpectResult r = check_expect(m * pow(v, 2) / 2, numeric(1, 2) * v * m * v, {{m, 0.1, 5}, {v, -3, 3}});
        expect_equal("energy, reordered", r, "simplification");
        // 1x1 matrix against a scalar
        matrix one(1, 1);
        one(0, 0) = x * y;
        expect_equal("1x1 matrix vs scalar", check_expect(one, y * x, {{x, -1, 1}, {y, -1, 1}}), "simplification");
    }

    // --- equalities only the random-point stage proves ---------------------------------------
    {
        const char *rp = "12 random points at 50 digits";
        expect_equal("atan2(sin t, cos t) = t", check_expect(atan2(sin(t), cos(t)), t, {{t, -3, 3}}), rp);
        expect_equal("sqrt(x^2) = abs(x)", check_expect(sqrt(pow(x, 2)), abs(x), {{x, -2, 2}}), rp);
        expect_equal("sqrt(x) sqrt(y) = sqrt(x y)", check_expect(sqrt(x) * sqrt(y), sqrt(x * y), {{x, 0.1, 5}, {y, 0.1, 5}}),
                     rp);
        expect_equal("sin(a+b) expanded",
                     check_expect(sin(a + b), sin(a) * cos(b) + cos(a) * sin(b), {{a, -3, 3}, {b, -3, 3}}), rp);
        expect_equal("Rz(a) Rz(b) = Rz(a+b)", check_expect(Rz(a).mul(Rz(b)), Rz(a + b), {{a, -3, 3}, {b, -3, 3}}), rp);
        expect_equal("min + max = x + y",
                     check_expect(eomgen::eom_min(x, y) + eomgen::eom_max(x, y), x + y, {{x, -1, 1}, {y, -1, 1}}), rp);
        expect_equal("abs = x csgn(x)", check_expect(abs(x), x * csgn(x), {{x, -1, 1}}), rp);
        expect_equal("step(x) + step(-x) = 1", check_expect(step(x) + step(-x), 1, {{x, -1, 1}}), rp);
        expect_equal("exp(a) exp(b) = exp(a+b)", check_expect(exp(a) * exp(b), exp(a + b), {{a, -3, 3}, {b, -3, 3}}), rp);
        expect_equal("log(x y) = log x + log y", check_expect(log(x * y), log(x) + log(y), {{x, 0.1, 9}, {y, 0.1, 9}}), rp);
        expect_equal("sin(x + Pi) = -sin(x)", check_expect(sin(x + Pi), -sin(x), {{x, -3, 3}}), "");
        // defined on a third of the range only: points outside [-1, 1] are redrawn
        expect_equal("asin + acos = Pi/2 (redraws)", check_expect(asin(x) + acos(x), Pi / 2, {{x, -3, 3}}), rp);
        // a fixed value (lo == hi)
        expect_equal("fixed value", check_expect(x * x, numeric(1, 4), {{x, 0.5, 0.5}}), "random points");
    }

    // --- inequalities ------------------------------------------------------------------------
    {
        ExpectResult r = check_expect(m * pow(v, 2) / 2, m * pow(v, 2), {{m, 0.1, 5}, {v, -3, 3}});
        expect_unequal("energy off by a factor 2", r, "");
        CHECK(r.residual_text.rfind("-", 0) == 0, "derived - expected is negative: " + r.residual_text);
        matrix d = col(x, y, x * y), e = col(x, -y, x * y);
        ExpectResult s = check_expect(d, e, {{x, -1, 1}, {y, -1, 1}});
        expect_unequal("sign flipped in [2]", s, "[2]");
        CHECK(s.point_text == s.residual_text.substr(s.residual_text.find(" at ") + 4) &&
                  s.point_text.find("x=") == std::string::npos && s.point_text.find("y=") == 0,
              "point of [2] names y only: " + s.residual_text);
        expect_unequal("constant mismatch", check_expect(numeric(2), numeric(3), {}), "");
        ExpectResult tiny = check_expect(x, x + numeric(1, 1000000) * pow(x, 3), {{x, 1, 2}});
        expect_unequal("1e-6 relative difference", tiny, "");
        ExpectResult two = check_expect(col(x, y, 1), col(y, y, 2), {{x, -1, 1}, {y, -1, 1}});
        expect_unequal("two wrong components", two, "[1]");
        CHECK(two.failing_components == std::vector<std::string>({"[1]", "[3]"}), "failing components [1], [3]");
    }

    // --- the test is relative in any units ---------------------------------------------------
    {
        // a CO molecule's rotor in SI units: T = mu d^2 w^2 / 2 with mu = mC mO/(mC + mO) about
        // 1.1e-26 kg, d = 1.128e-10 m: T about 1e-46 J. sin(a + b) keeps the symbolic stage out.
        symbol mC("mC"), mO("mO"), d("d"), w("w");
        const std::vector<ExpectVariable> co = {{mC, 0.997e-26, 2.991e-26}, {mO, 1.3285e-26, 3.9855e-26}, {d, 0.564e-10, 1.692e-10},
                                                {w, -2, 2}, {a, -3, 3}, {b, -3, 3}};
        const ex mu = mC * mO / (mC + mO), sab = sin(a + b), expanded = sin(a) * cos(b) + cos(a) * sin(b);
        const char *rp = "12 random points at 50 digits";
        expect_equal("CO rotor: mu d^2 w^2 sin(a+b)/2, expanded",
                     check_expect(mu * pow(d * w, 2) * sab / 2, mu * pow(d * w, 2) * expanded / 2, co), rp);
        expect_unequal("CO rotor: 4 times T", check_expect(mu * pow(d * w, 2) * sab / 2, 2 * mu * pow(d * w, 2) * expanded, co), "");
        expect_unequal("CO rotor: T against 0", check_expect(mu * pow(d * w, 2) * sab / 2, 0, co), "");
        // a relative difference of 1e-20 at the size of 1e-46: beyond the rounding of 50 digits
        expect_unequal("CO rotor: T (1 + 1e-20)",
                       check_expect(mu * pow(d * w, 2) * sab / 2, mu * pow(d * w, 2) * expanded / 2 * (1 + numeric(1, 100000000) *
                                    numeric(1, 1000000000000LL)), co), "");
        // cancellation among large terms is relative to them: (1e20 + s)^2 - 1e40 - 2e20 s = s^2
        // for s = sin(a + b), of about 1, out of terms of about 1e40 (their rounding at 50 digits
        // about 1e-10, which an absolute floor of 1e-30 would call a difference)
        const numeric big = numeric(10).power(20);
        expect_equal("s^2 out of terms of 1e40",
                     check_expect(pow(big + sab, 2) - big * big - 2 * big * expanded, pow(sab, 2), {{a, -3, 3}, {b, -3, 3}}), rp);
        // ... and a difference of 1e-28 of the terms is one (the tolerance is 1e-30 of them)
        expect_unequal("s^2 + 1e12 out of terms of 1e40",
                       check_expect(pow(big + sab, 2) - big * big - 2 * big * expanded, pow(sab, 2) + numeric(10).power(12),
                                    {{a, -3, 3}, {b, -3, 3}}), "");
    }

    // --- shapes, unknown symbols, ranges, non-numbers ----------------------------------------
    {
        std::vector<ExpectVariable> vx = {{x, -1, 1}};
        expect_error("scalar vs 3-vector", check_expect(x, col(x, 0, 0), vx), ExpectError::shape,
                     "the derived value is a scalar, the expected value is a 3-vector");
        expect_error("3x1 vs 3x3", check_expect(col(x, 0, 0), m33({x, 0, 0, 0, 1, 0, 0, 0, 1}), vx), ExpectError::shape,
                     "a 3-vector, the expected value is a 3x3 matrix");
        matrix row(1, 3);
        row(0, 0) = x;
        expect_error("3x1 vs 1x3", check_expect(col(x, 0, 0), row, vx), ExpectError::shape, "1x3 matrix");
        symbol Lq("Lq"), z("z");
        expect_error("unknown symbol", check_expect(L * x, Lq * x, {{L, 0.1, 1}, {x, -1, 1}}), ExpectError::unknown_symbol,
                     "the expected value uses unknown symbol 'Lq'");
        expect_error("unknown symbols both sides", check_expect(z + y, Lq * x, {{x, -1, 1}}), ExpectError::unknown_symbol,
                     "the derived value uses unknown symbols 'y', 'z'; the expected value uses unknown symbol 'Lq'");
        symbol x2("x");  // same name, another symbol
        expect_error("same name, other symbol", check_expect(x, x2, vx), ExpectError::unknown_symbol,
                     "'x' (another symbol of the same name as a variable)");
        expect_error("inconsistent matrix product", check_expect(ex(col(x, 0, 0)) * ex(col(x, 0, 0)), x, vx),
                     ExpectError::shape, "the derived value is not a valid matrix expression");
        expect_error("empty range", check_expect(x, x, {{x, 1, -1}}), ExpectError::bad_range, "'x'");
        expect_error("no valid points", check_expect(sqrt(-1 - x * x), x, vx), ExpectError::no_valid_points,
                     "sample points give real, finite values");
        expect_error("not a number", check_expect(opaque(x), x, vx), ExpectError::not_numeric, "opaque(x)");
    }

    // --- bounded symbolic stage: large and deep expressions ----------------------------------
    {
        std::vector<symbol> s;
        for (int i = 0; i < 11; ++i) s.emplace_back("s" + std::to_string(i));
        std::vector<ExpectVariable> vs = {{x, -1, 1}, {y, -1, 1}, {t, -1, 1}};
        for (const symbol &si : s) vs.push_back({si, -1, 1});
        ex P = 1;
        for (const symbol &si : s) P *= (si + x + y + t);  // expands to ~4^11 terms: not attempted
        auto t0 = std::chrono::steady_clock::now();
        ExpectResult r = check_expect(pow(x + 1, 2) * P, (x * x + 2 * x + 1) * P, vs);
        double dt = seconds_since(t0);
        expect_equal("large product", r, "random points");
        CHECK(dt < 5, "large product took " + std::to_string(dt) + " s");

        // a deep DAG: f_{k+1} = sin(f_k)^2 + cos(f_k)^2 + f_k - 1 = x; tree size ~3^k, a few hundred
        // distinct nodes
        ex f = x;
        for (int k = 0; k < 40; ++k) f = pow(sin(f), 2) + pow(cos(f), 2) + f - 1;
        t0 = std::chrono::steady_clock::now();
        ExpectResult deep = check_expect(f, x, {{x, -1, 1}});
        dt = seconds_since(t0);
        expect_equal("deep DAG", deep, "random points");
        CHECK(dt < 5, "deep DAG took " + std::to_string(dt) + " s");
        ExpectResult deep_wrong = check_expect(f, x + numeric(1, 10), {{x, -1, 1}});
        expect_unequal("deep DAG, wrong", deep_wrong, "");
        CHECK(deep_wrong.derived_text.find("too large to print") != std::string::npos,
              "deep DAG text is not printed in full: " + deep_wrong.derived_text.substr(0, 100));
    }

    // --- determinism -------------------------------------------------------------------------
    {
        ExpectResult r1 = back_rotor_typo(), r2 = back_rotor_typo();
        CHECK(texts(r1) == texts(r2), "same process, twice: identical texts");
        // other processes (other address-space layouts, so other GiNaC hash orders)
        if (argc > 0) {
            std::string p1 = run_self(argv[0]), p2 = run_self(argv[0]);
            CHECK(p1 == texts(r1) && p2 == texts(r1), "other processes give identical texts:\n" + p1 + "---\n" + p2 +
                                                          "---\n" + texts(r1));
        }
        CHECK(GiNaC::Digits == digits_before, "Digits restored");
    }

    double total = seconds_since(t_start);
    std::cout << checks - failures << " of " << checks << " checks passed in " << total << " s\n";
    return failures == 0 ? 0 : 1;
}
