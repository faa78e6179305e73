#include "emit/articulated.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "mechanics/kinematics.h"
#include "symbolic/dependence.h"
#include "symbolic/matrix_ops.h"

namespace eomgen {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

using namespace spatial;

struct Link {
    int parent = -1;  // index into the links, -1: the base
    M6 X = zero36();  // motion vectors from the parent's frame to this one's
    int coord = -1;   // the coordinate whose joint this is
    V6 S = zero6();   // the joint's motion per unit rate
    bool rotation = false;                          // X = diag(E, E), else a translation by offset
    std::array<Scaled, 3> offset{kZero, kZero, kZero};
    V6 prescribed_v = zero6(), c_joint = zero6();  // a prescribed transform's motion and its rate
    M6 inertia = zero36();
    V6 applied = zero6();  // forces and torques on the link, about its origin
    // The diagonal bound's sums over the link and its descendants (ArticulatedDynamics::
    // diagonal_bound): sum |m|, sum of the squared offsets (masses from their links' origins,
    // translations from their parents'), the most offsets on a path from the origin to a mass,
    // sum of |J_jk| of the bodies' inertias; unbounded: a translation by a coordinate or by a
    // function of t below the origin. hop: the squared offset of a constant translation.
    Scaled mass_abs = kZero, reach = kZero, spin = kZero, hop = kZero;
    int terms = 0;
    bool unbounded = false, moving_offset = false;
    // the recursion's quantities
    V6 v = zero6(), c = zero6(), pA = zero6(), U = zero6(), Ud = zero6(), a = zero6(), vJ = zero6();  // Ud = U / D
    M6 IA = zero36(), IC = zero36();  // articulated and composite inertias
    Scaled D = kZero, Dinv = kZero, w = kZero;
};

class Builder {
public:
    Builder(EmissionDag &e, const MechModel &m, const EquationsOfMotion &s)
        : e_(e), m_(m), s_(s), al_(e.dag), joint_of_(m.coords.size(), -1)
    {
        for (const auto &q : m.coords) coords_.push_back(q.sym);
        for (const auto &r : m.coordinate_rates) others_.push_back(r);
        for (const auto &u : m.speeds) others_.push_back(u.sym);
        for (const auto &u : m.inputs) others_.push_back(u.sym);
        others_.push_back(m.time);
    }

    std::optional<ArticulatedDynamics> run()
    {
        if (!admissible_model()) return std::nullopt;
        for (const auto &p : m_.particles)
            if (!add_mass(p.mass, p.at, nullptr)) return std::nullopt;
        for (const auto &b : m_.bodies)
            if (!add_mass(b.mass, b.com, &b.inertia)) return std::nullopt;
        for (const auto &F : m_.forces) {
            if (!constant(F.at.offset)) return std::nullopt;
            const int l = link_of(F.at.chain);
            if (l == kRejected) return std::nullopt;
            if (l < 0) continue;  // on the base: no work
            const matrix Fc = in_axes_of(F.at.chain, F.local);
            Scaled f[3], r[3];
            for (unsigned k = 0; k < 3; ++k) f[k] = e_.dag.from_ginac(Fc(k, 0)), r[k] = e_.dag.from_ginac(F.at.offset(k, 0));
            const auto n = al_.cross(r, f);
            V6 load{n[0], n[1], n[2], f[0], f[1], f[2]};
            links_[static_cast<size_t>(l)].applied = al_.add(links_[static_cast<size_t>(l)].applied, load);
        }
        for (const auto &T : m_.torques) {
            const int l = link_of(T.body);
            if (l == kRejected) return std::nullopt;
            if (l < 0) continue;
            const matrix tau = in_axes_of(T.body, T.local);
            V6 load = zero6();
            for (unsigned k = 0; k < 3; ++k) load[k] = e_.dag.from_ginac(tau(k, 0));
            links_[static_cast<size_t>(l)].applied = al_.add(links_[static_cast<size_t>(l)].applied, load);
        }
        for (int j : joint_of_)
            if (j < 0) return std::nullopt;  // a coordinate no link turns or moves
        return recursion();
    }

private:
    static constexpr int kRejected = -2;

    bool admissible_model() const
    {
        if (s_.residual.empty() || !s_.speeds_are_rates || !s_.dependent.empty() || m_.explicit_form) return false;
        if (!m_.orientations.empty() || s_.n != m_.coords.size()) return false;
        if (!m_.base_w.is_zero_matrix() || !m_.base_a.is_zero_matrix()) return false;
        for (unsigned k = 0; k < 3; ++k)
            if (depends(m_.gravity(k, 0), coords_) || depends(m_.gravity(k, 0), rates_and_inputs())) return false;
        for (size_t j = 0; j < m_.coords.size(); ++j)
            if (!s_.kinematic[j].is_equal(m_.coordinate_rates[j])) return false;
        return true;
    }

    std::vector<ex> rates_and_inputs() const { return std::vector<ex>(others_.begin(), others_.end() - 1); }

    static bool depends(const ex &e, const std::vector<ex> &syms) { return depends_on_any(e, syms); }
    // free of the coordinates, rates, speeds, inputs and time
    bool constant(const ex &e) const { return !depends(e, coords_) && !depends(e, others_); }
    bool constant(const matrix &A) const
    {
        for (unsigned i = 0; i < A.rows(); ++i)
            for (unsigned k = 0; k < A.cols(); ++k)
                if (!constant(A(i, k))) return false;
        return true;
    }

    V6 converted(const matrix &angular, const matrix &linear)
    {
        V6 r;
        for (unsigned k = 0; k < 3; ++k) r[k] = e_.dag.from_ginac(angular(k, 0)), r[3 + k] = e_.dag.from_ginac(linear(k, 0));
        return r;
    }

    // the link of the chain's frame (-1: the base), creating the links of its prefixes
    int link_of(const Chain &c)
    {
        std::vector<int> key;
        int parent = -1;
        for (const Factor &f : c) {
            key.push_back(f.id);
            auto it = index_.find(key);
            if (it == index_.end()) {
                auto seen = factor_key_.find(f.id);
                if (seen != factor_key_.end() && seen->second != key) return kRejected;
                factor_key_[f.id] = key;
                Link l;
                l.parent = parent;
                if (!joint(f, static_cast<int>(links_.size()), l)) return kRejected;
                links_.push_back(l);
                it = index_.emplace(key, static_cast<int>(links_.size()) - 1).first;
            }
            parent = it->second;
        }
        return parent;
    }

    // The factor's transform and joint: the coordinate it depends on (at most one), linearly with
    // a constant coefficient; what remains of it is prescribed, a function of t.
    bool joint(const Factor &f, int link, Link &l)
    {
        if (f.rotation && f.orientation >= 0) return false;
        matrix value = f.offset;
        if (f.rotation) {
            value = matrix(1, 1);
            value(0, 0) = f.angle;
        }
        for (unsigned k = 0; k < value.rows(); ++k)
            if (depends(value(k, 0), rates_and_inputs())) return false;
        int coord = -1;
        for (size_t j = 0; j < coords_.size(); ++j)
            for (unsigned k = 0; k < value.rows(); ++k)
                if (value(k, 0).has(coords_[j])) {
                    if (coord >= 0 && coord != static_cast<int>(j)) return false;
                    coord = static_cast<int>(j);
                }
        matrix rate(value.rows(), 1), rest = value;
        if (coord >= 0) {
            const GiNaC::symbol &q = GiNaC::ex_to<GiNaC::symbol>(coords_[static_cast<size_t>(coord)]);
            for (unsigned k = 0; k < value.rows(); ++k) {
                rate(k, 0) = value(k, 0).diff(q);
                rest(k, 0) = (value(k, 0) - rate(k, 0) * q).expand();
                if (!constant(rate(k, 0)) || rest(k, 0).has(q)) return false;
            }
            if (joint_of_[static_cast<size_t>(coord)] >= 0) return false;
            joint_of_[static_cast<size_t>(coord)] = link;
        }
        l.coord = coord;
        l.rotation = f.rotation;
        matrix b_dot(value.rows(), 1), b_ddot(value.rows(), 1);
        for (unsigned k = 0; k < value.rows(); ++k) {
            b_dot(k, 0) = rest(k, 0).diff(m_.time);
            b_ddot(k, 0) = b_dot(k, 0).diff(m_.time);
        }
        const matrix zero(3, 1);
        if (f.rotation) {
            l.S = coord >= 0 ? converted(scaled(f.axis, rate(0, 0)), zero) : zero6();
            l.prescribed_v = converted(scaled(f.axis, b_dot(0, 0)), zero);
            l.c_joint = converted(scaled(f.axis, b_ddot(0, 0)), zero);
            for (unsigned i = 0; i < 3; ++i)
                for (unsigned k = 0; k < 3; ++k) {
                    const Scaled r = e_.dag.from_ginac(f.R(k, i));  // R^T: parent axes to the link's
                    l.X[i * 6 + k] = l.X[(3 + i) * 6 + 3 + k] = r;
                }
        } else {
            l.S = coord >= 0 ? converted(zero, rate) : zero6();
            l.prescribed_v = converted(zero, b_dot);
            l.c_joint = converted(zero, b_ddot);
            // (w, v) -> (w, v - p x w)
            std::array<Scaled, 3> &p = l.offset;
            for (unsigned k = 0; k < 3; ++k) p[k] = e_.dag.from_ginac(f.offset(k, 0));
            l.moving_offset = coord >= 0 || !constant(f.offset);
            l.hop = al_.sum({al_.mul(p[0], p[0]), al_.mul(p[1], p[1]), al_.mul(p[2], p[2])});
            for (size_t i = 0; i < 6; ++i) l.X[i * 6 + i] = {1, Dag::kOne};
            // -[p]x = [[0, p3, -p2], [-p3, 0, p1], [p2, -p1, 0]] in the lower left block
            l.X[3 * 6 + 1] = p[2], l.X[3 * 6 + 2] = {-p[1].c, p[1].node};
            l.X[4 * 6 + 0] = {-p[2].c, p[2].node}, l.X[4 * 6 + 2] = p[0];
            l.X[5 * 6 + 0] = p[1], l.X[5 * 6 + 1] = {-p[0].c, p[0].node};
        }
        return true;
    }

    // the spatial inertia about the link's origin of a mass at offset c with inertia Ic about it:
    // [[Ic + m ((c.c) 1 - c c^T), m [c]x], [m [c]x^T, m 1]]
    bool add_mass(const ex &mass, const PointRef &at, const matrix *inertia)
    {
        if (!constant(mass) || !constant(at.offset) || (inertia && !constant(*inertia))) return false;
        const int l = link_of(at.chain);
        if (l == kRejected) return false;
        if (l < 0) return true;  // fixed in the base: no dynamics
        const matrix &c = at.offset;
        const ex cc = c(0, 0) * c(0, 0) + c(1, 0) * c(1, 0) + c(2, 0) * c(2, 0);
        matrix cx(3, 3);
        cx(0, 1) = -c(2, 0), cx(0, 2) = c(1, 0), cx(1, 0) = c(2, 0), cx(1, 2) = -c(0, 0), cx(2, 0) = -c(1, 0), cx(2, 1) = c(0, 0);
        M6 &I = links_[static_cast<size_t>(l)].inertia;
        for (unsigned i = 0; i < 3; ++i)
            for (unsigned k = 0; k < 3; ++k) {
                ex rot = mass * ((i == k ? cc : ex(0)) - c(i, 0) * c(k, 0));
                if (inertia) rot += (*inertia)(i, k);
                I[i * 6 + k] = al_.add(I[i * 6 + k], e_.dag.from_ginac(rot.expand()));
                const Scaled mc = e_.dag.from_ginac((mass * cx(i, k)).expand());
                I[i * 6 + 3 + k] = al_.add(I[i * 6 + 3 + k], mc);
                I[(3 + k) * 6 + i] = I[i * 6 + 3 + k];
            }
        const Scaled ms = e_.dag.from_ginac(mass);
        for (unsigned i = 0; i < 3; ++i) I[(3 + i) * 6 + 3 + i] = al_.add(I[(3 + i) * 6 + 3 + i], ms);
        Link &link = links_[static_cast<size_t>(l)];
        link.mass_abs = al_.add(link.mass_abs, magnitude(ms));
        const Scaled cc_node = e_.dag.from_ginac(cc.expand());
        if (!Algebra::zero(cc_node)) link.reach = al_.add(link.reach, cc_node), link.terms = std::max(link.terms, 1);
        if (inertia)
            for (unsigned i = 0; i < 3; ++i)
                for (unsigned k = 0; k < 3; ++k) link.spin = al_.add(link.spin, magnitude(e_.dag.from_ginac((*inertia)(i, k))));
        return true;
    }

    // |s| on the DAG
    Scaled magnitude(const Scaled &s)
    {
        if (Algebra::zero(s)) return kZero;
        if (s.node == Dag::kOne) return {std::fabs(s.c), Dag::kOne};
        return {std::fabs(s.c), e_.dag.apply(Builtin::abs, {s.node}).node};
    }

    // B >= S.I^C S = M_ii for the joint of link l from its subtree's sums (see Link), or nothing
    // where the subtree's distances from the axis are unbounded. A rotation, S = (s, 0): each mass
    // contributes m |r x s|^2 <= |m| |r|^2 |s|^2, with |r| at most the sum of the k <= terms offsets
    // on its path, so |r|^2 <= terms * reach (Cauchy-Schwarz), and each body's rotated inertia
    // s.E^T J E s <= |s|^2 max_j sum_k |J_jk| <= |s|^2 spin; so B = |s|^2 (mass_abs terms reach +
    // spin). A translation, S = (0, s): M_ii = |s|^2 sum m exactly, B = |s|^2 mass_abs.
    std::optional<Scaled> diagonal_bound(const Link &l)
    {
        const bool rotation = l.rotation;
        Scaled ss = kZero;
        for (size_t k = 0; k < 3; ++k) ss = al_.add(ss, al_.mul(l.S[rotation ? k : 3 + k], l.S[rotation ? k : 3 + k]));
        if (!rotation) return al_.mul(ss, l.mass_abs);
        if (l.unbounded) return std::nullopt;
        const Scaled masses = al_.mul(l.mass_abs, al_.mul(l.reach, {static_cast<double>(l.terms), Dag::kOne}));
        return al_.mul(ss, al_.add(masses, l.spin));
    }

    std::optional<ArticulatedDynamics> recursion()
    {
        Derivatives d(m_);
        const size_t n = m_.coords.size();
        std::vector<Scaled> tau(n), rate(n);
        for (size_t i = 0; i < n; ++i) {
            ex t = m_.genforces[i];
            for (const auto &U : m_.potentials) t -= d.dq(i, U);
            for (const auto &D : m_.dissipations) t -= d.dqd(i, D);
            tau[i] = e_.dag.from_ginac(t);
            rate[i] = e_.dag.from_ginac(s_.kinematic[i]);
        }
        for (Link &l : links_) {  // outward: velocities, bias accelerations, the links' own loads
            const V6 vp = l.parent < 0 ? zero6() : links_[static_cast<size_t>(l.parent)].v;
            l.vJ = l.prescribed_v;
            if (l.coord >= 0) l.vJ = al_.add(l.vJ, al_.scale(l.S, rate[static_cast<size_t>(l.coord)]));
            l.v = al_.add(al_.times(l.X, vp), l.vJ);
            l.c = al_.add(l.c_joint, al_.cross_motion(l.v, l.vJ));
            l.IA = l.IC = l.inertia;
            l.pA = al_.add(al_.cross_force(l.v, al_.times(l.inertia, l.v)), al_.scale(l.applied, {-1, Dag::kOne}));
        }
        ArticulatedDynamics out{std::vector<Scaled>(n, kZero), std::vector<Scaled>(n, kZero), std::vector<Scaled>(n, kZero), {}, {}, zero6(),
                                std::vector<Scaled>(n, kZero)};
        for (size_t r = links_.size(); r-- > 0;) {  // inward: articulated and composite inertias, bias forces
            Link &l = links_[r];
            if (l.coord >= 0) {
                const size_t i = static_cast<size_t>(l.coord);
                out.diagonal[i] = al_.dot(l.S, al_.times(l.IC, l.S));
                out.diagonal_bound[i] = diagonal_bound(l).value_or(out.diagonal[i]);
            }
            M6 Ia = l.IA;
            V6 pa = l.pA;
            if (l.coord >= 0) {
                l.U = al_.times(l.IA, l.S);
                l.D = al_.dot(l.S, l.U);
                l.Dinv = al_.inverse(l.D);
                l.w = al_.sub(tau[static_cast<size_t>(l.coord)], al_.dot(l.S, l.pA));
                for (size_t i = 0; i < 6; ++i) l.Ud[i] = al_.over(l.U[i], l.D, l.Dinv);
                for (size_t i = 0; i < 6; ++i)
                    for (size_t j = i; j < 6; ++j)
                        Ia[i * 6 + j] = Ia[j * 6 + i] = al_.sub(l.IA[i * 6 + j], al_.times_over(l.U[i], l.U[j], l.D, l.Dinv));
                pa = al_.add(al_.add(pa, al_.times(Ia, l.c)), al_.scale(l.Ud, l.w));
            } else {
                pa = al_.add(pa, al_.times(Ia, l.c));
            }
            if (l.parent < 0) continue;
            Link &up = links_[static_cast<size_t>(l.parent)];
            const bool hop = !l.rotation && !Algebra::zero(l.hop);
            up.mass_abs = al_.add(up.mass_abs, l.mass_abs);
            up.spin = al_.add(up.spin, l.spin);
            up.reach = al_.add(up.reach, hop ? al_.add(l.reach, l.hop) : l.reach);
            up.terms = std::max(up.terms, l.terms + (hop ? 1 : 0));
            up.unbounded = up.unbounded || l.unbounded || (!l.rotation && l.moving_offset);
            const M6 moved = al_.congruence(l.X, Ia), composite = al_.moved_composite(l.IC, l.X, l.rotation, l.offset);
            for (size_t i = 0; i < 36; ++i) up.IA[i] = al_.add(up.IA[i], moved[i]), up.IC[i] = al_.add(up.IC[i], composite[i]);
            up.pA = al_.add(up.pA, al_.times(l.X, pa, true));
        }
        V6 base = zero6();  // the base accelerates against gravity
        for (unsigned k = 0; k < 3; ++k) {
            const Scaled g = e_.dag.from_ginac(m_.gravity(k, 0));
            base[3 + k] = {-g.c, g.node};
        }
        for (Link &l : links_) {  // outward: accelerations
            const V6 ap = al_.add(al_.times(l.X, l.parent < 0 ? base : links_[static_cast<size_t>(l.parent)].a), l.c);
            l.a = ap;
            if (l.coord < 0) continue;
            const Scaled udot = al_.mul(al_.sub(l.w, al_.dot(l.U, ap)), l.Dinv);
            l.a = al_.add(ap, al_.scale(l.S, udot));
            out.udot[static_cast<size_t>(l.coord)] = udot;
            out.pivots[static_cast<size_t>(l.coord)] = l.D;
        }
        for (const Link &l : links_)
            out.links.push_back({l.parent, l.coord, l.X, l.S, l.Ud, l.Dinv, l.inertia, l.applied, l.v, l.c, l.vJ});
        out.tau = tau;
        out.base = base;
        return out;
    }

    EmissionDag &e_;
    const MechModel &m_;
    const EquationsOfMotion &s_;
    Algebra al_;
    std::vector<ex> coords_, others_;  // others_: rates, speeds, inputs, then time
    std::vector<int> joint_of_;        // per coordinate, its link
    std::vector<Link> links_;          // parents before children
    std::map<std::vector<int>, int> index_;
    std::map<int, std::vector<int>> factor_key_;
};

}  // namespace

std::optional<ArticulatedDynamics> articulated_dynamics(EmissionDag &e, const MechModel &m, const EquationsOfMotion &s)
{
    return Builder(e, m, s).run();
}

}  // namespace eomgen
