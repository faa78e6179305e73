// routh_linearize.cpp - `eomgen linearize`'s derivation of a Routh model (routh.def's rpend_routh,
// with the spin eliminated): its state is the reduced one, and A, B at the initial state agree
// with central differences of the compiled reduced rhs.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lang/parser.h"
#include "linearize/linearization.h"
#include "rpend_routh.h"

using namespace eomgen;

int main(int argc, char **argv)
{
    if (argc != 2) return 2;
    std::ifstream in(argv[1]);
    std::stringstream text;
    text << in.rdbuf();
    FileAst f = parse_models(argv[1], text.str());
    int failures = 0;
    for (const auto &ast : f.models) {
        if (ast.name != "rpend_routh") continue;
        DerivedModel d = derive_for_analysis(ast);
        if (d.sys().states.size() != RPEND_ROUTH_NX) {
            std::printf("linearize sees %zu states, the reduced model has %d\n", d.sys().states.size(), RPEND_ROUTH_NX);
            return 1;
        }
        OperatingPoint pt = initial_point(d.sys());
        std::vector<double> x = doubles(pt.x), u = doubles(pt.u), p = doubles(pt.p);
        Eigen::VectorXd xdot;
        Eigen::MatrixXd A, B;
        NumericJacobians(d).evaluate(x, u, p, xdot, A, B);
        rpend_routh_params par;
        rpend_routh_default_params(&par);  // the model's defaults, as the point's parameters
        double worst = 0;
        auto fd = [&](std::vector<double> &v, size_t j, const Eigen::MatrixXd &ours) {
            double f1[RPEND_ROUTH_NX], f2[RPEND_ROUTH_NX];
            const double h = 1e-6 * std::fmax(1.0, std::fabs(v[j])), v0 = v[j];
            v[j] = v0 + h;
            rpend_routh_rhs(0, x.data(), u.data(), &par, f1);
            v[j] = v0 - h;
            rpend_routh_rhs(0, x.data(), u.data(), &par, f2);
            v[j] = v0;
            for (int i = 0; i < RPEND_ROUTH_NX; ++i) {
                const double diff = std::fabs(ours(i, static_cast<long>(j)) - (f1[i] - f2[i]) / (2 * h));
                worst = std::fmax(worst, diff);
                if (diff > 1e-6 * std::fmax(1.0, std::fabs(ours(i, static_cast<long>(j))))) ++failures;
            }
        };
        for (size_t j = 0; j < x.size(); ++j) fd(x, j, A);
        for (size_t j = 0; j < u.size(); ++j) fd(u, j, B);
        std::printf("rpend_routh: linearize's A, B vs central differences of the reduced rhs: worst abs err %.2e\n", worst);
        return failures ? 1 : 0;
    }
    std::printf("no model rpend_routh\n");
    return 1;
}
