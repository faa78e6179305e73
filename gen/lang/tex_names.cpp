#include "lang/tex_names.h"

#include <cctype>
#include <set>

namespace eomgen {

namespace {

const std::set<std::string> kGreek = {"alpha", "beta",  "gamma",   "delta", "epsilon", "zeta",  "eta",  "theta",
                                      "iota",  "kappa", "lambda",  "mu",    "nu",      "xi",    "pi",   "rho",
                                      "sigma", "tau",   "upsilon", "phi",   "chi",     "psi",   "omega", "Gamma",
                                      "Delta", "Theta", "Lambda",  "Xi",    "Pi",      "Sigma", "Upsilon", "Phi",
                                      "Psi",   "Omega"};

bool ends_with(const std::string &s, const std::string &tail)
{
    return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// a name without accents and subscripts, letters then digits: the letters in TeX, the digits apart
std::string stem(const std::string &name, std::string *digits)
{
    size_t letters = name.size();
    while (letters > 0 && std::isdigit(static_cast<unsigned char>(name[letters - 1]))) --letters;
    const std::string word = name.substr(0, letters);
    *digits = word.empty() ? "" : name.substr(letters);
    if (word.empty()) return name;  // digits only
    return kGreek.count(word) ? "\\" + word : word.size() > 1 ? "\\mathrm{" + word + "}" : word;
}

// A name as its TeX head (accents included) and subscript (empty: none).
struct TexParts {
    std::string head, sub;
};

TexParts parts(const std::string &name)
{
    for (const char *accent : {"ddot", "dot"}) {
        const std::string tail = std::string("_") + accent;
        if (!ends_with(name, tail)) continue;
        TexParts p = parts(name.substr(0, name.size() - tail.size()));
        p.head = "\\" + std::string(accent) + "{" + p.head + "}";  // on the letter: \dot{q}_{1}
        return p;
    }
    const size_t us = name.find('_');
    const bool subscripted = us != std::string::npos && us != 0 && us + 1 != name.size();
    TexParts p;
    p.head = stem(subscripted ? name.substr(0, us) : name, &p.sub);
    // one subscript of the digits and the rest: W0_1 -> W_{0,1}
    if (subscripted) p.sub += (p.sub.empty() ? "" : ",") + latex_name(name.substr(us + 1));
    return p;
}

}  // namespace

std::string latex_name(const std::string &name)
{
    const TexParts p = parts(name);
    return p.sub.empty() ? p.head : p.head + "_{" + p.sub + "}";
}

std::string latex_derivative(const std::string &name) { return latex_name(name + "_dot"); }

std::string latex_text(const std::string &text)
{
    std::string out;
    for (char c : text) {
        if (c == '\\') {
            out += "\\textbackslash{}";
            continue;
        }
        if (c == '^' || c == '~') {
            out += std::string("\\") + c + "{}";
            continue;
        }
        if (c == '_' || c == '&' || c == '%' || c == '#' || c == '$' || c == '{' || c == '}') out += '\\';
        out += c;
    }
    return out;
}

}  // namespace eomgen
