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
 *
 * Ownership: what a function fills (ballistic, case, table, wing records) owns
 * heap memory released by its own _free function (lf_repro_ballistic_free,
 * lf_repro_case_free, lf_repro_table_free, lf_repro_wing_free), whatever the
 * status; the name and number-format functions return static or caller storage.
 */
#ifndef LEAPFLAP_REPRO_H
#define LEAPFLAP_REPRO_H

#include <stddef.h>

#include "leapflap/aero.h"
#include "leapflap/common.h"
#include "leapflap/flight.h"
#include "leapflap/leap.h"
#include "leapflap/linkage.h"

#ifdef __cplusplus
extern "C" {
#endif

struct lf_model; /* include/leapflap/model.h */

/* ---- the paper's reported values (/work/shared/paper; ERRATA.md), written once ---- */

/* §6.1, the leap with the wings off (Fig. 10) */
#define LF_PAPER_PEAK_SPEED_M_S 12.2   /**< "to a peak of 12.2 m/s", Fig. 10(b) */
#define LF_PAPER_PEAK_TIME_S 0.25      /**< "in a brief time frame of 0.25 seconds" */
#define LF_PAPER_LEAP_TIME_S 0.005     /**< "the time of leaping, which is five milliseconds" */
#define LF_PAPER_APEX_M 0.86           /**< "maximum height of 0.86 metres", Fig. 10(a) */
#define LF_PAPER_PEAK_KE_J 0.81862     /**< "kinetic energy peaks at 0.81862 Newton-meter" */
#define LF_PAPER_LEAP_ANGLE_DEG 45.0   /**< "a 45-degree leap angle" */
#define LF_PAPER_DESIGN_SPEED_M_S 10.0 /**< "lift-off velocity has been chosen as 10 m/s" */
#define LF_PAPER_K_NM_RAD 1.6          /**< "... which yields ... k of 1.6 N*m/rad" */
#define LF_PAPER_THETA_MAX_RAD 2.6     /**< "theta_max is 2.6 radians" */
#define LF_PAPER_PRELOAD_NM 4.32       /**< "the preload torque is 4.32 N*m" */
#define LF_PAPER_SPRING_J 5.832        /**< "E = 1/2 k(theta_max) ... 5.832 joules" */
#define LF_PAPER_GRF_BW 4.0 /**< §2: pigeon ground reaction "about quadruple its weight" */
/* Table 1 and the abstract: the vehicle */
#define LF_PAPER_BODY_KG 0.055     /**< Table 1 */
#define LF_PAPER_LEG_KG 0.011      /**< Table 1, and "the model weighs about 11 grams" */
#define LF_PAPER_WEIGHT_N 0.660    /**< Table 1 */
#define LF_PAPER_ABSTRACT_KG 0.030 /**< abstract: "the 30-gram flapping-wing aerial vehicle" */
/* §6.2 and Table 1: the wing, eq. (11) and the MST run */
#define LF_PAPER_MST_HZ 15.0          /**< the MST run's flapping frequency, Hz */
#define LF_PAPER_MST_U_M_S 10.0       /**< the MST run's airspeed, m/s */
#define LF_PAPER_MST_AR 4.8           /**< the MST run's aspect ratio */
#define LF_PAPER_MST_STRIPS 12        /**< the MST run's strips */
#define LF_PAPER_CL 0.873             /**< eq. (11) lift coefficient */
#define LF_PAPER_RHO_KG_M3 1.25       /**< eq. (11) air density */
#define LF_PAPER_V_M_S 10.0           /**< eq. (11) airspeed */
#define LF_PAPER_AREA_M2 0.0121       /**< eq. (11) wing area */
#define LF_PAPER_SPAN_M 0.45          /**< Table 1 span */
#define LF_PAPER_CHORD_M 0.0752       /**< Table 1 chord */
#define LF_PAPER_AOA_RAD (1.0 / 22.5) /**< eq. (11) angle of attack, rad */
/* §6.2: the flights the paper reports ... */
#define LF_PAPER_C1_SPEED_M_S 7.8 /**< "a flying speed U of 7.8 m/s" (1 Hz, 8.8 m/s leap) */
#define LF_PAPER_C1_CLIMB_M_S 4.8 /**< "climbs at a pace of 4.8 m/s" */
#define LF_PAPER_C2_SPEED_M_S 8.2 /**< "a steady flying speed of 8.2 m/s" (5 Hz, 9.2 m/s leap) */
#define LF_PAPER_C2_CLIMB_M_S 4.5 /**< "with an ascension speed of 4.5 m/s" */
/* ... and the inputs it flew them with (ERRATA #13) */
#define LF_PAPER_C1_LIFTOFF_M_S 8.8   /**< "the leaping velocity to 8.8 m/s" */
#define LF_PAPER_C1_HZ 1.0            /**< "the flapping frequency has been reduced to 1 hertz" */
#define LF_PAPER_C1B_LIFTOFF_M_S 10.0 /**< Fig. 13's caption: "1 Hz and 10 m/s lift-off" */
#define LF_PAPER_C2_LIFTOFF_M_S 9.2   /**< "an initial leaping speed of 9.2 m/s" */
#define LF_PAPER_C2_HZ 5.0            /**< "a flapping rate of 5 hertz" */
/* §3.2: the paper's two leg linkages (ground, crank, coupler, rocker), mm */
#define LF_PAPER_LINKAGE_GRAPHICAL_MM                                                              \
    {                                                                                              \
        35.0, 30.10, 53.11, 48.01                                                                  \
    } /**< §3.2.1, graphical */
#define LF_PAPER_LINKAGE_ANALYTICAL_MM                                                             \
    {                                                                                              \
        35.0, 30.08, 53.06, 48.15                                                                  \
    } /**< §3.2.2, analytical */
/** "theta_a of 4.5 degrees" (case 1); case 2: "considering the constant frequency and theta_a" */
#define LF_PAPER_THETA_A_RAD (4.5 * 3.14159265358979323846 / 180.0)

/** Our criterion for a flight outcome or a leap number of `leapflap run`: within 10 %. */
#define LF_REPRO_RTOL 0.10

/* ---- verdicts: one vocabulary for every comparison row ---------------------------- */

/** Verdict of one comparison row. */
typedef enum lf_verdict {
    LF_VERDICT_REPRODUCED = 0,   /**< ours agrees with the paper within the row's criterion */
    LF_VERDICT_DIFFERS = 1,      /**< computed, outside the criterion; the note says why */
    LF_VERDICT_CANNOT = 2,       /**< the paper's value cannot be reproduced (inconsistent or
                                      missing data) */
    LF_VERDICT_NOT_COMPUTED = 3, /**< our result was not obtained; the note says why */
    LF_VERDICT_INPUTS_DIFFER = 4 /**< the case was not run with the paper's inputs, so no
                                      agreement is claimed */
} lf_verdict;
#define LF_NVERDICTS 5

/** "reproduced", "differs", "cannot be reproduced", "not computed", "inputs differ"; "?"
 *  for another value. Static storage, thread-safe. */
LF_API const char *lf_verdict_name(lf_verdict v);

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

/* ---- the paper's cases run once: results shared by `run` and `report` ------------- */

/** The ballistic leap (§6.1, Fig. 10): the leap stage's own flight of the
 *  configured vehicle (lf_leap_run, with its samples), and the pipeline leap ->
 *  flight with the aerodynamics off for [run] t_end_s. */
typedef struct lf_repro_ballistic {
    int leap_ran;                /**< lf_leap_run returned LF_OK (whatever the outcome) */
    int ran;                     /**< ... and so did the pipeline */
    char why[LF_ERROR_MSG_SIZE]; /**< why not, when !ran */
    lf_leap_result leap;         /**< the leap stage's ballistic flight */
    lf_leap_sample *leap_s;      /**< its samples (owned), leap_n of them */
    size_t leap_n;
    lf_pipeline_result res; /**< the pipeline with the aerodynamics off */
    lf_flight_sample *s;    /**< its samples (owned), n of them */
    size_t n;
} lf_repro_ballistic;

/** Run the ballistic leap of @p base into @p b (cleared first; free with
 *  lf_repro_ballistic_free whatever the result). LF_OK when both runs ran; else
 *  the error (LF_ENOMEM, or the leap's or pipeline's), said in b->why too.
 *  Thread-safe on distinct @p b, no printing. */
LF_API lf_status lf_repro_ballistic_run(const struct lf_model *base, lf_repro_ballistic *b,
                                        lf_error *err);
/** Free @p b's samples (NULL-safe, idempotent). */
LF_API void lf_repro_ballistic_free(lf_repro_ballistic *b);

/** Largest number of no-leap frequencies run ([run] no_leap_count beyond it is cut). */
#define LF_REPRO_MAX_NOLEAP 200

/** The wings flapping with the vehicle at rest on the ground and no leap (§6.1). */
typedef struct lf_repro_noleap {
    int n;                              /**< frequencies run */
    int ran;                            /**< every frequency ran (whatever its outcome) */
    int lifted;                         /**< how many lifted off: outcome != LF_OUT_NO_LIFTOFF */
    char why[LF_ERROR_MSG_SIZE];        /**< why not, when !ran */
    double f[LF_REPRO_MAX_NOLEAP];      /**< flapping frequency, Hz */
    double carry[LF_REPRO_MAX_NOLEAP];  /**< largest cycle-mean vertical aero force / weight
                                             (NAN: no complete cycle) */
    double height[LF_REPRO_MAX_NOLEAP]; /**< highest CG rise above ground_z_m, m */
    int outcome[LF_REPRO_MAX_NOLEAP];   /**< ::lf_flight_outcome */
    char reason[LF_REPRO_MAX_NOLEAP][LF_FLIGHT_REASON_SIZE];
} lf_repro_noleap;

/** Whether no-leap run @p i of @p nl lifted off: the one definition of a
 *  lift-off for this case (the flight stage's outcome, not a height). */
LF_API int lf_repro_noleap_lifted(const lf_repro_noleap *nl, int i);

/** Run [run] no_leap_count frequencies from no_leap_min_hz to no_leap_max_hz
 *  for no_leap_time_s each, at rest on the ground ([drive] switched on if off,
 *  from t = 0). LF_OK when all ran; else the first failure's error, said in
 *  nl->why with its frequency. Thread-safe on distinct @p nl, no printing. */
LF_API lf_status lf_repro_noleap_run(const struct lf_model *base, lf_repro_noleap *nl,
                                     lf_error *err);

/** One of the paper's leap cases flown once (lf_paper_case_run), with its
 *  model and time series kept for drawing. */
typedef struct lf_repro_case {
    lf_paper_case pc;       /**< the case (lf_paper_cases) */
    int wanted;             /**< lift-off speed > 0 */
    struct lf_model *m;     /**< the case's model (sized spring, case drive); owned */
    lf_paper_case_result r; /**< what it gave; r.why when !r.ran */
    lf_flight_sample *s;    /**< its time series (owned), n of them */
    size_t n;
} lf_repro_case;

/** Fly case @p c->pc of @p base (with the other lift-off rotation too when
 *  @p other_rotation). Failures are left in c->r.why; returns c->r.ran. Free
 *  with lf_repro_case_free whatever the result. Thread-safe on distinct @p c. */
LF_API int lf_repro_case_fly(const struct lf_model *base, int other_rotation, lf_repro_case *c);
/** Free @p c's model and samples (NULL-safe, idempotent). */
LF_API void lf_repro_case_free(lf_repro_case *c);

/** Everything the paper's cases gave, run once and handed to the renderers. */
typedef struct lf_repro_results {
    int have_ballistic; /**< bal was run ([run] ballistic) */
    lf_repro_ballistic bal;
    int have_noleap; /**< nl was run ([run] no_leap) */
    lf_repro_noleap nl;
    lf_repro_case c[LF_PAPER_NCASES]; /**< the leap cases (c[k].wanted: flown) */
} lf_repro_results;

/* ---- comparison rows: one struct and one set of rules for `run` and `report` ---------- */

/** One comparison row: the paper's value, ours, the criterion, the verdict and why. Every
 *  text is complete prose; numbers are kept beside their text (NAN: none). */
typedef struct lf_repro_row {
    char id[16];         /**< "R01" ... in the order the rows were added */
    char case_id[16];    /**< the case of `leapflap run` ("ballistic", "case1", ...), or "" */
    char source[64];     /**< where the paper says it: "§6.1, Fig. 10(b)" (or "") */
    char quantity[200];  /**< what is compared, in words */
    char unit[24];       /**< unit of paper and ours ("" for a qualitative row) */
    char paper_text[96]; /**< the paper's value as text ("" if only the number is kept) */
    double paper;        /**< and as a number (NAN if qualitative or none reported) */
    char ours_text[160]; /**< our value as text, or why it was not obtained ("" if a number) */
    double ours;         /**< and as a number (NAN if qualitative or not obtained) */
    char diff_text[64];  /**< ours - paper, absolute and relative, as text ("" if none) */
    double diff;         /**< ours - paper (NAN if none) */
    double rel;          /**< (ours - paper) / |paper| (NAN if none) */
    char criterion[64];  /**< what counts as reproduced, e.g. "reproduced if within 10 %" */
    lf_verdict verdict;
    char note[1400]; /**< why it differs, ERRATA item, the model's own numbers */
    char fig[40];    /**< id of the report's figure that shows it ("" for none) */
} lf_repro_row;

/** A growable table of rows (zero-initialise; free with lf_repro_table_free). */
typedef struct lf_repro_table {
    lf_repro_row *r;
    int n, cap;
} lf_repro_table;

/** Append a row (id "R<n>", the texts given, numbers NAN, verdict not computed) and return
 *  it, or NULL when memory runs out (the table is left as it was). Not thread-safe on the
 *  same @p t. */
LF_API lf_repro_row *lf_repro_row_add(lf_repro_table *t, const char *source, const char *quantity,
                                      const char *unit);
/** Compare ours with the paper's number: fills the paper, ours and difference texts (with
 *  @p sig significant digits, unless a text was set already), the criterion "reproduced if
 *  within <rtol> %" and the verdict: reproduced when |ours - paper| <= rtol |paper|,
 *  otherwise @p otherwise (LF_VERDICT_DIFFERS or LF_VERDICT_CANNOT); a non-finite @p ours
 *  gives "not computed". */
LF_API void lf_repro_row_compare(lf_repro_row *row, double paper, double ours, double rtol, int sig,
                                 lf_verdict otherwise);
/** Append a sentence to the row's note (a space between sentences; nothing once full).
 *  NULL-safe. */
LF_API void lf_repro_row_note(lf_repro_row *row, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/** A row for a result the paper only plots (figure @p fig): verdict "cannot be
 *  reproduced", ours summarised by @p ours. NULL when memory runs out. */
LF_API lf_repro_row *lf_repro_row_plotted(lf_repro_table *t, const char *source,
                                          const char *quantity, const char *fig, const char *ours);
/** @p v with @p sig significant digits into @p buf (@p n bytes), never "nan" or "-0": a
 *  non-finite value gives an em dash (UTF-8). Returns @p buf. */
LF_API const char *lf_repro_num(char *buf, size_t n, double v, int sig);
/** Free the rows of @p t (NULL-safe) and zero it. */
LF_API void lf_repro_table_free(lf_repro_table *t);

/** The comparison rows of @p res for @p base (the model the cases were run
 *  from), in order: the ballistic leap's five rows (when it ran), the no-leap
 *  row (when it ran), three rows per leap case that ran. Rows already in @p t
 *  are freed first; free the table with lf_repro_table_free. Thread-safe on distinct @p t, no
 *  printing; returns LF_ENOMEM (with the rows so far) when memory runs out. */
LF_API lf_status lf_repro_table_build(const struct lf_model *base, const lf_repro_results *res,
                                      lf_repro_table *t, lf_error *err);

/* ---- the report's reproduction table -------------------------------------------- */

/** Append the reproduction rows of the paper's leg linkages to @p t: Freudenstein's
 *  constants (eq. (1), ERRATA #1) and the Grashof class of the graphical and the analytical
 *  linkage (ERRATA #2, #3), classified by computation. Thread-safe on distinct @p t. */
LF_API void lf_repro_rows_linkage(lf_repro_table *t);

/** The analytical synthesis of §3.2.2 redone through three poses of a leg. */
typedef struct lf_repro_synthesis {
    int ran;               /**< the three poses were assembled */
    int failed_pose;       /**< the pose (0..2) that could not be, when !ran */
    double th2[3], th4[3]; /**< crank and rocker angles of the poses, rad */
    lf_pose poses[3];      /**< the coupler point and angle at the poses */
    int fgen_ok;           /**< Freudenstein function generation (LF_FGEN_NORTON) succeeded */
    lf_fgen fg;            /**< its result */
    lf_error fgen_err;     /**< its error, when !fgen_ok */
    int mgen_ok;           /**< three-position motion generation (inversion) succeeded */
    lf_mgen mg;            /**< its result */
    lf_error mgen_err;     /**< its error, when !mgen_ok */
} lf_repro_synthesis;

/** Synthesise through the poses of @p fb on branch @p br at crank angles @p pose_rad, the
 *  coupler point at distance @p cp_m from A and angle @p cd_rad from A->B: function
 *  generation through the (theta2, theta4) pairs with @p fb's ground, and motion generation
 *  through the coupler poses with O2, O4 fixed. LF_EMODEL when a pose cannot be assembled
 *  (s->failed_pose); LF_OK otherwise, the two syntheses' own failures left in s. Pure,
 *  thread-safe. */
LF_API lf_status lf_repro_synthesis_run(const lf_fourbar *fb, lf_branch br,
                                        const double pose_rad[3], double cp_m, double cd_rad,
                                        lf_repro_synthesis *s, lf_error *err);
/** Append the synthesis row (the analytical linkage's crank, coupler and rocker against
 *  function generation through the poses of @p fb; within 0.05 mm each) to @p t. */
LF_API void lf_repro_rows_synthesis(lf_repro_table *t, const lf_fourbar *fb,
                                    const lf_repro_synthesis *s);

/** The wing alone at the paper's Fig. 12 condition: the configured wing made elliptical
 *  with aspect ratio LF_PAPER_MST_AR and LF_PAPER_MST_STRIPS strips (the area kept),
 *  flapping at LF_PAPER_MST_HZ at LF_PAPER_MST_U_M_S over [sim] cycles (at least 3), with
 *  its time series (n samples; N strips per wing). */
typedef struct lf_repro_wing {
    int ran;                     /**< the run succeeded */
    char why[LF_ERROR_MSG_SIZE]; /**< why not, when !ran */
    lf_wing *w;                  /**< the wing (owned) */
    lf_wing_info info;
    lf_aero_case_def c; /**< the case flown */
    lf_aero_summary sum;
    int n, N;
    double *t, *lift, *thrust, *cl, *ct, *beta; /**< n samples each */
    double *strips;   /**< n x 2 N x LF_STRIP_NCOMP strip forces (lf_aero_series) */
    double *attached; /**< n x N attached fractions */
    double *mem;      /**< the one allocation behind the series (owned) */
} lf_repro_wing;

/** Run the wing of @p m at the paper's Fig. 12 condition into @p wr (free it with
 *  lf_repro_wing_free whatever the result). LF_OK, or LF_EMODEL with the reason (also in
 *  wr->why). Thread-safe on distinct @p wr, no printing. */
LF_API lf_status lf_repro_wing_run(const struct lf_model *m, lf_repro_wing *wr, lf_error *err);
/** Free @p wr's wing and series (NULL-safe, idempotent). */
LF_API void lf_repro_wing_free(lf_repro_wing *wr);

/** Append the reproduction rows of the wing to @p t: the weight of §5 eq. (11) from @p m's
 *  [size] lift coefficient, the thin-aerofoil C_L, the paper's planform numbers (Table 1),
 *  and from @p wr the strip forces and Fig. 12 (a "not computed" row when !wr->ran). Rows
 *  name the report's figures (fig). Thread-safe on distinct @p t. */
LF_API void lf_repro_rows_wing(lf_repro_table *t, const struct lf_model *m,
                               const lf_repro_wing *wr);

/** Append the reproduction rows of the vehicle's masses (Table 1, the abstract), the spring
 *  (§6.1, with the stiffness the leap stage sizes for the paper's 10 m/s) and the ballistic
 *  leap (§2, §6.1, Fig. 10) to @p t, from @p leap (NULL when it was not simulated; @p why
 *  then says why) and its @p nsamples samples (lf_repro_ballistic_run gives both). Rows
 *  name the report's figures (fig). No printing; a row that cannot be allocated is left
 *  out. Thread-safe on distinct @p t. */
LF_API void lf_repro_rows_leap(lf_repro_table *t, const struct lf_model *m,
                               const lf_leap_result *leap, const lf_leap_sample *samples,
                               size_t nsamples, const char *why);

/** Append the reproduction rows of the paper's flights to @p t: the leap cases of @p res
 *  (those wanted) against §6.2 and Figs. 13-14, the abstract's cases (ERRATA #14), the
 *  wings flapping with no leap (@p nl, NULL when [run] no_leap is off), and the design
 *  space the paper swept against the ranges @p m's configuration accepts. Rows name the
 *  report's figures (fig). No printing; a row that cannot be allocated is left out.
 *  Thread-safe on distinct @p t. */
LF_API void lf_repro_rows_flights(lf_repro_table *t, const struct lf_model *m,
                                  const lf_repro_results *res, const lf_repro_noleap *nl);

#ifdef __cplusplus
}
#endif
#endif
