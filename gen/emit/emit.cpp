#include "emit/emit.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "emit/articulated.h"
#include "emit/articulated_jacobian.h"
#include "emit/articulated_loops.h"
#include "emit/c_printer.h"
#include "ir/dag.h"
#include "ir/dag_jacobians.h"
#include "emit/emission_dag.h"
#include "emit/function_splitter.h"
#include "emit/ldlt.h"
#include "emit/line_wrap.h"
#include "emit/operating_point_shift.h"
#include "model/units.h"
#include "emit/spelling.h"
#include "emit/templates.h"
#include "model/skeleton.h"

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

// The contents of a C string literal spelling s: quotes and backslashes escaped, and the second
// '?' of every "??" escaped so that no trigraph forms (C99 reads "??=" as '#').
std::string c_string(const std::string &s)
{
    std::string out;
    for (size_t i = 0; i < s.size(); ++i) {
        const char c = s[i];
        if (c == '"' || c == '\\' || (c == '?' && i > 0 && s[i - 1] == '?')) out += '\\';
        out += c;
    }
    return out;
}

// Text for the inside of a C block comment: "*/" and "/*" are broken by a space, trigraphs by a
// space ("??/" is a backslash), and a control character (the lexer admits none in a description,
// but a file name may hold one) becomes '?'.
std::string c_comment_text(const std::string &s)
{
    std::string out;
    for (size_t i = 0; i < s.size(); ++i) {
        const char c = s[i];
        const unsigned char u = static_cast<unsigned char>(c);
        out += (u < 0x20 && c != '\t') || u == 0x7f ? '?' : c;
        const char n = i + 1 < s.size() ? s[i + 1] : '\0';
        if ((c == '*' && n == '/') || (c == '/' && n == '*') || (c == '?' && n == '?')) out += ' ';
    }
    return out;
}

std::string join(const std::vector<std::string> &items, const std::string &sep)
{
    std::string s;
    for (size_t i = 0; i < items.size(); ++i) s += (i ? sep : "") + items[i];
    return s;
}

using Entries = std::vector<std::pair<std::string, GiNaC::ex>>;

using Blocks = std::vector<const InverseBlock *>;

// One function: CSE over all its sections together; zero entries are written explicitly. The W of
// `blocks` read the function's array W (the kinematic solve's result).
Body function_body(const SystemInterface &m, const std::vector<Entries> &sections, std::set<std::string> &helpers,
                   const PrintContext &ctx, const Blocks &blocks = {})
{
    Dag dag;
    bind_symbols(dag, m);
    bind_inverse_blocks(dag, blocks);
    std::vector<std::vector<Assignment>> assigns;
    for (const auto &sec : sections) {
        assigns.emplace_back();
        for (const auto &e : sec) assigns.back().push_back({e.first, dag.from_ginac(e.second)});
    }
    SectionedBody b = print_function_sections(dag, assigns, ctx);
    helpers.insert(b.helpers.begin(), b.helpers.end());
    return {b.code, b.operations, b.temporaries};
}

// templates/piece.c.in (piece_template, in the model's real type) filled: the static function
// `name` with the comment `comment` and the body `body`, whose parameters are t, x, u, p, then W
// where with_W (the kinematic solve's result), then `params`; `voids` casts the params to void.
std::string fill_piece(const TemplateValues &v, const std::string &piece_template, const std::string &name, const std::string &comment,
                       const std::string &body, bool with_W, const std::string &params, const std::string &voids)
{
    TemplateValues pv = v;
    pv["PIECE_NAME"] = name;
    pv["PIECE_COMMENT"] = comment;
    pv["PIECE_BODY"] = body;
    pv["PIECE_W_PARAM"] = with_W ? v.at("W_PARAM") : "";
    pv["PIECE_W_VOID"] = with_W ? v.at("W_VOID") : "";
    pv["PIECE_PARAMS"] = params;
    pv["PIECE_VOIDS"] = voids;
    return fill_template("piece.c.in", piece_template, pv);
}

// The body of <model>_<fn>, which writes its outputs through the pointer parameters `params`
// (passed the arguments `args`, by default the same names), in sections (c_printer.h): as printed
// where it has at most max_operations, else a workspace w and, per section, the calls of its piece
// functions <model>_<fn>_piece<k>, whose definitions (piece_template filled) are appended to
// v["SPLIT_PIECES"]. The pieces read W where with_W (the kinematic solve's result);
// always_pieces: piece functions even where the function is short (the caller's body has
// temporaries of its own); what: the pieces' comment says what the function computes. temps
// counts the workspace and the temporaries of the largest piece, the stack the function needs
// beside its own arrays.
Body split_sections_body(TemplateValues &v, const std::string &piece_template, long max_operations, Dag &dag,
                         const std::vector<std::vector<Assignment>> &sections, const std::string &fn,
                         const std::vector<std::string> &params, bool with_W, std::set<std::string> &helpers, const PrintContext &ctx,
                         std::vector<std::string> args = {}, bool always_pieces = false, const std::string &what = "")
{
    const SplitFunction split = split_function(dag, sections, ctx, max_operations);
    helpers.insert(split.helpers.begin(), split.helpers.end());
    if (!split.cut && !always_pieces) {
        Body b{{}, split.operations, split.pieces[0].temporaries};
        for (const SplitPiece &piece : split.pieces) b.code.push_back(piece.code);
        return b;
    }
    if (args.empty()) args = params;
    std::string decls = ctx.type() + " *w", call = "w", voids = " (void)w;";
    for (size_t k = 0; k < params.size(); ++k)
        decls += ", " + ctx.type() + " *" + params[k], call += ", " + args[k], voids += " (void)" + params[k] + ";";
    const std::string w_arg = with_W ? ", W" : "";
    std::vector<std::string> code(sections.size());
    code[0] = "    " + ctx.type() + " w[" + std::to_string(std::max(1L, split.workspace)) + "];\n";
    long temps = 0;
    for (size_t k = 0; k < split.pieces.size(); ++k) {
        const SplitPiece &piece = split.pieces[k];
        const std::string name = v["MODEL"] + "_" + fn + "_piece" + std::to_string(k);
        const std::string comment = "part " + std::to_string(k + 1) + " of " + std::to_string(split.pieces.size()) + " of " + v["MODEL"] +
                                    "_" + fn + (what.empty() ? "" : ", " + what) + " (values for later parts in w); " +
                                    std::to_string(piece.operations) + " operations";
        v["SPLIT_PIECES"] += fill_piece(v, piece_template, name, comment, piece.code, with_W, decls, voids) + "\n";
        code[split.section[k]] += "    " + name + "(t, x, u, p" + w_arg + ", " + call + ");\n";
        temps = std::max(temps, piece.temporaries);
    }
    return {code, split.operations, temps + split.workspace};
}

// split_sections_body of a function of one section.
Body split_body(TemplateValues &v, const std::string &piece_template, long max_operations, Dag &dag, const std::vector<Assignment> &outputs,
                const std::string &fn, const std::vector<std::string> &params, bool with_W, std::set<std::string> &helpers,
                const PrintContext &ctx, std::vector<std::string> args = {}, bool always_pieces = false, const std::string &what = "")
{
    return split_sections_body(v, piece_template, max_operations, dag, {outputs}, fn, params, with_W, helpers, ctx, std::move(args),
                               always_pieces, what);
}

// function_body of one section, in pieces where it is long (split_body).
Body split_function_body(TemplateValues &v, EmittedModel &out, const SystemInterface &m, const Entries &entries, const std::string &fn,
                         const std::vector<std::string> &params, std::set<std::string> &helpers, const PrintContext &ctx,
                         const Blocks &blocks = {})
{
    Dag dag;
    bind_symbols(dag, m);
    bind_inverse_blocks(dag, blocks);
    std::vector<Assignment> assigns;
    for (const auto &e : entries) assigns.push_back({e.first, dag.from_ginac(e.second)});
    return split_body(v, out.piece_template, out.piece_operations, dag, assigns, fn, params, !blocks.empty(), helpers, ctx);
}

Entries indexed(const std::string &array, const std::vector<GiNaC::ex> &values)
{
    Entries e;
    for (size_t i = 0; i < values.size(); ++i) e.push_back({array + "[" + std::to_string(i) + "]", values[i]});
    return e;
}

std::string helper_code(const std::set<std::string> &helpers, const PrintContext &ctx)
{
    std::string s;
    for (const BuiltinFunction &f : builtin_functions())
        if (f.c_helper != nullptr && helpers.count(std::string(f.c_name))) s += ctx.instantiate(f.c_helper);
    return s;
}

}  // namespace

Templates load_templates(const std::string &dir)
{
    Templates t;
    t.model_h = read_file(dir + "/model.h.in");
    t.model_c = read_file(dir + "/model.c.in");
    t.registry_c = read_file(dir + "/registry.c.in");
    t.piece_c = read_file(dir + "/piece.c.in");
    t.digest_input = t.model_h + '\0' + t.model_c + '\0' + t.registry_c + '\0' + t.piece_c;
    return t;
}

namespace {

// The units tables (as written, "" where none) and the energy and length units, which are J and
// m when every parameter and state is in coherent SI units (model/units.h), else "".
void unit_values(TemplateValues &v, const SystemInterface &m)
{
    auto table = [](const auto &list) {
        std::vector<std::string> out;
        for (const auto &e : list) out.push_back("\"" + e.unit + "\"");
        return join(out, ", ");
    };
    v["STATE_UNITS"] = table(m.states);
    v["INPUT_UNITS"] = table(m.inputs);
    v["PARAM_UNITS"] = table(m.params);
    v["OUTPUT_UNITS"] = table(m.outputs);
    v["INPUT_UNITS_REF"] = m.inputs.empty() ? "NULL" : m.name + "_input_units";
    v["PARAM_UNITS_REF"] = m.params.empty() ? "NULL" : m.name + "_param_units";
    v["OUTPUT_UNITS_REF"] = m.outputs.empty() ? "NULL" : m.name + "_output_units";
    const bool si = all_coherent_si(m);
    v["ENERGY_UNIT"] = si ? "J" : "";
    v["LENGTH_UNIT"] = si ? "m" : "";
}

// Names, defaults and layout shared by every kind of model.
TemplateValues interface_values(const SystemInterface &m, const PrintContext &ctx)
{
    const size_t nx = m.states.size(), nu = m.inputs.size();
    std::vector<std::string> state_names, input_names, param_names, output_names, x0, u0, fields, defaults,
        offsets, state_map, input_map, state_list, input_list, output_list;
    for (size_t i = 0; i < nx; ++i) {
        state_names.push_back("\"" + m.states[i].name + "\"");
        x0.push_back(ctx.literal(m.states[i].value.to_double()));
        state_map.push_back("x[" + std::to_string(i) + "] " + m.states[i].name);
        state_list.push_back(m.states[i].name);
    }
    for (size_t i = 0; i < nu; ++i) {
        input_names.push_back("\"" + m.inputs[i].name + "\"");
        u0.push_back(ctx.literal(m.inputs[i].value.to_double()));
        input_map.push_back("u[" + std::to_string(i) + "] " + m.inputs[i].name);
        input_list.push_back(m.inputs[i].name);
    }
    for (const auto &p : m.params) {
        param_names.push_back("\"" + p.name + "\"");
        fields.push_back("    " + ctx.type() + " " + p.name + ";");
        defaults.push_back("    p->" + p.name + " = " + ctx.literal(p.value.to_double()) + ";");
        offsets.push_back("offsetof(" + m.name + "_params, " + p.name + ")");
    }
    if (m.params.empty()) {
        fields.push_back("    char unused; /* C99 has no empty structs */");
        defaults.push_back("    p->unused = 0;");
    }
    for (const auto &o : m.outputs) {
        output_names.push_back("\"" + o.name + "\"");
        output_list.push_back(o.name);
    }
    TemplateValues v;
    v["MODEL"] = m.name;
    // (void) for an output array no statement writes: y without outputs, B without inputs
    v["Y_VOID"] = m.outputs.empty() ? " (void)y;" : "";
    v["B_VOID"] = nu ? "" : " (void)B;";
    v["REAL_MISMATCH"] = ctx.real() == RealType::Float ? "!defined(EOM_REAL_IS_FLOAT)" : "defined(EOM_REAL_IS_FLOAT)";
    v["UPPER"] = upper(m.name);
    v["GUARD"] = "EOMGEN_" + upper(m.name) + "_H";
    v["DESCRIPTION"] = c_comment_text(m.description);
    v["DESCRIPTION_C"] = c_string(m.description);
    v["NX"] = std::to_string(nx);
    v["NU"] = std::to_string(nu);
    v["NP"] = std::to_string(m.params.size());
    v["NY"] = std::to_string(m.outputs.size());
    v["NQ"] = std::to_string(m.nq);
    v["NU_NONZERO"] = nu ? "1" : "";
    v["NU_ZERO"] = nu ? "" : "1";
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
    unit_values(v, m);
    v["RHS_NOTE"] = "";
    v["JAC_NOTE"] = "";
    v["MECHANICAL"] = "";
    v["NOT_MECHANICAL"] = "1";
    v["JAC_X_PIECES"] = "";
    v["SPLIT_PIECES"] = "";
    v["SECOND_ORDER_NQ"] = std::to_string(m.nq);
    for (const char *key : {"NSPEEDS", "SPEEDS_NOTE", "KINEMATIC_BODY", "KINEMATIC_OPS", "SPEEDS_ARE_RATES", "KINEMATIC_ROWS",
                            "JAC_X_KINEMATIC_NOTE", "DEPENDENT", "DEPENDENT_LIST", "DEPENDENT_BODY", "DEPENDENT_OPS",
                            "DEPENDENT_NAMES"})
        v[key] = "";
    for (const char *key : {"KINEMATIC_SOLVE", "W_PARAM", "W_PARAM_FIRST", "W_ARG", "W_VOID"}) v[key] = "";
    for (const char *key : {"ARTICULATED_RHS", "LDLT_RHS", "ARTICULATED_JAC_X", "ARTICULATED_PIECES_JAC_X", "JAC_X_NA", "LDLT_JAC_X", "ARTICULATED_JAC_U", "LDLT_JAC_U", "LDLT_USED",
                            "MASS_FORCING_LOWER_BODY", "MASS_FORCING_LOWER_OPS", "MASS_FORCING_LOWER_HOW", "JAC_U_NOTE"})
        v[key] = "";
    v["JAC_U_USES_A"] = "";
    v["JAC_U_F_ONLY"] = "1";
    for (const char *key : {"NORMALIZE", "NORMALIZE_DCM", "NORMALIZE_QUATERNION", "NORMALIZE_BODY", "NORMALIZE_LIST"}) v[key] = "";
    v["NORMALIZE_REF"] = "NULL";
    v["NDEPENDENT"] = "0";
    v["DEPENDENT_NAMES_REF"] = "NULL";
    v["DEPENDENT_FN_REF"] = "NULL";
    for (const char *key : {"LINEARIZATION", "LINEARIZATION_BODY", "LINEARIZATION_BODY2", "LINEARIZATION_OPS", "LINEARIZATION_NOTE",
                            "OPERATING_POINT"})
        v[key] = "";
    v["LINEARIZATION_REF"] = "NULL";
    for (const char *key : {"BODIES", "BODY_LIST", "BODY_NAMES"}) v[key] = "";
    v["NBODIES"] = "0";
    v["BODY_NAMES_REF"] = v["BODY_POSES_REF"] = "NULL";
    for (const char *key : {"JOINTS", "JOINT_NAMES", "JOINT_PARENTS", "JOINT_LIST", "POINT_JOINTS", "POINT_JOINTS_LIST"}) v[key] = "";
    v["NJOINTS"] = "0";
    for (const char *key : {"JOINT_NAMES_REF", "JOINT_PARENTS_REF", "POINT_JOINTS_REF", "JOINT_ORIGINS_REF"}) v[key] = "NULL";
    v["POINTS"] = "";
    v["POINT_NAMES_REF"] = v["POINT_PARENTS_REF"] = "NULL";
    return v;
}

using Clock = std::chrono::steady_clock;

// Functions are emitted one after another; each one's time runs from the previous set_body.
void start_function(EmittedModel &out) { out.mark = Clock::now(); }

// local_reals: the reals of the local arrays the template's function declares (model.c.in).
void set_body(TemplateValues &v, EmittedModel &out, const std::string &key, const std::string &stat, const Body &b,
              long local_reals = 0)
{
    double seconds = std::chrono::duration<double>(Clock::now() - out.mark).count();
    v[key] = b.code[0];
    for (size_t k = 1; k < b.code.size(); ++k) v[key + std::to_string(k + 1)] = b.code[k];
    const std::string stem = key.substr(0, key.size() - 5);  // FOO_BODY -> FOO_OPS, FOO_STACK
    const long stack = (b.temps + local_reals) * out.real_bytes;
    v[stem + "_OPS"] = std::to_string(b.ops);
    v[stem + "_STACK"] = std::to_string(stack);
    out.stats.push_back({stat, b.ops, stack, seconds});
    start_function(out);
}

// <model>_linearization: the expressions about the operating point (operating_point.h), their
// derivatives by x and u on the DAG, at x = u = 0.
void linearization_values(TemplateValues &v, EmittedModel &out, const SystemInterface &m, const Body &b, long local_reals = 0)
{
    v["LINEARIZATION"] = "1";
    v["OPERATING_POINT"] = "`" + c_comment_text(m.operating_point->text) + "`";
    v["LINEARIZATION_REF"] = m.name + "_linearization_any";
    set_body(v, out, "LINEARIZATION_BODY", "linearization", b, local_reals);
}

void explicit_linearization(TemplateValues &v, EmittedModel &out, const SystemInterface &m, const std::vector<GiNaC::ex> &rhs,
                            std::set<std::string> &helpers, const PrintContext &ctx)
{
    if (!m.operating_point) return;
    EmissionDag e(m);
    const std::vector<Scaled> r = e.convert(about_operating_point(m, rhs));
    std::vector<Assignment> AB = dag_jacobian(e.dag, r, e.x, "A");
    const std::vector<Assignment> B = dag_jacobian(e.dag, r, e.u, "B");
    AB.insert(AB.end(), B.begin(), B.end());
    linearization_values(v, out, m, print_sections(e.dag, {at_operating_point(e, m, AB)}, helpers, ctx));
}

// The explicit-form functions xdot = f, J, B (ODE models and `option explicit`); the Jacobians
// are differentiated on the DAG of the function that prints them.
void explicit_bodies(TemplateValues &v, EmittedModel &out, const SystemInterface &m, const std::vector<GiNaC::ex> &rhs,
                     std::set<std::string> &helpers, const PrintContext &ctx, const Blocks &blocks = {})
{
    v["EXPLICIT_FORM"] = "1";
    v["MASS_MATRIX_FORM"] = "";
    set_body(v, out, "RHS_BODY", "rhs", function_body(m, {indexed("xdot", rhs)}, helpers, ctx, blocks), out.solve_reals);
    EmissionDag jx(m, nullptr, blocks), ju(m, nullptr, blocks);
    set_body(v, out, "JAC_X_BODY", "jac_x", print_sections(jx.dag, {dag_jacobian(jx.dag, jx.convert(rhs), jx.x, "J")}, helpers, ctx),
             out.solve_reals);
    set_body(v, out, "JAC_U_BODY", "jac_u", print_sections(ju.dag, {dag_jacobian(ju.dag, ju.convert(rhs), ju.u, "B")}, helpers, ctx),
             out.solve_reals);
    explicit_linearization(v, out, m, rhs, helpers, ctx);
}

EmittedModel finish(TemplateValues &v, EmittedModel &out, const SystemInterface &m, const Templates &tpl,
                    std::set<std::string> &helpers, const PrintContext &ctx, const Blocks &blocks = {})
{
    Entries outs;
    for (size_t k = 0; k < m.outputs.size(); ++k) outs.push_back({"y[" + std::to_string(k) + "]", m.outputs[k].value});
    set_body(v, out, "OUTPUTS_BODY", "outputs", function_body(m, {outs}, helpers, ctx, blocks), out.solve_reals);
    v["HELPERS"] = helper_code(helpers, ctx);
    out.name = m.name;
    v["SOURCE"] = c_comment_text(tpl.source_name);
    out.files[m.name + ".h"] = wrap_long_lines(fill_template("model.h.in", ctx.instantiate(tpl.model_h), v));
    out.files[m.name + ".c"] = wrap_long_lines(fill_template("model.c.in", ctx.instantiate(tpl.model_c), v));
    return out;
}

}  // namespace

EmittedModel emit_model(const OdeSystem &m, const Templates &tpl, RealType real)
{
    const PrintContext ctx(real);
    TemplateValues v = interface_values(m, ctx);
    EmittedModel out;
    out.real_bytes = real == RealType::Float ? 4 : 8;
    out.piece_template = ctx.instantiate(tpl.piece_c);
    out.piece_operations = tpl.piece_operations;
    std::set<std::string> helpers;
    start_function(out);
    explicit_bodies(v, out, m, m.rhs, helpers, ctx);
    return finish(v, out, m, tpl, helpers, ctx);
}

// The largest jac_x printed as one function (or as one piece function per column of the
// bracket G): a larger one is printed as the columns' CSE cut into pieces (columns_in_pieces),
// which computes the kinematics the columns share once, and keeps compile time linear in the
// model's size.
const long kMaxOperationsPerFunction = 12000;

namespace {

// The derivative of the kinematic differential equations, rows 0..nq-1 of jac_x (J) or jac_u (B):
// empty when the speeds are the rates (the template writes those rows).
std::vector<Assignment> kinematic_rows(EmissionDag &e, const EquationsOfMotion &s, const std::vector<int> &vars,
                                       const std::string &array)
{
    if (s.speeds_are_rates) return {};
    return dag_jacobian(e.dag, e.convert(s.kinematic), vars, array);
}

// f - M a: the derivation's own (Newton-Euler) residual, or formed from the spelled M and f.
std::vector<Scaled> residual_on(EmissionDag &e, const EquationsOfMotion &s, const SpelledSystem &sp)
{
    return s.residual.empty() ? residual_of(e.dag, sp.M, sp.f, e.a) : e.convert(s.residual);
}

std::vector<Assignment> concatenated(std::vector<Assignment> a, const std::vector<Assignment> &b)
{
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

// Appends to v["JAC_X_PIECES"] the piece function <model>_jac_x_column<j> with body b; returns its call.
std::string jac_x_piece(TemplateValues &v, const MechModel &m, const Templates &tpl, const PrintContext &ctx, size_t j,
                        const std::string &what, const Body &b, const std::string &args)
{
    const std::string name = m.name + "_jac_x_column" + std::to_string(j);
    const std::string comment =
        "column " + std::to_string(j) + " (d/d" + m.states[j].name + ") of " + what + "; " + std::to_string(b.ops) + " operations";
    v["JAC_X_PIECES"] += fill_piece(v, ctx.instantiate(tpl.piece_c), name, comment, b.code[0], true,
                                    "const " + ctx.type() + " *a, " + ctx.type() + " *G", " (void)a;");
    return "    " + name + "(t, x, u, p" + v["W_ARG"] + args + ");\n";
}

// The values of assignments, for Dag::operation_count.
std::vector<Scaled> values_of(const std::vector<Assignment> &a)
{
    std::vector<Scaled> r;
    for (const Assignment &x : a) r.push_back(x.value);
    return r;
}

// The columns of jac_x's bracket as one function cut into pieces (split_body), whose assignments
// write the array `target` (their G): CSE runs over all the columns together, so the kinematics
// they share is computed once and handed on through the workspace. The pieces read a.
Body columns_in_pieces(TemplateValues &v, const Templates &tpl, Dag &dag, const std::vector<std::vector<Assignment>> &columns,
                       const std::string &target, const std::string &what, std::set<std::string> &helpers, const PrintContext &ctx)
{
    std::vector<Assignment> all;
    for (const auto &column : columns)
        for (const Assignment &g : column) all.push_back({target + g.lhs.substr(g.lhs.find('[')), g.value});
    return split_body(v, ctx.instantiate(tpl.piece_c), tpl.piece_operations, dag, all, "jac_x", {"a", target}, !v["W_ARG"].empty(), helpers, ctx, {}, true, what);
}

Body jacobian_in_pieces(TemplateValues &v, const MechModel &m, const EquationsOfMotion &s, const Spellings &spellings,
                        Spelling spelling, const Templates &tpl, std::set<std::string> &helpers, const PrintContext &ctx,
                        const Blocks &blocks)
{
    const size_t n = s.n, nq = m.coords.size();
    // one DAG (conversion and derivatives shared), the bracket's columns printed in pieces
    EmissionDag e(m, &m, blocks);
    const SpelledSystem sp = spellings.on(e, spelling);
    Body main_body = print_sections(e.dag, {concatenated(mass_forcing_assignments(sp, n), kinematic_rows(e, s, e.x, "J"))}, helpers, ctx);
    std::vector<int> q(e.x.begin(), e.x.begin() + static_cast<long>(nq)), qd(e.x.begin() + static_cast<long>(nq), e.x.end());
    std::vector<Scaled> residual = residual_on(e, s, sp);
    std::vector<std::vector<Assignment>> columns;
    for (size_t j = 0; j < e.x.size(); ++j) columns.push_back(state_bracket(e.dag, residual, q, qd, "G", static_cast<int>(j)));
    const Body b = columns_in_pieces(v, tpl, e.dag, columns, "G", "the jac_x bracket G", helpers, ctx);
    main_body.code.push_back(b.code[0]);
    main_body.ops += b.ops;
    main_body.temps += b.temps;
    return main_body;
}

// jac_x of the articulated spelling in pieces (articulated_jacobian.h): the body's sections are
// the pivots d, then udot and the recursion's factors into the workspace a, then the calls of the
// pieces: one per column of J where the columns count columns_ops <= kMaxOperationsPerFunction
// operations in all (Dag::operation_count of each column, summed), else the columns as one
// function cut into pieces (columns_in_pieces).
Body articulated_jacobian_in_pieces(TemplateValues &v, Dag &dag, const MechModel &m, const ArticulatedJacobian &jac, long columns_ops,
                                    const std::vector<Assignment> &pivots, const Templates &tpl, std::set<std::string> &helpers,
                                    const PrintContext &ctx)
{
    Body main_body = print_sections(dag, {pivots, jac.workspace}, helpers, ctx);
    std::string calls;
    v["JAC_X_PIECES"] = "";
    const std::string what = "jac_x: the recursive Newton-Euler algorithm's derivative, solved by the articulated-body recursion";
    if (columns_ops > kMaxOperationsPerFunction) {
        const Body b = columns_in_pieces(v, tpl, dag, jac.columns, "J", what, helpers, ctx);
        main_body.code.push_back(b.code[0]);
        main_body.ops += b.ops;
        main_body.temps += b.temps;
        return main_body;
    }
    for (size_t j = 0; j < jac.columns.size(); ++j) {
        Body b = print_sections(dag, {jac.columns[j]}, helpers, ctx);
        calls += jac_x_piece(v, m, tpl, ctx, j, what, b, ", a, J");
        main_body.ops += b.ops;
    }
    main_body.code.push_back(calls);
    return main_body;
}

// jac_x of the articulated spelling with its columns as loops (articulated_loops.h): the body's
// sections are the pivots d, then udot and the recursion's factors into the workspace a (in
// pieces where long, split_sections_body), then the scratch s and the calls of the loops' pieces.
Body articulated_loops_body(TemplateValues &v, Dag &dag, const MechModel &m, const ArticulatedJacobian &jac, const JacobianLoops &loops,
                            const std::vector<Assignment> &pivots, const Templates &tpl, std::set<std::string> &helpers,
                            const PrintContext &ctx)
{
    // the workspace is O(n) but long (the 40-body tree: 1673 elements), so in pieces too
    Body main_body = split_sections_body(v, ctx.instantiate(tpl.piece_c), tpl.piece_operations, dag, {pivots, jac.workspace}, "jac_x_shared",
                                         {"d", "mii", "a"}, !v["W_ARG"].empty(), helpers, ctx, {}, false,
                                         "the pivots, udot and what jac_x's columns share");
    helpers.insert(loops.helpers.begin(), loops.helpers.end());
    std::string calls = "    " + ctx.type() + " s[" + std::to_string(std::max(1L, loops.scratch)) + "];\n";
    v["JAC_X_PIECES"] = "";
    for (size_t k = 0; k < loops.pieces.size(); ++k) {
        const std::string name = m.name + "_jac_x_loops" + std::to_string(k);
        const std::string comment = "part " + std::to_string(k + 1) + " of " + std::to_string(loops.pieces.size()) +
                                    " of jac_x's columns as loops over the state columns (the recursive Newton-Euler algorithm's "
                                    "derivative, solved by the articulated-body recursion; vectors in s); " +
                                    std::to_string(loops.piece_operations[k]) + " operations";
        const std::string params = "const " + ctx.type() + " *a, " + ctx.type() + " *s, " + ctx.type() + " *J";
        v["JAC_X_PIECES"] += fill_piece(v, ctx.instantiate(tpl.piece_c), name, comment, loops.pieces[k], true, params,
                                        " (void)a; (void)s; (void)J;");
        calls += "    " + name + "(t, x, u, p" + v["W_ARG"] + ", a, s, J);\n";
    }
    main_body.code.push_back(calls);
    main_body.ops += loops.operations;
    main_body.temps += loops.temporaries + loops.scratch;
    return main_body;
}

// <model>_linearization of M udot = f: section 1 M (lower) and f at the point, and the rows of
// the kinematic equations; section 2 the brackets d(f - M a)/dx and d(f - M a)/du at a = M^-1 f,
// solved with M's factorization as in jac_x and jac_u.
void mass_matrix_linearization(TemplateValues &v, EmittedModel &out, const MechModel &m, const EquationsOfMotion &s,
                               std::set<std::string> &helpers, const PrintContext &ctx, long local_reals)
{
    const size_t n = s.n, nq = m.coords.size();
    EmissionDag e(m, &m);
    const std::vector<Scaled> M = e.convert(about_operating_point(m, s.M)), f = e.convert(about_operating_point(m, s.f));
    const std::vector<Scaled> residual = s.residual.empty() ? residual_of(e.dag, M, f, e.a) : e.convert(about_operating_point(m, s.residual));
    std::vector<Assignment> first;
    for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j <= i; ++j) first.push_back({"M[" + std::to_string(i * n + j) + "]", M[i * n + j]});
    for (size_t i = 0; i < n; ++i) first.push_back({"f[" + std::to_string(i) + "]", f[i]});
    if (!s.speeds_are_rates) {
        const std::vector<Scaled> kin = e.convert(about_operating_point(m, s.kinematic));
        first = concatenated(first, concatenated(dag_jacobian(e.dag, kin, e.x, "A"), dag_jacobian(e.dag, kin, e.u, "B")));
    }
    std::vector<int> q(e.x.begin(), e.x.begin() + static_cast<long>(nq)), qd(e.x.begin() + static_cast<long>(nq), e.x.end());
    const std::vector<Assignment> second = concatenated(state_bracket(e.dag, residual, q, qd, "G"), dag_jacobian(e.dag, residual, e.u, "Gu"));
    linearization_values(v, out, m, print_sections(e.dag, {at_operating_point(e, m, first), at_operating_point(e, m, second)}, helpers, ctx),
                         local_reals);
}

// <model>_kinematic_solve: per block, its entries B (CSE over all blocks: a later block's entries
// may use an earlier block's W), then <model>_invert into the block's part of W.
void kinematic_solve_values(TemplateValues &v, EmittedModel &out, const MechModel &m, const Blocks &blocks,
                            std::set<std::string> &helpers, const PrintContext &ctx)
{
    if (blocks.empty()) return;
    Dag dag;
    bind_symbols(dag, m);
    bind_inverse_blocks(dag, blocks);
    std::vector<std::vector<Assignment>> sections;
    std::vector<std::string> sizes;
    size_t nw = 0, nb = 0;
    for (const InverseBlock *b : blocks) {
        sections.emplace_back();
        for (size_t i = 0; i < b->B.size(); ++i) sections.back().push_back({"B[" + std::to_string(i) + "]", dag.from_ginac(b->B[i])});
        sizes.push_back(std::to_string(b->k) + "x" + std::to_string(b->k));
        nb = std::max(nb, b->B.size());
    }
    Body body = print_sections(dag, sections, helpers, ctx);
    std::string code;
    for (size_t k = 0; k < blocks.size(); ++k) {
        code += body.code[k] + "    status = " + m.name + "_invert(" + std::to_string(blocks[k]->k) + ", B, W + " + std::to_string(nw) +
                ");\n    if (status != EOM_OK) return status;\n";
        nw += blocks[k]->B.size();
    }
    body.code = {code};
    v["KINEMATIC_SOLVE"] = "1";
    v["KINEMATIC_SOLVE_BLOCKS"] = join(sizes, ", ");
    v["KINEMATIC_SOLVE_NW"] = std::to_string(nw);
    v["KINEMATIC_SOLVE_NB"] = std::to_string(nb);
    v["W_PARAM"] = ", const " + ctx.type() + " *W";
    v["W_PARAM_FIRST"] = "const " + ctx.type() + " *W, ";
    v["W_ARG"] = ", W";
    v["W_VOID"] = " (void)W;";
    set_body(v, out, "KINEMATIC_SOLVE_BODY", "kinematic_solve", body, static_cast<long>(nb));
    out.solve_reals = static_cast<long>(nw) + out.stats.back().stack_bytes / out.real_bytes;
}

// <model>_body_poses: per rigid body, the centre of mass (3 values), the rotation of its axes to
// the base frame (9, row-major), its mass and its inertia about the centre of mass in its axes
// (I11, I22, I33, I12, I13, I23): 19 values, for drawing it (runtime/eom_html.c).
void body_pose_values(TemplateValues &v, EmittedModel &out, const MechModel &m, std::set<std::string> &helpers,
                      const PrintContext &ctx)
{
    const unsigned n = 19;
    Entries poses;
    std::vector<std::string> names, list;
    // a body turned by a cyclic coordinate (Routh's method removes it from the states) has no
    // pose at a state: it is left out, drawn as its centre's point alone
    auto turned_by_cyclic = [&](const RigidBody &B) {
        for (const CyclicLine &c : m.cyclic)
            if (B.R.has(c.symbol) || B.r_com.has(c.symbol)) return true;
        return false;
    };
    for (const RigidBody &B : m.bodies) {
        if (turned_by_cyclic(B)) continue;
        std::vector<GiNaC::ex> e;
        for (unsigned c = 0; c < 3; ++c) e.push_back(B.r_com(c, 0));
        for (unsigned i = 0; i < 9; ++i) e.push_back(B.R(i / 3, i % 3));
        e.push_back(B.mass);
        for (auto ij : {std::pair<unsigned, unsigned>{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}}) e.push_back(B.inertia(ij.first, ij.second));
        for (unsigned k = 0; k < n; ++k) poses.push_back({"r[" + std::to_string(n * names.size() + k) + "]", e[k]});
        names.push_back("\"" + B.name + "\"");
        list.push_back(B.name);
    }
    v["BODIES"] = names.empty() ? "" : "1";
    v["NBODIES"] = std::to_string(names.size());
    v["BODY_LIST"] = join(list, ", ");
    v["BODY_NAMES"] = join(names, ", ");
    v["BODY_NAMES_REF"] = names.empty() ? "NULL" : m.name + "_body_names";
    v["BODY_POSES_REF"] = names.empty() ? "NULL" : m.name + "_body_poses_any";
    if (!names.empty()) set_body(v, out, "BODY_POSES_BODY", "body_poses", split_function_body(v, out, m, poses, "body_poses", {"r"}, helpers, ctx));
}

// <model>_joint_origins: the origin of each joint (model/skeleton.h), 3 values each; with
// <model>_joint_names, <model>_joint_parents and <model>_point_joints, for drawing the joints.
void joint_values(TemplateValues &v, EmittedModel &out, const MechModel &m, std::set<std::string> &helpers,
                  const PrintContext &ctx)
{
    const Joints js = joints_of(m);
    Entries origins;
    std::vector<std::string> names, parents, list, hangs, hang_list;
    for (size_t j = 0; j < js.joints.size(); ++j) {
        const Joint &J = js.joints[j];
        for (unsigned c = 0; c < 3; ++c) origins.push_back({"r[" + std::to_string(3 * j + c) + "]", J.r(c, 0)});
        names.push_back("\"" + J.name + "\"");
        parents.push_back(std::to_string(J.parent));
        list.push_back(J.name + ": " + (J.parent == JOINT_FIXED  ? "fixed"
                                        : J.parent == JOINT_FREE ? "free"
                                                                 : js.joints[static_cast<size_t>(J.parent)].name));
    }
    for (size_t k = 0; k < js.point_joints.size(); ++k) {
        const int j = js.point_joints[k];
        hangs.push_back(std::to_string(j));
        if (j >= 0) hang_list.push_back(m.points[k].name + ": " + js.joints[static_cast<size_t>(j)].name);
    }
    const bool any = !names.empty();
    v["JOINTS"] = any ? "1" : "";
    v["NJOINTS"] = std::to_string(names.size());
    v["JOINT_NAMES"] = join(names, ", ");
    v["JOINT_PARENTS"] = join(parents, ", ");
    v["JOINT_LIST"] = join(list, ", ");
    v["POINT_JOINTS"] = join(hangs, ", ");
    v["POINT_JOINTS_LIST"] = hang_list.empty() ? "none" : join(hang_list, ", ");
    v["JOINT_NAMES_REF"] = any ? m.name + "_joint_names" : "NULL";
    v["JOINT_PARENTS_REF"] = any ? m.name + "_joint_parents" : "NULL";
    v["POINT_JOINTS_REF"] = any && !m.points.empty() ? m.name + "_point_joints" : "NULL";
    v["JOINT_ORIGINS_REF"] = any ? m.name + "_joint_origins_any" : "NULL";
    if (any) set_body(v, out, "JOINT_ORIGINS_BODY", "joint_origins",
                      split_function_body(v, out, m, origins, "joint_origins", {"r"}, helpers, ctx));
}

}  // namespace

std::vector<const InverseBlock *> emitted_inverse_blocks(const MechModel &m, const EquationsOfMotion &s)
{
    std::vector<GiNaC::ex> all = s.kinematic;
    // a deferred M and f (speeds the rates) hold none: speed lines and constraints make them
    if (!s.M.deferred()) all.insert(all.end(), s.M.begin(), s.M.end());
    if (!s.f.deferred()) all.insert(all.end(), s.f.begin(), s.f.end());
    all.insert(all.end(), s.residual.begin(), s.residual.end());
    all.push_back(s.kinetic);
    all.push_back(s.potential);
    for (const auto &d : s.dependent) all.push_back(d.value);
    for (const auto &o : m.outputs) all.push_back(o.value);
    return inverse_blocks_in(all);
}

EmittedModel emit_mechanical(const MechModel &m, const EquationsOfMotion &s, const Templates &tpl, RealType real)
{
    const PrintContext ctx(real);
    TemplateValues v = interface_values(m, ctx);
    EmittedModel out;
    out.real_bytes = real == RealType::Float ? 4 : 8;
    out.piece_template = ctx.instantiate(tpl.piece_c);
    out.piece_operations = tpl.piece_operations;
    std::set<std::string> helpers;
    start_function(out);
    const size_t n = s.n, nq = m.coords.size(), nx = nq + n;
    const Blocks blocks = emitted_inverse_blocks(m, s);
    if (m.operating_point && !blocks.empty())
        throw SourceError(m.operating_point->pos, "operating_point: model " + m.name + " has numerically solved kinematic blocks, "
                                                  "whose inverse the emitted linearization would need at the point");
    kinematic_solve_values(v, out, m, blocks, helpers, ctx);
    if (m.explicit_form) {
        std::vector<GiNaC::ex> rhs = s.kinematic;
        std::vector<GiNaC::ex> qdd = explicit_accelerations(s);
        rhs.insert(rhs.end(), qdd.begin(), qdd.end());
        explicit_bodies(v, out, m, rhs, helpers, ctx, blocks);
    } else {
        v["EXPLICIT_FORM"] = "";
        v["MASS_MATRIX_FORM"] = "1";
        const LdltForm form = ldlt_form(static_cast<int>(n));
        v["FACTOR_FORM"] = form == LdltForm::Loops ? "loops over the constant NSPEEDS" : "straight-line code";
        v["FACTOR_BODY"] = ldlt_factor_body(static_cast<int>(n), form, v["UPPER"] + "_NSPEEDS", ctx);
        v["SOLVE_BODY"] = ldlt_solve_body(static_cast<int>(n), form, v["UPPER"] + "_NSPEEDS", ctx);
        // <model>_mass_forcing_lower, shared by rhs, jac_u and mass_forcing, in the spelling of
        // fewest operations; jac_x computes M and f in the same spelling
        const Spellings spellings(m, s);
        EmissionDag e(m, &m, blocks);  // rhs, jac_x and jac_u print on one DAG: M and f are spelled once
        SpelledSystem sp;
        Body mass_forcing;
        DerivedSpelling derived;  // the derived spellings' cheapest, rhs's reference (spelling.h)
        const Spelling spelling = spellings.cheapest(e, sp, mass_forcing, helpers, ctx, derived);
        if (mass_forcing.ops > out.piece_operations)
            mass_forcing = split_body(v, out.piece_template, out.piece_operations, e.dag, mass_forcing_assignments(sp, n), "mass_forcing_lower", {"M", "f"}, !blocks.empty(),
                                      helpers, ctx);
        // the local arrays of model.c.in's functions, in reals: M, f (rhs); M, f, a, G, column
        // (jac_x); M, f, G, column and a where it is solved for (jac_u); d and mii (the articulated ones)
        const long nn = static_cast<long>(n * n), nl = static_cast<long>(n), nxl = static_cast<long>(nx),
                   nul = static_cast<long>(m.inputs.size());
        const long factor = kLdltFactorLocals;  // the frame of <model>_factor, called after M and f
        v["MASS_FORCING_LOWER_BODY"] = mass_forcing.code[0];
        v["MASS_FORCING_LOWER_OPS"] = std::to_string(mass_forcing.ops);
        v["MASS_FORCING_LOWER_HOW"] = spelling == Spelling::composite ? " (M by the composite-rigid-body algorithm, f by Newton-Euler)" : "";
        v["MASS_FORCING_STACK"] = std::to_string((mass_forcing.temps + out.solve_reals) * out.real_bytes);
        const long factor_ops = ldlt_factor_operations(static_cast<int>(n)), solve_ops = ldlt_solve_operations(static_cast<int>(n));
        // rhs, jac_x and jac_u by the articulated-body recursion where it counts fewer operations
        // (spelling.h); every function so spelled first computes the pivots d and the diagonal mii
        // of M, and refuses d <= ldlt_pivot_threshold mii as the factorization does (articulated.h)
        const std::optional<ArticulatedDynamics> aba =
            tpl.spelling == SpellingChoice::mass_matrix ? std::nullopt : articulated_dynamics(e, m, s);
        const long pivot_test_ops = nl;  // threshold * mii[i], in the template
        bool aba_rhs = false;
        if (aba) {
            std::vector<Scaled> roots = aba->udot;
            roots.insert(roots.end(), aba->pivots.begin(), aba->pivots.end());
            roots.insert(roots.end(), aba->diagonal.begin(), aba->diagonal.end());
            aba_rhs = articulated_chosen(tpl.spelling, e.dag.operation_count(roots) + pivot_test_ops,
                                         derived.ops + factor_ops + solve_ops);
        }
        v["PIVOT_THRESHOLD"] = ctx.literal(ldlt_pivot_threshold(ctx));
        const std::vector<Assignment> pivots =
            aba_rhs ? concatenated(assign("d", aba->pivots), assign("mii", aba->diagonal)) : std::vector<Assignment>{};
        // rhs tests d > PIVOT_BOUND_THRESHOLD b with the bounds b >= mii (articulated.h), and
        // calls <model>_pivot_test, the exact test, only where that fails: the threshold's margin
        // of 1/16 covers the rounding of b and mii, so the cheap test passing proves the exact one
        v["PIVOT_BOUND_THRESHOLD"] = ctx.literal(ldlt_pivot_threshold(ctx) * 1.0625);
        const std::vector<Assignment> rhs_pivots =
            aba_rhs ? concatenated(assign("d", aba->pivots), assign("b", aba->diagonal_bound)) : std::vector<Assignment>{};
        if (aba_rhs)
            v["PIVOT_TEST_BODY"] = split_body(v, out.piece_template, 6 * out.piece_operations, e.dag, pivots, "pivot_test", {"d", "mii"},
                                              !blocks.empty(), helpers, ctx).code[0];
        // the rows of udot in the states' array (xdot, J or B) of nx or nu columns, by `by` (none: udot)
        auto udot_rows = [&](const std::string &array, const std::vector<int> &by) {
            std::vector<Assignment> rows;
            const size_t columns = std::max<size_t>(by.size(), 1);
            for (size_t i = 0; i < n; ++i)
                for (size_t j = 0; j < columns; ++j)
                    rows.push_back({array + "[" + std::to_string((nq + i) * columns + j) + "]",
                                    by.empty() ? aba->udot[i] : e.dag.derivative(aba->udot[i], by[j])});
            return rows;
        };
        if (aba_rhs)
            // rhs, which integrators call most, in pieces of 6 times the length of the others':
            // its workspace's loads and stores are not timed below that (bench/compile.md)
            set_body(v, out, "RHS_BODY", "rhs",
                     split_sections_body(v, out.piece_template, 6 * out.piece_operations, e.dag, {rhs_pivots, udot_rows("xdot", {})}, "rhs",
                                         {"d", "b", "xdot"}, !blocks.empty(), helpers, ctx),
                     2 * nl);
        else
            set_body(v, out, "RHS_BODY", "rhs", mass_forcing, nn + nl + factor + out.solve_reals);
        bool aba_jac_x = false, aba_jac_u = false, aba_pieces = false, jac_u_solved = false, jac_x_looped = false;
        // jac_x, the cheapest by operation count of: the mass-matrix route (section 1 M (lower)
        // and f, section 2 the bracket G at a = M^-1 f, then the factorization and nx + 1 solves;
        // in one function, or in pieces where that exceeds kMaxOperationsPerFunction), and where
        // rhs is articulated, the DAG derivative of the recursion's udot (one function) or G by
        // the recursive Newton-Euler algorithm's closed-form derivatives, solved by the
        // recursion's factors (articulated_jacobian.h, in pieces). The routes in
        // pieces are compared by Dag::operation_count, before any of them is printed; a single
        // function is printed only where its estimate is not far above the limit.
        {
            std::vector<Assignment> first = concatenated(mass_forcing_assignments(sp, n), kinematic_rows(e, s, e.x, "J"));
            std::vector<int> q(e.x.begin(), e.x.begin() + static_cast<long>(nq)), qd(e.x.begin() + static_cast<long>(nq), e.x.end());
            const bool forced = aba_rhs && tpl.spelling == SpellingChoice::articulated;
            const long ldlt_ops = factor_ops + static_cast<long>(nx + 1) * solve_ops;
            std::optional<ArticulatedJacobian> jac;
            std::optional<JacobianLoops> loops;
            long pieces_ops = 0, columns_ops = 0;
            if (aba_rhs) {
                // G by the recursive Newton-Euler algorithm's closed-form derivatives (articulated_jacobian.h),
                // its columns as loops (articulated_loops.h, counted by the operations they run) or straight-line
                const bool as_loops = jac_x_loops(tpl.jac_x_form, n);
                jac = articulated_jacobian(e, *aba, nq, !as_loops);
                if (as_loops) loops = articulated_jacobian_loops(e, *aba, *jac, nq, ctx, out.piece_operations), columns_ops = loops->executed;
                for (const auto &column : jac->columns) columns_ops += e.dag.operation_count(values_of(column));
                pieces_ops = e.dag.operation_count(values_of(concatenated(pivots, jac->workspace))) + columns_ops;
            }
            // the mass-matrix route costs at least its factorization and solves: where route (3) is
            // chosen against those alone, or forced, the mass-matrix route is neither built nor
            // counted (its G is the costliest part of generation at 100 links)
            const bool mass_matrix_loses =
                forced || (aba_rhs && articulated_chosen(tpl.spelling, pieces_ops + pivot_test_ops, ldlt_ops));
            const std::vector<Assignment> bracket =
                mass_matrix_loses ? std::vector<Assignment>{} : state_bracket(e.dag, residual_on(e, s, sp), q, qd, "G");
            // the mass-matrix route in pieces: M and f, and each column of G with its own CSE
            long mass_matrix_ops = mass_matrix_loses ? ldlt_ops : mass_forcing.ops + ldlt_ops;
            for (size_t j = 0; j < nx && !mass_matrix_loses; ++j) {
                std::vector<Scaled> column;
                for (size_t i = 0; i < n; ++i) column.push_back(bracket[i * nx + j].value);
                mass_matrix_ops += e.dag.operation_count(column);
            }
            // f - M a by Newton-Euler (s.residual) is O(n) where the spelling with M and f is O(n^3);
            // on small models, where M and f may be spelled expanded, whichever prints shorter
            std::set<std::string> jac_helpers;
            Body whole{{}, 0};
            const bool print_whole = !mass_matrix_loses && e.dag.operation_count(values_of(concatenated(first, bracket))) <= 2 * kMaxOperationsPerFunction;
            if (print_whole) whole = print_sections(e.dag, {first, bracket}, jac_helpers, ctx);
            if (print_whole && n <= kSmallModelCoordinates && !s.residual.empty()) {
                std::set<std::string> product_helpers;
                Body product = print_sections(e.dag, {first, state_bracket(e.dag, residual_of(e.dag, sp.M, sp.f, e.a), q, qd, "G")},
                                              product_helpers, ctx);
                if (product.ops < whole.ops) whole = product, jac_helpers = product_helpers;
            }
            if (print_whole && spelling == Spelling::composite) {
                // the composite M and f can feed a bracket of the same count that runs slower than
                // the derived spelling's (bench/aba.md, 3-D 5): the shorter of the two, the
                // derived one on a tie
                std::set<std::string> derived_helpers;
                Body by_derived = print_sections(e.dag, {concatenated(mass_forcing_assignments(derived.system, n), kinematic_rows(e, s, e.x, "J")), bracket},
                                                 derived_helpers, ctx);
                if (by_derived.ops <= whole.ops) whole = by_derived, jac_helpers = derived_helpers;
            }
            if (print_whole && whole.ops <= kMaxOperationsPerFunction) mass_matrix_ops = whole.ops + ldlt_ops;
            v["JAC_X_PIECES"] = "";
            aba_pieces = aba_rhs && (forced || articulated_chosen(tpl.spelling, pieces_ops + pivot_test_ops, mass_matrix_ops));
            // the recursion's derivative prints about 1.3 to 1.5 n times rhs's operations (planar
            // chains, n = 10 to 30): not built where half of that exceeds one function's limit
            std::set<std::string> aba_helpers;
            Body recursive{{}, 0};
            if (aba_rhs && !forced && out.stats.back().operations * static_cast<long>(n) / 2 <= kMaxOperationsPerFunction) {
                recursive = print_sections(e.dag, {pivots, udot_rows("J", e.x)}, aba_helpers, ctx);
                // one function, so no larger than a piece of the mass-matrix jac_x may be (compile time)
                aba_jac_x = recursive.ops <= kMaxOperationsPerFunction && (!aba_pieces || recursive.ops <= pieces_ops) &&
                            articulated_chosen(tpl.spelling, recursive.ops + pivot_test_ops, mass_matrix_ops);
            }
            if (aba_jac_x) {
                aba_pieces = false;
                helpers.insert(aba_helpers.begin(), aba_helpers.end());
                set_body(v, out, "JAC_X_BODY", "jac_x", recursive, 2 * nl);
            } else if (aba_pieces) {
                jac_x_looped = loops.has_value();
                const long na = static_cast<long>(jac->workspace.size());
                set_body(v, out, "JAC_X_BODY", "jac_x",
                         loops ? articulated_loops_body(v, e.dag, m, *jac, *loops, pivots, tpl, helpers, ctx)
                               : articulated_jacobian_in_pieces(v, e.dag, m, *jac, columns_ops, pivots, tpl, helpers, ctx),
                         2 * nl + na);
                v["JAC_X_NA"] = std::to_string(na);
            } else if (print_whole && whole.ops <= kMaxOperationsPerFunction) {
                helpers.insert(jac_helpers.begin(), jac_helpers.end());
                set_body(v, out, "JAC_X_BODY", "jac_x", whole, nn + 3 * nl + nl * nxl + factor + out.solve_reals);
            } else {
                set_body(v, out, "JAC_X_BODY", "jac_x", jacobian_in_pieces(v, m, s, spellings, spelling, tpl, helpers, ctx, blocks),
                         nn + 3 * nl + nl * nxl + factor + out.solve_reals);
            }
        }
        {  // M and f come from <model>_mass_forcing_lower; only G is printed here: df/du, less
           // d(M a)/du at a = udot where M depends on the inputs (then a is solved for first)
            std::vector<Assignment> by_u = dag_jacobian(e.dag, residual_of(e.dag, sp.M, sp.f, e.a), e.u, "G");
            const std::vector<Assignment> f_only = dag_jacobian(e.dag, sp.f, e.u, "G");
            bool uses_a = false;
            for (size_t i = 0; i < by_u.size(); ++i)
                uses_a = uses_a || by_u[i].value.node != f_only[i].value.node || by_u[i].value.c != f_only[i].value.c;
            if (!uses_a) by_u = f_only;
            v["JAC_U_USES_A"] = uses_a ? "1" : "";
            v["JAC_U_F_ONLY"] = uses_a ? "" : "1";
            std::set<std::string> G_helpers, aba_helpers;
            Body G = print_sections(e.dag, {concatenated(by_u, kinematic_rows(e, s, e.u, "B"))}, G_helpers, ctx);
            if (!e.u.empty()) {  // counted with the M and f it calls for; without inputs it calls nothing
                G.ops += mass_forcing.ops;
                G.temps += mass_forcing.temps;
            }
            long locals = nul == 0 ? 0 : nn + 2 * nl + nl * nul + (uses_a ? nl : 0) + factor + out.solve_reals;
            if (aba_rhs && !e.u.empty()) {
                // the DAG derivative of the recursion's udot, or d residual/du solved by the
                // recursion's factors (articulated_solve) where that residual is free of a: the
                // fewer operations
                Body recursive = print_sections(e.dag, {pivots, udot_rows("B", e.u)}, aba_helpers, ctx);
                const std::vector<Assignment> by_inputs = dag_jacobian(e.dag, residual_on(e, s, sp), e.u, "B");
                std::unordered_map<int, Scaled> memo;
                bool free_of_a = true;
                for (const Assignment &b : by_inputs) {
                    const Scaled z = e.dag.with_zero(b.value, e.a, memo);
                    free_of_a = free_of_a && z.node == b.value.node && z.c == b.value.c;
                }
                if (free_of_a) {
                    const size_t nu = e.u.size();
                    std::vector<Assignment> rows;
                    for (size_t j = 0; j < nu; ++j) {
                        std::vector<Scaled> column;
                        for (size_t i = 0; i < n; ++i) column.push_back(by_inputs[i * nu + j].value);
                        const std::vector<Scaled> z = articulated_solve(e.dag, aba->links, column);
                        for (size_t i = 0; i < n; ++i) rows.push_back({PrintContext::element("B", (nq + i) * nu + j), z[i]});
                    }
                    std::set<std::string> solved_helpers;
                    Body solved = print_sections(e.dag, {pivots, rows}, solved_helpers, ctx);
                    jac_u_solved = solved.ops < recursive.ops;
                    if (jac_u_solved) recursive = solved, aba_helpers = solved_helpers;
                }
                aba_jac_u = articulated_chosen(tpl.spelling, recursive.ops + pivot_test_ops,
                                               G.ops + factor_ops + static_cast<long>(m.inputs.size() + (uses_a ? 1 : 0)) * solve_ops);
                if (aba_jac_u) G = recursive, G_helpers = aba_helpers, locals = 2 * nl;
                jac_u_solved = jac_u_solved && aba_jac_u;
            }
            helpers.insert(G_helpers.begin(), G_helpers.end());
            set_body(v, out, "JAC_U_BODY", "jac_u", G, locals);
        }
        v["ARTICULATED_RHS"] = aba_rhs ? "1" : "";
        v["LDLT_RHS"] = aba_rhs ? "" : "1";
        v["ARTICULATED_JAC_X"] = aba_jac_x ? "1" : "";
        v["ARTICULATED_PIECES_JAC_X"] = aba_pieces ? "1" : "";
        v["JAC_X_COLUMNS_NOTE"] =
            jac_x_looped ? "all state columns at once, as loops over the columns per link (d(f - M a)/dx by the\n"
                           " * recursive Newton-Euler algorithm's closed-form derivatives, outward, then M^-1 applied by the\n"
                           " * recursion, one inward and one outward pass; the vectors of the columns in s)."
                         : "per state column a piece that writes the column of\n"
                           " * d(f - M a)/dx by the recursive Newton-Euler algorithm's closed-form derivatives and applies M^-1\n"
                           " * by the recursion (one inward and one outward pass over the links).";
        v["LDLT_JAC_X"] = aba_jac_x || aba_pieces ? "" : "1";
        v["ARTICULATED_JAC_U"] = aba_jac_u ? "1" : "";
        v["LDLT_JAC_U"] = aba_jac_u || m.inputs.empty() ? "" : "1";
        v["LDLT_USED"] = !aba_rhs || !(aba_jac_x || aba_pieces) || v["LDLT_JAC_U"] == "1" || m.operating_point ? "1" : "";
        const std::string factorization = " plus an LDL^T factorization of M (n = " + std::to_string(n) + ")";
        const std::string recursion = " by the articulated-body recursion (no mass matrix)";
        v["JAC_U_NOTE"] = m.inputs.empty() ? ": none, the model has no inputs (B has no entries)"
                          : jac_u_solved
                              ? " = M^-1 d(f - M a)/du, M^-1 applied by the articulated-body recursion's factors (the pivots d first, as in rhs)"
                          : aba_jac_u ? " by differentiating the articulated-body recursion (the pivots d first, as in rhs)"
                                      : " = M^-1 (df/du - d(M a)/du |a = udot fixed)";
        v["RHS_NOTE"] = aba_rhs ? recursion : factorization + " and one solve";
        v["JAC_NOTE"] = aba_jac_x    ? ", the derivatives of the articulated-body recursion"
                        : aba_pieces ? ", the recursive Newton-Euler algorithm's closed-form derivatives solved by the articulated-body recursion's factors"
                                     : factorization + " and " + std::to_string(nx + 1) + " solves";
        if (m.operating_point) {
            mass_matrix_linearization(v, out, m, s, helpers, ctx, nn + 3 * nl + nl * nxl + nl * nul + factor);
            v["LINEARIZATION_NOTE"] = factorization + " and " + std::to_string(nx + m.inputs.size() + 1) + " solves";
        }
    }
    if (!blocks.empty()) {
        const std::string solve = ", plus the kinematic solve (" + v["KINEMATIC_SOLVE_OPS"] + " operations and the pivoted inverse of " +
                                  v["KINEMATIC_SOLVE_BLOCKS"] + ")";
        v["RHS_NOTE"] += solve;
        v["JAC_NOTE"] += solve;
    }
    if (m.explicit_form) {
        Entries mf_full;
        for (size_t i = 0; i < n; ++i)
            for (size_t j = 0; j < n; ++j) mf_full.push_back({"M[" + std::to_string(i * n + j) + "]", s.M[i * n + j]});
        const Entries f = indexed("f", s.f);
        mf_full.insert(mf_full.end(), f.begin(), f.end());
        set_body(v, out, "MASS_FORCING_BODY", "mass_forcing", function_body(m, {mf_full}, helpers, ctx, blocks), out.solve_reals);
    } else {  // calls <model>_mass_forcing_lower and mirrors the upper triangle
        v["MASS_FORCING_BODY"] = "";
        v["MASS_FORCING_OPS"] = v["MASS_FORCING_LOWER_OPS"];
    }
    set_body(v, out, "ENERGY_BODY", "energy",
             split_function_body(v, out, m, {{"*T", s.kinetic}, {"*U", s.potential}}, "energy", {"T", "U"}, helpers, ctx, blocks),
             out.solve_reals);
    set_body(v, out, "KINEMATIC_BODY", "kinematic", function_body(m, {indexed("qdot", s.kinematic)}, helpers, ctx, blocks),
             out.solve_reals);
    v["NQ"] = std::to_string(nq);
    v["NSPEEDS"] = std::to_string(n);
    v["SECOND_ORDER_NQ"] = std::to_string(s.speeds_are_rates ? nq : 0);
    v["SPEEDS_ARE_RATES"] = s.speeds_are_rates ? "1" : "";
    v["KINEMATIC_ROWS"] = s.speeds_are_rates ? "" : "1";
    v["SPEEDS_NOTE"] = s.speeds_are_rates ? " (the coordinate rates)" : "";
    v["JAC_X_KINEMATIC_NOTE"] = s.speeds_are_rates ? "" : "; the rows of qdot differentiated directly";
    if (!s.dependent.empty()) {
        std::vector<GiNaC::ex> values;
        std::vector<std::string> names, list;
        for (const auto &d : s.dependent) {
            values.push_back(d.value);
            names.push_back("\"" + d.name + "\"");
            list.push_back(d.name);
        }
        set_body(v, out, "DEPENDENT_BODY", "dependent_speeds", function_body(m, {indexed("ud", values)}, helpers, ctx, blocks),
                 out.solve_reals);
        v["DEPENDENT"] = "1";
        v["NDEPENDENT"] = std::to_string(s.dependent.size());
        v["DEPENDENT_LIST"] = join(list, ", ");
        v["DEPENDENT_NAMES"] = join(names, ", ");
        v["DEPENDENT_NAMES_REF"] = m.name + "_dependent_names";
        v["DEPENDENT_FN_REF"] = m.name + "_dependent_any";
    }
    if (!m.orientations.empty()) {  // <model>_normalize: each orientation's states, on a copy y of q
        std::string body;
        std::vector<std::string> list;
        for (const auto &o : m.orientations) {
            const std::string fn = o.quaternion ? "_unit_quaternion" : "_nearest_rotation";
            body += "    if ((status = " + m.name + fn + "(y + " + std::to_string(o.first) + ")) != EOM_OK) return status;\n";
            v[o.quaternion ? "NORMALIZE_QUATERNION" : "NORMALIZE_DCM"] = "1";
            list.push_back(o.name + (o.quaternion ? " (quaternion, x[" : " (direction cosines, x[") + std::to_string(o.first) +
                           "]..x[" + std::to_string(o.first + o.count - 1) + "])");
        }
        body.pop_back();
        v["NORMALIZE"] = "1";
        v["NORMALIZE_BODY"] = body;
        v["NORMALIZE_LIST"] = join(list, ", ");
        v["NORMALIZE_REF"] = m.name + "_normalize";
    }
    Entries pos;
    std::vector<std::string> point_names, point_list;
    for (size_t k = 0; k < m.points.size(); ++k) {
        for (unsigned c = 0; c < 3; ++c) pos.push_back({"r[" + std::to_string(3 * k + c) + "]", m.points[k].r(c, 0)});
        point_names.push_back("\"" + m.points[k].name + "\"");
        point_list.push_back(m.points[k].name);
    }
    set_body(v, out, "POSITIONS_BODY", "positions", split_function_body(v, out, m, pos, "positions", {"r"}, helpers, ctx));
    body_pose_values(v, out, m, helpers, ctx);
    joint_values(v, out, m, helpers, ctx);
    v["MECHANICAL"] = "1";
    v["NOT_MECHANICAL"] = "";
    v["NPOINTS"] = std::to_string(m.points.size());
    // C99 has no arrays of size 0: a model whose every point is left out (e.g. turned by a cyclic
    // coordinate) has no point arrays, and its descriptor NULL for them
    const bool points = !m.points.empty();
    v["POINTS"] = points ? "1" : "";
    v["POINT_NAMES_REF"] = points ? m.name + "_point_names" : "NULL";
    v["POINT_PARENTS_REF"] = points ? m.name + "_point_parents" : "NULL";
    v["POINT_NAMES"] = join(point_names, ", ");
    v["POINT_LIST"] = join(point_list, ", ");
    std::vector<std::string> parents, parent_list;
    const std::vector<int> hangs = point_parents(m);
    for (size_t k = 0; k < hangs.size(); ++k) {
        const int h = hangs[k];
        parents.push_back(std::to_string(h));
        parent_list.push_back(m.points[k].name + ": " +
                              (h == SKELETON_ORIGIN ? "origin" : h == SKELETON_NONE ? "none" : m.points[static_cast<size_t>(h)].name));
    }
    v["POINT_PARENTS"] = join(parents, ", ");
    v["POINT_PARENTS_LIST"] = join(parent_list, ", ");
    return finish(v, out, m, tpl, helpers, ctx, blocks);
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
    v["SOURCE"] = c_comment_text(tpl.source_name);
    return fill_template("registry.c.in", tpl.registry_c, v);
}

}  // namespace eomgen
