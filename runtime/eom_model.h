/* eom_model.h - the descriptor through which the runtime drives any generated model.
 *
 * Every generated model m emits `const eom_model m_model`. The runtime never sees the typed
 * m_params struct: it passes an opaque parameter block whose size is params_size and whose
 * fields (all eom_real, the real type of eom_config.h) sit at param_offsets[i]. Functions return
 * EOM_OK or one of the codes below; nothing in generated or runtime code aborts.
 */
#ifndef EOM_MODEL_H
#define EOM_MODEL_H

#include <stddef.h>

#include "eom_config.h"

/* Return codes shared by generated functions and the runtime. Zero is success. */
enum {
    EOM_OK = 0,
    EOM_ERR_NONFINITE = 1,      /* a generated function produced NaN or Inf */
    EOM_ERR_SINGULAR_MASS = 2,  /* mass matrix not positive definite at this state */
    EOM_ERR_BAD_ARGUMENT = 3,   /* NULL pointer, bad size, unknown name; m_normalize: nothing to restore (det <= 0, q = 0, NaN) */
    EOM_ERR_NO_FUNCTION = 4,    /* the model does not provide the requested function */
    EOM_ERR_STEP_UNDERFLOW = 5, /* adaptive step size fell below the minimum */
    EOM_ERR_NEWTON = 6,         /* implicit stage equations did not converge */
    EOM_ERR_MAX_STEPS = 7,      /* step budget exhausted before the end time */
    EOM_ERR_IO = 8,             /* writing output failed */
    EOM_ERR_NO_MEMORY = 9,      /* caller-supplied workspace too small (runtime never mallocs in a step) */
    EOM_ERR_SINGULAR_KINEMATICS = 10 /* a numerically solved kinematic block is singular at this state */
};

/* A numerically solved block B of the kinematics (kinematic_solve, docs/language.md) counts as
 * singular when a pivot of its Gauss-Jordan elimination with partial pivoting is at most this
 * times the largest absolute row sum of B: the generated functions then return
 * EOM_ERR_SINGULAR_KINEMATICS. The generator refuses a model whose block is singular by this
 * measure at the initial state. */
#define EOM_KINEMATIC_PIVOT 1e-10

/* All generated functions share these shapes; p points at the model's m_params struct. */
typedef int (*eom_rhs_fn)(eom_real t, const eom_real *x, const eom_real *u, const void *p, eom_real *xdot);
typedef int (*eom_jac_fn)(eom_real t, const eom_real *x, const eom_real *u, const void *p, eom_real *J);
typedef int (*eom_out_fn)(eom_real t, const eom_real *x, const eom_real *u, const void *p, eom_real *y);
typedef void (*eom_defaults_fn)(void *p);
typedef int (*eom_energy_fn)(eom_real t, const eom_real *x, const eom_real *u, const void *p, eom_real *T, eom_real *U);
typedef int (*eom_mass_forcing_fn)(eom_real t, const eom_real *x, const eom_real *u, const void *p, eom_real *M, eom_real *f);
typedef int (*eom_normalize_fn)(eom_real *x);
typedef int (*eom_linearization_fn)(eom_real t, const void *p, eom_real *A, eom_real *B);

typedef struct eom_model {
    const char *name;
    const char *description;
    int nx, nu, np, ny;          /* states, inputs, parameters, outputs */
    int nq;                      /* > 0 for second-order models: x = [q; qdot], nx == 2*nq (0 when the speeds are not the rates) */
    size_t params_size;          /* sizeof(m_params) */
    const size_t *param_offsets; /* byte offset of parameter i inside m_params (np entries) */
    const eom_real *x0;          /* default initial state (nx entries) */
    const eom_real *u0;          /* nominal inputs (nu entries; NULL when nu == 0) */
    const char *const *state_names;
    const char *const *input_names;
    const char *const *param_names;
    const char *const *output_names;
    eom_defaults_fn default_params;
    eom_rhs_fn rhs;              /* xdot = f(t, x, u, p) */
    eom_jac_fn jac_x;            /* nx*nx row-major, J[i*nx+j] = d xdot_i / d x_j (generated models always have it; NULL in hand-written descriptors without one) */
    eom_jac_fn jac_u;            /* nx*nu row-major; NULL if absent */
    eom_out_fn outputs;          /* ny outputs; NULL when ny == 0 */
    /* Mechanical models only (0 / NULL for explicit ODE models): */
    int npoints;                 /* named points: particles, body centres of mass, `point`s */
    const char *const *point_names;
    const int *point_parents;    /* the point each hangs from along its frame chain: an index, -1 the base frame's origin, -2 none */
    eom_out_fn positions;        /* 3*npoints: x, y, z of each named point in the base frame (inertial unless the model moves its base) */
    eom_energy_fn energy;        /* kinetic energy T and potential energy U (gravity included) */
    eom_mass_forcing_fn mass_forcing; /* M (nspeeds*nspeeds row-major, symmetric) and f with M udot = f */
    /* x = [q; u]: ncoords coordinates, then nspeeds independent generalized speeds (Kane's method
     * with speed lines: any speeds; otherwise the coordinate rates, and nq == ncoords). */
    int ncoords, nspeeds;
    eom_out_fn kinematic;        /* the kinematic differential equations: qdot (ncoords entries) */
    int ndependent;              /* speeds eliminated by motion constraints */
    const char *const *dependent_names;
    eom_out_fn dependent_speeds; /* their values (ndependent entries) at x; NULL when ndependent == 0 */
    eom_normalize_fn normalize;  /* puts orientation states (`orientation` lines) back on their manifold in x, in place; NULL when the model has none */
    eom_linearization_fn linearization; /* A (nx*nx) and B (nx*nu) at the model's operating point (`operating_point` line) as functions of t and p; NULL when the model has none */
    /* Units as written in the model ([m/s], docs/language.md), "" where a line has none; a
     * coordinate's rate has the coordinate's unit per s. NULL where the list is empty. */
    const char *const *state_units;
    const char *const *input_units;
    const char *const *param_units;
    const char *const *output_units;
    const char *energy_unit;     /* "J" when every parameter and state is in coherent SI units, else "" */
    const char *length_unit;     /* "m" under the same condition (positions), else "" */
    /* Rigid bodies (mechanical models; 0 / NULL otherwise), for drawing them: */
    int nbodies;
    const char *const *body_names;
    eom_out_fn body_poses;       /* EOM_BODY_POSE_ENTRIES per body: centre of mass (3), rotation of its axes to the base frame (9, row-major), mass, inertia about the centre of mass in its axes (I11, I22, I33, I12, I13, I23) */
    /* Joints, the origins of the frames where a moving rotation acts (mechanical models; 0 / NULL
     * when a model has none), for drawing them: */
    int njoints;
    const char *const *joint_names;
    const int *joint_parents;    /* the joint each hangs from: an index (smaller than its own), -1 fixed in the base frame, -2 free (a moving translation between) */
    const int *point_joints;     /* npoints: the joint each named point hangs from, -1 when point_parents says */
    eom_out_fn joint_origins;    /* 3*njoints: x, y, z of each joint in the base frame */
} eom_model;

/* Values per body of eom_model.body_poses. */
#define EOM_BODY_POSE_ENTRIES 19

/* Registry of every model generated from models.def (emitted as generated/eom_models.c). */
extern const eom_model *const eom_all_models[];
extern const int eom_all_models_count;

#endif
