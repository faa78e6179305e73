#include "symbolic/derivative.h"

#include <stdexcept>

#include "symbolic/functions.h"

namespace eomgen {

using namespace GiNaC;

ex derivative(const ex &e, const symbol &v) { return Differentiator(v)(e); }

// The operands first, in post-order with an explicit stack (a chain of lets is as deep as it is
// long); derive() then finds theirs in the cache. The cache is by address and only a cache: GiNaC
// may make an expression share the object of an equal one, and a sum's terms with a coefficient
// are new objects on every op(i), so derive() may miss and go one level down again.
ex Differentiator::operator()(const ex &root)
{
    auto cached = [&](const ex &e) { return cache_.find(&GiNaC::ex_to<GiNaC::basic>(e)); };
    auto has_operands = [](const ex &e) {
        return is_exactly_a<add>(e) || is_exactly_a<mul>(e) || is_exactly_a<power>(e) || is_a<function>(e);
    };
    if (cached(root) != cache_.end()) return cached(root)->second.second;
    std::vector<std::pair<ex, size_t>> stack{{root, 0}};  // expression, next operand
    while (true) {
        const ex e = stack.back().first;
        const size_t i = stack.back().second;
        if (has_operands(e) && i < e.nops()) {
            ++stack.back().second;
            ex kid = e.op(i);
            if (cached(kid) == cache_.end()) stack.push_back({kid, 0});
            continue;
        }
        stack.pop_back();
        ex d = derive(e);
        cache_.emplace(&GiNaC::ex_to<GiNaC::basic>(e), std::make_pair(e, d));
        if (stack.empty()) return d;
    }
}

ex Differentiator::derive(const ex &e)
{
    // is_exactly_a (a type_info comparison) where GiNaC has no subclasses; is_a is a dynamic_cast
    if (is_exactly_a<numeric>(e)) return 0;
    if (is_exactly_a<add>(e)) {
        exvector terms;
        for (size_t i = 0; i < e.nops(); ++i) terms.push_back((*this)(e.op(i)));
        return add(terms);
    }
    if (is_exactly_a<mul>(e)) {
        exvector terms;
        for (size_t i = 0; i < e.nops(); ++i) {
            ex di = (*this)(e.op(i));
            if (di.is_zero()) continue;
            exvector factors;
            for (size_t j = 0; j < e.nops(); ++j) factors.push_back(j == i ? di : e.op(j));
            terms.push_back(mul(factors));
        }
        return add(terms);
    }
    if (is_exactly_a<power>(e)) {
        ex b = e.op(0), x = e.op(1);
        ex db = (*this)(b);
        if (is_a<numeric>(x)) return x * pow(b, x - 1) * db;
        ex dx = (*this)(x);
        return e * (dx * log(b) + x * db / b);
    }
    if (is_a<symbol>(e)) return e.is_equal(var_) ? 1 : 0;
    if (is_a<constant>(e)) return 0;
    if (is_a<function>(e)) {
        const std::string name = ex_to<function>(e).get_name();
        if (e.nops() == 1) {
            ex a = e.op(0);
            ex da = (*this)(a);
            if (da.is_zero()) return 0;
            if (name == "sin") return cos(a) * da;
            if (name == "cos") return -sin(a) * da;
            if (name == "tan") return (1 + pow(e, 2)) * da;
            if (name == "exp") return e * da;
            if (name == "log") return da / a;
            if (name == "asin") return da / sqrt(1 - pow(a, 2));
            if (name == "acos") return -da / sqrt(1 - pow(a, 2));
            if (name == "atan") return da / (1 + pow(a, 2));
            if (name == "sinh") return cosh(a) * da;
            if (name == "cosh") return sinh(a) * da;
            if (name == "tanh") return (1 - pow(e, 2)) * da;
            if (name == "abs") return csgn(a) * da;
            if (name == "csgn" || name == "step") return 0;  // piecewise constant: zero almost everywhere
            if (name == "group") return da;                   // stands for its argument
        } else if (e.nops() == 2) {
            ex a = e.op(0), b = e.op(1);
            ex da = (*this)(a), db = (*this)(b);
            if (name == "atan2") return (b * da - a * db) / (pow(a, 2) + pow(b, 2));
            if (name == "min") return step(b - a) * da + step(a - b) * db;
            if (name == "max") return step(a - b) * da + step(b - a) * db;
        }
        throw std::runtime_error("no derivative rule for function '" + name + "'");
    }
    throw std::runtime_error("no derivative rule for expression of type " + std::string(GiNaC::ex_to<GiNaC::basic>(e).class_name()));
}

}  // namespace eomgen
