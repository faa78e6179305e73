// budget.h - the resource limits the generator enforces on its input (docs/generator.md,
// "Resource limits"). Each is checked where the input is read, with a positioned error, so that
// no later stage sees an input that could exhaust the stack, the memory or the time.
#ifndef EOMGEN_BUDGET_H
#define EOMGEN_BUDGET_H

#include <cstddef>
#include <cstdint>

namespace eomgen {

constexpr size_t kMaxFileBytes = 1u << 20;  // a model file: 100 times models.def
constexpr size_t kMaxNameChars = 64;         // an identifier (model, state, parameter, ... names)
constexpr size_t kMaxStringChars = 1000;     // a string (a model's description)
constexpr size_t kMaxNumberChars = 1000;     // a number literal, all its characters
// Nesting of parentheses, brackets, calls, unary signs and powers within one expression.
constexpr int kMaxNesting = 256;
// The depth of an expression with every name it uses replaced by its definition (lets, frames,
// points, ...), a chain of + and - counting as one level: the derivation, GiNaC and the DAG
// recurse this deep (docs/generator.md gives the stack this needs).
constexpr int kMaxComposedDepth = 20000;
// The size of such an expression (its nodes, a definition counted at each use): a let used twice
// in the next doubles it, and GiNaC's evaluation walks the tree without its sharing. A file of
// kMaxFileBytes holds at most one node per byte, so only shared definitions reach this; the
// largest in models.def is 341, in a 40-link 3-D pendulum 679.
constexpr uint64_t kMaxComposedSize = 4000000;
// The exponent of a power of two numbers, which GiNaC computes exactly: 2^(1e300) would not end.
// A larger exponent is allowed for a base of 0 or 1.
constexpr int kMaxConstantExponent = 1024;
// The integer exponent of a power of a non-constant (x^k, also as GiNaC folds (x^a)^b and x^a*x^b):
// (2*x)^k holds 2^k, which overflows a double beyond 1024, and a larger k is no model's.
constexpr int kMaxIntegerExponent = 1024;
// The states of a model (a coordinate counts twice, with its speed) and its inputs: the emitted
// jac_x (states x states) and jac_u (states x inputs) are dense (docs/generator.md gives the cost).
constexpr size_t kMaxStates = 500;
constexpr size_t kMaxInputs = 500;
// The stack of the thread that parses, derives and emits: reserved, committed only as touched.
// Where the address space is limited (ulimit -v) below what that reservation needs, the smaller
// one, which still holds kMaxComposedDepth with a margin (docs/generator.md, "The stack").
constexpr size_t kGeneratorStackBytes = size_t(1) << 30;
constexpr size_t kGeneratorSmallStackBytes = size_t(1) << 28;

}  // namespace eomgen

#endif
