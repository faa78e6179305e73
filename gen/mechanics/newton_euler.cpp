#include "mechanics/newton_euler.h"

#include "symbolic/functions.h"
#include "symbolic/matrix_ops.h"

#include <algorithm>
#include <map>

namespace eomgen {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

// Inertial angular acceleration and origin acceleration of a frame, in its own axes, with qdd = a.
struct LinkAcceleration {
    matrix alpha = matrix(3, 1), acc = matrix(3, 1);
};

// Force and moment (about the frame's origin) that a subtree exerts, in the frame's axes.
struct LinkLoad {
    matrix force = matrix(3, 1), moment = matrix(3, 1);
};

class NewtonEuler {
public:
    NewtonEuler(const MechModel &m, Derivatives &d, ChainKinematics &kin, const std::vector<ex> &qdd)
        : m_(m), d_(d), kin_(kin), qdd_(qdd), residual_(m.coords.size(), ex(0))
    {
        // the base frame's angular acceleration; its origin's acceleration is in the root's g
        root_.alpha = d_.rate(m_.base_w);
    }

    std::vector<ex> run()
    {
        for (const auto &p : m_.particles) add_mass(p.mass, p.at, nullptr);
        for (const auto &b : m_.bodies) add_mass(b.mass, b.com, &b.inertia);
        for (const auto &F : m_.forces) {
            matrix Fc = in_axes_of(F.at.chain, F.local);
            add_load(F.at, Fc, matrix(3, 1));
        }
        for (const auto &T : m_.torques) add_load(PointRef{T.body, matrix(3, 1)}, matrix(3, 1), in_axes_of(T.body, T.local));
        backward();
        return residual_;
    }

private:
    // d2/dt2 of an expression (or vector) along the motion with qdd = a.
    ex second_rate(const ex &e)
    {
        ex first = d_.rate(e), out = d_.rate(first);
        for (size_t j = 0; j < m_.coords.size(); ++j) {
            ex d = d_.dqd(j, first);
            if (!d.is_zero()) out += d * qdd_[j];
        }
        return out;
    }
    matrix second_rate(const matrix &A)
    {
        matrix out(A.rows(), A.cols());
        for (unsigned i = 0; i < A.rows(); ++i) out(i, 0) = second_rate(A(i, 0));
        return out;
    }

    // Acceleration of a point moving in a frame: acc + alpha x r + w x (w x r) + 2 w x rdot + rddot.
    matrix point_acceleration(const LinkState &s, const LinkAcceleration &a, const matrix &r)
    {
        matrix acc = sum(sum(a.acc, cross3(a.alpha, r)), cross3(s.w, cross3(s.w, r)));
        return sum(sum(acc, scaled(cross3(s.w, d_.rate(r)), 2)), second_rate(r));
    }

    const LinkAcceleration &acceleration(const Chain &c)
    {
        std::vector<int> key;
        const LinkAcceleration *state = &root_;
        Chain prefix;
        for (const Factor &f : c) {
            const LinkState &parent = kin_.at(prefix);
            key.push_back(f.id);
            prefix.push_back(f);
            auto it = accelerations_.find(key);
            if (it == accelerations_.end()) it = accelerations_.emplace(key, step(parent, *state, f)).first;
            if (!nodes_.count(key)) nodes_.emplace(key, Node{f, LinkLoad{}});
            state = &it->second;
        }
        return *state;
    }

    //   rotation R about k by theta: alpha' = R^T alpha + k thetaddot + (R^T w) x k thetadot, acc' = R^T acc
    //   translation by p:            alpha' = alpha, acc' = acc + alpha x p + w x (w x p) + 2 w x pdot + pddot
    LinkAcceleration step(const LinkState &parent, const LinkAcceleration &a, const Factor &f)
    {
        LinkAcceleration n;
        if (f.rotation) {
            matrix Rt = f.R.transpose();
            ex rate = d_.rate(f.angle);
            n.alpha = sum(sum(product(Rt, a.alpha), scaled(f.axis, second_rate(f.angle))), cross3(product(Rt, parent.w), scaled(f.axis, rate)));
            n.acc = product(Rt, a.acc);
        } else {
            n.alpha = a.alpha;
            n.acc = point_acceleration(parent, a, f.offset);
        }
        return n;
    }

    // A load applied at a point of a frame; a point that moves in its frame takes its share of
    // the virtual work directly.
    void add_load(const PointRef &at, const matrix &force, const matrix &moment)
    {
        acceleration(at.chain);  // registers the chain's prefixes
        LinkLoad &l = at.chain.empty() ? root_load_ : nodes_.at(key_of(at.chain)).load;
        l.force = sum(l.force, force);
        l.moment = sum(sum(l.moment, cross3(at.offset, force)), moment);
        for (size_t i = 0; i < residual_.size(); ++i) residual_[i] += dot3(d_.dq(i, at.offset), force);
    }

    // load = m (g - acc), moment about the centre of mass -(I alpha + w x I w); a mass or
    // inertia that changes with q or t adds terms that do not involve the accelerations
    void add_mass(const ex &mass, const PointRef &at, const matrix *inertia)
    {
        const LinkState &s = kin_.at(at.chain);
        const LinkAcceleration &a = acceleration(at.chain);
        matrix load = scaled(difference(s.g, point_acceleration(s, a, at.offset)), mass), moment(3, 1);
        if (inertia) moment = scaled(sum(product(*inertia, a.alpha), cross3(s.w, product(*inertia, s.w))), -1);
        add_load(at, load, moment);
        std::vector<ex> changing = changing_mass_forcing(d_, residual_.size(), {mass, inertia, kin_.velocity(at), s.w});
        for (size_t i = 0; i < residual_.size(); ++i) residual_[i] += changing[i];
    }

    // From the tips to the root: each factor takes the virtual work of the subtree it carries,
    // then hands the subtree's load to its parent frame.
    void backward()
    {
        std::vector<std::vector<int>> keys;
        for (const auto &kv : nodes_) keys.push_back(kv.first);
        std::stable_sort(keys.begin(), keys.end(), [](const auto &a, const auto &b) { return a.size() > b.size(); });
        for (const auto &key : keys) {
            const Node &node = nodes_.at(key);
            const Factor &f = node.factor;
            const LinkLoad &l = node.load;
            std::vector<int> parent_key(key.begin(), key.end() - 1);
            LinkLoad &up = parent_key.empty() ? root_load_ : nodes_.at(parent_key).load;
            for (size_t i = 0; i < residual_.size(); ++i) {
                if (f.rotation) {
                    ex c = d_.dq(i, f.angle);
                    if (!c.is_zero()) residual_[i] += c * dot3(f.axis, l.moment);
                } else {
                    residual_[i] += dot3(d_.dq(i, f.offset), l.force);
                }
            }
            // the subtree's load handed on as grouped sums: GiNaC would flatten a component that
            // a rotation passes unchanged (the moment about a revolute joint's own axis) into the
            // parent's sum, so that link i's would hold a term per link below it, O(n^2) terms
            // on an n-link chain and O(n^3) operations for M's derivatives
            const matrix force = GiNaC::ex_to<matrix>(grouped(l.force)), moment = GiNaC::ex_to<matrix>(grouped(l.moment));
            if (f.rotation) {
                up.force = sum(up.force, product(f.R, force));
                up.moment = sum(up.moment, product(f.R, moment));
            } else {
                up.force = sum(up.force, force);
                up.moment = sum(sum(up.moment, moment), cross3(f.offset, force));
            }
        }
    }

    static std::vector<int> key_of(const Chain &c)
    {
        std::vector<int> key;
        for (const Factor &f : c) key.push_back(f.id);
        return key;
    }

    struct Node {
        Factor factor;  // the last factor of the prefix
        LinkLoad load;
    };
    const MechModel &m_;
    Derivatives &d_;
    ChainKinematics &kin_;
    const std::vector<ex> &qdd_;
    std::vector<ex> residual_;
    LinkAcceleration root_;
    LinkLoad root_load_;
    std::map<std::vector<int>, LinkAcceleration> accelerations_;
    std::map<std::vector<int>, Node> nodes_;
};

}  // namespace

std::vector<ex> newton_euler_residual(const MechModel &m, Derivatives &d, ChainKinematics &kin, const std::vector<ex> &qdd_values)
{
    return NewtonEuler(m, d, kin, qdd_values).run();
}

void add_newton_euler_residual(const MechModel &m, ModelKinematics &k, EquationsOfMotion &s)
{
    Derivatives &d = k.d;
    ChainKinematics &kin = k.kin;
    s.residual = newton_euler_residual(m, d, kin, std::vector<ex>(m.accelerations.begin(), m.accelerations.end()));
    for (size_t i = 0; i < s.residual.size(); ++i) {
        s.residual[i] += m.genforces[i];  // the forces and torques are in it
        for (const auto &U : m.potentials) s.residual[i] -= d.dq(i, U);
        for (const auto &D : m.dissipations) s.residual[i] -= d.dqd(i, D);
    }
}

}  // namespace eomgen
