// test_textbook_self.cpp - the textbook derivation (textbook_lagrange.h) itself against equations
// derived by hand, so that a failure of mech_textbook_* points at the generator and not at it.
//
//   mech_textbook_self FILE.def...
//
// For every mechanical model of the files: each expect line about the equations (eom, mass,
// forcing, kinetic, potential: hand-derived or published equations) must hold for the textbook
// derivation; and the models named in kHand below must satisfy the equations written there. Both
// at random points (textbook_point.h), in long double (expression_tape.h): |derived - expected|
// <= 1e-13 max(|derived|, |expected|), a thousand times the rounding of either side.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "expression_tape.h"
#include "model/mech_model.h"
#include "lang/parser.h"
#include "textbook_lagrange.h"
#include "textbook_point.h"

using namespace eomgen;
using GiNaC::ex;

namespace {

const double kTolerance = 1e-13;
const int kPoints = 8;

using Symbols = std::function<ex(const std::string &)>;
struct HandEquation {
    const char *model;
    const char *text;                     // for messages
    std::function<ex(const Symbols &)> residual;  // row 0 of M qdd - f, as derived by hand
};

// tests/mech/textbook_variable_mass.def, whose header shows the derivations.
const std::vector<HandEquation> kHand = {
    {"vm_inertia", "J (2 + cos q) q'' - J sin(q)/2 q'^2",
     [](const Symbols &s) {
         return s("J") * (2 + cos(s("q"))) * s("q_ddot") - s("J") * sin(s("q")) / 2 * pow(s("q_dot"), 2);
     }},
    {"vm_particle", "m (2 + cos x) x'' - m sin(x)/2 x'^2 + k x",
     [](const Symbols &s) {
         return s("m") * (2 + cos(s("x"))) * s("x_ddot") - s("m") * sin(s("x")) / 2 * pow(s("x_dot"), 2) + s("k") * s("x");
     }},
    {"vm_time", "m (2 + cos t) x'' - m sin(t) x' + k x",
     [](const Symbols &s) {
         return s("m") * (2 + cos(s("t"))) * s("x_ddot") - s("m") * sin(s("t")) * s("x_dot") + s("k") * s("x");
     }},
    {"vm_spin", "J (2 + sin t) q'' + J cos(t) q' - tau",
     [](const Symbols &s) {
         return s("J") * (2 + sin(s("t"))) * s("q_ddot") + s("J") * cos(s("t")) * s("q_dot") - s("tau");
     }},
};

ex sum_of(const std::vector<ex> &terms)
{
    ex s = 0;
    for (const ex &t : terms) s += t;
    return s;
}

size_t coordinate_index(const MechModel &m, const std::string &name)
{
    for (size_t i = 0; i < m.coords.size(); ++i)
        if (m.coords[i].name == name) return i;
    throw std::runtime_error("'" + name + "' is not a coordinate of " + m.name);
}

// Row i of M qdd - f.
ex eom_row(const MechModel &m, const TextbookEquations &eq, size_t i)
{
    ex r = -sum_of(eq.forcing[i]);
    for (size_t j = 0; j < eq.n; ++j) r += eq.M[i * eq.n + j] * m.accelerations[j];
    return r;
}

// The textbook value of an expect query about the equations; false for the other queries.
bool textbook_value(const MechModel &m, const TextbookEquations &eq, const Expr &query, ex *value)
{
    if (query.kind != Expr::Kind::Call) return false;
    std::vector<std::string> args;
    for (const ExprPtr &a : query.args) args.push_back(a->text);
    const std::string &q = query.text;
    if (q == "eom" && args.size() == 1) *value = eom_row(m, eq, coordinate_index(m, args[0]));
    else if (q == "forcing" && args.size() == 1) *value = sum_of(eq.forcing[coordinate_index(m, args[0])]);
    else if (q == "mass" && args.size() == 2)
        *value = eq.M[coordinate_index(m, args[0]) * eq.n + coordinate_index(m, args[1])];
    else if (q == "potential" && args.empty()) *value = sum_of(eq.potential);
    else if (q == "kinetic" && args.empty()) *value = eq.kinetic;
    else if (q == "kinetic" && args.size() == 1) {
        for (const auto &part : eq.kinetic_of)
            if (part.first == args[0]) *value = part.second;
        if (value->is_zero()) return false;
    } else
        return false;
    return true;
}

// Whether derived == expected at kPoints random points; prints the worst point otherwise.
bool agree(const MechModel &m, const ex &derived, const ex &expected, Random &rnd, const std::string &what)
{
    double worst = 0;
    std::string where;
    ExpressionTape tape(point_symbols(m));
    const size_t a_slot = tape.add(derived), b_slot = tape.add(expected);
    for (int k = 0; k < kPoints; ++k) {
        ModelPoint pt = draw_point(m, rnd);
        std::vector<double> qdd;
        for (size_t i = 0; i < m.coords.size(); ++i) qdd.push_back(rnd.uniform(-2, 2));
        tape.evaluate(point_values(m, pt, qdd));
        const long double a = tape[a_slot], b = tape[b_slot], scale = std::max(std::fabs(a), std::fabs(b));
        const double ratio = scale == 0 ? 0 : static_cast<double>(std::fabs(a - b) / scale);
        if (!(ratio <= worst)) worst = ratio, where = describe(m, pt);
    }
    if (worst <= kTolerance) return true;
    std::printf("FAIL %s: %s: textbook and hand-derived differ by %.3e relative at%s\n", m.name.c_str(), what.c_str(),
                worst, where.c_str());
    return false;
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s FILE.def...\n", argv[0]);
        return 2;
    }
    Random rnd;
    int failed = 0, lines = 0;
    std::set<std::string> hand_done;
    for (int f = 1; f < argc; ++f) {
        std::ifstream in(argv[f], std::ios::binary);
        if (!in) {
            std::fprintf(stderr, "%s: cannot read the model file\n", argv[f]);
            return 2;
        }
        std::stringstream text;
        text << in.rdbuf();
        try {
            for (const ModelAst &ast : parse_models(argv[f], text.str()).models) {
                if (!is_mechanical(ast)) continue;
                const MechModel m = build_mech_model(ast);
                // expect lines in generalized speeds are Kane's quantities, not the textbook's
                // Lagrange equations in the rates (mech_textbook_models checks those models)
                if (!m.speed_definitions.empty()) continue;
                // the textbook derivation has an inertial base and all coordinates (tests/moving
                // and tests/routh check moving bases and Routh reductions)
                if (m.base_w_pos.line || m.base_a_pos.line || !m.cyclic.empty()) continue;
                const TextbookEquations eq = textbook_lagrange(m);
                int held = 0, checked = 0;
                for (const ExpectLine &e : m.expects) {
                    ex derived;
                    if (!textbook_value(m, eq, *e.query, &derived)) continue;
                    ++checked;
                    std::string what = "expect line " + std::to_string(e.pos.line);
                    held += agree(m, derived, e.expected, rnd, what);
                }
                for (const HandEquation &h : kHand) {
                    if (m.name != h.model) continue;
                    ++checked;
                    hand_done.insert(h.model);
                    Symbols s = [&](const std::string &name) -> ex {
                        const ScopeEntry *entry = m.scope.find(name);
                        if (name.size() > 5 && name.compare(name.size() - 5, 5, "_ddot") == 0)
                            return m.accelerations[coordinate_index(m, name.substr(0, name.size() - 5))];
                        if (!entry) throw std::runtime_error("no name '" + name + "' in " + m.name);
                        return entry->value;
                    };
                    held += agree(m, eom_row(m, eq, 0), h.residual(s), rnd, std::string("the equation ") + h.text);
                }
                if (checked) std::printf("%s: %d of %d hand-derived equations hold for the textbook derivation\n", m.name.c_str(), held, checked);
                lines += checked;
                failed += checked - held;
            }
        } catch (const SourceError &e) {
            std::printf("FAIL %s\n", format_error(argv[f], e).c_str());
            return 1;
        } catch (const std::exception &e) {
            std::printf("FAIL %s: %s\n", argv[f], e.what());
            return 1;
        }
    }
    for (const HandEquation &h : kHand)
        if (!hand_done.count(h.model)) {
            std::printf("FAIL %s: no such model in the files given\n", h.model);
            ++failed;
        }
    std::printf("%d of %d hand-derived equations hold for the textbook derivation\n", lines - failed, lines);
    return failed == 0 && lines > 0 ? 0 : 1;
}
