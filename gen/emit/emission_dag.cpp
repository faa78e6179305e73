#include "emit/emission_dag.h"

namespace eomgen {

void bind_symbols(Dag &dag, const SystemInterface &m)
{
    dag.bind(m.time, "t");
    for (size_t i = 0; i < m.states.size(); ++i) dag.bind(m.states[i].sym, "x[" + std::to_string(i) + "]");
    for (size_t i = 0; i < m.inputs.size(); ++i) dag.bind(m.inputs[i].sym, "u[" + std::to_string(i) + "]");
    for (const auto &p : m.params) dag.bind(p.sym, "p->" + p.name);
}

EmissionDag::EmissionDag(const SystemInterface &m, const MechModel *mech)
{
    bind_symbols(dag, m);
    if (mech)
        for (size_t i = 0; i < mech->accelerations.size(); ++i) dag.bind(mech->accelerations[i], "a[" + std::to_string(i) + "]");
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
    for (size_t i = 0; i < values.size(); ++i) out.push_back({array + "[" + std::to_string(i) + "]", values[i]});
    return out;
}

Body print_sections(Dag &dag, const std::vector<std::vector<Assignment>> &sections, std::set<std::string> &helpers)
{
    SectionedBody b = print_function_sections(dag, sections);
    helpers.insert(b.helpers.begin(), b.helpers.end());
    return {b.code, b.operations};
}

}  // namespace eomgen
