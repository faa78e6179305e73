// skeleton.cpp - the parent of every named point along its frame chain (skeleton.h).
#include "model/skeleton.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace eomgen {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

// Positions are compared numerically, at two samples of every symbol of the model: expanding the
// difference of two positions symbolically multiplies out the chain's rotations, whose expansion
// doubles with every link (a 15-link chain took a minute). Two points coincide when they agree at
// both samples to 1e-9 relative; positions along chains are products of the same factors, so
// coincident ones agree to rounding.
using Vec = std::array<double, 3>;
using Mat = std::array<double, 9>;

class Sampler {
public:
    Sampler(const MechModel &m, unsigned seed)
    {
        unsigned long state = 0x9e3779b97f4a7c15ul * (seed + 1);
        auto next = [&] {
            state = state * 6364136223846793005ul + 1442695040888963407ul;
            return 0.3 + static_cast<double>(state >> 11) / 9007199254740992.0;  // in [0.3, 1.3)
        };
        values_[m.time] = next();
        for (const auto *list : {&m.states, &m.inputs, &m.params})
            for (const auto &v : *list) values_[v.sym] = next();
        for (const auto &q : m.coords) values_[q.sym] = next();
    }
    // false when e has a symbol the sample does not give
    bool value(const ex &e, double &out) const
    {
        const ex v = e.subs(values_).evalf();
        if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) return false;
        out = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
        return true;
    }

private:
    GiNaC::exmap values_;
};

// The origins of the chain's prefixes, in inertial coordinates: the inertial origin first when the
// chain starts with a rotation (a joint fixed there), then the origin after each translation; and
// the position of `offset` in the chain's frame, last. Empty when a value is not numeric.
std::vector<Vec> joints(const Sampler &s, const PointRef &p)
{
    std::vector<Vec> out;
    if (!p.chain.empty() && p.chain.front().rotation) out.push_back({0, 0, 0});
    Mat R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    Vec o = {0, 0, 0};
    auto moved = [&](const matrix &offset, Vec &to) {
        double d[3];
        for (unsigned c = 0; c < 3; ++c)
            if (!s.value(offset(c, 0), d[c])) return false;
        for (unsigned r = 0; r < 3; ++r) to[r] = o[r] + R[3 * r] * d[0] + R[3 * r + 1] * d[1] + R[3 * r + 2] * d[2];
        return true;
    };
    for (const Factor &f : p.chain) {
        if (f.rotation) {
            Mat F, next{};
            for (unsigned k = 0; k < 9; ++k)
                if (!s.value(f.R(k / 3, k % 3), F[k])) return {};
            for (unsigned r = 0; r < 3; ++r)
                for (unsigned c = 0; c < 3; ++c)
                    for (unsigned k = 0; k < 3; ++k) next[3 * r + c] += R[3 * r + k] * F[3 * k + c];
            R = next;
        } else {
            if (!moved(f.offset, o)) return {};
            out.push_back(o);
        }
    }
    Vec at;
    if (!moved(p.offset, at)) return {};
    out.push_back(at);
    return out;
}

bool same(const Vec &a, const Vec &b)
{
    double scale = 1;
    for (unsigned c = 0; c < 3; ++c) scale = std::max({scale, std::fabs(a[c]), std::fabs(b[c])});
    for (unsigned c = 0; c < 3; ++c)
        if (std::fabs(a[c] - b[c]) > 1e-9 * scale) return false;
    return true;
}

// per sample, per point: its joints, then its own position
using Walks = std::vector<std::vector<std::vector<Vec>>>;

bool coincide(const Walks &w, size_t k, size_t j, size_t other)  // joint j of point k and point other
{
    for (const auto &sample : w)
        if (!same(sample[k][j], sample[other].back())) return false;
    return true;
}

bool at_origin(const Walks &w, size_t k, size_t j)
{
    for (const auto &sample : w)
        if (!same(sample[k][j], {0, 0, 0})) return false;
    return true;
}

int parent_of(const MechModel &m, const Walks &w, size_t k)
{
    const size_t n_joints = w[0][k].size() - 1;
    for (size_t j = n_joints; j-- > 0;) {
        if (coincide(w, k, j, k)) continue;
        int found = -1;
        for (size_t q = 0; q < m.points.size() && found < 0; ++q)
            if (q != k && coincide(w, k, j, q)) found = static_cast<int>(q);
        if (found >= 0) return found;
        if (at_origin(w, k, j)) return SKELETON_ORIGIN;
    }
    return SKELETON_NONE;
}

}  // namespace

std::vector<int> point_parents(const MechModel &m)
{
    Walks walks;
    for (unsigned seed = 0; seed < 2; ++seed) {
        const Sampler sample(m, seed);
        walks.emplace_back();
        for (const auto &p : m.points) {
            walks.back().push_back(joints(sample, p.at));
            if (walks.back().back().empty()) return std::vector<int>(m.points.size(), SKELETON_NONE);
        }
    }
    std::vector<int> parents;
    for (size_t k = 0; k < m.points.size(); ++k) parents.push_back(parent_of(m, walks, k));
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
