#include "emit/articulated_loops.h"

#include <bitset>
#include <functional>
#include <map>
#include <unordered_set>

#include "emit/c_printer.h"

namespace eomgen {

using namespace spatial;

namespace {

using Pattern = std::bitset<12>;  // the entries of a slot that can be nonzero

// Var nodes for C text the loops read as it is (array elements, locals): the DAG interns a Var
// by its text, so one symbol rebound to each text in turn serves them all.
class Names {
public:
    explicit Names(Dag &dag) : dag_(dag) {}
    Scaled operator()(const std::string &text)
    {
        auto it = memo_.find(text);
        if (it == memo_.end()) {
            dag_.bind(symbol_, text);
            it = memo_.emplace(text, dag_.variable(symbol_)).first;
        }
        return {1, it->second};
    }

private:
    Dag &dag_;
    GiNaC::symbol symbol_{"eom_loop_leaf"};
    std::map<std::string, int> memo_;
};

// Slots of the scratch array: the lowest free one is taken first.
class Slots {
public:
    int take()
    {
        if (free_.empty()) return count_++;
        const int s = *free_.begin();
        free_.erase(free_.begin());
        return s;
    }
    void give(int s) { free_.insert(s); }
    int count() const { return count_; }

private:
    std::set<int> free_;
    int count_ = 0;
};

struct Chunk {
    std::string code;
    long operations;
    long temporaries;
    bool loop;
};

struct Input {
    std::string local, element;
};

std::string indented(const std::string &code)
{
    std::string out;
    size_t start = 0;
    while (start < code.size()) {
        const size_t end = code.find('\n', start);
        const size_t stop = end == std::string::npos ? code.size() : end + 1;
        out += "    " + code.substr(start, stop - start);
        start = stop;
    }
    return out;
}

Pattern nonzero(const V6 &v, size_t first = 0)
{
    Pattern p;
    for (size_t k = 0; k < 6; ++k) p[first + k] = !Algebra::zero(v[k]);
    return p;
}

class LoopEmitter {
public:
    LoopEmitter(EmissionDag &e, const ArticulatedDynamics &aba, const ArticulatedJacobian &jac, size_t nq, const PrintContext &ctx)
        : e_(e), al_(e.dag), names_(e.dag), links_(jac.factored), sh_(jac.shared), ctx_(ctx), nq_(nq), nx_(e.x.size())
    {
        const size_t nl = links_.size();
        children_.resize(nl), need_.assign(nl, false), ancestors_.resize(nl), last_reader_.assign(nl, -1), readers_.assign(nl, 0);
        for (size_t r = 0; r < nl; ++r)
            if (links_[r].parent >= 0) children_[static_cast<size_t>(links_[r].parent)].push_back(static_cast<int>(r));
        for (size_t r = nl; r-- > 0;) {
            const int p = links_[r].parent;
            if (p >= 0 && (links_[r].coord >= 0 || need_[r])) need_[static_cast<size_t>(p)] = true;
        }
        for (size_t r = 0; r < nl; ++r) {
            const int p = links_[r].parent;
            if (p < 0) continue;
            const ArticulatedLink &lp = links_[static_cast<size_t>(p)];
            ancestors_[r] = ancestors_[static_cast<size_t>(p)];
            if (lp.coord >= 0) ancestors_[r].insert(lp.coord);
            if (links_[r].coord >= 0 || need_[r]) last_reader_[static_cast<size_t>(p)] = static_cast<int>(r), ++readers_[static_cast<size_t>(p)];
        }
        std::function<void(int)> visit = [&](int r) {
            preorder_.push_back(r);
            for (int k : children_[static_cast<size_t>(r)]) visit(k);
        };
        for (size_t r = 0; r < nl; ++r)
            if (links_[r].parent < 0) visit(static_cast<int>(r));
        for (size_t j = 0; j < nx_; ++j) deps_.push_back(own_dependence(e.dag, aba, e.x[j]));
    }

    JacobianLoops run(long max_operations)
    {
        chunks_.push_back({"    for (c = " + std::to_string(nq_ * nx_) + "; c < " + std::to_string(nx_ * nx_) + "; ++c) J[c] = " +
                               ctx_.literal(0.0) + ";\n",
                           0, 0, true});
        transport();
        for (size_t r = 0; r < links_.size(); ++r) own_rows(r);
        inward();
        outward();
        JacobianLoops out;
        out.scratch = scratch_;
        out.executed = executed_;
        out.helpers = helpers_;
        bool loop = false;
        long temps = 0;
        std::string code;
        long ops = 0;
        auto flush = [&] {
            if (code.empty()) return;
            out.pieces.push_back((loop ? "    int c;\n" : "") + code);
            out.piece_operations.push_back(ops);
            out.temporaries = std::max(out.temporaries, temps);
            code.clear(), ops = 0, temps = 0, loop = false;
        };
        for (const Chunk &ch : chunks_) {
            if (ops > 0 && ops + ch.operations > max_operations) flush();
            code += ch.code, ops += ch.operations, out.operations += ch.operations;
            temps = std::max(temps, ch.temporaries), loop = loop || ch.loop;
        }
        flush();
        return out;
    }

private:
    EmissionDag &e_;
    Algebra al_;
    Names names_;
    const std::vector<ArticulatedLink> &links_;
    const std::vector<JacobianLink> &sh_;
    const PrintContext &ctx_;
    size_t nq_, nx_;
    std::vector<std::vector<int>> children_;
    std::vector<bool> need_;                // a proper descendant has a joint: the link's vectors are read below
    std::vector<std::set<int>> ancestors_;  // the coordinates of the proper ancestors' joints
    std::vector<int> last_reader_;          // the last child (in order) that reads the link's vectors
    std::vector<int> readers_;              // the children that read them
    std::vector<int> preorder_;
    std::vector<BracketColumn> deps_;  // per state column, the loads' and tau's own dependence
    std::vector<Chunk> chunks_;
    long executed_ = 0, scratch_ = 0;
    std::set<std::string> helpers_;

    size_t row(size_t r) const { return (nq_ + static_cast<size_t>(links_[r].coord)) * nx_; }
    static std::string at(const std::string &array, size_t base, const std::string &column)
    {
        return array + "[" + (base == 0 ? column : std::to_string(base) + " + " + column) + "]";
    }
    static std::string at(const std::string &array, size_t index) { return array + "[" + std::to_string(index) + "]"; }
    // entry k of a slot of `stride` entries
    size_t base(int slot, size_t stride, size_t k) const { return (static_cast<size_t>(slot) * stride + k) * nx_; }
    void used(const Slots &s, size_t stride) { scratch_ = std::max(scratch_, static_cast<long>(s.count() * stride * nx_)); }

    // the locals of a slot's entries in pattern, read from it in the loop
    V6 locals(const std::string &stem, int slot, size_t stride, const Pattern &pattern, size_t first, std::vector<Input> &in)
    {
        V6 v = zero6();
        for (size_t k = 0; k < 6; ++k) {
            if (!pattern[first + k]) continue;
            const std::string local = stem + std::to_string(first + k);
            in.push_back({local, at("s", base(slot, stride, first + k), "c")});
            v[k] = names_(local);
        }
        return v;
    }

    SectionedBody print(const std::vector<Assignment> &outputs)
    {
        SectionedBody b = print_function_sections(e_.dag, {outputs}, ctx_);
        helpers_.insert(b.helpers.begin(), b.helpers.end());
        return b;
    }

    // for (c = c0; c < c1; ++c) the outputs, from the inputs read into locals first (only the
    // locals the outputs read)
    void loop(size_t c0, size_t c1, const std::vector<Input> &in, const std::vector<Assignment> &outputs)
    {
        std::vector<Assignment> kept;  // an entry the loop leaves as it is is not written back
        for (const Assignment &o : outputs) {
            bool same = false;
            for (const Input &i : in) same = same || (i.element == o.lhs && o.value.c == 1 && o.value.node == names_(i.local).node);
            if (!same) kept.push_back(o);
        }
        if (c0 >= c1 || kept.empty()) return;
        const SectionedBody b = print(kept);
        std::unordered_set<int> reached;
        std::vector<int> stack;
        for (const Assignment &o : kept)
            if (o.value.c != 0) stack.push_back(o.value.node);
        while (!stack.empty()) {
            const int n = stack.back();
            stack.pop_back();
            if (!reached.insert(n).second) continue;
            for (int k : e_.dag.at(n).kids) stack.push_back(k);
        }
        std::string code = "    for (c = " + std::to_string(c0) + "; c < " + std::to_string(c1) + "; ++c) {\n";
        for (const Input &i : in)
            if (reached.count(names_(i.local).node)) code += "        const " + ctx_.type() + " " + i.local + " = " + i.element + ";\n";
        code += indented(b.code[0]) + "    }\n";
        chunks_.push_back({code, b.operations, b.temporaries, true});
        executed_ += b.operations * static_cast<long>(c1 - c0);
    }

    // straight-line statements, in a block of their own where they declare temporaries
    void block(const std::vector<Assignment> &outputs)
    {
        if (outputs.empty()) return;
        const SectionedBody b = print(outputs);
        const std::string code = b.temporaries > 0 ? "    {\n" + indented(b.code[0]) + "    }\n" : b.code[0];
        chunks_.push_back({code, b.operations, b.temporaries, false});
        executed_ += b.operations;
    }

    // The vectors a link's loop starts from in an outward pass (count of them, 6 entries each, in
    // slots of 6 count): its parent's, read from the parent's slot, or held as expressions by a
    // parent without a joint that only this child reads (no loop of its own: fused).
    struct Source {
        int slot = -1;      // the slot its locals read, -1: none (the vectors are zero)
        bool last = false;  // this reader is the slot's last
        std::vector<Input> in;
        std::array<V6, 2> v{zero6(), zero6()};
    };
    Source source(size_t r, const std::vector<Source> &held, const std::vector<int> &slot, const std::vector<Pattern> &pattern,
                  size_t count)
    {
        const int p = links_[r].parent;
        if (p < 0) return {};
        const size_t q = static_cast<size_t>(p);
        if (fused_out(q)) return held[q];
        Source s;
        if (slot[q] < 0) return s;
        s.slot = slot[q], s.last = last_reader_[q] == static_cast<int>(r);
        for (size_t k = 0; k < count; ++k) s.v[k] = locals("v", slot[q], 6 * count, pattern[q], 6 * k, s.in);
        return s;
    }
    // what an outward pass keeps per link: the free slots, each link's slot (-1: none), the
    // entries of it that can be nonzero, and what a fused link hands to its one reader
    struct OutwardPass {
        explicit OutwardPass(size_t links) : slot(links, -1), pattern(links), held(links) {}
        Slots slots;
        std::vector<int> slot;
        std::vector<Pattern> pattern;
        std::vector<Source> held;
    };
    bool fused_out(size_t r) const { return links_[r].coord < 0 && readers_[r] == 1; }
    // the slot link r writes in an outward pass: its source's where it is the last reader
    int outward_slot(const Source &s, Slots &slots) { return s.last && s.slot >= 0 ? s.slot : slots.take(); }
    void release(const Source &s, int kept, Slots &slots)
    {
        if (s.last && s.slot >= 0 && kept != s.slot) slots.give(s.slot);
    }

    // 1. P and W of the ancestors' columns into each link's frame, and the joint forces of their
    // dot products (see the header)
    void transport()
    {
        OutwardPass pass(links_.size());
        auto &[slots, slot, pattern, held] = pass;
        for (int ri : preorder_) {
            const size_t r = static_cast<size_t>(ri);
            const ArticulatedLink &l = links_[r];
            const JacobianLink &s = sh_[r];
            Source src = source(r, held, slot, pattern, 2);
            const bool reads = src.slot >= 0, stores = need_[r] && (reads || l.coord >= 0);
            const V6 P = al_.times(s.X, src.v[0]), W = al_.times(s.X, src.v[1]);
            if (fused_out(r)) {
                held[r] = src, held[r].v = {P, W};
                continue;
            }
            if (!reads && !stores) continue;
            if (stores) {
                pattern[r] = nonzero(P) | nonzero(W, 6);
                if (l.coord >= 0)
                    for (size_t kind = 0; kind < 2; ++kind) pattern[r] |= nonzero(s.P[kind]) | nonzero(s.W[kind], 6);
                slot[r] = outward_slot(src, slots);
            }
            if (reads) {
                for (size_t kind = 0; kind < 2; ++kind) {
                    std::vector<Assignment> outputs;
                    if (l.coord >= 0) {
                        const Scaled g = kind == 1 ? al_.sub(al_.mul({2, Dag::kOne}, al_.dot(s.Y, W)), al_.dot(s.Z, P))
                                                   : al_.add(al_.dot(s.Y, P), al_.dot(s.Z, W));
                        outputs.push_back({at("J", row(r), "c"), g});
                    }
                    for (size_t k = 0; k < 12 && stores; ++k)
                        if (pattern[r][k]) outputs.push_back({at("s", base(slot[r], 12, k), "c"), k < 6 ? P[k] : W[k - 6]});
                    // one loop per run of consecutive coordinates
                    const std::set<int> &a = ancestors_[r];
                    for (auto it = a.begin(); it != a.end();) {
                        const size_t c0 = static_cast<size_t>(*it);
                        size_t c1 = c0 + 1;
                        for (++it; it != a.end() && static_cast<size_t>(*it) == c1; ++it) ++c1;
                        loop(kind * nq_ + c0, kind * nq_ + c1, src.in, outputs);
                    }
                }
                release(src, slot[r], slots);
            }
            if (stores && l.coord >= 0) {  // the joint's own columns start here
                std::vector<Assignment> start;
                for (size_t kind = 0; kind < 2; ++kind) {
                    const size_t column = kind * nq_ + static_cast<size_t>(l.coord);
                    for (size_t k = 0; k < 12; ++k)
                        if (pattern[r][k]) start.push_back({at("s", base(slot[r], 12, k) + column), k < 6 ? s.P[kind][k] : s.W[kind][k - 6]});
                }
                block(start);
            }
        }
        used(slots, 12);
    }

    // the joint forces' own dependence on the state (tau's DAG derivatives), added to row r
    void own_rows(size_t r)
    {
        if (links_[r].coord < 0) return;
        std::vector<Assignment> adds;
        for (size_t j = 0; j < nx_; ++j) {
            const Scaled &d = deps_[j].b[static_cast<size_t>(links_[r].coord)];
            if (!Algebra::zero(d)) adds.push_back({at("J", row(r) + j), al_.add(names_(at("J", row(r) + j)), d)});
        }
        block(adds);
    }

    // 2. the solve's inward pass over all columns
    void inward()
    {
        const size_t nl = links_.size();
        std::vector<Pattern> pattern(nl), contribution(nl);
        std::vector<bool> active(nl, false), fused(nl, false);
        std::vector<int> contributors(nl, 0);
        for (size_t o = nl; o-- > 0;) {  // the entries that can be nonzero, children first
            const size_t r = static_cast<size_t>(preorder_[o]);
            const ArticulatedLink &l = links_[r];
            Pattern own;
            for (size_t j = 0; j < nx_; ++j) own |= nonzero(deps_[j].phi[r]);
            if (l.coord >= 0) own |= nonzero(sh_[r].load[0]) | nonzero(sh_[r].load[1]);
            // a link without a joint or loads that one child reaches passes that child's force on
            // in the child's loop
            fused[r] = l.coord < 0 && own.none() && contributors[r] == 1 && l.parent >= 0;
            pattern[r] |= own;
            active[r] = l.coord >= 0 || pattern[r].any();
            if (!active[r] || l.parent < 0) continue;
            Pattern v = pattern[r];
            if (l.coord >= 0) v |= nonzero(l.Ud);
            for (size_t i = 0; i < 6; ++i)
                for (size_t k = 0; k < 6; ++k) contribution[r][i] = contribution[r][i] || (v[k] && !Algebra::zero(l.X[k * 6 + i]));
            pattern[static_cast<size_t>(l.parent)] |= contribution[r];
            if (contribution[r].any()) ++contributors[static_cast<size_t>(l.parent)];
        }
        Slots slots;
        std::vector<int> slot(nl, -1);
        for (size_t o = nl; o-- > 0;) {
            const size_t r = static_cast<size_t>(preorder_[o]);
            const ArticulatedLink &l = links_[r];
            if (!active[r] || fused[r]) continue;
            if (pattern[r].any()) {
                if (slot[r] < 0) {  // no child has written it
                    slot[r] = slots.take();
                    std::vector<Assignment> zeros;
                    for (size_t k = 0; k < 6; ++k)
                        if (pattern[r][k]) zeros.push_back({at("s", base(slot[r], 6, k), "c"), kZero});
                    loop(0, nx_, {}, zeros);
                }
                std::vector<Assignment> loads;  // the link's loads in each column
                for (size_t j = 0; j < nx_; ++j)
                    for (size_t k = 0; k < 6; ++k) {
                        Scaled add = deps_[j].phi[r][k];
                        if (l.coord >= 0 && (j == static_cast<size_t>(l.coord) || j == nq_ + static_cast<size_t>(l.coord)))
                            add = al_.add(add, sh_[r].load[j < nq_ ? 0 : 1][k]);
                        const std::string name = at("s", base(slot[r], 6, k) + j);
                        if (!Algebra::zero(add)) loads.push_back({name, al_.add(names_(name), add)});
                    }
                block(loads);
            }
            std::vector<Input> in;
            std::vector<Assignment> outputs;
            V6 v = slot[r] >= 0 ? locals("v", slot[r], 6, pattern[r], 0, in) : zero6();
            if (l.coord >= 0) {
                in.push_back({"g", at("J", row(r), "c")});
                const Scaled u = al_.sub(names_("g"), al_.dot(l.S, v));
                outputs.push_back({at("J", row(r), "c"), u});
                v = al_.add(v, al_.scale(l.Ud, u));
            }
            int target = l.parent;  // the link the force reaches, past the fused ones
            V6 f = contribution[r].any() ? al_.times(l.X, v, true) : zero6();
            for (; target >= 0 && fused[static_cast<size_t>(target)]; target = links_[static_cast<size_t>(target)].parent)
                f = al_.times(links_[static_cast<size_t>(target)].X, f, true);
            const size_t p = static_cast<size_t>(target);
            if (target >= 0 && contribution[r].any()) {
                if (slot[p] < 0) {  // the first child to reach the parent writes all its entries
                    slot[p] = slot[r] >= 0 ? slot[r] : slots.take();
                    for (size_t k = 0; k < 6; ++k)
                        if (pattern[p][k]) outputs.push_back({at("s", base(slot[p], 6, k), "c"), f[k]});
                } else {
                    const V6 w = locals("w", slot[p], 6, nonzero(f), 0, in);
                    for (size_t k = 0; k < 6; ++k)
                        if (!Algebra::zero(f[k])) outputs.push_back({at("s", base(slot[p], 6, k), "c"), al_.add(w[k], f[k])});
                }
            }
            loop(0, nx_, in, outputs);
            if (slot[r] >= 0 && (target < 0 || slot[p] != slot[r])) slots.give(slot[r]);
        }
        used(slots, 6);
    }

    // 3. the solve's outward pass over all columns, z into J
    void outward()
    {
        OutwardPass pass(links_.size());
        auto &[slots, slot, pattern, held] = pass;
        for (int ri : preorder_) {
            const size_t r = static_cast<size_t>(ri);
            const ArticulatedLink &l = links_[r];
            Source src = source(r, held, slot, pattern, 1);
            V6 a = al_.times(l.X, src.v[0]);
            if (fused_out(r)) {
                held[r] = src, held[r].v[0] = a;
                continue;
            }
            std::vector<Input> in = src.in;
            std::vector<Assignment> outputs;
            if (l.coord >= 0) {
                in.push_back({"g", at("J", row(r), "c")});
                const Scaled z = al_.sub(al_.mul(names_("g"), l.Dinv), al_.dot(l.Ud, a));
                outputs.push_back({at("J", row(r), "c"), z});
                a = al_.add(a, al_.scale(l.S, z));
            }
            pattern[r] = need_[r] ? nonzero(a) : Pattern();
            if (pattern[r].any()) {
                slot[r] = outward_slot(src, slots);
                for (size_t k = 0; k < 6; ++k)
                    if (pattern[r][k]) outputs.push_back({at("s", base(slot[r], 6, k), "c"), a[k]});
            }
            loop(0, nx_, in, outputs);
            release(src, slot[r], slots);
        }
        used(slots, 6);
    }
};

}  // namespace

JacobianLoops articulated_jacobian_loops(EmissionDag &e, const ArticulatedDynamics &aba, const ArticulatedJacobian &jac, size_t nq,
                                         const PrintContext &ctx, long max_operations)
{
    return LoopEmitter(e, aba, jac, nq, ctx).run(max_operations);
}

}  // namespace eomgen
