/* aba_handwritten.h - hand-written forward dynamics of the n-link pendulums of scripts/nlink.sh,
 * the references of bench/aba_timing.c (bench/aba.md): Featherstone's articulated-body algorithm
 * (ABA, O(n)) and the composite-rigid-body algorithm with a Cholesky solve (CRBA, O(n^3)), written
 * for speed as a C programmer would for one fixed model: fixed-size arrays, the number of links
 * ABH_N a compile-time constant (-DABH_N=10), joint axes and the point masses exploited, no
 * allocation. Not generated code and not part of the project's runtime.
 *
 * The models (scripts/nlink.sh): link i is a massless rod of length l_i from joint i to a point
 * mass m_i, where joint i + 1 sits; gravity g.
 *   planar (aba_planar.c, in ground coordinates: no transforms between bodies): joint i a
 *     rotation q_i about z, the rod along the link's -y, gravity along -y; n coordinates.
 *   3-D (aba_3d.c, in body coordinates): joint i a rotation a_i about the link's x, then b_i about the new y (a
 *     universal joint), the rod along the link's -z, gravity along -z; 2n coordinates, ordered
 *     a_1, b_1, a_2, b_2, ... as the emitted code orders them.
 * Every function takes the coordinates q and their rates qd (NQ entries each) and writes the
 * accelerations qdd (NQ entries), with no joint torques.
 */
#ifndef ABA_HANDWRITTEN_H
#define ABA_HANDWRITTEN_H

#include <math.h>

#include "eom_bench_cholesky.h"

#ifndef ABH_N
#error "define ABH_N, the number of links (e.g. -DABH_N=10)"
#endif

/* The arithmetic: double, or long double with -DABH_LONG_DOUBLE, which names the functions
 * <name>_ld and leaves out the CRBA: the ABA in long double is aba_timing.c's reference for the
 * agreement check (bench/aba.md). */
#ifdef ABH_LONG_DOUBLE
typedef long double abh_real;
#define ABH_FN(name) name##_ld
#define ABH_SIN sinl
#define ABH_COS cosl
#else
typedef double abh_real;
#define ABH_FN(name) name
#define ABH_SIN sin
#define ABH_COS cos
#endif

/* The model's parameters, copied once from the emitted model's parameter struct. */
typedef struct abh_params {
    double g;
    double m[ABH_N];
    double l[ABH_N];
} abh_params;

enum { ABH_NQ_PLANAR = ABH_N, ABH_NQ_3D = 2 * ABH_N };

void abh_planar_aba(const double *q, const double *qd, const abh_params *p, double *qdd);
void abh_planar_crba(const double *q, const double *qd, const abh_params *p, double *qdd);
void abh_3d_aba(const double *q, const double *qd, const abh_params *p, double *qdd);
void abh_3d_crba(const double *q, const double *qd, const abh_params *p, double *qdd);
void abh_planar_aba_ld(const long double *q, const long double *qd, const abh_params *p, long double *qdd);
void abh_3d_aba_ld(const long double *q, const long double *qd, const abh_params *p, long double *qdd);

#endif
