// operating_point_shift.h - the model's expressions about its operating point, for the emitted
// <model>_linearization: every state x_i becomes x0_i + x_i and every input u_i becomes u0_i + u_i
// (GiNaC folds sin(pi + q) to -sin(q) there), so that the derivatives by x and u, taken on the DAG
// as jac_x and jac_u take them, are those at the point where x = u = 0.
#ifndef EOMGEN_OPERATING_POINT_SHIFT_H
#define EOMGEN_OPERATING_POINT_SHIFT_H

#include <ginac/ginac.h>

#include <vector>

#include "emit/emission_dag.h"
#include "model/ode_model.h"

namespace eomgen {

// v with x -> x0 + x and u -> u0 + u (m has an operating point).
std::vector<GiNaC::ex> about_operating_point(const SystemInterface &m, const std::vector<GiNaC::ex> &v);

// The assignments at x = u = 0, calls of integers folded where exact (cos(0) = 1). Throws
// SourceError at the operating_point line where an expression divides by zero there or a
// function is at a pole (log(0)).
std::vector<Assignment> at_operating_point(EmissionDag &e, const SystemInterface &m, const std::vector<Assignment> &a);

}  // namespace eomgen

#endif
