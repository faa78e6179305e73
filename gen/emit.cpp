#include "emit.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "c_printer.h"
#include "dag.h"
#include "templates.h"

namespace eomgen {

namespace {

std::string read_file(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read template " + path);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string upper(std::string s)
{
    for (char &c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

std::string c_string(const std::string &s)
{
    std::string out;
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out;
}

std::string join(const std::vector<std::string> &items, const std::string &sep)
{
    std::string s;
    for (size_t i = 0; i < items.size(); ++i) s += (i ? sep : "") + items[i];
    return s;
}

// Binds every model symbol to its C spelling inside the generated functions.
void bind_symbols(Dag &dag, const OdeSystem &m)
{
    dag.bind(m.time, "t");
    for (size_t i = 0; i < m.states.size(); ++i) dag.bind(m.states[i].sym, "x[" + std::to_string(i) + "]");
    for (size_t i = 0; i < m.inputs.size(); ++i) dag.bind(m.inputs[i].sym, "u[" + std::to_string(i) + "]");
    for (const auto &p : m.params) dag.bind(p.sym, "p->" + p.name);
}

struct Body {
    std::string code;
    long ops;
};

// One function: CSE over all its assignments together; zero entries are written explicitly.
Body function_body(const OdeSystem &m, const std::vector<std::pair<std::string, GiNaC::ex>> &entries,
                   std::set<std::string> &helpers)
{
    Dag dag;
    bind_symbols(dag, m);
    std::vector<Assignment> assigns;
    for (const auto &e : entries) assigns.push_back({e.first, dag.from_ginac(e.second)});
    FunctionBody b = print_function_body(dag, assigns);
    helpers.insert(b.helpers.begin(), b.helpers.end());
    return {b.code, b.operations};
}

std::string helper_code(const std::set<std::string> &helpers)
{
    std::string s;
    if (helpers.count("eom_sign"))
        s += "/* sign(v): -1, 0 or 1 (the derivative of abs) */\n"
             "static double eom_sign(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }\n";
    if (helpers.count("eom_step"))
        s += "/* Heaviside step, 1/2 at 0 (the derivative of min and max) */\n"
             "static double eom_step(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? 0.0 : 0.5); }\n";
    return s;
}

}  // namespace

Templates load_templates(const std::string &dir)
{
    Templates t;
    t.model_h = read_file(dir + "/model.h.in");
    t.model_c = read_file(dir + "/model.c.in");
    t.registry_c = read_file(dir + "/registry.c.in");
    t.digest_input = t.model_h + '\0' + t.model_c + '\0' + t.registry_c;
    return t;
}

EmittedModel emit_model(const OdeSystem &m, const OdeJacobians &jac, const Templates &tpl)
{
    const size_t nx = m.states.size(), nu = m.inputs.size();
    std::vector<std::pair<std::string, GiNaC::ex>> rhs, jx, ju, outs;
    for (size_t i = 0; i < nx; ++i) rhs.push_back({"xdot[" + std::to_string(i) + "]", m.rhs[i]});
    for (size_t i = 0; i < jac.jac_x.size(); ++i) jx.push_back({"J[" + std::to_string(i) + "]", jac.jac_x[i]});
    for (size_t i = 0; i < jac.jac_u.size(); ++i) ju.push_back({"B[" + std::to_string(i) + "]", jac.jac_u[i]});
    for (size_t k = 0; k < m.outputs.size(); ++k) outs.push_back({"y[" + std::to_string(k) + "]", m.outputs[k].value});

    std::set<std::string> helpers;
    Body b_rhs = function_body(m, rhs, helpers), b_jx = function_body(m, jx, helpers),
         b_ju = function_body(m, ju, helpers), b_out = function_body(m, outs, helpers);

    std::vector<std::string> state_names, input_names, param_names, output_names, x0, u0, fields, defaults,
        offsets, state_map, input_map;
    for (size_t i = 0; i < nx; ++i) {
        state_names.push_back("\"" + m.states[i].name + "\"");
        x0.push_back(c_double_literal(m.states[i].value.to_double()));
        state_map.push_back("x[" + std::to_string(i) + "] " + m.states[i].name);
    }
    for (size_t i = 0; i < nu; ++i) {
        input_names.push_back("\"" + m.inputs[i].name + "\"");
        u0.push_back(c_double_literal(m.inputs[i].value.to_double()));
        input_map.push_back("u[" + std::to_string(i) + "] " + m.inputs[i].name);
    }
    for (const auto &p : m.params) {
        param_names.push_back("\"" + p.name + "\"");
        fields.push_back("    double " + p.name + ";");
        defaults.push_back("    p->" + p.name + " = " + c_double_literal(p.value.to_double()) + ";");
        offsets.push_back("offsetof(" + m.name + "_params, " + p.name + ")");
    }
    if (m.params.empty()) {
        fields.push_back("    char unused; /* C99 has no empty structs */");
        defaults.push_back("    p->unused = 0;");
    }
    for (const auto &o : m.outputs) output_names.push_back("\"" + o.name + "\"");
    std::vector<std::string> state_list, input_list, output_list;
    for (const auto &s : m.states) state_list.push_back(s.name);
    for (const auto &s : m.inputs) input_list.push_back(s.name);
    for (const auto &s : m.outputs) output_list.push_back(s.name);

    TemplateValues v;
    v["MODEL"] = m.name;
    v["UPPER"] = upper(m.name);
    v["GUARD"] = "EOMGEN_" + upper(m.name) + "_H";
    v["DESCRIPTION"] = m.description;
    v["DESCRIPTION_C"] = c_string(m.description);
    v["NX"] = std::to_string(nx);
    v["NU"] = std::to_string(nu);
    v["NP"] = std::to_string(m.params.size());
    v["NY"] = std::to_string(m.outputs.size());
    v["NQ"] = std::to_string(m.nq);
    v["NU_NONZERO"] = nu ? "1" : "";
    v["NP_NONZERO"] = m.params.empty() ? "" : "1";
    v["NY_NONZERO"] = m.outputs.empty() ? "" : "1";
    v["STATE_LIST"] = join(state_list, ", ");
    v["INPUT_LIST"] = join(input_list, ", ");
    v["OUTPUT_LIST"] = join(output_list, ", ");
    v["STATE_MAP"] = join(state_map, ", ");
    v["INPUT_MAP"] = nu ? join(input_map, ", ") : "(none)";
    v["PARAM_FIELDS"] = join(fields, "\n");
    v["DEFAULT_PARAMS"] = join(defaults, "\n");
    v["X0"] = join(x0, ", ");
    v["U0"] = join(u0, ", ");
    v["STATE_NAMES"] = join(state_names, ", ");
    v["INPUT_NAMES"] = join(input_names, ", ");
    v["PARAM_NAMES"] = join(param_names, ", ");
    v["OUTPUT_NAMES"] = join(output_names, ", ");
    v["PARAM_OFFSETS"] = join(offsets, ", ");
    v["PARAM_OFFSETS_REF"] = m.params.empty() ? "NULL" : m.name + "_param_offsets";
    v["U0_REF"] = nu ? m.name + "_u0" : "NULL";
    v["INPUT_NAMES_REF"] = nu ? m.name + "_input_names" : "NULL";
    v["PARAM_NAMES_REF"] = m.params.empty() ? "NULL" : m.name + "_param_names";
    v["OUTPUT_NAMES_REF"] = m.outputs.empty() ? "NULL" : m.name + "_output_names";
    v["RHS_BODY"] = b_rhs.code;
    v["JAC_X_BODY"] = b_jx.code;
    v["JAC_U_BODY"] = b_ju.code;
    v["OUTPUTS_BODY"] = b_out.code;
    v["RHS_OPS"] = std::to_string(b_rhs.ops);
    v["JAC_X_OPS"] = std::to_string(b_jx.ops);
    v["JAC_U_OPS"] = std::to_string(b_ju.ops);
    v["OUTPUTS_OPS"] = std::to_string(b_out.ops);
    v["HELPERS"] = helper_code(helpers);

    EmittedModel out;
    out.name = m.name;
    out.files[m.name + ".h"] = fill_template("model.h.in", tpl.model_h, v);
    out.files[m.name + ".c"] = fill_template("model.c.in", tpl.model_c, v);
    out.stats = {{"rhs", b_rhs.ops}, {"jac_x", b_jx.ops}, {"jac_u", b_ju.ops}, {"outputs", b_out.ops}};
    return out;
}

std::string emit_registry(const std::vector<std::string> &names, const Templates &tpl)
{
    std::vector<std::string> externs, entries;
    for (const auto &n : names) {
        externs.push_back("extern const eom_model " + n + "_model;");
        entries.push_back("    &" + n + "_model,");
    }
    TemplateValues v;
    v["EXTERNS"] = join(externs, "\n");
    v["ENTRIES"] = join(entries, "\n");
    v["COUNT"] = std::to_string(names.size());
    return fill_template("registry.c.in", tpl.registry_c, v);
}

}  // namespace eomgen
