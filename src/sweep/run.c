/* SPDX-License-Identifier: MIT */
/* Running cases in OpenMP threads and writing their CSV rows. Each case runs
 * on its own copy of the base model with its own error record; threads share
 * only the read-only sweep and evaluator, so a case's numbers do not depend
 * on the thread that computed it. */
#include <limits.h>
#include <math.h>
#include <omp.h>
#include <stdlib.h>
#include <string.h>

#include "sweep/sweep_internal.h"

void lf_format_double(double v, char *buf, size_t n)
{
    if (!buf || n == 0) {
        return; /* nowhere to write, not even the terminating NUL */
    }
    int prec = 1;
    for (; prec <= 17; prec++) {
        snprintf(buf, n, "%.*g", prec, v);
        if (strtod(buf, NULL) == v) {
            break;
        }
    }
    /* "%g" picks the exponent form when the exponent reaches the precision
     * (60 -> "6e+01"); the plain form with just enough digits may be shorter */
    const char *e = strchr(buf, 'e');
    if (e) {
        int x = atoi(e + 1);
        if (x >= prec && x < 17) {
            char plain[32];
            snprintf(plain, sizeof plain, "%.*g", x + 1, v);
            if (strlen(plain) <= strlen(buf)) {
                snprintf(buf, n, "%s", plain);
            }
        }
    }
}

const char *lf_sweep_status_token(lf_status s)
{
    switch (s) {
#define TOKEN_(name, value, text, token, input)                                                    \
    case name: return token;
        LF_STATUS_LIST(TOKEN_)
#undef TOKEN_
    }
    return "unknown";
}

/* Evaluate one case into res/metrics; never fails as a whole. */
static void run_case(const lf_sweep *s, const lf_case_eval *ev, long i, void *obj,
                     lf_case_result *res, double *metrics)
{
    lf_error e;
    lf_error_clear(&e);
    for (int k = 0; k < ev->nmetrics; k++) {
        metrics[k] = NAN;
    }
    lf_status st = obj ? lfi_sweep_case_object(s, i, obj, &e)
                       : lf_error_set(&e, LF_ENOMEM, "out of memory for the case's model");
    if (st == LF_OK) {
        st = ev->fn((const lf_model *)obj, ev->user, metrics, ev->nmetrics, &e);
    }
    res->status = st;
    if (e.msg[0]) {
        /* a failure's reason, or a sentence the evaluator left on success */
        memcpy(res->msg, e.msg, sizeof res->msg);
        res->msg[sizeof res->msg - 1] = '\0';
    } else if (st != LF_OK) {
        snprintf(res->msg, sizeof res->msg, "%s", lf_status_name(st));
    } else {
        res->msg[0] = '\0';
    }
}

/* Cases list[k] (or first + k when list is NULL), k < count, on nt threads. */
static lf_status run_many(const lf_sweep *s, const lf_case_eval *ev, long first, const long *list,
                          long count, int nthreads, lf_case_result *res, double *metrics,
                          lf_error *err)
{
    long n = lf_sweep_ncases(s);
    if (n == 0) {
        return lf_error_set(err, LF_EINVAL, "sweep: not prepared (call lf_sweep_prepare)");
    }
    if (!ev || !ev->fn || ev->nmetrics < 0) {
        return lf_error_set(err, LF_EINVAL, "sweep: no evaluator");
    }
    if (!list && (first < 0 || count < 0 || first > n - count)) {
        /* first + count - 1 may overflow: name first and count instead */
        return lf_error_set(err, LF_EINVAL,
                            "sweep: %ld cases from case %ld (first) outside 0..%ld (the sweep's "
                            "%ld cases)",
                            count, first, n - 1, n);
    }
    for (long k = 0; list && k < count; k++) {
        if (list[k] < 0 || list[k] >= n) {
            return lf_error_set(err, LF_EINVAL, "sweep: case %ld outside 0..%ld", list[k], n - 1);
        }
    }
    if (count == 0) {
        return LF_OK;
    }
    int nt = nthreads > 0 ? nthreads : omp_get_max_threads();
    if (nt > count) {
        nt = (int)count;
    }
    size_t size = lfi_sweep_object_size(s);
    int nm = ev->nmetrics;
#pragma omp parallel num_threads(nt)
    {
        void *obj = malloc(size ? size : 1);
#pragma omp for schedule(dynamic, 1)
        for (long k = 0; k < count; k++) {
            run_case(s, ev, list ? list[k] : first + k, obj, &res[k],
                     metrics + (size_t)k * (size_t)nm);
        }
        free(obj);
    }
    return LF_OK;
}

lf_status lf_sweep_run(const lf_sweep *s, const lf_case_eval *ev, long first, long count,
                       int nthreads, lf_case_result *res, double *metrics, lf_error *err)
{
    long n = lf_sweep_ncases(s);
    if (n > 0 && (first < 0 || count < 0 || first > n - count)) {
        if (count > 0 && first <= LONG_MAX - (count - 1)) {
            return lf_error_set(err, LF_EINVAL, "sweep: cases %ld..%ld outside 0..%ld", first,
                                first + (count - 1), n - 1);
        }
        return lf_error_set(err, LF_EINVAL,
                            "sweep: %ld cases (count) from case %ld (first) outside 0..%ld; "
                            "first and count must be >= 0 with first + count <= %ld",
                            count, first, n - 1, n);
    }
    return run_many(s, ev, first, NULL, count, nthreads, res, metrics, err);
}

lf_status lf_sweep_run_cases(const lf_sweep *s, const lf_case_eval *ev, const long *cases,
                             long count, int nthreads, lf_case_result *res, double *metrics,
                             lf_error *err)
{
    if (count < 0) {
        return lf_error_set(err, LF_EINVAL, "sweep: negative number of cases %ld", count);
    }
    return run_many(s, ev, 0, cases, count, nthreads, res, metrics, err);
}

/* ---- CSV ------------------------------------------------------------------ */

lf_status lf_sweep_write_header(const lf_sweep *s, const lf_case_eval *ev, FILE *out)
{
    fputs("case", out);
    for (int a = 0; a < lf_sweep_naxes(s); a++) {
        fprintf(out, ",%s", lf_sweep_axis_name(s, a));
    }
    fputs(",status", out);
    for (int k = 0; k < ev->nmetrics; k++) {
        fprintf(out, ",%s", ev->metrics[k]);
    }
    fputs(",message\n", out);
    return ferror(out) ? LF_EIO : LF_OK;
}

/* A quoted CSV field: quotes doubled, line breaks as spaces (one row a line). */
static void put_quoted(const char *t, FILE *out)
{
    fputc('"', out);
    for (const char *p = t; *p; p++) {
        if (*p == '"') {
            fputc('"', out);
        }
        fputc((*p == '\n' || *p == '\r') ? ' ' : *p, out);
    }
    fputc('"', out);
}

/* A CSV field, quoted only when it holds a comma, a quote or a line break. */
static void put_field(const char *t, FILE *out)
{
    if (strpbrk(t, ",\"\r\n")) {
        put_quoted(t, out);
    } else {
        fputs(t, out);
    }
}

lf_status lf_sweep_write_row(const lf_sweep *s, const lf_case_eval *ev, long i,
                             const lf_case_result *res, const double *metrics, FILE *out)
{
    char text[256];
    fprintf(out, "%ld", i);
    for (int a = 0; a < lf_sweep_naxes(s); a++) {
        lf_status st = lf_sweep_case_value(s, i, a, text, sizeof text, NULL, NULL);
        if (st != LF_OK) {
            return st;
        }
        fputc(',', out);
        put_field(text, out);
    }
    fprintf(out, ",%s", lf_sweep_status_token(res->status));
    for (int k = 0; k < ev->nmetrics; k++) {
        fputc(',', out);
        if (res->status == LF_OK && isfinite(metrics[k])) {
            lf_format_double(metrics[k], text, sizeof text);
            fputs(text, out);
        }
    }
    /* the message always quoted, so a message is never read as several fields */
    fputc(',', out);
    put_quoted(res->msg, out);
    fputc('\n', out);
    return ferror(out) ? LF_EIO : LF_OK;
}
