#include "linearize/latex_report.h"

#include <sstream>

#include "lang/tex_names.h"
#include "symbolic/functions.h"

namespace eomgen {

using namespace GiNaC;

namespace {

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
    out << "\\section*{Linearization of model \\texttt{" << latex_text(m.name) << "}}\n";
    out << "About " << latex_text(how) << ", $t = 0$. The point:\n\\begin{align*}\n";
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
