#include "mechanics/kinematics.h"

#include "symbolic/matrix_ops.h"

namespace eomgen {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

template <class F>
matrix map_entries(const matrix &A, F f)
{
    matrix out(A.rows(), A.cols());
    for (unsigned i = 0; i < A.rows(); ++i)
        for (unsigned k = 0; k < A.cols(); ++k) out(i, k) = f(A(i, k));
    return out;
}

}  // namespace

SpeedMap rates_as_speeds(const MechModel &m)
{
    SpeedMap map{m.coordinate_rates, std::vector<ex>(m.coordinate_rates.begin(), m.coordinate_rates.end()), {}, {}};
    for (const auto &o : m.orientations) {
        const ex w[3] = {o.w[0], o.w[1], o.w[2]};
        std::vector<ex> r = orientation_rates(m, o, w);
        for (size_t i = 0; i < o.count; ++i) map.rates[o.first + i] = r[i];
        map.relative.insert(map.relative.end(), w, w + 3);
    }
    return map;
}

std::vector<ex> orientation_rates(const MechModel &m, const Orientation &o, const ex *w)
{
    std::vector<ex> q;
    for (size_t i = 0; i < o.count; ++i) q.push_back(m.coords[o.first + i].sym);
    if (o.quaternion)  // (s, v) (x) (0, w) / 2 = (-v.w, s w + v x w) / 2
        return {-(q[1] * w[0] + q[2] * w[1] + q[3] * w[2]) / 2, (q[0] * w[0] + q[2] * w[2] - q[3] * w[1]) / 2,
                (q[0] * w[1] + q[3] * w[0] - q[1] * w[2]) / 2, (q[0] * w[2] + q[1] * w[1] - q[2] * w[0]) / 2};
    // (C [w]x)_ij = sum_k C_ik [w]x_kj, [w]x = [[0, -w3, w2], [w3, 0, -w1], [-w2, w1, 0]]
    std::vector<ex> r;
    for (size_t i = 0; i < 3; ++i) {
        const ex &c1 = q[3 * i], &c2 = q[3 * i + 1], &c3 = q[3 * i + 2];
        r.push_back(c2 * w[2] - c3 * w[1]);
        r.push_back(c3 * w[0] - c1 * w[2]);
        r.push_back(c1 * w[1] - c2 * w[0]);
    }
    return r;
}

Derivatives::Derivatives(const MechModel &m, const SpeedMap &map)
    : rates_(map.rates), relative_(map.relative), links_(map.links), time_(m.time)
{
    for (const auto &q : m.coords) by_q_.emplace_back(q.sym);
    for (const auto &u : map.speeds) by_qd_.emplace_back(u);
}

matrix Derivatives::dq(size_t j, const matrix &A) { return map_entries(A, [&](const ex &e) { return dq(j, e); }); }
matrix Derivatives::dqd(size_t j, const matrix &A) { return map_entries(A, [&](const ex &e) { return dqd(j, e); }); }
matrix Derivatives::dt(const matrix &A) { return map_entries(A, [&](const ex &e) { return dt(e); }); }

ex Derivatives::rate(const ex &e)
{
    ex out = dt(e);
    for (size_t j = 0; j < rates_.size(); ++j) {
        ex d = dq(j, e);
        if (!d.is_zero()) out += d * rates_[j];
    }
    return out;
}

matrix Derivatives::rate(const matrix &A) { return map_entries(A, [&](const ex &e) { return rate(e); }); }

matrix Derivatives::relative_angular_velocity(size_t i) const
{
    matrix w(3, 1);
    for (unsigned k = 0; k < 3; ++k) w(k, 0) = relative_[3 * i + k];
    return w;
}

const LinkState &ChainKinematics::at(const Chain &c)
{
    if (!have_root_) {  // the base frame: turning with base_w, its origin accelerating with base_a
        root_.g = m_.gravity;
        if (!relative_) {
            root_.w = m_.base_w;
            root_.g = difference(m_.gravity, m_.base_a);
        }
        have_root_ = true;
    }
    std::vector<int> key;
    const LinkState *state = &root_;
    for (const Factor &f : c) {
        key.push_back(f.id);
        auto it = cache_.find(key);
        if (it == cache_.end()) {
            LinkState next = step(*state, f);
            for (const LinkMotion &l : d_.links())
                if (l.key == key) (l.angular ? next.w : next.v) = sum(l.value, base_transport(c, key.size(), l.angular));
            it = cache_.emplace(key, next).first;
        }
        state = &it->second;
    }
    return *state;
}

matrix ChainKinematics::velocity(const PointRef &p)
{
    const LinkState &s = at(p.chain);
    return sum(sum(s.v, cross3(s.w, p.offset)), d_.rate(p.offset));
}

matrix ChainKinematics::base_transport(const Chain &c, size_t length, bool angular) const
{
    if (relative_ || m_.base_w.is_zero_matrix()) return matrix(3, 1);
    const Chain link(c.begin(), c.begin() + static_cast<long>(length));
    if (angular) return in_axes_of(link, FrameVector{Chain{}, m_.base_w});
    matrix r = position_in(Chain{}, PointRef{link, matrix(3, 1)});
    return in_axes_of(link, FrameVector{Chain{}, cross3(m_.base_w, r)});
}

LinkState ChainKinematics::step(const LinkState &s, const Factor &f)
{
    LinkState n;
    if (f.rotation) {  // about an axis, or an orientation's rotation with its own w
        matrix Rt = f.R.transpose();
        const matrix relative = f.orientation >= 0 ? d_.relative_angular_velocity(static_cast<size_t>(f.orientation))
                                                   : scaled(f.axis, d_.rate(f.angle));
        n.w = sum(product(Rt, s.w), relative);
        n.v = product(Rt, s.v);
        n.g = product(Rt, s.g);
    } else {
        n.w = s.w;
        n.v = sum(sum(s.v, cross3(s.w, f.offset)), d_.rate(f.offset));
        n.g = s.g;
    }
    return n;
}

std::vector<matrix> partials(Derivatives &d, size_t n, const matrix &v)
{
    std::vector<matrix> out;
    for (size_t j = 0; j < n; ++j) out.push_back(d.dqd(j, v));
    return out;
}

std::vector<ex> changing_mass_forcing(Derivatives &d, size_t n, const MassElement &e)
{
    std::vector<ex> f(n, ex(0));
    ex mdot = d.rate(e.mass);
    if (!mdot.is_zero()) {
        ex half_vv = dot3(e.v, e.v) / 2;
        std::vector<matrix> V = partials(d, n, e.v);
        for (size_t i = 0; i < n; ++i) f[i] += d.dq(i, e.mass) * half_vv - mdot * dot3(V[i], e.v);
    }
    if (!e.inertia) return f;
    matrix Idot = d.rate(*e.inertia);
    bool changes = false;
    for (unsigned k = 0; k < 9; ++k) changes = changes || !Idot(k / 3, k % 3).is_zero();
    if (!changes) return f;
    matrix Idot_w = product(Idot, e.w);
    std::vector<matrix> W = partials(d, n, e.w);
    for (size_t i = 0; i < n; ++i)
        f[i] += dot3(e.w, product(d.dq(i, *e.inertia), e.w)) / 2 - dot3(W[i], Idot_w);
    return f;
}

MassSums mass_sums(const MechModel &m, ModelKinematics &k, size_t n, bool with_mass_forcing)
{
    Derivatives &d = k.d;
    ChainKinematics &kin = k.kin;
    MassSums s;
    // the terms of every entry of M and f, and of T, summed once at the end: adding them one by
    // one rebuilds a sum of k terms at every step (GiNaC copies and sorts the operands), O(n^4)
    // for M on an n-link chain
    std::vector<GiNaC::exvector> M_terms(with_mass_forcing ? n * n : 0), f_terms(with_mass_forcing ? n : 0);
    GiNaC::exvector kinetic_terms;
    auto add_term = [](GiNaC::exvector &terms, const ex &t) {
        if (!t.is_zero()) terms.push_back(t);
    };
    // Each mass: partial velocities V_i (and angular Omega_i) in its own frame's axes;
    // M_ij += m V_i.V_j + Omega_i.I Omega_j,  f_i += V_i.(m g - m a) + Omega_i.(-I alpha - w x I w)
    auto add_mass = [&](const ex &mass, const PointRef &at, const matrix *inertia) {
        const LinkState &link = kin.at(at.chain);
        matrix v = kin.velocity(at);
        matrix Iw = inertia ? product(*inertia, link.w) : matrix(3, 1);
        if (with_mass_forcing) {
            matrix a = sum(d.rate(v), cross3(link.w, v));  // inertial acceleration at udot = 0, body axes
            matrix load = scaled(difference(link.g, a), mass);
            std::vector<matrix> V = partials(d, n, v), W;
            matrix moment(3, 1);
            if (inertia) {
                W = partials(d, n, link.w);
                moment = scaled(sum(product(*inertia, d.rate(link.w)), cross3(link.w, Iw)), -1);
            }
            for (size_t i = 0; i < n; ++i) {
                matrix IWi = inertia ? product(*inertia, W[i]) : matrix(3, 1);
                for (size_t j = i; j < n; ++j) {
                    ex mij = mass * dot3(V[i], V[j]);
                    if (inertia) mij += dot3(W[j], IWi);
                    add_term(M_terms[i * n + j], mij);
                }
                add_term(f_terms[i], dot3(V[i], load));
                if (inertia) add_term(f_terms[i], dot3(W[i], moment));
            }
            std::vector<ex> changing = changing_mass_forcing(d, n, {mass, inertia, v, link.w});
            for (size_t i = 0; i < n; ++i) add_term(f_terms[i], changing[i]);
        }
        add_term(kinetic_terms, mass * dot3(v, v) / 2);
        if (inertia) add_term(kinetic_terms, dot3(link.w, Iw) / 2);
    };
    for (const auto &p : m.particles) add_mass(p.mass, p.at, nullptr);
    for (const auto &b : m.bodies) add_mass(b.mass, b.com, &b.inertia);
    auto summed = [](const GiNaC::exvector &terms) { return terms.empty() ? ex(0) : ex(GiNaC::add(terms)); };
    if (with_mass_forcing) {
        s.M.assign(n * n, ex(0));
        s.f.assign(n, ex(0));
        for (size_t i = 0; i < n; ++i) {
            s.f[i] = summed(f_terms[i]);
            for (size_t j = i; j < n; ++j) s.M[i * n + j] = summed(M_terms[i * n + j]);
            for (size_t j = 0; j < i; ++j) s.M[i * n + j] = s.M[j * n + i];
        }
    }
    s.kinetic = summed(kinetic_terms);
    // gravity and the base's translational inertial force -m base_a, uniform in base axes
    const matrix field = difference(m.gravity, m.base_a);
    for (const auto &p : m.particles) s.potential -= p.mass * dot3(field, p.r);
    for (const auto &b : m.bodies) s.potential -= b.mass * dot3(field, b.r_com);
    return s;
}

std::vector<ex> applied_forces(const MechModel &m, ModelKinematics &k, size_t n, const std::function<ex(const ex &)> &to_speeds)
{
    std::vector<ex> out(n, ex(0));
    auto in_speeds = [&](const matrix &v) {
        matrix r(3, 1);
        for (unsigned i = 0; i < 3; ++i) r(i, 0) = to_speeds(v(i, 0));
        return r;
    };
    for (const auto &F : m.forces) {
        std::vector<matrix> V = partials(k.d, n, k.kin.velocity(F.at));
        matrix Fb = in_speeds(in_axes_of(F.at.chain, F.local));
        for (size_t i = 0; i < n; ++i) out[i] += dot3(V[i], Fb);
    }
    for (const auto &T : m.torques) {
        std::vector<matrix> W = partials(k.d, n, k.kin.at(T.body).w);
        matrix tb = in_speeds(in_axes_of(T.body, T.local));
        for (size_t i = 0; i < n; ++i) out[i] += dot3(W[i], tb);
    }
    return out;
}

}  // namespace eomgen
