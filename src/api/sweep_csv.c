/* SPDX-License-Identifier: MIT */
/* A whole sweep of a session's model into one CSV text (lf_session_sweep, embed.h):
 * the rows `leapflap sweep` writes into sweep.csv, made by the library's writers. */
#include "leapflap/embed.h"
#include "leapflap/sweep.h"

#include "api_internal.h"

#include <stdio.h>
#include <stdlib.h>

static lf_status write_all(const lf_sweep *sw, const lf_case_eval *ev, long n,
                           const lf_case_result *res, const double *metrics, char **csv,
                           lf_error *err)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    if (!fp) {
        return lf_error_set(err, LF_ENOMEM, "sweep CSV: out of memory");
    }
    lf_status st = lf_sweep_write_header(sw, ev, fp);
    for (long i = 0; i < n && st == LF_OK; i++) {
        st = lf_sweep_write_row(sw, ev, i, &res[i], metrics + (size_t)i * (size_t)ev->nmetrics, fp);
    }
    if (fclose(fp) != 0 && st == LF_OK) {
        st = LF_ENOMEM;
    }
    if (st != LF_OK) {
        free(buf);
        return lf_error_set(err, st, "sweep CSV: %s while writing the rows", lf_status_name(st));
    }
    *csv = buf;
    return LF_OK;
}

lf_status lf_session_sweep(const lf_session *s, const char *stage, const char *const *vary,
                           int nvary, int nthreads, char **csv, lf_error *err)
{
    *csv = NULL;
    lf_sweep_stage stg;
    lf_status st = lf_sweep_stage_parse(stage, &stg, err);
    if (st != LF_OK) {
        return st;
    }
    if (nvary < 1 || nvary > LF_SWEEP_MAX_AXES) {
        return lf_error_set(err, LF_EINVAL, "sweep: %d axes; allowed 1 to %d", nvary,
                            LF_SWEEP_MAX_AXES);
    }
    lf_case_eval ev;
    st = lf_sweep_stage_eval(stg, &ev, err);
    if (st != LF_OK) {
        return st;
    }
    lf_sweep *sw = NULL;
    st = lf_sweep_create(lfi_api_session_model(s), &sw, err);
    for (int a = 0; a < nvary && st == LF_OK; a++) {
        st = lf_sweep_add_vary(sw, vary[a], err);
    }
    if (st == LF_OK) {
        st = lf_sweep_prepare(sw, err);
    }
    long n = st == LF_OK ? lf_sweep_ncases(sw) : 0;
    if (st == LF_OK && n > LF_SESSION_SWEEP_MAX_CASES) {
        st = lf_error_set(err, LF_EINVAL, "sweep: %ld cases; allowed at most %ld in one call", n,
                          (long)LF_SESSION_SWEEP_MAX_CASES);
    }
    lf_case_result *res = NULL;
    double *metrics = NULL;
    if (st == LF_OK) {
        res = calloc((size_t)n, sizeof *res);
        metrics = calloc((size_t)n * (size_t)ev.nmetrics + 1, sizeof *metrics);
        if (!res || !metrics) {
            st = lf_error_set(err, LF_ENOMEM, "sweep: out of memory for %ld cases", n);
        }
    }
    if (st == LF_OK) {
        st = lf_sweep_run(sw, &ev, 0, n, nthreads, res, metrics, err);
    }
    if (st == LF_OK) {
        st = write_all(sw, &ev, n, res, metrics, csv, err);
    }
    free(res);
    free(metrics);
    lf_sweep_free(sw);
    return st;
}
