// emit.h - an OdeSystem to the text of its generated header and source (through templates/).
#ifndef EOMGEN_EMIT_H
#define EOMGEN_EMIT_H

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "emit/articulated_loops.h"
#include "emit/print_context.h"
#include "emit/spelling.h"
#include "mechanics/lagrange.h"
#include "model/ode_model.h"
#include "symbolic/inverse_blocks.h"

namespace eomgen {

// gcc -O2's time per operation grows with the length of a function: on the planar chains'
// mass_forcing 0.19 ms at 5,200 operations, 0.35 ms at 11,300; the 30-link jac_x compiles in 9.6 s
// in pieces of 2,000 operations, 11.4 s in pieces of 4,000, 12.6 s in pieces of 8,000 (bench/compile.md).
const long kDefaultPieceOperations = 2000;

struct Templates {
    std::string model_h, model_c, registry_c, piece_c;
    std::string digest_input;  // all template text, for the regeneration cache
    std::string source_name = "models.def";  // the model file's name, for the generated comments
    // eomgen --real: the real type of every model's C; nullopt: each model's `real` line, double
    // without one
    std::optional<RealType> real;
    SpellingChoice spelling = SpellingChoice::automatic;  // eomgen --spelling (spelling.h)
    JacXForm jac_x_form = JacXForm::automatic;            // eomgen --jac-x-form
    // eomgen --piece-operations: the longest function printed whole, in operations; a longer one
    // is printed as piece functions of at most this length (emit/function_splitter.h)
    long piece_operations = kDefaultPieceOperations;
};
Templates load_templates(const std::string &dir);  // throws std::runtime_error

struct FunctionStats {
    std::string name;
    long operations;
    // an estimate of the stack the function needs: its temporaries and local arrays (and those of
    // the static functions it calls) times sizeof(real), as the printer declares them; a compiler
    // keeps many temporaries in registers and reuses slots, so it usually needs less
    long stack_bytes;
    double seconds = 0;  // wall time spent deriving (Jacobians) and printing this function
};

struct EmittedModel {
    std::string name;
    std::map<std::string, std::string> files;  // file name -> content
    std::vector<FunctionStats> stats;
    std::chrono::steady_clock::time_point mark;  // start of the function being emitted
    long real_bytes = 8;   // sizeof the emitted real type
    long solve_reals = 0;  // the reals of W and of the kinematic solve's frame, in every function that calls it
    std::string piece_template;  // piece.c.in in the model's real type, for the functions emitted in pieces
    long piece_operations = kDefaultPieceOperations;  // Templates::piece_operations
};

// The C of one model in the real type `real` (the print context of every function).
EmittedModel emit_model(const OdeSystem &m, const Templates &t, RealType real);
EmittedModel emit_mechanical(const MechModel &m, const EquationsOfMotion &s, const Templates &t, RealType real);

// The numerically inverted blocks (symbolic/inverse_blocks.h) whose W the emitted functions of m
// need: those of its kinematics, M, f, residual, energy, dependent speeds and outputs.
std::vector<const InverseBlock *> emitted_inverse_blocks(const MechModel &m, const EquationsOfMotion &s);
std::string emit_registry(const std::vector<std::string> &model_names, const Templates &t);

}  // namespace eomgen

#endif
