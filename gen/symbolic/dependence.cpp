#include "symbolic/dependence.h"

namespace eomgen {

Dependence::Dependence(const std::vector<GiNaC::ex> &symbols) : symbols_(symbols.begin(), symbols.end()) {}

bool Dependence::in(const GiNaC::ex &e)
{
    if (GiNaC::is_a<GiNaC::symbol>(e)) return symbols_.count(e) > 0;
    if (e.nops() == 0) return false;
    const GiNaC::basic *node = &GiNaC::ex_to<GiNaC::basic>(e);
    auto it = seen_.find(node);
    if (it != seen_.end()) return it->second.second;
    bool found = false;
    for (size_t i = 0; i < e.nops() && !found; ++i) found = in(e.op(i));
    seen_.emplace(node, std::make_pair(e, found));
    return found;
}

bool depends_on_any(const GiNaC::ex &e, const std::vector<GiNaC::ex> &symbols) { return Dependence(symbols).in(e); }

}  // namespace eomgen
