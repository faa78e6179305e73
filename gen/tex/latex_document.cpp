#include "tex/latex_document.h"

#include <sstream>

#include "emit/emit.h"
#include "lang/diagnostics.h"
#include "lang/tex_names.h"
#include "tex/tex_printer.h"

namespace eomgen {

using namespace GiNaC;

namespace {

// The page (a4paper, margin 2cm, 11pt) holds about this many of the printer's glyph widths; a
// continuation line starts after \quad.
constexpr double kLineWidth = 74;
constexpr double kIndent = 4;
// An entry of at most this many nodes is expanded too, and printed expanded unless that is more
// than 1.5 times as long (GiNaC expands a small expression at once, a large one maybe never).
constexpr long kMaxExpanded = 400;
// The shared subexpressions an entry names (LatexOptions::named_above) have at least this many nodes.
constexpr long kMinNamed = 12;

std::string number_text(const numeric &v)
{
    const double d = v.to_double();
    return (d < 0 ? "-" : "") + tex_number(std::fabs(d));
}

// "a, b, c" of the variables' TeX names, or "none"
std::string names(const std::vector<Variable> &vars)
{
    std::string s;
    for (const auto &v : vars) s += (s.empty() ? "" : ",\\ ") + latex_name(v.name);
    return s;
}

std::string index(size_t i, size_t j, size_t n)
{
    return n > 9 ? std::to_string(i + 1) + "," + std::to_string(j + 1) : std::to_string(i + 1) + std::to_string(j + 1);
}

// Rows of one align* environment, each an equation lhs = value, broken into lines.
class Equations {
public:
    Equations(std::ostream &out, TexExpressions &tex, const LatexOptions &opt)
        : out_(out), tex_(tex), names_(tex.names()), named_above_(opt.named_above)
    {
    }
    ~Equations() { close(); }

    void row(const std::string &lhs, const ex &value)
    {
        open();
        Scaled v = tex_.add(value);
        long size = inline_size(tex_.dag(), v, kMaxPrintedNodes + 1);
        // the expanded form where it is not much longer: a sum of products reads term by term
        if (size <= kMaxExpanded) {
            const Scaled x = tex_.add(value.expand());
            const long expanded = inline_size(tex_.dag(), x, kMaxPrintedNodes + 1);
            if (2 * expanded <= 3 * size) v = x, size = expanded;
        }
        std::vector<int> named;
        if (size > named_above_) {
            named = shared_subexpressions(tex_.dag(), v, names_, kMinNamed);
            for (int id : named) {
                const std::string name = name_head() + "_{" + std::to_string(names_.size() + 1) + "}";
                names_[id] = name;
            }
        }
        print(lhs, v);
        if (named.empty()) return;
        out_ << " \\\\\n\\intertext{where}\n";
        rows_ = 0;
        for (int id : named) print(names_[id], {1, id});
        close();  // the next entry in an environment of its own: not one of the definitions
    }
    void close()
    {
        if (open_) out_ << "\n\\end{align*}\n";
        open_ = false;
        rows_ = 0;
    }

private:
    // lhs = v, broken into lines, or a note where it is too long to print
    void print(const std::string &lhs, const Scaled &v)
    {
        out_ << (rows_++ ? " \\\\\n" : "") << "  " << lhs << " &= ";
        if (inline_size(tex_.dag(), v, kMaxPrintedNodes + 1, &names_) > kMaxPrintedNodes) {
            out_ << "\\text{(not printed: more than " << kMaxPrintedNodes << " nodes written out)}";
            return;
        }
        const double lhs_width = 0.75 * static_cast<double>(lhs.size());  // markup makes TeX longer than it looks
        const auto lines = tex_lines(tex_.dag(), v, {kLineWidth - std::min(lhs_width, 12.0), kLineWidth - kIndent}, &names_);
        for (size_t i = 0; i < lines.size(); ++i) out_ << (i ? " \\\\\n  &\\quad " : "") << lines[i];
    }
    // \chi, unless a model name is written so
    std::string name_head() const
    {
        for (const char *head : {"\\chi", "\\Xi", "\\Upsilon"})
            if (!tex_.uses_head(head)) return head;
        return "\\mathcal{S}";
    }
    void open()
    {
        if (!open_) out_ << "\\begin{align*}\n";
        open_ = true;
    }
    std::ostream &out_;
    TexExpressions &tex_;
    TexNames &names_;
    long named_above_;
    bool open_ = false;
    int rows_ = 0;
};

void interface_text(std::ostream &out, const SystemInterface &m)
{
    out << "States $x = (" << names(m.states) << ")$";
    if (!m.inputs.empty()) out << ", inputs $u = (" << names(m.inputs) << ")$";
    out << ".\n";
    if (!m.params.empty()) {
        out << "Parameters (default values):";
        for (size_t i = 0; i < m.params.size(); ++i)
            out << (i ? ",\n" : "\n") << "$" << latex_name(m.params[i].name) << " = " << number_text(m.params[i].value) << "$";
        out << ".\n";
    }
}

void outputs(std::ostream &out, TexExpressions &tex, const SystemInterface &m, const LatexOptions &opt)
{
    if (m.outputs.empty()) return;
    out << "\\subsection*{Outputs}\n";
    Equations eq(out, tex, opt);
    for (const auto &o : m.outputs) eq.row(latex_name(o.name), o.value);
}

void ode_section(std::ostream &out, TexExpressions &tex, const OdeSystem &m, const LatexOptions &opt)
{
    interface_text(out, m);
    out << "\\subsection*{Equations}\n";
    {
        Equations eq(out, tex, opt);
        for (size_t i = 0; i < m.states.size(); ++i) eq.row(latex_derivative(m.states[i].name), m.rhs[i]);
    }
    outputs(out, tex, m, opt);
}

void mech_section(std::ostream &out, TexExpressions &tex, const MechModel &m, const EquationsOfMotion &eom, const LatexOptions &opt)
{
    interface_text(out, m);
    const size_t n = eom.n;
    std::vector<std::string> speeds;
    for (size_t i = 0; i < n; ++i) speeds.push_back(latex_name(m.speeds[i].name));
    std::string u;
    for (const auto &s : speeds) u += (u.empty() ? "" : ",\\ ") + s;
    out << (m.method == Method::kane ? "Kane's method" : "Lagrange's equations") << ": $M\\,\\dot u = f$ with the speeds $u = (" << u
        << ")$";
    if (eom.speeds_are_rates) out << ", the rates of the coordinates";
    out << ".\n";

    out << "\\subsection*{Mass matrix}\n$M$ is symmetric: its entries on and below the diagonal, rows and columns in the order of "
           "the speeds; the entries not listed are zero.\n";
    {
        Equations eq(out, tex, opt);
        for (size_t i = 0; i < n; ++i)
            for (size_t j = 0; j <= i; ++j)
                if (!eom.M[i * n + j].is_zero()) eq.row("M_{" + index(i, j, n) + "}", eom.M[i * n + j]);
    }
    out << "\\subsection*{Right-hand side}\n";
    {
        Equations eq(out, tex, opt);
        for (size_t i = 0; i < n; ++i) eq.row("f_{" + std::to_string(i + 1) + "}", eom.f[i]);
    }
    if (!eom.speeds_are_rates) {
        out << "\\subsection*{Kinematic differential equations}\n";
        Equations eq(out, tex, opt);
        for (size_t i = 0; i < m.coords.size(); ++i) eq.row(latex_derivative(m.coords[i].name), eom.kinematic[i]);
        for (const auto &d : eom.dependent) eq.row(latex_name(d.name), d.value);
    }
    out << "\\subsection*{Generalized active forces}\nOf the applied forces, torques and generalized forces (not gravity, "
           "potentials or dissipation), one per speed.\n";
    {
        Equations eq(out, tex, opt);
        for (size_t i = 0; i < n; ++i) eq.row("Q_{" + speeds[i] + "}", eom.applied[i]);
    }
    out << "\\subsection*{Energies}\nKinetic energy $T$ and potential energy $U$ (gravity included).\n";
    {
        Equations eq(out, tex, opt);
        eq.row("T", eom.kinetic);
        eq.row("U", eom.potential);
    }
    outputs(out, tex, m, opt);
}

// the nonzero entries of a as name_{sub ij}
void matrix_rows(Equations &eq, const std::string &name, const matrix &a, const std::string &sub = "")
{
    for (unsigned i = 0; i < a.rows(); ++i)
        for (unsigned j = 0; j < a.cols(); ++j)
            if (!a(i, j).is_zero()) eq.row(name + "_{" + sub + index(i, j, std::max(a.rows(), a.cols())) + "}", a(i, j));
}

// The symbolic linearization at the model's operating_point, entry by entry (the matrices of
// `eomgen linearize --format latex`, docs/linearize.md).
void linearization_section(std::ostream &out, TexExpressions &tex, const DerivedModel &d, const LatexOptions &opt)
{
    const SystemInterface &m = d.sys();
    if (!m.operating_point) return;
    out << "\\subsection*{Linearization at the operating point}\n";
    if (d.mech && !emitted_inverse_blocks(*d.mech, d.eom).empty()) {
        out << "Not printed: the model has numerically solved kinematic blocks, whose inverse is only known as numbers.\n";
        return;
    }
    OperatingPoint pt = initial_point(m);
    model_operating_point(m, pt);
    SymbolicLinearization L;
    try {
        L = symbolic_linearization(d, pt);
    } catch (const GiNaC::pole_error &e) {
        throw SourceError(m.operating_point->pos, "cannot linearize model " + m.name + " at its operating point: a function of its "
                                                  "equations has a pole there (" + std::string(e.what()) + ")");
    }
    out << "The point (line " << m.operating_point->pos.line << " of the model file), with $t = 0$:\n";
    {
        Equations eq(out, tex, opt);
        for (size_t i = 0; i < m.states.size(); ++i) eq.row(latex_name(m.states[i].name), pt.exact_x.empty() ? ex(pt.x[i]) : pt.exact_x[i]);
        for (size_t i = 0; i < m.inputs.size(); ++i) eq.row(latex_name(m.inputs[i].name), pt.exact_u.empty() ? ex(pt.u[i]) : pt.exact_u[i]);
    }
    if (!L.accelerations.empty()) {
        out << "The accelerations at the point are symbols in the entries:\n";
        Equations eq(out, tex, opt);
        for (const auto &a : L.accelerations) eq.row(latex_name(a.first.get_name()), a.second);
    }
    Equations eq(out, tex, opt);
    if (L.second_order) {
        out << "Second-order form $M\\,\\delta\\ddot q + (D + G)\\,\\delta\\dot q + (S + N)\\,\\delta q = B_u\\,\\delta u$ (rows "
               "and columns in the order of the coordinates; the entries not listed are zero):\n";
        matrix_rows(eq, "M", L.M);
        matrix_rows(eq, "D", symmetric_part(L.C, 1));
        matrix_rows(eq, "G", symmetric_part(L.C, -1));
        matrix_rows(eq, "S", symmetric_part(L.K, 1));
        matrix_rows(eq, "N", symmetric_part(L.K, -1));
        matrix_rows(eq, "B", L.Bu, "u,");
    } else {
        out << "Descriptor form $E\\,\\delta\\dot x = F\\,\\delta x + G\\,\\delta u$ (rows and columns in the order of the "
               "states; the entries not listed are zero):\n";
        matrix_rows(eq, "E", L.E);
        matrix_rows(eq, "F", L.F);
        matrix_rows(eq, "G", L.G);
    }
}

}  // namespace

std::string latex_document(const std::vector<const DerivedModel *> &models, const std::string &source, const LatexOptions &opt)
{
    std::ostringstream out;
    out << "\\documentclass[11pt]{article}\n\\usepackage[a4paper,margin=2cm]{geometry}\n\\usepackage{amsmath}\n"
           "\\allowdisplaybreaks\n\\setlength{\\parindent}{0pt}\n\\setlength{\\parskip}{0.5ex}\n\\begin{document}\n";
    out << "\\begin{center}\\Large Equations of motion of \\texttt{" << latex_text(source) << "}\\end{center}\n";
    for (const DerivedModel *d : models) {
        const SystemInterface &m = d->sys();
        out << "\\section{Model \\texttt{" << latex_text(m.name) << "}}\n";
        if (!m.description.empty()) out << "\\emph{" << latex_text(m.description) << "}\n\n";
        TexExpressions tex;  // one per model: its names of subexpressions are numbered through it
        if (d->mech)
            mech_section(out, tex, *d->mech, d->eom, opt);
        else
            ode_section(out, tex, *d->ode, opt);
        linearization_section(out, tex, *d, opt);
    }
    out << "\\end{document}\n";
    return out.str();
}

}  // namespace eomgen
