#include "model/ode_model.h"
#include "model/operating_point.h"

#include "model/shared_declarations.h"

#include <map>

#include "symbolic/functions.h"
#include "symbolic/scope.h"

namespace eomgen {

namespace {

// x = [q; qdot] if the first half of the equations are exactly der(q_i) = qdot_i.
int second_order_split(const OdeSystem &m)
{
    size_t n = m.states.size();
    if (n == 0 || n % 2 != 0) return 0;
    size_t nq = n / 2;
    for (size_t i = 0; i < nq; ++i)
        if (!m.rhs[i].is_equal(m.states[i + nq].sym)) return 0;
    return static_cast<int>(nq);
}

}  // namespace

GiNaC::ex scalar_value(const GiNaC::ex &e, SourcePos pos, const std::string &what)
{
    if (!is_scalar(e)) throw SourceError(pos, what + " must be a scalar, not a " + shape_name(e));
    return e;
}

const Expr &first_use(const Expr &e, const Scope &scope, const std::function<bool(const GiNaC::ex &)> &uses)
{
    for (const auto &a : e.args)
        if (uses(scope.build(*a))) return first_use(*a, scope, uses);
    return e;
}

GiNaC::ex constant_value(const Expr &e, const Scope &scope, const std::string &name, GiNaC::ex *approx_out)
{
    auto has_symbol = [](const GiNaC::ex &v) {
        for (GiNaC::const_preorder_iterator it = v.preorder_begin(); it != v.preorder_end(); ++it)
            if (GiNaC::is_a<GiNaC::symbol>(*it)) return true;
        return false;
    };
    const std::string what = "constant '" + name + "' must be a number or an expression of numbers, pi and earlier constants";
    // the build approximates a value of numbers from its operands' approximations, the earlier
    // constants' included: no walk of a constant's whole definition per line
    GiNaC::ex approx;
    bool constant = false;
    GiNaC::ex v = scope.build(e, &approx, &constant);
    if (!is_scalar(v)) throw SourceError(e.pos, what + ", not a " + shape_name(v));
    if (!constant && has_symbol(v)) {
        const Expr &culprit = first_use(e, scope, has_symbol);
        const ScopeEntry *entry = culprit.kind == Expr::Kind::Name ? scope.find(culprit.text) : nullptr;
        throw SourceError(culprit.pos, what + (entry ? ": '" + culprit.text + "' is " + (entry->kind == "time" ? std::string("the time") : "a " + entry->kind) : std::string()));
    }
    if (!constant) approx = GiNaC::evalf(v);
    if (!GiNaC::is_a<GiNaC::numeric>(approx) || !GiNaC::ex_to<GiNaC::numeric>(approx).is_real())
        throw SourceError(e.pos, "constant '" + name + "' is not a real number");
    *approx_out = approx;
    return v;
}

void init_interface(SystemInterface &m, const ModelAst &ast)
{
    m.name = ast.name;
    m.description = ast.description;
    m.source_text = ast.source_text;
    m.pos = ast.pos;
}

OdeSystem build_ode_model(const ModelAst &ast)
{
    OdeSystem m;
    init_interface(m, ast);
    Scope scope;
    scope.declare("t", {}, "time", m.time);

    std::map<std::string, size_t> state_index;
    std::map<std::string, SourcePos> der_seen;
    std::vector<GiNaC::ex> rhs;
    std::vector<bool> has_rhs;
    SharedDeclarations shared(m, scope);

    for (const Decl &d : ast.decls) {
        const std::string &k = d.keyword;
        if (k == "operating_point") continue;  // resolve_operating_point, once the states are known
        if (d.values.size() > 1) throw SourceError(d.values[1]->pos, "'" + k + "' takes one value");
        if (SharedDeclarations::is_shared(k)) {
            shared.declare(d);
        } else if (k == "state") {
            Variable v{d.name, GiNaC::symbol(d.name), literal_value(*d.value, "the initial value of '" + d.name + "'"), d.name_pos, d.unit};
            scope.declare(d.name, d.name_pos, k, v.sym);
            state_index[d.name] = m.states.size();
            m.states.push_back(v);
            SharedDeclarations::check_state_count(m.states.size(), d.name_pos);
        } else if (k == "der") {
            auto it = state_index.find(d.name);
            if (it == state_index.end()) {
                const ScopeEntry *e = scope.find(d.name);
                throw SourceError(d.name_pos, e ? "der(" + d.name + "): '" + d.name + "' is a " + e->kind + ", not a state"
                                                : "der(" + d.name + "): unknown state '" + d.name + "'");
            }
            if (der_seen.count(d.name))
                throw SourceError(d.pos, "second equation for der(" + d.name + ") (first on line " +
                                             std::to_string(der_seen[d.name].line) + ")");
            der_seen[d.name] = d.pos;
            if (rhs.size() < m.states.size()) rhs.resize(m.states.size()), has_rhs.resize(m.states.size());
            rhs[it->second] = scalar_value(scope.build(*d.value), d.value->pos, "der(" + d.name + ")");
            has_rhs[it->second] = true;
        } else {
            throw SourceError(d.pos, "'" + k + "' belongs in a mechanical model (one with 'coordinate' declarations)");
        }
    }
    if (m.states.empty()) throw SourceError(ast.pos, "model '" + m.name + "' declares no state");
    rhs.resize(m.states.size());
    has_rhs.resize(m.states.size());
    for (size_t i = 0; i < m.states.size(); ++i)
        if (!has_rhs[i])
            throw SourceError(m.states[i].pos, "state '" + m.states[i].name + "' has no equation der(" +
                                                   m.states[i].name + ") = ...");
    m.rhs = rhs;
    m.nq = second_order_split(m);
    m.operating_point = resolve_operating_point(ast, m, scope);
    return m;
}

}  // namespace eomgen
