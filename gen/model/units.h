// units.h - what the model stage derives from the units written on declarations (`[m/s]`,
// docs/language.md): the unit of a coordinate's rate, and the energy and length units of a
// mechanical model whose every quantity is in coherent SI units.
#ifndef EOMGEN_UNITS_H
#define EOMGEN_UNITS_H

#include <string>

#include "model/ode_model.h"

namespace eomgen {

// The unit of d/dt of a quantity in `unit` (time in seconds): "" stays "", a dimensionless
// "-" or "1" gives "1/s", anything else `unit/s` (the unit grammar reads left to right).
std::string rate_unit(const std::string &unit);

// True when every name in `unit` is a coherent SI unit (the base units and the named derived
// units, no prefixes: m, kg, s, rad, N, J, ...); "-" and "1" count as SI; "" does not.
bool is_coherent_si(const std::string &unit);

// True when every parameter and state of m carries a unit and all are coherent SI: then lengths
// are in m and energies in J.
bool all_coherent_si(const SystemInterface &m);

}  // namespace eomgen

#endif
