// dependence.h - whether an expression contains any of a set of symbols, visiting each shared
// subexpression once. GiNaC's ex::has walks the expression as a tree; the products of a chain of
// frames share their entries level by level, so that walk is exponential in the chain's length
// (a 10-link 3-D pendulum's frames took seconds per speed).
#ifndef EOMGEN_DEPENDENCE_H
#define EOMGEN_DEPENDENCE_H

#include <ginac/ginac.h>

#include <unordered_map>
#include <vector>

namespace eomgen {

class Dependence {
public:
    explicit Dependence(const std::vector<GiNaC::ex> &symbols);
    bool in(const GiNaC::ex &e);  // e contains one of the symbols

private:
    GiNaC::exset symbols_;
    // by node address, with the node kept alive: op(i) of a sum or product may build a new node
    // (2*x of 2*x + y), whose address would otherwise be reused by the next one
    std::unordered_map<const GiNaC::basic *, std::pair<GiNaC::ex, bool>> seen_;
};

// The same for one use.
bool depends_on_any(const GiNaC::ex &e, const std::vector<GiNaC::ex> &symbols);

}  // namespace eomgen

#endif
