// latex_report.h - `eomgen linearize --format latex`: the symbolic matrices and the characteristic
// polynomial as a complete LaTeX document (amsmath), printed by GiNaC's print_latex with the
// model's names mapped to TeX (latex_name).
#ifndef EOMGEN_LATEX_REPORT_H
#define EOMGEN_LATEX_REPORT_H

#include <ostream>
#include <string>

#include "linearize/linearization.h"

namespace eomgen {

// A model name in TeX: a Greek letter's name as its command (lambda -> \lambda, Omega ->
// \Omega), trailing digits and what follows the first '_' as a subscript (m_f -> m_{f}, I1 ->
// I_{1}), a `_dot` or `_ddot` ending as an accent (q_dot -> \dot{q}, theta_ddot -> \ddot{\theta}),
// other names of several letters upright (\mathrm{area}).
std::string latex_name(const std::string &name);

// The document for the model d linearized at pt (`how`: which point) with the symbolic L.
void print_latex_report(std::ostream &out, const DerivedModel &d, const OperatingPoint &pt, const std::string &how,
                 const SymbolicLinearization &L);

}  // namespace eomgen

#endif
