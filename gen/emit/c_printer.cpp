#include "emit/c_printer.h"

#include "emit/line_wrap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace eomgen {

namespace {

class Printer {
public:
    Printer(Dag &dag, const PrintContext &ctx, const std::string &prefix, const std::unordered_map<int, std::string> *known)
        : dag_(dag), ctx_(ctx), prefix_(prefix), known_(known)
    {
    }

    SectionedBody run(const std::vector<std::vector<Assignment>> &sections)
    {
        std::vector<std::vector<int>> roots(sections.size());
        for (size_t k = 0; k < sections.size(); ++k)
            for (const auto &o : sections[k]) roots[k].push_back(dag_.node_of(o.value));
        uses_.assign(dag_.size(), 0);  // sized after node_of, which may add nodes
        temp_.assign(dag_.size(), -1);
        wants_temp_.assign(dag_.size(), 0);
        std::vector<char> seen(dag_.size(), 0);
        for (const auto &rs : roots)
            for (int r : rs) count_uses(r, seen);
        choose_temporaries(roots);
        SectionedBody out;
        long output = 0;
        for (size_t k = 0; k < sections.size(); ++k) {
            section_ = k;
            temps_.clear();
            std::string assigns;
            for (size_t i = 0; i < sections[k].size(); ++i, ++output) {
                emit_temporaries(roots[k][i]);
                const long before = body_.operations;
                assigns += statement("    " + sections[k][i].lhs + " = ", ref(roots[k][i]));
                statements_.push_back({-1, output, body_.operations - before, k});
            }
            out.code.push_back(temps_ + assigns);
        }
        out.operations = body_.operations;
        out.temporaries = ntemps_;
        out.helpers = body_.helpers;
        out.statements = std::move(statements_);
        out.temporary = wants_temp_;
        return out;
    }

private:
    Dag &dag_;
    const PrintContext &ctx_;
    std::string prefix_;
    const std::unordered_map<int, std::string> *known_;
    std::vector<PrintedStatement> statements_;
    size_t section_ = 0;  // the section being printed
    std::vector<int> uses_;
    std::vector<int> temp_;  // temporary index of a node, or -1 while it is inline / not yet emitted
    std::vector<char> wants_temp_;
    std::string temps_;
    int ntemps_ = 0;
    FunctionBody body_;

    // `head value;` and a newline, wrapped before a " + " or " - " or after a ", " so
    // that lines stay within kEmittedLineWidth where they can, continuations aligned under the value.
    static std::string statement(const std::string &head, const std::string &value)
    {
        const std::string text = value + ";";
        if (head.size() + text.size() <= kEmittedLineWidth) return head + text + "\n";
        const std::string indent(head.size(), ' ');
        std::string out = head;
        size_t start = 0, column = head.size();
        while (column + (text.size() - start) > kEmittedLineWidth) {
            // the last break point that keeps this line within the width, else the first one
            size_t cut = std::string::npos;
            for (size_t i = start + 1; i + 2 < text.size(); ++i) {
                const bool before_op = text[i] == ' ' && (text[i + 1] == '+' || text[i + 1] == '-') && text[i + 2] == ' ';
                const bool after_comma = text[i - 1] == ',' && text[i] == ' ';
                if (!before_op && !after_comma) continue;
                if (column + (i - start) > kEmittedLineWidth && cut != std::string::npos) break;
                cut = i;
            }
            if (cut == std::string::npos) break;
            out += text.substr(start, cut - start) + "\n" + indent;
            start = cut + 1;  // the space at the cut is dropped
            column = indent.size();
        }
        return out + text.substr(start) + "\n";
    }

    static bool is_leaf(const Node &n) { return n.op == NodeOp::Num || n.op == NodeOp::Var; }
    bool is_known(int id) const { return known_ != nullptr && known_->count(id) != 0; }

    // References from distinct parents; each node's own operands are counted only on its first visit.
    void count_uses(int root, std::vector<char> &seen)
    {
        std::vector<int> stack{root};
        while (!stack.empty()) {
            const int id = stack.back();
            stack.pop_back();
            uses_[static_cast<size_t>(id)]++;
            if (seen[static_cast<size_t>(id)] || is_known(id)) continue;
            seen[static_cast<size_t>(id)] = 1;
            const Node &n = dag_.at(id);
            for (size_t i = 0; i < n.kids.size(); ++i) {
                stack.push_back(n.kids[i]);
                if (n.op == NodeOp::Mul && std::abs(n.exps[i]) > 1) uses_[static_cast<size_t>(n.kids[i])]++;
            }
        }
    }

    // A temporary for every node used more than once, and for a node whose inline text would nest
    // deeper than kMaxInlineDepth: compilers limit the nesting of parentheses (clang at 256), and
    // the printing recurses only as deep as the text nests.
    void choose_temporaries(const std::vector<std::vector<int>> &roots)
    {
        static const int kMaxInlineDepth = 64;
        std::vector<int> depth(dag_.size(), -1);  // of the inline text; 0 for a temporary or a leaf
        auto done = [&](int id) { return depth[static_cast<size_t>(id)] >= 0 || is_known(id); };
        auto all = [](int, size_t) { return true; };
        for (const auto &rs : roots)
            for (int r : rs)
                post_order(dag_, r, done, all, [&](int id) {
                    const Node &n = dag_.at(id);
                    int d = 0;
                    for (int k : n.kids) d = std::max(d, is_known(k) ? 1 : depth[static_cast<size_t>(k)] + 1);
                    const bool temp = !is_leaf(n) && (uses_[static_cast<size_t>(id)] > 1 || d > kMaxInlineDepth);
                    wants_temp_[static_cast<size_t>(id)] = temp;
                    depth[static_cast<size_t>(id)] = temp ? 0 : d;
                });
    }

    bool wants_temp(int id) const { return wants_temp_[static_cast<size_t>(id)] != 0; }

    // Emits, kids first, the temporaries id needs that are not emitted yet.
    void emit_temporaries(int root)
    {
        auto done = [&](int id) { return temp_[static_cast<size_t>(id)] >= 0 || is_known(id); };
        auto all = [](int, size_t) { return true; };
        post_order(dag_, root, done, all, [&](int id) {
            if (!wants_temp(id)) return;
            const long before = body_.operations;
            std::string text = expr(id);
            temp_[static_cast<size_t>(id)] = ntemps_;
            temps_ += statement("    const " + ctx_.type() + " " + prefix_ + std::to_string(ntemps_++) + " = ", text);
            statements_.push_back({id, -1, body_.operations - before, section_});
        });
    }

    // The text of a node as an operand: temporaries by name, everything else inline.
    std::string ref(int id)
    {
        if (is_known(id)) return known_->at(id);
        int t = temp_[static_cast<size_t>(id)];
        if (t >= 0) return prefix_ + std::to_string(t);
        return expr(id);
    }

    // Does the operand text need parentheses as a factor of a product?
    bool needs_parens_as_factor(int id) const
    {
        if (temp_[static_cast<size_t>(id)] >= 0 || is_known(id)) return false;
        const Node &n = dag_.at(id);
        if (n.op == NodeOp::Add) return true;
        if (n.op == NodeOp::Num) return n.num < 0;
        if (n.op == NodeOp::Mul) return true;  // a product with a coefficient or a division inside
        return false;
    }

    std::string factor(int id)
    {
        std::string s = ref(id);
        return needs_parens_as_factor(id) ? "(" + s + ")" : s;
    }

    std::string expr(int id)
    {
        const Node &n = dag_.at(id);
        switch (n.op) {
        case NodeOp::Num: return ctx_.literal(n.num);
        case NodeOp::Var: return n.name;
        case NodeOp::Call: {
            const BuiltinFunction &f = builtin(n.fn);
            if (f.c_helper != nullptr) body_.helpers.insert(std::string(f.c_name));
            std::string s = ctx_.math(f.c_name) + "(";
            for (size_t i = 0; i < n.kids.size(); ++i) s += (i ? ", " : "") + ref(n.kids[i]);
            body_.operations++;
            return s + ")";
        }
        case NodeOp::Add: {
            // A long sum is cut into statements of kMaxSumTerms terms, t = t + ... in the same
            // order: C adds left to right, so the value is the same, and compilers take time
            // superlinear in the length of one expression (gcc -O0: 20 s for 20,000 terms).
            static const size_t kMaxSumTerms = 64;
            std::string s;
            for (size_t i = 0; i < n.kids.size(); ++i) {
                double c = n.coefs[i];
                std::string term = term_text(std::fabs(c), n.kids[i]);
                if (i == 0)
                    s = (c < 0 ? "-" : "") + term;
                else {
                    if (i % kMaxSumTerms == 0) s = partial_sum(s);
                    s += (c < 0 ? " - " : " + ") + term;
                    body_.operations++;
                }
            }
            if (n.num != 0) {
                s += (n.num < 0 ? " - " : " + ") + ctx_.literal(std::fabs(n.num));
                body_.operations++;
            }
            return s;
        }
        case NodeOp::Mul: return product(n.num, n);
        }
        throw std::runtime_error("internal error: unknown node");
    }

    // The name of a new temporary holding text (the sum so far).
    std::string partial_sum(const std::string &text)
    {
        const std::string name = prefix_ + std::to_string(ntemps_++);
        temps_ += statement("    const " + ctx_.type() + " " + name + " = ", text);
        return name;
    }

    // |c| * node as a term of a sum
    std::string term_text(double c, int id)
    {
        if (c == 1) {
            const Node &k = dag_.at(id);
            // a sum inside a sum keeps its parentheses: "a - (b + c)"
            if (temp_[static_cast<size_t>(id)] < 0 && !is_known(id) && (k.op == NodeOp::Add || (k.op == NodeOp::Num && k.num < 0)))
                return "(" + expr(id) + ")";
            return ref(id);
        }
        body_.operations++;
        return ctx_.literal(c) + "*" + factor(id);
    }

    // x^k is written as k factors up to this k (exact and fast), as pow(x, k) beyond
    static constexpr long kMaxRepeatedFactor = 16;

    std::string product(double c, const Node &n)
    {
        std::vector<std::string> num, den;
        for (size_t i = 0; i < n.kids.size(); ++i) {
            const long e = n.exps[i], m = std::labs(e);
            std::string f = factor(n.kids[i]);
            auto &side = e > 0 ? num : den;
            if (m > kMaxRepeatedFactor) {
                body_.operations++;
                side.push_back(ctx_.math("pow") + "(" + ref(n.kids[i]) + ", " + ctx_.literal(static_cast<double>(m)) + ")");
            } else {
                for (long k = 0; k < m; ++k) side.push_back(f);
            }
        }
        std::string s;
        bool negative = c < 0;
        double mag = std::fabs(c);
        if (mag != 1 || num.empty()) s = ctx_.literal(mag);
        for (const auto &f : num) {
            if (!s.empty()) body_.operations++;
            s += (s.empty() ? "" : "*") + f;
        }
        if (!den.empty()) {
            body_.operations += static_cast<long>(den.size());  // one division plus den.size()-1 products
            std::string d;
            for (const auto &f : den) d += (d.empty() ? "" : "*") + f;
            s += den.size() > 1 ? "/(" + d + ")" : "/" + d;
        }
        if (negative) {
            body_.operations++;
            s = "-" + s;
        }
        return s;
    }
};

}  // namespace

SectionedBody print_function_sections(Dag &dag, const std::vector<std::vector<Assignment>> &sections,
                                      const PrintContext &ctx, const std::string &temp_prefix,
                                      const std::unordered_map<int, std::string> *known)
{
    Printer p(dag, ctx, temp_prefix, known);
    return p.run(sections);
}

FunctionBody print_function_body(Dag &dag, const std::vector<Assignment> &outputs, const PrintContext &ctx,
                                 const std::string &temp_prefix)
{
    SectionedBody s = print_function_sections(dag, {outputs}, ctx, temp_prefix);
    FunctionBody b;
    b.code = s.code[0];
    b.operations = s.operations;
    b.temporaries = s.temporaries;
    b.helpers = s.helpers;
    return b;
}

}  // namespace eomgen
