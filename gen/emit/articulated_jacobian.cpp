#include "emit/articulated_jacobian.h"

#include <map>

#include "emit/print_context.h"

namespace eomgen {

using namespace spatial;

std::vector<Scaled> articulated_solve(Dag &dag, const std::vector<ArticulatedLink> &links, const std::vector<Scaled> &b,
                                      const std::vector<V6> &loads)
{
    Algebra al(dag);
    std::vector<V6> p = loads.empty() ? std::vector<V6>(links.size(), zero6()) : loads, acc(links.size(), zero6());
    std::vector<Scaled> w(links.size(), kZero), z(b.size(), kZero);
    for (size_t r = links.size(); r-- > 0;) {  // inward: the joint forces, moved to the base
        const ArticulatedLink &l = links[r];
        V6 pa = p[r];
        if (l.coord >= 0) {
            w[r] = al.sub(b[static_cast<size_t>(l.coord)], al.dot(l.S, p[r]));
            pa = al.add(pa, al.scale(l.Ud, w[r]));
        }
        if (l.parent >= 0) p[static_cast<size_t>(l.parent)] = al.add(p[static_cast<size_t>(l.parent)], al.times(l.X, pa, true));
    }
    for (size_t r = 0; r < links.size(); ++r) {  // outward: the accelerations
        const ArticulatedLink &l = links[r];
        acc[r] = l.parent < 0 ? zero6() : al.times(l.X, acc[static_cast<size_t>(l.parent)]);
        if (l.coord < 0) continue;
        const Scaled zi = al.sub(al.mul(w[r], l.Dinv), al.dot(l.Ud, acc[r]));
        acc[r] = al.add(acc[r], al.scale(l.S, zi));
        z[static_cast<size_t>(l.coord)] = zi;
    }
    return z;
}

namespace {

// The shared quantities as leaves a[0], a[1], ...: constants and model symbols stay as they
// are, every other node gets one leaf.
class Workspace {
public:
    explicit Workspace(Dag &dag) : dag_(dag) {}
    Scaled leaf(const Scaled &s)
    {
        if (s.c == 0 || s.node == Dag::kOne || dag_.at(s.node).op == NodeOp::Var || dag_.at(s.node).op == NodeOp::Num) return s;
        auto it = leaves_.find(s.node);
        if (it == leaves_.end()) {
            const std::string name = PrintContext::element("a", assignments.size());
            symbols_.emplace_back(name);
            dag_.bind(symbols_.back(), name);
            it = leaves_.emplace(s.node, dag_.variable(symbols_.back())).first;
            assignments.push_back({name, {1, s.node}});
        }
        return {s.c, it->second};
    }
    template <size_t N>
    std::array<Scaled, N> leaves(const std::array<Scaled, N> &v)
    {
        std::array<Scaled, N> r;
        for (size_t k = 0; k < N; ++k) r[k] = leaf(v[k]);
        return r;
    }
    std::vector<Assignment> assignments;

private:
    Dag &dag_;
    std::vector<GiNaC::symbol> symbols_;
    std::map<int, int> leaves_;
};

// What every column reads, per link, as workspace leaves.
struct Shared {
    M6 X;
    V6 vJ, v, Xvp, Xap, Iv, F;  // X v_parent, X a_parent, I v, the subtree's force F
};

V6 derivative(Dag &dag, const V6 &v, int var)
{
    V6 r;
    for (size_t k = 0; k < 6; ++k) r[k] = v[k].c == 0 ? kZero : dag.derivative(v[k], var);
    return r;
}

bool is_zero(const V6 &v)
{
    for (const Scaled &s : v)
        if (s.c != 0) return false;
    return true;
}

// The recursive Newton-Euler algorithm at a = udot (see the header), its quantities as leaves.
std::vector<Shared> shared_quantities(Dag &dag, const ArticulatedDynamics &aba, Workspace &ws)
{
    Algebra al(dag);
    const std::vector<ArticulatedLink> &links = aba.links;
    std::vector<V6> acc(links.size()), F(links.size());
    std::vector<Shared> out(links.size());
    for (size_t r = 0; r < links.size(); ++r) {
        const ArticulatedLink &l = links[r];
        const size_t p = static_cast<size_t>(l.parent);
        const V6 Xvp = al.times(l.X, l.parent < 0 ? zero6() : links[p].v), Xap = al.times(l.X, l.parent < 0 ? aba.base : acc[p]);
        acc[r] = al.add(Xap, l.c);
        if (l.coord >= 0) acc[r] = al.add(acc[r], al.scale(l.S, aba.udot[static_cast<size_t>(l.coord)]));
        const V6 Iv = al.times(l.inertia, l.v);
        F[r] = al.add(al.add(al.times(l.inertia, acc[r]), al.cross_force(l.v, Iv)), al.scale(l.applied, {-1, Dag::kOne}));
        Shared &s = out[r];
        s.X = ws.leaves(l.X), s.vJ = ws.leaves(l.vJ), s.v = ws.leaves(l.v), s.Xvp = ws.leaves(Xvp), s.Xap = ws.leaves(Xap);
        s.Iv = ws.leaves(Iv);
    }
    for (size_t r = links.size(); r-- > 0;) {
        const ArticulatedLink &l = links[r];
        if (l.parent >= 0) F[static_cast<size_t>(l.parent)] = al.add(F[static_cast<size_t>(l.parent)], al.times(l.X, F[r], true));
    }
    for (size_t r = 0; r < links.size(); ++r)
        if (links[r].coord >= 0) out[r].F = ws.leaves(F[r]);  // read only at the joint whose coordinate a column moves
    return out;
}

// The column of G by the state node var, as joint forces tau' (indexed by coordinate) and link
// forces phi (G = tau' - S^T of phi summed over each joint's subtree, so that the solve's inward
// pass does that sum): phi_i = f'_i, and at the joint whose coordinate var is (joint, -1: var is
// a rate) also S x* F, which moves to the parent as X^T (S x* F) = (dX/dq)^T F; the joint's own
// row does not see it, S.(S x* F) = 0.
struct Column {
    std::vector<Scaled> tau;
    std::vector<V6> phi;
};

Column bracket_column(Dag &dag, const ArticulatedDynamics &aba, const std::vector<Shared> &sh, int var, int joint)
{
    Algebra al(dag);
    const std::vector<ArticulatedLink> &links = aba.links;
    const size_t nl = links.size();
    std::vector<V6> dv(nl), da(nl);
    Column out{std::vector<Scaled>(aba.tau.size(), kZero), std::vector<V6>(nl, zero6())};
    for (size_t r = 0; r < nl; ++r) {  // outward: v', a', f'
        const ArticulatedLink &l = links[r];
        const Shared &s = sh[r];
        const V6 dvJ = derivative(dag, l.vJ, var);
        V6 v = l.parent < 0 ? zero6() : al.times(s.X, dv[static_cast<size_t>(l.parent)]);
        V6 a = l.parent < 0 ? zero6() : al.times(s.X, da[static_cast<size_t>(l.parent)]);
        if (static_cast<int>(r) == joint) v = al.add(v, al.cross_motion(s.Xvp, l.S)), a = al.add(a, al.cross_motion(s.Xap, l.S));
        v = al.add(v, dvJ);
        a = al.add(al.add(a, al.cross_motion(v, s.vJ)), al.cross_motion(s.v, dvJ));
        dv[r] = v, da[r] = a;
        V6 f = al.scale(derivative(dag, l.applied, var), {-1, Dag::kOne});
        if (!is_zero(v) || !is_zero(a))
            f = al.add(f, al.add(al.times(l.inertia, a), al.add(al.cross_force(v, s.Iv), al.cross_force(s.v, al.times(l.inertia, v)))));
        if (static_cast<int>(r) == joint) f = al.add(f, al.cross_force(l.S, s.F));
        out.phi[r] = f;
        if (l.coord >= 0) {
            const Scaled &tau = aba.tau[static_cast<size_t>(l.coord)];
            out.tau[static_cast<size_t>(l.coord)] = tau.c == 0 ? kZero : dag.derivative(tau, var);
        }
    }
    return out;
}

}  // namespace

ArticulatedJacobian articulated_jacobian(EmissionDag &e, const ArticulatedDynamics &aba, size_t nq)
{
    const size_t n = aba.udot.size(), nx = e.x.size();
    ArticulatedJacobian out;
    Workspace ws(e.dag);
    const std::vector<Shared> sh = shared_quantities(e.dag, aba, ws);
    // the solves read X, U/D and 1/D from the workspace
    std::vector<ArticulatedLink> factored = aba.links;
    std::vector<int> joint_of(nq, -1);
    for (size_t r = 0; r < factored.size(); ++r) {
        ArticulatedLink &l = factored[r];
        l.X = sh[r].X;
        if (l.coord < 0) continue;
        l.Ud = ws.leaves(l.Ud);
        l.Dinv = ws.leaf(l.Dinv);
        if (static_cast<size_t>(l.coord) < nq) joint_of[static_cast<size_t>(l.coord)] = static_cast<int>(r);
    }
    out.workspace = ws.assignments;
    for (size_t j = 0; j < nx; ++j) {
        const Column G = bracket_column(e.dag, aba, sh, e.x[j], j < nq ? joint_of[j] : -1);
        const std::vector<Scaled> z = articulated_solve(e.dag, factored, G.tau, G.phi);
        std::vector<Assignment> column;
        for (size_t i = 0; i < n; ++i) column.push_back({PrintContext::element("G", (nq + i) * nx + j), z[i]});
        out.columns.push_back(column);
    }
    return out;
}

}  // namespace eomgen
