// check_equations TEXT MODEL - the equations of `eomgen latex`, as pdftotext reads them back from
// the rendered PDF, against transcriptions by hand (the models of cases.def and the helicopter of
// models.def as docs/helicopter.md derives it).
//
// pdftotext writes a superscript right after its base (l^2 -> "l2", \sin^2 p -> "sin2 p"), a
// subscript likewise (m_f -> "mf"), a dot accent as U+0307 after its letter, the minus sign as
// U+2212, and each continuation line of an entry on its own line starting with "+" or "-". The
// text of each entry is parsed (juxtaposition is a product, digits attached to a name or a ")" an
// exponent; the models checked have no digits in their names and no fractions in these entries)
// and evaluated at random points against the transcription. The two are different spellings of
// one expression (expanded or not, sin^2 + cos^2 unsimplified), so they agree to rounding: 1e-9
// relative, with every value in [0.3, 1.7], is far above rounding (1e-15) and far below any lost
// sign, factor or term. An entry missing from the text, a name the transcription does not know
// (a name left unmapped, as "m_f") or text that does not parse fails. A named subexpression
// ("χ3", \chi_{3}) has the value of its definition ("χ3 = ..."), each defined in the ones before it.
//
// check_equations --doubled-parentheses TEX... - the TeX itself: no pair of parentheses, of any
// size ((, \bigl(, \Bigl(, \left(), holds nothing but another pair (\bigl((a + b)\bigr)^{-1}).
// pdftotext drops the large delimiters, so this reads the source.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using Values = std::map<std::string, double>;
using Reference = std::function<double(const Values &)>;

const std::string kDot = "\xcc\x87";      // U+0307 combining dot above
const std::string kMinus = "\xe2\x88\x92";  // U+2212
const std::string kChi = "\xcf\x87";        // the named subexpressions of eomgen latex: chi_k

class Parser {
public:
    Parser(const std::string &s, const Values &v) : s_(s), v_(v) {}
    double parse()
    {
        const double x = expr();
        skip();
        if (i_ != s_.size()) fail("unexpected text");
        return x;
    }

private:
    const std::string &s_;
    const Values &v_;
    size_t i_ = 0;

    [[noreturn]] void fail(const std::string &what) const
    {
        throw std::runtime_error(what + " at '" + s_.substr(i_, 30) + "' in '" + s_ + "'");
    }
    void skip()
    {
        while (i_ < s_.size() && s_[i_] == ' ') ++i_;
    }
    bool at(const std::string &t) const { return s_.compare(i_, t.size(), t) == 0; }
    // a sign at i_: +1, -1, or 0 for none
    int sign()
    {
        skip();
        if (at("+")) return ++i_, 1;
        if (at("-")) return ++i_, -1;
        if (at(kMinus)) return i_ += kMinus.size(), -1;
        return 0;
    }
    double expr()
    {
        int s = sign();
        double x = (s < 0 ? -1 : 1) * term();
        while ((s = sign()) != 0) x += s * term();
        return x;
    }
    bool factor_follows()
    {
        skip();
        return i_ < s_.size() && !at("+") && !at("-") && !at(kMinus) && !at(")");
    }
    double term()
    {
        double x = factor();
        while (factor_follows()) x *= factor();
        return x;
    }
    int exponent()  // digits attached to what precedes them
    {
        int e = 0, digits = 0;
        while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) e = 10 * e + (s_[i_++] - '0'), ++digits;
        return digits ? e : 1;
    }
    static bool letter_at(const std::string &s, size_t i)
    {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        return std::isalpha(c) || (c >= 0x80 && s.compare(i, kMinus.size(), kMinus) != 0);
    }
    std::string name()
    {
        const size_t start = i_;
        while (i_ < s_.size() && letter_at(s_, i_)) ++i_;
        return s_.substr(start, i_ - start);
    }
    double factor()
    {
        skip();
        if (i_ >= s_.size()) fail("a factor expected");
        if (at("(")) {
            ++i_;
            const double x = expr();
            skip();
            if (!at(")")) fail("')' expected");
            ++i_;
            return std::pow(x, exponent());
        }
        if (std::isdigit(static_cast<unsigned char>(s_[i_]))) {
            size_t used = 0;
            const double x = std::stod(s_.substr(i_), &used);
            i_ += used;
            return x;
        }
        if (!letter_at(s_, i_)) fail("a name expected");
        std::string n = name();
        if (n == kChi) {  // a named subexpression: its digits are its index
            const size_t start = i_;
            while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
            n += s_.substr(start, i_ - start);
        }
        const int e = exponent();
        if (n == "sin" || n == "cos") {
            skip();
            const size_t arg = i_;
            double a;
            if (at("(")) {
                a = factor();
            } else {
                const std::string v = name();
                if (v.empty()) i_ = arg, fail("an argument expected");
                a = value(v);
            }
            return std::pow(n == "sin" ? std::sin(a) : std::cos(a), e);
        }
        return std::pow(value(n), e);
    }
    double value(const std::string &n) const
    {
        auto it = v_.find(n);
        if (it == v_.end()) throw std::runtime_error("unknown name '" + n + "' in '" + s_ + "'");
        return it->second;
    }
};

// label -> right-hand side, the continuation lines joined; lines of digits only (page and section
// numbers) are skipped.
std::map<std::string, std::string> equations(const std::string &path)
{
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::map<std::string, std::string> eqs;
    std::string line, *open = nullptr;
    while (std::getline(in, line)) {
        if (line.find_first_not_of("0123456789 ") == std::string::npos) continue;
        const bool continuation = line.compare(0, 2, "+ ") == 0 || line.compare(0, kMinus.size() + 1, kMinus + " ") == 0;
        if (continuation && open) {
            *open += " " + line;
            continue;
        }
        open = nullptr;
        const size_t eq = line.find(" = ");
        if (eq == std::string::npos || eq == 0 || line.substr(0, eq).find(' ') != std::string::npos) continue;
        open = &(eqs[line.substr(0, eq)] = line.substr(eq + 3));
    }
    return eqs;
}

struct Case {
    std::vector<std::string> names;  // every name the entries may use
    std::map<std::string, Reference> entries;
};

Case pendulum(bool kane)
{
    Case c;
    c.names = {"q", "q" + kDot, "m", "l", "g", "w", "\xcf\x84"};
    auto V = [](const Values &v, const std::string &n) { return v.at(n); };
    c.entries["M11"] = [=](const Values &v) { return V(v, "m") * V(v, "l") * V(v, "l"); };
    c.entries["U"] = [=](const Values &v) { return -V(v, "m") * V(v, "g") * V(v, "l") * std::cos(V(v, "q")); };
    if (!kane) {
        c.entries["f1"] = [=](const Values &v) { return -V(v, "m") * V(v, "g") * V(v, "l") * std::sin(V(v, "q")); };
        c.entries["Qq" + kDot] = [](const Values &) { return 0.0; };
    } else {
        c.entries["f1"] = [=](const Values &v) { return V(v, "\xcf\x84") - V(v, "m") * V(v, "g") * V(v, "l") * std::sin(V(v, "q")); };
        c.entries["q" + kDot] = [=](const Values &v) { return V(v, "w"); };
        c.entries["Qw"] = [=](const Values &v) { return V(v, "\xcf\x84"); };
    }
    return c;
}

Case prey()
{
    Case c;
    c.names = {"x", "y", "a", "b", "c", "d", "h"};
    auto V = [](const Values &v, const std::string &n) { return v.at(n); };
    c.entries["x" + kDot] = [=](const Values &v) { return V(v, "a") * V(v, "x") - V(v, "b") * V(v, "x") * V(v, "y") - V(v, "h") * V(v, "x"); };
    c.entries["y" + kDot] = [=](const Values &v) { return V(v, "d") * V(v, "x") * V(v, "y") - V(v, "c") * V(v, "y"); };
    c.entries["total"] = [=](const Values &v) { return V(v, "x") + V(v, "y"); };
    return c;
}

// docs/helicopter.md: ms = m_f + m_b, md = m_b - m_f, cl = cos(lambda), se = sin(epsilon), ...
Case helicopter()
{
    const std::string lam = "\xce\xbb", eps = "\xcf\xb5";
    Case c;
    c.names = {lam, eps, "p", lam + kDot, eps + kDot, "p" + kDot, "La", "Lh", "Lw", "mf", "mb", "mc", "g", "Ff", "Fb"};
    struct H {
        double La, Lh, Lw, mf, mb, mc, g, Ff, Fb, ce, se, cp, sp, ms, md;
    };
    auto h = [=](const Values &v) {
        H x{v.at("La"), v.at("Lh"), v.at("Lw"), v.at("mf"), v.at("mb"), v.at("mc"), v.at("g"), v.at("Ff"), v.at("Fb"),
            std::cos(v.at(eps)), std::sin(v.at(eps)), std::cos(v.at("p")), std::sin(v.at("p")), 0, 0};
        x.ms = x.mf + x.mb;
        x.md = x.mb - x.mf;
        return x;
    };
    c.entries["M11"] = [=](const Values &v) {
        const H x = h(v);
        return x.ms * (x.Lh * x.Lh * x.cp * x.cp + x.La * x.La * x.ce * x.ce + x.Lh * x.Lh * x.se * x.se * x.sp * x.sp) -
               2 * x.md * x.La * x.Lh * x.ce * x.se * x.sp + x.mc * x.Lw * x.Lw * x.ce * x.ce;
    };
    c.entries["M21"] = [=](const Values &v) {
        const H x = h(v);
        return x.Lh * x.cp * (x.md * x.La * x.se + x.ms * x.Lh * x.ce * x.sp);
    };
    c.entries["M31"] = [=](const Values &v) {
        const H x = h(v);
        return x.Lh * (x.ms * x.Lh * x.se - x.md * x.La * x.ce * x.sp);
    };
    c.entries["M22"] = [=](const Values &v) {
        const H x = h(v);
        return x.ms * (x.La * x.La + x.Lh * x.Lh * x.sp * x.sp) + x.mc * x.Lw * x.Lw;
    };
    c.entries["M32"] = [=](const Values &v) {
        const H x = h(v);
        return x.md * x.La * x.Lh * x.cp;
    };
    c.entries["M33"] = [=](const Values &v) {
        const H x = h(v);
        return x.ms * x.Lh * x.Lh;
    };
    c.entries["U"] = [=](const Values &v) {
        const H x = h(v);
        return -x.mf * x.g * (x.Lh * x.ce * x.sp - x.La * x.se) + x.mb * x.g * (x.Lh * x.ce * x.sp + x.La * x.se) -
               x.mc * x.g * x.Lw * x.se;
    };
    c.entries["Q" + lam + kDot] = [=](const Values &v) {
        const H x = h(v);
        return (x.Fb - x.Ff) * x.Lh * x.se - (x.Ff + x.Fb) * x.La * x.ce * x.sp;
    };
    c.entries["Q" + eps + kDot] = [=](const Values &v) {
        const H x = h(v);
        return (x.Ff + x.Fb) * x.La * x.cp;
    };
    c.entries["Qp" + kDot] = [=](const Values &v) {
        const H x = h(v);
        return (x.Fb - x.Ff) * x.Lh;
    };
    return c;
}

// The pairs of parentheses in the TeX at path whose content is one other pair, as "line: text".
std::vector<std::string> doubled_parentheses(const std::string &path)
{
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path);
    const std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    static const char *const kOpen[] = {"\\left(", "\\biggl(", "\\Bigl(", "\\bigl(", "("};
    static const char *const kClose[] = {"\\right)", "\\biggr)", "\\Bigr)", "\\bigr)", ")"};
    auto match = [&](size_t i, const char *const *marks, size_t *len) {
        for (size_t k = 0; k < 5; ++k)
            if (s.compare(i, std::strlen(marks[k]), marks[k]) == 0) return *len = std::strlen(marks[k]), true;
        return false;
    };
    auto blank_between = [&](size_t a, size_t b) {
        return a <= b && s.find_first_not_of(" \t\n", a) >= b;
    };
    struct Pair {
        size_t open, inner_start, close = 0, close_end = 0;
    };
    std::vector<Pair> open, closed;
    std::vector<std::string> found;
    for (size_t i = 0, len = 0; i < s.size();) {
        if (match(i, kOpen, &len)) {
            open.push_back({i, i + len});
            i += len;
        } else if (match(i, kClose, &len)) {
            if (!open.empty()) {
                Pair p = open.back();
                open.pop_back();
                p.close = i, p.close_end = i + len;
                // the pair closed last, if it lies inside this one, is its outermost inner pair
                if (!closed.empty() && closed.back().open >= p.inner_start && blank_between(p.inner_start, closed.back().open) &&
                    blank_between(closed.back().close_end, p.close)) {
                    const size_t line = 1 + static_cast<size_t>(std::count(s.begin(), s.begin() + static_cast<long>(p.open), '\n'));
                    found.push_back(std::to_string(line) + ": " + s.substr(p.open, 40) + " ... " +
                                    s.substr(closed.back().close, p.close_end - closed.back().close));
                }
                closed.push_back(p);
            }
            i += len;
        } else {
            ++i;
        }
    }
    return found;
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc >= 2 && std::string(argv[1]) == "--doubled-parentheses") {
        int failures = 0;
        for (int k = 2; k < argc; ++k) {
            try {
                for (const std::string &f : doubled_parentheses(argv[k])) {
                    std::printf("FAIL %s:%s: doubled parentheses\n", argv[k], f.c_str());
                    ++failures;
                }
            } catch (const std::exception &e) {
                std::printf("FAIL %s\n", e.what());
                ++failures;
            }
        }
        return failures ? 1 : 0;
    }
    if (argc != 3) {
        std::fprintf(stderr, "usage: check_equations TEXT MODEL\n");
        return 2;
    }
    const std::string model = argv[2];
    Case c;
    if (model == "pendulum" || model == "pendulum_kane")
        c = pendulum(model == "pendulum_kane");
    else if (model == "prey")
        c = prey();
    else if (model == "helicopter")
        c = helicopter();
    else {
        std::fprintf(stderr, "check_equations: no transcription of model %s\n", model.c_str());
        return 2;
    }
    int failures = 0;
    try {
        const auto eqs = equations(argv[1]);
        std::mt19937_64 rng(19);
        std::uniform_real_distribution<double> uniform(0.3, 1.7);
        for (const auto &entry : c.entries) {
            auto it = eqs.find(entry.first);
            if (it == eqs.end()) {
                std::printf("FAIL %s: no entry %s in the text\n", model.c_str(), entry.first.c_str());
                ++failures;
                continue;
            }
            for (int k = 0; k < 5; ++k) {
                Values v;
                for (const auto &n : c.names) v[n] = uniform(rng);
                // the named subexpressions, each defined in the names before it
                for (int k = 1; eqs.count(kChi + std::to_string(k)); ++k)
                    v[kChi + std::to_string(k)] = Parser(eqs.at(kChi + std::to_string(k)), v).parse();
                try {
                    const double printed = Parser(it->second, v).parse(), expected = entry.second(v);
                    if (!(std::fabs(printed - expected) <= 1e-9 * (1 + std::fabs(expected)))) {
                        std::printf("FAIL %s: %s = %s is %.17g at a random point, the transcription %.17g\n", model.c_str(),
                                    entry.first.c_str(), it->second.c_str(), printed, expected);
                        ++failures;
                        break;
                    }
                } catch (const std::exception &e) {
                    std::printf("FAIL %s: %s: %s\n", model.c_str(), entry.first.c_str(), e.what());
                    ++failures;
                    break;
                }
            }
        }
    } catch (const std::exception &e) {
        std::printf("FAIL %s: %s\n", model.c_str(), e.what());
        return 1;
    }
    if (failures == 0) std::printf("%s: %zu entries match the transcription\n", model.c_str(), c.entries.size());
    return failures ? 1 : 0;
}
