// routh_second_route.cpp - rpend_routh (routh.def) against the Euler-Lagrange equations of its
// Routhian, derived here by a second route in GiNaC: T transcribed by hand (the disc's centre
// moves on a sphere of radius L; its angular velocity in the disc's axes is that of the arm,
// [theta', psi' sin theta, psi' cos theta], plus phi' about the axis), p_phi = dT/dphi' = C solved
// for phi', R = T - U - C phi', and d/dt dR/dq' - dR/dq = Q for q = psi, theta (Q_theta = tau -
// c theta', from the genforce and the damper) solved for the accelerations. Compared with the
// emitted rhs at random states and parameters.
#include <ginac/ginac.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "rpend_routh.h"

using namespace GiNaC;

int main()
{
    symbol psi("psi"), th("theta"), psid("psid"), thd("thd"), phid("phid"), psidd("psidd"), thdd("thdd");
    symbol m("m"), L("L"), J1("J1"), J3("J3"), g("g"), c("c"), C("C"), tau("tau");
    ex w1 = thd, w2 = psid * sin(th), w3 = psid * cos(th) + phid;
    ex T = m * L * L / 2 * (thd * thd + psid * psid * pow(sin(th), 2)) + J1 / 2 * (w1 * w1 + w2 * w2) + J3 / 2 * w3 * w3;
    ex U = -m * g * L * cos(th);
    ex rate = lsolve(T.diff(phid) == C, phid);
    ex R = (T - U - C * phid).subs(phid == rate);
    // d/dt of a function of (psi, theta, psid, thd)
    auto ddt = [&](const ex &e) { return e.diff(psi) * psid + e.diff(th) * thd + e.diff(psid) * psidd + e.diff(thd) * thdd; };
    ex eq_psi = ddt(R.diff(psid)) - R.diff(psi);
    ex eq_th = ddt(R.diff(thd)) - R.diff(th) - (tau - c * thd);
    ex sol = lsolve(lst{eq_psi == 0, eq_th == 0}, lst{psidd, thdd});

    std::mt19937_64 gen(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto draw = [&](double lo, double hi) { return lo + (hi - lo) * unit(gen); };
    int failures = 0;
    double worst = 0;
    for (int k = 0; k < 200; ++k) {
        rpend_routh_params p;
        rpend_routh_default_params(&p);
        p.m = draw(0.5, 2), p.L = draw(0.2, 1), p.J1 = draw(0.005, 0.05), p.J3 = draw(0.005, 0.05), p.c = draw(0, 0.1);
        p.C = draw(-1, 1);
        double x[4] = {draw(-3, 3), draw(0.2, 2.9), draw(-2, 2), draw(-2, 2)}, u[1] = {draw(-1, 1)}, xdot[4];
        if (rpend_routh_rhs(0.0, x, u, &p, xdot) != EOM_OK) {
            std::printf("rpend_routh_rhs failed at point %d\n", k);
            return 1;
        }
        exmap at{{psi, x[0]}, {th, x[1]}, {psid, x[2]}, {thd, x[3]}, {m, p.m}, {L, p.L}, {J1, p.J1}, {J3, p.J3},
                 {g, p.g}, {c, p.c}, {C, p.C}, {tau, u[0]}};
        double ref[2];
        for (int i = 0; i < 2; ++i) ref[i] = ex_to<numeric>(evalf(sol.op(i).rhs().subs(at))).to_double();
        for (int i = 0; i < 2; ++i) {
            double err = std::fabs(xdot[2 + i] - ref[i]) / std::fmax(1.0, std::fabs(ref[i]));
            worst = std::fmax(worst, err);
            if (err > 1e-11) {
                std::printf("point %d: acceleration %d emitted %.17g, Euler-Lagrange of the Routhian %.17g\n", k, i, xdot[2 + i], ref[i]);
                ++failures;
            }
        }
        if (xdot[0] != x[2] || xdot[1] != x[3]) ++failures;
    }
    std::printf("rpend_routh vs the Euler-Lagrange equations of its Routhian (GiNaC): 200 points, worst rel err %.2e\n", worst);
    return failures ? 1 : 0;
}
