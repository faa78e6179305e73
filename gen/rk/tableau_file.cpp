// tableau_file.cpp - see tableau_file.h.
#include "rk/tableau_file.h"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <fstream>
#include <iostream>
#include <sstream>

namespace {

using GiNaC::ex;
using GiNaC::numeric;

// Exact parse of one entry: integers, decimals (as rationals), + - * / ( ), sqrt(...).
struct EntryParser {
    const std::string &s;
    size_t i = 0;
    bool ok = true;
    explicit EntryParser(const std::string &str) : s(str) {}
    ex number()
    {
        size_t j = i;
        std::string digits, frac;
        while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j])))
            digits += s[j++];
        if (j < s.size() && s[j] == '.') {
            ++j;
            while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j])))
                frac += s[j++];
        }
        if (digits.empty() && frac.empty()) {
            ok = false;
            return 0;
        }
        long exp10 = 0; // an exponent e-11, E+3
        if (j + 1 < s.size() && (s[j] == 'e' || s[j] == 'E')) {
            size_t k = j + 1;
            bool neg = s[k] == '-';
            if (s[k] == '-' || s[k] == '+')
                ++k;
            std::string ed;
            while (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k])))
                ed += s[k++];
            if (!ed.empty() && ed.size() < 5) {
                exp10 = std::stol(ed) * (neg ? -1 : 1);
                j = k;
            }
        }
        i = j;
        std::string num = (digits.empty() ? "0" : digits) + frac;
        while (num.size() > 1 && num[0] == '0')
            num.erase(0, 1);
        numeric v(num.c_str());
        return v * numeric(10).power(numeric(exp10 - (long)frac.size()));
    }
    ex factor()
    {
        if (i < s.size() && s[i] == '-') {
            ++i;
            return -factor();
        }
        if (i < s.size() && s[i] == '(') {
            ++i;
            ex v = expr();
            if (i < s.size() && s[i] == ')')
                ++i;
            else
                ok = false;
            return v;
        }
        if (s.compare(i, 5, "sqrt(") == 0) {
            i += 5;
            ex v = expr();
            if (i < s.size() && s[i] == ')')
                ++i;
            else
                ok = false;
            return GiNaC::sqrt(v);
        }
        return number();
    }
    ex term()
    {
        ex v = factor();
        while (i < s.size() && (s[i] == '*' || s[i] == '/')) {
            char op = s[i++];
            ex w = factor();
            v = op == '*' ? v * w : v / w;
        }
        return v;
    }
    ex expr()
    {
        ex v = term();
        while (i < s.size() && (s[i] == '+' || s[i] == '-')) {
            char op = s[i++];
            ex w = term();
            v = op == '+' ? v + w : v - w;
        }
        return v;
    }
};

} // namespace

int read_tableaus(const std::string &path, std::vector<Tableau> &out)
{
    std::ifstream in(path);
    if (!in) {
        std::cerr << path << ": cannot open\n";
        return 2;
    }
    std::string line;
    int lineno = 0;
    Tableau cur;
    bool open = false;
    auto fail = [&](const std::string &msg) {
        std::cerr << path << ":" << lineno << ": " << msg << "\n";
        return 1;
    };
    while (std::getline(in, line)) {
        ++lineno;
        std::istringstream ls(line);
        std::string key;
        if (!(ls >> key) || key[0] == '#')
            continue;
        if (key == "method") {
            cur = Tableau();
            if (!(ls >> cur.name >> cur.stages >> cur.order))
                return fail("expected: method NAME STAGES ORDER [ORDER_HAT]");
            ls >> cur.order_hat;
            open = true;
            continue;
        }
        if (!open)
            return fail("'" + key + "' outside a method");
        if (key == "end") {
            if ((int)cur.a.size() != cur.stages * cur.stages || (int)cur.b.size() != cur.stages ||
                (int)cur.c.size() != cur.stages)
                return fail("method " + cur.name + " is incomplete");
            if (!cur.bhat2.empty() && cur.bhat.empty())
                return fail("method " + cur.name + ": bhat2 without bhat");
            out.push_back(cur);
            open = false;
            continue;
        }
        std::vector<ex> *dst = key == "a" ? &cur.a : key == "b" ? &cur.b : key == "c" ? &cur.c
                               : key == "bhat" ? &cur.bhat
                               : key == "bhat2" ? &cur.bhat2 : nullptr;
        const bool data = key == "data";
        if (data) {
            std::string name;
            if (!(ls >> name))
                return fail("expected: data NAME ENTRIES...");
            auto it = cur.data.begin();
            while (it != cur.data.end() && it->first != name)
                ++it;
            if (it == cur.data.end())
                it = cur.data.insert(cur.data.end(), {name, {}});
            dst = &it->second;
        }
        if (dst == nullptr)
            return fail("unknown key '" + key + "'");
        std::string tok;
        int n = 0;
        while (ls >> tok) {
            EntryParser p(tok);
            ex v = p.expr();
            if (!p.ok || p.i != tok.size())
                return fail("bad entry '" + tok + "'");
            dst->push_back(v);
            ++n;
        }
        if (data ? n == 0 : n != cur.stages)
            return fail(data ? std::string("expected entries")
                             : "expected " + std::to_string(cur.stages) + " entries");
    }
    if (open)
        return fail("missing 'end'");
    return 0;
}


double nearest_double(const ex &v)
{
    const long saved = GiNaC::Digits;
    GiNaC::Digits = 40;
    ex f = GiNaC::evalf(v);
    GiNaC::Digits = saved;
    if (!GiNaC::is_a<GiNaC::numeric>(f) || !GiNaC::ex_to<GiNaC::numeric>(f).is_real())
        throw std::runtime_error("coefficient is not a real number");
    std::ostringstream os;
    os << f;
    return std::strtod(os.str().c_str(), nullptr);
}

std::string c_literal(double v)
{
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    std::string s = buf;
    if (s.find_first_of(".en") == std::string::npos)
        s += ".0";
    if (s[0] == '-')
        return "-EOM_LIT(" + s.substr(1) + ")";
    return "EOM_LIT(" + s + ")";
}
