// erk_kernels.h - `eomgen erk-kernels [--tableaus FILE] [-o DIR]`: prints the runtime's
// constant-coefficient step kernels (DIR/eom_erk_kernels.c and .h, default runtime/) for every
// explicit tableau of runtime/tableaus.txt that has an embedded solution.
//
// Why: on small models the stage sums, not the model, are most of an explicit step. Read from a
// table, every coefficient is a load and every zero of A is a multiply-add; printed from the exact
// coefficients, zeros vanish, differences such as b - bhat are rounded once from exact values, and
// the compiler sees constants. The tableau stays data: the kernels are printed from the file, and a
// test fails when the committed kernels differ from what the file gives.
#ifndef EOMGEN_ERK_KERNELS_H
#define EOMGEN_ERK_KERNELS_H

// argv[0] is the subcommand's name. Returns 0 on success, 2 on bad usage or an I/O error, 1 when
// the tableau file cannot be read or parsed.
int eomgen_erk_kernels_command(int argc, char **argv);

#endif
