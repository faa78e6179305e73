#include "emit/emission_dag.h"

namespace eomgen {

void bind_symbols(Dag &dag, const SystemInterface &m)
{
    dag.bind(m.time, "t");
    for (size_t i = 0; i < m.states.size(); ++i) dag.bind(m.states[i].sym, PrintContext::state(i));
    for (size_t i = 0; i < m.inputs.size(); ++i) dag.bind(m.inputs[i].sym, PrintContext::input(i));
    for (const auto &p : m.params) dag.bind(p.sym, PrintContext::parameter(p.name));
}

void bind_inverse_blocks(Dag &dag, const std::vector<const InverseBlock *> &blocks)
{
    size_t offset = 0;
    for (const InverseBlock *b : blocks) {
        const size_t k = b->k;
        std::vector<int> W;
        for (size_t i = 0; i < k * k; ++i) {
            dag.bind(b->W[i], PrintContext::element("W", offset + i));
            W.push_back(dag.variable(b->W[i]));
        }
        offset += k * k;
        std::vector<Scaled> B;
        for (const auto &e : b->B) B.push_back(dag.from_ginac(e));
        for (size_t i = 0; i < k; ++i)
            for (size_t j = 0; j < k; ++j)
                dag.set_leaf_derivative(W[i * k + j], [&dag, B, W, k, i, j](int v) {
                    // (dW)_ij = -sum_rc W_ir dB_rc W_cj
                    std::vector<Scaled> terms;
                    for (size_t r = 0; r < k; ++r)
                        for (size_t c = 0; c < k; ++c) {
                            Scaled dB = dag.derivative(B[r * k + c], v);
                            if (dB.c != 0) terms.push_back(dag.monomial(-dB.c, {{W[i * k + r], 1}, {dB.node, 1}, {W[c * k + j], 1}}));
                        }
                    return dag.sum(terms);
                });
    }
}

EmissionDag::EmissionDag(const SystemInterface &m, const MechModel *mech, const std::vector<const InverseBlock *> &blocks)
{
    bind_symbols(dag, m);
    bind_inverse_blocks(dag, blocks);
    if (mech)
        for (size_t i = 0; i < mech->accelerations.size(); ++i) dag.bind(mech->accelerations[i], PrintContext::element("a", i));
    for (const auto &s : m.states) x.push_back(dag.variable(s.sym));
    for (const auto &in : m.inputs) u.push_back(dag.variable(in.sym));
    if (mech)
        for (const auto &acc : mech->accelerations) a.push_back(dag.variable(acc));
}

std::vector<Scaled> EmissionDag::convert(const std::vector<GiNaC::ex> &v)
{
    std::vector<Scaled> out;
    for (const auto &e : v) out.push_back(dag.from_ginac(e));
    return out;
}

std::vector<Assignment> assign(const std::string &array, const std::vector<Scaled> &values)
{
    std::vector<Assignment> out;
    for (size_t i = 0; i < values.size(); ++i) out.push_back({PrintContext::element(array, i), values[i]});
    return out;
}

Body print_sections(Dag &dag, const std::vector<std::vector<Assignment>> &sections, std::set<std::string> &helpers,
                    const PrintContext &ctx)
{
    SectionedBody b = print_function_sections(dag, sections, ctx);
    helpers.insert(b.helpers.begin(), b.helpers.end());
    return {b.code, b.operations, b.temporaries};
}

}  // namespace eomgen
