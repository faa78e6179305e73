#include "model/operating_point.h"

#include <map>

#include "lang/diagnostics.h"

namespace eomgen {

namespace {

// Whether v has a symbol that is not a parameter
bool has_non_parameter(const GiNaC::ex &v, const SystemInterface &m)
{
    for (GiNaC::const_preorder_iterator it = v.preorder_begin(); it != v.preorder_end(); ++it) {
        if (!GiNaC::is_a<GiNaC::symbol>(*it)) continue;
        bool param = false;
        for (const auto &p : m.params) param = param || GiNaC::ex(p.sym).is_equal(*it);
        if (!param) return true;
    }
    return false;
}

// The first line of text that starts with keyword, without its indentation and line end
std::string line_text(const std::string &text, const std::string &keyword)
{
    size_t begin = 0;
    while (begin < text.size()) {
        size_t end = text.find('\n', begin);
        if (end == std::string::npos) end = text.size();
        const size_t first = text.find_first_not_of(" \t", begin);
        if (first < end && text.compare(first, keyword.size(), keyword) == 0) {
            size_t last = text.find_last_not_of(" \t\r", end - 1);
            return text.substr(first, last + 1 - first);
        }
        begin = end + 1;
    }
    return keyword;
}

}  // namespace

std::optional<ModelOperatingPoint> resolve_operating_point(const ModelAst &ast, const SystemInterface &m, const Scope &scope)
{
    const Decl *line = nullptr;
    for (const Decl &d : ast.decls) {
        if (d.keyword != "operating_point") continue;
        if (line) throw SourceError(d.pos, "operating_point is given twice (first on line " + std::to_string(line->pos.line) + ")");
        line = &d;
    }
    if (!line) return std::nullopt;
    const Decl &d = *line;
    if (d.values.empty())  // `operating_point equilibrium`
        throw SourceError(d.name_pos, "operating_point equilibrium is not supported: the equilibrium is found by Newton's "
                                      "method at numbers, and the emitted linearization is a function of the parameters; "
                                      "write the point (operating_point q = ...), or use eomgen linearize --equilibrium");
    ModelOperatingPoint op;
    op.pos = d.pos;
    op.text = line_text(ast.source_text, "operating_point");
    for (const auto &v : m.states) op.x.push_back(v.value);
    for (const auto &v : m.inputs) op.u.push_back(v.value);
    std::map<std::string, SourcePos> seen;
    for (size_t i = 0; i < d.names.size(); ++i) {
        const std::string &name = d.names[i];
        const SourcePos at = d.name_positions[i];
        if (seen.count(name))
            throw SourceError(at, "operating_point: '" + name + "' is given twice (first at column " + std::to_string(seen[name].col) + ")");
        seen[name] = at;
        GiNaC::ex *slot = nullptr;
        for (size_t k = 0; k < m.states.size(); ++k)
            if (m.states[k].name == name) slot = &op.x[k];
        for (size_t k = 0; k < m.inputs.size(); ++k)
            if (m.inputs[k].name == name) slot = &op.u[k];
        if (!slot) {
            const ScopeEntry *e = scope.find(name);
            throw SourceError(at, "operating_point: '" + name + "' is " + (e ? "a " + e->kind : std::string("unknown")) +
                                      ", not a state or an input");
        }
        const Expr &value = *d.values[i];
        GiNaC::ex v = scalar_value(scope.build(value), value.pos, "the operating point's " + name);
        auto bad = [&](const GiNaC::ex &e) { return has_non_parameter(e, m); };
        if (bad(v)) {
            const Expr &culprit = first_use(value, scope, bad);
            const ScopeEntry *e = culprit.kind == Expr::Kind::Name ? scope.find(culprit.text) : nullptr;
            throw SourceError(culprit.pos, "operating_point " + name + ": the value may use parameters, constants and numbers" +
                                               (e ? std::string(", not the ") + (e->kind == "time" ? "time" : e->kind) + " '" +
                                                        culprit.text + "'"
                                                  : std::string()));
        }
        *slot = v;
    }
    return op;
}

}  // namespace eomgen
