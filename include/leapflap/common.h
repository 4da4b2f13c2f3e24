/* SPDX-License-Identifier: MIT */
/**
 * @file common.h
 * @brief Status codes, the error record, version and export macros shared by
 *        every stage of libleapflap.
 *
 * Every fallible function returns an ::lf_status and, when given a non-NULL
 * ::lf_error, fills it with a sentence that says what went wrong, naming the
 * quantity, its value and the allowed range. The library never prints and
 * never exits.
 *
 * What is checked: numbers and the fields of definition structs, on entry
 * (ranges, finiteness, enum values, list counts against their capacity), and
 * results that come out non-finite; a bad one gives LF_EINVAL, not a crash
 * or a NaN result. What is not:
 * pointer arguments. Unless a function's comment says that a pointer may be
 * NULL (the ::lf_error record always may), passing NULL, or a pointer to too
 * little storage, is a programming error, as in the C library. GSL's error
 * handler is the embedding program's: call lf_init() (embed.h) once
 * for the two unpredictable GSL failures to come back as LF_ESOLVER
 * (docs/numerics.md); the host program need not include GSL.
 *
 * Ownership and thread safety: lf_error_set and lf_error_clear write only the
 * record they are given; lf_status_name and lf_version return static strings
 * (never freed). All are thread-safe, except lf_linalg_cli_init (see there).
 */
#ifndef LEAPFLAP_COMMON_H
#define LEAPFLAP_COMMON_H

#include <stddef.h>

/* LF_VERSION_MAJOR, _MINOR, _PATCH and LF_VERSION_STRING, written by CMake from project(VERSION) */
#include "leapflap/version.h"

#ifdef __cplusplus
extern "C" {
#endif

#if defined(LEAPFLAP_BUILD) && defined(__GNUC__)
#define LF_API __attribute__((visibility("default")))
#else
#define LF_API
#endif

/**
 * The status codes, one row each: X(name, value, text, token, input).
 * 0 is success. text: the English name lf_status_name() gives; token: the one
 * word lf_sweep_status_token() gives (a sweep's CSV); input: 1 when the caller's
 * input is at fault (the CLI exits 2), 0 when the computation failed (exit 1).
 *  - LF_EINVAL: invalid input: out of range, inconsistent, malformed
 *  - LF_EIO: a file could not be read or written
 *  - LF_ENOMEM: an allocation failed
 *  - LF_EASSEMBLY: a linkage cannot be assembled at the requested pose
 *  - LF_ESINGULAR: a singular system (collinear points, coincident poses)
 *  - LF_ESOLVER: an integrator or root finder failed
 *  - LF_EMODEL: the model ran but its outcome is a failure (no lift-off, crash, no trim)
 *  - LF_ENOTFOUND: unknown key, section or name
 */
#define LF_STATUS_LIST(X)                                                                          \
    X(LF_OK, 0, "ok", "ok", 0)                                                                     \
    X(LF_EINVAL, 1, "invalid input", "invalid", 1)                                                 \
    X(LF_EIO, 2, "input/output error", "io", 1)                                                    \
    X(LF_ENOMEM, 3, "out of memory", "nomem", 0)                                                   \
    X(LF_EASSEMBLY, 4, "linkage cannot be assembled", "assembly", 1)                               \
    X(LF_ESINGULAR, 5, "singular configuration", "singular", 1)                                    \
    X(LF_ESOLVER, 6, "solver failure", "solver", 0)                                                \
    X(LF_EMODEL, 7, "model outcome failure", "model", 0)                                           \
    X(LF_ENOTFOUND, 8, "not found", "notfound", 1)

/** Status codes (LF_STATUS_LIST). */
typedef enum lf_status {
#define LF_STATUS_ENUM_(name, value, text, token, input) name = value,
    LF_STATUS_LIST(LF_STATUS_ENUM_)
#undef LF_STATUS_ENUM_
} lf_status;

/** Size of the message buffer in ::lf_error. */
#define LF_ERROR_MSG_SIZE 512

/** An error record: a status and a human sentence. */
typedef struct lf_error {
    lf_status code;
    char msg[LF_ERROR_MSG_SIZE];
} lf_error;

/** Fill @p err (if non-NULL) with @p code and a printf-style message; returns @p code. */
LF_API lf_status lf_error_set(lf_error *err, lf_status code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/** Reset @p err to LF_OK with an empty message. */
LF_API void lf_error_clear(lf_error *err);

/** A constant English name for a status ("invalid input", ...). */
LF_API const char *lf_status_name(lf_status code);

/** The library's version string, e.g. "0.1.0". */
LF_API const char *lf_version(void);

/** The one process-wide setting a program using libleapflap should make, once,
 *  from main() before any other call and before any thread starts: GSL's
 *  error handler off, so that the two GSL errors the library cannot check
 *  beforehand (an allocation failure inside the nonsymmetric eigensolver, a
 *  QR iteration that does not converge) come back as LF_ENOMEM / LF_ESOLVER
 *  instead of calling abort(). Not thread-safe (it changes a global of GSL);
 *  the library itself never calls it. Cannot fail. The same as lf_init()
 *  (include/leapflap/embed.h), which a host program calls; kept for the CLI. */
LF_API void lf_linalg_cli_init(void);

/** Standard gravity used throughout unless a stage says otherwise, m/s^2. */
#define LF_G0 9.81

#ifdef __cplusplus
}
#endif
#endif
