// tex_printer.h - expressions of the DAG as TeX math, written inline (no temporaries), cut into
// lines at the operators of sums.
//
// The DAG (ir/dag.h) is canonical, so the text is the same in every run; GiNaC's own LaTeX output
// orders terms by hashes that change from process to process. Each model symbol is bound to its
// TeX name (lang/tex_names.h). Within a product the factors are ordered for reading: numbers,
// then names in alphabetical order of their TeX, then functions, then sums; a product with
// negative powers is a fraction. A sum is printed with its terms' signs distributed (the DAG's
// normalization takes a common factor out of a sum: 2 (a + 2 b) is printed 2 a + 4 b).
#ifndef EOMGEN_TEX_PRINTER_H
#define EOMGEN_TEX_PRINTER_H

#include <ginac/ginac.h>

#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "ir/dag.h"

namespace eomgen {

// Names of subexpressions (node -> TeX, e.g. \chi_{3}): the printer writes the name in place of
// the node.
using TexNames = std::unordered_map<int, std::string>;

// A DAG whose symbols are bound to their TeX names as expressions are added, and the names given
// to its subexpressions.
class TexExpressions {
public:
    // e on the DAG, its symbols bound to latex_name(name) (a symbol is named by its GiNaC name).
    Scaled add(const GiNaC::ex &e);
    const Dag &dag() const { return dag_; }
    // whether a symbol's TeX name is `head` or `head` with a subscript
    bool uses_head(const std::string &head) const;
    TexNames &names() { return subexpressions_; }

private:
    Dag dag_;
    std::set<std::string> names_;
    TexNames subexpressions_;
};

// The subexpressions of value to name so that its text repeats less: bottom-up, every node that
// value's tree reaches from more than one parent and whose text, with the names below it, holds
// at least min_nodes nodes (nodes in `named` count as one and are not chosen again). In the
// order a definition may use the ones before it.
std::vector<int> shared_subexpressions(const Dag &dag, const Scaled &value, const TexNames &named, long min_nodes);

// The width of a line, in the printer's estimate of glyphs (a letter, a digit, a Greek letter
// count 1; sub- and superscripts 0.7; function names their letters).
struct TexWidths {
    double first;  // the first line (after the left-hand side)
    double rest;   // the continuation lines
};

// The TeX lines of value, broken before operators of sums (at any depth of parentheses, which are
// \bigl( \bigr) when they span a fraction, never \left \right: each line is balanced TeX) so that
// each line fits its width; a factor that alone is wider than a line (a fraction, a root) stays
// whole on its line.
// With names, the named nodes are written as their names, but for value's own node (the
// definition of a name).
std::vector<std::string> tex_lines(const Dag &dag, const Scaled &value, const TexWidths &widths, const TexNames *names = nullptr);

// How many nodes the inline text of value holds (a node shared by several parents counts each
// time; a named node, but for value's own, once), saturating at cap: printing as a tree repeats
// what the DAG shares.
long inline_size(const Dag &dag, const Scaled &value, long cap, const TexNames *names = nullptr);

// A positive number in TeX: an integer, a fraction of a small denominator (\tfrac{1}{2}), or the
// shortest decimal that reads back as the same double (9.81, 6.02\cdot 10^{23}).
std::string tex_number(double v);

}  // namespace eomgen

#endif
