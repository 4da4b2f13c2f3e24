/* SPDX-License-Identifier: MIT */
/* The one file that includes nlopt.h: one start of the optimiser as NLopt
 * objects (algorithm, AUGLAG wrapper for constraints, bounds, tolerances,
 * budget, per-thread seed), the objective and constraint callbacks on the
 * scaled variables, and NLopt's return code. */
#include <math.h>
#include <nlopt.h>
#include <stdio.h>
#include <string.h>

#include "optim/optim_internal.h"

/* One constraint set (the inequalities or the equalities) of a start. */
typedef struct cset {
    lfi_optim_start *w;
    int m;
    int idx[LF_OPT_MAX_CONSTRAINTS]; /* problem index of each member */
    nlopt_opt opt;                   /* the object that must be asked to stop */
} cset;

typedef struct nl_data {
    lfi_optim_start *w;
    nlopt_opt opt; /* the outermost object */
    cset ineq, eq;
} nl_data;

static double objective(unsigned n, const double *u, double *grad, void *data)
{
    (void)n;
    (void)grad; /* derivative-free algorithms only: NULL */
    nl_data *d = data;
    lfi_optim_evaluate(d->w, u);
    if (d->w->stop) {
        nlopt_set_force_stop(d->opt, 1);
    }
    return d->w->last_f;
}

static void constraints(unsigned m, double *res, unsigned n, const double *u, double *grad,
                        void *data)
{
    (void)n;
    (void)grad;
    cset *cs = data;
    lfi_optim_evaluate(cs->w, u);
    for (unsigned k = 0; k < m; k++) {
        res[k] = cs->w->last_c[cs->idx[k]];
    }
    if (cs->w->stop) {
        nlopt_set_force_stop(cs->opt, 1);
    }
}

static nlopt_algorithm base_algorithm(lf_opt_algorithm a)
{
    switch (a) {
    case LF_OPT_BOBYQA: return NLOPT_LN_BOBYQA;
    case LF_OPT_ISRES: return NLOPT_GN_ISRES;
    case LF_OPT_CRS2: return NLOPT_GN_CRS2_LM;
    case LF_OPT_MLSL: return NLOPT_G_MLSL_LDS;
    case LF_OPT_COBYLA:
    default: return NLOPT_LN_COBYLA;
    }
}

/* Tolerances of a run in which the scaled variables lie in [0, 1]. */
static void set_tolerances(nlopt_opt o, const lf_opt_settings *s)
{
    if (s->xtol > 0) {
        nlopt_set_xtol_abs1(o, s->xtol);
    }
    if (s->ftol_rel > 0) {
        nlopt_set_ftol_rel(o, s->ftol_rel);
    }
    if (s->ftol_abs > 0) {
        nlopt_set_ftol_abs(o, s->ftol_abs);
    }
}

static void set_bounds(nlopt_opt o, int n)
{
    double lo[LF_OPT_MAX_VARS], hi[LF_OPT_MAX_VARS];
    for (int i = 0; i < n; i++) {
        lo[i] = 0.0;
        hi[i] = 1.0;
    }
    nlopt_set_lower_bounds(o, lo);
    nlopt_set_upper_bounds(o, hi);
}

/* MLSL's local searches: SBPLX (tolerates the HUGE_VAL barrier), with the run's
 * tolerances or, when none is given, 1e-4 of each range. */
static nlopt_opt mlsl_local(int n, const lf_opt_settings *s)
{
    nlopt_opt l = nlopt_create(NLOPT_LN_SBPLX, (unsigned)n);
    if (l) {
        set_bounds(l, n);
        nlopt_set_xtol_abs1(l, s->xtol > 0 ? s->xtol : 1e-4);
        if (s->ftol_rel > 0) {
            nlopt_set_ftol_rel(l, s->ftol_rel);
        }
        if (s->ftol_abs > 0) {
            nlopt_set_ftol_abs(l, s->ftol_abs);
        }
    }
    return l;
}

static void set_stop_name(lfi_optim_start *w, nlopt_result r)
{
    const char *name = nlopt_result_to_string(r);
    snprintf(w->stop_name, sizeof w->stop_name, "%s", name ? name : "UNKNOWN");
    w->code = (int)r;
}

lf_status lfi_optim_nlopt_run(lfi_optim_start *w, lf_error *err)
{
    const lf_opt_problem *p = w->p;
    const lf_opt_settings *s = w->s;
    const unsigned n = (unsigned)p->n;
    nl_data d;
    memset(&d, 0, sizeof d);
    d.w = w;
    d.ineq.w = d.eq.w = w;
    for (int k = 0; k < p->nc; k++) {
        int is_eq = p->ctype && p->ctype[k] == LF_OPT_EQ;
        cset *cs = is_eq ? &d.eq : &d.ineq;
        cs->idx[cs->m++] = k;
    }
    /* constraints on an algorithm without them: the augmented Lagrangian around it */
    const int native = s->algorithm == LF_OPT_COBYLA || s->algorithm == LF_OPT_ISRES;
    const int wrap = p->nc > 0 && !native;
    nlopt_opt inner = nlopt_create(base_algorithm(s->algorithm), n);
    nlopt_opt outer = wrap ? nlopt_create(NLOPT_AUGLAG, n) : inner;
    nlopt_opt local = s->algorithm == LF_OPT_MLSL ? mlsl_local(p->n, s) : NULL;
    lf_status st = LF_OK;
    if (!inner || !outer || (s->algorithm == LF_OPT_MLSL && !local)) {
        st = lf_error_set(err, LF_ENOMEM, "optimize: out of memory creating the NLopt objects");
        goto done;
    }
    d.opt = outer;
    d.ineq.opt = d.eq.opt = outer;
    set_bounds(inner, p->n);
    if (local) {
        nlopt_set_local_optimizer(inner, local);
    }
    if (wrap) {
        set_bounds(outer, p->n);
        /* the subsidiary's own stopping: its tolerances (1e-6 of each range by default)
         * and, for a global one, a quarter of the budget per outer iteration */
        nlopt_set_xtol_abs1(inner, s->xtol > 0 ? s->xtol : 1e-6);
        if (s->ftol_rel > 0) {
            nlopt_set_ftol_rel(inner, s->ftol_rel);
        }
        if (s->ftol_abs > 0) {
            nlopt_set_ftol_abs(inner, s->ftol_abs);
        }
        long sub = lf_opt_algorithm_global(s->algorithm) ? s->max_evals / 4 : s->max_evals;
        nlopt_set_maxeval(inner, (int)(sub > 0 ? sub : 1));
        if (s->initial_step > 0) {
            nlopt_set_initial_step1(inner, s->initial_step);
        }
        nlopt_set_local_optimizer(outer, inner);
    }
    nlopt_set_min_objective(outer, objective, &d);
    set_tolerances(outer, s);
    nlopt_set_maxeval(outer, (int)s->max_evals);
    if (s->initial_step > 0 && !lf_opt_algorithm_global(s->algorithm)) {
        nlopt_set_initial_step1(outer, s->initial_step);
    }
    nlopt_result r = NLOPT_SUCCESS;
    if (d.ineq.m > 0) {
        double tol[LF_OPT_MAX_CONSTRAINTS] = {0};
        r = nlopt_add_inequality_mconstraint(outer, (unsigned)d.ineq.m, constraints, &d.ineq, tol);
    }
    if (r > 0 && d.eq.m > 0) {
        double tol[LF_OPT_MAX_CONSTRAINTS];
        for (int k = 0; k < d.eq.m; k++) {
            tol[k] = p->ctol;
        }
        r = nlopt_add_equality_mconstraint(outer, (unsigned)d.eq.m, constraints, &d.eq, tol);
    }
    if (r < 0) {
        const char *m = nlopt_get_errmsg(outer);
        st = lf_error_set(err, LF_EINVAL, "optimize: %s refuses the constraints (%s)",
                          lf_opt_algorithm_name(s->algorithm), m ? m : nlopt_result_to_string(r));
        goto done;
    }
    double u[LF_OPT_MAX_VARS];
    memcpy(u, w->u0, n * sizeof *u);
    double fmin = 0.0;
    /* NLopt's generator state is thread-local: seed it in this thread, now */
    nlopt_srand((unsigned long)w->seed);
    r = nlopt_optimize(outer, u, &fmin);
    set_stop_name(w, r);
    if (r == NLOPT_INVALID_ARGS) {
        const char *m = nlopt_get_errmsg(outer);
        st = lf_error_set(err, LF_EINVAL, "optimize: NLopt refuses the problem for %s: %s",
                          lf_opt_algorithm_name(s->algorithm), m ? m : "invalid arguments");
    } else if (r == NLOPT_OUT_OF_MEMORY) {
        st = lf_error_set(err, LF_ENOMEM, "optimize: NLopt ran out of memory (start %d)", w->index);
    }
done:
    if (outer != inner) {
        nlopt_destroy(outer);
    }
    nlopt_destroy(inner);
    nlopt_destroy(local);
    return st;
}
