// print_context.h - how the emitted C spells what the DAG and the templates leave open: the real
// type, literals, math functions, the arrays and the parameter block (as GiNaC's print contexts or
// SymForce's printers). The printer, the factorization, the helpers of the builtin table and the
// templates take every such spelling from one context.
#ifndef EOMGEN_PRINT_CONTEXT_H
#define EOMGEN_PRINT_CONTEXT_H

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace eomgen {

enum class RealType { Double, Float };

// "double" or "float" to its RealType; nullopt for any other word.
std::optional<RealType> real_type_named(std::string_view name);
const char *real_type_name(RealType r);

// Whether the double d is zero or rounds to a normal float: a subnormal or a zero in place of a
// nonzero constant, or an infinity, would change the equations silently.
bool fits_float(double d);

// literal() of a float context for a constant that does not fit float: the caller (the pipeline)
// positions it at the model's text.
struct FloatRangeError : std::runtime_error {
    FloatRangeError(double value, const std::string &what) : std::runtime_error(what), value(value) {}
    double value;
};

class PrintContext {
public:
    explicit PrintContext(RealType real = RealType::Double) : real_(real) {}
    RealType real() const { return real_; }
    // The C type: double or float.
    std::string type() const { return real_type_name(real_); }
    // The shortest literal of the type that reads back as d rounded to the type (1.5, 1.5f),
    // always with a '.' or an exponent; throws std::runtime_error when d is not finite, and
    // FloatRangeError in float when d does not fit float.
    std::string literal(double d) const;
    // The libm function of the type for the double one's name (sin, sinf); names of the
    // generator's own helpers (eom_sign) are the same in every context.
    std::string math(std::string_view c_name) const;
    // A tolerance of the type, given in double: as many of the type's machine epsilons as
    // in_double is of double's (1e-13 in double, 1e-13 * 2^29 = 5.4e-5 in float).
    double tolerance(double in_double) const;
    // An explicit conversion of a double constant expression to the type ("" or "(float)").
    std::string from_double() const { return real_ == RealType::Float ? "(float)" : ""; }
    // The C spellings of state i, input i, parameter name and entry i of an array (the same in
    // every context: the functions' arguments are arrays and a parameter struct of the type).
    static std::string state(size_t i) { return element("x", i); }
    static std::string input(size_t i) { return element("u", i); }
    static std::string parameter(const std::string &name) { return "p->" + name; }
    static std::string element(const std::string &array, size_t i) { return array + "[" + std::to_string(i) + "]"; }
    // text with the context's placeholders filled: {{real}} the type, {{lit X}} the literal of the
    // decimal X, {{tolerance X}} the literal of tolerance(X), {{math f}} the function f,
    // {{from_double}}; every other {{...}} is left for the template filler.
    std::string instantiate(const std::string &text) const;

private:
    RealType real_;
};

}  // namespace eomgen

#endif
