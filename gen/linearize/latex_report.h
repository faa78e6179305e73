// latex_report.h - `eomgen linearize --format latex`: the symbolic matrices and the characteristic
// polynomial as a complete LaTeX document (amsmath), printed by GiNaC's print_latex with the
// model's names mapped to TeX (lang/tex_names.h).
#ifndef EOMGEN_LATEX_REPORT_H
#define EOMGEN_LATEX_REPORT_H

#include <ostream>
#include <string>

#include "linearize/linearization.h"

namespace eomgen {

// The document for the model d linearized at pt (`how`: which point) with the symbolic L.
void print_latex_report(std::ostream &out, const DerivedModel &d, const OperatingPoint &pt, const std::string &how,
                 const SymbolicLinearization &L);

}  // namespace eomgen

#endif
