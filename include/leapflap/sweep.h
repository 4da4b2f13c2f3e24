/* SPDX-License-Identifier: MIT */
/**
 * @file sweep.h
 * @brief Design-space sweeps: many cases of one stage (or of the whole
 *        pipeline), each a copy of a base ::lf_model with a few parameters
 *        overridden, evaluated in parallel threads.
 *
 * A sweep is defined by its axes, each one configuration key
 * (`section.key`, SI or converted spelling such as `wing.theta_a_deg`):
 *
 *  - a range `key=start:stop:count` (count evenly spaced values, both ends
 *    included, `start:stop` alone in Latin-hypercube mode);
 *  - a list `key=a,b,c` (the values as typed; also enum and on/off keys).
 *
 * Grid mode (the default) runs the Cartesian product of the axes, the LAST
 * axis varying fastest (like nested loops written in the order the axes were
 * given). Latin-hypercube mode (::lf_sweep_set_lhs) draws N cases from the
 * axes' intervals with a private deterministic generator (SplitMix64), so the
 * same seed gives the same cases on every machine.
 *
 * Case i always has the same inputs and, because every case runs on its own
 * copy of the model with no shared mutable state, the same outputs whatever
 * the number of threads or processes that compute it. The CLI
 * (`leapflap sweep`) adds resumable chunk files, MPI and maps on top.
 *
 * The library never prints: rows are written to a caller's FILE, or with the
 * _buf variants into memory.
 *
 * Ownership and thread safety: an lf_sweep is the caller's from lf_sweep_create
 * to lf_sweep_free; lf_sweep_axis_name points into it; lf_sweep_definition's text
 * and the _buf writers' text are the caller's (lf_free). Building a sweep (add_vary,
 * set_lhs, prepare) needs it to one thread; after lf_sweep_prepare it is read only
 * and every other function is thread-safe on it (lf_sweep_run starts its own
 * OpenMP threads).
 */
#ifndef LEAPFLAP_SWEEP_H
#define LEAPFLAP_SWEEP_H

#include <stdint.h>
#include <stdio.h>

#include "leapflap/common.h"
#include "leapflap/config.h"
#include "leapflap/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Most axes in one sweep. */
#define LF_SWEEP_MAX_AXES 8
/** Most cases in one sweep (grid product or LHS samples). */
#define LF_SWEEP_MAX_CASES 1000000000L

/**
 * Per-case evaluator: compute @p nmetrics outcome values of the model @p m
 * (already carrying the case's overrides). Must be thread-safe: it is called
 * concurrently from several threads with distinct @p m and @p err, and the
 * same @p user. A metric that does not exist for this case (e.g. the steady
 * speed when no steady state was reached) is NaN; it is written as an empty
 * cell. Returning anything but LF_OK marks the case failed: its status and
 * the message in @p err are recorded, its metrics are not. On LF_OK the
 * evaluator may leave a sentence in err->msg (e.g. the flight's outcome in
 * words); it becomes the case's message.
 */
typedef lf_status (*lf_case_fn)(const lf_model *m, void *user, double *metrics, int nmetrics,
                                lf_error *err);

/** An evaluator and the names of its metrics (CSV columns, unit in the name). */
typedef struct lf_case_eval {
    const char *stage;          /**< e.g. "flight"; part of the sweep's identity */
    int nmetrics;               /**< number of metrics */
    const char *const *metrics; /**< metric names, e.g. "steady_speed_m_s" */
    int headline;               /**< index of the metric mapped by default */
    lf_case_fn fn;              /**< the evaluator */
    void *user;                 /**< passed to fn; read-only during a run */
} lf_case_eval;

/** The stages a sweep can run per case. */
typedef enum lf_sweep_stage {
    LF_SWEEP_STAGE_AERO = 0,   /**< the wings alone in a steady stream (MST cycle averages) */
    LF_SWEEP_STAGE_LEAP = 1,   /**< the leap: stance dynamics, lift-off, ballistic flight */
    LF_SWEEP_STAGE_FLIGHT = 2, /**< the flight from the configured initial state */
    LF_SWEEP_STAGE_FULL = 3    /**< the whole pipeline: leap, hand-over, flight */
} lf_sweep_stage;

/** Parse "aero", "leap", "flight" or "full". */
LF_API lf_status lf_sweep_stage_parse(const char *name, lf_sweep_stage *out, lf_error *err);

/** The built-in evaluator of a stage (its metric list is documented in docs/sweep.md). */
LF_API lf_status lf_sweep_stage_eval(lf_sweep_stage stage, lf_case_eval *ev, lf_error *err);

/** A sweep definition (opaque, heap-allocated). */
typedef struct lf_sweep lf_sweep;

/** Start a sweep over copies of @p base (copied; @p base may change afterwards). */
LF_API lf_status lf_sweep_create(const lf_model *base, lf_sweep **out, lf_error *err);

/** Free a sweep (NULL is fine). */
LF_API void lf_sweep_free(lf_sweep *s);

/**
 * Add an axis from "section.key=start:stop:count", "section.key=start:stop"
 * (Latin hypercube only) or "section.key=a,b,c". The key must exist, every
 * grid or list value must be accepted by the configuration system for that
 * key (range, integer, choice), and a key may be swept only once. Messages
 * name the axis, the bad part and what is allowed.
 */
LF_API lf_status lf_sweep_add_vary(lf_sweep *s, const char *spec, lf_error *err);

/**
 * Switch to Latin-hypercube sampling of @p samples cases from @p seed.
 * Axes are then intervals `start:stop` (no count) or lists (sampled
 * uniformly); integer keys draw integers in [start, stop].
 */
LF_API lf_status lf_sweep_set_lhs(lf_sweep *s, long samples, uint64_t seed, lf_error *err);

/** Check the definition and build the case table; call once after the axes. */
LF_API lf_status lf_sweep_prepare(lf_sweep *s, lf_error *err);

/** Number of cases (0 before ::lf_sweep_prepare). */
LF_API long lf_sweep_ncases(const lf_sweep *s);

/** Number of axes. */
LF_API int lf_sweep_naxes(const lf_sweep *s);

/** Name of axis @p a as the user spelled it, "section.key". */
LF_API const char *lf_sweep_axis_name(const lf_sweep *s, int a);

/** Number of distinct values of axis @p a in grid mode (0 in LHS mode). */
LF_API long lf_sweep_axis_count(const lf_sweep *s, int a);

/** 1 if axis @p a has numeric values (ranges, lists of numbers). */
LF_API int lf_sweep_axis_numeric(const lf_sweep *s, int a);

/** 1 in Latin-hypercube mode. */
LF_API int lf_sweep_is_lhs(const lf_sweep *s);

/**
 * Value of axis @p a in case @p i, as text (what is applied to the
 * configuration and written to the CSV) and, if @p value is non-NULL, as a
 * number in the key's spelled unit (NaN for a non-numeric list item).
 */
LF_API lf_status lf_sweep_case_value(const lf_sweep *s, long i, int a, char *text, size_t n,
                                     double *value, lf_error *err);

/** Fill @p m with the model of case @p i: the base with the case's overrides. */
LF_API lf_status lf_sweep_case_model(const lf_sweep *s, long i, lf_model *m, lf_error *err);

/**
 * 64-bit FNV-1a hash of everything that determines the result file: the
 * library version, the stage and its metric names, the axes, the sampling and
 * every parameter value of the base model. Two sweeps with the same hash
 * produce the same rows.
 */
LF_API uint64_t lf_sweep_hash(const lf_sweep *s, const lf_case_eval *ev);

/**
 * The canonical definition text the hash is computed from, malloc'd (the
 * caller's: lf_free or free); NULL if out of memory.
 */
LF_API char *lf_sweep_definition(const lf_sweep *s, const lf_case_eval *ev);

/** Outcome of one case. */
typedef struct lf_case_result {
    lf_status status;            /**< LF_OK or why the case failed */
    char msg[LF_ERROR_MSG_SIZE]; /**< why it failed, or the evaluator's note on success */
} lf_case_result;

/**
 * Evaluate cases [first, first + count) with @p nthreads OpenMP threads
 * (<= 0: the OpenMP default). res[k] and metrics[k * ev->nmetrics ...] receive
 * case first + k. A failing case never stops the others. Returns LF_OK unless
 * the arguments are invalid or memory runs out.
 */
LF_API lf_status lf_sweep_run(const lf_sweep *s, const lf_case_eval *ev, long first, long count,
                              int nthreads, lf_case_result *res, double *metrics, lf_error *err);

/** Like ::lf_sweep_run for the cases cases[0..count-1], in any order (results in that order).
 *  With @p cases NULL the cases 0..count-1, LF_EINVAL if count exceeds the sweep. */
LF_API lf_status lf_sweep_run_cases(const lf_sweep *s, const lf_case_eval *ev, const long *cases,
                                    long count, int nthreads, lf_case_result *res, double *metrics,
                                    lf_error *err);

/** Short machine-readable token of a status for the CSV: "ok", "invalid", "model", ... */
LF_API const char *lf_sweep_status_token(lf_status s);

/** Write the CSV header line: case, axes..., status, metrics..., message. */
LF_API lf_status lf_sweep_write_header(const lf_sweep *s, const lf_case_eval *ev, FILE *out);

/**
 * Write the CSV row of case @p i. Numbers are written in the shortest form
 * that reads back to the same double (so identical bits give identical
 * text); NaN metrics and all metrics of a failed case are empty cells; the
 * message is always quoted.
 */
LF_API lf_status lf_sweep_write_row(const lf_sweep *s, const lf_case_eval *ev, long i,
                                    const lf_case_result *res, const double *metrics, FILE *out);

/** ::lf_sweep_write_header and ::lf_sweep_write_row into memory: the same bytes,
 *  NUL-terminated, in *text (the caller's, freed with ::lf_free; NULL on error), their
 *  count in *len (may be NULL). Their statuses, or LF_ENOMEM. Thread-safe (the sweep
 *  is only read). */
LF_API lf_status lf_sweep_write_header_buf(const lf_sweep *s, const lf_case_eval *ev, char **text,
                                           size_t *len, lf_error *err);
LF_API lf_status lf_sweep_write_row_buf(const lf_sweep *s, const lf_case_eval *ev, long i,
                                        const lf_case_result *res, const double *metrics,
                                        char **text, size_t *len, lf_error *err);

/** Shortest "%.Ng" text of @p v that reads back to the same double, truncated to @p n - 1
 *  characters and NUL-terminated; with @p buf NULL or @p n 0 nothing is written. */
LF_API void lf_format_double(double v, char *buf, size_t n);

#ifdef __cplusplus
}
#endif
#endif
