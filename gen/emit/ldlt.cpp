// ldlt.cpp - the LDL^T factorization and solve, written once and rendered as straight-line code or
// as loops (see ldlt.h).
#include "emit/ldlt.h"

#include <set>
#include <vector>

namespace eomgen {

namespace {

// An index of the algorithm: its value in the straight-line form, where every index is a constant,
// and its C text in the loop form (a loop variable, or a bound such as "j + 1").
struct Index {
    int value = 0;
    std::string text;
};

// Writes the statements of one function body. The algorithm below calls loop_up, loop_down and
// reduce as if it were written with loops; in the straight-line form they run the body for every
// constant index instead of printing a loop.
class Writer {
public:
    Writer(int n, LdltForm form, const std::string &size) : n_(n), loops_(form == LdltForm::Loops), size_(size) {}

    Index constant(int c) const { return {c, std::to_string(c)}; }
    Index size() const { return {n_, size_}; }
    Index plus(const Index &i, int c) const
    {
        return {i.value + c, i.text + (c < 0 ? " - " : " + ") + std::to_string(c < 0 ? -c : c)};
    }

    // array[i * n + j] of the row-major n x n array
    std::string at(const char *array, const Index &i, const Index &j) const
    {
        if (!loops_) return std::string(array) + "[" + std::to_string(i.value * n_ + j.value) + "]";
        return std::string(array) + "[" + i.text + " * " + size_ + " + " + j.text + "]";
    }
    std::string at(const char *array, const Index &i) const
    {
        return std::string(array) + "[" + (loops_ ? i.text : std::to_string(i.value)) + "]";
    }

    // a double the body uses, declared at its top
    std::string local(const std::string &name)
    {
        for (const auto &l : locals_)
            if (l == name) return name;
        locals_.push_back(name);
        return name;
    }

    void line(const std::string &s) { lines_.push_back(std::string(4 * (depth_ + 1), ' ') + s); }

    // body(v) for v = from, from + 1, ..., to - 1
    template <class Body> void loop_up(char var, const Index &from, const Index &to, Body body)
    {
        if (!loops_) {
            for (int v = from.value; v < to.value; ++v) body(constant(v));
            return;
        }
        const std::string v(1, var);
        loop("for (" + v + " = " + from.text + "; " + v + " < " + to.text + "; ++" + v + ")", var, body);
    }

    // body(v) for v = from, from - 1, ..., to
    template <class Body> void loop_down(char var, const Index &from, const Index &to, Body body)
    {
        if (!loops_) {
            for (int v = from.value; v >= to.value; --v) body(constant(v));
            return;
        }
        const std::string v(1, var);
        loop("for (" + v + " = " + from.text + "; " + v + " >= " + to.text + "; --" + v + ")", var, body);
    }

    // target = init - term(from) - term(from + 1) - ... - term(to - 1), subtracted in that order
    template <class Term>
    void reduce(const std::string &target, const std::string &init, char var, const Index &from, const Index &to, Term term)
    {
        if (!loops_) {
            std::string s = target + " = " + init;
            for (int v = from.value; v < to.value; ++v) s += " - " + term(constant(v));
            if (s != target + " = " + target) line(s + ";");
            return;
        }
        if (target != init) line(target + " = " + init + ";");
        const std::string v(1, var);
        loop_vars_.insert(var);
        line("for (" + v + " = " + from.text + "; " + v + " < " + to.text + "; ++" + v + ") " + target + " -= " +
             term(Index{0, v}) + ";");
    }

    std::string text() const
    {
        std::string s;
        if (!loop_vars_.empty()) {
            std::string vars;
            for (char c : loop_vars_) vars += std::string(vars.empty() ? "" : ", ") + c;
            s += "    int " + vars + ";\n";
        }
        if (!locals_.empty()) {
            std::string names;
            for (const auto &l : locals_) names += (names.empty() ? "" : ", ") + l;
            s += "    double " + names + ";\n";
        }
        for (const auto &l : lines_) s += l + "\n";
        if (!s.empty()) s.pop_back();
        return s;
    }

private:
    // a loop header and its body; braces only around more than one statement
    template <class Body> void loop(const std::string &header, char var, Body body)
    {
        loop_vars_.insert(var);
        const size_t at = lines_.size();
        line(header);
        ++depth_;
        body(Index{0, std::string(1, var)});
        --depth_;
        if (lines_.size() - at > 2) {
            lines_[at] += " {";
            line("}");
        }
    }

    int n_;
    bool loops_;
    std::string size_;
    int depth_ = 0;
    std::set<char> loop_vars_;
    std::vector<std::string> locals_;
    std::vector<std::string> lines_;
};

}  // namespace

// Straight-line up to 10 speeds, where the loops were slower in every measured model and function,
// by 20-50 % in jac_x (n + 1 solves); at 12 and 15 speeds the two forms run alike, within the
// machine's noise, while the straight-line factorization's compile time grows faster than n^3
// (bench/ldlt.md).
LdltForm ldlt_form(int n) { return n <= 10 ? LdltForm::StraightLine : LdltForm::Loops; }

// Column j: d_j = M_jj - sum_k L_jk e_jk, then for i > j e_ij = M_ij - sum_k L_ik e_jk (e_jk is
// stored above the diagonal at (k, j)) and L_ij = e_ij / d_j.
std::string ldlt_factor_body(int n, LdltForm form, const std::string &size)
{
    Writer w(n, form, size);
    w.loop_up('j', w.constant(0), w.size(), [&](const Index &j) {
        const std::string d = w.local("d");
        w.reduce(d, w.at("M", j, j), 'k', w.constant(0), j,
                 [&](const Index &k) { return w.at("M", j, k) + "*" + w.at("M", k, j); });
        w.line("if (!(" + d + " > 1e-13 * " + w.at("M", j, j) + ")) return EOM_ERR_SINGULAR_MASS;");
        w.line(w.at("M", j, j) + " = 1.0 / " + d + ";");
        w.loop_up('i', w.plus(j, 1), w.size(), [&](const Index &i) {
            const std::string e = w.local("e");
            w.reduce(e, w.at("M", i, j), 'k', w.constant(0), j,
                     [&](const Index &k) { return w.at("M", i, k) + "*" + w.at("M", k, j); });
            w.line(w.at("M", j, i) + " = " + e + ";");
            w.line(w.at("M", i, j) + " = " + e + " * " + w.at("M", j, j) + ";");
        });
    });
    w.line("return EOM_OK;");
    return w.text();
}

// Column j: a reduction of j products for d_j, one division, then per row below it a reduction of
// j products and one product.
long ldlt_factor_operations(int n)
{
    long ops = 0;
    for (long j = 0; j < n; ++j) ops += 2 * j + 1 + (n - 1 - j) * (2 * j + 1);
    return ops;
}

// Forward and backward: a product and a subtraction per entry below the diagonal each; one
// product per diagonal entry.
long ldlt_solve_operations(int n) { return 2L * n * (n - 1) + n; }

// L y = b (forward), z = D^-1 y (the diagonal holds 1 / d_i), L^T x = z (backward), all in b.
std::string ldlt_solve_body(int n, LdltForm form, const std::string &size)
{
    Writer w(n, form, size);
    w.loop_up('i', w.constant(1), w.size(), [&](const Index &i) {
        w.reduce(w.at("b", i), w.at("b", i), 'k', w.constant(0), i,
                 [&](const Index &k) { return w.at("L", i, k) + "*" + w.at("b", k); });
    });
    w.loop_up('i', w.constant(0), w.size(), [&](const Index &i) { w.line(w.at("b", i) + " *= " + w.at("L", i, i) + ";"); });
    w.loop_down('i', w.plus(w.size(), -2), w.constant(0), [&](const Index &i) {
        w.reduce(w.at("b", i), w.at("b", i), 'k', w.plus(i, 1), w.size(),
                 [&](const Index &k) { return w.at("L", k, i) + "*" + w.at("b", k); });
    });
    return w.text();
}

}  // namespace eomgen
