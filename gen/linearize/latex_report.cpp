#include "linearize/latex_report.h"

#include <cctype>
#include <set>
#include <sstream>

#include "symbolic/functions.h"

namespace eomgen {

using namespace GiNaC;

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

// a name without accents and subscripts: letters then digits
std::string stem(const std::string &name)
{
    size_t letters = name.size();
    while (letters > 0 && std::isdigit(static_cast<unsigned char>(name[letters - 1]))) --letters;
    const std::string word = name.substr(0, letters), digits = name.substr(letters);
    std::string tex = kGreek.count(word) ? "\\" + word : word.size() > 1 ? "\\mathrm{" + word + "}" : word;
    return digits.empty() || word.empty() ? (word.empty() ? digits : tex) : tex + "_{" + digits + "}";
}

std::string escaped(const std::string &s)
{
    std::string out;
    for (char c : s) {
        if (c == '_' || c == '&' || c == '%' || c == '#' || c == '$' || c == '{' || c == '}') out += '\\';
        out += c;
    }
    return out;
}

// e in TeX, with the model's symbols renamed through latex_name and groups dropped
std::string tex(const ex &e, const exmap &names)
{
    std::ostringstream os;
    without_groups(e).subs(names, subs_options::no_pattern).print(GiNaC::print_latex(os));
    return os.str();
}

void matrix_equation(std::ostream &out, const std::string &name, const matrix &a, const exmap &names)
{
    out << "\\[\n" << name << " = ";
    if (a.rows() == 0 || a.cols() == 0) {
        out << "0 \\quad (\\text{empty})\n\\]\n";
        return;
    }
    out << "\\begin{pmatrix}\n";
    for (unsigned i = 0; i < a.rows(); ++i) {
        for (unsigned j = 0; j < a.cols(); ++j) out << (j ? " & " : "  ") << tex(a(i, j), names);
        out << (i + 1 < a.rows() ? " \\\\\n" : "\n");
    }
    out << "\\end{pmatrix}\n\\]\n";
}

}  // namespace

std::string latex_name(const std::string &name)
{
    if (ends_with(name, "_ddot")) return "\\ddot{" + latex_name(name.substr(0, name.size() - 5)) + "}";
    if (ends_with(name, "_dot")) return "\\dot{" + latex_name(name.substr(0, name.size() - 4)) + "}";
    const size_t us = name.find('_');
    if (us == std::string::npos || us == 0 || us + 1 == name.size()) return stem(name);
    return stem(name.substr(0, us)) + "_{" + latex_name(name.substr(us + 1)) + "}";
}

void print_latex_report(std::ostream &out, const DerivedModel &d, const OperatingPoint &pt, const std::string &how,
                 const SymbolicLinearization &L)
{
    const SystemInterface &m = d.sys();
    exmap names;
    auto rename = [&](const symbol &s, const std::string &name) { names[s] = symbol(name, latex_name(name)); };
    for (const auto *list : {&m.states, &m.inputs, &m.params})
        for (const auto &v : *list) rename(v.sym, v.name);
    for (const auto &a : L.accelerations) rename(a.first, a.first.get_name());
    out << "\\documentclass{article}\n\\usepackage{amsmath}\n\\setcounter{MaxMatrixCols}{64}\n\\begin{document}\n";
    out << "\\section*{Linearization of model \\texttt{" << escaped(m.name) << "}}\n";
    out << "About " << escaped(how) << ", $t = 0$. The point:\n\\begin{align*}\n";
    for (size_t i = 0; i < m.states.size(); ++i)
        out << "  " << latex_name(m.states[i].name) << " &= "
            << tex(pt.exact_x.empty() ? ex(pt.x[i]) : pt.exact_x[i], names) << " \\\\\n";
    for (size_t i = 0; i < m.inputs.size(); ++i)
        out << "  " << latex_name(m.inputs[i].name) << " &= "
            << tex(pt.exact_u.empty() ? ex(pt.u[i]) : pt.exact_u[i], names) << " \\\\\n";
    out << "\\end{align*}\n";
    if (!L.accelerations.empty()) {
        out << "The accelerations at the point are symbols in the entries:\n\\begin{align*}\n";
        for (const auto &a : L.accelerations) out << "  " << latex_name(a.first.get_name()) << " &= " << tex(a.second, names) << " \\\\\n";
        out << "\\end{align*}\n";
    }
    if (L.second_order) {
        out << "Second-order form $M\\,\\delta\\ddot q + (D + G)\\,\\delta\\dot q + (S + N)\\,\\delta q = B_u\\,\\delta u$ "
               "(rows and columns in the order of the coordinates):\n";
        matrix_equation(out, "M", L.M, names);
        matrix_equation(out, "D", symmetric_part(L.C, 1), names);
        matrix_equation(out, "G", symmetric_part(L.C, -1), names);
        matrix_equation(out, "S", symmetric_part(L.K, 1), names);
        matrix_equation(out, "N", symmetric_part(L.K, -1), names);
        matrix_equation(out, "B_u", L.Bu, names);
        out << "Characteristic polynomial $\\det(M s^2 + C s + K)$:\n";
    } else {
        out << "Descriptor form $E\\,\\delta\\dot x = F\\,\\delta x + G\\,\\delta u$ (rows and columns in the order of "
               "the states):\n";
        matrix_equation(out, "E", L.E, names);
        matrix_equation(out, "F", L.F, names);
        matrix_equation(out, "G", L.G, names);
        out << "Characteristic polynomial $\\det(s E - F)$:\n";
    }
    const ex poly = L.characteristic.expand();
    if (!L.characteristic_is_symbolic) out << "(with the parameters at their values: the symbolic expansion is beyond its budget)\n";
    if (poly.is_zero()) {
        out << "not computed (more than " << kMaxNumericDeterminant << " rows).\n";
    } else {
        out << "\\begin{align*}\n  p(s) &= ";
        bool first = true;
        for (int k = poly.degree(L.s); k >= 0; --k) {
            const ex c = poly.coeff(L.s, k).normal();
            if (c.is_zero()) continue;
            out << (first ? "" : " \\\\\n  &\\quad + ") << "\\left(" << tex(c, names) << "\\right)" << (k ? " s^{" + std::to_string(k) + "}" : "");
            first = false;
        }
        out << "\n\\end{align*}\n";
    }
    out << "\\end{document}\n";
}

}  // namespace eomgen
