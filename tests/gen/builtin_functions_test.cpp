// builtin_functions_test.cpp - every entry of the function table (gen/symbolic/builtin_functions.h)
// against itself by independent routes, at points where the entry says it is smooth:
//  - the derivative by GiNaC (derivative.cpp on the entry's GiNaC construction), the derivative on
//    the DAG (Dag::derivative of its conversion) and a central finite difference of the entry's
//    double value (libm, as the emitted C computes it) agree, by each argument;
//  - the DAG conversion of the construction evaluates to the double value;
//  - the value at 50 digits (the expect checks' evaluation) agrees with the double value, and with
//    GiNaC's own evaluation of the construction at 50 digits;
//  - a language name and arity reach the parser's list, and a helper's C text defines its C name.
#include "ir/dag.h"
#include "symbolic/builtin_functions.h"
#include "symbolic/derivative.h"
#include "symbolic/functions.h"

#include <cln/real.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace eomgen;

int failures = 0;

void check(bool ok, const std::string &what)
{
    if (!ok) {
        std::printf("FAIL %s\n", what.c_str());
        ++failures;
    }
}

bool close(double got, double want, double rel)
{
    return std::isfinite(got) && std::fabs(got - want) <= rel * std::max(1.0, std::fabs(want));
}

cln::cl_N exact(double v) { return cln::rational(cln::cl_R(cln::cl_DF(v))); }

double to_double(const GiNaC::ex &e)
{
    const GiNaC::ex v = e.evalf();
    if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) return NAN;
    return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

// The value of node s of the DAG with the variables' values by C spelling, calls by the table.
double dag_value(const Dag &dag, Scaled s, const std::map<std::string, double> &vars)
{
    std::vector<double> v(dag.size());
    for (size_t id = 0; id < dag.size(); ++id) {  // operands are older than the nodes using them
        const Node &n = dag.at(static_cast<int>(id));
        switch (n.op) {
        case NodeOp::Num: v[id] = n.num; break;
        case NodeOp::Var: v[id] = vars.at(n.name); break;
        case NodeOp::Add:
            v[id] = n.num;
            for (size_t i = 0; i < n.kids.size(); ++i) v[id] += n.coefs[i] * v[static_cast<size_t>(n.kids[i])];
            break;
        case NodeOp::Mul:
            v[id] = n.num;
            for (size_t i = 0; i < n.kids.size(); ++i) v[id] *= std::pow(v[static_cast<size_t>(n.kids[i])], n.exps[i]);
            break;
        case NodeOp::Call: {
            std::vector<double> args;
            for (int k : n.kids) args.push_back(v[static_cast<size_t>(k)]);
            v[id] = builtin(n.fn).value(args.data());
            break;
        }
        }
    }
    return s.c * v[static_cast<size_t>(s.node)];
}

// Smooth at v and a little way along each axis, so that the finite difference stays inside.
bool well_inside(const BuiltinFunction &f, const double *v)
{
    if (!f.smooth_at(v)) return false;
    for (unsigned i = 0; i < f.arity; ++i)
        for (double step : {-0.02, 0.02}) {
            double w[2] = {v[0], v[1]};
            w[i] += step;
            if (!f.smooth_at(w)) return false;
        }
    return true;
}

void check_entry(const BuiltinFunction &f, std::mt19937 &rng)
{
    const std::string name(!f.name.empty() ? f.name : !f.c_name.empty() ? f.c_name : "group");
    // The arguments are x_i + 1/4: sums, so that the group is one (of a symbol it is the symbol).
    const GiNaC::symbol x0("x0"), x1("x1");
    const GiNaC::symbol xs[2] = {x0, x1};
    GiNaC::exvector args;
    for (unsigned i = 0; i < f.arity; ++i) args.push_back(xs[i] + GiNaC::numeric(1, 4));
    const GiNaC::ex e = f.build(args);

    std::uniform_real_distribution<double> uniform(-1.3, 1.3);
    int points = 0;
    for (int attempt = 0; attempt < 10000 && points < 5; ++attempt) {
        double v[2] = {uniform(rng), uniform(rng)};
        if (!well_inside(f, v)) continue;
        ++points;
        const double xv[2] = {v[0] - 0.25, v[1] - 0.25};
        v[0] = xv[0] + 0.25, v[1] = xv[1] + 0.25;  // the arguments' values at x, rounded
        char where[96];
        std::snprintf(where, sizeof where, " at (%.17g, %.17g)", v[0], v[1]);
        const std::string at = name + where;

        GiNaC::lst point;
        std::map<std::string, double> vars;
        for (unsigned i = 0; i < f.arity; ++i) {
            // as 50-digit floats: of exact rationals, GiNaC's evaluation of a power splits off the
            // integer part of the exponent and loses digits
            point.append(xs[i] == GiNaC::numeric(exact(xv[i])).evalf());
            vars[xs[i].get_name()] = xv[i];
        }
        const double value = f.value(v);

        // the DAG's conversion of the construction, and 50 digits against double
        Dag dag;
        for (unsigned i = 0; i < f.arity; ++i) dag.bind(xs[i], xs[i].get_name());
        const Scaled converted = dag.from_ginac(e);
        check(close(dag_value(dag, converted, vars), value, 1e-15), at + ": the DAG conversion's value");
        cln::cl_N exact_args[2];
        for (unsigned i = 0; i < f.arity; ++i) exact_args[i] = exact(xv[i]) + cln::cl_I(1) / cln::cl_I(4);
        const GiNaC::numeric precise(precise_value(f, exact_args));
        check(close(precise.to_double(), value, 1e-15), at + ": the 50-digit value against the double one");
        const GiNaC::ex by_ginac = e.subs(point).evalf();
        check(GiNaC::is_a<GiNaC::numeric>(by_ginac) &&
                  abs(GiNaC::ex_to<GiNaC::numeric>(by_ginac) - precise) <= GiNaC::numeric(1, 10) * GiNaC::pow(GiNaC::numeric(10), -45) *
                                                                                (1 + abs(precise)),
              at + ": the 50-digit value against GiNaC's evaluation");

        for (unsigned i = 0; i < f.arity; ++i) {
            const std::string d = at + ", d/da" + std::to_string(i);
            const double h = 1e-6;
            double up[2] = {v[0], v[1]}, down[2] = {v[0], v[1]};
            up[i] += h, down[i] -= h;
            const double fd = (f.value(up) - f.value(down)) / (2 * h);
            const double by_ginac_d = to_double(derivative(e, xs[i]).subs(point));
            const double by_dag = dag_value(dag, dag.derivative(converted, dag.variable(xs[i])), vars);
            check(close(by_ginac_d, fd, 1e-6), d + ": GiNaC's derivative against the finite difference");
            check(close(by_dag, by_ginac_d, 1e-12), d + ": the DAG's derivative against GiNaC's");
        }
    }
    check(points == 5, name + ": no points where it is smooth");

    if (!f.name.empty()) {
        size_t lo = 0, hi = 0;
        check(is_language_function(name, &lo, &hi) && lo == f.arity && hi == f.arity, name + ": arity in the language");
        check((" " + language_function_list() + " ").find(" " + name + " ") != std::string::npos,
              name + ": in the list of known functions");
    }
    if (f.c_helper != nullptr)
        check(std::strstr(f.c_helper, ("static {{real}} " + std::string(f.c_name) + "(").c_str()) != nullptr,
              name + ": the helper defines " + std::string(f.c_name));
}

}  // namespace

std::string text(const GiNaC::ex &e)
{
    std::ostringstream os;
    os << e;
    return os.str();
}

int main()
{
    GiNaC::Digits = 50;
    std::mt19937 rng(2026);
    size_t n = 0;
    for (const BuiltinFunction &f : builtin_functions()) {
        check(&builtin(f.id) == &f, "builtin(id) finds the entry");
        check_entry(f, rng);
        ++n;
    }
    {
        // GiNaC's abs of a complex exp is exp(real_part(x)), which no C function computes; for a
        // real x, |exp(x)| = exp(x) and |exp(x) sin(x)| = exp(x) |sin(x)| (by hand).
        const GiNaC::symbol x("x");
        const GiNaC::ex abs_exp = builtin(Builtin::abs).build({GiNaC::exp(x)});
        const GiNaC::ex abs_product = builtin(Builtin::abs).build({GiNaC::exp(2 * x) * GiNaC::sin(x)});
        for (const GiNaC::ex &e : {abs_exp, abs_product})
            check(!e.has(GiNaC::real_part(GiNaC::wild())) && !e.has(GiNaC::imag_part(GiNaC::wild())),
                  "abs builds no real_part or imag_part: " + text(e));
        const double xv = -0.7;
        const GiNaC::ex at = x == xv;
        check(std::fabs(GiNaC::ex_to<GiNaC::numeric>(abs_exp.subs(at).evalf()).to_double() - std::exp(xv)) < 1e-15,
              "abs(exp(x)) = exp(x) at x = -0.7: " + text(abs_exp));
        check(std::fabs(GiNaC::ex_to<GiNaC::numeric>(abs_product.subs(at).evalf()).to_double() -
                        std::exp(2 * xv) * std::fabs(std::sin(xv))) < 1e-15,
              "abs(exp(2x) sin(x)) = exp(2x) |sin(x)| at x = -0.7: " + text(abs_product));
    }
    std::printf("%zu functions, %d failures\n", n, failures);
    return failures == 0 ? 0 : 1;
}
