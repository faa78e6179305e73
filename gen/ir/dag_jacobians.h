// dag_jacobians.h - the Jacobians the emitted C needs, differentiated on the canonical DAG.
//
// Differentiating there keeps every shared subexpression shared (GiNaC re-flattens and
// re-sorts each intermediate sum), so the Jacobian of an n-link chain stays proportional to
// n times its right-hand side instead of growing with the expanded size.
#ifndef EOMGEN_DAG_JACOBIANS_H
#define EOMGEN_DAG_JACOBIANS_H

#include <string>
#include <vector>

#include "ir/dag.h"

namespace eomgen {

// out[i*vars + j] = d exprs[i] / d vars[j], as assignments to array[i*vars + j].
std::vector<Assignment> dag_jacobian(Dag &dag, const std::vector<Scaled> &exprs, const std::vector<int> &vars,
                                     const std::string &array);

// For M udot = f with x = [q; u]: the n x nx bracket of d udot/dx = M^-1 (df/dx - d(M a)/dx | a
// fixed), G[i*nx + j] = d residual_i / dx_j, where residual = f - M a with the accelerations a as
// variables and nx = q.size() + speeds.size(); only column `column` of G when it is >= 0.
std::vector<Assignment> state_bracket(Dag &dag, const std::vector<Scaled> &residual, const std::vector<int> &q,
                                      const std::vector<int> &speeds, const std::string &array, int column = -1);

// f_i - sum_k M_ik a_k on the DAG.
std::vector<Scaled> residual_of(Dag &dag, const std::vector<Scaled> &M, const std::vector<Scaled> &f, const std::vector<int> &a);

}  // namespace eomgen

#endif
