// units.cpp - see units.h.
#include "model/units.h"

#include <cctype>
#include <set>

namespace eomgen {

std::string rate_unit(const std::string &unit)
{
    if (unit.empty()) return "";
    if (unit == "-" || unit == "1") return "1/s";
    return unit + "/s";
}

bool is_coherent_si(const std::string &unit)
{
    // SI base units and the derived units with special names (the SI Brochure's tables 2 and 4);
    // kg is the one base unit with a prefix
    static const std::set<std::string> si = {"m",  "kg", "s",  "A",  "K",   "mol", "cd", "rad", "sr", "Hz", "N",
                                             "Pa", "J",  "W",  "C",  "V",   "F",   "ohm", "S",  "Wb", "T",  "H",
                                             "lm", "lx", "Bq", "Gy", "Sv",  "kat"};
    if (unit.empty()) return false;
    if (unit == "-" || unit == "1") return true;
    for (size_t i = 0; i < unit.size();) {
        const unsigned char c = static_cast<unsigned char>(unit[i]);
        size_t j = i + 1;
        auto word = [&](unsigned char w) { return std::isalnum(w) || w == '_' || w == '.'; };
        if (std::isdigit(c) || c == '.') {  // a number (an exponent, 2e-1 included)
            while (j < unit.size() && (word(static_cast<unsigned char>(unit[j])) ||
                                       ((unit[j] == '-' || unit[j] == '+') && (unit[j - 1] == 'e' || unit[j - 1] == 'E'))))
                ++j;
        } else if (std::isalpha(c) || c == '_') {
            while (j < unit.size() && word(static_cast<unsigned char>(unit[j]))) ++j;
            if (!si.count(unit.substr(i, j - i))) return false;
        }
        i = j;
    }
    return true;
}

bool all_coherent_si(const SystemInterface &m)
{
    for (const auto *list : {&m.params, &m.inputs, &m.states})
        for (const Variable &v : *list)
            if (!is_coherent_si(v.unit)) return false;
    return true;
}

}  // namespace eomgen
