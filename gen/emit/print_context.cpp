#include "emit/print_context.h"

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace eomgen {

std::optional<RealType> real_type_named(std::string_view name)
{
    if (name == "double") return RealType::Double;
    if (name == "float") return RealType::Float;
    return std::nullopt;
}

const char *real_type_name(RealType r) { return r == RealType::Float ? "float" : "double"; }

namespace {

// The shortest %g text of d that `reads` maps back to d, then the fixed form where it is at most
// four characters longer (1000.0, not 1e+03), with a '.' or an exponent.
template <typename Real>
std::string shortest_decimal(Real d, int max_digits, Real (*reads)(const char *))
{
    char buf[48];
    for (int prec = 1; prec <= max_digits; ++prec) {
        std::snprintf(buf, sizeof buf, "%.*g", prec, static_cast<double>(d));
        if (reads(buf) == d) break;
    }
    std::string s = buf;
    if (s.find('e') != std::string::npos && std::fabs(d) >= Real(1e-4) && std::fabs(d) < Real(1e15)) {
        for (int decimals = 0; decimals <= 20; ++decimals) {
            std::snprintf(buf, sizeof buf, "%.*f", decimals, static_cast<double>(d));
            if (reads(buf) == d) {
                if (std::strlen(buf) <= s.size() + 4) s = buf;
                break;
            }
        }
    }
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
}

double read_double(const char *s) { return std::strtod(s, nullptr); }
float read_float(const char *s) { return std::strtof(s, nullptr); }

}  // namespace

bool fits_float(double d)
{
    const float f = static_cast<float>(d);
    return d == 0 || (std::isfinite(f) && std::fabs(f) >= FLT_MIN);
}

std::string PrintContext::literal(double d) const
{
    if (!std::isfinite(d)) throw std::runtime_error("non-finite constant in an expression");
    if (d == 0) d = 0;  // -0.0 prints as 0.0: the sign of a zero constant is not the model's
    if (real_ == RealType::Double) return shortest_decimal(d, 17, read_double);
    if (!fits_float(d))
        throw FloatRangeError(d, "constant " + shortest_decimal(d, 17, read_double) + " does not fit float");
    return shortest_decimal(static_cast<float>(d), 9, read_float) + "f";
}

double PrintContext::tolerance(double in_double) const
{
    return real_ == RealType::Float ? in_double * (double(FLT_EPSILON) / DBL_EPSILON) : in_double;
}

std::string PrintContext::math(std::string_view c_name) const
{
    if (real_ == RealType::Double || c_name.substr(0, 4) == "eom_") return std::string(c_name);
    return std::string(c_name) + "f";
}

std::string PrintContext::instantiate(const std::string &text) const
{
    std::string out;
    size_t pos = 0;
    for (;;) {
        const size_t open = text.find("{{", pos);
        if (open == std::string::npos) break;
        const size_t close = text.find("}}", open);
        if (close == std::string::npos) break;
        const std::string key = text.substr(open + 2, close - open - 2);
        std::string value;
        bool ours = true;
        if (key == "real")
            value = type();
        else if (key == "from_double")
            value = from_double();
        else if (key.compare(0, 4, "lit ") == 0)
            value = literal(std::strtod(key.c_str() + 4, nullptr));
        else if (key.compare(0, 10, "tolerance ") == 0)
            value = literal(tolerance(std::strtod(key.c_str() + 10, nullptr)));
        else if (key.compare(0, 5, "math ") == 0)
            value = math(key.substr(5));
        else
            ours = false;
        out.append(text, pos, open - pos);
        out += ours ? value : text.substr(open, close + 2 - open);
        pos = close + 2;
    }
    out.append(text, pos, std::string::npos);
    return out;
}

}  // namespace eomgen
