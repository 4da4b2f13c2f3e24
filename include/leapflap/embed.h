/* SPDX-License-Identifier: MIT */
/**
 * @file embed.h
 * @brief The API for embedding libleapflap in a host program (Python, Octave/MATLAB,
 *        C): one init call, one deallocator, and an opaque session that holds a
 *        model and its configuration and runs stages, returning the same JSON text
 *        as the CLI's `--json` (docs/python.md, docs/octave.md).
 *
 * Ownership: every `char *` and `double *` this header (and the `_buf` writers of
 * config.h and sweep.h) hands out is the caller's, freed with ::lf_free. A session
 * is the caller's from ::lf_session_create until ::lf_session_free.
 *
 * Thread safety: ::lf_init is not thread-safe (call it once, before threads start).
 * Every other function here may run concurrently with any other on *different*
 * sessions; calls on one session must not overlap (a session is not locked).
 */
#ifndef LEAPFLAP_EMBED_H
#define LEAPFLAP_EMBED_H

#include "leapflap/common.h"
#include "leapflap/leap.h"

#ifdef __cplusplus
extern "C" {
#endif

/** The one library-init call of a host program: switches GSL's abort-on-error
 *  handler off (the same as ::lf_linalg_cli_init, which now calls this), so that a
 *  GSL failure comes back as a status instead of abort(). Idempotent; not
 *  thread-safe (changes a process-wide setting of GSL): call once from the main
 *  thread before others start. Cannot fail. */
LF_API void lf_init(void);

/** Free memory that libleapflap returned to the caller (JSON text, buffers, series).
 *  NULL is allowed. Thread-safe. */
LF_API void lf_free(void *p);

/** An opaque model plus its bound configuration. */
typedef struct lf_session lf_session;

/** A new session with every stage's defaults, then the INI file @p config_path
 *  loaded (may be NULL: defaults only). *out is the caller's (::lf_session_free).
 *  LF_EINVAL/LF_EIO with the parser's message (file:line, key, value, range) on bad
 *  input, LF_ENOMEM; *out is NULL on error. Thread-safe. */
LF_API lf_status lf_session_create(const char *config_path, lf_session **out, lf_error *err);

/** Free @p s (NULL allowed). */
LF_API void lf_session_free(lf_session *s);

/** A copy of @p s (values only); *out is the caller's. LF_ENOMEM. */
LF_API lf_status lf_session_clone(const lf_session *s, lf_session **out, lf_error *err);

/** Apply "section.key=value" with the CLI's `--set` validation (::lf_config_set).
 *  On error the session keeps its earlier value of that key and stays usable. */
LF_API lf_status lf_session_set(lf_session *s, const char *assignment, lf_error *err);

/** Load INI text @p text (named @p name in messages) over the current values. */
LF_API lf_status lf_session_load_string(lf_session *s, const char *text, const char *name,
                                        lf_error *err);

/** The effective configuration as `leapflap config dump` writes it, into *text
 *  (NUL-terminated, the caller's: ::lf_free). */
LF_API lf_status lf_session_config_dump(const lf_session *s, char **text, lf_error *err);

/** Read one numeric value (enum/bool/int as double) by "section.key". */
LF_API lf_status lf_session_get(const lf_session *s, const char *key, double *value, lf_error *err);

/**
 * Run `leapflap leap` on the session's model: validation, spring sizing when
 * leap.target_speed_m_s > 0, the stance and the flight to touchdown. *json receives
 * the object `leapflap leap --json` prints (without the trailing newline: the
 * CLI's formatted text; parse it as JSON). When @p series is non-NULL it receives
 * the time series, row-major, *nrows rows of ::lf_leap_series_ncols columns (the
 * columns of leap.csv, named by ::lf_leap_series_name). All outputs are the
 * caller's (::lf_free); on error they are NULL and nothing is leaked. A leap that
 * does not lift off is LF_OK with "lifted_off": false (the CLI then exits 1).
 * The session is not modified (sizing works on a copy).
 */
LF_API lf_status lf_session_leap(const lf_session *s, char **json, double **series, size_t *nrows,
                                 lf_error *err);

/** The members of `leapflap leap --json` that describe the run @p r with spring @p sp
 *  (every key after "sizing"), as compact JSON object text in *json (the caller's:
 *  ::lf_free). The CLI's builder: the CLI merges this object into its output. LF_ENOMEM. */
LF_API lf_status lf_leap_result_json(const lf_leap_result *r, const lf_spring_def *sp, char **json,
                                     lf_error *err);

/** Most cases ::lf_session_sweep runs in one call. */
#define LF_SESSION_SWEEP_MAX_CASES 100000L

/**
 * Run a sweep of the session's model: stage "aero", "leap", "flight" or "full"
 * (::lf_sweep_stage_parse), @p nvary axes "section.key=a:b:n" or "=v1,v2,..."
 * (::lf_sweep_add_vary), @p nthreads OpenMP threads (<= 0: the default). *csv receives
 * the header and every row as `leapflap sweep` writes them in sweep.csv (the caller's:
 * ::lf_free). A failing case is a row with its status, not an error. LF_EINVAL for a
 * bad stage, axis or more than ::LF_SESSION_SWEEP_MAX_CASES cases; LF_ENOMEM.
 */
LF_API lf_status lf_session_sweep(const lf_session *s, const char *stage, const char *const *vary,
                                  int nvary, int nthreads, char **csv, lf_error *err);

/** The number of columns of the leap time series (= ::lf_leap_series_ncols). */
#define LF_LEAP_SERIES_NCOLS 29

/** The number of columns of the leap time series. */
LF_API int lf_leap_series_ncols(void);

/** The name of column @p c of the leap time series ("t_s", "phase", ...), or NULL. */
LF_API const char *lf_leap_series_name(int c);

/** Sample @p p as one row of the leap time series: ::lf_leap_series_ncols values into @p v,
 *  in the order of ::lf_leap_series_name (phase as a double). Thread-safe, allocates nothing. */
LF_API void lf_leap_series_row(const lf_leap_sample *p, double *v);

#ifdef __cplusplus
}
#endif
#endif
