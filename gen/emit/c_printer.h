// c_printer.h - common-subexpression elimination over all outputs of one function together, and
// the C text of its body.
//
// Every DAG node used more than once becomes a `const <real>` temporary, computed once, in the
// order a depth-first walk from the outputs first needs it. Integer powers are printed as
// multiplications (a base used in a power counts as used twice, so it is a temporary or a leaf).
// The real type, the literals and the function names come from the print context.
#ifndef EOMGEN_C_PRINTER_H
#define EOMGEN_C_PRINTER_H

#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "emit/print_context.h"
#include "ir/dag.h"

namespace eomgen {

struct FunctionBody {
    std::string code;           // temporaries and assignments, indented by 4 spaces
    long operations = 0;        // + - * / and calls, counted as printed
    long temporaries = 0;       // the `const real tK` it declares
    std::set<std::string> helpers;  // the C names of the helper functions the code calls (eom_sign, ...)
};

FunctionBody print_function_body(Dag &dag, const std::vector<Assignment> &outputs, const PrintContext &ctx,
                                 const std::string &temp_prefix = "t");

// One statement of a printed body, in the order printed: a temporary (node >= 0, the DAG node it
// holds) or an output assignment (node = -1, output = its index over all sections), and the
// operations its text counts.
struct PrintedStatement {
    int node = -1;
    long output = -1;
    long operations = 0;
    size_t section = 0;
};

// A function computed in stages with C code between them (e.g. factorize M, then use the solution):
// CSE spans all sections, and a temporary is emitted in the first section that needs it, so later
// sections may reuse it. code[k] is the text of section k; operations counts them all.
struct SectionedBody {
    std::vector<std::string> code;
    long operations = 0;
    long temporaries = 0;
    std::set<std::string> helpers;
    std::vector<PrintedStatement> statements;
    std::vector<char> temporary;  // per DAG node: printed as a temporary
};
// known: nodes whose values the code reads under the given C text (e.g. a workspace element an
// earlier function wrote); the printer neither descends into them nor computes them.
SectionedBody print_function_sections(Dag &dag, const std::vector<std::vector<Assignment>> &sections,
                                      const PrintContext &ctx, const std::string &temp_prefix = "t",
                                      const std::unordered_map<int, std::string> *known = nullptr);

}  // namespace eomgen

#endif
