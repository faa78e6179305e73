#include "check/parameter_signs.h"

#include "symbolic/builtin_functions.h"

namespace eomgen {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

// What the form of e shows on the orthant: analytic (finite and differentiable everywhere on
// it), and then which signs it keeps (>= 0, > 0, <= 0, < 0).
struct Sign {
    bool analytic = false;
    bool ge0 = false, gt0 = false, le0 = false, lt0 = false;
};

Sign positive() { return {true, true, true, false, false}; }
Sign negative() { return {true, false, false, true, true}; }
Sign any_sign() { return {true, false, false, false, false}; }
Sign of_direction(int direction, bool strict)
{
    Sign s = any_sign();
    if (direction > 0) s.ge0 = true, s.gt0 = strict;
    else s.le0 = true, s.lt0 = strict;
    return s;
}

Sign sign_of(const ex &e, const ParameterSigns &signs);

Sign sum_sign(const ex &e, const ParameterSigns &signs)
{
    Sign s{true, true, false, true, false};
    for (size_t i = 0; i < e.nops(); ++i) {
        const Sign t = sign_of(e.op(i), signs);
        if (!t.analytic) return {};
        s.ge0 = s.ge0 && t.ge0, s.le0 = s.le0 && t.le0;
        s.gt0 = s.gt0 || t.gt0, s.lt0 = s.lt0 || t.lt0;
    }
    s.gt0 = s.gt0 && s.ge0, s.lt0 = s.lt0 && s.le0;
    return s;
}

Sign product_sign(const ex &e, const ParameterSigns &signs)
{
    int direction = 1;
    bool strict = true, known = true;
    for (size_t i = 0; i < e.nops(); ++i) {
        const Sign t = sign_of(e.op(i), signs);
        if (!t.analytic) return {};
        if (t.ge0 && t.le0) return {true, true, false, true, false};  // a factor zero
        if (t.lt0 || (t.le0 && !t.ge0)) direction = -direction;
        if (!t.ge0 && !t.le0) known = false;
        strict = strict && (t.gt0 || t.lt0);
    }
    return known ? of_direction(direction, strict) : any_sign();
}

Sign power_sign(const ex &e, const ParameterSigns &signs)
{
    const Sign b = sign_of(e.op(0), signs);
    if (!b.analytic) return {};
    const bool nonzero = b.gt0 || b.lt0;
    if (is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_integer()) {
        const numeric &n = ex_to<numeric>(e.op(1));
        if (n.is_negative() && !nonzero) return {};  // a pole where the base is zero
        if (n.is_even()) return of_direction(1, nonzero);
        if (!b.ge0 && !b.le0) return any_sign();
        return of_direction(b.ge0 ? 1 : -1, nonzero);
    }
    if (!b.gt0 || !sign_of(e.op(1), signs).analytic) return {};  // exp(x log b): b > 0
    return positive();
}

Sign function_sign(const ex &e, const ParameterSigns &signs)
{
    const BuiltinFunction *f = builtin_of(e);
    if (!f || f->arity != 1) return {};
    const Sign a = sign_of(e.op(0), signs);
    if (!a.analytic) return {};
    switch (f->id) {
    case Builtin::exp:
    case Builtin::cosh: return positive();
    case Builtin::group: return a;
    case Builtin::sin:
    case Builtin::cos:
    case Builtin::sinh:
    case Builtin::tanh:
    case Builtin::atan: return any_sign();
    case Builtin::log: return a.gt0 ? any_sign() : Sign{};
    default: return {};
    }
}

Sign sign_of(const ex &e, const ParameterSigns &signs)
{
    if (is_a<numeric>(e)) {
        const numeric &n = ex_to<numeric>(e);
        if (!n.is_real()) return {};
        if (n.is_zero()) return {true, true, false, true, false};
        return n.is_positive() ? positive() : negative();
    }
    if (is_a<GiNaC::symbol>(e)) {
        const auto it = signs.find(e);
        if (it == signs.end()) return {};
        return it->second > 0 ? positive() : it->second < 0 ? negative() : any_sign();
    }
    if (is_a<GiNaC::constant>(e)) return e.is_equal(GiNaC::Pi) ? positive() : Sign{};
    if (is_a<GiNaC::add>(e)) return sum_sign(e, signs);
    if (is_a<GiNaC::mul>(e)) return product_sign(e, signs);
    if (is_a<GiNaC::power>(e)) return power_sign(e, signs);
    if (is_a<GiNaC::function>(e)) return function_sign(e, signs);
    return {};
}

}  // namespace

bool positive_on_orthant(const ex &e, const ParameterSigns &signs)
{
    const Sign s = sign_of(e, signs);
    return s.analytic && s.gt0;
}

}  // namespace eomgen
