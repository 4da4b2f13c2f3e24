# SPDX-License-Identifier: MIT
"""The C declarations of libleapflap's embedding API (include/leapflap/embed.h) for cffi's
ABI mode: only opaque handles, strings and double arrays cross, so no struct layout is
repeated here."""
import os

import cffi

CDEF = """
typedef enum lf_status { LF_OK = 0, LF_EINVAL = 1, LF_EIO = 2, LF_ENOMEM = 3,
    LF_EASSEMBLY = 4, LF_ESINGULAR = 5, LF_ESOLVER = 6, LF_EMODEL = 7,
    LF_ENOTFOUND = 8 } lf_status;
typedef struct lf_error { lf_status code; char msg[512]; } lf_error;
typedef struct lf_session lf_session;
const char *lf_version(void);
const char *lf_status_name(lf_status code);
void lf_init(void);
void lf_free(void *p);
lf_status lf_session_create(const char *config_path, lf_session **out, lf_error *err);
void lf_session_free(lf_session *s);
lf_status lf_session_clone(const lf_session *s, lf_session **out, lf_error *err);
lf_status lf_session_set(lf_session *s, const char *assignment, lf_error *err);
lf_status lf_session_load_string(lf_session *s, const char *text, const char *name,
                                 lf_error *err);
lf_status lf_session_config_dump(const lf_session *s, char **text, lf_error *err);
lf_status lf_session_get(const lf_session *s, const char *key, double *value, lf_error *err);
lf_status lf_session_leap(const lf_session *s, char **json, double **series, size_t *nrows,
                          lf_error *err);
int lf_leap_series_ncols(void);
const char *lf_leap_series_name(int c);
lf_status lf_session_sweep(const lf_session *s, const char *stage, const char *const *vary,
                           int nvary, int nthreads, char **csv, lf_error *err);
"""

ffi = cffi.FFI()
ffi.cdef(CDEF)


def _find_library():
    env = os.environ.get("LEAPFLAP_LIBRARY")
    if env:
        return env
    here = os.path.dirname(os.path.abspath(__file__))
    try:
        from . import _paths  # written by CMake (build tree or install)
    except ImportError:
        return "libleapflap.so.0"
    return os.path.normpath(os.path.join(here, _paths.LIBRARY))


lib = ffi.dlopen(_find_library())
lib.lf_init()
