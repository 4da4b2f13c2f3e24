/* SPDX-License-Identifier: MIT */
/**
 * @file optim.h
 * @brief Design optimisation: derivative-free local and global optimisers of
 *        NLopt 2.7 behind one call, with bound-constrained variables, inequality
 *        and equality constraints, a callback evaluator, deterministic seeding and
 *        a multistart driver on OpenMP threads.
 *
 * The problem: minimise f(x) over lower <= x <= upper (finite bounds, lower <
 * upper in every variable) subject to c_k(x) <= 0 (::LF_OPT_LE) or c_k(x) = 0
 * (::LF_OPT_EQ). The caller's evaluator computes f and every c_k at once; the
 * optimiser sees the variables scaled to [0, 1] (u = (x - lower) / (upper -
 * lower)), so its steps and tolerances are the same fraction of every range
 * whatever the units.
 *
 * Algorithms (docs/optimize.md): COBYLA (local, constraints natively), BOBYQA
 * (local, bounds only: with constraints it runs inside NLopt's augmented
 * Lagrangian AUGLAG), ISRES (global evolution strategy, constraints natively),
 * CRS2 (global controlled random search, inside AUGLAG with constraints) and
 * MLSL (global multi-level single linkage on a low-discrepancy sequence with
 * SBPLX local searches; inside AUGLAG with constraints).
 *
 * A failed evaluation (the evaluator returns a status other than LF_OK, or a
 * non-finite f or c) is never shown to the optimiser as a number of its own:
 * it sees an extreme barrier, ::LF_OPT_FAIL_LOCAL for COBYLA and BOBYQA (whose
 * quadratic or linear models break on HUGE_VAL) and HUGE_VAL for the global
 * algorithms, in f and in every constraint, and the point is infeasible.
 * The result is the best point the evaluator returned, tracked here and not
 * taken from NLopt: the feasible point with the smallest f (every c_k within
 * ctol), or, when no evaluation was feasible, the successful one with the
 * smallest largest violation. So a barrier value is never a result.
 *
 * Reproducibility: each start runs in its own thread with its own NLopt object
 * and the seed hash(seed, start index) set by nlopt_srand in that thread just
 * before it runs (NLopt 2.7 keeps its generator in thread-local storage), and
 * the best start is chosen by (feasible, f, start index). With a deterministic
 * evaluator the result, every start's evaluations and their count are the same
 * bits whatever the number of threads. Stopping is by evaluation count and
 * tolerances only, never by time.
 *
 * Ownership and thread safety: results are the caller's storage (nothing
 * returned needs freeing; lf_opt_algorithm_name returns a static string); the
 * drivers start their own threads and are thread-safe on distinct results.
 */
#ifndef LEAPFLAP_OPTIM_H
#define LEAPFLAP_OPTIM_H

#include <stdint.h>

#include "leapflap/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Most variables, constraints and starts of one problem. */
#define LF_OPT_MAX_VARS 32
#define LF_OPT_MAX_CONSTRAINTS 32
#define LF_OPT_MAX_STARTS 1024

/** The barrier a failed evaluation shows COBYLA and BOBYQA (the global ones see HUGE_VAL). */
#define LF_OPT_FAIL_LOCAL 1e10

/** The algorithms. */
typedef enum lf_opt_algorithm {
    LF_OPT_COBYLA = 0, /**< local, linear approximations, constraints natively (default) */
    LF_OPT_BOBYQA = 1, /**< local, quadratic models, bounds only (AUGLAG with constraints) */
    LF_OPT_ISRES = 2,  /**< global, evolution strategy with stochastic ranking, constraints */
    LF_OPT_CRS2 = 3,   /**< global, controlled random search with local mutation (AUGLAG) */
    LF_OPT_MLSL = 4    /**< global, MLSL on a Sobol sequence with SBPLX searches (AUGLAG) */
} lf_opt_algorithm;

/** Parse "cobyla", "bobyqa", "isres", "crs2" or "mlsl" (LF_ENOTFOUND lists the names). */
LF_API lf_status lf_opt_algorithm_parse(const char *name, lf_opt_algorithm *out, lf_error *err);

/** The name of an algorithm as parsed ("cobyla", ...); "?" for an unknown value. */
LF_API const char *lf_opt_algorithm_name(lf_opt_algorithm a);

/** 1 for the global algorithms (ISRES, CRS2, MLSL), else 0. */
LF_API int lf_opt_algorithm_global(lf_opt_algorithm a);

/** Kind of a constraint. */
typedef enum lf_opt_ctype {
    LF_OPT_LE = 0, /**< c(x) <= 0, met when c <= ctol */
    LF_OPT_LT = 1, /**< c(x) < 0, met when c < 0 (the optimiser sees it as c <= 0) */
    LF_OPT_EQ = 2  /**< c(x) = 0, met when |c| <= ctol */
} lf_opt_ctype;

/** What the evaluator is told about one evaluation, and may answer. */
typedef struct lf_opt_eval_ctx {
    int start;  /**< index of the start (0-based) */
    long eval;  /**< index of the evaluation within the start (0-based) */
    int cached; /**< out: set to 1 when the values were not computed but recalled (a journal) */
} lf_opt_eval_ctx;

/**
 * Evaluator: f (minimised) and the @p nc constraint values at @p x (n values in
 * the caller's units, within the bounds). Called concurrently from several
 * threads with distinct ctx and err, and the same @p user. Returning anything
 * but LF_OK (with the reason in err) makes the evaluation failed: infeasible,
 * with the reason kept for the observer.
 */
typedef lf_status (*lf_opt_eval_fn)(const double *x, int n, lf_opt_eval_ctx *ctx, void *user,
                                    double *f, double *c, int nc, lf_error *err);

/** One evaluation as the observer sees it. */
typedef struct lf_opt_record {
    int start;
    long eval;
    const double *x; /**< n values */
    double f;        /**< objective (NaN when failed) */
    const double *c; /**< nc values (NaN when failed) */
    lf_status status;
    const char *msg;      /**< the reason of a failure, else the evaluator's note or "" */
    int feasible;         /**< succeeded and every constraint met */
    double max_violation; /**< largest violation, 0 when feasible, HUGE_VAL when failed */
    int cached;           /**< the evaluator recalled the values */
    double best_f;        /**< this start's best objective so far (NaN: none feasible yet) */
} lf_opt_record;

/** Observer: called after every evaluation, one at a time (never concurrently). */
typedef void (*lf_opt_observe_fn)(const lf_opt_record *r, void *user);

/** The problem. */
typedef struct lf_opt_problem {
    int n;                     /**< variables, 1..LF_OPT_MAX_VARS */
    const double *lower;       /**< n finite lower bounds */
    const double *upper;       /**< n finite upper bounds, each > its lower bound */
    int nc;                    /**< constraints, 0..LF_OPT_MAX_CONSTRAINTS */
    const lf_opt_ctype *ctype; /**< nc kinds, or NULL: all LF_OPT_LE */
    double ctol;               /**< feasibility tolerance of every constraint, >= 0 */
    lf_opt_eval_fn eval;       /**< the evaluator */
    void *eval_user;           /**< passed to eval */
    lf_opt_observe_fn observe; /**< or NULL */
    void *observe_user;        /**< passed to observe */
} lf_opt_problem;

/** How to run it. */
typedef struct lf_opt_settings {
    lf_opt_algorithm algorithm;
    long max_evals;      /**< per start, 1..1e9 (NLopt may exceed it by a few) */
    double xtol;         /**< tolerance on x as a fraction of each variable's range, 0: off */
    double ftol_rel;     /**< relative tolerance on f, 0: off */
    double ftol_abs;     /**< absolute tolerance on f, 0: off */
    double initial_step; /**< first step of COBYLA/BOBYQA as a fraction of each range, 0: NLopt's */
    long max_failures;   /**< stop a start after this many failed evaluations, 0: never */
    uint64_t seed;       /**< base seed of the stochastic algorithms */
    int threads;         /**< OpenMP threads for the starts, <= 0: the OpenMP default */
} lf_opt_settings;

/** Defaults: COBYLA, 200 evaluations, xtol 1e-4, no ftol, seed 1, threads 0. */
LF_API void lf_opt_settings_default(lf_opt_settings *s);

/** The outcome of one start. */
typedef struct lf_opt_start_result {
    int found;                 /**< at least one evaluation succeeded */
    int feasible;              /**< the best point is feasible */
    double x[LF_OPT_MAX_VARS]; /**< the best point (the start point when nothing succeeded) */
    double f;                  /**< f there (NaN when nothing succeeded) */
    double c[LF_OPT_MAX_CONSTRAINTS];
    double max_violation;
    long nevals, nfailed, ncached;
    int nlopt_code; /**< NLopt's return code (1..6 stop criteria, < 0 failures) */
    char stop[48];  /**< NLopt's name of it, e.g. "XTOL_REACHED", "FORCED_STOP" */
    uint64_t seed;  /**< the seed the start ran with */
} lf_opt_start_result;

/** The outcome of the run. */
typedef struct lf_opt_result {
    int best_start; /**< index of the best start, -1 when no evaluation succeeded */
    int feasible;   /**< the best point is feasible */
    double x[LF_OPT_MAX_VARS];
    double f;
    double c[LF_OPT_MAX_CONSTRAINTS];
    double max_violation;
    long nevals, nfailed, ncached; /**< over every start */
    /** 1 for each constraint that no successful evaluation met */
    int never_met[LF_OPT_MAX_CONSTRAINTS];
    /** the constraint with the largest violation at the best point, -1 when feasible */
    int worst_constraint;
    char last_failure[LF_ERROR_MSG_SIZE]; /**< a reason of a failed evaluation, "" if none */
} lf_opt_result;

/**
 * Run the optimiser from each of the @p nstarts points @p starts (row-major,
 * nstarts x n, within the bounds), each start in its own thread, and fill @p r
 * and, if non-NULL, @p per_start[0..nstarts-1]. LF_EINVAL for a bad problem or
 * setting (named, with the allowed range) or when NLopt refuses the arguments,
 * LF_ENOMEM when memory runs out. A run in which every evaluation failed, or
 * none was feasible, is still LF_OK: see r->best_start, r->feasible,
 * r->never_met.
 */
LF_API lf_status lf_opt_run(const lf_opt_problem *p, const lf_opt_settings *s, const double *starts,
                            int nstarts, lf_opt_result *r, lf_opt_start_result *per_start,
                            lf_error *err);

/** The seed start @p index runs with: a SplitMix64 hash of (seed, index), never 0. */
LF_API uint64_t lf_opt_start_seed(uint64_t seed, int index);

#ifdef __cplusplus
}
#endif
#endif
