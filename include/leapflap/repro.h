/* SPDX-License-Identifier: MIT */
/**
 * @file repro.h
 * @brief The reproduction of the paper: its reported values (written once,
 *        here), its cases (the ballistic leap, the wings flapping with no
 *        leap, the three leap cases of §6.2) run once, and the comparison
 *        rows (paper value, ours, criterion, verdict, note) that `leapflap
 *        run` and `leapflap report` render.
 *
 * Nothing here prints, exits or keeps global state; the functions are
 * thread-safe on distinct arguments (the model is read only).
 */
#ifndef LEAPFLAP_REPRO_H
#define LEAPFLAP_REPRO_H

#include <stddef.h>

#include "leapflap/aero.h"
#include "leapflap/common.h"
#include "leapflap/flight.h"
#include "leapflap/leap.h"

#ifdef __cplusplus
extern "C" {
#endif

struct lf_model; /* include/leapflap/model.h */

/* ---- the paper's leap cases (leapflap run, leapflap report) ---------------- */

/** The paper's leap cases (§6.2; ERRATA #13), in this order. */
enum { LF_PAPER_CASE1 = 0, LF_PAPER_CASE1B = 1, LF_PAPER_CASE2 = 2, LF_PAPER_NCASES = 3 };

/** One leap case: the [run] values and what the paper reports for it. */
typedef struct lf_paper_case {
    const char *id;    /**< "case1", "case1b", "case2" */
    const char *title; /**< e.g. "8.8 m/s leap, 1 Hz, theta_a 4.5 deg (paper 6.2, Fig. 13 text)" */
    const char *paper_fig; /**< "Fig. 13" or "Fig. 14" */
    double liftoff_m_s;    /**< requested lift-off speed ([run] caseN_liftoff_m_s; 0: skip) */
    double frequency_hz;   /**< flapping frequency ([run] case1_hz / case2_hz) */
    double theta_a_rad;    /**< flapping-axis pitch ([run] case1/case2_theta_a_rad) */
    double paper_speed_m_s, paper_climb_m_s; /**< the paper's flying speed and climb rate */
} lf_paper_case;

/** Fill @p cases with the three cases of @p run; returns how many are wanted
 *  (lift-off speed > 0). Pure, thread-safe. */
LF_API int lf_paper_cases(const lf_run_def *run, lf_paper_case cases[LF_PAPER_NCASES]);

/** The case's model: @p base with the case's drive (frequency, theta_a), a
 *  leap start, [run] t_end_s and the spring sized (lf_leap_size_spring) for
 *  the case's lift-off speed. LF_EINVAL when @p pc's lift-off speed,
 *  frequency or theta_a is outside the range of its [run] key (case1_liftoff_m_s,
 *  case1_hz, case1_theta_a_rad), LF_EMODEL when the spring cannot be sized
 *  (the message says why), LF_OK otherwise; *sz is filled either way. */
LF_API lf_status lf_paper_case_model(const struct lf_model *base, const lf_paper_case *pc,
                                     struct lf_model *m, lf_leap_sizing *sz, lf_error *err);

/** Sample capacity that holds a whole case of @p base (stance + flight). */
LF_API size_t lf_paper_case_samples_bound(const struct lf_model *base);

/** Options of lf_paper_case_run. */
typedef struct lf_paper_case_opts {
    lf_flight_sample *samples; /**< caller-sized buffer for the time series, or NULL */
    size_t samples_cap;        /**< its capacity (lf_paper_case_samples_bound) */
    int other_rotation;        /**< also fly with the other [flight] liftoff_rotation */
} lf_paper_case_opts;

/** What one case gave. */
typedef struct lf_paper_case_result {
    int ran;                     /**< the pipeline ran (whatever its outcome) */
    char why[LF_ERROR_MSG_SIZE]; /**< why not, when !ran */
    lf_leap_sizing sizing;       /**< the spring sizing for the lift-off speed */
    lf_pipeline_result res;      /**< leap and flight with the model's liftoff_rotation */
    int alt_ran;                 /**< opts->other_rotation and that run succeeded */
    lf_pipeline_result alt;      /**< the same with the other liftoff_rotation */
    int wing_ok;                 /**< the wing alone at the paper's speed was computed */
    lf_aero_summary wing; /**< the wing alone (body fixed) at paper_speed_m_s, the case's drive */
    double weight_N;      /**< res.mass_kg * LF_G0 */
} lf_paper_case_result;

/** Build the case's model into @p m (caller storage: it stays valid for
 *  drawing the case) and fly it: the pipeline leap -> flight, optionally the
 *  other lift-off rotation, and the wing alone at the paper's speed. Returns
 *  LF_OK when the pipeline ran, whatever its outcome; otherwise the error,
 *  with r->why saying it in words. Thread-safe, no printing. */
LF_API lf_status lf_paper_case_run(const struct lf_model *base, const lf_paper_case *pc,
                                   const lf_paper_case_opts *o, struct lf_model *m,
                                   lf_paper_case_result *r, lf_error *err);

/** The speed and climb rate the case settled to: the steady state if reached,
 *  else (still airborne at the end) the mean over the last flap cycle; NAN
 *  when it did not fly on (not run, no lift-off, crash, stall, ...). Returns
 *  1 when the values are the steady state's. */
LF_API int lf_paper_case_outcome(const lf_paper_case_result *r, double *speed_m_s,
                                 double *climb_m_s);

/** The paper's own inputs of its leap case @p k (::LF_PAPER_CASE1 ...; §6.2,
 *  ERRATA #13), whatever [run] says. */
typedef struct lf_paper_inputs {
    double liftoff_m_s, frequency_hz, theta_a_rad;
    const char *source; /**< where the paper gives them, e.g. "paper 6.2, Fig. 13 text" (static) */
} lf_paper_inputs;

/** Fill @p in with the paper's inputs of case @p k (case 1's for an unknown
 *  @p k). Pure, thread-safe, cannot fail. */
LF_API void lf_paper_case_inputs(int k, lf_paper_inputs *in);

/** How many of @p pc's inputs (lift-off speed, frequency, theta_a) differ from
 *  the paper's for case @p k; 0: the case is the paper's. When @p buf is given
 *  (@p len bytes, always terminated, truncated if short), the differences in
 *  words ("lift-off 100 m/s (the paper's 8.8 m/s)"). Pure, thread-safe. */
LF_API int lf_paper_case_differs(int k, const lf_paper_case *pc, char *buf, size_t len);

/** What case @p k flies, in words from its values ("9.2 m/s leap, 5 Hz, theta_a
 *  4.5 deg (paper 6.2, Fig. 14)"), saying so when its inputs are not the
 *  paper's; into @p buf (@p len bytes, terminated, truncated if short). Pure,
 *  thread-safe. */
LF_API void lf_paper_case_label(int k, const lf_paper_case *pc, char *buf, size_t len);

#ifdef __cplusplus
}
#endif
#endif
