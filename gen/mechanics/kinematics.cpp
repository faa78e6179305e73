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

Derivatives::Derivatives(const MechModel &m) : m_(m), time_(m.time)
{
    for (const auto &q : m.coords) by_q_.emplace_back(q.sym);
    for (const auto &v : m.speeds) by_qd_.emplace_back(v.sym);
}

matrix Derivatives::dq(size_t j, const matrix &A) { return map_entries(A, [&](const ex &e) { return dq(j, e); }); }
matrix Derivatives::dqd(size_t j, const matrix &A) { return map_entries(A, [&](const ex &e) { return dqd(j, e); }); }
matrix Derivatives::dt(const matrix &A) { return map_entries(A, [&](const ex &e) { return dt(e); }); }

ex Derivatives::rate(const ex &e)
{
    ex out = dt(e);
    for (size_t j = 0; j < m_.coords.size(); ++j) {
        ex d = dq(j, e);
        if (!d.is_zero()) out += d * m_.speeds[j].sym;
    }
    return out;
}

matrix Derivatives::rate(const matrix &A) { return map_entries(A, [&](const ex &e) { return rate(e); }); }

const LinkState &ChainKinematics::at(const Chain &c)
{
    if (!have_root_) {
        root_.g = m_.gravity;
        have_root_ = true;
    }
    std::vector<int> key;
    const LinkState *state = &root_;
    for (const Factor &f : c) {
        key.push_back(f.id);
        auto it = cache_.find(key);
        if (it == cache_.end()) it = cache_.emplace(key, step(*state, f)).first;
        state = &it->second;
    }
    return *state;
}

matrix ChainKinematics::velocity(const PointRef &p)
{
    const LinkState &s = at(p.chain);
    return sum(sum(s.v, cross3(s.w, p.offset)), d_.rate(p.offset));
}

LinkState ChainKinematics::step(const LinkState &s, const Factor &f)
{
    LinkState n;
    if (f.rotation) {
        matrix Rt = f.R.transpose();
        n.w = sum(product(Rt, s.w), scaled(f.axis, d_.rate(f.angle)));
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

}  // namespace eomgen
