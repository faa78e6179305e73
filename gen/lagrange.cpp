#include "lagrange.h"

#include <map>

#include "derivative.h"

namespace eomgen {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

ex dot3(const matrix &a, const matrix &b)
{
    return a(0, 0) * b(0, 0) + a(1, 0) * b(1, 0) + a(2, 0) * b(2, 0);
}

matrix cross3(const matrix &a, const matrix &b)
{
    matrix c(3, 1);
    c(0, 0) = a(1, 0) * b(2, 0) - a(2, 0) * b(1, 0);
    c(1, 0) = a(2, 0) * b(0, 0) - a(0, 0) * b(2, 0);
    c(2, 0) = a(0, 0) * b(1, 0) - a(1, 0) * b(0, 0);
    return c;
}

matrix column(const matrix &A, unsigned j)
{
    matrix c(A.rows(), 1);
    for (unsigned i = 0; i < A.rows(); ++i) c(i, 0) = A(i, j);
    return c;
}

// One memoizing differentiator per coordinate, per speed and for time, shared by every quantity of
// the model, so that kinematics shared between bodies are differentiated once.
class Derivatives {
public:
    explicit Derivatives(const MechModel &m) : time_(m.time)
    {
        for (const auto &q : m.coords) by_q_.emplace_back(q.sym);
        for (const auto &v : m.speeds) by_qd_.emplace_back(v.sym);
    }
    ex dq(size_t j, const ex &e) { return by_q_[j](e); }
    ex dqd(size_t j, const ex &e) { return by_qd_[j](e); }
    ex dt(const ex &e) { return time_(e); }
    matrix dq(size_t j, const matrix &A) { return map(A, [&](const ex &e) { return dq(j, e); }); }
    matrix dt(const matrix &A) { return map(A, [&](const ex &e) { return dt(e); }); }

    // d/dt along the motion with qdd = 0: sum_j dA/dq_j qd_j + dA/dt (+ dA/dqd_j * 0)
    matrix rate(const MechModel &m, const matrix &A)
    {
        matrix out = dt(A);
        for (size_t j = 0; j < m.coords.size(); ++j) out = out.add(dq(j, A).mul_scalar(m.speeds[j].sym));
        return out;
    }

private:
    template <class F>
    static matrix map(const matrix &A, F f)
    {
        matrix out(A.rows(), A.cols());
        for (unsigned i = 0; i < A.rows(); ++i)
            for (unsigned k = 0; k < A.cols(); ++k) out(i, k) = f(A(i, k));
        return out;
    }
    std::vector<Differentiator> by_q_, by_qd_;
    Differentiator time_;
};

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

struct MassElement {
    ex mass;
    matrix Jv;       // 3xn
    matrix v;        // 3x1 velocity
    matrix abar;     // 3x1 acceleration at qdd = 0
    bool rigid = false;
    matrix Jw;       // 3xn body axes
    matrix w;        // 3x1 body axes
    matrix alphabar; // 3x1
    matrix I;        // 3x3 body axes
};

matrix jacobian_of(Derivatives &d, const MechModel &m, const matrix &r)
{
    matrix J(3, static_cast<unsigned>(m.coords.size()));
    for (size_t j = 0; j < m.coords.size(); ++j) {
        matrix c = d.dq(j, r);
        for (unsigned i = 0; i < 3; ++i) J(i, static_cast<unsigned>(j)) = c(i, 0);
    }
    return J;
}

matrix angular_jacobian_of(Derivatives &d, const MechModel &m, const matrix &R)
{
    matrix J(3, static_cast<unsigned>(m.coords.size()));
    for (size_t j = 0; j < m.coords.size(); ++j) {
        matrix c = vee_of_RtdR(R, d.dq(j, R));
        for (unsigned i = 0; i < 3; ++i) J(i, static_cast<unsigned>(j)) = c(i, 0);
    }
    return J;
}

matrix velocity_from(const MechModel &m, Derivatives &d, const matrix &J, const matrix &r)
{
    matrix v = d.dt(r);
    for (size_t j = 0; j < m.coords.size(); ++j) v = v.add(column(J, static_cast<unsigned>(j)).mul_scalar(m.speeds[j].sym));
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
    return vee_of_RtdR(R, d.rate(m, R));
}

MassMatrixSystem derive_lagrange(const MechModel &m)
{
    const size_t n = m.coords.size();
    Derivatives d(m);
    std::vector<MassElement> elements;
    for (const auto &p : m.particles) {
        MassElement e;
        e.mass = p.mass;
        e.Jv = jacobian_of(d, m, p.r);
        e.v = velocity_from(m, d, e.Jv, p.r);
        e.abar = d.rate(m, e.v);
        elements.push_back(e);
    }
    for (const auto &b : m.bodies) {
        MassElement e;
        e.mass = b.mass;
        e.Jv = jacobian_of(d, m, b.r_com);
        e.v = velocity_from(m, d, e.Jv, b.r_com);
        e.abar = d.rate(m, e.v);
        e.rigid = true;
        e.Jw = angular_jacobian_of(d, m, b.R);
        e.w = vee_of_RtdR(b.R, d.rate(m, b.R));
        e.alphabar = d.rate(m, e.w);
        e.I = b.inertia;
        elements.push_back(e);
    }

    MassMatrixSystem s;
    s.model = &m;
    s.n = n;
    s.M.assign(n * n, ex(0));
    s.f.assign(n, ex(0));
    s.kinetic = 0;
    s.potential = 0;
    for (const auto &e : elements) {
        matrix load = m.gravity.mul_scalar(e.mass).sub(e.abar.mul_scalar(e.mass));  // m g - m abar
        matrix Iw, moment;
        if (e.rigid) {
            Iw = e.I.mul(e.w);
            moment = e.I.mul(e.alphabar).add(cross3(e.w, Iw)).mul_scalar(-1);  // -(I alphabar + w x I w)
        }
        for (size_t i = 0; i < n; ++i) {
            matrix Ji = column(e.Jv, static_cast<unsigned>(i));
            matrix Jwi = e.rigid ? column(e.Jw, static_cast<unsigned>(i)) : matrix(3, 1);
            matrix IJwi = e.rigid ? e.I.mul(Jwi) : matrix(3, 1);
            for (size_t j = i; j < n; ++j) {
                ex mij = e.mass * dot3(Ji, column(e.Jv, static_cast<unsigned>(j)));
                if (e.rigid) mij += dot3(column(e.Jw, static_cast<unsigned>(j)), IJwi);
                s.M[i * n + j] += mij;
            }
            s.f[i] += dot3(Ji, load);
            if (e.rigid) s.f[i] += dot3(Jwi, moment);
        }
        s.kinetic += e.mass * dot3(e.v, e.v) / 2;
        if (e.rigid) s.kinetic += dot3(e.w, Iw) / 2;
    }
    for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < i; ++j) s.M[i * n + j] = s.M[j * n + i];

    for (const auto &p : m.particles) s.potential -= p.mass * dot3(m.gravity, p.r);
    for (const auto &b : m.bodies) s.potential -= b.mass * dot3(m.gravity, b.r_com);
    s.applied = m.genforces;
    for (const auto &F : m.forces) {
        matrix J = jacobian_of(d, m, F.point);
        for (size_t i = 0; i < n; ++i) s.applied[i] += dot3(column(J, static_cast<unsigned>(i)), F.F);
    }
    for (const auto &T : m.torques) {
        matrix Jw = angular_jacobian_of(d, m, T.R_body);
        matrix tau_body = T.R_body.transpose().mul(T.tau);
        for (size_t i = 0; i < n; ++i) s.applied[i] += dot3(column(Jw, static_cast<unsigned>(i)), tau_body);
    }
    for (size_t i = 0; i < n; ++i) {
        s.f[i] += s.applied[i];
        for (const auto &U : m.potentials) s.f[i] -= d.dq(i, U);
        for (const auto &D : m.dissipations) s.f[i] -= d.dqd(i, D);
    }
    for (const auto &U : m.potentials) s.potential += U;
    return s;
}

MassMatrixJacobians derive_mass_matrix_jacobians(const MassMatrixSystem &s)
{
    const MechModel &m = *s.model;
    const size_t n = s.n, nx = 2 * n, nu = m.inputs.size();
    // r = f - M a with a fixed: dr/dx is exactly the bracket of d qdd/dx
    std::vector<ex> r(n);
    for (size_t i = 0; i < n; ++i) {
        ex Ma = 0;
        for (size_t j = 0; j < n; ++j) Ma += s.M[i * n + j] * m.accelerations[j];
        r[i] = s.f[i] - Ma;
    }
    MassMatrixJacobians J;
    J.Gx.assign(n * nx, ex(0));
    J.Gu.assign(n * nu, ex(0));
    for (size_t j = 0; j < nx; ++j) {
        Differentiator d(j < n ? m.coords[j].sym : m.speeds[j - n].sym);
        for (size_t i = 0; i < n; ++i) J.Gx[i * nx + j] = j < n ? d(r[i]) : d(s.f[i]);  // M does not depend on qdot
    }
    for (size_t j = 0; j < nu; ++j) {
        Differentiator d(m.inputs[j].sym);
        for (size_t i = 0; i < n; ++i) J.Gu[i * nu + j] = d(s.f[i]);
    }
    return J;
}

std::vector<ex> explicit_accelerations(const MassMatrixSystem &s)
{
    const size_t n = s.n;
    matrix M(static_cast<unsigned>(n), static_cast<unsigned>(n)), f(static_cast<unsigned>(n), 1);
    for (size_t i = 0; i < n; ++i) {
        f(static_cast<unsigned>(i), 0) = s.f[i];
        for (size_t j = 0; j < n; ++j) M(static_cast<unsigned>(i), static_cast<unsigned>(j)) = s.M[i * n + j];
    }
    // adjugate / determinant: no pivoting on symbolic entries (n <= 3 only)
    matrix inv = M.inverse(GiNaC::solve_algo::gauss);
    matrix a = inv.mul(f);
    std::vector<ex> out(n);
    for (size_t i = 0; i < n; ++i) out[i] = a(static_cast<unsigned>(i), 0);
    return out;
}

}  // namespace eomgen
