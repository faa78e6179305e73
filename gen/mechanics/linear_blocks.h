// linear_blocks.h - square linear systems in the unknowns of the kinematics, solved block by block.
//
// The speed lines (u = Y qdot + z, unknowns the coordinate rates) and the motion constraints
// (unknowns the dependent speeds) are such systems. Their pattern of nonzero coefficients is put
// in block-triangular form (Dulmage-Mendelsohn: a perfect matching of rows to unknowns, then the
// strongly connected components of the dependence among the matched unknowns, in the order that
// solves each block after the blocks it uses). Each block is then solved by one of:
//   1x1        division;
//   2x2, 3x3   cofactors (x = -adj(B) r / det B), unless the model says kinematic_solve = numeric;
//   larger     numerically: W = B^-1 as opaque symbols (symbolic/inverse_blocks.h), x = -W r,
//              W computed at run time by a pivoted elimination (emit/).
// A block is irreducible after the decomposition, so no block larger than 1x1 is triangular.
#ifndef EOMGEN_LINEAR_BLOCKS_H
#define EOMGEN_LINEAR_BLOCKS_H

#include <ginac/ginac.h>

#include <vector>

#include "model/mech_model.h"

namespace eomgen {

struct LinearSolution {
    std::vector<GiNaC::ex> x;  // one per unknown
    int nonlinear = -1;        // the first row that is not linear in `linear_in`
    // The coefficients are singular at the initial state (or the pattern admits no perfect
    // matching, or there are more or fewer rows than unknowns).
    bool singular = false;
};

// The model's initial state for the `initial` of solve_linear: coordinates at their initial
// values, parameters and inputs at their defaults, t = 0.
GiNaC::exmap initial_state(const MechModel &m);

// rows[r] = sum_j Y_rj x_j + z_r = 0, solved for x. Y_rj = d rows[r]/d x_j must be free of
// `linear_in` (else `nonlinear`); `initial` gives the values at which a pivot (1x1), a determinant
// (cofactors) or the block (numeric, pivot at most 1e-10 of its largest row sum) must not vanish.
LinearSolution solve_linear(const std::vector<GiNaC::ex> &rows, const std::vector<GiNaC::symbol> &x,
                            const std::vector<GiNaC::symbol> &linear_in, const GiNaC::exmap &initial, KinematicSolve mode);

// e expanded with every sin^n (n >= 2) reduced by sin^2 = 1 - cos^2, where its expansion is
// bounded (at most 20000 terms, estimated); else e. Finds the coefficients that products of
// rotations leave zero or 1 only by sin^2 + cos^2 = 1.
GiNaC::ex reduced_if_small(const GiNaC::ex &e);

}  // namespace eomgen

#endif
