// dag.h - the generator's own canonical expression DAG, between GiNaC and the C printer.
//
// GiNaC orders terms by hashes seeded from addresses, so its printed form changes from process to
// process. Here every node is hash-consed under a hash computed from names and values only, sums
// and products keep their operands sorted by that hash, and sums are normalized (first coefficient
// 1 when the others are exact integer multiples of it, else only positive; the factor moves to the
// parent). Equal expressions therefore become the same node, in
// the same order, in every run: the basis of both deterministic output and CSE.
#ifndef EOMGEN_DAG_H
#define EOMGEN_DAG_H

#include <ginac/ginac.h>

#include "symbolic/builtin_functions.h"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace eomgen {

enum class NodeOp { Num, Var, Add, Mul, Call };

struct Node {
    NodeOp op;
    double num = 0;             // Num: the value; Add: constant term; Mul: numeric coefficient
    std::string name;           // Var: its C spelling
    Builtin fn = Builtin::sin;  // Call: the function (hashed by its C name)
    std::vector<int> kids;      // operands, sorted for Add and Mul
    std::vector<double> coefs;  // Add: coefficient of each operand
    std::vector<int> exps;      // Mul: integer exponent of each operand (never 0)
    bool group = false;         // Add: a sum the user grouped (eom_group), kept as one operand
    uint64_t hash = 0;
};

// c * node; node == Dag::kOne means the plain constant c.
struct Scaled {
    double c;
    int node;
};

class Dag;

// The nodes of a Dag, in chunks that never move: a reference to a node stays valid while the DAG
// grows (derivatives read a node while they add others), and growing copies no node.
class NodeChunks {
public:
    const Node &operator[](size_t i) const { return chunks_[i >> kShift][i & kMask]; }
    size_t size() const { return size_; }
    void push_back(Node &&n)
    {
        if ((size_ & kMask) == 0) chunks_.emplace_back(new Node[kChunk]);
        chunks_.back()[size_ & kMask] = std::move(n);
        ++size_;
    }

private:
    static constexpr size_t kShift = 12, kChunk = size_t{1} << kShift, kMask = kChunk - 1;
    std::vector<std::unique_ptr<Node[]>> chunks_;
    size_t size_ = 0;
};

// Calls visit(id) once for every node under root (root included) that done(id) does not exclude,
// each after the operands below it that descend(id, i) lets it go into (the i-th operand of id).
// An explicit stack: expressions can be thousands of nodes deep. visit may add nodes to the DAG.
template <class Done, class Descend, class Visit>
void post_order(const Dag &dag, int root, Done done, Descend descend, Visit visit);

class Dag {
public:
    static constexpr int kOne = 0;

    Dag();
    // Maps a GiNaC symbol to its C spelling (x[0], p->m, t, ...). Unmapped symbols are an error.
    void bind(const GiNaC::symbol &s, const std::string &c_text);
    Scaled from_ginac(const GiNaC::ex &e);
    int node_of(Scaled s);  // a standalone node for c * node

    // Building and differentiating directly on the DAG (for the large Jacobians, where GiNaC's
    // re-canonicalization of every intermediate sum costs more than the derivative itself).
    int variable(const GiNaC::symbol &s);  // the Var node of a bound symbol
    Scaled sum(const std::vector<Scaled> &terms) { return make_add(terms, false); }
    Scaled product(const Scaled &a, const Scaled &b);
    Scaled raised(int node, int exponent) { return make_mul(1, {{node, exponent}}); }
    // c * prod node^exponent, as one product (the same node as multiplying the powers in turn)
    Scaled monomial(double c, std::vector<std::pair<int, int>> factors) { return make_mul(c, std::move(factors)); }
    Scaled apply(Builtin fn, const std::vector<int> &args) { return {1, call(fn, args)}; }
    // d/d(variable node) of s, memoized per (node, variable).
    Scaled derivative(const Scaled &s, int var);
    // Makes the Var node `leaf` a value that depends on other variables (an entry of an inverse
    // block, W = B^-1): its derivative by a variable node is rule(var) (e.g. -W (dB/dvar) W).
    void set_leaf_derivative(int leaf, std::function<Scaled(int var)> rule) { leaf_rules_[leaf] = std::move(rule); }
    // s with the given variable nodes set to zero (one memo per call: pass the same map for a
    // family of expressions that share nodes). With fold_calls, a call whose arguments become
    // integers is replaced by its value where GiNaC evaluates it to a rational number (cos(0) = 1).
    Scaled with_zero(const Scaled &s, const std::vector<int> &vars, std::unordered_map<int, Scaled> &memo,
                     bool fold_calls = false);

    // Arithmetic operations to evaluate all of roots with every node computed once (what CSE
    // prints, up to how the printer spells signs and powers): a cheap estimate for choosing
    // between equivalent spellings before printing any.
    long operation_count(const std::vector<Scaled> &roots) const;

    const Node &at(int id) const { return nodes_[static_cast<size_t>(id)]; }
    size_t size() const { return nodes_.size(); }

private:
    // The id of the node equal to n, or of n itself, moved in as a new node.
    int intern(Node &n);
    // Sums and products are built in this node, whose vectors keep their capacity: most of them
    // already exist, and finding one then allocates nothing.
    Node &cleared_scratch();
    int var(const std::string &c_text);
    int num(double v);
    int call(Builtin fn, std::vector<int> args);
    Scaled make_add(std::vector<Scaled> terms, bool group = false);
    Scaled make_mul(double c, std::vector<std::pair<int, int>> factors);
    // from_ginac of e, given the conversions of its operands (operands_to_convert in dag.cpp)
    Scaled convert(const GiNaC::ex &e, const std::vector<Scaled> &operands);
    Scaled derive(int node, int var);             // the derivatives of its operands are memoized
    // a derivative formula of the function table, with the operands and their derivatives
    Scaled instantiate(const Formula &f, const std::vector<int> &args, const std::vector<Scaled> &derivatives);
    Scaled zeroed(int node, const std::vector<int> &vars, std::unordered_map<int, Scaled> &memo, bool fold_calls);
    bool less(int a, int b) const;  // canonical operand order

    NodeChunks nodes_;
    Node scratch_;
    // nodes by hash: the latest node of each hash, and for every node the one before it of the
    // same hash (-1: none), so that interning allocates no bucket per node
    std::unordered_map<uint64_t, int> first_with_hash_;
    std::vector<int> next_with_hash_;
    std::map<std::string, int> vars_;
    std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> binding_;  // symbol -> C text
    std::unordered_map<const GiNaC::basic *, std::pair<GiNaC::ex, Scaled>> memo_;
    std::unordered_map<uint64_t, Scaled> derivative_memo_;  // key: node << 32 | var
    std::unordered_map<int, std::function<Scaled(int)>> leaf_rules_;
    // operation_count's marks, counted_[id] == count_epoch_ for a node counted in this call: a
    // call costs the nodes it reaches, not the DAG's size (jac_x's pieces count one column each)
    mutable std::vector<uint32_t> counted_;
    mutable uint32_t count_epoch_ = 0;
};

template <class Done, class Descend, class Visit>
void post_order(const Dag &dag, int root, Done done, Descend descend, Visit visit)
{
    if (done(root)) return;
    std::vector<std::pair<int, size_t>> stack{{root, 0}};  // node, next operand
    while (!stack.empty()) {
        const int id = stack.back().first;
        const size_t i = stack.back().second;
        if (i < dag.at(id).kids.size()) {
            ++stack.back().second;
            const int kid = dag.at(id).kids[i];
            if (descend(id, i) && !done(kid)) stack.push_back({kid, 0});
            continue;
        }
        stack.pop_back();
        if (!done(id)) visit(id);
    }
}

// One output of an emitted function: an array element or variable and its value on the DAG.
struct Assignment {
    std::string lhs;  // e.g. "xdot[2]"
    Scaled value;
};

}  // namespace eomgen

#endif
