/* test_order_conditions.c - every shipped Runge-Kutta tableau against Butcher's order conditions:
 * for each rooted tree t with at most p nodes, sum_i w_i Phi_i(t) = 1 / gamma(t), where p is the
 * order the tableau claims for its weights w (b, bhat, DOP853's 3rd-order weights), and at least
 * one tree with p + 1 nodes fails (so the claimed order is the order). Vern9's dense output is
 * checked the same way at ten theta: sum_i b_i(theta) Phi_i(t) = theta^|t| / gamma(t) up to
 * |t| = 9, over its 26 stages. The stage orders of the implicit tableaus are checked too. The trees are enumerated here (1205 of them up to 10 nodes), so
 * the test depends on no table of conditions. */
#include "eom_tableau.h"
#include "test_util.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

enum { MAX_NODES = 10, MAX_TREES = 1205, MAX_KIDS = MAX_NODES - 1, MAX_S = 26 };

/* A tree: its order (number of nodes), gamma, and its root's subtrees as indices of smaller
 * trees, in nonincreasing index order (one list per multiset: no tree twice). */
typedef struct tree {
    int order, nkids;
    int kids[MAX_KIDS];
    double gamma;
} tree;

static tree trees[MAX_TREES];
static int ntrees;

/* Appends every tree of `order` nodes whose root's subtrees, beyond the ones in kids[0..nk),
 * have `left` nodes in all and indices at most `max_index`. */
static void grow(int order, int left, int max_index, int *kids, int nk)
{
    int j;
    if (left == 0) {
        tree *t = &trees[ntrees++];
        t->order = order;
        t->nkids = nk;
        t->gamma = (double)order;
        for (j = 0; j < nk; ++j) {
            t->kids[j] = kids[j];
            t->gamma *= trees[kids[j]].gamma;
        }
        return;
    }
    for (j = max_index; j >= 0; --j)
        if (trees[j].order <= left) {
            kids[nk] = j;
            grow(order, left - trees[j].order, j, kids, nk + 1);
        }
}

static void enumerate_trees(void)
{
    int kids[MAX_KIDS], n, first_of_order;
    ntrees = 0;
    for (n = 1; n <= MAX_NODES; ++n) {
        first_of_order = ntrees;
        grow(n, n - 1, first_of_order - 1, kids, 0);
    }
}

/* Phi_i(t) for every tree and stage: the product over the root's subtrees u of (A Phi(u))_i. */
static double phi[MAX_TREES][MAX_S];

static void stage_values(int s, const double *a)
{
    static double aphi[MAX_TREES][MAX_S];
    int k, i, j, m;
    for (k = 0; k < ntrees; ++k) {
        for (i = 0; i < s; ++i) {
            double v = 1.0;
            for (m = 0; m < trees[k].nkids; ++m)
                v *= aphi[trees[k].kids[m]][i];
            phi[k][i] = v;
        }
        for (i = 0; i < s; ++i) {
            double acc = 0.0;
            for (j = 0; j < s; ++j)
                acc += a[i * s + j] * phi[k][j];
            aphi[k][i] = acc;
        }
    }
}

/* The largest residual of sum_i w_i Phi_i(t) - theta^|t| / gamma(t) over trees of `order`
 * nodes, relative to the sum of |w_i Phi_i(t)| (the size of the rounding in the sum). */
static double worst_residual(int s, const double *w, int order, double theta)
{
    double worst = 0.0;
    int k, i;
    for (k = 0; k < ntrees; ++k) {
        double sum = 0.0, scale = 0.0, r;
        if (trees[k].order != order)
            continue;
        for (i = 0; i < s; ++i) {
            sum += w[i] * phi[k][i];
            scale += fabs(w[i] * phi[k][i]);
        }
        r = fabs(sum - pow(theta, (double)order) / trees[k].gamma) / (scale > 1.0 ? scale : 1.0);
        worst = r > worst ? r : worst;
    }
    return worst;
}

/* The weights w satisfy every condition up to order p (rounding tolerance tol) and fail one of
 * order p + 1 by far more. */
static void check_order(const char *what, int s, const double *w, int p, double tol)
{
    double worst = 0.0, next;
    int q;
    for (q = 1; q <= p; ++q) {
        double r = worst_residual(s, w, q, 1.0);
        worst = r > worst ? r : worst;
    }
    next = p < MAX_NODES ? worst_residual(s, w, p + 1, 1.0) : 1.0;
    CHECK(worst < tol, "%s: an order-%d condition fails by %.2e", what, p, worst);
    CHECK(next > 1e3 * tol, "%s: the order-%d conditions hold too (%.2e): order is not %d", what,
          p + 1, next, p);
    printf("%-22s order %d: worst residual %.1e; order %d: %.1e\n", what, p, worst, p + 1, next);
}

/* A Verner pair's dense output: stages, then `extras` extra stages (rows of `slots` entries over
 * all slots), weights b_i(theta) = theta (b_i + (theta - 1) sum_j d_ij (2 theta - 1)^j) with
 * order - 1 coefficients per slot (eom_tableau.h). Each residual is a polynomial of degree <= p in
 * theta, zero at theta = 0: zero at the ten points below, it is zero. */
static void check_verner_dense(const eom_rk_tableau *t, const double *extra_a, int extras,
                               const double *dense, double tol)
{
    static double a[MAX_S * MAX_S];
    static const double thetas[] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
    const int st = t->stages, slots = st + extras, terms = t->order - 1;
    double w[MAX_S];
    int i, j, q, k, p;
    memset(a, 0, sizeof a);
    for (i = 0; i < st; ++i)
        for (j = 0; j < st; ++j)
            a[i * MAX_S + j] = t->a[i * st + j];
    for (i = 0; i < extras; ++i)
        for (j = 0; j < slots; ++j)
            a[(st + i) * MAX_S + j] = extra_a[slots * i + j];
    stage_values(MAX_S, a);
    for (k = 0; k < 10; ++k) {
        const double u = 2.0 * thetas[k] - 1.0;
        double worst = 0.0;
        for (i = 0; i < MAX_S; ++i) {
            double acc = 0.0, uj = 1.0;
            for (p = 0; p < terms && i < slots; ++p, uj *= u)
                acc += dense[terms * i + p] * uj;
            w[i] = thetas[k] * ((i < st ? t->b[i] : 0.0) + (thetas[k] - 1.0) * acc);
        }
        for (q = 1; q <= t->order; ++q) {
            double r = worst_residual(MAX_S, w, q, thetas[k]);
            worst = r > worst ? r : worst;
        }
        CHECK(worst < tol, "%s dense output at theta %g: a condition fails by %.2e", t->name,
              thetas[k], worst);
        printf("%s dense, theta %.2f: worst residual of orders 1..%d %.1e\n", t->name, thetas[k],
               t->order, worst);
    }
}

/* Stage order: the largest q with sum_j a_ij c_j^(k-1) = c_i^k / k for k = 1 .. q and every
 * stage i (at most 6 here). */
static int stage_order(const eom_rk_tableau *t, double tol)
{
    const int s = t->stages;
    int k, i, j;
    for (k = 1; k <= 6; ++k)
        for (i = 0; i < s; ++i) {
            double acc = 0.0;
            for (j = 0; j < s; ++j)
                acc += t->a[i * s + j] * pow(t->c[j], (double)(k - 1));
            if (fabs(acc - pow(t->c[i], (double)k) / k) > tol)
                return k - 1;
        }
    return 6;
}

int main(void)
{
    int m;
    enumerate_trees();
    CHECK(ntrees == MAX_TREES, "%d trees with at most %d nodes, expected 1205", ntrees, MAX_NODES);
    {
        /* numbers of rooted trees with 1..10 nodes (OEIS A000081) */
        static const int count[MAX_NODES + 1] = {0, 1, 1, 2, 4, 9, 20, 48, 115, 286, 719};
        int n, k, c[MAX_NODES + 1] = {0};
        for (k = 0; k < ntrees; ++k)
            c[trees[k].order]++;
        for (n = 1; n <= MAX_NODES; ++n)
            CHECK(c[n] == count[n], "%d trees with %d nodes, expected %d", c[n], n, count[n]);
    }
    for (m = 0; m < eom_rk_tableaus_count; ++m) {
        const eom_rk_tableau *t = eom_rk_tableaus[m];
        char what[64];
        if (t->stages > MAX_S)
            continue;
        stage_values(t->stages, t->a);
        snprintf(what, sizeof what, "%s b", t->name);
        check_order(what, t->stages, t->b, t->order, 1e-13);
        if (t->bhat != NULL) {
            snprintf(what, sizeof what, "%s bhat", t->name);
            check_order(what, t->stages, t->bhat, t->order_hat, 1e-13);
        }
        if (t == &eom_rk_dop853)
            check_order("dop853 3rd-order bhat", t->stages, eom_rk_dop853_bhat2, 3, 1e-13);
    }
    {
        /* Stage orders of the implicit methods: 1 for implicit Euler and Hairer-Wanner's SDIRK4,
         * 2 for the trapezoidal rule and Kennedy-Carpenter's ESDIRK4(3)6L[2]SA, 3 for Radau
         * IIA (s = 3); the stiff order of sdirk4 and esdirk4 follows from it
         * (test_stiff_set.c). */
        const eom_rk_tableau *ts[] = {&eom_rk_implicit_euler, &eom_rk_sdirk4, &eom_rk_trapezoid,
                                      &eom_rk_esdirk4, &eom_rk_radau5};
        static const int q[] = {1, 1, 2, 2, 3};
        for (m = 0; m < 5; ++m) {
            const int got = stage_order(ts[m], 1e-14);
            CHECK(got == q[m], "%s: stage order %d, expected %d", ts[m]->name, got, q[m]);
            printf("%-22s stage order %d\n", ts[m]->name, got);
        }
    }
    /* vern8's coefficients reach 118 (vern9's 36), and its b alone leaves residuals of 1e-14 */
    check_verner_dense(&eom_rk_vern9, eom_rk_vern9_extra_a, 10, eom_rk_vern9_dense, 1e-14);
    check_verner_dense(&eom_rk_vern8, eom_rk_vern8_extra_a, 8, eom_rk_vern8_dense, 1e-13);
    return test_exit_status("runtime_order_conditions");
}
