// latex_document.h - `eomgen latex`: the derived equations of models as one LaTeX document
// (amsmath, geometry: Debian's texlive-latex-base), printed from the DAG (tex_printer.h).
//
// Per mechanical model: the states, inputs and parameters; the mass matrix M, entry by entry, its
// lower triangle; f; the kinematic differential equations and dependent speeds of Kane models;
// the generalized active forces of the applied forces, torques and genforces; T and U; the
// outputs; and with an operating_point line, the symbolic linearization there (linearize/). Per
// explicit ODE model: the der() equations and the outputs. docs/latex.md describes the document.
#ifndef EOMGEN_LATEX_DOCUMENT_H
#define EOMGEN_LATEX_DOCUMENT_H

#include <string>
#include <vector>

#include "linearize/linearization.h"

namespace eomgen {

// An entry (or a definition of a name) whose text, with the names, would still hold more nodes
// than this is not printed: its place says so.
constexpr long kMaxPrintedNodes = 2500;

struct LatexOptions {
    // An entry whose text would hold more nodes than this names its shared subexpressions
    // (\chi_{k}, defined after it): written as a tree it would repeat them.
    long named_above = 1500;
};

// The document of the models (derived in the file's order), for the model file named source.
// Throws SourceError where the linearization at an operating point meets a pole.
std::string latex_document(const std::vector<const DerivedModel *> &models, const std::string &source,
                           const LatexOptions &opt = {});

}  // namespace eomgen

#endif
