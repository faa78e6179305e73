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

EquationsOfMotion derive_lagrange(const MechModel &m, ModelKinematics &k)
{
    const size_t n = m.coords.size();
    Derivatives &d = k.d;

    EquationsOfMotion s;
    s.model = &m;
    s.n = n;
    MassSums masses = mass_sums(m, k, n);
    s.M = masses.M;
    s.f = masses.f;
    s.kinetic = masses.kinetic;
    s.potential = masses.potential;
    for (const auto &v : m.speeds) s.kinematic.push_back(v.sym);

    std::vector<ex> forces = applied_forces(m, k, n, [](const ex &e) { return e; });
    s.applied = m.genforces;
    for (size_t i = 0; i < n; ++i) {
        s.applied[i] += forces[i];
        ex potential_dissipative = 0;  // -dU/dq - dD/dqdot
        for (const auto &U : m.potentials) potential_dissipative -= d.dq(i, U);
        for (const auto &D : m.dissipations) potential_dissipative -= d.dqd(i, D);
        s.f[i] += s.applied[i] + potential_dissipative;  // applied: genforces, forces, torques
    }
    for (const auto &U : m.potentials) s.potential += U;
    return s;
}

std::vector<ex> explicit_accelerations(const EquationsOfMotion &s)
{
    // qdd = adj(M) f / det(M), the cofactors written out: GiNaC's matrix::inverse normalizes
    // every pivot (gcd of multivariate trig polynomials), which takes minutes even at n = 3.
    const size_t n = s.n;
    auto M = [&](size_t i, size_t j) { return s.M[i * n + j]; };
    std::vector<ex> adj(n * n);
    ex det;
    if (n == 1) {
        adj[0] = 1;
        det = M(0, 0);
    } else if (n == 2) {
        adj = {M(1, 1), -M(0, 1), -M(1, 0), M(0, 0)};
        det = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
    } else {
        // adj[i][j] = cofactor C[j][i]
        for (size_t i = 0; i < 3; ++i)
            for (size_t j = 0; j < 3; ++j) {
                size_t r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
                adj[i * 3 + j] = M(r0, c0) * M(r1, c1) - M(r0, c1) * M(r1, c0);
            }
        det = M(0, 0) * adj[0] + M(0, 1) * adj[3] + M(0, 2) * adj[6];
    }
    std::vector<ex> out(n);
    for (size_t i = 0; i < n; ++i) {
        ex num = 0;
        for (size_t j = 0; j < n; ++j) num += adj[i * n + j] * s.f[j];
        out[i] = num / det;
    }
    return out;
}

}  // namespace eomgen
