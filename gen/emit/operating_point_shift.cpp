#include "emit/operating_point_shift.h"

#include <stdexcept>
#include <unordered_map>

#include "lang/diagnostics.h"

namespace eomgen {

namespace {

// sin and cos of b + k pi/2 (k an integer) as +-sin(b) or +-cos(b): the shift by a point such as
// q = pi then leaves sin(q), whose value and derivatives at 0 fold.
struct QuarterTurns : GiNaC::map_function {
    GiNaC::ex operator()(const GiNaC::ex &e) override
    {
        const GiNaC::ex x = e.map(*this);
        using namespace GiNaC;  // is_ex_the_function names the function unqualified
        const bool is_sin = is_ex_the_function(x, sin), is_cos = is_ex_the_function(x, cos);
        if (!is_sin && !is_cos) return x;
        const GiNaC::ex arg = x.op(0).expand();
        const GiNaC::ex k = (arg.coeff(GiNaC::Pi, 1) * 2).expand();
        if (!GiNaC::is_a<GiNaC::numeric>(k) || !GiNaC::ex_to<GiNaC::numeric>(k).is_integer() || k.is_zero()) return x;
        const GiNaC::ex b = (arg - k * GiNaC::Pi / 2).expand();
        const long turns = GiNaC::mod(GiNaC::ex_to<GiNaC::numeric>(k), 4).to_long() + (is_cos ? 1 : 0);
        // sin(b + n pi/2), cos(b + n pi/2) = sin(b + (n + 1) pi/2)
        switch (turns % 4) {
        case 0: return GiNaC::sin(b);
        case 1: return GiNaC::cos(b);
        case 2: return -GiNaC::sin(b);
        default: return -GiNaC::cos(b);
        }
    }
};

}  // namespace

std::vector<GiNaC::ex> about_operating_point(const SystemInterface &m, const std::vector<GiNaC::ex> &v)
{
    GiNaC::exmap shift;
    for (size_t i = 0; i < m.states.size(); ++i) shift[m.states[i].sym] = m.operating_point->x[i] + m.states[i].sym;
    for (size_t i = 0; i < m.inputs.size(); ++i) shift[m.inputs[i].sym] = m.operating_point->u[i] + m.inputs[i].sym;
    std::vector<GiNaC::ex> out;
    QuarterTurns quarter_turns;
    for (const auto &e : v) out.push_back(quarter_turns(e.subs(shift, GiNaC::subs_options::no_pattern)));
    return out;
}

std::vector<Assignment> at_operating_point(EmissionDag &e, const SystemInterface &m, const std::vector<Assignment> &a)
{
    std::vector<int> vars = e.x;
    vars.insert(vars.end(), e.u.begin(), e.u.end());
    std::unordered_map<int, Scaled> memo;
    std::vector<Assignment> out;
    try {
        for (const auto &x : a) out.push_back({x.lhs, e.dag.with_zero(x.value, vars, memo, true)});
    } catch (const std::runtime_error &) {
        throw SourceError(m.operating_point->pos, "the equations of model " + m.name + " divide by zero at the operating point");
    } catch (const GiNaC::pole_error &p) {  // a call folded at the point: "log_eval(): log(0)"
        const std::string what = p.what(), at = "(): ";
        const size_t cut = what.find(at);
        throw SourceError(m.operating_point->pos, "the equations of model " + m.name + " have a pole at the operating point (" +
                                                      (cut == std::string::npos ? what : what.substr(cut + at.size())) + ")");
    }
    return out;
}

}  // namespace eomgen
