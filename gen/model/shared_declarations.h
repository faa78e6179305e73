// shared_declarations.h - the declarations both model kinds read alike: parameter, input,
// constant, let and output. Each builder checks a declaration's number of values in its own
// words, then hands these to one SharedDeclarations.
#ifndef EOMGEN_SHARED_DECLARATIONS_H
#define EOMGEN_SHARED_DECLARATIONS_H

#include <set>
#include <string>

#include "lang/ast.h"
#include "model/ode_model.h"
#include "symbolic/scope.h"

namespace eomgen {

class SharedDeclarations {
public:
    SharedDeclarations(SystemInterface &m, Scope &scope) : m_(m), scope_(scope) {}
    static bool is_shared(const std::string &keyword);
    // Declares d (one of is_shared's keywords) in the scope and the model. Throws SourceError.
    void declare(const Decl &d);
    // A SourceError at `at` if a model would have more than kMaxStates states (lang/budget.h):
    // the emitted Jacobians are dense, so time and memory grow with their square.
    static void check_state_count(size_t states, const SourcePos &at);

private:
    SystemInterface &m_;
    Scope &scope_;
    std::set<std::string> output_names_;
};

}  // namespace eomgen

#endif
