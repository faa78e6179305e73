// emission_dag.h - one emitted function's DAG with the model's symbols bound to their C spellings,
// and the printing of its body (CSE over all sections, operation count).
#ifndef EOMGEN_EMISSION_DAG_H
#define EOMGEN_EMISSION_DAG_H

#include <set>
#include <string>
#include <vector>

#include "emit/c_printer.h"
#include "ir/dag.h"
#include "model/mech_model.h"
#include "model/ode_model.h"

namespace eomgen {

// Binds every model symbol to its C spelling inside the generated functions.
void bind_symbols(Dag &dag, const SystemInterface &m);

struct EmissionDag {
    Dag dag;
    std::vector<int> x, u, a;  // Var nodes of the states, inputs and (mechanical) accelerations
    explicit EmissionDag(const SystemInterface &m, const MechModel *mech = nullptr);
    std::vector<Scaled> convert(const std::vector<GiNaC::ex> &v);
};

std::vector<Assignment> assign(const std::string &array, const std::vector<Scaled> &values);

struct Body {
    std::vector<std::string> code;  // one per section
    long ops;
};

Body print_sections(Dag &dag, const std::vector<std::vector<Assignment>> &sections, std::set<std::string> &helpers);

}  // namespace eomgen

#endif
