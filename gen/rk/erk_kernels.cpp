// erk_kernels.cpp - see erk_kernels.h.
#include "rk/erk_kernels.h"

#include "output/output_files.h"
#include "rk/tableau_file.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using GiNaC::ex;

// One term c * k_j[n] of a stage sum, with c exact.
struct Term {
    int slope;
    ex coeff;
};

std::vector<Term> nonzero_terms(const std::vector<ex> &row, int count)
{
    std::vector<Term> out;
    for (int j = 0; j < count; ++j)
        if (!row[j].is_zero())
            out.push_back({j, row[j]});
    return out;
}

// A sum as a balanced tree: on small models what a step waits for is the chain of dependent
// additions, and the tree halves it.
std::string tree_sum(const std::vector<std::string> &parts, size_t lo, size_t hi)
{
    if (hi - lo == 1)
        return parts[lo];
    const size_t mid = lo + (hi - lo + 1) / 2;
    const std::string left = tree_sum(parts, lo, mid), right = tree_sum(parts, mid, hi);
    if (right[0] == '-')
        return "(" + left + " - " + right.substr(1) + ")";
    return "(" + left + " + " + right + ")";
}

std::string weighted_sum(const std::vector<Term> &terms)
{
    std::vector<std::string> parts;
    for (const Term &t : terms)
        parts.push_back(c_literal(nearest_double(t.coeff)) + " * k" + std::to_string(t.slope) + "[n]");
    if (parts.empty())
        return "EOM_LIT(0.0)";
    return tree_sum(parts, 0, parts.size());
}

bool is_explicit(const Tableau &t)
{
    for (int i = 0; i < t.stages; ++i)
        for (int j = i; j < t.stages; ++j)
            if (!t.a[i * t.stages + j].is_zero())
                return false;
    return true;
}

// First same as last: the last stage is f at the new state.
bool is_fsal(const Tableau &t)
{
    const int s = t.stages;
    if (t.c[s - 1] != 1)
        return false;
    for (int j = 0; j < s; ++j)
        if (t.a[(s - 1) * s + j] != t.b[j])
            return false;
    return true;
}

std::string stages_signature(const Tableau &t)
{
    return "int eom_erk_kernel_" + t.name +
           "_stages(const eom_system *sys, eom_real t, eom_real h, const eom_real *x, eom_real *k,\n"
           "    eom_real *xs, eom_real *xnew, unsigned long *rhs_calls)";
}

std::string combine_signature(const Tableau &t)
{
    return "void eom_erk_kernel_" + t.name +
           "_combine(int nx, eom_real h, eom_real atol, const eom_real *atol_vec, eom_real rtol,\n"
           "    const eom_real *x, const eom_real *k, eom_real *xnew, eom_real *sq)";
}

std::string slope_pointers(const std::vector<bool> &used, bool writable)
{
    std::ostringstream os;
    for (size_t j = 0; j < used.size(); ++j)
        if (used[j])
            os << "    " << (writable ? "eom_real" : "const eom_real") << " *const k" << j << " = k"
           << (j > 0 ? " + " + std::to_string(j) + " * st" : "") << ";\n";
    return os.str();
}

// Whether some stage adds the slope just before it (the usual case; then it is added apart).
bool uses_h_last(const Tableau &t)
{
    for (int i = 1; i < t.stages; ++i)
        if (!t.a[i * t.stages + i - 1].is_zero())
            return true;
    return false;
}

void print_stages(std::ostream &os, const Tableau &t)
{
    const int s = t.stages;
    const bool fsal = is_fsal(t);
    os << stages_signature(t) << "\n{\n"
       << "    const eom_model *m = sys->model;\n"
       << "    const int nx = m->nx;\n"
       << "    const size_t st = (size_t)nx;\n"
       << slope_pointers(std::vector<bool>(s, true), true) << (uses_h_last(t) ? "    eom_real h_last;\n" : "")
       << "    int n, rc;\n"
       << (fsal ? "" : "    (void)xnew;\n");
    for (int i = 1; i < s; ++i) {
        std::vector<Term> terms = nonzero_terms(std::vector<ex>(t.a.begin() + i * s, t.a.begin() + i * s + i), i);
        const char *arg = (fsal && i == s - 1) ? "xnew" : "xs";
        os << "\n    /* stage " << i + 1 << " */\n";
        if (terms.empty()) {
            arg = "x";
        } else {
            // The newest slope is added last, alone on the critical path: the older ones are
            // summed while the model computes it.
            const Term newest = terms.back();
            const bool newest_is_last = newest.slope == i - 1;
            std::vector<Term> older = terms;
            if (newest_is_last) {
                older.pop_back();
                os << "    h_last = h * " << c_literal(nearest_double(newest.coeff)) << ";\n";
            }
            os << "    for (n = 0; n < nx; ++n)\n        " << arg << "[n] = ";
            if (older.empty())
                os << "x[n] + h_last * k" << newest.slope << "[n];\n";
            else if (newest_is_last)
                os << "(x[n] + h * " << weighted_sum(older) << ") + h_last * k" << newest.slope << "[n];\n";
            else
                os << "x[n] + h * " << weighted_sum(older) << ";\n";
        }
        os << "    rc = m->rhs(t + " << c_literal(nearest_double(t.c[i])) << " * h, " << arg
           << ", sys->u, sys->params, k" << i << ");\n"
           << "    ++*rhs_calls;\n"
           << "    if (rc != EOM_OK)\n        return rc;\n";
    }
    os << "    return EOM_OK;\n}\n";
}

void print_combine(std::ostream &os, const Tableau &t)
{
    const int s = t.stages;
    const bool fsal = is_fsal(t);
    std::vector<std::vector<Term>> errors;
    for (const std::vector<ex> *hat : {&t.bhat, &t.bhat2}) {
        if (hat->empty())
            continue;
        std::vector<ex> diff;
        for (int j = 0; j < s; ++j)
            diff.push_back(GiNaC::expand(t.b[j] - (*hat)[j]));
        errors.push_back(nonzero_terms(diff, s));
    }
    const std::vector<Term> solution = fsal ? std::vector<Term>() : nonzero_terms(t.b, s);
    std::vector<bool> used(s, false);
    for (const Term &term : solution)
        used[term.slope] = true;
    for (const auto &terms : errors)
        for (const Term &term : terms)
            used[term.slope] = true;
    os << combine_signature(t) << "\n{\n"
       << "    const size_t st = (size_t)nx;\n"
       << slope_pointers(used, false);
    for (size_t e = 0; e < errors.size(); ++e)
        os << "    eom_real sq" << e << " = EOM_LIT(0.0);\n";
    os << "    int n;\n"
       << "    for (n = 0; n < nx; ++n) {\n";
    if (fsal)
        os << "        const eom_real xn = xnew[n]; /* the last stage's argument */\n";
    else
        os << "        const eom_real xn = x[n] + h * " << weighted_sum(solution) << ";\n";
    os << "        const eom_real ax = eom_mathop(fabs)(x[n]), an = eom_mathop(fabs)(xn);\n"
       << "        const eom_real an_tol = atol_vec != NULL ? atol_vec[n] : atol;\n"
       << "        const eom_real isk = EOM_LIT(1.0) / (an_tol + rtol * (ax > an ? ax : an));\n";
    for (size_t e = 0; e < errors.size(); ++e)
        os << "        const eom_real d" << e << " = " << weighted_sum(errors[e]) << " * isk;\n";
    if (!fsal)
        os << "        xnew[n] = xn;\n";
    for (size_t e = 0; e < errors.size(); ++e)
        os << "        sq" << e << " += d" << e << " * d" << e << ";\n";
    os << "    }\n";
    for (size_t e = 0; e < errors.size(); ++e)
        os << "    sq[" << e << "] = sq" << e << ";\n";
    if (fsal)
        os << "    (void)h;\n";
    os << "}\n";
}

const char *const kBanner =
    "/* Generated by `eomgen erk-kernels` from runtime/tableaus.txt; do not edit (regenerate with\n"
    " * `cmake --build build --target update-generated`; the test runtime_erk_kernels_current fails\n"
    " * while this file differs from what the tableau file gives). */\n";

std::string header_text(const std::vector<const Tableau *> &tabs)
{
    std::ostringstream os;
    os << kBanner
       << "/* eom_erk_kernels.h - constant-coefficient stage loops of the adaptive explicit pairs.\n"
          " *\n"
          " * _stages: given k_1 = f(t, x) in k[0..nx), evaluates stages 2..s into k + i nx (stage\n"
          " * arguments in xs; a first-same-as-last method builds its last one, the new state, in\n"
          " * xnew). Returns EOM_OK or the first model error code. rhs_calls counts the calls.\n"
          " * _combine: xnew = x + h sum b_i k_i (already there for first-same-as-last methods) and,\n"
          " * for each embedded solution e, sq[e] = sum_n (sum_i (b_i - bhat_e,i) k_i[n] / sk_n)^2\n"
          " * with sk_n = atol_n + rtol max(|x_n|, |xnew_n|), atol_n = atol_vec[n] or, when atol_vec is\n"
          " * NULL, atol: the error without its factor h. */\n"
          "#ifndef EOM_ERK_KERNELS_H\n#define EOM_ERK_KERNELS_H\n\n#include \"eom_stepper.h\"\n\n";
    for (const Tableau *t : tabs) {
        int n_err = t->bhat2.empty() ? 1 : 2;
        os << "/* " << t->name << ": " << t->stages << " stages, order " << t->order << "("
           << t->order_hat << "), " << n_err << " error estimate" << (n_err > 1 ? "s" : "")
           << (is_fsal(*t) ? ", first same as last" : "") << " */\n"
           << stages_signature(*t) << ";\n" << combine_signature(*t) << ";\n\n";
    }
    os << "#endif\n";
    return os.str();
}

std::string source_text(const std::vector<const Tableau *> &tabs)
{
    std::ostringstream os;
    os << kBanner << "#include \"eom_erk_kernels.h\"\n\n#include \"eom_math.h\"\n";
    for (const Tableau *t : tabs) {
        os << "\n/* ---- " << t->name << " ---- */\n";
        print_stages(os, *t);
        os << "\n";
        print_combine(os, *t);
    }
    return os.str();
}

// C identifier of a method name: implicit-euler -> implicit_euler.
std::string c_name(const std::string &name)
{
    std::string out = name;
    for (char &ch : out)
        if (ch == '-')
            ch = '_';
    return out;
}

// `const eom_real NAME[n] = {...};`, four entries a line.
void print_array(std::ostream &os, const std::string &decl, const std::vector<ex> &v)
{
    os << decl << "[" << v.size() << "] = {";
    for (size_t i = 0; i < v.size(); ++i) {
        os << (i % 4 == 0 ? "\n    " : " ") << c_literal(nearest_double(v[i]))
           << (i + 1 < v.size() ? "," : "");
    }
    os << "};\n";
}

// runtime/eom_tableau.c: every tableau of the file as const data, with its further arrays
// (bhat2 and the data lines) exported as eom_rk_METHOD_NAME, and the registry in file order.
std::string tableau_text(const std::vector<Tableau> &all)
{
    std::ostringstream os;
    os << kBanner
       << "/* eom_tableau.c - the Butcher tableaus of runtime/tableaus.txt as const data (eom_tableau.h):\n"
          " * each entry the double nearest to its exact value, as an eom_real literal. */\n"
          "#include \"eom_tableau.h\"\n\n#include <stddef.h>\n";
    for (const Tableau &t : all) {
        const std::string n = c_name(t.name);
        os << "\n/* " << t.name << ": " << t.stages << (t.stages == 1 ? " stage" : " stages") << ", order " << t.order;
        if (!t.bhat.empty())
            os << ", embedded order " << t.order_hat;
        os << " */\n";
        print_array(os, "static const eom_real " + n + "_a", t.a);
        print_array(os, "static const eom_real " + n + "_b", t.b);
        print_array(os, "static const eom_real " + n + "_c", t.c);
        if (!t.bhat.empty())
            print_array(os, "static const eom_real " + n + "_bhat", t.bhat);
        if (!t.bhat2.empty())
            print_array(os, "const eom_real eom_rk_" + n + "_bhat2", t.bhat2);
        for (const auto &d : t.data)
            print_array(os, "const eom_real eom_rk_" + n + "_" + d.first, d.second);
        os << "const eom_rk_tableau eom_rk_" << n << " = {\"" << t.name << "\", " << t.stages
           << ", " << t.order << ", " << n << "_a, " << n << "_b, " << n << "_c, "
           << (t.bhat.empty() ? "NULL" : n + "_bhat") << ", " << (t.bhat.empty() ? 0 : t.order_hat)
           << "};\n";
    }
    os << "\nconst eom_rk_tableau *const eom_rk_tableaus[] = {";
    for (size_t i = 0; i < all.size(); ++i)
        os << (i % 4 == 0 ? "\n    " : " ") << "&eom_rk_" << c_name(all[i].name)
           << (i + 1 < all.size() ? "," : "");
    os << "};\nconst int eom_rk_tableaus_count = (int)(sizeof eom_rk_tableaus / sizeof eom_rk_tableaus[0]);\n";
    return os.str();
}

} // namespace

int eomgen_erk_kernels_command(int argc, char **argv)
{
    std::string path = EOM_TABLEAUS_DEFAULT, out_dir = "runtime";
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if ((a == "--tableaus" || a == "-o") && i + 1 < argc) {
            (a == "-o" ? out_dir : path) = argv[++i];
        } else if (a == "--help") {
            std::cout << "usage: eomgen erk-kernels [--tableaus FILE] [-o DIR]\n"
                         "Writes DIR/eom_erk_kernels.c and .h (default DIR: runtime): the\n"
                         "constant-coefficient stage loops of every explicit tableau of FILE that\n"
                         "has an embedded solution; and DIR/eom_tableau.c: every tableau of FILE\n"
                         "as C data.\n";
            return 0;
        } else {
            std::cerr << "eomgen erk-kernels: unknown or incomplete option " << a << "\n";
            return 2;
        }
    }
    std::vector<Tableau> all;
    if (const int rc = read_tableaus(path, all))
        return rc;
    std::vector<const Tableau *> tabs;
    for (const Tableau &t : all)
        if (!t.bhat.empty() && is_explicit(t))
            tabs.push_back(&t);
    std::string header, source, tableaus;
    try {
        header = header_text(tabs);
        source = source_text(tabs);
        tableaus = tableau_text(all);
    } catch (const std::exception &e) {
        std::cerr << "eomgen erk-kernels: " << path << ": " << e.what() << "\n";
        return 1;
    }
    try {
        eomgen::commit_files(out_dir, {{"eom_erk_kernels.h", header},
                                       {"eom_erk_kernels.c", source},
                                       {"eom_tableau.c", tableaus}});
    } catch (const std::exception &e) {
        std::cerr << "eomgen erk-kernels: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
