#include "derivative.h"

#include <stdexcept>

#include "functions.h"

namespace eomgen {

using namespace GiNaC;

ex derivative(const ex &e, const symbol &v) { return Differentiator(v)(e); }

ex Differentiator::operator()(const ex &e)
{
    const basic *key = &GiNaC::ex_to<GiNaC::basic>(e);
    auto it = cache_.find(key);
    if (it != cache_.end()) return it->second.second;
    ex d = derive(e);
    cache_.emplace(key, std::make_pair(e, d));
    return d;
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
