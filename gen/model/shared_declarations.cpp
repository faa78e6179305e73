#include "model/shared_declarations.h"

#include "lang/budget.h"

namespace eomgen {

bool SharedDeclarations::is_shared(const std::string &k)
{
    return k == "parameter" || k == "input" || k == "constant" || k == "let" || k == "output";
}

void SharedDeclarations::check_state_count(size_t states, const SourcePos &at)
{
    if (states > kMaxStates)
        throw SourceError(at, "more than " + std::to_string(kMaxStates) +
                                  " states: a model's state Jacobian is dense, its cost grows with the square of the states");
}

void SharedDeclarations::declare(const Decl &d)
{
    const std::string &k = d.keyword;
    if (k == "parameter" || k == "input") {
        Variable v{d.name, GiNaC::symbol(d.name), literal_value(*d.value, "the default value of '" + d.name + "'"), d.name_pos, d.unit};
        scope_.declare(d.name, d.name_pos, k, v.sym);
        if (k == "input" && m_.inputs.size() == kMaxInputs)
            throw SourceError(d.name_pos, "more than " + std::to_string(kMaxInputs) +
                                              " inputs: a model's input Jacobian is dense, its cost grows with states times inputs");
        (k == "input" ? m_.inputs : m_.params).push_back(v);
    } else if (k == "constant") {
        GiNaC::ex approx;
        const GiNaC::ex value = constant_value(*d.value, scope_, d.name, &approx);
        scope_.declare_constant(d.name, d.name_pos, value, approx);
    } else if (k == "let") {
        scope_.declare(d.name, d.name_pos, k, scope_.build(*d.value));
    } else if (k == "output") {
        // outputs have names of their own: they may reuse a let's, no other, and not each other's
        if (output_names_.count(d.name)) throw SourceError(d.name_pos, "output '" + d.name + "' is defined twice");
        const ScopeEntry *e = scope_.find(d.name);
        if (e && e->kind != "let") throw SourceError(d.name_pos, "output '" + d.name + "' has the name of a " + e->kind);
        output_names_.insert(d.name);
        m_.outputs.push_back({d.name, scalar_value(scope_.build(*d.value), d.value->pos, "output " + d.name), d.unit});
    }
}

}  // namespace eomgen
