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
#include "symbolic/inverse_blocks.h"

namespace eomgen {

// Binds every model symbol to its C spelling inside the generated functions (PrintContext's
// accessors: the same in every context).
void bind_symbols(Dag &dag, const SystemInterface &m);

// Binds the W of the inverse blocks (symbolic/inverse_blocks.h), in their order, to W[0], W[1],
// ... (the array the emitted kinematic solve fills, block after block, each row-major), each a
// leaf whose derivative is -W (dB/dv) W on the DAG. Blocks must come after the blocks their B use.
void bind_inverse_blocks(Dag &dag, const std::vector<const InverseBlock *> &blocks);

struct EmissionDag {
    Dag dag;
    std::vector<int> x, u, a;  // Var nodes of the states, inputs and (mechanical) accelerations
    explicit EmissionDag(const SystemInterface &m, const MechModel *mech = nullptr,
                         const std::vector<const InverseBlock *> &blocks = {});
    std::vector<Scaled> convert(const std::vector<GiNaC::ex> &v);
};

std::vector<Assignment> assign(const std::string &array, const std::vector<Scaled> &values);

struct Body {
    std::vector<std::string> code;  // one per section
    long ops;
    long temps = 0;  // temporaries declared (all sections)
};

Body print_sections(Dag &dag, const std::vector<std::vector<Assignment>> &sections, std::set<std::string> &helpers,
                    const PrintContext &ctx);

}  // namespace eomgen

#endif
