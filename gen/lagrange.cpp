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
    matrix dqd(size_t j, const matrix &A) { return map(A, [&](const ex &e) { return dqd(j, e); }); }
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

namespace {

// Angular velocity, origin velocity and gravity of a frame, all in the frame's own axes.
struct LinkState {
    matrix w = matrix(3, 1), v = matrix(3, 1), g = matrix(3, 1);
};

// Propagates LinkState along chains, factor by factor, caching every prefix so that links shared
// by several bodies are computed once:
//   rotation R about k by theta:  w' = R^T w + k thetadot,  v' = R^T v,  g' = R^T g
//   translation by p:             w' = w,  v' = v + w x p + pdot,  g' = g
class ChainKinematics {
public:
    ChainKinematics(const MechModel &m, Derivatives &d) : m_(m), d_(d) {}

    const LinkState &at(const Chain &c)
    {
        std::vector<int> key;
        const LinkState *state = &root();
        for (const Factor &f : c) {
            key.push_back(f.id);
            auto it = cache_.find(key);
            if (it == cache_.end()) it = cache_.emplace(key, step(*state, f)).first;
            state = &it->second;
        }
        return *state;
    }

    // Body-axes velocity of a point given in a frame's axes.
    matrix velocity(const PointRef &p)
    {
        const LinkState &s = at(p.chain);
        return s.v.add(cross3(s.w, p.offset)).add(d_.rate(m_, p.offset));
    }

private:
    const LinkState &root()
    {
        if (!have_root_) {
            root_.g = m_.gravity;
            have_root_ = true;
        }
        return root_;
    }
    LinkState step(const LinkState &s, const Factor &f)
    {
        LinkState n;
        if (f.rotation) {
            matrix Rt = f.R.transpose();
            ex rate = d_.dt(f.angle);
            for (size_t j = 0; j < m_.coords.size(); ++j) rate += d_.dq(j, f.angle) * m_.speeds[j].sym;
            n.w = Rt.mul(s.w).add(f.axis.mul_scalar(rate));
            n.v = Rt.mul(s.v);
            n.g = Rt.mul(s.g);
        } else {
            n.w = s.w;
            n.v = s.v.add(cross3(s.w, f.offset)).add(d_.rate(m_, f.offset));
            n.g = s.g;
        }
        return n;
    }
    const MechModel &m_;
    Derivatives &d_;
    LinkState root_;
    bool have_root_ = false;
    std::map<std::vector<int>, LinkState> cache_;
};

// A vector given in the axes of `from` expressed in the axes of `to`: up `from`'s own factors to
// the common prefix of the two chains, then down `to`'s.
matrix in_axes_of(const Chain &to, const FrameVector &given)
{
    const Chain &from = given.axes;
    size_t common = 0;
    while (common < to.size() && common < from.size() && to[common].id == from[common].id) ++common;
    matrix v = given.v;
    for (size_t i = from.size(); i-- > common;) v = from[i].R.mul(v);
    for (size_t i = common; i < to.size(); ++i) v = to[i].R.transpose().mul(v);
    return v;
}

// The coefficients of the speeds in a vector linear in them: partial velocities.
std::vector<matrix> partials(Derivatives &d, size_t n, const matrix &v)
{
    std::vector<matrix> out;
    for (size_t j = 0; j < n; ++j) out.push_back(d.dqd(j, v));
    return out;
}

}  // namespace

MassMatrixSystem derive_lagrange(const MechModel &m)
{
    const size_t n = m.coords.size();
    Derivatives d(m);
    ChainKinematics kin(m, d);

    MassMatrixSystem s;
    s.model = &m;
    s.n = n;
    s.M.assign(n * n, ex(0));
    s.f.assign(n, ex(0));
    s.kinetic = 0;
    s.potential = 0;
    s.applied = m.genforces;

    // Each mass: partial velocities V_i (and angular Omega_i) in its own frame's axes;
    // M_ij += m V_i.V_j + Omega_i.I Omega_j,  f_i += V_i.(m g - m a) + Omega_i.(-I alpha - w x I w)
    auto add_mass = [&](const ex &mass, const PointRef &at, const matrix *inertia) {
        const LinkState &link = kin.at(at.chain);
        matrix v = kin.velocity(at);
        matrix a = d.rate(m, v).add(cross3(link.w, v));  // inertial acceleration at qdd = 0, body axes
        matrix load = link.g.sub(a).mul_scalar(mass);
        std::vector<matrix> V = partials(d, n, v), W;
        matrix moment(3, 1), Iw(3, 1);
        if (inertia) {
            W = partials(d, n, link.w);
            Iw = inertia->mul(link.w);
            moment = inertia->mul(d.rate(m, link.w)).add(cross3(link.w, Iw)).mul_scalar(-1);
        }
        for (size_t i = 0; i < n; ++i) {
            matrix IWi = inertia ? inertia->mul(W[i]) : matrix(3, 1);
            for (size_t j = i; j < n; ++j) {
                ex mij = mass * dot3(V[i], V[j]);
                if (inertia) mij += dot3(W[j], IWi);
                s.M[i * n + j] += mij;
            }
            s.f[i] += dot3(V[i], load);
            if (inertia) s.f[i] += dot3(W[i], moment);
        }
        s.kinetic += mass * dot3(v, v) / 2;
        if (inertia) s.kinetic += dot3(link.w, Iw) / 2;
    };
    for (const auto &p : m.particles) add_mass(p.mass, p.at, nullptr);
    for (const auto &b : m.bodies) add_mass(b.mass, b.com, &b.inertia);
    for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < i; ++j) s.M[i * n + j] = s.M[j * n + i];

    for (const auto &F : m.forces) {
        std::vector<matrix> V = partials(d, n, kin.velocity(F.at));
        matrix Fb = in_axes_of(F.at.chain, F.local);
        for (size_t i = 0; i < n; ++i) s.applied[i] += dot3(V[i], Fb);
    }
    for (const auto &T : m.torques) {
        std::vector<matrix> W = partials(d, n, kin.at(T.body).w);
        matrix tb = in_axes_of(T.body, T.local);
        for (size_t i = 0; i < n; ++i) s.applied[i] += dot3(W[i], tb);
    }
    for (const auto &p : m.particles) s.potential -= p.mass * dot3(m.gravity, p.r);
    for (const auto &b : m.bodies) s.potential -= b.mass * dot3(m.gravity, b.r_com);
    for (size_t i = 0; i < n; ++i) {
        s.f[i] += s.applied[i];
        for (const auto &U : m.potentials) s.f[i] -= d.dq(i, U);
        for (const auto &D : m.dissipations) s.f[i] -= d.dqd(i, D);
    }
    for (const auto &U : m.potentials) s.potential += U;
    return s;
}

std::vector<ex> explicit_accelerations(const MassMatrixSystem &s)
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
