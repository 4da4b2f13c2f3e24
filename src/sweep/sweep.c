/* SPDX-License-Identifier: MIT */
/* Sweep definitions: axes parsed from "section.key=..." specs, checked
 * against the configuration system, the grid or Latin-hypercube case table,
 * the model of case i, and the definition's identity (hash). */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "sweep/sweep_internal.h"

enum { AX_RANGE, AX_INTERVAL, AX_LIST };

typedef struct axis {
    char name[160];   /* "section.key" as typed */
    char section[64]; /* "wing" */
    char key[96];     /* "theta_a_deg" */
    const lf_param *param;
    int kind; /* AX_* */
    double start, stop;
    long count;          /* AX_RANGE: number of values; AX_LIST: number of items */
    char **items;        /* AX_LIST: the items as typed (trimmed) */
    double *item_values; /* AX_LIST: numeric value or NaN */
    int numeric;         /* every value is a number */
} axis;

struct lf_sweep {
    void *base; /* the base struct (a model) */
    size_t size;
    lfi_sweep_bind_fn bind;
    lf_config cfg; /* bound to base */
    int naxes;
    axis ax[LF_SWEEP_MAX_AXES];
    int lhs;
    long samples;
    uint64_t seed;
    int prepared;
    long ncases;
    long stride[LF_SWEEP_MAX_AXES]; /* grid: case index step of each axis */
    long *perm;                     /* LHS: stratum of case i on axis a at [a * samples + i] */
    double *offset;                 /* LHS: position inside the stratum, [0, 1) */
};

static lf_status bind_model(void *obj, lf_config *cfg, lf_error *err)
{
    return lf_model_bind(obj, cfg, err);
}

lf_status lfi_sweep_create_generic(const void *base, size_t size, lfi_sweep_bind_fn bind,
                                   lf_sweep **out, lf_error *err)
{
    *out = NULL;
    lf_sweep *s = calloc(1, sizeof *s);
    void *copy = malloc(size ? size : 1);
    if (!s || !copy) {
        free(s);
        free(copy);
        return lf_error_set(err, LF_ENOMEM, "sweep: out of memory creating the definition");
    }
    memcpy(copy, base, size);
    s->base = copy;
    s->size = size;
    s->bind = bind;
    lf_status st = bind(copy, &s->cfg, err);
    if (st != LF_OK) {
        free(copy);
        free(s);
        return st;
    }
    *out = s;
    return LF_OK;
}

lf_status lf_sweep_create(const lf_model *base, lf_sweep **out, lf_error *err)
{
    return lfi_sweep_create_generic(base, sizeof *base, bind_model, out, err);
}

static void axis_free(axis *x)
{
    for (long k = 0; x->items && k < x->count; k++) {
        free(x->items[k]);
    }
    free(x->items);
    free(x->item_values);
    memset(x, 0, sizeof *x);
}

void lf_sweep_free(lf_sweep *s)
{
    if (!s) {
        return;
    }
    for (int a = 0; a < s->naxes; a++) {
        axis_free(&s->ax[a]);
    }
    free(s->perm);
    free(s->offset);
    free(s->base);
    free(s);
}

/* ---- parsing ---------------------------------------------------------------- */

/* Copy [b, e) without surrounding spaces into buf; returns its length or -1 if too long. */
static long trimmed(const char *b, const char *e, char *buf, size_t n)
{
    while (b < e && isspace((unsigned char)*b)) {
        b++;
    }
    while (e > b && isspace((unsigned char)e[-1])) {
        e--;
    }
    size_t len = (size_t)(e - b);
    if (len + 1 > n) {
        return -1;
    }
    memcpy(buf, b, len);
    buf[len] = '\0';
    return (long)len;
}

/* A number as a configuration value reads one (lf_parse_decimal): 0 and *out;
 * otherwise -1 and *why. -2 instead when C would read the text as a number
 * all the same (nan, inf, hexadecimal, beyond the range of a double): the
 * text is a number, but not one that a key accepts. */
static int parse_finite(const char *text, double *out, const char **why)
{
    if (lf_parse_decimal(text, out, why) == LF_OK) {
        return 0;
    }
    char *e = NULL;
    (void)strtod(text, &e);
    return e != text && *e == '\0' ? -2 : -1;
}

static lf_status parse_number_part(const axis *x, const char *what, const char *text, double *out,
                                   lf_error *err)
{
    const char *why = "";
    if (parse_finite(text, out, &why) != 0) {
        return lf_error_set(err, LF_EINVAL,
                            "--vary %s: %s '%s' is %s (expected start:stop:count or a,b,c)",
                            x->name, what, text, why);
    }
    return LF_OK;
}

static lf_status parse_range(axis *x, const char *rest, lf_error *err)
{
    char part[3][128];
    int nparts = 0;
    const char *b = rest;
    for (;;) {
        const char *c = strchr(b, ':');
        const char *e = c ? c : b + strlen(b);
        if (nparts == 3) {
            return lf_error_set(err, LF_EINVAL,
                                "--vary %s=%s: too many ':' (expected start:stop:count, or "
                                "start:stop with --samples)",
                                x->name, rest);
        }
        if (trimmed(b, e, part[nparts], sizeof part[0]) <= 0) {
            return lf_error_set(err, LF_EINVAL,
                                "--vary %s=%s: empty range part %d (expected start:stop:count)",
                                x->name, rest, nparts + 1);
        }
        nparts++;
        if (!c) {
            break;
        }
        b = c + 1;
    }
    if (nparts < 2) {
        return lf_error_set(err, LF_EINVAL, "--vary %s=%s: expected start:stop:count", x->name,
                            rest);
    }
    lf_status st = parse_number_part(x, "start", part[0], &x->start, err);
    if (st == LF_OK) {
        st = parse_number_part(x, "stop", part[1], &x->stop, err);
    }
    if (st != LF_OK) {
        return st;
    }
    x->numeric = 1;
    if (nparts == 2) {
        x->kind = AX_INTERVAL;
        x->count = 0;
        return LF_OK;
    }
    double c = 0;
    const char *why = "";
    if (parse_finite(part[2], &c, &why) != 0) {
        return lf_error_set(err, LF_EINVAL, "--vary %s=%s: count '%s' is %s (allowed: 1 to %ld)",
                            x->name, rest, part[2], why, LF_SWEEP_MAX_CASES);
    }
    if (c != floor(c)) {
        return lf_error_set(err, LF_EINVAL,
                            "--vary %s=%s: count '%s' is not a whole number (allowed: 1 to %ld)",
                            x->name, rest, part[2], LF_SWEEP_MAX_CASES);
    }
    if (c <= 0) {
        return lf_error_set(err, LF_EINVAL,
                            "--vary %s=%s: count %s gives no cases (allowed: 1 to %ld values)",
                            x->name, rest, part[2], LF_SWEEP_MAX_CASES);
    }
    if (c > (double)LF_SWEEP_MAX_CASES) {
        return lf_error_set(err, LF_EINVAL, "--vary %s=%s: count %s exceeds %ld", x->name, rest,
                            part[2], LF_SWEEP_MAX_CASES);
    }
    if (c > 1 && x->start == x->stop) {
        return lf_error_set(err, LF_EINVAL,
                            "--vary %s=%s: empty range: start equals stop with count %s (give "
                            "%s=%s for one value)",
                            x->name, rest, part[2], x->name, part[0]);
    }
    x->kind = AX_RANGE;
    x->count = (long)c;
    return LF_OK;
}

static lf_status parse_list(axis *x, const char *rest, lf_error *err)
{
    long n = 1;
    for (const char *p = rest; *p; p++) {
        n += *p == ',';
    }
    x->items = calloc((size_t)n, sizeof *x->items);
    x->item_values = calloc((size_t)n, sizeof *x->item_values);
    if (!x->items || !x->item_values) {
        return lf_error_set(err, LF_ENOMEM, "--vary %s: out of memory for %ld values", x->name, n);
    }
    x->kind = AX_LIST;
    x->numeric = 1;
    const char *b = rest;
    for (long k = 0; k < n; k++) {
        const char *c = strchr(b, ',');
        const char *e = c ? c : b + strlen(b);
        size_t cap = (size_t)(e - b) + 1;
        x->items[k] = malloc(cap);
        if (!x->items[k]) {
            x->count = k;
            return lf_error_set(err, LF_ENOMEM, "--vary %s: out of memory", x->name);
        }
        x->count = k + 1;
        if (trimmed(b, e, x->items[k], cap) <= 0) {
            return lf_error_set(err, LF_EINVAL,
                                "--vary %s=%s: value %ld of the list is empty (expected a,b,c)",
                                x->name, rest, k + 1);
        }
        const char *why = "";
        int rc = parse_finite(x->items[k], &x->item_values[k], &why);
        if (rc == -2) {
            return lf_error_set(err, LF_EINVAL, "--vary %s=%s: value %ld '%s' is %s", x->name, rest,
                                k + 1, x->items[k], why);
        }
        if (rc != 0) {
            x->item_values[k] = NAN;
            x->numeric = 0;
        }
        b = c ? c + 1 : e;
    }
    return LF_OK;
}

lf_status lf_sweep_add_vary(lf_sweep *s, const char *spec, lf_error *err)
{
    if (s->prepared) {
        return lf_error_set(err, LF_EINVAL, "--vary %s: the sweep is already prepared", spec);
    }
    if (s->naxes >= LF_SWEEP_MAX_AXES) {
        return lf_error_set(err, LF_EINVAL, "--vary %s: at most %d axes in one sweep", spec,
                            LF_SWEEP_MAX_AXES);
    }
    const char *eq = strchr(spec, '=');
    axis *x = &s->ax[s->naxes];
    memset(x, 0, sizeof *x);
    if (!eq || trimmed(spec, eq, x->name, sizeof x->name) <= 0) {
        return lf_error_set(err, LF_EINVAL,
                            "--vary '%s': expected section.key=start:stop:count or "
                            "section.key=a,b,c",
                            spec);
    }
    const char *dot = strchr(x->name, '.');
    if (!dot || dot == x->name || dot[1] == '\0' ||
        trimmed(x->name, dot, x->section, sizeof x->section) <= 0 ||
        trimmed(dot + 1, x->name + strlen(x->name), x->key, sizeof x->key) <= 0) {
        return lf_error_set(err, LF_EINVAL,
                            "--vary '%s': the key must be section.key, e.g. "
                            "wing.frequency_hz",
                            spec);
    }
    void *pbase = NULL;
    x->param = lf_config_find(&s->cfg, x->section, x->key, &pbase, NULL);
    if (!x->param) {
        return lf_error_set(err, LF_ENOTFOUND,
                            "--vary %s: unknown key (see `leapflap config dump` for the sections "
                            "and keys; _deg, _mm and _g spellings are accepted)",
                            x->name);
    }
    if (x->param->type == LF_PT_DLIST) {
        return lf_error_set(err, LF_EINVAL, "--vary %s: a list-valued key cannot be swept",
                            x->name);
    }
    for (int a = 0; a < s->naxes; a++) {
        if (s->ax[a].param == x->param) {
            return lf_error_set(err, LF_EINVAL, "--vary %s: the key is already swept as %s",
                                x->name, s->ax[a].name);
        }
    }
    char rest[4096];
    if (trimmed(eq + 1, eq + strlen(eq), rest, sizeof rest) < 0) {
        return lf_error_set(err, LF_EINVAL, "--vary %s: the value list is longer than %zu bytes",
                            x->name, sizeof rest - 1);
    }
    if (rest[0] == '\0') {
        return lf_error_set(err, LF_EINVAL,
                            "--vary %s=: empty range (expected start:stop:count or a,b,c)",
                            x->name);
    }
    int is_range = strchr(rest, ':') != NULL;
    if (is_range && (x->param->type == LF_PT_BOOL || x->param->type == LF_PT_ENUM)) {
        return lf_error_set(err, LF_EINVAL,
                            "--vary %s=%s: an on/off or choice key takes a list (e.g. %s=a,b)",
                            x->name, rest, x->name);
    }
    lf_status st = is_range ? parse_range(x, rest, err) : parse_list(x, rest, err);
    if (st != LF_OK) {
        axis_free(x);
        return st;
    }
    s->naxes++;
    return LF_OK;
}

lf_status lf_sweep_set_lhs(lf_sweep *s, long samples, uint64_t seed, lf_error *err)
{
    if (samples < 1 || samples > LF_SWEEP_MAX_CASES) {
        return lf_error_set(err, LF_EINVAL, "--samples %ld: allowed 1 to %ld", samples,
                            LF_SWEEP_MAX_CASES);
    }
    s->lhs = 1;
    s->samples = samples;
    s->seed = seed;
    return LF_OK;
}

/* ---- case values -------------------------------------------------------- */

/* Position in [0, 1) of case i on LHS axis a. */
static double lhs_fraction(const lf_sweep *s, long i, int a)
{
    size_t k = (size_t)a * (size_t)s->samples + (size_t)i;
    return ((double)s->perm[k] + s->offset[k]) / (double)s->samples;
}

/* The value of axis @p x at grid index @p j (AX_RANGE): both ends exact, and
 * the product j * (stop - start) formed before the division so that
 * whole-number ranges (0:10:11) give whole numbers. */
static double range_value(const axis *x, long j)
{
    if (j == 0) {
        return x->start;
    }
    if (j == x->count - 1) {
        return x->stop;
    }
    return x->start + ((double)j * (x->stop - x->start)) / (double)(x->count - 1);
}

/* Text and number of axis a in case i, no checks (the case table exists). */
static void value_of(const lf_sweep *s, long i, int a, char *text, size_t n, double *value)
{
    const axis *x = &s->ax[a];
    double v = NAN;
    if (!s->lhs) {
        long j = (i / s->stride[a]) % x->count;
        if (x->kind == AX_LIST) {
            snprintf(text, n, "%s", x->items[j]);
            v = x->item_values[j];
        } else {
            v = range_value(x, j);
            lf_format_double(v, text, n);
        }
    } else {
        double f = lhs_fraction(s, i, a);
        if (x->kind == AX_LIST) {
            long j = (long)floor(f * (double)x->count);
            j = j < x->count ? j : x->count - 1;
            snprintf(text, n, "%s", x->items[j]);
            v = x->item_values[j];
        } else if (x->param->type == LF_PT_INT) {
            /* integers start..stop (ordered), each with the same chance */
            double lo = fmin(x->start, x->stop), hi = fmax(x->start, x->stop);
            v = fmin(floor(lo + f * (hi - lo + 1.0)), hi);
            lf_format_double(v, text, n);
        } else {
            v = x->start * (1.0 - f) + x->stop * f;
            lf_format_double(v, text, n);
        }
    }
    if (value) {
        *value = v;
    }
}

lf_status lf_sweep_case_value(const lf_sweep *s, long i, int a, char *text, size_t n, double *value,
                              lf_error *err)
{
    if (!s->prepared || i < 0 || i >= s->ncases || a < 0 || a >= s->naxes) {
        return lf_error_set(err, LF_EINVAL, "sweep: no case %ld axis %d (%ld cases, %d axes)", i, a,
                            s->ncases, s->naxes);
    }
    value_of(s, i, a, text, n, value);
    return LF_OK;
}

lf_status lfi_sweep_case_object(const lf_sweep *s, long i, void *obj, lf_error *err)
{
    if (!s->prepared || i < 0 || i >= s->ncases) {
        return lf_error_set(err, LF_EINVAL, "sweep: no case %ld (%ld cases)", i, s->ncases);
    }
    memcpy(obj, s->base, s->size);
    lf_config cfg;
    lf_status st = s->bind(obj, &cfg, err);
    for (int a = 0; a < s->naxes && st == LF_OK; a++) {
        char text[256], where[200];
        value_of(s, i, a, text, sizeof text, NULL);
        snprintf(where, sizeof where, "case %ld --vary %s", i, s->ax[a].name);
        st = lf_config_apply(&cfg, s->ax[a].section, s->ax[a].key, text, where, err);
    }
    return st;
}

lf_status lf_sweep_case_model(const lf_sweep *s, long i, lf_model *m, lf_error *err)
{
    if (s->size != sizeof *m) {
        return lf_error_set(err, LF_EINVAL, "sweep: not a sweep over models");
    }
    return lfi_sweep_case_object(s, i, m, err);
}

/* ---- preparation ---------------------------------------------------------- */

/* Apply one value of an axis to a scratch copy of the base, so every value
 * the sweep will use is checked by the configuration system before any case
 * runs (range, integer, choice), with its own message. */
static lf_status check_value(const lf_sweep *s, void *scratch, const axis *x, const char *text,
                             lf_error *err)
{
    memcpy(scratch, s->base, s->size);
    lf_config cfg;
    lf_status st = s->bind(scratch, &cfg, err);
    if (st == LF_OK) {
        char where[200];
        snprintf(where, sizeof where, "--vary %s", x->name);
        st = lf_config_apply(&cfg, x->section, x->key, text, where, err);
    }
    return st;
}

static lf_status check_axis(const lf_sweep *s, void *scratch, const axis *x, lf_error *err)
{
    char text[256];
    lf_status st = LF_OK;
    if (x->kind == AX_LIST) {
        for (long k = 0; k < x->count && st == LF_OK; k++) {
            st = check_value(s, scratch, x, x->items[k], err);
        }
    } else if (x->kind == AX_RANGE && x->param->type == LF_PT_DOUBLE) {
        /* the values lie between the ends, and an allowed set is an interval */
        lf_format_double(x->start, text, sizeof text);
        st = check_value(s, scratch, x, text, err);
        if (st == LF_OK) {
            lf_format_double(x->stop, text, sizeof text);
            st = check_value(s, scratch, x, text, err);
        }
    } else if (x->kind == AX_RANGE) {
        /* an integer key: every value must be a whole number */
        for (long j = 0; j < x->count && st == LF_OK; j++) {
            lf_format_double(range_value(x, j), text, sizeof text);
            st = check_value(s, scratch, x, text, err);
        }
    } else {
        if (x->start == x->stop) {
            return lf_error_set(err, LF_EINVAL,
                                "--vary %s: empty interval (start equals stop); a constant "
                                "belongs in the config or --set",
                                x->name);
        }
        lf_format_double(x->start, text, sizeof text);
        st = check_value(s, scratch, x, text, err);
        if (st == LF_OK) {
            lf_format_double(x->stop, text, sizeof text);
            st = check_value(s, scratch, x, text, err);
        }
        if (st == LF_OK && x->param->type == LF_PT_INT &&
            (x->start != floor(x->start) || x->stop != floor(x->stop))) {
            st = lf_error_set(err, LF_EINVAL, "--vary %s: an integer key needs whole bounds",
                              x->name);
        }
    }
    return st;
}

#define LFI_SWEEP_LHS_MAX_CELLS (1L << 26) /* samples x axes of a Latin hypercube: 1 GiB */

static lf_status build_lhs(lf_sweep *s, lf_error *err)
{
    size_t n = (size_t)s->samples, total = n * (size_t)s->naxes;
    /* the design is held in memory (a stratum and an offset per sample and axis):
     * an honest maximum instead of gigabytes that grow before anything runs */
    if (total > LFI_SWEEP_LHS_MAX_CELLS) {
        return lf_error_set(err, LF_EINVAL,
                            "--samples %ld with %d axes: the Latin hypercube would need %.3g GB "
                            "of memory (%zu bytes per sample and axis); at most %ld samples x "
                            "axes (1 GiB)",
                            s->samples, s->naxes,
                            (double)total * (double)(sizeof *s->perm + sizeof *s->offset) / 1e9,
                            sizeof *s->perm + sizeof *s->offset, (long)LFI_SWEEP_LHS_MAX_CELLS);
    }
    s->perm = malloc(total * sizeof *s->perm);
    s->offset = malloc(total * sizeof *s->offset);
    if (!s->perm || !s->offset) {
        return lf_error_set(err, LF_ENOMEM, "--samples %ld: out of memory for the design",
                            s->samples);
    }
    /* One stream for the whole design, axes in order: for each axis a
     * Fisher-Yates shuffle of the strata 0..N-1 (i from N-1 down to 1, swap
     * with a uniform j in [0, i]), then N offsets. */
    lfi_sweep_rng rng = {s->seed};
    for (int a = 0; a < s->naxes; a++) {
        long *p = s->perm + (size_t)a * n;
        double *o = s->offset + (size_t)a * n;
        for (size_t i = 0; i < n; i++) {
            p[i] = (long)i;
        }
        for (size_t i = n - 1; i > 0; i--) {
            size_t j = (size_t)lfi_sweep_rng_below(&rng, (uint64_t)i + 1);
            long t = p[i];
            p[i] = p[j];
            p[j] = t;
        }
        for (size_t i = 0; i < n; i++) {
            o[i] = lfi_sweep_rng_uniform(&rng);
        }
    }
    return LF_OK;
}

lf_status lf_sweep_prepare(lf_sweep *s, lf_error *err)
{
    if (s->prepared) {
        return LF_OK;
    }
    if (s->naxes == 0) {
        return lf_error_set(err, LF_EINVAL,
                            "sweep: nothing to vary (give at least one --vary section.key=...)");
    }
    for (int a = 0; a < s->naxes; a++) {
        const axis *x = &s->ax[a];
        if (s->lhs && x->kind == AX_RANGE) {
            return lf_error_set(err, LF_EINVAL,
                                "--vary %s: with --samples give an interval start:stop (no "
                                "count) or a list",
                                x->name);
        }
        if (!s->lhs && x->kind == AX_INTERVAL) {
            return lf_error_set(err, LF_EINVAL,
                                "--vary %s: a grid axis needs a count, start:stop:count (or use "
                                "--samples N for Latin-hypercube sampling)",
                                x->name);
        }
    }
    void *scratch = malloc(s->size ? s->size : 1);
    if (!scratch) {
        return lf_error_set(err, LF_ENOMEM, "sweep: out of memory");
    }
    lf_status st = LF_OK;
    for (int a = 0; a < s->naxes && st == LF_OK; a++) {
        st = check_axis(s, scratch, &s->ax[a], err);
    }
    free(scratch);
    if (st != LF_OK) {
        return st;
    }
    if (s->lhs) {
        st = build_lhs(s, err);
        if (st != LF_OK) {
            return st;
        }
        s->ncases = s->samples;
    } else {
        long n = 1;
        for (int a = s->naxes - 1; a >= 0; a--) {
            s->stride[a] = n;
            if (s->ax[a].count > LF_SWEEP_MAX_CASES / n) {
                return lf_error_set(err, LF_EINVAL,
                                    "sweep: the grid has more than %ld cases (reduce the counts)",
                                    LF_SWEEP_MAX_CASES);
            }
            n *= s->ax[a].count;
        }
        s->ncases = n;
    }
    s->prepared = 1;
    return LF_OK;
}

/* ---- accessors ------------------------------------------------------------ */

size_t lfi_sweep_object_size(const lf_sweep *s)
{
    return s->size;
}

long lf_sweep_ncases(const lf_sweep *s)
{
    return s->prepared ? s->ncases : 0;
}

int lf_sweep_naxes(const lf_sweep *s)
{
    return s->naxes;
}

const char *lf_sweep_axis_name(const lf_sweep *s, int a)
{
    return (a >= 0 && a < s->naxes) ? s->ax[a].name : "";
}

long lf_sweep_axis_count(const lf_sweep *s, int a)
{
    return (a >= 0 && a < s->naxes && !s->lhs) ? s->ax[a].count : 0;
}

int lf_sweep_axis_numeric(const lf_sweep *s, int a)
{
    return (a >= 0 && a < s->naxes) ? s->ax[a].numeric : 0;
}

int lf_sweep_is_lhs(const lf_sweep *s)
{
    return s->lhs;
}

/* ---- identity ---------------------------------------------------------------- */

typedef struct strbuf {
    char *p;
    size_t len, cap;
    int failed;
} strbuf;

static void sb_printf(strbuf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void sb_printf(strbuf *b, const char *fmt, ...)
{
    if (b->failed) {
        return;
    }
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        int w = vsnprintf(b->p ? b->p + b->len : NULL, b->p ? b->cap - b->len : 0, fmt, ap);
        va_end(ap);
        if (w < 0) {
            b->failed = 1;
            return;
        }
        if (b->p && b->len + (size_t)w < b->cap) {
            b->len += (size_t)w;
            return;
        }
        size_t cap = b->cap ? b->cap : 4096;
        while (cap <= b->len + (size_t)w) {
            cap *= 2;
        }
        char *q = realloc(b->p, cap);
        if (!q) {
            b->failed = 1;
            return;
        }
        b->p = q;
        b->cap = cap;
    }
}

static int is_swept(const lf_sweep *s, const lf_param *p)
{
    for (int a = 0; a < s->naxes; a++) {
        if (s->ax[a].param == p) {
            return 1;
        }
    }
    return 0;
}

char *lf_sweep_definition(const lf_sweep *s, const lf_case_eval *ev)
{
    strbuf b = {0};
    char t1[64], t2[64];
    sb_printf(&b, "leapflap sweep definition 1\nversion %s\nstage %s\nmetrics", lf_version(),
              ev ? ev->stage : "");
    for (int k = 0; ev && k < ev->nmetrics; k++) {
        sb_printf(&b, "%s%s", k ? "," : " ", ev->metrics[k]);
    }
    if (s->lhs) {
        sb_printf(&b, "\nsampling lhs samples %ld seed %llu\n", s->samples,
                  (unsigned long long)s->seed);
    } else {
        sb_printf(&b, "\nsampling grid\n");
    }
    for (int a = 0; a < s->naxes; a++) {
        const axis *x = &s->ax[a];
        lf_format_double(x->start, t1, sizeof t1);
        lf_format_double(x->stop, t2, sizeof t2);
        if (x->kind == AX_RANGE) {
            sb_printf(&b, "axis %s = %s:%s:%ld\n", x->name, t1, t2, x->count);
        } else if (x->kind == AX_INTERVAL) {
            sb_printf(&b, "axis %s = %s:%s\n", x->name, t1, t2);
        } else {
            sb_printf(&b, "axis %s =", x->name);
            for (long k = 0; k < x->count; k++) {
                sb_printf(&b, "%s%s", k ? "," : " ", x->items[k]);
            }
            sb_printf(&b, "\n");
        }
    }
    /* every base value that is not swept */
    for (int t = 0; t < s->cfg.nbind; t++) {
        const lf_param_table *tab = s->cfg.table[t];
        for (size_t r = 0; r < tab->nrows; r++) {
            const lf_param *p = &tab->rows[r];
            if (is_swept(s, p)) {
                continue;
            }
            char val[2048];
            lf_param_format(p, s->cfg.base[t], val, sizeof val);
            sb_printf(&b, "base %s.%s = %s\n", p->section, p->key, val);
        }
    }
    if (b.failed) {
        free(b.p);
        return NULL;
    }
    return b.p;
}

uint64_t lf_sweep_hash(const lf_sweep *s, const lf_case_eval *ev)
{
    char *d = lf_sweep_definition(s, ev);
    uint64_t h = d ? lfi_sweep_fnv1a(LFI_SWEEP_FNV_OFFSET, d, strlen(d)) : 0;
    free(d);
    return h;
}
