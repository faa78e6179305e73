// skeleton.cpp - the parent of every named point along its frame chain (skeleton.h).
#include "model/skeleton.h"

namespace eomgen {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

bool same_position(const matrix &a, const matrix &b)
{
    for (unsigned c = 0; c < 3; ++c)
        if (!(a(c, 0) - b(c, 0)).expand().is_zero()) return false;
    return true;
}

bool is_origin(const matrix &r)
{
    for (unsigned c = 0; c < 3; ++c)
        if (!r(c, 0).expand().is_zero()) return false;
    return true;
}

// The origins of the chain's prefixes, in inertial coordinates: the inertial origin first when the
// chain starts with a rotation (a joint fixed there), then the origin after each translation.
std::vector<matrix> joints(const Chain &chain)
{
    std::vector<matrix> out;
    if (!chain.empty() && chain.front().rotation) out.push_back(matrix(3, 1));
    matrix R = GiNaC::ex_to<matrix>(GiNaC::unit_matrix(3)), o(3, 1);
    for (const Factor &f : chain) {
        if (f.rotation) {
            R = R.mul(f.R);
        } else {
            o = o.add(R.mul(f.offset));
            out.push_back(o);
        }
    }
    return out;
}

int parent_of(const MechModel &m, size_t k)
{
    const NamedPoint &p = m.points[k];
    const std::vector<matrix> js = joints(p.at.chain);
    for (size_t j = js.size(); j-- > 0;) {
        if (same_position(js[j], p.r)) continue;
        int found = -1;
        for (size_t q = 0; q < m.points.size() && found < 0; ++q)
            if (q != k && same_position(m.points[q].r, js[j])) found = static_cast<int>(q);
        if (found >= 0) return found;
        if (is_origin(js[j])) return SKELETON_ORIGIN;
    }
    return SKELETON_NONE;
}

}  // namespace

std::vector<int> point_parents(const MechModel &m)
{
    std::vector<int> parents;
    for (size_t k = 0; k < m.points.size(); ++k) parents.push_back(parent_of(m, k));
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
