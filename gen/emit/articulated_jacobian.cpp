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

using Shared = JacobianLink;

V6 derivative(Dag &dag, const V6 &v, int var)
{
    V6 r;
    for (size_t k = 0; k < 6; ++k) r[k] = v[k].c == 0 ? kZero : dag.derivative(v[k], var);
    return r;
}

V6 negated(const V6 &v)
{
    V6 r;
    for (size_t k = 0; k < 6; ++k) r[k] = Algebra::neg(v[k]);
    return r;
}

V6 minus(Algebra &al, const V6 &a, const V6 &b) { return al.add(a, negated(b)); }

// B x = I (x x v) + x x* (I v) + v x* (I x), column by column
M6 coriolis(Algebra &al, const M6 &I, const V6 &v)
{
    const V6 h = al.times(I, v);
    M6 B;
    for (size_t c = 0; c < 6; ++c) {
        V6 e = zero6(), Ie;
        e[c] = {1, Dag::kOne};
        for (size_t r = 0; r < 6; ++r) Ie[r] = I[r * 6 + c];
        const V6 col = al.add(al.add(al.times(I, al.cross_motion(e, v)), al.cross_force(e, h)), al.cross_force(v, Ie));
        for (size_t r = 0; r < 6; ++r) B[r * 6 + c] = col[r];
    }
    return B;
}

// X^T A X of any A
M6 moved(Algebra &al, const M6 &X, const M6 &A)
{
    M6 P, R;
    for (size_t i = 0; i < 6; ++i)
        for (size_t j = 0; j < 6; ++j) {
            std::vector<Scaled> t;
            for (size_t k = 0; k < 6; ++k) t.push_back(al.mul(A[i * 6 + k], X[k * 6 + j]));
            P[i * 6 + j] = al.sum(t);
        }
    for (size_t i = 0; i < 6; ++i)
        for (size_t j = 0; j < 6; ++j) {
            std::vector<Scaled> t;
            for (size_t k = 0; k < 6; ++k) t.push_back(al.mul(X[k * 6 + i], P[k * 6 + j]));
            R[i * 6 + j] = al.sum(t);
        }
    return R;
}

// The recursive Newton-Euler algorithm at a = udot and the composites (see the header), what the
// columns read as leaves.
std::vector<Shared> shared_quantities(Dag &dag, const ArticulatedDynamics &aba, const std::vector<int> &rates, Workspace &ws)
{
    Algebra al(dag);
    const std::vector<ArticulatedLink> &links = aba.links;
    const size_t nl = links.size();
    std::vector<V6> acc(nl), F(nl), Xvp(nl), Xap(nl);
    std::vector<M6> IC(nl), BC(nl);
    for (size_t r = 0; r < nl; ++r) {
        const ArticulatedLink &l = links[r];
        const size_t p = static_cast<size_t>(l.parent);
        Xvp[r] = al.times(l.X, l.parent < 0 ? zero6() : links[p].v), Xap[r] = al.times(l.X, l.parent < 0 ? aba.base : acc[p]);
        acc[r] = al.add(Xap[r], l.c);
        if (l.coord >= 0) acc[r] = al.add(acc[r], al.scale(l.S, aba.udot[static_cast<size_t>(l.coord)]));
        F[r] = al.add(al.add(al.times(l.inertia, acc[r]), al.cross_force(l.v, al.times(l.inertia, l.v))), al.scale(l.applied, {-1, Dag::kOne}));
        IC[r] = l.inertia, BC[r] = coriolis(al, l.inertia, l.v);
    }
    for (size_t r = nl; r-- > 0;) {
        const ArticulatedLink &l = links[r];
        if (l.parent < 0) continue;
        const size_t p = static_cast<size_t>(l.parent);
        F[p] = al.add(F[p], al.times(l.X, F[r], true));
        const M6 I = al.congruence(l.X, IC[r]), B = moved(al, l.X, BC[r]);
        for (size_t k = 0; k < 36; ++k) IC[p][k] = al.add(IC[p][k], I[k]), BC[p][k] = al.add(BC[p][k], B[k]);
    }
    std::vector<Shared> out(nl);
    for (size_t r = 0; r < nl; ++r) {
        const ArticulatedLink &l = links[r];
        Shared &s = out[r];
        s.X = ws.leaves(l.X);
        if (l.coord < 0) continue;
        // by q: u = S, w = u x v_p, psi = u x a_p - w x v_p, load u x* F - I^C psi - B^C w
        const V6 w = al.cross_motion(l.S, Xvp[r]), psi = minus(al, al.cross_motion(l.S, Xap[r]), al.cross_motion(w, Xvp[r]));
        s.P[0] = ws.leaves(psi), s.W[0] = ws.leaves(w);
        s.load[0] = ws.leaves(minus(al, al.cross_force(l.S, F[r]), al.add(al.times(IC[r], psi), al.times(BC[r], w))));
        // by the rate: u = dvJ/d(rate), w = u x v_p, load B^C u - 2 I^C w
        const V6 u = derivative(dag, l.vJ, rates[static_cast<size_t>(l.coord)]), wr = al.cross_motion(u, Xvp[r]);
        s.P[1] = ws.leaves(u), s.W[1] = ws.leaves(wr);
        s.load[1] = ws.leaves(minus(al, al.times(BC[r], u), al.scale(al.times(IC[r], wr), {2, Dag::kOne})));
        s.Y = ws.leaves(al.times(IC[r], l.S)), s.Z = ws.leaves(al.times(BC[r], l.S, true));
    }
    return out;
}

}  // namespace

BracketColumn own_dependence(Dag &dag, const ArticulatedDynamics &aba, int var)
{
    const std::vector<ArticulatedLink> &links = aba.links;
    BracketColumn out{std::vector<Scaled>(aba.tau.size(), kZero), std::vector<V6>(links.size(), zero6())};
    for (size_t r = 0; r < links.size(); ++r) {
        out.phi[r] = negated(derivative(dag, links[r].applied, var));
        if (links[r].coord >= 0) {
            const Scaled &tau = aba.tau[static_cast<size_t>(links[r].coord)];
            out.b[static_cast<size_t>(links[r].coord)] = tau.c == 0 ? kZero : dag.derivative(tau, var);
        }
    }
    return out;
}

namespace {

// The column of G by the state node var (see the header) as joint forces b (by coordinate) and
// link forces phi, G = b - S^T of phi summed over each joint's subtree (the solve's inward pass
// does that sum). joint: the link whose coordinate or rate var is; rate: var is its rate.
BracketColumn bracket_column(Dag &dag, const ArticulatedDynamics &aba, const std::vector<Shared> &sh, int var, int joint, bool rate)
{
    Algebra al(dag);
    const std::vector<ArticulatedLink> &links = aba.links;
    const size_t nl = links.size();
    BracketColumn out = own_dependence(dag, aba, var);
    if (joint < 0) return out;
    const Shared &sj = sh[static_cast<size_t>(joint)];
    const size_t kind = rate ? 1 : 0;
    out.phi[static_cast<size_t>(joint)] = al.add(out.phi[static_cast<size_t>(joint)], sj.load[kind]);
    std::vector<V6> P(nl), W(nl);
    std::vector<bool> below(nl, false);
    P[static_cast<size_t>(joint)] = sj.P[kind], W[static_cast<size_t>(joint)] = sj.W[kind];
    below[static_cast<size_t>(joint)] = true;
    for (size_t r = static_cast<size_t>(joint) + 1; r < nl; ++r) {  // outward through the subtree
        const ArticulatedLink &l = links[r];
        if (l.parent < 0 || !below[static_cast<size_t>(l.parent)]) continue;
        below[r] = true;
        P[r] = al.times(sh[r].X, P[static_cast<size_t>(l.parent)]), W[r] = al.times(sh[r].X, W[static_cast<size_t>(l.parent)]);
        if (l.coord < 0) continue;
        const Scaled g = rate ? al.sub(al.mul({2, Dag::kOne}, al.dot(sh[r].Y, W[r])), al.dot(sh[r].Z, P[r]))
                              : al.add(al.dot(sh[r].Y, P[r]), al.dot(sh[r].Z, W[r]));
        Scaled &b = out.b[static_cast<size_t>(l.coord)];
        b = al.add(b, g);
    }
    return out;
}

}  // namespace

ArticulatedJacobian articulated_jacobian(EmissionDag &e, const ArticulatedDynamics &aba, size_t nq, bool columns)
{
    const size_t n = aba.udot.size(), nx = e.x.size();
    ArticulatedJacobian out;
    Workspace ws(e.dag);
    const std::vector<int> rates(e.x.begin() + static_cast<long>(nq), e.x.end());  // speeds are the rates
    out.shared = shared_quantities(e.dag, aba, rates, ws);
    const std::vector<Shared> &sh = out.shared;
    // the solves read X, U/D and 1/D from the workspace
    std::vector<ArticulatedLink> factored = aba.links;
    std::vector<int> joint_of(nq, -1);  // per coordinate, its link
    for (size_t r = 0; r < factored.size(); ++r) {
        ArticulatedLink &l = factored[r];
        l.X = sh[r].X;
        if (l.coord < 0) continue;
        l.Ud = ws.leaves(l.Ud);
        l.Dinv = ws.leaf(l.Dinv);
        if (static_cast<size_t>(l.coord) < nq) joint_of[static_cast<size_t>(l.coord)] = static_cast<int>(r);
    }
    out.workspace = ws.assignments;
    out.factored = factored;
    for (size_t j = 0; j < nx && columns; ++j) {
        const BracketColumn G = bracket_column(e.dag, aba, sh, e.x[j], joint_of[j < nq ? j : j - nq], j >= nq);
        const std::vector<Scaled> z = articulated_solve(e.dag, factored, G.b, G.phi);
        std::vector<Assignment> column;
        for (size_t i = 0; i < n; ++i) column.push_back({PrintContext::element("G", (nq + i) * nx + j), z[i]});
        out.columns.push_back(column);
    }
    return out;
}

}  // namespace eomgen
