#include "mechanics/lagrange.h"

#include "mechanics/kinematics.h"
#include "symbolic/matrix_ops.h"

namespace eomgen {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

matrix column(const matrix &A, unsigned j)
{
    matrix c(A.rows(), 1);
    for (unsigned i = 0; i < A.rows(); ++i) c(i, 0) = A(i, j);
    return c;
}

// Body-axes angular velocity pieces from R: w = vee(R^T Rdot).
matrix vee_of_RtdR(const matrix &R, const matrix &dR)
{
    matrix S = R.transpose().mul(dR);
    matrix w(3, 1);
    // S is skew-symmetric in exact arithmetic; averaging the two halves keeps rounding symmetric
    w(0, 0) = (S(2, 1) - S(1, 2)) / 2;
    w(1, 0) = (S(0, 2) - S(2, 0)) / 2;
    w(2, 0) = (S(1, 0) - S(0, 1)) / 2;
    return w;
}


matrix jacobian_of(Derivatives &d, const MechModel &m, const matrix &r)
{
    matrix J(3, static_cast<unsigned>(m.coords.size()));
    for (size_t j = 0; j < m.coords.size(); ++j) {
        matrix c = d.dq(j, r);
        for (unsigned i = 0; i < 3; ++i) J(i, static_cast<unsigned>(j)) = c(i, 0);
    }
    return J;
}

matrix velocity_from(const MechModel &m, Derivatives &d, const matrix &J, const matrix &r)
{
    matrix v = d.dt(r);
    for (size_t j = 0; j < m.coords.size(); ++j) v = v.add(column(J, static_cast<unsigned>(j)).mul_scalar(m.coordinate_rates[j]));
    return v;
}

}  // namespace

matrix point_jacobian(const MechModel &m, const matrix &r)
{
    Derivatives d(m);
    return jacobian_of(d, m, r);
}

matrix point_velocity(const MechModel &m, const matrix &r)
{
    Derivatives d(m);
    return velocity_from(m, d, jacobian_of(d, m, r), r);
}

matrix body_angular_velocity(const MechModel &m, const matrix &R)
{
    Derivatives d(m);
    return vee_of_RtdR(R, d.rate(R));
}

EquationsOfMotion derive_lagrange(const MechModel &m, ModelKinematics &k, bool defer_mass_forcing)
{
    const size_t n = m.coords.size();
    Derivatives &d = k.d;

    EquationsOfMotion s;
    s.model = &m;
    s.n = n;
    MassSums masses = mass_sums(m, k, n, !defer_mass_forcing);
    s.kinetic = masses.kinetic;
    s.potential = masses.potential;
    for (const auto &v : m.speeds) s.kinematic.push_back(v.sym);

    std::vector<ex> forces = applied_forces(m, k, n, [](const ex &e) { return e; });
    s.applied = m.genforces;
    std::vector<ex> rest(n);  // f less the mass sums'
    for (size_t i = 0; i < n; ++i) {
        s.applied[i] += forces[i];
        ex potential_dissipative = 0;  // -dU/dq - dD/dqdot
        for (const auto &U : m.potentials) potential_dissipative -= d.dq(i, U);
        for (const auto &D : m.dissipations) potential_dissipative -= d.dqd(i, D);
        rest[i] = s.applied[i] + potential_dissipative;  // applied: genforces, forces, torques
    }
    if (defer_mass_forcing) {
        defer_mass_sums(s, rest);
    } else {
        s.M = masses.M;
        for (size_t i = 0; i < n; ++i) masses.f[i] += rest[i];
        s.f = masses.f;
    }
    for (const auto &U : m.potentials) s.potential += U;
    return s;
}

void defer_mass_sums(EquationsOfMotion &s, const std::vector<ex> &rest)
{
    const MechModel *m = s.model;
    const size_t n = s.n;
    std::array<DeferredExprs, 2> Mf = DeferredExprs::pair([m, n, rest]() {
        // kinematics of its own: the derivation's may be gone by the first read
        ModelKinematics k(*m);
        MassSums masses = mass_sums(*m, k, n);
        for (size_t i = 0; i < n; ++i) masses.f[i] += rest[i];
        return std::array<std::vector<ex>, 2>{std::move(masses.M), std::move(masses.f)};
    });
    s.M = Mf[0];
    s.f = Mf[1];
}

std::vector<ex> explicit_accelerations(const EquationsOfMotion &s)
{
    // qdd = adj(M) f / det(M)
    const size_t n = s.n;
    const Adjugate a = small_adjugate(n, [&](size_t i, size_t j) { return s.M[i * n + j]; });
    const std::vector<ex> &adj = a.adj;
    const ex &det = a.det;
    std::vector<ex> out(n);
    for (size_t i = 0; i < n; ++i) {
        ex num = 0;
        for (size_t j = 0; j < n; ++j) num += adj[i * n + j] * s.f[j];
        out[i] = num / det;
    }
    return out;
}

}  // namespace eomgen
