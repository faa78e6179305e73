#include "symbolic/builtin_functions.h"

#include <cln/complex.h>
#include <cln/rational_ring.h>

#include <cmath>
#include <memory>
#include <string_view>

namespace eomgen {

using GiNaC::ex;
using GiNaC::exvector;

namespace {

// ---------------------------------------------------------------------------------------------
// Formulas: a0, a1 are the arguments, d0, d1 their derivatives. x - y is x + (-1)*y and x / y is
// x * y^-1, so that a formula is built from the operations both differentiators have.

Formula arg(int i)
{
    Formula f;
    f.kind = Formula::Kind::Arg;
    f.index = i;
    return f;
}
Formula der(int i)
{
    Formula f;
    f.kind = Formula::Kind::Derivative;
    f.index = i;
    return f;
}
Formula num(long n, long d = 1)
{
    Formula f;
    f.kind = Formula::Kind::Number;
    f.num = n, f.den = d;
    return f;
}
Formula power(Formula x, int k)
{
    Formula f;
    f.kind = Formula::Kind::Power;
    f.index = k;
    f.operands = {std::move(x)};
    return f;
}
Formula call(Builtin fn, std::vector<Formula> args)
{
    Formula f;
    f.kind = Formula::Kind::Call;
    f.fn = fn;
    f.operands = std::move(args);
    return f;
}
Formula operator+(Formula x, Formula y)
{
    Formula f;
    f.kind = Formula::Kind::Sum;
    f.operands = {std::move(x), std::move(y)};
    return f;
}
Formula operator*(Formula x, Formula y)
{
    Formula f;
    f.kind = Formula::Kind::Product;
    f.operands = {std::move(x), std::move(y)};
    return f;
}
Formula operator-(Formula x) { return num(-1) * std::move(x); }
Formula operator-(Formula x, Formula y) { return std::move(x) + -std::move(y); }
Formula operator/(Formula x, Formula y) { return std::move(x) * power(std::move(y), -1); }

// ---------------------------------------------------------------------------------------------
// min, max and group as GiNaC functions

// min (Min) or max of two real numbers or of equal expressions; otherwise the function, held.
template <bool Min>
ex extremum_eval(const ex &a, const ex &b)
{
    if (GiNaC::is_a<GiNaC::numeric>(a) && GiNaC::is_a<GiNaC::numeric>(b) && a.info(GiNaC::info_flags::real) &&
        b.info(GiNaC::info_flags::real))
        return (GiNaC::ex_to<GiNaC::numeric>(a) < GiNaC::ex_to<GiNaC::numeric>(b)) == Min ? a : b;
    if (a.is_equal(b)) return a;
    return (Min ? eom_min(a, b) : eom_max(a, b)).hold();
}
template <bool Min>
ex extremum_evalf(const ex &a, const ex &b)
{
    return extremum_eval<Min>(a.evalf(), b.evalf());
}

// GiNaC's own derivative hook wants the partial derivative by argument i: the table's formula
// with d_i = 1 and the other derivative 0.
ex partial(Builtin fn, const exvector &args, unsigned i)
{
    exvector d(args.size(), ex(0));
    d[i] = 1;
    return formula_in_ginac(derivative_formula(builtin(fn)), args, d);
}
ex min_deriv(const ex &a, const ex &b, unsigned i) { return partial(Builtin::min, {a, b}, i); }
ex max_deriv(const ex &a, const ex &b, unsigned i) { return partial(Builtin::max, {a, b}, i); }

// GiNaC's abs takes complex arguments: abs(exp(x)) evaluates to exp(real_part(x)), which no C
// function computes. Every value of a model is real: real_part(z) is z, imag_part(z) is 0 and
// conjugate(z) is z.
struct RealParts : GiNaC::map_function {
    ex operator()(const ex &e) override
    {
        if (GiNaC::is_the_function<GiNaC::real_part_function_SERIAL>(e) ||
            GiNaC::is_the_function<GiNaC::conjugate_function_SERIAL>(e))
            return (*this)(e.op(0));
        if (GiNaC::is_the_function<GiNaC::imag_part_function_SERIAL>(e)) return 0;
        return e.map(*this);
    }
};

ex real_abs(const ex &x)
{
    RealParts real;
    return real(GiNaC::abs(x));
}

ex group_eval(const ex &x) { return GiNaC::is_exactly_a<GiNaC::add>(x) ? eom_group(x).hold() : x; }
ex group_evalf(const ex &x) { return eom_group(x.evalf()); }
ex group_deriv(const ex &x, unsigned i) { return partial(Builtin::group, {x}, i); }

double sign_of(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }
double step_of(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? 0.0 : 0.5); }

bool everywhere(const double *) { return true; }
bool positive(const double *x) { return x[0] > 0; }
bool nonzero(const double *x) { return x[0] != 0; }
bool inside_unit_interval(const double *x) { return std::fabs(x[0]) < 1; }
bool unequal(const double *x) { return x[0] != x[1]; }

using B = Builtin;

constexpr const char *kByCases = "is defined by cases";
constexpr const char *kPrincipal = "takes the principal branch";

const Formula a0 = arg(0), a1 = arg(1), d0 = der(0), d1 = der(1);

// A constant array: built at run time, the formulas' vectors cost about 150,000 instructions, 7 %
// of a one-state model's run (callgrind). Each formula is built when first needed
// (derivative_formula).
// clang-format off
constexpr BuiltinFunction kTable[] = {
    {B::sin, "sin", 1, &GiNaC::sin_SERIAL::serial, [](const exvector &a) -> ex { return GiNaC::sin(a[0]); },
     [] { return call(B::cos, {a0}) * d0; },
     "sin", nullptr, [](const double *x) { return std::sin(x[0]); },
     [](const cln::cl_N *x) { return cln::sin(as_float(x[0])); }, everywhere},
    {B::cos, "cos", 1, &GiNaC::cos_SERIAL::serial, [](const exvector &a) -> ex { return GiNaC::cos(a[0]); },
     [] { return -call(B::sin, {a0}) * d0; },
     "cos", nullptr, [](const double *x) { return std::cos(x[0]); },
     [](const cln::cl_N *x) { return cln::cos(as_float(x[0])); }, everywhere},
    {B::tan, "tan", 1, &GiNaC::tan_SERIAL::serial, [](const exvector &a) -> ex { return GiNaC::tan(a[0]); },
     [] { return (num(1) + power(call(B::tan, {a0}), 2)) * d0; },
     "tan", nullptr, [](const double *x) { return std::tan(x[0]); },
     [](const cln::cl_N *x) { return cln::tan(as_float(x[0])); },
     [](const double *x) { return std::cos(x[0]) != 0; }},
    {B::asin, "asin", 1, &GiNaC::asin_SERIAL::serial, [](const exvector &a) -> ex { return GiNaC::asin(a[0]); },
     [] { return d0 / call(B::sqrt, {num(1) - power(a0, 2)}); },
     "asin", nullptr, [](const double *x) { return std::asin(x[0]); }, nullptr, inside_unit_interval, nullptr,
     kPrincipal},
    {B::acos, "acos", 1, &GiNaC::acos_SERIAL::serial, [](const exvector &a) -> ex { return GiNaC::acos(a[0]); },
     [] { return -d0 / call(B::sqrt, {num(1) - power(a0, 2)}); },
     "acos", nullptr, [](const double *x) { return std::acos(x[0]); }, nullptr, inside_unit_interval, nullptr,
     kPrincipal},
    {B::atan, "atan", 1, &GiNaC::atan_SERIAL::serial, [](const exvector &a) -> ex { return GiNaC::atan(a[0]); },
     [] { return d0 / (num(1) + power(a0, 2)); },
     "atan", nullptr, [](const double *x) { return std::atan(x[0]); }, nullptr, everywhere, nullptr, kPrincipal},
    {B::sinh, "sinh", 1, &GiNaC::sinh_SERIAL::serial, [](const exvector &a) -> ex { return GiNaC::sinh(a[0]); },
     [] { return call(B::cosh, {a0}) * d0; },
     "sinh", nullptr, [](const double *x) { return std::sinh(x[0]); },
     [](const cln::cl_N *x) { return cln::sinh(as_float(x[0])); }, everywhere},
    {B::cosh, "cosh", 1, &GiNaC::cosh_SERIAL::serial, [](const exvector &a) -> ex { return GiNaC::cosh(a[0]); },
     [] { return call(B::sinh, {a0}) * d0; },
     "cosh", nullptr, [](const double *x) { return std::cosh(x[0]); },
     [](const cln::cl_N *x) { return cln::cosh(as_float(x[0])); }, everywhere},
    {B::tanh, "tanh", 1, &GiNaC::tanh_SERIAL::serial, [](const exvector &a) -> ex { return GiNaC::tanh(a[0]); },
     [] { return (num(1) - power(call(B::tanh, {a0}), 2)) * d0; },
     "tanh", nullptr, [](const double *x) { return std::tanh(x[0]); },
     [](const cln::cl_N *x) { return cln::tanh(as_float(x[0])); }, everywhere},
    {B::exp, "exp", 1, &GiNaC::exp_SERIAL::serial, [](const exvector &a) -> ex { return GiNaC::exp(a[0]); },
     [] { return call(B::exp, {a0}) * d0; },
     "exp", nullptr, [](const double *x) { return std::exp(x[0]); },
     [](const cln::cl_N *x) { return cln::exp(as_float(x[0])); }, everywhere},
    {B::log, "log", 1, &GiNaC::log_SERIAL::serial, [](const exvector &a) -> ex { return GiNaC::log(a[0]); },
     [] { return power(a0, -1) * d0; },
     "log", nullptr, [](const double *x) { return std::log(x[0]); }, nullptr, positive},
    // GiNaC builds sqrt(x) as the power x^(1/2), which its power rule differentiates; the
    // formula is the DAG's, where sqrt is a call
    {B::sqrt, "sqrt", 1, nullptr, [](const exvector &a) -> ex { return GiNaC::sqrt(a[0]); },
     [] { return num(1, 2) / call(B::sqrt, {a0}) * d0; },
     "sqrt", nullptr, [](const double *x) { return std::sqrt(x[0]); },
     [](const cln::cl_N *x) { return cln::sqrt(as_float(x[0])); }, positive},
    {B::abs, "abs", 1, &GiNaC::abs_SERIAL::serial, [](const exvector &a) -> ex { return real_abs(a[0]); },
     [] { return call(B::sign, {a0}) * d0; },
     "fabs", nullptr, [](const double *x) { return std::fabs(x[0]); }, nullptr, nonzero, kByCases},
    // piecewise constant: derivative zero wherever it is defined
    {B::sign, "sign", 1, &GiNaC::csgn_SERIAL::serial, [](const exvector &a) -> ex { return GiNaC::csgn(a[0]); },
     [] { return num(0); },
     "eom_sign",
     "/* sign(v): -1, 0 or 1 (the derivative of abs) */\n"
     "static {{real}} eom_sign({{real}} v) { return v > {{lit 0.0}} ? {{lit 1.0}} : (v < {{lit 0.0}} ? -{{lit 1.0}} : {{lit 0.0}}); }\n",
     [](const double *x) { return sign_of(x[0]); }, nullptr, nonzero, kByCases},
    {B::step, "step", 1, &GiNaC::step_SERIAL::serial, [](const exvector &a) -> ex { return GiNaC::step(a[0]); },
     [] { return num(0); },
     "eom_step",
     "/* Heaviside step, 1/2 at 0 (the derivative of min and max) */\n"
     "static {{real}} eom_step({{real}} v) { return v > {{lit 0.0}} ? {{lit 1.0}} : (v < {{lit 0.0}} ? {{lit 0.0}} : {{lit 0.5}}); }\n",
     [](const double *x) { return step_of(x[0]); }, nullptr, nonzero, kByCases},
    // atan2(y, x), the angle of the point (x, y); its branch cut is the axis x <= 0, y = 0
    {B::atan2, "atan2", 2, &GiNaC::atan2_SERIAL::serial, [](const exvector &a) -> ex { return GiNaC::atan2(a[0], a[1]); },
     [] { return (a1 * d0 - a0 * d1) / (power(a0, 2) + power(a1, 2)); },
     "atan2", nullptr, [](const double *x) { return std::atan2(x[0], x[1]); }, nullptr,
     [](const double *x) { return !(x[0] == 0 && x[1] <= 0); }, "jumps by 2 pi across its branch cut (y = 0, x < 0)"},
    // GiNaC's step(0) = 1/2 splits the derivative at a tie evenly
    {B::min, "min", 2, &eom_min_SERIAL::serial, [](const exvector &a) -> ex { return eom_min(a[0], a[1]); },
     [] { return call(B::step, {a1 - a0}) * d0 + call(B::step, {a0 - a1}) * d1; },
     "fmin", nullptr, [](const double *x) { return std::fmin(x[0], x[1]); }, nullptr, unequal, kByCases},
    {B::max, "max", 2, &eom_max_SERIAL::serial, [](const exvector &a) -> ex { return eom_max(a[0], a[1]); },
     [] { return call(B::step, {a0 - a1}) * d0 + call(B::step, {a1 - a0}) * d1; },
     "fmax", nullptr, [](const double *x) { return std::fmax(x[0], x[1]); }, nullptr, unequal, kByCases},
    // a0^a1 for a real a0 > 0 (derivative.cpp's power rule on GiNaC, a call in the DAG)
    {B::pow, "", 2, nullptr, [](const exvector &a) -> ex { return GiNaC::pow(a[0], a[1]); },
     [] { return call(B::pow, {a0, a1}) * (call(B::log, {a0}) * d1 + a1 / a0 * d0); },
     "pow", nullptr, [](const double *x) { return std::pow(x[0], x[1]); },
     // a float exponent: CLN's power by an exact rational p/q loses about log10(p) digits
     [](const cln::cl_N *x) { return cln::expt(as_float(x[0]), as_float(x[1])); }, positive},
    // stands for its argument (a sum in the DAG, with the group flag)
    {B::group, "", 1, &eom_group_SERIAL::serial, [](const exvector &a) -> ex { return eom_group(a[0]); },
     [] { return d0; },
     "", nullptr, [](const double *x) { return x[0]; }, nullptr, everywhere},
};
// clang-format on
constexpr size_t kCount = sizeof kTable / sizeof kTable[0];

constexpr bool in_order_of_builtin()
{
    for (size_t i = 0; i < kCount; ++i)
        if (static_cast<size_t>(kTable[i].id) != i) return false;
    return true;
}
static_assert(in_order_of_builtin(), "the table is in the order of Builtin");

}  // namespace

REGISTER_FUNCTION(eom_min, eval_func(extremum_eval<true>).evalf_func(extremum_evalf<true>).derivative_func(min_deriv).set_name("min"))
REGISTER_FUNCTION(eom_max, eval_func(extremum_eval<false>).evalf_func(extremum_evalf<false>).derivative_func(max_deriv).set_name("max"))
REGISTER_FUNCTION(eom_group, eval_func(group_eval).evalf_func(group_evalf).derivative_func(group_deriv).set_name("group"))

BuiltinTable builtin_functions() { return {kTable, kTable + kCount}; }

const BuiltinFunction &builtin(Builtin id) { return kTable[static_cast<size_t>(id)]; }

const BuiltinFunction *builtin_named(const std::string &name)
{
    const std::string_view wanted(name);  // compared by length first: most names are no function's
    for (const BuiltinFunction &f : kTable)
        if (!f.name.empty() && wanted == f.name) return &f;
    return nullptr;
}

const BuiltinFunction *builtin_of(const ex &e)
{
    if (!GiNaC::is_a<GiNaC::function>(e)) return nullptr;
    const unsigned serial = GiNaC::ex_to<GiNaC::function>(e).get_serial();
    for (const BuiltinFunction &f : kTable)
        if (f.ginac_serial != nullptr && *f.ginac_serial == serial) return &f;
    return nullptr;
}

const Formula &derivative_formula(const BuiltinFunction &f)
{
    static std::unique_ptr<const Formula> built[kCount];
    std::unique_ptr<const Formula> &slot = built[static_cast<size_t>(f.id)];
    if (!slot) slot = std::make_unique<const Formula>(f.derivative());
    return *slot;
}

namespace {

bool holds_symbol(const ex &e)
{
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
        if (GiNaC::is_a<GiNaC::symbol>(*it)) return true;
    return false;
}

bool holds_log(const ex &e)
{
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
        if (const BuiltinFunction *f = builtin_of(*it); f && f->id == Builtin::log) return true;
    return false;
}

// exp(c log B) = B^c, and sinh, cosh, tanh are sums and quotients of exp: of a log, a root.
bool exponential(const BuiltinFunction &f)
{
    return f.id == Builtin::exp || f.id == Builtin::sinh || f.id == Builtin::cosh || f.id == Builtin::tanh;
}

// The restricted part e is itself (why == nullptr: none, or not of `kinds`)
RestrictedPart restricted_node(const ex &e, unsigned kinds)
{
    const char *root = "takes the principal root (never negative)";
    if (const BuiltinFunction *f = builtin_of(e)) {
        if ((kinds & kRestrictPiecewise) && f->piecewise) return {std::string(f->name) + "()", f->piecewise, f, {}};
        if ((kinds & kRestrictPrincipal) && f->principal) return {std::string(f->name) + "()", f->principal, f, {}};
        if ((kinds & kRestrictRoots) && exponential(*f) && holds_log(e.op(0)) && holds_symbol(e))
            return {std::string(f->name) + "() of a log()",
                    "is a power of the log's argument (exp(c*log(B)) = B^c) and takes the principal root (never negative)", f, {}};
        return {};
    }
    if (!GiNaC::is_a<GiNaC::power>(e)) return {};
    const ex &n = e.op(1);
    const bool rational = GiNaC::is_a<GiNaC::numeric>(n) && GiNaC::ex_to<GiNaC::numeric>(n).is_rational();
    if (rational && GiNaC::ex_to<GiNaC::numeric>(n).is_integer()) return {};
    if (!holds_symbol(e)) return {};  // a number: sqrt(3) from cos(pi/6)
    if (rational && GiNaC::ex_to<GiNaC::numeric>(n).denom() == 2) {
        if (!(kinds & kRestrictSquareRoots)) return {};
        const bool sqrt = n.is_equal(GiNaC::numeric(1, 2)) || n.is_equal(GiNaC::numeric(-1, 2));
        return {sqrt ? "sqrt()" : "a power with a half-integer exponent", root, nullptr, e.op(0)};
    }
    if (!(kinds & kRestrictRoots)) return {};
    return {"a power with a non-integer exponent", root, nullptr, {}};
}

}  // namespace

RestrictedFilter arguments_holding(const GiNaC::exset &of)
{
    return [of](const ex &e) {
        for (size_t i = 0; i < e.nops(); ++i)
            for (const ex &x : of)
                if (e.op(i).has(x)) return true;
        return false;
    };
}

RestrictedPart restricted_function_in(const ex &e, unsigned kinds, const RestrictedFilter &counts)
{
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        RestrictedPart p = restricted_node(*it, kinds);
        if (p.why && (!counts || counts(*it))) return p;
    }
    return {};
}

std::vector<RestrictedPart> restricted_parts_in(const ex &e, unsigned kinds, const RestrictedFilter &counts)
{
    std::vector<RestrictedPart> parts;
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        RestrictedPart p = restricted_node(*it, kinds);
        if (!p.why || (counts && !counts(*it))) continue;
        bool seen = false;
        for (const RestrictedPart &q : parts)
            seen = seen || (p.base.is_zero() ? p.function == q.function && p.what == q.what : p.base.is_equal(q.base));
        if (!seen) parts.push_back(p);
    }
    return parts;
}

bool has_zero_derivative(const BuiltinFunction &f)
{
    const Formula &d = derivative_formula(f);
    return d.kind == Formula::Kind::Number && d.num == 0;
}

cln::cl_N as_float(const cln::cl_N &z)
{
    const bool exact = cln::instanceof(cln::realpart(z), cln::cl_RA_ring) && cln::instanceof(cln::imagpart(z), cln::cl_RA_ring);
    if (!exact) return z;
    return GiNaC::ex_to<GiNaC::numeric>(GiNaC::numeric(z).evalf()).to_cl_N();
}

cln::cl_N numeric_value(const ex &e)
{
    const ex r = e.evalf();
    if (!GiNaC::is_a<GiNaC::numeric>(r)) throw NoValue("no numeric value");
    return GiNaC::ex_to<GiNaC::numeric>(r).to_cl_N();
}

bool constant_as_double(const ex &e, double *out)
{
    struct DigitsGuard {
        long old = GiNaC::Digits;
        ~DigitsGuard() { GiNaC::Digits = old; }
    } guard;
    // a piecewise function jumps where its argument is zero, which no precision tells from tiny;
    // a large part is left to its folded operands, so that a chain of n constants costs O(n)
    size_t nodes = 0;
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (++nodes > kMaxFoldedNodes) return false;
        if (const BuiltinFunction *f = builtin_of(*it); f && f->piecewise) return false;
    }
    try {
        GiNaC::numeric previous;
        for (long digits = 40; digits <= 1280; digits *= 2) {
            GiNaC::Digits = digits;
            const ex r = e.evalf();
            if (!GiNaC::is_a<GiNaC::numeric>(r) || !GiNaC::ex_to<GiNaC::numeric>(r).is_real()) return false;
            const GiNaC::numeric v = GiNaC::ex_to<GiNaC::numeric>(r);
            // a 0 at two precisions may be a cancellation below both (1 - cos(1e-100))
            if (digits > 40 && !v.is_zero() && abs(v - previous) <= GiNaC::numeric(1, 10).power(25) * abs(v)) {
                const double d = v.to_double();
                if (!std::isfinite(d)) return false;
                *out = d;
                return true;
            }
            previous = v;
        }
    } catch (const std::exception &) {  // a pole met at this precision, an argument outside the domain
    }
    return false;
}

cln::cl_N precise_value(const BuiltinFunction &f, const cln::cl_N *args)
{
    if (f.precise != nullptr) return f.precise(args);
    exvector numbers;
    for (unsigned i = 0; i < f.arity; ++i) numbers.push_back(GiNaC::numeric(args[i]));
    return numeric_value(f.build(numbers));
}

ex formula_in_ginac(const Formula &f, const exvector &args, const exvector &derivatives)
{
    auto operand = [&](size_t i) { return formula_in_ginac(f.operands[i], args, derivatives); };
    switch (f.kind) {
    case Formula::Kind::Arg: return args[static_cast<size_t>(f.index)];
    case Formula::Kind::Derivative: return derivatives[static_cast<size_t>(f.index)];
    case Formula::Kind::Number: return GiNaC::numeric(f.num, f.den);
    case Formula::Kind::Power: return GiNaC::pow(operand(0), f.index);
    case Formula::Kind::Sum:
    case Formula::Kind::Product: {
        exvector v;
        for (size_t i = 0; i < f.operands.size(); ++i) v.push_back(operand(i));
        return f.kind == Formula::Kind::Sum ? ex(GiNaC::add(v)) : ex(GiNaC::mul(v));
    }
    case Formula::Kind::Call: {
        exvector v;
        for (size_t i = 0; i < f.operands.size(); ++i) v.push_back(operand(i));
        return builtin(f.fn).build(v);
    }
    }
    throw std::logic_error("formula_in_ginac: unknown kind");
}

}  // namespace eomgen
