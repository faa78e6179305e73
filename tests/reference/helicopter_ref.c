/* helicopter_ref.c - hand-written reference model of the Quanser 3-DOF helicopter (exam 2015,
 * problem 3). Independent of the generator: transcribed by hand from the printed positions r_f,
 * r_b, r_c and the rotor forces, with the corrections listed in docs/helicopter.md (the printed y_b
 * has a sign error; the printed tau_lambda is wrong; both are NOT used here).
 *
 * Method (point masses, equivalent to Lagrange's equations): for each mass k with position r_k(q),
 *   v_k = J_k qdot,  J_k = dr_k/dq,   acceleration  a_k = J_k qdd + Jdot_k qdot,
 * so d/dt dL/dqdot - dL/dq = tau becomes
 *   sum_k m_k J_k^T J_k qdd = sum_k J_k^T (F_k + m_k g_vec - m_k Jdot_k qdot),
 * i.e. M = sum m J^T J and f = sum J^T (rotor force + gravity - m * bias acceleration).
 * The generalized rotor forces J^T F reproduce tau_i = sum_k dr_k/dq_i . F_k of the exam.
 */
#include "helicopter_ref.h"

#include <math.h>
#include <stddef.h>

void heli_ref_default_params(heli_ref_params *p)
{
    p->La = 0.66;
    p->Lh = 0.18;
    p->Lw = 0.47;
    p->m_f = 0.7;
    p->m_b = 0.7;
    p->m_c = 1.9;
    p->g = 9.81;
}

/* Sines and cosines of the three coordinates, computed once. */
typedef struct heli_trig {
    double cl, sl; /* travel lambda */
    double ce, se; /* elevation epsilon */
    double cp, sp; /* pitch p */
} heli_trig;

static heli_trig heli_trig_of(const double *x)
{
    heli_trig c;
    c.cl = cos(x[0]);
    c.sl = sin(x[0]);
    c.ce = cos(x[1]);
    c.se = sin(x[1]);
    c.cp = cos(x[2]);
    c.sp = sin(x[2]);
    return c;
}

/* Kinematics of one point mass: position r, Jacobian J (row-major, J[3*i+j] = d r_i / d q_j) and
 * the velocity-product ("bias") acceleration a = Jdot qdot = d^2 r/dt^2 evaluated at qdd = 0. */
typedef struct heli_point {
    double r[3];
    double J[9];
    double a[3];
} heli_point;

/* Rotor at signed distance h along the pitched x axis (front: h = +Lh, back: h = -Lh).
 * Position from the printed r_f (r_b is r_f with Lh -> -Lh, which is what T_f^d with -Lh gives):
 *   x = h cl cp - h sl se sp - La sl ce
 *   y = h sl cp + h cl se sp + La cl ce
 *   z = -h ce sp + La se                                                                       */
static void heli_rotor_point(const heli_trig *c, double h, double La, const double *qd,
                             heli_point *k)
{
    const double cl = c->cl, sl = c->sl, ce = c->ce, se = c->se, cp = c->cp, sp = c->sp;
    const double ld = qd[0], ed = qd[1], pd = qd[2];

    /* position */
    const double x = h * cl * cp - h * sl * se * sp - La * sl * ce;
    const double y = h * sl * cp + h * cl * se * sp + La * cl * ce;
    const double z = -h * ce * sp + La * se;

    /* first derivatives (columns of J): d/dlambda rotates about z_i: (-y, x, 0) */
    const double x_l = -y, y_l = x, z_l = 0.0;
    const double x_e = -h * sl * ce * sp + La * sl * se;
    const double y_e = h * cl * ce * sp - La * cl * se;
    const double z_e = h * se * sp + La * ce;
    const double x_p = -h * cl * sp - h * sl * se * cp;
    const double y_p = -h * sl * sp + h * cl * se * cp;
    const double z_p = -h * ce * cp;

    /* second derivatives d^2 r / dq_i dq_j (z components of lambda-derivatives vanish) */
    const double x_ll = -x, y_ll = -y;
    const double x_le = -y_e, y_le = x_e;
    const double x_lp = -y_p, y_lp = x_p;
    const double x_ee = h * sl * se * sp + La * sl * ce;
    const double y_ee = -h * cl * se * sp - La * cl * ce;
    const double z_ee = h * ce * sp - La * se;
    const double x_ep = -h * sl * ce * cp;
    const double y_ep = h * cl * ce * cp;
    const double z_ep = h * se * cp;
    const double x_pp = -h * cl * cp + h * sl * se * sp;
    const double y_pp = -h * sl * cp - h * cl * se * sp;
    const double z_pp = h * ce * sp;

    k->r[0] = x;
    k->r[1] = y;
    k->r[2] = z;
    k->J[0] = x_l; k->J[1] = x_e; k->J[2] = x_p;
    k->J[3] = y_l; k->J[4] = y_e; k->J[5] = y_p;
    k->J[6] = z_l; k->J[7] = z_e; k->J[8] = z_p;

    /* a = sum_ij d^2r/dq_i dq_j qd_i qd_j */
    k->a[0] = x_ll * ld * ld + x_ee * ed * ed + x_pp * pd * pd
              + 2.0 * (x_le * ld * ed + x_lp * ld * pd + x_ep * ed * pd);
    k->a[1] = y_ll * ld * ld + y_ee * ed * ed + y_pp * pd * pd
              + 2.0 * (y_le * ld * ed + y_lp * ld * pd + y_ep * ed * pd);
    k->a[2] = z_ee * ed * ed + z_pp * pd * pd + 2.0 * (z_ep * ed * pd);
}

/* Counterweight, from the printed r_c = (Lw sl ce, -Lw cl ce, -Lw se); its Jacobian is the printed
 * J_c (third column zero: the counterweight does not pitch). */
static void heli_counterweight_point(const heli_trig *c, double Lw, const double *qd,
                                     heli_point *k)
{
    const double cl = c->cl, sl = c->sl, ce = c->ce, se = c->se;
    const double ld = qd[0], ed = qd[1];

    /* position */
    const double x = Lw * sl * ce;
    const double y = -Lw * cl * ce;
    const double z = -Lw * se;

    /* printed J_c */
    const double x_l = Lw * cl * ce, x_e = -Lw * sl * se;
    const double y_l = Lw * sl * ce, y_e = Lw * cl * se;
    const double z_e = -Lw * ce;

    /* second derivatives */
    const double x_ll = -Lw * sl * ce, y_ll = Lw * cl * ce;
    const double x_le = -Lw * cl * se, y_le = -Lw * sl * se;
    const double x_ee = -Lw * sl * ce, y_ee = Lw * cl * ce, z_ee = Lw * se;

    k->r[0] = x;
    k->r[1] = y;
    k->r[2] = z;
    k->J[0] = x_l; k->J[1] = x_e; k->J[2] = 0.0;
    k->J[3] = y_l; k->J[4] = y_e; k->J[5] = 0.0;
    k->J[6] = 0.0; k->J[7] = z_e; k->J[8] = 0.0;

    k->a[0] = x_ll * ld * ld + x_ee * ed * ed + 2.0 * x_le * ld * ed;
    k->a[1] = y_ll * ld * ld + y_ee * ed * ed + 2.0 * y_le * ld * ed;
    k->a[2] = z_ee * ed * ed;
}

/* Rotor thrust direction in the inertial frame: n = R_f^i e_z = R_b^i e_z, the third column of
 * R_z(lambda) R_x(epsilon) R_y(p) (the translations T_c^b, T_f^d do not rotate). */
static void heli_thrust_direction(const heli_trig *c, double n[3])
{
    n[0] = c->cl * c->sp + c->sl * c->se * c->cp;
    n[1] = c->sl * c->sp - c->cl * c->se * c->cp;
    n[2] = c->ce * c->cp;
}

/* All three points at coordinates q = x[0..2] and rates qd. */
static void heli_points(const double *x, const double *qd, const heli_ref_params *p, heli_trig *c,
                        heli_point *pf, heli_point *pb, heli_point *pc)
{
    *c = heli_trig_of(x);
    heli_rotor_point(c, p->Lh, p->La, qd, pf);
    heli_rotor_point(c, -p->Lh, p->La, qd, pb);
    heli_counterweight_point(c, p->Lw, qd, pc);
}

/* M += m J^T J;  f += J^T F  for one point with applied force F (inertial). */
static void heli_accumulate(const heli_point *k, double m, const double F[3], double M[9],
                            double f[3])
{
    int i, j, r;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            double s = 0.0;
            for (r = 0; r < 3; ++r)
                s += k->J[3 * r + i] * k->J[3 * r + j];
            M[3 * i + j] += m * s;
        }
        for (r = 0; r < 3; ++r)
            f[i] += k->J[3 * r + i] * F[r];
    }
}

int heli_ref_mass_forcing(const double *x, const double *u, const heli_ref_params *p, double M[9],
                          double f[3])
{
    heli_trig c;
    heli_point pf, pb, pc;
    double n[3], Ff_vec[3], Fb_vec[3], Fc_vec[3];
    const double F_f = u ? u[0] : 0.0, F_b = u ? u[1] : 0.0;
    int i;

    heli_points(x, x + 3, p, &c, &pf, &pb, &pc);
    heli_thrust_direction(&c, n);

    /* Effective force on each mass: rotor thrust + gravity - m * bias acceleration. */
    for (i = 0; i < 3; ++i) {
        const double grav = (i == 2) ? -p->g : 0.0;
        Ff_vec[i] = F_f * n[i] + p->m_f * (grav - pf.a[i]);
        Fb_vec[i] = F_b * n[i] + p->m_b * (grav - pb.a[i]);
        Fc_vec[i] = p->m_c * (grav - pc.a[i]);
    }

    for (i = 0; i < 9; ++i)
        M[i] = 0.0;
    for (i = 0; i < 3; ++i)
        f[i] = 0.0;
    heli_accumulate(&pf, p->m_f, Ff_vec, M, f);
    heli_accumulate(&pb, p->m_b, Fb_vec, M, f);
    heli_accumulate(&pc, p->m_c, Fc_vec, M, f);
    return HELI_REF_OK;
}

int heli_ref_rhs(double t, const double *x, const double *u, const heli_ref_params *p, double *xdot)
{
    double M[9], f[3];
    double L11, L21, L31, L22, L32, L33, d1, d2, d3, y1, y2, y3, qdd[3];
    double scale;
    (void)t;

    heli_ref_mass_forcing(x, u, p, M, f);

    /* Cholesky M = L L^T (M is symmetric positive semidefinite). A pivot below 1e-12 of the
     * largest diagonal entry (or NaN) is reported as a singular mass matrix. */
    scale = fmax(M[0], fmax(M[4], M[8]));
    d1 = M[0];
    if (!(d1 > 1e-12 * scale))
        return HELI_REF_ERR_SINGULAR_MASS;
    L11 = sqrt(d1);
    L21 = M[3] / L11;
    L31 = M[6] / L11;
    d2 = M[4] - L21 * L21;
    if (!(d2 > 1e-12 * scale))
        return HELI_REF_ERR_SINGULAR_MASS;
    L22 = sqrt(d2);
    L32 = (M[7] - L31 * L21) / L22;
    d3 = M[8] - L31 * L31 - L32 * L32;
    if (!(d3 > 1e-12 * scale))
        return HELI_REF_ERR_SINGULAR_MASS;
    L33 = sqrt(d3);

    /* forward (L y = f) and back (L^T qdd = y) substitution */
    y1 = f[0] / L11;
    y2 = (f[1] - L21 * y1) / L22;
    y3 = (f[2] - L31 * y1 - L32 * y2) / L33;
    qdd[2] = y3 / L33;
    qdd[1] = (y2 - L32 * qdd[2]) / L22;
    qdd[0] = (y1 - L21 * qdd[1] - L31 * qdd[2]) / L11;

    xdot[0] = x[3];
    xdot[1] = x[4];
    xdot[2] = x[5];
    xdot[3] = qdd[0];
    xdot[4] = qdd[1];
    xdot[5] = qdd[2];
    return HELI_REF_OK;
}

double heli_ref_energy(const double *x, const heli_ref_params *p)
{
    heli_trig c;
    heli_point pt[3];
    const double m[3] = { p->m_f, p->m_b, p->m_c };
    const double *qd = x + 3;
    double T = 0.0, U = 0.0;
    int k, i;

    heli_points(x, qd, p, &c, &pt[0], &pt[1], &pt[2]);
    for (k = 0; k < 3; ++k) {
        /* v = J qdot */
        double v2 = 0.0;
        for (i = 0; i < 3; ++i) {
            const double v = pt[k].J[3 * i] * qd[0] + pt[k].J[3 * i + 1] * qd[1]
                             + pt[k].J[3 * i + 2] * qd[2];
            v2 += v * v;
        }
        T += 0.5 * m[k] * v2;
        U += m[k] * p->g * pt[k].r[2];
    }
    return T + U;
}

void heli_ref_positions(const double *x, const heli_ref_params *p, double r_f[3], double r_b[3],
                        double r_c[3])
{
    heli_trig c;
    heli_point pf, pb, pc;
    const double no_rates[3] = { 0.0, 0.0, 0.0 }; /* positions read only q = x[0..2] */
    int i;
    heli_points(x, no_rates, p, &c, &pf, &pb, &pc);
    for (i = 0; i < 3; ++i) {
        r_f[i] = pf.r[i];
        r_b[i] = pb.r[i];
        r_c[i] = pc.r[i];
    }
}
