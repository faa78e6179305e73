#include "ir/dag.h"

#include "ir/stable_sort_small.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string_view>

namespace eomgen {

using namespace GiNaC;

namespace {

uint64_t mix(uint64_t h, uint64_t v)
{
    // FNV-1a over the 8 bytes of v
    for (int i = 0; i < 8; ++i) {
        h ^= (v >> (8 * i)) & 0xff;
        h *= 0x100000001b3ULL;
    }
    return h;
}
uint64_t mix_double(uint64_t h, double d)
{
    if (d == 0) d = 0;  // +0 and -0 hash alike
    uint64_t bits;
    std::memcpy(&bits, &d, sizeof bits);
    return mix(h, bits);
}
uint64_t mix_string(uint64_t h, std::string_view s)
{
    for (unsigned char c : s) h = mix(h, c);
    return mix(h, s.size());
}

// A node's name as hashed and compared: a call's is its function's C name, so that hashes
// depend on names only, never on the order of the function table.
std::string_view name_of(const Node &n) { return n.op == NodeOp::Call ? builtin(n.fn).c_name : n.name; }

uint64_t node_hash(const Node &n, const NodeChunks &all)
{
    uint64_t h = 0xcbf29ce484222325ULL;
    h = mix(h, static_cast<uint64_t>(n.op));
    h = mix_double(h, n.num);
    h = mix_string(h, name_of(n));
    if (n.group) h = mix(h, 1);  // (other nodes hash as without the flag)
    for (size_t i = 0; i < n.kids.size(); ++i) {
        h = mix(h, all[static_cast<size_t>(n.kids[i])].hash);
        if (i < n.coefs.size()) h = mix_double(h, n.coefs[i]);
        if (i < n.exps.size()) h = mix(h, static_cast<uint64_t>(static_cast<int64_t>(n.exps[i])));
    }
    return h;
}

bool same(const Node &a, const Node &b)
{
    return a.op == b.op && a.num == b.num && a.name == b.name && a.fn == b.fn && a.group == b.group && a.kids == b.kids &&
           a.coefs == b.coefs && a.exps == b.exps;
}

// Sums the values of equal nodes (in the order given, so rounding is that of a running sum)
// and drops zeros; the result is sorted by node id.
template <class V>
void merge_equal(std::vector<std::pair<int, V>> &items)
{
    stable_sort_small(items.begin(), items.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
    size_t out = 0;
    for (size_t i = 0; i < items.size(); ++i) {
        if (out > 0 && items[out - 1].first == items[i].first)
            items[out - 1].second += items[i].second;
        else
            items[out++] = items[i];
    }
    items.resize(out);
    items.erase(std::remove_if(items.begin(), items.end(), [](const auto &x) { return x.second == 0; }), items.end());
}

}  // namespace

Dag::Dag()
{
    Node one;
    one.op = NodeOp::Num;
    one.num = 1;
    intern(one);
}

void Dag::bind(const symbol &s, const std::string &c_text) { binding_[s] = c_text; }

int Dag::intern(Node &n)
{
    n.hash = node_hash(n, nodes_);
    auto first = first_with_hash_.try_emplace(n.hash, -1).first;
    for (int id = first->second; id >= 0; id = next_with_hash_[static_cast<size_t>(id)])
        if (same(nodes_[static_cast<size_t>(id)], n)) return id;
    int id = static_cast<int>(nodes_.size());
    nodes_.push_back(std::move(n));
    next_with_hash_.push_back(first->second);  // chained in front of the others of its hash
    first->second = id;
    return id;
}

Node &Dag::cleared_scratch()
{
    scratch_.num = 0;
    scratch_.group = false;
    scratch_.name.clear();
    scratch_.kids.clear();
    scratch_.coefs.clear();
    scratch_.exps.clear();
    return scratch_;
}

int Dag::var(const std::string &c_text)
{
    Node n;
    n.op = NodeOp::Var;
    n.name = c_text;
    return intern(n);
}

int Dag::num(double v)
{
    Node n;
    n.op = NodeOp::Num;
    n.num = v;
    return intern(n);
}

int Dag::call(Builtin fn, std::vector<int> args)
{
    Node n;
    n.op = NodeOp::Call;
    n.fn = fn;
    n.kids = std::move(args);
    return intern(n);
}

// Hash order, with a structural comparison for the (never yet seen) case of equal hashes.
bool Dag::less(int a, int b) const
{
    if (a == b) return false;
    const Node &x = at(a), &y = at(b);
    if (x.hash != y.hash) return x.hash < y.hash;
    if (x.op != y.op) return x.op < y.op;
    if (x.num != y.num) return x.num < y.num;
    if (name_of(x) != name_of(y)) return name_of(x) < name_of(y);
    if (x.group != y.group) return x.group < y.group;
    if (x.kids.size() != y.kids.size()) return x.kids.size() < y.kids.size();
    for (size_t i = 0; i < x.kids.size(); ++i) {
        if (x.kids[i] != y.kids[i]) return less(x.kids[i], y.kids[i]);
        if (i < x.coefs.size() && x.coefs[i] != y.coefs[i]) return x.coefs[i] < y.coefs[i];
        if (i < x.exps.size() && x.exps[i] != y.exps[i]) return x.exps[i] < y.exps[i];
    }
    return false;
}

int Dag::node_of(Scaled s)
{
    if (s.node == kOne) return num(s.c);
    if (s.c == 1) return s.node;
    Node n;
    n.op = NodeOp::Mul;
    n.num = s.c;
    n.kids = {s.node};
    n.exps = {1};
    return intern(n);
}

Scaled Dag::make_add(std::vector<Scaled> terms, bool group)
{
    double constant = 0;
    std::vector<std::pair<int, double>> items;
    items.reserve(terms.size());
    for (const Scaled &t : terms) {
        if (t.node == kOne)
            constant += t.c;
        else
            items.push_back({t.node, t.c});
    }
    merge_equal(items);
    if (items.empty()) return {constant, kOne};
    if (items.size() == 1 && constant == 0) return {items[0].second, items[0].first};
    std::sort(items.begin(), items.end(), [&](const auto &a, const auto &b) { return less(a.first, b.first); });
    // Normalized: first coefficient +1 when every coefficient is an exact integer multiple of it
    // (2a - 2b and a - b are then one node), else only its sign (-a + b is -(a - b)).
    double scale = items[0].second;
    auto multiple = [&](double c) {
        double r = c / scale;  // small integers only: huge ratios would make odd, overflowing literals
        return r == std::floor(r) && std::fabs(r) <= 2147483648.0 && r * scale == c;
    };
    bool integral = multiple(constant);
    for (const auto &it : items) integral = integral && multiple(it.second);
    if (!integral) scale = scale < 0 ? -1 : 1;
    Node &n = cleared_scratch();
    n.op = NodeOp::Add;
    n.group = group;
    n.num = constant / scale;
    n.kids.reserve(items.size());
    n.coefs.reserve(items.size());
    for (const auto &it : items) {
        n.kids.push_back(it.first);
        n.coefs.push_back(it.second / scale);
    }
    return {scale, intern(n)};
}

Scaled Dag::make_mul(double c, std::vector<std::pair<int, int>> factors)
{
    static const size_t kMaxFlattenedFactors = 64;
    std::vector<std::pair<int, int>> items;
    items.reserve(factors.size());
    for (const auto &f : factors) {
        const Node &n = at(f.first);
        if (f.first == kOne) continue;
        // flatten (a*b^-1)^k into a^k*b^-k, unless the product is long: the chain rule through
        // a chain of lets would make a product of k factors at depth k (memory quadratic in depth)
        if (n.op == NodeOp::Mul && n.num == 1 && n.kids.size() <= kMaxFlattenedFactors) {
            for (size_t i = 0; i < n.kids.size(); ++i) items.push_back({n.kids[i], n.exps[i] * f.second});
        } else {
            items.push_back(f);
        }
    }
    merge_equal(items);
    if (c == 0 || items.empty()) return {c, kOne};
    if (items.size() == 1 && items[0].second == 1) return {c, items[0].first};
    std::sort(items.begin(), items.end(), [&](const auto &a, const auto &b) { return less(a.first, b.first); });
    Node &n = cleared_scratch();
    n.op = NodeOp::Mul;
    n.num = 1;
    n.kids.reserve(items.size());
    n.exps.reserve(items.size());
    for (const auto &it : items) {
        n.kids.push_back(it.first);
        n.exps.push_back(it.second);
    }
    return {c, intern(n)};
}

namespace {

bool is_group(const ex &e)
{
    return is_exactly_a<function>(e) && ex_to<function>(e).get_serial() == eom_group_SERIAL::serial;
}

// An integer exponent that a product node keeps as a factor's multiplicity. The model builder
// bounds the exponents of a model's powers (lang/budget.h); a derivation's products of them may
// exceed that, and a larger exponent than this is converted as a pow() call, never as an int.
constexpr long kMaxMultiplicity = 1L << 16;

bool is_multiplicity(const ex &x)
{
    return x.info(info_flags::integer) && abs(ex_to<numeric>(x)) <= kMaxMultiplicity;
}

// The subexpressions Dag::convert reads, in its order: a product's integer powers are read as
// base and exponent, a square root as its base, a group as the terms of its sum.
exvector operands_to_convert(const ex &e)
{
    exvector v;
    if (is_exactly_a<add>(e)) {
        for (size_t i = 0; i < e.nops(); ++i) v.push_back(e.op(i));
    } else if (is_exactly_a<mul>(e)) {
        for (size_t i = 0; i < e.nops(); ++i) {
            const ex f = e.op(i);
            v.push_back(is_exactly_a<power>(f) && is_multiplicity(f.op(1)) ? f.op(0) : f);
        }
    } else if (is_exactly_a<power>(e)) {
        v.push_back(e.op(0));
        const ex x = e.op(1);
        if (!is_multiplicity(x) && !x.is_equal(numeric(1, 2)) && !x.is_equal(numeric(-1, 2))) v.push_back(x);
    } else if (is_group(e)) {
        return operands_to_convert(e.op(0));
    } else if (is_a<function>(e)) {
        for (size_t i = 0; i < e.nops(); ++i) v.push_back(e.op(i));
    }
    return v;
}

}  // namespace

// Post-order with an explicit stack (a chain of lets is as deep as it is long). The memo is a
// cache by address: GiNaC may make an expression share the object of an equal one, so a lookup
// may miss, and the operands' conversions travel on the stack instead.
Scaled Dag::from_ginac(const ex &root)
{
    struct Frame {
        ex e;
        exvector operands;
        std::vector<Scaled> converted;  // of operands[0 .. converted.size())
    };
    auto cached = [&](const ex &e) { return memo_.find(&GiNaC::ex_to<GiNaC::basic>(e)); };
    if (cached(root) != memo_.end()) return cached(root)->second.second;
    std::vector<Frame> stack;
    stack.push_back({root, operands_to_convert(root), {}});
    while (true) {
        Frame &f = stack.back();
        if (f.converted.size() < f.operands.size()) {
            const ex kid = f.operands[f.converted.size()];
            auto it = cached(kid);
            if (it != memo_.end())
                f.converted.push_back(it->second.second);
            else
                stack.push_back({kid, operands_to_convert(kid), {}});  // f is invalid from here
            continue;
        }
        const Scaled s = convert(f.e, f.converted);
        memo_.emplace(&GiNaC::ex_to<GiNaC::basic>(f.e), std::make_pair(f.e, s));
        stack.pop_back();
        if (stack.empty()) return s;
        stack.back().converted.push_back(s);
    }
}

// is_exactly_a (a type_info comparison) where GiNaC has no subclasses: is_a is a dynamic_cast,
// which walks the class hierarchy (a fifth of the conversion's instructions, 3-link pendulum).
Scaled Dag::convert(const ex &e, const std::vector<Scaled> &operands)
{
    if (is_exactly_a<numeric>(e)) {
        const numeric &n = ex_to<numeric>(e);
        if (!n.is_real()) throw std::runtime_error("complex number in an expression");
        return {n.to_double(), kOne};
    }
    // A part without symbols is one number, its exact value rounded once: in double, its
    // operations could cancel (1 - cos(1e-10) would be 0) or meet a pole (tan(pi/2 - 1e-300)).
    if (!operands.empty() && std::all_of(operands.begin(), operands.end(), [](const Scaled &s) { return s.node == kOne; }))
        if (double value; constant_as_double(e, &value)) return {value, kOne};
    if (is_exactly_a<add>(e) || is_group(e)) {
        std::vector<Scaled> terms;
        terms = operands;
        return make_add(terms, is_group(e));
    }
    if (is_exactly_a<mul>(e)) {
        double c = 1;
        std::vector<std::pair<int, int>> factors;
        for (size_t i = 0; i < e.nops(); ++i) {
            const ex f = e.op(i);
            const int k = is_exactly_a<power>(f) && is_multiplicity(f.op(1)) ? ex_to<numeric>(f.op(1)).to_int() : 1;
            const Scaled &s = operands[i];
            c *= std::pow(s.c, k);
            factors.push_back({s.node, k});
        }
        return make_mul(c, factors);
    }
    if (is_exactly_a<power>(e)) {
        const ex x = e.op(1);
        const Scaled base = operands[0];
        if (is_multiplicity(x)) {
            int k = ex_to<numeric>(x).to_int();
            return make_mul(std::pow(base.c, k), {{base.node, k}});
        }
        if (x.is_equal(numeric(1, 2)) || x.is_equal(numeric(-1, 2))) {
            int root = call(Builtin::sqrt, {node_of(base)});
            return make_mul(1, {{root, x.is_equal(numeric(1, 2)) ? 1 : -1}});
        }
        return {1, call(Builtin::pow, {node_of(base), node_of(operands[1])})};
    }
    if (is_a<symbol>(e)) {
        auto b = binding_.find(e);
        if (b == binding_.end())
            throw std::runtime_error("internal error: symbol '" + ex_to<symbol>(e).get_name() + "' has no C binding");
        return {1, var(b->second)};
    }
    if (is_a<constant>(e)) return {ex_to<numeric>(e.evalf()).to_double(), kOne};
    if (is_a<function>(e)) {
        // GiNaC writes abs(x)^2 as x*conjugate(x); every value of a model is real
        if (is_ex_the_function(e, conjugate_function)) return operands[0];
        const BuiltinFunction *f = builtin_of(e);
        if (f == nullptr || f->c_name.empty())
            throw std::runtime_error("function '" + ex_to<function>(e).get_name() + "' cannot be emitted as C");
        std::vector<int> args;
        for (const Scaled &a : operands) args.push_back(node_of(a));
        return {1, call(f->id, args)};
    }
    throw std::runtime_error("expression of type " + std::string(GiNaC::ex_to<GiNaC::basic>(e).class_name()) + " cannot be emitted as C");
}

int Dag::variable(const symbol &s)
{
    auto b = binding_.find(s);
    if (b == binding_.end()) throw std::runtime_error("internal error: symbol '" + s.get_name() + "' has no C binding");
    return var(b->second);
}

Scaled Dag::product(const Scaled &a, const Scaled &b)
{
    return make_mul(a.c * b.c, {{a.node, 1}, {b.node, 1}});
}

Scaled Dag::derivative(const Scaled &s, int v)
{
    if (s.c == 0 || s.node == kOne) return {0, kOne};
    uint64_t key = (static_cast<uint64_t>(s.node) << 32) | static_cast<uint32_t>(v);
    auto it = derivative_memo_.find(key);
    Scaled d;
    if (it != derivative_memo_.end()) {
        d = it->second;
    } else {
        auto key_of = [v](int id) { return (static_cast<uint64_t>(id) << 32) | static_cast<uint32_t>(v); };
        auto done = [&](int id) { return derivative_memo_.count(key_of(id)) > 0; };
        auto descend = [&](int id, size_t) {  // derive() reads no derivative of a piecewise constant's argument
            const Node &n = at(id);
            return !(n.op == NodeOp::Call && has_zero_derivative(builtin(n.fn)));
        };
        post_order(*this, s.node, done, descend, [&](int id) { derivative_memo_.emplace(key_of(id), derive(id, v)); });
        d = derivative_memo_.at(key);
    }
    return {d.c * s.c, d.node};
}

long Dag::operation_count(const std::vector<Scaled> &roots) const
{
    if (counted_.size() < nodes_.size()) counted_.resize(nodes_.size(), 0);
    if (++count_epoch_ == 0) {  // wrapped: no mark may look current
        std::fill(counted_.begin(), counted_.end(), 0);
        count_epoch_ = 1;
    }
    std::vector<int> stack;
    long ops = 0;
    for (const Scaled &r : roots) {
        if (r.node != kOne && r.c != 1 && r.c != -1) ++ops;
        stack.push_back(r.node);
    }
    while (!stack.empty()) {
        const int id = stack.back();
        stack.pop_back();
        if (counted_[static_cast<size_t>(id)] == count_epoch_) continue;
        counted_[static_cast<size_t>(id)] = count_epoch_;
        const Node &n = at(id);
        if (n.op == NodeOp::Add) {
            ops += static_cast<long>(n.kids.size()) - 1 + (n.num != 0 ? 1 : 0);
            for (double c : n.coefs) ops += (c != 1 && c != -1) ? 1 : 0;
        } else if (n.op == NodeOp::Mul) {
            long factors = 0;
            for (int e : n.exps) factors += e > 0 ? e : -e;
            ops += factors - 1 + ((n.num != 1 && n.num != -1) ? 1 : 0);
        } else if (n.op == NodeOp::Call) {
            ++ops;
        }
        for (int kid : n.kids) stack.push_back(kid);
    }
    return ops;
}

Scaled Dag::with_zero(const Scaled &s, const std::vector<int> &vars, std::unordered_map<int, Scaled> &memo, bool fold_calls)
{
    if (s.c == 0 || s.node == kOne) return s;
    auto done = [&](int id) { return memo.count(id) > 0; };
    auto all = [](int, size_t) { return true; };
    post_order(*this, s.node, done, all, [&](int id) { memo.emplace(id, zeroed(id, vars, memo, fold_calls)); });
    const Scaled r = memo.at(s.node);
    return {s.c * r.c, r.node};
}

// with_zero of one node whose operands are in memo
Scaled Dag::zeroed(int id, const std::vector<int> &vars, std::unordered_map<int, Scaled> &memo, bool fold_calls)
{
    const Node &n = at(id);  // stays valid while nodes are added (NodeChunks)
    auto kid = [&](size_t i) { return memo.at(n.kids[i]); };
    if (n.op == NodeOp::Var) return std::find(vars.begin(), vars.end(), id) != vars.end() ? Scaled{0, kOne} : Scaled{1, id};
    if (n.op == NodeOp::Add) {
        std::vector<Scaled> terms{{n.num, kOne}};
        for (size_t i = 0; i < n.kids.size(); ++i) {
            Scaled k = kid(i);
            if (k.c != 0) terms.push_back({k.c * n.coefs[i], k.node});
        }
        return make_add(terms, n.group);
    }
    if (n.op == NodeOp::Mul) {
        double c = n.num;
        std::vector<std::pair<int, int>> factors;
        for (size_t i = 0; i < n.kids.size() && c != 0; ++i) {
            Scaled k = kid(i);
            if (k.c == 0 && n.exps[i] < 0) throw std::runtime_error("internal error: division by a variable set to zero");
            c *= std::pow(k.c, n.exps[i]);
            factors.push_back({k.node, n.exps[i]});
        }
        return c == 0 ? Scaled{0, kOne} : make_mul(c, factors);
    }
    if (n.op == NodeOp::Call) {
        std::vector<int> args;
        GiNaC::exvector numbers;
        for (size_t i = 0; i < n.kids.size(); ++i) {
            const Scaled k = kid(i);
            args.push_back(node_of(k));
            const bool integer = k.node == kOne && std::fabs(k.c) < 1e15 && std::floor(k.c) == k.c;
            if (integer) numbers.push_back(GiNaC::numeric(static_cast<long>(k.c)));
        }
        if (fold_calls && numbers.size() == n.kids.size()) {
            const GiNaC::ex v = builtin(n.fn).build(numbers);
            if (GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_rational())
                return {GiNaC::ex_to<GiNaC::numeric>(v).to_double(), kOne};
        }
        return {1, call(n.fn, args)};
    }
    return {1, id};
}

Scaled Dag::derive(int id, int v)
{
    const Node &n = at(id);  // stays valid while nodes are added (NodeChunks)
    const Scaled zero{0, kOne};
    switch (n.op) {
    case NodeOp::Num: return zero;
    case NodeOp::Var: {
        if (id == v) return {1, kOne};
        auto rule = leaf_rules_.find(id);
        return rule == leaf_rules_.end() ? zero : rule->second(v);
    }
    case NodeOp::Add: {
        std::vector<Scaled> terms;
        for (size_t i = 0; i < n.kids.size(); ++i) {
            Scaled dk = derivative({n.coefs[i], n.kids[i]}, v);
            if (dk.c != 0) terms.push_back(dk);
        }
        return make_add(terms);
    }
    case NodeOp::Mul: {
        std::vector<Scaled> terms;
        for (size_t i = 0; i < n.kids.size(); ++i) {
            Scaled dk = derivative({1, n.kids[i]}, v);
            if (dk.c == 0) continue;
            std::vector<std::pair<int, int>> factors;
            for (size_t j = 0; j < n.kids.size(); ++j) factors.push_back({n.kids[j], n.exps[j] - (i == j ? 1 : 0)});
            factors.push_back({dk.node, 1});
            terms.push_back(make_mul(n.num * n.exps[i] * dk.c, factors));
        }
        return make_add(terms);
    }
    case NodeOp::Call: {
        const BuiltinFunction &f = builtin(n.fn);
        if (has_zero_derivative(f)) return zero;
        std::vector<Scaled> derivatives;
        bool constant = true;
        for (int k : n.kids) {
            derivatives.push_back(derivative({1, k}, v));
            constant = constant && derivatives.back().c == 0;
        }
        if (constant) return zero;
        return instantiate(derivative_formula(f), n.kids, derivatives);
    }
    }
    throw std::runtime_error("internal error: unknown node");
}

// The DAG's operations for the table's formulas: a product of two operands is product(), a
// power or a call takes the standalone node of its operands.
Scaled Dag::instantiate(const Formula &f, const std::vector<int> &args, const std::vector<Scaled> &derivatives)
{
    auto operand = [&](size_t i) { return instantiate(f.operands[i], args, derivatives); };
    switch (f.kind) {
    case Formula::Kind::Arg: return {1, args[static_cast<size_t>(f.index)]};
    case Formula::Kind::Derivative: return derivatives[static_cast<size_t>(f.index)];
    case Formula::Kind::Number: return {static_cast<double>(f.num) / static_cast<double>(f.den), kOne};
    case Formula::Kind::Power: return make_mul(1, {{node_of(operand(0)), f.index}});
    case Formula::Kind::Sum: {
        std::vector<Scaled> terms;
        for (size_t i = 0; i < f.operands.size(); ++i) terms.push_back(operand(i));
        return make_add(terms);
    }
    case Formula::Kind::Product: {
        Scaled p = operand(0);
        for (size_t i = 1; i < f.operands.size(); ++i) p = product(p, operand(i));
        return p;
    }
    case Formula::Kind::Call: {
        std::vector<int> call_args;
        for (size_t i = 0; i < f.operands.size(); ++i) call_args.push_back(node_of(operand(i)));
        return {1, call(f.fn, call_args)};
    }
    }
    throw std::runtime_error("internal error: unknown formula");
}

}  // namespace eomgen
