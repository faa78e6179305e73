#include "functions.h"

#include <map>

namespace eomgen {

using GiNaC::ex;

namespace {

ex min_eval(const ex &a, const ex &b)
{
    if (GiNaC::is_a<GiNaC::numeric>(a) && GiNaC::is_a<GiNaC::numeric>(b) && a.info(GiNaC::info_flags::real) &&
        b.info(GiNaC::info_flags::real))
        return GiNaC::ex_to<GiNaC::numeric>(a) < GiNaC::ex_to<GiNaC::numeric>(b) ? a : b;
    if (a.is_equal(b)) return a;
    return eom_min(a, b).hold();
}
ex max_eval(const ex &a, const ex &b)
{
    if (GiNaC::is_a<GiNaC::numeric>(a) && GiNaC::is_a<GiNaC::numeric>(b) && a.info(GiNaC::info_flags::real) &&
        b.info(GiNaC::info_flags::real))
        return GiNaC::ex_to<GiNaC::numeric>(a) < GiNaC::ex_to<GiNaC::numeric>(b) ? b : a;
    if (a.is_equal(b)) return a;
    return eom_max(a, b).hold();
}
ex min_evalf(const ex &a, const ex &b) { return min_eval(a.evalf(), b.evalf()); }
ex max_evalf(const ex &a, const ex &b) { return max_eval(a.evalf(), b.evalf()); }
// d min(a,b)/da = step(b - a); GiNaC's step(0) = 1/2 splits the tie evenly.
ex min_deriv(const ex &a, const ex &b, unsigned i) { return i == 0 ? GiNaC::step(b - a) : GiNaC::step(a - b); }
ex max_deriv(const ex &a, const ex &b, unsigned i) { return i == 0 ? GiNaC::step(a - b) : GiNaC::step(b - a); }

using Builder = ex (*)(const std::vector<ex> &);
struct Entry {
    size_t arity;
    Builder build;
};

const std::map<std::string, Entry> &table()
{
    static const std::map<std::string, Entry> t = {
        {"sin", {1, [](const std::vector<ex> &a) -> ex { return GiNaC::sin(a[0]); }}},
        {"cos", {1, [](const std::vector<ex> &a) -> ex { return GiNaC::cos(a[0]); }}},
        {"tan", {1, [](const std::vector<ex> &a) -> ex { return GiNaC::tan(a[0]); }}},
        {"asin", {1, [](const std::vector<ex> &a) -> ex { return GiNaC::asin(a[0]); }}},
        {"acos", {1, [](const std::vector<ex> &a) -> ex { return GiNaC::acos(a[0]); }}},
        {"atan", {1, [](const std::vector<ex> &a) -> ex { return GiNaC::atan(a[0]); }}},
        {"atan2", {2, [](const std::vector<ex> &a) -> ex { return GiNaC::atan2(a[0], a[1]); }}},
        {"sinh", {1, [](const std::vector<ex> &a) -> ex { return GiNaC::sinh(a[0]); }}},
        {"cosh", {1, [](const std::vector<ex> &a) -> ex { return GiNaC::cosh(a[0]); }}},
        {"tanh", {1, [](const std::vector<ex> &a) -> ex { return GiNaC::tanh(a[0]); }}},
        {"exp", {1, [](const std::vector<ex> &a) -> ex { return GiNaC::exp(a[0]); }}},
        {"log", {1, [](const std::vector<ex> &a) -> ex { return GiNaC::log(a[0]); }}},
        {"sqrt", {1, [](const std::vector<ex> &a) -> ex { return GiNaC::sqrt(a[0]); }}},
        {"abs", {1, [](const std::vector<ex> &a) -> ex { return GiNaC::abs(a[0]); }}},
        {"sign", {1, [](const std::vector<ex> &a) -> ex { return GiNaC::csgn(a[0]); }}},
        {"step", {1, [](const std::vector<ex> &a) -> ex { return GiNaC::step(a[0]); }}},
        {"min", {2, [](const std::vector<ex> &a) -> ex { return eom_min(a[0], a[1]); }}},
        {"max", {2, [](const std::vector<ex> &a) -> ex { return eom_max(a[0], a[1]); }}},
    };
    return t;
}

}  // namespace

REGISTER_FUNCTION(eom_min, eval_func(min_eval).evalf_func(min_evalf).derivative_func(min_deriv).set_name("min"))
REGISTER_FUNCTION(eom_max, eval_func(max_eval).evalf_func(max_evalf).derivative_func(max_deriv).set_name("max"))

bool is_language_function(const std::string &name, size_t *arity)
{
    auto it = table().find(name);
    if (it == table().end()) return false;
    *arity = it->second.arity;
    return true;
}

ex apply_language_function(const std::string &name, const std::vector<ex> &args)
{
    return table().at(name).build(args);
}

std::string language_function_list()
{
    std::string s;
    for (const auto &kv : table()) s += (s.empty() ? "" : " ") + kv.first;
    return s;
}

}  // namespace eomgen
