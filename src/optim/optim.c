/* SPDX-License-Identifier: MIT */
/* The optimiser's driver: checks of the problem and settings, the evaluation
 * of one point (scaling, failure barrier, feasibility, best point, observer),
 * and the multistart on OpenMP threads with a reduction that does not depend
 * on the thread count. NLopt itself is behind nlopt_iface.c. */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "optim/optim_internal.h"

static const char *const k_names[] = {"cobyla", "bobyqa", "isres", "crs2", "mlsl"};
#define NALG ((int)(sizeof k_names / sizeof k_names[0]))

lf_status lf_opt_algorithm_parse(const char *name, lf_opt_algorithm *out, lf_error *err)
{
    for (int a = 0; a < NALG; a++) {
        if (strcmp(name, k_names[a]) == 0) {
            *out = (lf_opt_algorithm)a;
            return LF_OK;
        }
    }
    return lf_error_set(err, LF_ENOTFOUND,
                        "unknown algorithm '%s' (allowed: cobyla, bobyqa (local); isres, crs2, "
                        "mlsl (global))",
                        name);
}

const char *lf_opt_algorithm_name(lf_opt_algorithm a)
{
    return ((int)a >= 0 && (int)a < NALG) ? k_names[a] : "?";
}

int lf_opt_algorithm_global(lf_opt_algorithm a)
{
    return a == LF_OPT_ISRES || a == LF_OPT_CRS2 || a == LF_OPT_MLSL;
}

void lf_opt_settings_default(lf_opt_settings *s)
{
    memset(s, 0, sizeof *s);
    s->algorithm = LF_OPT_COBYLA;
    s->max_evals = 200;
    s->xtol = 1e-4;
    s->seed = 1;
}

uint64_t lf_opt_start_seed(uint64_t seed, int index)
{
    /* SplitMix64's finaliser of seed + (index + 1) golden-ratio increments */
    uint64_t z = seed + (uint64_t)(index + 1) * UINT64_C(0x9e3779b97f4a7c15);
    z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
    z ^= z >> 31;
    return z ? z : 1;
}

/* ---- one evaluation ----------------------------------------------------- */

/* How far constraint k of kind t with value v is from being met (0 when met). */
static double violation(lf_opt_ctype t, double v, double ctol)
{
    switch (t) {
    case LF_OPT_EQ: return fabs(v) <= ctol ? 0.0 : fabs(v);
    case LF_OPT_LT: return v < 0.0 ? 0.0 : fmax(v, 0x1p-1074);
    case LF_OPT_LE:
    default: return v <= ctol ? 0.0 : v;
    }
}

void lfi_optim_evaluate(lfi_optim_start *w, const double *u)
{
    const lf_opt_problem *p = w->p;
    const int n = p->n, nc = p->nc;
    if (w->have_last && memcmp(u, w->last_u, (size_t)n * sizeof *u) == 0) {
        return; /* the same point, asked for its constraints after its objective */
    }
    memcpy(w->last_u, u, (size_t)n * sizeof *u);
    w->have_last = 1;
    double x[LF_OPT_MAX_VARS], c[LF_OPT_MAX_CONSTRAINTS];
    for (int i = 0; i < n; i++) {
        double lo = p->lower[i], hi = p->upper[i];
        double v = u[i] <= 0.0 ? lo : u[i] >= 1.0 ? hi : lo + u[i] * (hi - lo);
        x[i] = fmin(fmax(v, lo), hi);
    }
    for (int k = 0; k < nc; k++) {
        c[k] = NAN;
    }
    double f = NAN;
    lf_error e;
    lf_error_clear(&e);
    lf_opt_eval_ctx ctx = {w->index, w->nevals, 0};
    lf_status st = p->eval(x, n, &ctx, p->eval_user, &f, c, nc, &e);
    if (st == LF_OK) {
        int bad = -2;
        if (!isfinite(f)) {
            bad = -1;
        }
        for (int k = 0; k < nc && bad == -2; k++) {
            if (!isfinite(c[k])) {
                bad = k;
            }
        }
        if (bad == -1) {
            st = lf_error_set(&e, LF_EMODEL, "the objective is %g, not a finite number", f);
        } else if (bad >= 0) {
            st = lf_error_set(&e, LF_EMODEL, "constraint %d is %g, not a finite number", bad + 1,
                              c[bad]);
        }
    } else if (e.msg[0] == '\0') {
        lf_error_set(&e, st, "the evaluation failed (%s) without a reason", lf_status_name(st));
    }
    w->nevals++;
    w->ncached += ctx.cached != 0;
    int feasible = 0;
    double viol = HUGE_VAL;
    if (st == LF_OK) {
        viol = 0.0;
        for (int k = 0; k < nc; k++) {
            lf_opt_ctype t = p->ctype ? p->ctype[k] : LF_OPT_LE;
            double vk = violation(t, c[k], p->ctol);
            w->met[k] |= vk == 0.0;
            viol = fmax(viol, vk);
        }
        feasible = viol == 0.0;
        /* the best point: feasible before infeasible, then the smaller f (feasible) or
         * the smaller violation (infeasible); the first of equals */
        int better = !w->found || (feasible && !w->feasible) ||
                     (feasible && w->feasible && f < w->best_f) ||
                     (!feasible && !w->feasible && viol < w->best_viol);
        if (better) {
            w->found = 1;
            w->feasible = feasible;
            memcpy(w->best_x, x, (size_t)n * sizeof *x);
            memcpy(w->best_c, c, (size_t)nc * sizeof *c);
            w->best_f = f;
            w->best_viol = viol;
        }
        w->last_f = f;
        memcpy(w->last_c, c, (size_t)nc * sizeof *c);
    } else {
        w->nfailed++;
        snprintf(w->last_failure, sizeof w->last_failure, "%s", e.msg);
        const double barrier =
            lf_opt_algorithm_global(w->s->algorithm) ? HUGE_VAL : LF_OPT_FAIL_LOCAL;
        w->last_f = barrier;
        for (int k = 0; k < nc; k++) {
            w->last_c[k] = barrier;
        }
        if (w->s->max_failures > 0 && w->nfailed >= w->s->max_failures) {
            w->stop = 1;
        }
    }
    if (p->observe) {
        lf_opt_record rec = {w->index,
                             ctx.eval,
                             x,
                             st == LF_OK ? f : NAN,
                             c,
                             st,
                             e.msg,
                             feasible,
                             viol,
                             ctx.cached != 0,
                             w->found && w->feasible ? w->best_f : NAN};
        omp_set_lock(w->observe_lock);
        p->observe(&rec, p->observe_user);
        omp_unset_lock(w->observe_lock);
    }
}

/* ---- checks ----------------------------------------------------------------- */

static lf_status check(const lf_opt_problem *p, const lf_opt_settings *s, const double *starts,
                       int nstarts, lf_error *err)
{
    if (p->n < 1 || p->n > LF_OPT_MAX_VARS) {
        return lf_error_set(err, LF_EINVAL, "optimize: %d variables (allowed: 1 to %d)", p->n,
                            LF_OPT_MAX_VARS);
    }
    if (p->nc < 0 || p->nc > LF_OPT_MAX_CONSTRAINTS) {
        return lf_error_set(err, LF_EINVAL, "optimize: %d constraints (allowed: 0 to %d)", p->nc,
                            LF_OPT_MAX_CONSTRAINTS);
    }
    if (!p->eval) {
        return lf_error_set(err, LF_EINVAL, "optimize: no evaluator");
    }
    if (!(p->ctol >= 0.0) || !isfinite(p->ctol)) {
        return lf_error_set(err, LF_EINVAL,
                            "optimize: constraint tolerance %g (allowed: finite, >= 0)", p->ctol);
    }
    for (int k = 0; p->ctype && k < p->nc; k++) {
        if ((int)p->ctype[k] < LF_OPT_LE || (int)p->ctype[k] > LF_OPT_EQ) {
            return lf_error_set(err, LF_EINVAL,
                                "optimize: constraint %d has kind %d (allowed: 0 "
                                "<=, 1 <, 2 ==)",
                                k + 1, (int)p->ctype[k]);
        }
    }
    for (int i = 0; i < p->n; i++) {
        double lo = p->lower[i], hi = p->upper[i];
        if (!isfinite(lo) || !isfinite(hi) || !(lo < hi) || !isfinite(hi - lo)) {
            return lf_error_set(err, LF_EINVAL,
                                "optimize: variable %d has bounds [%g, %g] (allowed: finite, "
                                "lower < upper)",
                                i + 1, lo, hi);
        }
    }
    if ((int)s->algorithm < 0 || (int)s->algorithm >= NALG) {
        return lf_error_set(err, LF_EINVAL, "optimize: algorithm %d (allowed: 0 to %d)",
                            (int)s->algorithm, NALG - 1);
    }
    if (s->max_evals < 1 || s->max_evals > 1000000000L) {
        return lf_error_set(err, LF_EINVAL,
                            "optimize: %ld evaluations per start (allowed: 1 to 1e9)",
                            s->max_evals);
    }
    const double tols[4] = {s->xtol, s->ftol_rel, s->ftol_abs, s->initial_step};
    static const char *const tnames[4] = {"xtol", "ftol_rel", "ftol_abs", "initial_step"};
    for (int t = 0; t < 4; t++) {
        if (!(tols[t] >= 0.0) || !isfinite(tols[t]) || (t == 3 && tols[t] > 1.0)) {
            return lf_error_set(err, LF_EINVAL, "optimize: %s %g (allowed: %s)", tnames[t], tols[t],
                                t == 3 ? "0 to 1, a fraction of each range" : ">= 0");
        }
    }
    if (s->max_failures < 0) {
        return lf_error_set(err, LF_EINVAL, "optimize: max_failures %ld (allowed: >= 0)",
                            s->max_failures);
    }
    if (nstarts < 1 || nstarts > LF_OPT_MAX_STARTS) {
        return lf_error_set(err, LF_EINVAL, "optimize: %d starts (allowed: 1 to %d)", nstarts,
                            LF_OPT_MAX_STARTS);
    }
    for (int j = 0; j < nstarts; j++) {
        for (int i = 0; i < p->n; i++) {
            double v = starts[(size_t)j * (size_t)p->n + (size_t)i];
            if (!(v >= p->lower[i] && v <= p->upper[i])) {
                return lf_error_set(err, LF_EINVAL,
                                    "optimize: start %d has variable %d = %g outside its bounds "
                                    "[%g, %g]",
                                    j + 1, i + 1, v, p->lower[i], p->upper[i]);
            }
        }
    }
    return LF_OK;
}

/* ---- the multistart ------------------------------------------------------------ */

static void start_result(const lfi_optim_start *w, lf_opt_start_result *o)
{
    const lf_opt_problem *p = w->p;
    memset(o, 0, sizeof *o);
    o->found = w->found;
    o->feasible = w->found && w->feasible;
    for (int i = 0; i < p->n; i++) {
        double lo = p->lower[i], hi = p->upper[i];
        o->x[i] = w->found ? w->best_x[i] : lo + w->u0[i] * (hi - lo);
    }
    o->f = w->found ? w->best_f : NAN;
    for (int k = 0; k < p->nc; k++) {
        o->c[k] = w->found ? w->best_c[k] : NAN;
    }
    o->max_violation = w->found ? w->best_viol : HUGE_VAL;
    o->nevals = w->nevals;
    o->nfailed = w->nfailed;
    o->ncached = w->ncached;
    o->nlopt_code = w->code;
    snprintf(o->stop, sizeof o->stop, "%s", w->stop_name);
    o->seed = w->seed;
}

/* 1 when start a is better than start b (b the best so far, lower index). */
static int better_start(const lf_opt_start_result *a, const lf_opt_start_result *b)
{
    if (a->found != b->found) {
        return a->found;
    }
    if (!a->found) {
        return 0;
    }
    if (a->feasible != b->feasible) {
        return a->feasible;
    }
    return a->feasible ? a->f < b->f : a->max_violation < b->max_violation;
}

lf_status lf_opt_run(const lf_opt_problem *p, const lf_opt_settings *s, const double *starts,
                     int nstarts, lf_opt_result *r, lf_opt_start_result *per_start, lf_error *err)
{
    memset(r, 0, sizeof *r);
    r->best_start = -1;
    r->worst_constraint = -1;
    r->f = NAN;
    lf_status st = check(p, s, starts, nstarts, err);
    if (st != LF_OK) {
        return st;
    }
    lfi_optim_start *w = calloc((size_t)nstarts, sizeof *w);
    lf_opt_start_result *res = calloc((size_t)nstarts, sizeof *res);
    lf_error *errs = calloc((size_t)nstarts, sizeof *errs);
    lf_status *sts = calloc((size_t)nstarts, sizeof *sts);
    if (!w || !res || !errs || !sts) {
        free(w);
        free(res);
        free(errs);
        free(sts);
        return lf_error_set(err, LF_ENOMEM, "optimize: out of memory for %d starts", nstarts);
    }
    omp_lock_t observe_lock;
    omp_init_lock(&observe_lock);
    for (int j = 0; j < nstarts; j++) {
        w[j].p = p;
        w[j].s = s;
        w[j].observe_lock = &observe_lock;
        w[j].index = j;
        w[j].seed = lf_opt_start_seed(s->seed, j);
        for (int i = 0; i < p->n; i++) {
            double lo = p->lower[i], hi = p->upper[i];
            double v = starts[(size_t)j * (size_t)p->n + (size_t)i];
            w[j].u0[i] = fmin(fmax((v - lo) / (hi - lo), 0.0), 1.0);
        }
        w[j].best_viol = HUGE_VAL;
        w[j].best_f = NAN;
    }
    int nth = s->threads > 0 ? s->threads : omp_get_max_threads();
    nth = nth < nstarts ? nth : nstarts;
#pragma omp parallel for schedule(dynamic, 1) num_threads(nth)
    for (int j = 0; j < nstarts; j++) {
        lf_error_clear(&errs[j]);
        sts[j] = lfi_optim_nlopt_run(&w[j], &errs[j]);
        start_result(&w[j], &res[j]);
    }
    for (int j = 0; j < nstarts && st == LF_OK; j++) {
        if (sts[j] != LF_OK) {
            st = sts[j];
            if (err) {
                *err = errs[j];
            }
        }
    }
    if (st == LF_OK) {
        for (int j = 0; j < nstarts; j++) {
            r->nevals += res[j].nevals;
            r->nfailed += res[j].nfailed;
            r->ncached += res[j].ncached;
            if (w[j].last_failure[0]) {
                snprintf(r->last_failure, sizeof r->last_failure, "%s", w[j].last_failure);
            }
            if (res[j].found && (r->best_start < 0 || better_start(&res[j], &res[r->best_start]))) {
                r->best_start = j;
            }
        }
        for (int k = 0; k < p->nc; k++) {
            int met = 0;
            for (int j = 0; j < nstarts; j++) {
                met |= w[j].met[k];
            }
            r->never_met[k] = !met;
        }
        const lf_opt_start_result *b = r->best_start >= 0 ? &res[r->best_start] : NULL;
        if (b) {
            r->feasible = b->feasible;
            memcpy(r->x, b->x, sizeof r->x);
            memcpy(r->c, b->c, sizeof r->c);
            r->f = b->f;
            r->max_violation = b->max_violation;
            double worst = 0.0;
            for (int k = 0; k < p->nc && !b->feasible; k++) {
                double vk = violation(p->ctype ? p->ctype[k] : LF_OPT_LE, b->c[k], p->ctol);
                if (vk > worst) {
                    worst = vk;
                    r->worst_constraint = k;
                }
            }
        } else {
            memcpy(r->x, res[0].x, sizeof r->x);
            r->max_violation = HUGE_VAL;
        }
        if (per_start) {
            memcpy(per_start, res, (size_t)nstarts * sizeof *res);
        }
    }
    omp_destroy_lock(&observe_lock);
    free(w);
    free(res);
    free(errs);
    free(sts);
    return st;
}
