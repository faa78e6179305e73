#include "emit/articulated_jacobian.h"

#include <map>

#include "emit/print_context.h"
#include "ir/dag_jacobians.h"

namespace eomgen {

using namespace spatial;

std::vector<Scaled> articulated_solve(Dag &dag, const std::vector<ArticulatedLink> &links, const std::vector<Scaled> &b)
{
    Algebra al(dag);
    std::vector<V6> p(links.size(), zero6()), acc(links.size(), zero6());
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

std::vector<Scaled> recursive_residual(Dag &dag, const ArticulatedDynamics &aba, const std::vector<int> &a)
{
    Algebra al(dag);
    const std::vector<ArticulatedLink> &links = aba.links;
    std::vector<V6> acc(links.size()), f(links.size());
    for (size_t r = 0; r < links.size(); ++r) {
        const ArticulatedLink &l = links[r];
        acc[r] = al.add(al.times(l.X, l.parent < 0 ? aba.base : acc[static_cast<size_t>(l.parent)]), l.c);
        if (l.coord >= 0) acc[r] = al.add(acc[r], al.scale(l.S, {1, a[static_cast<size_t>(l.coord)]}));
        f[r] = al.add(al.add(al.times(l.inertia, acc[r]), al.cross_force(l.v, al.times(l.inertia, l.v))),
                      al.scale(l.applied, {-1, Dag::kOne}));
    }
    std::vector<Scaled> residual(aba.tau.size(), kZero);
    for (size_t r = links.size(); r-- > 0;) {
        const ArticulatedLink &l = links[r];
        if (l.coord >= 0) residual[static_cast<size_t>(l.coord)] = al.sub(aba.tau[static_cast<size_t>(l.coord)], al.dot(l.S, f[r]));
        if (l.parent >= 0) f[static_cast<size_t>(l.parent)] = al.add(f[static_cast<size_t>(l.parent)], al.times(l.X, f[r], true));
    }
    return residual;
}

namespace {

// The recursion's factors as leaves a[first], a[first + 1], ...: constants and model symbols stay
// as they are, every other node gets one leaf.
class Workspace {
public:
    Workspace(Dag &dag, size_t first) : dag_(dag), next_(first) {}
    Scaled leaf(const Scaled &s)
    {
        if (s.c == 0 || s.node == Dag::kOne || dag_.at(s.node).op == NodeOp::Var || dag_.at(s.node).op == NodeOp::Num) return s;
        auto it = leaves_.find(s.node);
        if (it == leaves_.end()) {
            const std::string name = PrintContext::element("a", next_++);
            symbols_.emplace_back(name);
            dag_.bind(symbols_.back(), name);
            it = leaves_.emplace(s.node, dag_.variable(symbols_.back())).first;
            assignments.push_back({name, {1, s.node}});
        }
        return {s.c, it->second};
    }
    std::vector<Assignment> assignments;

private:
    Dag &dag_;
    size_t next_;
    std::vector<GiNaC::symbol> symbols_;
    std::map<int, int> leaves_;
};

}  // namespace

ArticulatedJacobian articulated_jacobian(EmissionDag &e, const ArticulatedDynamics &aba, const std::vector<Scaled> &residual,
                                         size_t nq)
{
    const size_t n = aba.udot.size(), nx = e.x.size();
    ArticulatedJacobian out;
    out.workspace = assign("a", aba.udot);
    Workspace ws(e.dag, n);
    // the solves read U/D and 1/D from the workspace
    std::vector<ArticulatedLink> factored = aba.links;
    for (ArticulatedLink &l : factored) {
        if (l.coord < 0) continue;
        for (size_t k = 0; k < 6; ++k) l.Ud[k] = ws.leaf(l.Ud[k]);
        l.Dinv = ws.leaf(l.Dinv);
    }
    out.workspace.insert(out.workspace.end(), ws.assignments.begin(), ws.assignments.end());
    std::vector<int> q(e.x.begin(), e.x.begin() + static_cast<long>(nq)), qd(e.x.begin() + static_cast<long>(nq), e.x.end());
    for (size_t j = 0; j < nx; ++j) {
        std::vector<Scaled> b;
        for (const Assignment &g : state_bracket(e.dag, residual, q, qd, "G", static_cast<int>(j))) b.push_back(g.value);
        const std::vector<Scaled> z = articulated_solve(e.dag, factored, b);
        std::vector<Assignment> column;
        for (size_t i = 0; i < n; ++i) column.push_back({PrintContext::element("G", (nq + i) * nx + j), z[i]});
        out.columns.push_back(column);
    }
    return out;
}

}  // namespace eomgen
