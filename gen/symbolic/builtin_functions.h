// builtin_functions.h - the one table of the built-in scalar functions.
//
// One entry per function says everything the stages need to know about it: its name in the model
// language and its arity, how GiNaC builds it, its derivative (a formula in the table's own
// functions, read by both differentiators), its C name (and the C definition of a helper libm
// lacks), its value in double (as the emitted C computes it) and at CLN precision (as the expect
// checks compute it), and where it is smooth. Adding a function means adding one entry (and one
// enumerator of Builtin, which names the entry in the DAG).
#ifndef EOMGEN_BUILTIN_FUNCTIONS_H
#define EOMGEN_BUILTIN_FUNCTIONS_H

#include <ginac/ginac.h>

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace eomgen {

// The two functions GiNaC lacks.
DECLARE_FUNCTION_2P(eom_min)
DECLARE_FUNCTION_2P(eom_max)

// A sum the user grouped (in parentheses or as the value of a let). GiNaC flattens a sum inside a
// sum and distributes a number over a sum on construction; inside this one-argument function the
// sum stays one operand, so the emitted C evaluates it as written (docs/language.md). It stands
// for its argument: derivative 1, numeric arguments fold through it, and eom_group(x) is x itself
// unless x is a sum.
DECLARE_FUNCTION_1P(eom_group)

// The entries, in the table's order. pow (a power with an exponent other than an integer or
// +-1/2) and group (a grouped sum) have no name in the language: they come from '^' and from
// parentheses.
enum class Builtin {
    sin, cos, tan, asin, acos, atan, sinh, cosh, tanh, exp, log, sqrt, abs, sign, step, atan2, min, max, pow, group
};

// A formula in a function's arguments a0, a1 and their derivatives d0, d1: how the table writes
// the derivative of a function, in numbers, sums, products, integer powers and the table's own
// functions. GiNaC (derivative.cpp) and the DAG (dag.cpp) each build it in their terms.
struct Formula {
    enum class Kind { Arg, Derivative, Number, Sum, Product, Power, Call };
    Kind kind = Kind::Number;
    int index = 0;         // Arg, Derivative: which argument; Power: the integer exponent
    long num = 0, den = 1;  // Number: num / den
    Builtin fn = Builtin::sin;  // Call
    std::vector<Formula> operands;  // Sum, Product (in order), Power (one), Call (the arguments)
};

struct BuiltinFunction {
    Builtin id;
    std::string_view name;  // in the model language; empty for pow and group
    unsigned arity;
    // The GiNaC function it builds, by its serial; nullptr for sqrt and pow, which GiNaC builds as
    // powers.
    const unsigned *ginac_serial;
    GiNaC::ex (*build)(const GiNaC::exvector &args);
    // builds d f(a0, a1) in a0, a1, d0, d1 (the number 0 for a piecewise constant function);
    // derivative_formula keeps what it builds
    Formula (*derivative)();
    // In the emitted C: the function's name in double (empty for group, a grouped sum there; the
    // print context names the float one), and the definition of a helper when libm has none
    // (nullptr otherwise), in the print context's placeholders ({{real}}, {{lit 0.5}}:
    // emit/print_context.h) so that one text gives every real type's helper.
    std::string_view c_name;
    const char *c_helper;
    double (*value)(const double *args);  // what the emitted C computes
    // The value at GiNaC's Digits in CLN; nullptr: GiNaC's own evaluation of build (see
    // precise_value).
    cln::cl_N (*precise)(const cln::cl_N *args);
    // Whether the arguments lie in the open set where the function is real and differentiable.
    bool (*smooth_at)(const double *args);
    // Non-null for a function whose real value is defined by cases (abs, sign, step, min, max) or
    // jumps (atan2, by 2 pi across its branch cut x < 0, y = 0): the phrase that says which, for
    // the messages ("is defined by cases"). Such an expression may vanish on an open set of its
    // arguments and not elsewhere (step(t - 20) for t in [0, 10]; atan2(sin(x), cos(x)) - x for x
    // in [-3, 3], not beyond pi), so vanishing at random points proves it zero nowhere else. The
    // others are analytic on their real domain (tan meromorphic: its poles are isolated points
    // around which the continuation goes).
    const char *piecewise = nullptr;
    // Non-null for a function that takes the principal branch of a many-valued inverse (asin,
    // acos, atan): the phrase for the messages. asin(sin(x)) - x vanishes on a box around 0 and
    // not beyond pi/2, so the random points do not prove such an identity either (see also
    // restricted_function_in, which adds the powers with a non-integer exponent).
    const char *principal = nullptr;
};

struct NoValue : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The entries, in the order of Builtin.
struct BuiltinTable {
    const BuiltinFunction *first, *last;
    const BuiltinFunction *begin() const { return first; }
    const BuiltinFunction *end() const { return last; }
};
BuiltinTable builtin_functions();
const BuiltinFunction &builtin(Builtin id);
// The entry of the language function `name`, or nullptr.
const BuiltinFunction *builtin_named(const std::string &name);
// The entry of the GiNaC function e, or nullptr when e is no function of the table.
const BuiltinFunction *builtin_of(const GiNaC::ex &e);
const Formula &derivative_formula(const BuiltinFunction &f);
bool has_zero_derivative(const BuiltinFunction &f);

// A part of an expression on which the random points of the check prove no identity by
// themselves: a piecewise function (BuiltinFunction::piecewise), a principal branch
// (BuiltinFunction::principal), or a root: a power with a non-integer exponent and a base that
// holds a symbol (sqrt((1 + x)^2) is 1 + x only where 1 + x >= 0; a power of numbers, sqrt(3), is a
// number), or exp, sinh, cosh or tanh of an argument that holds a log, a power in disguise
// (exp(log((x - 5)^2)/2) is |x - 5|). `what` names it for the messages ("max()", "sqrt()"), `why`
// says why ("is defined by cases"); why is nullptr when e holds none of the kinds asked for.
// `function` is the table's entry (nullptr for a power); `base` is a square root's base.
struct RestrictedPart {
    std::string what;
    const char *why = nullptr;
    const BuiltinFunction *function = nullptr;
    GiNaC::ex base;
};
// The kinds restricted_function_in looks for (a bit mask). A square root is a power whose
// exponent is an odd multiple of 1/2 (x^(1/2), x^(-3/2)); roots are the other non-integer
// powers (x^(1/3), x^0.7, x^y) and the powers in disguise (exp(log(x)/3)).
enum RestrictedKind : unsigned {
    kRestrictPiecewise = 1,
    kRestrictPrincipal = 2,
    kRestrictSquareRoots = 4,
    kRestrictRoots = 8,
    kRestrictAny = kRestrictPiecewise | kRestrictPrincipal | kRestrictSquareRoots | kRestrictRoots,
};
// Which restricted parts count, given the node that is the part (a function call or a power);
// an empty filter counts every part.
using RestrictedFilter = std::function<bool(const GiNaC::ex &part)>;
// The parts whose arguments hold a symbol of `of` (a power: whose base or exponent holds one).
RestrictedFilter arguments_holding(const GiNaC::exset &of);
// The first restricted part of e of the given kinds that `counts`, in preorder.
// restricted_parts_in gives all of them, in preorder, each once: a square root once per base
// (is_equal), so that x^(1/2) and x^(-3/2) are one part, the other parts once per name.
RestrictedPart restricted_function_in(const GiNaC::ex &e, unsigned kinds, const RestrictedFilter &counts = {});
std::vector<RestrictedPart> restricted_parts_in(const GiNaC::ex &e, unsigned kinds, const RestrictedFilter &counts = {});

// f at args (exact or floating-point numbers), at GiNaC's Digits. Throws NoValue when GiNaC's
// evaluation gives no number, and CLN's or GiNaC's errors at a pole or outside the domain.
cln::cl_N precise_value(const BuiltinFunction &f, const cln::cl_N *args);

// Exact numbers as floats at GiNaC's Digits (CLN would use its default format, far fewer digits).
cln::cl_N as_float(const cln::cl_N &z);
// The number e evaluates to at Digits; throws NoValue if it evaluates to no number.
cln::cl_N numeric_value(const GiNaC::ex &e);
// The double nearest the value of e, an expression of numbers alone (pi, functions of numbers),
// into *out: e evaluated at 40, 80, ... 1280 digits until two precisions agree to 25 digits, so
// that a cancellation or a pole in e (1 - cos(1e-10), tan(pi/2 - 1e-300)) costs no accuracy.
// False (out untouched) where no two precisions agree on a nonzero value (a value that is
// exactly zero without GiNaC seeing it, sin(1)^2 + cos(1)^2 - 1), where e holds a piecewise
// function (step(1 - cos(1e-100)): its argument is folded alone), where e has more than
// kMaxFoldedNodes nodes (its operands are folded alone), or e has no real finite value.
constexpr size_t kMaxFoldedNodes = 256;
bool constant_as_double(const GiNaC::ex &e, double *out);

// The formula in GiNaC: args[i] for a_i, derivatives[i] for d_i.
GiNaC::ex formula_in_ginac(const Formula &f, const GiNaC::exvector &args, const GiNaC::exvector &derivatives);

}  // namespace eomgen

#endif
