// skeleton.cpp - the parent of every named point along its frame chain (skeleton.h).
#include "model/skeleton.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <unordered_map>
#include <utility>
#include <string>

namespace eomgen {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

// The value of an expression at one sample point: every symbol takes a value made from its name
// (the same in every run), and the evaluation is memoized on GiNaC's shared subexpressions. A
// chain's positions are products of n rotations whose entries share their operands: walked as
// trees (evalf, expand) they cost 2^n (a 15-link pendulum took 70 s), memoized n.
class Sample {
public:
    explicit Sample(unsigned k) : k_(k) {}

    // NaN where e holds something this evaluator does not know (then the caller compares exactly)
    double value(const ex &e)
    {
        const GiNaC::basic *key = &GiNaC::ex_to<GiNaC::basic>(e);
        auto it = memo_.find(key);
        if (it != memo_.end()) return it->second.second;
        const double v = compute(e);
        memo_.emplace(key, std::make_pair(e, v));  // e kept alive: its address stays its key
        return v;
    }

private:
    double compute(const ex &e)
    {
        const double nan = std::nan("");
        if (GiNaC::is_a<GiNaC::numeric>(e)) {
            const GiNaC::numeric &n = GiNaC::ex_to<GiNaC::numeric>(e);
            return n.is_real() ? n.to_double() : nan;
        }
        if (GiNaC::is_a<GiNaC::symbol>(e)) {
            const size_t h = std::hash<std::string>{}(GiNaC::ex_to<GiNaC::symbol>(e).get_name());
            return 0.137 + static_cast<double>((h >> (8 * k_)) % 1000) / 731.0;
        }
        if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
            const bool sum = GiNaC::is_a<GiNaC::add>(e);
            double v = sum ? 0.0 : 1.0;
            for (size_t i = 0; i < e.nops(); ++i) v = sum ? v + value(e.op(i)) : v * value(e.op(i));
            return v;
        }
        if (GiNaC::is_a<GiNaC::power>(e)) return std::pow(value(e.op(0)), value(e.op(1)));
        if (GiNaC::is_a<GiNaC::function>(e) && e.nops() == 1) {
            const std::string f = GiNaC::ex_to<GiNaC::function>(e).get_name();
            const double x = value(e.op(0));
            if (f == "sin") return std::sin(x);
            if (f == "cos") return std::cos(x);
            if (f == "tan") return std::tan(x);
            if (f == "exp") return std::exp(x);
            if (f == "log") return std::log(x);
            if (f == "abs") return std::fabs(x);
        }
        return nan;
    }

    unsigned k_;
    std::unordered_map<const GiNaC::basic *, std::pair<ex, double>> memo_;
};

// a == b, decided at two sample points to 1e-9 relative: a coincidence of distinct expressions
// there is a measure-zero event, and a parent taken from one is a wrong line in a drawing, never
// a wrong equation. Where a side does not evaluate (an object Sample does not know), the exact
// comparison by expansion decides. The samples come first: equal expressions evaluate alike,
// and subtracting two positions costs their length (the comparisons of an n-link chain's joints
// are O(n^2)).
bool same_value(const ex &a, const ex &b, Sample *samples)
{
    for (unsigned k = 0; k < 2; ++k) {
        const double va = samples[k].value(a), vb = samples[k].value(b);
        if (!std::isfinite(va) || !std::isfinite(vb)) return (a - b).expand().is_zero();
        if (!(std::fabs(va - vb) <= 1e-9 * std::max({1.0, std::fabs(va), std::fabs(vb)}))) return false;
    }
    return true;
}

bool same_position(const matrix &a, const matrix &b, Sample *samples)
{
    for (unsigned c = 0; c < 3; ++c)
        if (!same_value(a(c, 0), b(c, 0), samples)) return false;
    return true;
}

// The rotation and origin, in inertial coordinates, after every prefix of the chains asked for,
// each multiplied out once: the chains of a model share their prefixes (an n-link chain's n
// frames, its points' chains), and the samples' memo then sees the same expressions again.
class Prefixes {
public:
    struct Frame {
        matrix R, o;
    };
    // after each factor of the chain, in order
    std::vector<const Frame *> of(const Chain &chain)
    {
        std::vector<const Frame *> out;
        std::vector<int> key;
        const Frame *at = &root_;
        for (const Factor &f : chain) {
            key.push_back(f.id);
            auto it = frames_.find(key);
            if (it == frames_.end()) {
                Frame next = *at;
                if (f.rotation)
                    next.R = at->R.mul(f.R);
                else
                    next.o = at->o.add(at->R.mul(f.offset));
                it = frames_.emplace(key, next).first;
            }
            at = &it->second;
            out.push_back(at);
        }
        return out;
    }

    // The origins of the chain's prefixes: the inertial origin first when the chain starts with a
    // rotation (a joint fixed there), then the origin after each translation.
    std::vector<matrix> joints(const Chain &chain)
    {
        std::vector<matrix> out;
        if (!chain.empty() && chain.front().rotation) out.push_back(matrix(3, 1));
        const std::vector<const Frame *> frames = of(chain);
        for (size_t i = 0; i < chain.size(); ++i)
            if (!chain[i].rotation) out.push_back(frames[i]->o);
        return out;
    }

private:
    Frame root_{GiNaC::ex_to<matrix>(GiNaC::unit_matrix(3)), matrix(3, 1)};
    std::map<std::vector<int>, Frame> frames_;
};

int parent_of(const MechModel &m, size_t k, Sample *samples, Prefixes &prefixes)
{
    const NamedPoint &p = m.points[k];
    const std::vector<matrix> js = prefixes.joints(p.at.chain);
    for (size_t j = js.size(); j-- > 0;) {
        if (same_position(js[j], p.r, samples)) continue;
        int found = -1;
        for (size_t q = 0; q < m.points.size() && found < 0; ++q)
            if (q != k && same_position(m.points[q].r, js[j], samples)) found = static_cast<int>(q);
        if (found >= 0) return found;
        if (same_position(js[j], matrix(3, 1), samples)) return SKELETON_ORIGIN;
    }
    return SKELETON_NONE;
}

}  // namespace

std::vector<int> point_parents(const MechModel &m)
{
    std::vector<int> parents;
    Sample samples[2] = {Sample(0), Sample(1)};
    Prefixes prefixes;
    for (size_t k = 0; k < m.points.size(); ++k) parents.push_back(parent_of(m, k, samples, prefixes));
    for (size_t k = 0; k < parents.size(); ++k) {  // cut cycles (coincident points on each other's chains)
        size_t steps = 0;
        for (int at = parents[k]; at >= 0; at = parents[static_cast<size_t>(at)])
            if (++steps > parents.size()) {
                parents[k] = SKELETON_NONE;
                break;
            }
    }
    return parents;
}

}  // namespace eomgen

namespace eomgen {

namespace {

// e depends on something other than the parameters (a coordinate, an input, t): a joint moves.
bool moves(const ex &e, const MechModel &m)
{
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (!GiNaC::is_a<GiNaC::symbol>(*it)) continue;
        bool parameter = false;
        for (const Variable &p : m.params) parameter = parameter || p.sym == *it;
        if (!parameter) return true;
    }
    return false;
}

bool has_cyclic(const matrix &r, const MechModel &m)
{
    for (const CyclicLine &c : m.cyclic)
        for (unsigned i = 0; i < 3; ++i)
            if (r(i, 0).has(c.symbol)) return true;
    return false;
}

class JointFinder {
public:
    JointFinder(const MechModel &m, Joints &out) : m_(m), out_(out), samples_{Sample(0), Sample(1)} {}

    // The joint at position r, or -1.
    int at(const matrix &r)
    {
        for (size_t j = 0; j < out_.joints.size(); ++j)
            if (same_position(out_.joints[j].r, r, samples_)) return static_cast<int>(j);
        return -1;
    }

    // Walks a chain, adding its joints; name names the joint its last moving rotation acts at,
    // where that joint is unnamed. Returns the joint the chain's end hangs from (an index,
    // JOINT_FIXED or JOINT_FREE).
    int walk(const Chain &chain, const std::string &name)
    {
        const std::vector<const Prefixes::Frame *> frames = prefixes_.of(chain);
        int last = JOINT_FIXED, named = -1;
        for (size_t i = 0; i < chain.size(); ++i) {
            const Factor &f = chain[i];
            if (!moving(f)) continue;
            if (!f.rotation) {
                last = JOINT_FREE;
                continue;
            }
            const matrix &o = frames[i]->o;  // a rotation leaves the origin where it was
            if (!has_cyclic(o, m_)) {
                int j = at(o);
                if (j < 0) {
                    j = static_cast<int>(out_.joints.size());
                    out_.joints.push_back({"", o, last});
                }
                last = named = j;
            } else {
                last = JOINT_FREE;
            }
        }
        if (named >= 0 && out_.joints[static_cast<size_t>(named)].name.empty()) out_.joints[static_cast<size_t>(named)].name = name;
        return last;
    }

    // Point k hangs from joint `end` (walk's result for its chain) unless a named point sits on
    // its chain below that joint.
    int point_joint(size_t k, int end)
    {
        if (end < 0) return -1;
        const NamedPoint &p = m_.points[k];
        const std::vector<matrix> js = prefixes_.joints(p.at.chain);
        for (size_t j = js.size(); j-- > 0;) {
            if (same_position(js[j], p.r, samples_)) continue;
            for (size_t q = 0; q < m_.points.size(); ++q)
                if (q != k && same_position(m_.points[q].r, js[j], samples_)) return -1;
            if (same_position(js[j], out_.joints[static_cast<size_t>(end)].r, samples_)) return end;
        }
        return -1;
    }

private:
    // a rotation whose angle moves (or an orientation), a translation whose offset moves; once
    // per factor (the chains share theirs)
    bool moving(const Factor &f)
    {
        auto it = moving_.find(f.id);
        if (it != moving_.end()) return it->second;
        bool moves_ = f.rotation && (f.orientation >= 0 || moves(f.angle, m_));
        if (!f.rotation)
            for (unsigned i = 0; i < 3; ++i) moves_ = moves_ || moves(f.offset(i, 0), m_);
        moving_.emplace(f.id, moves_);
        return moves_;
    }

    const MechModel &m_;
    Joints &out_;
    Sample samples_[2];
    Prefixes prefixes_;
    std::map<int, bool> moving_;
};

}  // namespace

Joints joints_of(const MechModel &m)
{
    Joints out;
    JointFinder finder(m, out);
    for (const NamedFrame &f : m.frames) finder.walk(f.chain, f.name);
    std::vector<int> ends;
    for (const NamedPoint &p : m.points) ends.push_back(finder.walk(p.at.chain, "frame of " + p.name));
    for (size_t j = 0; j < out.joints.size(); ++j)
        if (out.joints[j].name.empty()) out.joints[j].name = "joint " + std::to_string(j);
    for (size_t k = 0; k < m.points.size(); ++k) out.point_joints.push_back(finder.point_joint(k, ends[k]));
    return out;
}

}  // namespace eomgen
