// function_splitter.h - one emitted function's outputs printed as a sequence of piece functions,
// each of at most a given number of operations, that pass intermediate values on through a
// workspace array.
//
// Compilers take time superlinear in the length of one function (gcc -O2 on the planar chains'
// mass_forcing: 1.1 s for 5,200 operations, 3.9 s for 11,300, 9.3 s for 20,600; bench/compile.md),
// and linear in the number of functions of bounded length. The whole function is printed once
// (CSE over all its outputs, c_printer.h); its statements are then cut, in the printed order,
// into runs of at most max_operations each. A temporary of one run that a later run reads is
// stored into the workspace (w[k] = t;) by its run and read from there (w[k]) by the later ones;
// everything else stays local to its run. So every value is still computed once, in the order
// the unsplit function computes it, and the outputs are the same expressions.
#ifndef EOMGEN_FUNCTION_SPLITTER_H
#define EOMGEN_FUNCTION_SPLITTER_H

#include <set>
#include <string>
#include <vector>

#include "emit/print_context.h"
#include "ir/dag.h"

namespace eomgen {

struct SplitPiece {
    std::string code;  // the statements of one piece, indented by 4 spaces
    long operations = 0;
    long temporaries = 0;
};

struct SplitFunction {
    std::vector<SplitPiece> pieces;  // one piece: the function is small enough as it is
    std::vector<size_t> section;     // per piece, the section whose outputs it writes
    bool cut = false;                // false: one piece per section, each section's code as printed whole
    long workspace = 0;              // elements of the workspace the pieces share
    long operations = 0;             // all pieces
    std::set<std::string> helpers;
};

// outputs printed in pieces of at most max_operations operations each (a single statement longer
// than that is a piece of its own), the workspace named `workspace` in the code.
SplitFunction split_function(Dag &dag, const std::vector<Assignment> &outputs, const PrintContext &ctx, long max_operations,
                             const std::string &workspace = "w");
// The same for a function in sections (c_printer.h): no piece spans two sections, so that the
// caller's code between two sections runs between their pieces. One piece per section where the
// whole function has at most max_operations.
SplitFunction split_function(Dag &dag, const std::vector<std::vector<Assignment>> &sections, const PrintContext &ctx,
                             long max_operations, const std::string &workspace = "w");

}  // namespace eomgen

#endif
