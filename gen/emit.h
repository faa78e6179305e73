// emit.h - an OdeSystem to the text of its generated header and source (through templates/).
#ifndef EOMGEN_EMIT_H
#define EOMGEN_EMIT_H

#include <map>
#include <string>
#include <vector>

#include "lagrange.h"
#include "ode_model.h"

namespace eomgen {

struct Templates {
    std::string model_h, model_c, registry_c;
    std::string digest_input;  // all template text, for the regeneration cache
};
Templates load_templates(const std::string &dir);  // throws std::runtime_error

struct FunctionStats {
    std::string name;
    long operations;
};

struct EmittedModel {
    std::string name;
    std::map<std::string, std::string> files;  // file name -> content
    std::vector<FunctionStats> stats;
};

EmittedModel emit_model(const OdeSystem &m, const Templates &t);
EmittedModel emit_mechanical(const MechModel &m, const MassMatrixSystem &s, const Templates &t);
std::string emit_registry(const std::vector<std::string> &model_names, const Templates &t);

}  // namespace eomgen

#endif
