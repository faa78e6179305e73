#include "lang/parser.h"

#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <set>

#include "lang/budget.h"
#include "lang/lexer.h"
#include "lang/c_names.h"

namespace eomgen {
namespace {

// Keywords of the form `keyword NAME = EXPR`.
const std::set<std::string> kNamedKeywords = {"state",    "parameter", "constant", "input",  "let",
                                              "output",   "coordinate", "frame",   "point",  "particle",
                                              "body",     "force",     "torque",   "potential", "dissipation",
                                              "genforce", "constraint", "kinematic", "orientation",
                                              "cyclic"};
// Keywords whose line may end in a unit `[m/s]`: the names the emitted descriptor carries.
const std::set<std::string> kUnitKeywords = {"parameter", "input", "state", "coordinate", "speed", "output"};
// Keywords of the form `keyword = EXPR`.
const std::set<std::string> kUnnamedKeywords = {"gravity", "base_angular_velocity", "base_acceleration"};

class Parser {
public:
    explicit Parser(std::vector<Token> toks) : toks_(std::move(toks)) {}

    FileAst parse_file(const std::string &path, const std::string &source)
    {
        FileAst file;
        file.path = path;
        skip_newlines();
        if (peek().kind == Tok::End) throw SourceError({1, 1}, "empty model file: no 'model' block");
        std::set<std::string> names;
        while (peek().kind != Tok::End) {
            const Token &t = peek();
            if (t.kind == Tok::Ident && t.text == "model") {
                ModelAst m = parse_model(source);
                if (!names.insert(m.name).second)
                    throw SourceError(m.pos, "model '" + m.name + "' is defined twice");
                file.models.push_back(std::move(m));
            } else if (t.kind == Tok::Ident && t.text == "end") {
                throw SourceError(t.pos, "'end' without an open 'model' block");
            } else {
                throw SourceError(t.pos, "expected 'model NAME \"description\"' but found " + describe(t));
            }
            skip_newlines();
        }
        return file;
    }

private:
    struct Composed {
        int depth = 0;
        uint64_t size = 0;  // nodes, shared definitions counted at every use; saturates
    };
    std::vector<Token> toks_;
    size_t at_ = 0;
    int nesting_ = 0;                       // active parse_unary frames: the expression's nesting
    // declared name -> composed depth and size of its definition
    std::map<std::string, Composed> composed_;
    int unit_nesting_ = 0;                  // open parentheses of the unit being read
    int real_line_ = 0;                     // the line of the model's `real` line

    // Counts one level of nesting for the life of a parse_unary frame; the limit keeps the
    // parser's own recursion (and every later stage's, per expression) bounded.
    struct NestingGuard {
        Parser &p;
        explicit NestingGuard(Parser &parser) : p(parser)
        {
            if (++p.nesting_ > kMaxNesting) {
                --p.nesting_;
                throw SourceError(p.peek().pos, "expression nested more than " + std::to_string(kMaxNesting) +
                                                    " levels deep (parentheses, brackets, calls, signs and powers)");
            }
        }
        ~NestingGuard() { --p.nesting_; }
        NestingGuard(const NestingGuard &) = delete;
        NestingGuard &operator=(const NestingGuard &) = delete;
    };

    const Token &peek(size_t ahead = 0) const { return toks_[std::min(at_ + ahead, toks_.size() - 1)]; }
    const Token &next() { return toks_[at_ < toks_.size() - 1 ? at_++ : at_]; }
    bool is_op(const char *op, size_t ahead = 0) const
    {
        return peek(ahead).kind == Tok::Op && peek(ahead).text == op;
    }
    void skip_newlines()
    {
        while (peek().kind == Tok::Newline) next();
    }

    static std::string describe(const Token &t)
    {
        switch (t.kind) {
        case Tok::Ident: return "'" + t.text + "'";
        case Tok::Number: return "number " + t.text;
        case Tok::String: return "a string";
        case Tok::Op: return "'" + t.text + "'";
        case Tok::Newline: return "end of line";
        case Tok::End: return "end of file";
        }
        return "?";
    }

    const Token &expect_ident(const std::string &what)
    {
        if (peek().kind != Tok::Ident) throw SourceError(peek().pos, "expected " + what + " but found " + describe(peek()));
        return next();
    }
    void expect_op(const char *op, const std::string &context)
    {
        if (!is_op(op))
            throw SourceError(peek().pos, "expected '" + std::string(op) + "' " + context + " but found " + describe(peek()));
        next();
    }
    void expect_end_of_line()
    {
        if (peek().kind != Tok::Newline)
            throw SourceError(peek().pos, "unexpected " + describe(peek()) + " after the end of the statement");
        next();
    }

    ModelAst parse_model(const std::string &source)
    {
        ModelAst m;
        const Token &kw = next();
        m.pos = kw.pos;
        const Token &name = expect_ident("a model name after 'model'");
        m.name = name.text;
        if (const char *why = reserved_model_name(m.name))
            throw SourceError(name.pos, "'" + m.name + "' is reserved in the emitted C (" + why + "); choose another model name");
        if (peek().kind != Tok::String)
            throw SourceError(peek().pos, "expected a one-line description string after 'model " + m.name + "'");
        m.description = next().text;
        expect_end_of_line();
        composed_.clear();
        for (;;) {
            skip_newlines();
            const Token &t = peek();
            if (t.kind == Tok::End)
                throw SourceError(m.pos, "model '" + m.name + "' is not closed: 'end' missing before the end of the file");
            if (t.kind != Tok::Ident)
                throw SourceError(t.pos, "expected a declaration but found " + describe(t));
            if (t.text == "end") {
                int last_line = t.pos.line;
                next();
                expect_end_of_line();
                m.source_text = lines(source, m.pos.line, last_line);
                return m;
            }
            if (t.text == "model")
                throw SourceError(t.pos, "'model' inside model '" + m.name + "': close it with 'end' first");
            if (t.text == "real") {
                parse_real_line(m);
                continue;
            }
            m.decls.push_back(parse_decl());
            check_composed(m.decls.back());
        }
    }

    // `real double` or `real float`: the real type of the model's emitted C (eomgen --real, when
    // given, applies to every model instead).
    void parse_real_line(ModelAst &m)
    {
        const Token &kw = next();
        const Token &type = expect_ident("'double' or 'float' after 'real'");
        if (type.text != "double" && type.text != "float")
            throw SourceError(type.pos, "unknown real type '" + type.text + "' (known: double, float)");
        if (!m.real.empty())
            throw SourceError(kw.pos, "real is given twice (first on line " + std::to_string(real_line_) + ")");
        m.real = type.text;
        real_line_ = kw.pos.line;
        expect_end_of_line();
    }

    // The depth and size of each value with the definitions of the names it uses substituted (a
    // +/- chain is one level of depth: the later stages handle long sums iteratively), rejected
    // beyond kMaxComposedDepth or kMaxComposedSize at the value; a declared name remembers both
    // for later uses.
    void check_composed(const Decl &d)
    {
        Composed all;
        std::vector<ExprPtr> values = d.values;
        if (d.rhs) values.push_back(d.rhs);
        for (const auto &v : values) {
            const Composed k = composed(*v);
            if (k.depth > kMaxComposedDepth)
                throw SourceError(start_pos(*v), "expression " + std::to_string(k.depth) +
                                              " levels deep with the definitions of the names it uses substituted: at most " +
                                              std::to_string(kMaxComposedDepth) + " are allowed (split a chain of lets into independent parts)");
            if (k.size > kMaxComposedSize)
                throw SourceError(start_pos(*v), "expression of more than " + std::to_string(kMaxComposedSize) +
                                              " terms and operators with the definitions of the names it uses substituted "
                                              "(a let used twice in the next doubles it): write fewer uses of each let");
            all.depth = std::max(all.depth, k.depth);
            all.size = saturating_add(all.size, k.size);
        }
        // der(x), kinematic x and cyclic x define no name; a speed is a symbol, not its definition
        if (!d.name.empty() && d.keyword != "der" && d.keyword != "kinematic" && d.keyword != "speed" &&
            d.keyword != "cyclic")
            composed_[d.name] = all;
    }

    static uint64_t saturating_add(uint64_t a, uint64_t b)
    {
        return a > UINT64_MAX - b ? UINT64_MAX : a + b;
    }

    // Where the text of e begins: its leftmost operand's position.
    static SourcePos start_pos(const Expr &e)
    {
        const Expr *at = &e;
        while (at->kind == Expr::Kind::Binary) at = at->args[0].get();
        return at->pos;
    }

    // Iterative post-order walk: an expression may be a chain of millions of operators.
    Composed composed(const Expr &root) const
    {
        struct Frame {
            const Expr *e;
            size_t next;    // the next child to visit
            int depth;      // the deepest child so far, as it counts for e
            uint64_t size;  // the children's sizes so far
        };
        std::vector<Frame> stack{{&root, 0, 0, 0}};
        Composed result;
        auto is_sum = [](const Expr *e) { return e->kind == Expr::Kind::Binary && (e->text == "+" || e->text == "-"); };
        while (!stack.empty()) {
            Frame &f = stack.back();
            if (f.next < f.e->args.size()) {
                const Expr *child = f.e->args[f.next++].get();
                stack.push_back({child, 0, 0, 0});
                continue;
            }
            int own = 1 + f.depth;
            uint64_t size = saturating_add(1, f.size);
            if (f.e->kind == Expr::Kind::Name) {
                auto it = composed_.find(f.e->text);
                if (it != composed_.end()) {
                    own += it->second.depth;
                    size = saturating_add(size, it->second.size);
                }
            }
            const Expr *done = f.e;
            stack.pop_back();
            if (stack.empty()) {
                result = {own, size};
                break;
            }
            Frame &parent = stack.back();
            // the left operand of a sum that is itself a sum continues the parent's chain
            bool chain = is_sum(parent.e) && is_sum(done) && parent.next == 1;
            parent.depth = std::max(parent.depth, chain ? own - 1 : own);
            parent.size = saturating_add(parent.size, size);
        }
        return result;
    }

    static std::string lines(const std::string &src, int first, int last)
    {
        size_t begin = 0;
        for (int l = 1; l < first && begin != std::string::npos; ++l) begin = src.find('\n', begin) + 1;
        size_t end = begin;
        for (int l = first; l <= last && end != std::string::npos; ++l) {
            end = src.find('\n', end);
            if (end != std::string::npos) ++end;
        }
        return src.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    }

    Decl parse_decl()
    {
        const Token &kw = next();
        Decl d;
        d.keyword = kw.text;
        d.pos = kw.pos;
        if (kw.text == "der") {
            expect_op("(", "after 'der'");
            const Token &name = expect_ident("a state name inside der( )");
            d.name = name.text;
            d.name_pos = name.pos;
            expect_op(")", "to close der(");
            expect_op("=", "after der(" + d.name + ")");
            d.value = parse_expr();
            d.values = {d.value};
        } else if (kNamedKeywords.count(kw.text)) {
            const Token &name = expect_ident("a name after '" + kw.text + "'");
            d.name = name.text;
            d.name_pos = name.pos;
            expect_op("=", "after '" + kw.text + " " + d.name + "'");
            d.values.push_back(parse_expr());
            while (is_op(",")) {
                next();
                d.values.push_back(parse_expr());
            }
            d.value = d.values[0];
        } else if (kUnnamedKeywords.count(kw.text)) {
            expect_op("=", "after '" + kw.text + "'");
            d.value = parse_expr();
            d.values = {d.value};
        } else if (kw.text == "expect") {
            d.value = parse_expr();
            expect_op("==", "between the two sides of an expect");
            d.rhs = parse_expr();
            d.values = {d.value};
        } else if (kw.text == "speed") {
            // `speed u = EXPR[, u0]` or `speed [u1, u2, u3] = VEC[, [a0, b0, c0]]`
            if (is_op("[")) {
                next();
                for (;;) {
                    const Token &name = expect_ident("a speed name inside [ ]");
                    d.names.push_back(name.text);
                    d.name_positions.push_back(name.pos);
                    if (!is_op(",")) break;
                    next();
                }
                expect_op("]", "to close the list of speed names");
            } else {
                const Token &name = expect_ident("a speed name (or a list [u1, u2, ...]) after 'speed'");
                d.names.push_back(name.text);
                d.name_positions.push_back(name.pos);
            }
            d.name = d.names[0];
            d.name_pos = d.name_positions[0];
            expect_op("=", "after the speed names");
            d.values.push_back(parse_expr());
            while (is_op(",")) {
                next();
                d.values.push_back(parse_expr());
            }
            d.value = d.values[0];
        } else if (kw.text == "operating_point") {
            // `operating_point NAME = EXPR, NAME = EXPR, ...` or `operating_point equilibrium`
            for (;;) {
                const Token &name = expect_ident("a state or input name (or 'equilibrium') after 'operating_point'");
                d.names.push_back(name.text);
                d.name_positions.push_back(name.pos);
                if (d.names.size() == 1 && name.text == "equilibrium" && !is_op("=")) break;
                expect_op("=", "after '" + name.text + "' in the operating point");
                d.values.push_back(parse_expr());
                if (!is_op(",")) break;
                next();
            }
            d.name = d.names[0];
            d.name_pos = d.name_positions[0];
            d.value = d.values.empty() ? nullptr : d.values[0];
        } else if (kw.text == "option" || kw.text == "method" || kw.text == "kinematic_solve") {
            if (kw.text == "kinematic_solve") expect_op("=", "after 'kinematic_solve'");
            const Token &name = expect_ident("a name after '" + kw.text + (kw.text == "kinematic_solve" ? " ='" : "'"));
            d.name = name.text;
            d.name_pos = name.pos;
        } else {
            throw SourceError(kw.pos, "unknown keyword '" + kw.text + "' (see docs/language.md for the declarations)");
        }
        if (is_op("[")) parse_unit(d);
        expect_end_of_line();
        return d;
    }

    // unit := '-' | '1' | ['1' '/'] product ;  product := power { ['*' | '/'] power }  (one
    // precedence, left to right; a space is a product) ;  power := atom ['^' exponent] ;
    // atom := NAME | '(' product ')' ;  exponent := ['-'] NUMBER | '(' ['-'] NUMBER ['/' NUMBER] ')'.
    // The text is the tokens with a space where two factors meet without an operator. The
    // leading 1/ reads back the rate unit of a dimensionless coordinate (1/s, units.h).
    void parse_unit(Decl &d)
    {
        d.unit_pos = next().pos;
        if (!kUnitKeywords.count(d.keyword))
            throw SourceError(d.unit_pos, "a unit [..] belongs on parameter, input, state, coordinate, speed and output lines, not on '" +
                                              d.keyword + "'");
        if (is_op("]")) throw SourceError(peek().pos, "empty unit '[]': write [-] or [1] for a dimensionless quantity");
        const bool one = peek().kind == Tok::Number && peek().text == "1";
        if ((is_op("-") || one) && is_op("]", 1)) {
            d.unit = next().text;
        } else if (one && is_op("/", 1)) {
            d.unit = next().text;
            d.unit += next().text;
            d.unit += unit_product();
        } else {
            d.unit = unit_product();
        }
        if (!is_op("]")) {
            if (peek().kind == Tok::Newline || peek().kind == Tok::End)
                throw SourceError(d.unit_pos, "unbalanced '[' of the unit: no matching ']' before the end of the line");
            throw SourceError(peek().pos, "expected a unit name, '*', '/', '^' or ']' in the unit but found " + describe(peek()));
        }
        next();
        if (is_op("[")) throw SourceError(peek().pos, "second unit for '" + d.name + "' (the first at column " +
                                                          std::to_string(d.unit_pos.col) + ")");
    }
    // A unit is a C string literal in the descriptor: at most kMaxStringChars, as a description.
    std::string unit_product()
    {
        std::string text = unit_power();
        for (;;) {
            if (text.size() > kMaxStringChars)
                throw SourceError(peek().pos, "unit of more than " + std::to_string(kMaxStringChars) + " characters");
            if (is_op("*") || is_op("/")) {
                text += next().text;
                text += unit_power();
            } else if (peek().kind == Tok::Ident || is_op("(")) {
                text += " " + unit_power();
            } else {
                return text;
            }
        }
    }
    std::string unit_power()
    {
        std::string text;
        if (peek().kind == Tok::Ident) {
            text = next().text;
        } else if (is_op("(")) {
            SourcePos open = next().pos;
            if (++unit_nesting_ > kMaxNesting) {
                throw SourceError(open, "unit nested more than " + std::to_string(kMaxNesting) + " parentheses deep");
            }
            text = "(" + unit_product();
            --unit_nesting_;
            if (!is_op(")")) {
                if (peek().kind == Tok::Newline || peek().kind == Tok::End)
                    throw SourceError(open, "unbalanced '(' in the unit: no matching ')' before the end of the line");
                throw SourceError(peek().pos, "expected ')' in the unit but found " + describe(peek()));
            }
            text += next().text;
        } else {
            throw SourceError(peek().pos, "expected a unit name (such as m, kg, s, rad) or '(' in the unit but found " + describe(peek()));
        }
        if (!is_op("^")) return text;
        text += next().text;
        if (is_op("(")) {
            text += next().text;  // '(' is consumed before the exponent is read
            text += unit_exponent_number(true);
            if (is_op("/")) {
                text += next().text;
                const SourcePos at = peek().pos;
                const std::string q = unit_exponent_number(false);
                if (q.find_first_not_of("0.") == std::string::npos || std::strtod(q.c_str(), nullptr) == 0)
                    throw SourceError(at, "the exponent's denominator in the unit is zero");
                text += q;
            }
            if (!is_op(")")) throw SourceError(peek().pos, "expected ')' to close the exponent but found " + describe(peek()));
            return text + next().text;
        }
        return text + unit_exponent_number(true);
    }
    std::string unit_exponent_number(bool sign)
    {
        std::string text;
        if (sign && is_op("-")) text = next().text;
        if (peek().kind != Tok::Number)
            throw SourceError(peek().pos, "expected a number as the exponent in the unit but found " + describe(peek()));
        // a reader of the descriptor's unit text holds an exponent in a C int: a number beyond
        // INT_MAX (or one that is not finite) is no exponent it can represent
        const Token &t = next();
        const double v = std::strtod(t.text.c_str(), nullptr);
        if (!(std::fabs(v) <= static_cast<double>(INT_MAX)))
            throw SourceError(t.pos, "the exponent " + t.text + " in the unit is out of range: at most " + std::to_string(INT_MAX) +
                                         " in magnitude");
        return text + t.text;
    }

    // expr := term (('+'|'-') term)* ; term := unary (('*'|'/') unary)* ;
    // unary := '-' unary | '+' unary | power ; power := primary ('^' unary)?   (right associative)
    ExprPtr parse_expr()
    {
        ExprPtr lhs = parse_term();
        while (is_op("+") || is_op("-")) {
            const Token &op = next();
            lhs = binary(op, lhs, parse_term());
        }
        return lhs;
    }
    ExprPtr parse_term()
    {
        ExprPtr lhs = parse_unary();
        while (is_op("*") || is_op("/")) {
            const Token &op = next();
            lhs = binary(op, lhs, parse_unary());
        }
        return lhs;
    }
    ExprPtr parse_unary()
    {
        NestingGuard level(*this);
        if (is_op("-")) {
            SourcePos pos = next().pos;
            auto e = std::make_shared<Expr>();
            e->kind = Expr::Kind::Negate;
            e->pos = pos;
            e->args.push_back(parse_unary());
            return e;
        }
        if (is_op("+")) {
            next();
            return parse_unary();
        }
        return parse_power();
    }
    ExprPtr parse_power()
    {
        ExprPtr base = parse_primary();
        if (is_op("^")) {
            const Token &op = next();
            return binary(op, base, parse_unary());
        }
        return base;
    }
    ExprPtr parse_primary()
    {
        const Token &t = peek();
        auto e = std::make_shared<Expr>();
        e->pos = t.pos;
        if (t.kind == Tok::Number) {
            e->kind = Expr::Kind::Number;
            e->text = next().text;
            return e;
        }
        if (t.kind == Tok::Ident) {
            e->text = next().text;
            if (!is_op("(")) {
                e->kind = Expr::Kind::Name;
                return e;
            }
            e->kind = Expr::Kind::Call;
            SourcePos open = next().pos;
            if (!is_op(")")) {
                for (;;) {
                    e->args.push_back(parse_expr());
                    if (is_op(",")) {
                        next();
                        continue;
                    }
                    break;
                }
            }
            if (!is_op(")")) unbalanced(open);
            next();
            return e;
        }
        if (is_op("[")) {
            SourcePos open = next().pos;
            e->kind = Expr::Kind::List;
            for (;;) {
                e->args.push_back(parse_expr());
                if (!is_op(",")) break;
                next();
            }
            if (!is_op("]")) {
                if (peek().kind == Tok::Newline || peek().kind == Tok::End)
                    throw SourceError(open, "unbalanced '[': no matching ']' before the end of the line");
                throw SourceError(peek().pos, "expected ',' or ']' but found " + describe(peek()));
            }
            next();
            return e;
        }
        if (is_op("(")) {
            SourcePos open = next().pos;
            ExprPtr inner = parse_expr();
            if (!is_op(")")) unbalanced(open);
            next();
            auto group = std::make_shared<Expr>(*inner);
            group->parenthesized = true;
            return group;
        }
        if (is_op(")")) throw SourceError(t.pos, "unbalanced ')': no matching '('");
        throw SourceError(t.pos, "expected an expression but found " + describe(t));
    }
    [[noreturn]] void unbalanced(SourcePos open)
    {
        if (peek().kind == Tok::Newline || peek().kind == Tok::End)
            throw SourceError(open, "unbalanced '(': no matching ')' before the end of the line");
        throw SourceError(peek().pos, "expected ',' or ')' but found " + describe(peek()));
    }
    static ExprPtr binary(const Token &op, ExprPtr a, ExprPtr b)
    {
        auto e = std::make_shared<Expr>();
        e->kind = Expr::Kind::Binary;
        e->pos = op.pos;
        e->text = op.text;
        e->args = {std::move(a), std::move(b)};
        return e;
    }
};

}  // namespace

FileAst parse_models(const std::string &path, const std::string &source)
{
    Parser p(tokenize(source));
    return p.parse_file(path, source);
}

}  // namespace eomgen
