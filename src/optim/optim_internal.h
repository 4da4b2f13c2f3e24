/* SPDX-License-Identifier: MIT */
/* Internals of the optimiser: the workspace of one start, shared by the
 * multistart driver (optim.c) and the one file that knows NLopt (nlopt_iface.c). */
#ifndef LF_OPTIM_INTERNAL_H
#define LF_OPTIM_INTERNAL_H

#include "leapflap/optim.h"

#include <omp.h>

/* One start: its problem, its cache of the last point and its best point.
 * Owned by one thread while the start runs. */
typedef struct lfi_optim_start {
    const lf_opt_problem *p;
    const lf_opt_settings *s;
    omp_lock_t *observe_lock; /* the run's lock around p->observe (shared by its starts) */
    int index;
    uint64_t seed;
    double u0[LF_OPT_MAX_VARS]; /* the start point, scaled to [0, 1] */
    /* the last evaluated point: NLopt asks for f and the constraint sets separately */
    int have_last;
    double last_u[LF_OPT_MAX_VARS];
    double last_f;                         /* what NLopt sees (barrier when failed) */
    double last_c[LF_OPT_MAX_CONSTRAINTS]; /* likewise */
    /* counts, the best point, the per-constraint "met once" flags */
    long nevals, nfailed, ncached;
    int stop; /* 1: ask NLopt to stop (max_failures reached) */
    int found, feasible;
    double best_x[LF_OPT_MAX_VARS], best_f, best_c[LF_OPT_MAX_CONSTRAINTS], best_viol;
    int met[LF_OPT_MAX_CONSTRAINTS];
    char last_failure[LF_ERROR_MSG_SIZE];
    /* NLopt's return */
    int code;
    char stop_name[48];
} lfi_optim_start;

/* Evaluate at the scaled point @p u (from the cache when it is the last one) and
 * leave what NLopt sees in w->last_f and w->last_c. */
void lfi_optim_evaluate(lfi_optim_start *w, const double *u);

/* Run start @p w through NLopt (creates, seeds, runs and frees its objects). LF_OK also
 * when NLopt stopped on a failure of its own (w->code < 0); LF_EINVAL / LF_ENOMEM when it
 * refused the arguments or ran out of memory. */
lf_status lfi_optim_nlopt_run(lfi_optim_start *w, lf_error *err);

#endif
