// ast.h - what the parser hands on: models as lists of declarations, expressions as trees with
// positions. No meaning is attached here; the model stage resolves names and builds GiNaC.
#ifndef EOMGEN_AST_H
#define EOMGEN_AST_H

#include <memory>
#include <string>
#include <vector>

#include "lang/diagnostics.h"

namespace eomgen {

struct Expr;
using ExprPtr = std::shared_ptr<const Expr>;

struct Expr {
    enum class Kind { Number, Name, Call, Negate, Binary, List };
    Kind kind;
    SourcePos pos;
    std::string text;           // number spelling, name, function name, or binary operator
    std::vector<ExprPtr> args;  // operands, call arguments, or list elements ([a, b, c])
    bool parenthesized = false;  // written in ( ): a group the generator keeps (docs/language.md)

    Expr() = default;
    Expr(const Expr &) = default;
    Expr &operator=(const Expr &) = default;
    // Releases the operands with an explicit stack: a sum of 20,000 terms is a tree 20,000 deep,
    // and the destructors of shared_ptr would recurse that deep.
    ~Expr()
    {
        std::vector<ExprPtr> pending = std::move(args);
        while (!pending.empty()) {
            ExprPtr e = std::move(pending.back());
            pending.pop_back();
            if (e.use_count() != 1) continue;  // still shared: its owner releases it
            auto &kids = const_cast<Expr &>(*e).args;  // sole owner; made non-const by make_shared<Expr>
            for (auto &k : kids) pending.push_back(std::move(k));
            kids.clear();
        }
    }
};

// One line of a model: `keyword name = v1, v2, ...`, `keyword = value`, `der(name) = value`,
// `expect lhs == rhs`, `option name`, `method name`, `speed [u1, u2] = value`.
struct Decl {
    std::string keyword;
    SourcePos pos;        // of the keyword
    std::string name;     // declared name, empty where the form has none
    SourcePos name_pos;
    // `speed [u1, u2, u3] = ...` declares several names (name is the first); `speed u = ...` one
    std::vector<std::string> names;
    std::vector<SourcePos> name_positions;
    ExprPtr value;        // the (first) right-hand side, or the left side of an expect
    std::vector<ExprPtr> values;  // all comma-separated right-hand sides (values[0] == value)
    ExprPtr rhs;          // the right side of an expect
    // `... = value [unit]`: the unit as written, spaced canonically (docs/language.md, Units);
    // empty when the line has none. unit_pos is its '['.
    std::string unit;
    SourcePos unit_pos;
};

struct ModelAst {
    std::string name;
    SourcePos pos;
    std::string description;
    std::vector<Decl> decls;
    std::string source_text;  // the model's lines verbatim, for the regeneration cache
    std::string real;  // the `real` line: "double", "float", or empty (none)
};

struct FileAst {
    std::string path;
    std::vector<ModelAst> models;
};

}  // namespace eomgen

#endif
