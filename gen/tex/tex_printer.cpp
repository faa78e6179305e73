#include "tex/tex_printer.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <unordered_set>

#include "lang/tex_names.h"

namespace eomgen {

using namespace GiNaC;

Scaled TexExpressions::add(const ex &e)
{
    // every distinct subexpression once: GiNaC's trees share their operands. op() may build a new
    // object (a product's power), so each one visited is kept: its address is not reused.
    std::unordered_set<const basic *> seen;
    std::vector<ex> visited, stack{e};
    while (!stack.empty()) {
        const ex x = stack.back();
        stack.pop_back();
        if (!seen.insert(&ex_to<basic>(x)).second) continue;
        visited.push_back(x);
        if (is_a<symbol>(x)) {
            const std::string name = ex_to<symbol>(x).get_name();
            dag_.bind(ex_to<symbol>(x), latex_name(name));
            names_.insert(latex_name(name));
            continue;
        }
        for (size_t i = 0; i < x.nops(); ++i) stack.push_back(x.op(i));
    }
    return dag_.from_ginac(e);
}

bool TexExpressions::uses_head(const std::string &head) const
{
    for (const auto &n : names_)
        if (n == head || n.compare(0, head.size() + 1, head + "_") == 0) return true;
    return false;
}

std::string tex_number(double v)
{
    if (!std::isfinite(v)) throw std::runtime_error("non-finite constant in an expression");
    char buf[64];
    if (v == std::floor(v) && v < 1e15) {
        std::snprintf(buf, sizeof buf, "%.0f", v);
        return buf;
    }
    // p/q exactly (as doubles) with a small denominator other than 10, which reads better as a decimal
    for (int q = 2; q <= 16; ++q) {
        const double p = std::round(v * q);
        if (q != 10 && p / q == v && p < 1e6) {
            std::snprintf(buf, sizeof buf, "\\tfrac{%.0f}{%d}", p, q);
            return buf;
        }
    }
    for (int prec = 1; prec <= 17; ++prec) {
        std::snprintf(buf, sizeof buf, "%.*g", prec, v);
        if (std::strtod(buf, nullptr) == v) break;
    }
    std::string s = buf;
    const size_t e = s.find('e');
    if (e == std::string::npos) return s;
    const int exponent = std::atoi(s.c_str() + e + 1);
    return s.substr(0, e) + "\\cdot 10^{" + std::to_string(exponent) + "}";
}

namespace {

// Widths in glyphs (about half an em): a binary operator with its spaces, a leading sign, \,
constexpr double kOperator = 2.2, kSign = 1.6, kThin = 0.35;
// The widest fraction or root written as one (its parts are never cut)
constexpr double kFractionWidth = 28;

// One piece of a line: text that is never cut, its estimated width, and whether a line may begin
// with it (the operator of a sum), inside how many parentheses.
struct Tok {
    std::string text;
    double width;
    bool brk;
    int depth = 0;
};

struct Piece {
    std::vector<Tok> toks;
    bool tall = false;  // holds a fraction
    int nest = 0;       // how deep parentheses nest in it
    double width() const
    {
        double w = 0;
        for (const auto &t : toks) w += t.width;
        return w;
    }
    std::string text() const
    {
        std::string s;
        for (const auto &t : toks) s += t.text;
        return s;
    }
    void append(const std::string &text, double width) { toks.push_back({text, width, false}); }
    void append(const Piece &p)
    {
        toks.insert(toks.end(), p.toks.begin(), p.toks.end());
        tall = tall || p.tall;
        nest = std::max(nest, p.nest);
    }
};

Piece atom(const std::string &text, double width, bool tall = false)
{
    Piece p;
    p.append(text, width);
    p.tall = tall;
    return p;
}

// The estimated width of TeX text: letters and digits 1, a command 1 (a Greek letter) or its
// letters (\sin), markup (\mathrm, \dot, braces) nothing, scripts 0.7.
double text_width(const std::string &tex)
{
    static const std::unordered_set<std::string> kMarkup = {"mathrm", "dot", "ddot", "tfrac", "frac", "bigl", "bigr",
                                                            "operatorname", "sqrt", "lvert", "rvert", "left", "right"};
    static const std::unordered_set<std::string> kWords = {"sin", "cos", "tan", "arcsin", "arccos", "arctan", "sinh",
                                                           "cosh", "tanh", "exp", "ln", "min", "max"};
    double w = 0;
    int script = 0;  // brace depth inside a sub- or superscript
    std::vector<bool> script_braces;
    bool pending_script = false;
    for (size_t i = 0; i < tex.size(); ++i) {
        const char c = tex[i];
        const double scale = script > 0 || pending_script ? 0.7 : 1.0;
        if (c == '\\') {
            size_t j = i + 1;
            while (j < tex.size() && std::isalpha(static_cast<unsigned char>(tex[j]))) ++j;
            const std::string cmd = tex.substr(i + 1, j - i - 1);
            if (cmd.empty()) {  // \, \; and the like
                w += kThin;
                i = j;
                continue;
            }
            if (kWords.count(cmd))
                w += scale * static_cast<double>(cmd.size());
            else if (!kMarkup.count(cmd))
                w += scale;
            i = j - 1;
            pending_script = false;
        } else if (c == '_' || c == '^') {
            pending_script = true;
        } else if (c == '{') {
            script_braces.push_back(pending_script);
            if (pending_script) ++script;
            pending_script = false;
        } else if (c == '}') {
            if (!script_braces.empty()) {
                if (script_braces.back()) --script;
                script_braces.pop_back();
            }
        } else if (c != ' ') {
            w += scale * (c == '+' || c == '-' || c == '=' ? kOperator : 1.0);
            pending_script = false;
        }
    }
    return w;
}

const char *function_tex(Builtin f)
{
    switch (f) {
    case Builtin::sin: return "\\sin";
    case Builtin::cos: return "\\cos";
    case Builtin::tan: return "\\tan";
    case Builtin::asin: return "\\arcsin";
    case Builtin::acos: return "\\arccos";
    case Builtin::atan: return "\\arctan";
    case Builtin::sinh: return "\\sinh";
    case Builtin::cosh: return "\\cosh";
    case Builtin::tanh: return "\\tanh";
    case Builtin::exp: return "\\exp";
    case Builtin::log: return "\\ln";
    case Builtin::sign: return "\\operatorname{sign}";
    case Builtin::step: return "\\operatorname{step}";
    case Builtin::atan2: return "\\operatorname{atan2}";
    case Builtin::min: return "\\min";
    case Builtin::max: return "\\max";
    case Builtin::sqrt: case Builtin::abs: case Builtin::pow: case Builtin::group: return "";
    }
    return "";
}

// a TeX name as it reads, for ordering names: its letters in lower case, markup dropped
// (\mathrm{La} -> la, m_{f} -> mf, \dot{q} -> q), then the TeX itself (q before \dot{q})
std::string sort_key(const std::string &tex)
{
    std::string key;
    for (size_t i = 0; i < tex.size(); ++i) {
        if (tex[i] == '\\') {
            size_t j = i + 1;
            while (j < tex.size() && std::isalpha(static_cast<unsigned char>(tex[j]))) ++j;
            const std::string cmd = tex.substr(i + 1, j - i - 1);
            if (cmd != "mathrm" && cmd != "dot" && cmd != "ddot") key += cmd;
            i = j - 1;
        } else if (std::isalnum(static_cast<unsigned char>(tex[i]))) {
            key += static_cast<char>(std::tolower(static_cast<unsigned char>(tex[i])));
        }
    }
    return key + '\0' + tex;
}

// 0 for a name, 1 for a rate (\dot), 2 for an acceleration (\ddot)
int rate_order(const std::string &tex)
{
    if (tex.compare(0, 6, "\\ddot{") == 0) return 2;
    return tex.compare(0, 5, "\\dot{") == 0 ? 1 : 0;
}

// a function whose power is written on its name: \sin^{2} q
bool power_on_name(Builtin f)
{
    return f == Builtin::sin || f == Builtin::cos || f == Builtin::tan || f == Builtin::sinh || f == Builtin::cosh ||
           f == Builtin::tanh;
}

class Builder {
public:
    Builder(const Dag &dag, const TexNames *names, int root) : dag_(dag), names_(names), root_(root) {}

    // c * node, with its sign in front
    Piece signed_value(double c, int node)
    {
        bool negative = false;
        Piece p = magnitude(c, node, &negative);
        if (negative) p.toks.insert(p.toks.begin(), Tok{"-", kSign, false});
        return p;
    }

private:
    const Dag &dag_;
    const TexNames *names_;
    int root_;  // printed as itself though it has a name

    const std::string *name_of(int node) const
    {
        if (!names_ || node == root_) return nullptr;
        auto it = names_->find(node);
        return it == names_->end() ? nullptr : &it->second;
    }

    // |c * node| as text when node is no sum; a sum (the sign distributed over its terms) otherwise.
    Piece magnitude(double c, int node, bool *negative)
    {
        const Node &n = dag_.at(node);
        *negative = false;
        if (const std::string *name = name_of(node)) {
            *negative = c < 0;
            Piece p;
            if (std::fabs(c) != 1) p.append(tex_number(std::fabs(c)) + "\\,", text_width(tex_number(std::fabs(c))) + kThin);
            p.append(*name, text_width(*name));
            return p;
        }
        if (node == Dag::kOne || n.op == NodeOp::Num) {
            const double v = node == Dag::kOne ? c : c * n.num;
            *negative = v < 0;
            return atom(tex_number(std::fabs(v)), text_width(tex_number(std::fabs(v))));
        }
        if (n.op == NodeOp::Add && !n.group) return sum(c, n);
        if (n.op == NodeOp::Mul && n.kids.size() == 1 && n.exps[0] == 1) return magnitude(c * n.num, n.kids[0], negative);
        if (n.op == NodeOp::Mul) return product(c * n.num, n, negative);
        *negative = c < 0;
        Piece p;
        if (std::fabs(c) != 1) p.append(tex_number(std::fabs(c)) + "\\,", text_width(tex_number(std::fabs(c))) + kThin);
        p.append(factor(node, 1));
        return p;
    }

    // scale * (the sum n), each term with its own sign, the terms in the order of their text (by
    // sort_key: terms in the same names stand together), the constant last
    Piece sum(double scale, const Node &n)
    {
        struct Term {
            std::string key;
            bool negative;
            Piece text;
        };
        std::vector<Term> terms;
        auto add = [&](double c, int node) {
            bool negative = false;
            Piece t = magnitude(c, node, &negative);
            // t may be a sum itself (magnitude distributes): its first sign is the term's
            if (!t.toks.empty() && t.toks[0].text == "-") {
                t.toks.erase(t.toks.begin());
                negative = !negative;
            }
            terms.push_back({sort_key(t.text()), negative, std::move(t)});
        };
        for (size_t i = 0; i < n.kids.size(); ++i) add(scale * n.coefs[i], n.kids[i]);
        std::stable_sort(terms.begin(), terms.end(), [](const Term &a, const Term &b) { return a.key < b.key; });
        if (n.num != 0) add(scale * n.num, Dag::kOne);
        Piece p;
        for (const auto &t : terms) {
            if (p.toks.empty()) {
                if (t.negative) p.append("-", kSign);
            } else {
                p.toks.push_back({t.negative ? " - " : " + ", kOperator, true});
            }
            p.append(t.text);
        }
        return p;
    }

    // the larger the deeper they nest, at least \bigl around a fraction: a reader matches them
    // across the lines
    static constexpr const char *kOpen[] = {"(", "\\bigl(", "\\Bigl("}, *kClose[] = {")", "\\bigr)", "\\Bigr)"};

    // Whether p is one pair of parentheses and what they hold, with nothing after the closing one
    // (a power): then a power of p needs no other pair.
    static bool enclosed(const Piece &p)
    {
        if (p.toks.size() < 2) return false;
        const Tok &open = p.toks.front(), &close = p.toks.back();
        auto is = [](const std::string &text, const char *const *marks) {
            return std::find(marks, marks + 3, text) != marks + 3;
        };
        if (!is(open.text, kOpen) || !is(close.text, kClose)) return false;
        // the pair of parenthesized() is shallower than all it holds; an open mark inside is deeper
        for (size_t i = 1; i + 1 < p.toks.size(); ++i)
            if (p.toks[i].depth <= open.depth) return false;
        return true;
    }

    Piece parenthesized(Piece inner)
    {
        for (auto &t : inner.toks) t.depth++;
        const int size = std::min(2, std::max(inner.nest, inner.tall ? 1 : 0));
        Piece p;
        p.append(kOpen[size], 0.6);
        p.append(inner);
        p.append(kClose[size], 0.6);
        p.nest = inner.nest + 1;
        return p;
    }

    // node^exponent as a factor of a product (exponent > 0)
    Piece factor(int node, int exponent)
    {
        const Node &n = dag_.at(node);
        const std::string power = exponent == 1 ? "" : "^{" + std::to_string(exponent) + "}";
        const double power_width = exponent == 1 ? 0 : 0.7 * static_cast<double>(std::to_string(exponent).size());
        Piece p;
        if (const std::string *name = name_of(node)) return atom(*name + power, text_width(*name) + power_width);
        switch (n.op) {
        case NodeOp::Var: {
            // a name with a subscript or accent takes its power in braces: {m_{f}}^{2}
            const bool plain = n.name.find_first_of("_{") == std::string::npos;
            return atom(plain || exponent == 1 ? n.name + power : "{" + n.name + "}" + power, text_width(n.name) + power_width);
        }
        case NodeOp::Num: {
            bool negative = false;
            Piece v = magnitude(1, node, &negative);
            if (negative) v.toks.insert(v.toks.begin(), Tok{"-", kSign, false});
            p = negative ? parenthesized(v) : v;
            break;
        }
        case NodeOp::Add: {
            p = parenthesized(sum(1, n));
            break;
        }
        case NodeOp::Mul: {
            Piece inner = signed_value(1, node);
            p = parenthesized(inner);
            break;
        }
        case NodeOp::Call: return call(n, power, power_width);
        }
        if (!power.empty()) {
            p.toks.back().text += power;
            p.toks.back().width += power_width;
        }
        return p;
    }

    Piece call(const Node &n, const std::string &power, double power_width)
    {
        std::vector<Piece> args;
        for (int k : n.kids) args.push_back(signed_value(1, k));
        Piece p;
        bool long_root = false;
        if (n.fn == Builtin::sqrt || n.fn == Builtin::pow) {
            // a root or a power holds its argument in braces: never cut
            const Piece &a = args[0];
            long_root = n.fn == Builtin::sqrt && a.width() > kFractionWidth;
            if (long_root) {
                p = parenthesized(a);  // a long root as a power, which may be cut
                p.toks.back().text += "^{1/2}";
                p.toks.back().width += 2;
                p.tall = true;
            } else if (n.fn == Builtin::sqrt) {
                p = atom("\\sqrt{" + a.text() + "}", a.width() + 1, a.tall);
            } else {
                const Node &base = dag_.at(n.kids[0]);
                Piece b = base.op == NodeOp::Var || enclosed(args[0]) ? args[0] : parenthesized(args[0]);
                p = atom("{" + b.text() + "}^{" + args[1].text() + "}", b.width() + 0.7 * args[1].width(), b.tall);
            }
        } else if (n.fn == Builtin::abs) {
            p.append("\\lvert ", 0.3);
            p.append(args[0]);
            p.append("\\rvert", 0.3);
        } else if (n.fn == Builtin::group) {
            p = parenthesized(args[0]);
        } else {
            const std::string name = function_tex(n.fn);
            const bool on_name = power_on_name(n.fn) && !power.empty();
            p.append(name + (on_name ? power : ""), text_width(name) + (on_name ? power_width : 0));
            const Node &a = dag_.at(n.kids[0]);
            if (args.size() == 1 && (a.op == NodeOp::Var || (a.op == NodeOp::Num && a.num >= 0))) {
                p.toks.back().text += " ";
                p.append(args[0]);
            } else {
                Piece inner;
                for (size_t i = 0; i < args.size(); ++i) {
                    if (i) inner.append(",\\ ", 0.5);
                    inner.append(args[i]);
                }
                p.append(parenthesized(inner));
            }
            if (on_name) return p;
        }
        if (power.empty()) return p;
        // a power of a root, an absolute value or a group sits on its closing mark; any other
        // function (and a root written as a power) is parenthesized first: (\exp x)^{2}, ({a}^{b})^{2}
        if ((n.fn != Builtin::sqrt && n.fn != Builtin::abs && n.fn != Builtin::group) || long_root) p = parenthesized(p);
        p.toks.back().text += power;
        p.toks.back().width += power_width;
        return p;
    }

    const std::string &text_of(int node) const
    {
        const std::string *name = name_of(node);
        return name ? *name : dag_.at(node).name;
    }

    // reading order of the factors: numbers, names (alphabetically), functions, products, sums
    int rank(int node) const
    {
        if (name_of(node)) return 1;  // as a name
        switch (dag_.at(node).op) {
        case NodeOp::Num: return 0;
        case NodeOp::Var: return 1;
        case NodeOp::Call: return 2;
        case NodeOp::Mul: return 3;
        case NodeOp::Add: return 4;
        }
        return 5;
    }

    // the factors (positive or negative powers) in reading order, as one product
    Piece factors(std::vector<std::pair<int, int>> fs)
    {
        std::stable_sort(fs.begin(), fs.end(), [&](const std::pair<int, int> &a, const std::pair<int, int> &b) {
            const int ra = rank(a.first), rb = rank(b.first);
            if (ra != rb) return ra < rb;
            if (ra != 1) return false;
            // names before their rates: m g l before \dot{q}
            const std::string &na = text_of(a.first), &nb = text_of(b.first);
            const int da = rate_order(na), db = rate_order(nb);
            return da != db ? da < db : sort_key(na) < sort_key(nb);
        });
        Piece p;
        for (const auto &f : fs) {
            if (!p.toks.empty()) {
                p.toks.back().text += "\\,";
                p.toks.back().width += kThin;
            }
            p.append(factor(f.first, f.second));
        }
        return p;
    }

    // |c| * the product n (without its own coefficient), *negative = c < 0
    Piece product(double c, const Node &n, bool *negative)
    {
        *negative = c < 0;
        const double mag = std::fabs(c);
        std::vector<std::pair<int, int>> up, down;
        for (size_t i = 0; i < n.kids.size(); ++i) (n.exps[i] > 0 ? up : down).push_back({n.kids[i], std::abs(n.exps[i])});
        Piece num = factors(up), den = factors(down);
        const std::string coef = mag == 1 ? "" : tex_number(mag);
        if (den.toks.empty()) {
            if (coef.empty()) return num;
            Piece p = atom(coef + "\\,", text_width(coef) + kThin);
            p.append(num);
            return p;
        }
        // a fraction while both parts are short; else 1/den (short) times the numerator, which may
        // be cut; else the numerator times den^-1
        // a numerator that is one sum needs no parentheses inside \frac{..}{..}; everywhere else
        // (the forms below, where the numerator is one factor of a product) it keeps them
        Piece top_piece = num;
        if (coef.empty() && up.size() == 1 && up[0].second == 1 && dag_.at(up[0].first).op == NodeOp::Add && !name_of(up[0].first))
            top_piece = sum(1, dag_.at(up[0].first));
        const std::string top = top_piece.toks.empty() ? (coef.empty() ? "1" : coef) : (coef.empty() ? "" : coef + "\\,") + top_piece.text();
        const double top_width = top_piece.width() + text_width(coef);
        if (top_width <= kFractionWidth && den.width() <= kFractionWidth)
            return atom("\\frac{" + top + "}{" + den.text() + "}", std::max(top_width, den.width()) + 0.4, true);
        Piece p;
        if (den.width() <= kFractionWidth) {
            p = atom("\\frac{" + (coef.empty() ? std::string("1") : coef) + "}{" + den.text() + "}", den.width() + 0.4, true);
        } else {
            if (!coef.empty()) p.append(coef + "\\,", text_width(coef) + kThin);
            Piece d = enclosed(den) ? den : parenthesized(den);  // a sum has its pair already
            d.toks.back().text += "^{-1}";
            d.toks.back().width += 1.4;
            d.tall = true;
            if (!num.toks.empty()) {
                p.append(num);
                p.toks.back().text += "\\,";
            }
            p.append(d);
            return p;
        }
        if (!num.toks.empty()) {
            p.toks.back().text += "\\,";
            p.append(num);
        }
        return p;
    }
};

}  // namespace

std::vector<std::string> tex_lines(const Dag &dag, const Scaled &value, const TexWidths &widths, const TexNames *names)
{
    const Piece p = Builder(dag, names, value.node).signed_value(value.c, value.node);
    const std::vector<Tok> &toks = p.toks;
    std::vector<std::string> lines;
    // Each line ends before the operator of the outermost sum among the places that fill at least
    // half of it (the last of them on a tie); a line that fits all the rest takes it.
    size_t start = 0;
    while (start < toks.size()) {
        const double limit = lines.empty() ? widths.first : widths.rest;
        double used = 0;
        size_t best = toks.size();
        int best_depth = 1 << 30;
        size_t end = start;
        for (; end < toks.size(); ++end) {
            if (end > start && toks[end].brk && used >= limit / 2 && toks[end].depth <= best_depth)
                best = end, best_depth = toks[end].depth;
            if (end > start && toks[end].brk && best == toks.size() && used > limit) best = end;  // nothing fits: the first place
            used += toks[end].width;
            if (used > limit && best != toks.size()) break;
        }
        if (end == toks.size()) best = toks.size();
        std::string line;
        for (size_t i = start; i < best; ++i) line += toks[i].text;
        lines.push_back(line);
        start = best;
    }
    if (lines.empty()) lines.emplace_back();
    return lines;
}

long inline_size(const Dag &dag, const Scaled &value, long cap, const TexNames *names)
{
    std::vector<long> size(dag.size(), -1);
    auto done = [&](int id) { return size[static_cast<size_t>(id)] >= 0; };
    auto all = [](int, size_t) { return true; };
    post_order(dag, value.node, done, all, [&](int id) {
        long s = 1;
        if (!names || id == value.node || !names->count(id))
            for (int k : dag.at(id).kids) s = std::min(cap, s + size[static_cast<size_t>(k)]);
        size[static_cast<size_t>(id)] = s;
    });
    return size[static_cast<size_t>(value.node)];
}

std::vector<int> shared_subexpressions(const Dag &dag, const Scaled &value, const TexNames &named, long min_nodes)
{
    // parents of each node within value's DAG, each counted once
    std::vector<int> parents(dag.size(), 0);
    std::vector<char> seen(dag.size(), 0);
    auto done = [&](int id) { return seen[static_cast<size_t>(id)] != 0; };
    auto all = [](int, size_t) { return true; };
    post_order(dag, value.node, done, all, [&](int id) {
        seen[static_cast<size_t>(id)] = 1;
        std::vector<int> kids = dag.at(id).kids;
        std::sort(kids.begin(), kids.end());
        kids.erase(std::unique(kids.begin(), kids.end()), kids.end());
        for (int k : kids) parents[static_cast<size_t>(k)]++;
    });
    std::vector<long> size(dag.size(), -1);  // of the text with the names
    std::vector<int> chosen;
    auto sized = [&](int id) { return size[static_cast<size_t>(id)] >= 0; };
    post_order(dag, value.node, sized, all, [&](int id) {
        const Node &n = dag.at(id);
        if (named.count(id)) {
            size[static_cast<size_t>(id)] = 1;
            return;
        }
        long s = 1;
        for (int k : n.kids) s = std::min(s + size[static_cast<size_t>(k)], 1L << 40);
        const bool leaf = n.op == NodeOp::Num || n.op == NodeOp::Var;
        if (!leaf && id != value.node && parents[static_cast<size_t>(id)] > 1 && s >= min_nodes) {
            chosen.push_back(id);
            s = 1;
        }
        size[static_cast<size_t>(id)] = s;
    });
    return chosen;
}

}  // namespace eomgen
