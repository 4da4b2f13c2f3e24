/* SPDX-License-Identifier: MIT */
/* The sweep engine on a small fixture struct with its own parameter table and
 * a cheap deterministic evaluator (independent of the physics stages):
 * generator and hash against their published reference values, grid values
 * and order, unit spellings, Latin-hypercube stratification, every bad-input
 * error, failing cases recorded without stopping the sweep, 1 vs 2 threads
 * byte-identical, and the definition hash. */
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "leapflap/sweep.h"
#include "lf_test.h"
#include "sweep/sweep_internal.h"

#define LF_TEST_PI 3.14159265358979323846

/* ---- the fixture ---------------------------------------------------------- */

typedef struct fx_def {
    double length_m;
    double angle_rad;
    int n;
    int mode;
    double fail_above_m;
} fx_def;

static const char *const fx_modes[] = {"alpha", "beta", "gamma", NULL};

static const lf_param fx_rows[] = {
    LF_R_DOUBLE("fx", "m", 1.0, 0.0, 100.0, fx_def, length_m, "a length"),
    LF_R_DOUBLE("fx", "rad", 0.0, -4.0, 4.0, fx_def, angle_rad, "an angle"),
    LF_R_INT("fx", 3, 1, 50, fx_def, n, "a count"),
    LF_R_ENUM("fx", 0, fx_modes, fx_def, mode, "a choice"),
    LF_R_DOUBLE("fx", "m", 50.0, 0.0, 1000.0, fx_def, fail_above_m, "cases longer than this fail"),
};
static const lf_param_table fx_table = {"fx", fx_rows, sizeof fx_rows / sizeof fx_rows[0]};

static lf_status fx_bind(void *obj, lf_config *cfg, lf_error *err)
{
    lf_config_init(cfg);
    return lf_config_bind_only(cfg, &fx_table, obj, err);
}

static const char *const fx_metric_names[] = {"x_m", "y_m", "code", "maybe"};

/* x = L cos(angle), y = L sin(angle), code = 10 n + mode, maybe = NaN when n = 7;
 * fails (LF_EMODEL) above fail_above_m. */
static lf_status fx_eval(const lf_model *m, void *user, double *metrics, int nmetrics,
                         lf_error *err)
{
    const fx_def *d = (const fx_def *)(const void *)m;
    (void)user;
    if (nmetrics != 4) {
        return lf_error_set(err, LF_EINVAL, "fixture: 4 metrics expected");
    }
    if (d->length_m > d->fail_above_m) {
        return lf_error_set(err, LF_EMODEL, "length %g m is above \"fail_above\" %g m", d->length_m,
                            d->fail_above_m);
    }
    if (d->mode == 2) {
        snprintf(err->msg, sizeof err->msg, "a note on a gamma case");
    }
    metrics[0] = d->length_m * cos(d->angle_rad);
    metrics[1] = d->length_m * sin(d->angle_rad);
    metrics[2] = 10.0 * d->n + d->mode;
    metrics[3] = d->n == 7 ? NAN : (double)d->n;
    return LF_OK;
}

static const lf_case_eval fx_ev = {"fixture", 4, fx_metric_names, 0, fx_eval, NULL};

static fx_def fx_base(void)
{
    fx_def d;
    lf_param_defaults(&fx_table, &d);
    return d;
}

/* A sweep over the fixture with the given --vary specs (NULL-terminated), prepared. */
static lf_sweep *fx_sweep(const char *const *specs, long lhs_n, uint64_t seed, lf_status *st,
                          lf_error *err)
{
    fx_def d = fx_base();
    lf_sweep *s = NULL;
    *st = lfi_sweep_create_generic(&d, sizeof d, fx_bind, &s, err);
    for (int k = 0; specs[k] && *st == LF_OK; k++) {
        *st = lf_sweep_add_vary(s, specs[k], err);
    }
    if (*st == LF_OK && lhs_n > 0) {
        *st = lf_sweep_set_lhs(s, lhs_n, seed, err);
    }
    if (*st == LF_OK) {
        *st = lf_sweep_prepare(s, err);
    }
    return s;
}

static fx_def case_def(const lf_sweep *s, long i)
{
    fx_def d;
    memset(&d, 0, sizeof d);
    lf_error err;
    lf_status st = lfi_sweep_case_object(s, i, &d, &err);
    LF_CHECK(st == LF_OK);
    return d;
}

/* ---- generator and hash: published reference values ------------------------ */

static void test_rng_reference(void)
{
    /* SplitMix64 seeded with 1234567: Rosetta Code "Pseudo-random
     * numbers/Splitmix64", from Vigna's splitmix64.c */
    const uint64_t want[5] = {6457827717110365317u, 3203168211198807973u, 9817491932198370423u,
                              4593380528125082431u, 16408922859458223821u};
    lfi_sweep_rng r = {1234567};
    for (int k = 0; k < 5; k++) {
        LF_CHECK(lfi_sweep_rng_next(&r) == want[k]);
    }
    /* FNV-1a 64 reference values (Fowler, Noll, Vo test suite) */
    LF_CHECK(lfi_sweep_fnv1a(LFI_SWEEP_FNV_OFFSET, "", 0) == UINT64_C(0xcbf29ce484222325));
    LF_CHECK(lfi_sweep_fnv1a(LFI_SWEEP_FNV_OFFSET, "a", 1) == UINT64_C(0xaf63dc4c8601ec8c));
    LF_CHECK(lfi_sweep_fnv1a(LFI_SWEEP_FNV_OFFSET, "foobar", 6) == UINT64_C(0x85944171f73967e8));
    /* bounded draws stay in range and hit every residue of a small range */
    int seen[7] = {0};
    lfi_sweep_rng q = {42};
    int in_range = 1;
    for (int k = 0; k < 700; k++) {
        uint64_t v = lfi_sweep_rng_below(&q, 7);
        in_range &= v < 7;
        seen[v < 7 ? v : 0]++;
    }
    LF_CHECK(in_range);
    for (int k = 0; k < 7; k++) {
        LF_CHECK(seen[k] > 50); /* expected 100 each; binomial sd ~9 */
    }
    double u = lfi_sweep_rng_uniform(&q);
    LF_CHECK(u >= 0.0 && u < 1.0);
}

static void test_format_double(void)
{
    char buf[64];
    lf_format_double(0.1, buf, sizeof buf);
    LF_CHECK(strcmp(buf, "0.1") == 0);
    lf_format_double(3.0, buf, sizeof buf);
    LF_CHECK(strcmp(buf, "3") == 0);
    lf_format_double(-2.5e-300, buf, sizeof buf);
    LF_CHECK(strcmp(buf, "-2.5e-300") == 0);
    /* every double reads back exactly */
    lfi_sweep_rng r = {7};
    int exact = 1;
    for (int k = 0; k < 2000; k++) {
        uint64_t bits = lfi_sweep_rng_next(&r);
        double v;
        memcpy(&v, &bits, sizeof v);
        if (!isfinite(v)) {
            continue;
        }
        lf_format_double(v, buf, sizeof buf);
        exact &= strtod(buf, NULL) == v;
    }
    LF_CHECK(exact);
    /* no room: nothing written, no read past the buffer, NULL accepted with n = 0 */
    char one = 'x';
    lf_format_double(1.5, &one, 0);
    LF_CHECK(one == 'x');
    lf_format_double(1.5, NULL, 0);
    lf_format_double(1.5, &one, 1);
    LF_CHECK(one == '\0');
    lf_format_double(60.0, buf, 3);
    LF_CHECK(strcmp(buf, "60") == 0);
}

/* ---- grids -------------------------------------------------------------------- */

static void test_grid_values_and_order(void)
{
    lf_error err;
    lf_status st;
    const char *specs[] = {"fx.length_m=0:10:11", "fx.mode=beta,gamma", NULL};
    lf_sweep *s = fx_sweep(specs, 0, 0, &st, &err);
    LF_CHECK(st == LF_OK);
    LF_CHECK(lf_sweep_ncases(s) == 22);
    LF_CHECK(lf_sweep_naxes(s) == 2);
    LF_CHECK(strcmp(lf_sweep_axis_name(s, 0), "fx.length_m") == 0);
    LF_CHECK(lf_sweep_axis_count(s, 0) == 11 && lf_sweep_axis_count(s, 1) == 2);
    LF_CHECK(lf_sweep_axis_numeric(s, 0) == 1 && lf_sweep_axis_numeric(s, 1) == 0);
    /* last axis fastest: case i = 2 * j_length + j_mode; whole-number range exact */
    int ok = 1;
    for (long i = 0; i < 22; i++) {
        fx_def d = case_def(s, i);
        ok &= d.length_m == (double)(i / 2) && d.mode == 1 + (int)(i % 2);
        ok &= d.angle_rad == 0.0 && d.n == 3; /* untouched base values */
    }
    LF_CHECK(ok);
    char text[64];
    double v = 0;
    LF_CHECK(lf_sweep_case_value(s, 7, 0, text, sizeof text, &v, &err) == LF_OK);
    LF_CHECK(strcmp(text, "3") == 0 && v == 3.0);
    LF_CHECK(lf_sweep_case_value(s, 7, 1, text, sizeof text, &v, &err) == LF_OK);
    LF_CHECK(strcmp(text, "gamma") == 0 && isnan(v));
    LF_CHECK(lf_sweep_case_value(s, 22, 0, text, sizeof text, &v, &err) == LF_EINVAL);
    lf_sweep_free(s);

    /* descending range, one-value range, and a list of numbers */
    const char *specs2[] = {"fx.length_m=2:1:3", "fx.n=5:5:1", "fx.angle_rad=0.5,-0.25", NULL};
    s = fx_sweep(specs2, 0, 0, &st, &err);
    LF_CHECK(st == LF_OK && lf_sweep_ncases(s) == 6);
    fx_def d0 = case_def(s, 0), d2 = case_def(s, 2), d5 = case_def(s, 5);
    LF_CHECK(d0.length_m == 2.0 && d0.n == 5 && d0.angle_rad == 0.5);
    LF_CHECK(d2.length_m == 1.5 && d2.angle_rad == 0.5);
    LF_CHECK(d5.length_m == 1.0 && d5.angle_rad == -0.25);
    lf_sweep_free(s);
}

static void test_unit_spellings(void)
{
    lf_error err;
    lf_status st;
    /* _deg for _rad and _mm for _m, converted by the configuration system */
    const char *specs[] = {"fx.angle_deg=0:90:3", "fx.length_mm=0:1000:3", NULL};
    lf_sweep *s = fx_sweep(specs, 0, 0, &st, &err);
    LF_CHECK(st == LF_OK && lf_sweep_ncases(s) == 9);
    fx_def d = case_def(s, 8);
    LF_CHECK_REL(d.angle_rad, LF_TEST_PI / 2, 1e-15);
    LF_CHECK_REL(d.length_m, 1.0, 1e-15);
    d = case_def(s, 4);
    LF_CHECK_REL(d.angle_rad, LF_TEST_PI / 4, 1e-15);
    LF_CHECK_REL(d.length_m, 0.5, 1e-15);
    /* the CSV column keeps the user's spelling and unit */
    LF_CHECK(strcmp(lf_sweep_axis_name(s, 0), "fx.angle_deg") == 0);
    char text[64];
    LF_CHECK(lf_sweep_case_value(s, 4, 0, text, sizeof text, NULL, &err) == LF_OK);
    LF_CHECK(strcmp(text, "45") == 0);
    lf_sweep_free(s);
}

/* ---- bad input ------------------------------------------------------------- */

static void expect_error(const char *const *specs, long lhs_n, lf_status want, const char *needle)
{
    lf_error err;
    lf_error_clear(&err);
    lf_status st;
    lf_sweep *s = fx_sweep(specs, lhs_n, 1, &st, &err);
    LF_CHECK(st == want);
    if (!strstr(err.msg, needle)) {
        fprintf(stderr, "  message '%s' lacks '%s'\n", err.msg, needle);
        LF_CHECK(strstr(err.msg, needle) != NULL);
    }
    lf_sweep_free(s);
}

static void test_bad_input(void)
{
    const char *unknown_key[] = {"fx.lenght_m=0:1:2", NULL};
    expect_error(unknown_key, 0, LF_ENOTFOUND, "fx.lenght_m: unknown key");
    const char *unknown_sec[] = {"wng.length_m=0:1:2", NULL};
    expect_error(unknown_sec, 0, LF_ENOTFOUND, "unknown key");
    const char *no_dot[] = {"length_m=0:1:2", NULL};
    expect_error(no_dot, 0, LF_EINVAL, "section.key");
    const char *no_eq[] = {"fx.length_m", NULL};
    expect_error(no_eq, 0, LF_EINVAL, "expected section.key=");
    const char *empty[] = {"fx.length_m=", NULL};
    expect_error(empty, 0, LF_EINVAL, "empty range");
    const char *empty_part[] = {"fx.length_m=1::3", NULL};
    expect_error(empty_part, 0, LF_EINVAL, "empty range part 2");
    const char *count0[] = {"fx.length_m=1:5:0", NULL};
    expect_error(count0, 0, LF_EINVAL, "count 0 gives no cases");
    const char *countneg[] = {"fx.length_m=1:5:-2", NULL};
    expect_error(countneg, 0, LF_EINVAL, "gives no cases");
    const char *countfrac[] = {"fx.length_m=1:5:2.5", NULL};
    expect_error(countfrac, 0, LF_EINVAL, "not a whole number");
    const char *same[] = {"fx.length_m=1:1:3", NULL};
    expect_error(same, 0, LF_EINVAL, "empty range: start equals stop");
    const char *nan_start[] = {"fx.length_m=nan:1:3", NULL};
    expect_error(nan_start, 0, LF_EINVAL, "not a finite number");
    /* numbers follow the configuration's rules (lf_parse_decimal), in ranges and lists */
    const char *hex_stop[] = {"fx.length_m=1:0x10:3", NULL};
    expect_error(hex_stop, 0, LF_EINVAL, "stop '0x10' is not a decimal number (hexadecimal");
    const char *huge_start[] = {"fx.length_m=1e999:2:3", NULL};
    expect_error(huge_start, 0, LF_EINVAL, "start '1e999' is out of range: too large");
    const char *hex_count[] = {"fx.length_m=1:2:0x3", NULL};
    expect_error(hex_count, 0, LF_EINVAL, "count '0x3' is not a decimal number");
    const char *hex_item[] = {"fx.length_m=1,0x2,3", NULL};
    expect_error(hex_item, 0, LF_EINVAL, "value 2 '0x2' is not a decimal number");
    const char *inf_item[] = {"fx.length_m=1,inf", NULL};
    expect_error(inf_item, 0, LF_EINVAL, "value 2 'inf' is not a finite number");
    const char *word[] = {"fx.length_m=one:2:3", NULL};
    expect_error(word, 0, LF_EINVAL, "start 'one' is not a number");
    const char *colons[] = {"fx.length_m=1:2:3:4", NULL};
    expect_error(colons, 0, LF_EINVAL, "too many ':'");
    /* values checked by the configuration system, with its own range text */
    const char *out_of_range[] = {"fx.length_m=50:200:3", NULL};
    expect_error(out_of_range, 0, LF_EINVAL, "out of range");
    const char *list_bad[] = {"fx.length_m=1,2,300", NULL};
    expect_error(list_bad, 0, LF_EINVAL, "300: out of range");
    const char *list_hole[] = {"fx.length_m=1,,3", NULL};
    expect_error(list_hole, 0, LF_EINVAL, "value 2 of the list is empty");
    const char *not_int[] = {"fx.n=1:10:3", NULL};
    expect_error(not_int, 0, LF_EINVAL, "not an integer");
    const char *bad_choice[] = {"fx.mode=alpha,delta", NULL};
    expect_error(bad_choice, 0, LF_EINVAL, "unknown choice");
    const char *enum_range[] = {"fx.mode=0:2:3", NULL};
    expect_error(enum_range, 0, LF_EINVAL, "takes a list");
    const char *twice[] = {"fx.angle_rad=0:1:2", "fx.angle_deg=0:10:2", NULL};
    expect_error(twice, 0, LF_EINVAL, "already swept as fx.angle_rad");
    const char *none[] = {NULL};
    expect_error(none, 0, LF_EINVAL, "nothing to vary");
    const char *grid_interval[] = {"fx.length_m=0:1", NULL};
    expect_error(grid_interval, 0, LF_EINVAL, "needs a count");
    const char *lhs_count[] = {"fx.length_m=0:1:5", NULL};
    expect_error(lhs_count, 10, LF_EINVAL, "no count");
    const char *lhs_empty[] = {"fx.length_m=2:2", NULL};
    expect_error(lhs_empty, 10, LF_EINVAL, "empty interval");
    const char *lhs_range[] = {"fx.length_m=0:500", NULL};
    expect_error(lhs_range, 10, LF_EINVAL, "out of range");
    const char *big[] = {"fx.length_m=0:1:100000", "fx.angle_rad=0:1:100000", NULL};
    expect_error(big, 0, LF_EINVAL, "more than 1000000000 cases");
    lf_error err;
    fx_def d = fx_base();
    lf_sweep *s = NULL;
    LF_CHECK(lfi_sweep_create_generic(&d, sizeof d, fx_bind, &s, &err) == LF_OK);
    LF_CHECK(lf_sweep_set_lhs(s, 0, 1, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "--samples 0") != NULL);
    lf_sweep_free(s);
}

/* ---- Latin hypercube ------------------------------------------------------- */

static void test_lhs(void)
{
    enum { N = 50 };
    lf_error err;
    lf_status st;
    const char *specs[] = {"fx.length_m=2:12", "fx.angle_rad=-1:1", NULL};
    lf_sweep *s = fx_sweep(specs, N, 2024, &st, &err);
    LF_CHECK(st == LF_OK && lf_sweep_ncases(s) == N && lf_sweep_is_lhs(s));
    LF_CHECK(lf_sweep_axis_count(s, 0) == 0);
    /* McKay, Beckman, Conover (1979): each of the N equal strata of each axis
     * holds exactly one case */
    int hits[2][N] = {{0}};
    double mean[2] = {0, 0};
    int inside = 1;
    for (long i = 0; i < N; i++) {
        fx_def d = case_def(s, i);
        double f0 = (d.length_m - 2.0) / 10.0, f1 = (d.angle_rad + 1.0) / 2.0;
        inside &= f0 >= 0 && f0 < 1 && f1 >= 0 && f1 < 1;
        hits[0][(int)floor(f0 * N) % N]++;
        hits[1][(int)floor(f1 * N) % N]++;
        mean[0] += d.length_m / N;
        mean[1] += d.angle_rad / N;
    }
    LF_CHECK(inside);
    int once = 1;
    for (int k = 0; k < N; k++) {
        once &= hits[0][k] == 1 && hits[1][k] == 1;
    }
    LF_CHECK(once);
    /* one point per stratum, each within half a stratum of its centre, so the
     * sample mean is within width / (2N) of the interval's midpoint */
    LF_CHECK(fabs(mean[0] - 7.0) <= 10.0 / (2.0 * N));
    LF_CHECK(fabs(mean[1] - 0.0) <= 2.0 / (2.0 * N));
    /* the same seed gives the same design, another seed another */
    lf_sweep *s2 = fx_sweep(specs, N, 2024, &st, &err);
    lf_sweep *s3 = fx_sweep(specs, N, 2025, &st, &err);
    int same = 1, differ = 0;
    for (long i = 0; i < N; i++) {
        char a[64], b[64], c[64];
        lf_sweep_case_value(s, i, 0, a, sizeof a, NULL, &err);
        lf_sweep_case_value(s2, i, 0, b, sizeof b, NULL, &err);
        lf_sweep_case_value(s3, i, 0, c, sizeof c, NULL, &err);
        same &= strcmp(a, b) == 0;
        differ |= strcmp(a, c) != 0;
    }
    LF_CHECK(same && differ);
    LF_CHECK(lf_sweep_hash(s, &fx_ev) == lf_sweep_hash(s2, &fx_ev));
    LF_CHECK(lf_sweep_hash(s, &fx_ev) != lf_sweep_hash(s3, &fx_ev));
    lf_sweep_free(s);
    lf_sweep_free(s2);
    lf_sweep_free(s3);

    /* an integer key draws the integers start..stop equally often (100 strata
     * over 5 integers: 20 each), a list its items */
    const char *ispecs[] = {"fx.n=1:5", "fx.mode=alpha,beta,gamma,alpha", NULL};
    s = fx_sweep(ispecs, 100, 9, &st, &err);
    LF_CHECK(st == LF_OK);
    int count[6] = {0}, modes[3] = {0};
    for (long i = 0; i < 100; i++) {
        fx_def d = case_def(s, i);
        count[d.n >= 1 && d.n <= 5 ? d.n : 0]++;
        modes[d.mode]++;
    }
    LF_CHECK(count[0] == 0);
    for (int k = 1; k <= 5; k++) {
        LF_CHECK(count[k] == 20);
    }
    LF_CHECK(modes[0] == 50 && modes[1] == 25 && modes[2] == 25);
    lf_sweep_free(s);
}

/* ---- running ------------------------------------------------------------------ */

/* All rows of a run into a malloc'd string (via a temporary file). */
static char *rows_text(const lf_sweep *s, const lf_case_result *res, const double *met)
{
    FILE *f = tmpfile();
    if (!f) {
        return NULL;
    }
    lf_sweep_write_header(s, &fx_ev, f);
    for (long i = 0; i < lf_sweep_ncases(s); i++) {
        lf_sweep_write_row(s, &fx_ev, i, &res[i], met + 4 * i, f);
    }
    long n = ftell(f);
    rewind(f);
    char *t = calloc((size_t)n + 1, 1);
    if (t && fread(t, 1, (size_t)n, f) != (size_t)n) {
        t[0] = '\0';
    }
    fclose(f);
    return t;
}

static void test_run_threads_and_failures(void)
{
    lf_error err;
    lf_status st;
    /* lengths 0..70 with the fixture failing above 50 m, n = 7 gives a NaN metric */
    const char *specs[] = {"fx.length_m=0:70:8", "fx.angle_deg=0:90:7", "fx.n=6,7", NULL};
    lf_sweep *s = fx_sweep(specs, 0, 0, &st, &err);
    long n = lf_sweep_ncases(s);
    LF_CHECK(st == LF_OK && n == 8 * 7 * 2);
    lf_case_result *r1 = calloc((size_t)n, sizeof *r1), *r2 = calloc((size_t)n, sizeof *r2);
    double *m1 = calloc((size_t)n * 4, sizeof *m1), *m2 = calloc((size_t)n * 4, sizeof *m2);
    LF_CHECK(lf_sweep_run(s, &fx_ev, 0, n, 1, r1, m1, &err) == LF_OK);
    /* in two pieces on two threads */
    LF_CHECK(lf_sweep_run(s, &fx_ev, 0, 37, 2, r2, m2, &err) == LF_OK);
    LF_CHECK(lf_sweep_run(s, &fx_ev, 37, n - 37, 2, r2 + 37, m2 + 4 * 37, &err) == LF_OK);
    int nfail = 0, right = 1;
    for (long i = 0; i < n; i++) {
        double L = (double)(i / 14) * 10.0, ang = (double)((i / 2) % 7) * 15.0 * LF_TEST_PI / 180.0;
        int nn = 6 + (int)(i % 2);
        if (L > 50.0) {
            nfail++;
            right &= r1[i].status == LF_EMODEL && strstr(r1[i].msg, "above") != NULL;
            continue;
        }
        right &= r1[i].status == LF_OK && r1[i].msg[0] == '\0';
        right &= fabs(m1[4 * i] - L * cos(ang)) <= 1e-12 * (1 + L);
        right &= fabs(m1[4 * i + 1] - L * sin(ang)) <= 1e-12 * (1 + L);
        right &= m1[4 * i + 2] == 10.0 * nn;
        right &= nn == 7 ? isnan(m1[4 * i + 3]) : m1[4 * i + 3] == nn;
    }
    LF_CHECK(right);
    LF_CHECK(nfail == 2 * 7 * 2); /* lengths 60 and 70 */
    char *t1 = rows_text(s, r1, m1), *t2 = rows_text(s, r2, m2);
    LF_CHECK(t1 && t2 && strcmp(t1, t2) == 0);
    if (t1) {
        LF_CHECK(strncmp(t1,
                         "case,fx.length_m,fx.angle_deg,fx.n,status,x_m,y_m,code,maybe,"
                         "message\n0,0,0,6,ok,0,0,60,6,\"\"\n1,0,0,7,ok,0,0,70,,\"\"\n",
                         strlen("case,fx.length_m,fx.angle_deg,fx.n,status,x_m,y_m,code,maybe,"
                                "message\n0,0,0,6,ok,0,0,60,6,\"\"\n1,0,0,7,ok,0,0,70,,\"\"\n")) ==
                 0);
        /* a failed case: status and message, no numbers, the quotes doubled */
        LF_CHECK(strstr(t1, "\n84,60,0,6,model,,,,,\"length 60 m is above \"\"fail_above\"\" 50 "
                            "m\"\n") != NULL);
        LF_CHECK(strstr(t1, "nan") == NULL);
    }
    free(t1);
    free(t2);
    /* bad ranges of cases */
    LF_CHECK(lf_sweep_run(s, &fx_ev, n - 1, 2, 1, r1, m1, &err) == LF_EINVAL);
    LF_CHECK(lf_sweep_run(s, &fx_ev, -1, 1, 1, r1, m1, &err) == LF_EINVAL);
    free(r1);
    free(r2);
    free(m1);
    free(m2);
    lf_sweep_free(s);
}

/* An evaluator's sentence on success is the case's message; a failure's
 * status and message replace the metrics. */
static void test_success_note(void)
{
    lf_error err;
    lf_status st;
    const char *specs[] = {"fx.mode=alpha,gamma", NULL};
    lf_sweep *s = fx_sweep(specs, 0, 0, &st, &err);
    lf_case_result r[2];
    double m[8];
    LF_CHECK(lf_sweep_run(s, &fx_ev, 0, 2, 2, r, m, &err) == LF_OK);
    LF_CHECK(r[0].status == LF_OK && r[0].msg[0] == '\0');
    LF_CHECK(r[1].status == LF_OK && strcmp(r[1].msg, "a note on a gamma case") == 0);
    LF_CHECK(m[4 + 2] == 32.0);
    lf_sweep_free(s);
}

/* Ranges of cases at the ends of long: the message never overflows and
 * names first and count; a NULL list never runs past the sweep. */
static void test_run_extreme_ranges(void)
{
    lf_error err;
    lf_status st;
    const char *specs[] = {"fx.length_m=0,5,10", NULL};
    lf_sweep *s = fx_sweep(specs, 0, 0, &st, &err);
    LF_CHECK(st == LF_OK && lf_sweep_ncases(s) == 3);
    lf_case_result r[8];
    double m[32];
    LF_CHECK(lf_sweep_run(s, &fx_ev, LONG_MIN, 0, 1, r, m, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "-9223372036854775808") != NULL && strstr(err.msg, "0..2"));
    LF_CHECK(lf_sweep_run(s, &fx_ev, LONG_MIN, 1, 1, r, m, &err) == LF_EINVAL);
    LF_CHECK(lf_sweep_run(s, &fx_ev, 5, LONG_MAX, 1, r, m, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "9223372036854775807") != NULL && strstr(err.msg, "0..2"));
    LF_CHECK(lf_sweep_run(s, &fx_ev, LONG_MAX, LONG_MAX, 1, r, m, &err) == LF_EINVAL);
    LF_CHECK(lf_sweep_run(s, &fx_ev, 1, 5, 1, r, m, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "cases 1..5 outside 0..2") != NULL);
    LF_CHECK(lf_sweep_run_cases(s, &fx_ev, NULL, 8, 1, r, m, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "8 cases") != NULL && strstr(err.msg, "0..2"));
    LF_CHECK(lf_sweep_run_cases(s, &fx_ev, NULL, 3, 1, r, m, &err) == LF_OK);
    LF_CHECK(r[2].status == LF_OK);
    lf_sweep_free(s);
}

static void test_hash(void)
{
    lf_error err;
    lf_status st;
    const char *a[] = {"fx.length_m=0:10:3", NULL};
    const char *b[] = {"fx.length_m=0:10:4", NULL};
    const char *c[] = {"fx.length_m=0,5,10", NULL};
    lf_sweep *sa = fx_sweep(a, 0, 0, &st, &err), *sa2 = fx_sweep(a, 0, 0, &st, &err);
    lf_sweep *sb = fx_sweep(b, 0, 0, &st, &err), *sc = fx_sweep(c, 0, 0, &st, &err);
    uint64_t ha = lf_sweep_hash(sa, &fx_ev);
    LF_CHECK(ha == lf_sweep_hash(sa2, &fx_ev));
    LF_CHECK(ha != lf_sweep_hash(sb, &fx_ev));
    LF_CHECK(ha != lf_sweep_hash(sc, &fx_ev)); /* same values, another definition */
    lf_case_eval other = fx_ev;
    other.stage = "other";
    LF_CHECK(ha != lf_sweep_hash(sa, &other));
    /* a base value that is not swept changes the identity; a swept one does not */
    fx_def d = fx_base();
    d.n = 9;
    lf_sweep *sd = NULL;
    LF_CHECK(lfi_sweep_create_generic(&d, sizeof d, fx_bind, &sd, &err) == LF_OK);
    lf_sweep_add_vary(sd, a[0], &err);
    lf_sweep_prepare(sd, &err);
    LF_CHECK(ha != lf_sweep_hash(sd, &fx_ev));
    fx_def e = fx_base();
    e.length_m = 42.0;
    lf_sweep *se = NULL;
    LF_CHECK(lfi_sweep_create_generic(&e, sizeof e, fx_bind, &se, &err) == LF_OK);
    lf_sweep_add_vary(se, a[0], &err);
    lf_sweep_prepare(se, &err);
    LF_CHECK(ha == lf_sweep_hash(se, &fx_ev));
    char *def = lf_sweep_definition(sd, &fx_ev);
    LF_CHECK(def && strstr(def, "base fx.n = 9\n") && strstr(def, "axis fx.length_m = 0:10:3\n"));
    free(def);
    lf_sweep_free(sa);
    lf_sweep_free(sa2);
    lf_sweep_free(sb);
    lf_sweep_free(sc);
    lf_sweep_free(sd);
    lf_sweep_free(se);
}

static void test_stage_names(void)
{
    lf_sweep_stage st;
    lf_error err;
    LF_CHECK(lf_sweep_stage_parse("full", &st, &err) == LF_OK && st == LF_SWEEP_STAGE_FULL);
    LF_CHECK(lf_sweep_stage_parse("aero", &st, &err) == LF_OK && st == LF_SWEEP_STAGE_AERO);
    LF_CHECK(lf_sweep_stage_parse("wings", &st, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "aero, leap, flight, full") != NULL);
}

int main(void)
{
    LF_RUN(test_rng_reference);
    LF_RUN(test_format_double);
    LF_RUN(test_grid_values_and_order);
    LF_RUN(test_unit_spellings);
    LF_RUN(test_bad_input);
    LF_RUN(test_lhs);
    LF_RUN(test_run_threads_and_failures);
    LF_RUN(test_success_note);
    LF_RUN(test_run_extreme_ranges);
    LF_RUN(test_hash);
    LF_RUN(test_stage_names);
    LF_TEST_MAIN_END();
}
