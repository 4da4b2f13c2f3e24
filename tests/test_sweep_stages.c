/* SPDX-License-Identifier: MIT */
/* The built-in stage evaluators on the real model: a sweep case gives the
 * same bits as the stage run once on a fresh model configured through the
 * configuration system's own `--set` path (so the overrides, their unit
 * spellings and the metric mapping are right), and 1 and 2 threads give
 * identical results (the stages share no mutable state). Every case must run
 * (status ok) and the axes must change the results, so that a sweep whose
 * cases all fail, or all give the same numbers, cannot pass. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "leapflap/aero.h"
#include "leapflap/flight.h"
#include "leapflap/leap.h"
#include "leapflap/sweep.h"
#include "lf_test.h"

typedef struct run {
    lf_case_result *res;
    double *met;
} run;

/* A sweep of @p stage over @p specs on a model with @p sets applied, run on
 * @p nthreads threads. */
static lf_sweep *make(lf_sweep_stage stage, const char *const *sets, const char *const *specs,
                      lf_case_eval *ev, lf_model *base)
{
    lf_config cfg;
    lf_error err;
    LF_CHECK(lf_model_init(base, &cfg, &err) == LF_OK);
    for (int k = 0; sets[k]; k++) {
        LF_CHECK(lf_config_set(&cfg, sets[k], &err) == LF_OK);
    }
    LF_CHECK(lf_sweep_stage_eval(stage, ev, &err) == LF_OK);
    lf_sweep *s = NULL;
    LF_CHECK(lf_sweep_create(base, &s, &err) == LF_OK);
    for (int k = 0; specs[k]; k++) {
        LF_CHECK(lf_sweep_add_vary(s, specs[k], &err) == LF_OK);
    }
    LF_CHECK(lf_sweep_prepare(s, &err) == LF_OK);
    return s;
}

static run run_all(const lf_sweep *s, const lf_case_eval *ev, int nthreads)
{
    long n = lf_sweep_ncases(s);
    run r = {calloc((size_t)n, sizeof *r.res), calloc((size_t)(n * ev->nmetrics), sizeof *r.met)};
    lf_error err;
    LF_CHECK(lf_sweep_run(s, ev, 0, n, nthreads, r.res, r.met, &err) == LF_OK);
    return r;
}

/* Bitwise equality, NaN equal to NaN. */
static int same(double a, double b)
{
    return (isnan(a) && isnan(b)) || memcmp(&a, &b, sizeof a) == 0;
}

/* Case i's model built independently: a fresh model, the same --set
 * options, then each axis value applied as "section.key=value" text. */
static void fresh_case(const lf_sweep *s, const char *const *sets, long i, lf_model *m)
{
    lf_config cfg;
    lf_error err;
    LF_CHECK(lf_model_init(m, &cfg, &err) == LF_OK);
    for (int k = 0; sets[k]; k++) {
        LF_CHECK(lf_config_set(&cfg, sets[k], &err) == LF_OK);
    }
    for (int a = 0; a < lf_sweep_naxes(s); a++) {
        char text[128], assign[300];
        LF_CHECK(lf_sweep_case_value(s, i, a, text, sizeof text, NULL, &err) == LF_OK);
        snprintf(assign, sizeof assign, "%s=%s", lf_sweep_axis_name(s, a), text);
        LF_CHECK(lf_config_set(&cfg, assign, &err) == LF_OK);
    }
}

/* Number of distinct values of metric @p k over the @p n cases (NaN counts as one value). */
static int distinct(const double *met, long n, int nmetrics, int k)
{
    int count = 0;
    for (long i = 0; i < n; i++) {
        int seen = 0;
        for (long j = 0; j < i; j++) {
            seen |= same(met[i * nmetrics + k], met[j * nmetrics + k]);
        }
        count += !seen;
    }
    return count;
}

static void compare_threads(const lf_sweep *s, const lf_case_eval *ev, run r1, run r2)
{
    long n = lf_sweep_ncases(s);
    int identical = 1;
    for (long i = 0; i < n; i++) {
        identical &= r1.res[i].status == r2.res[i].status;
        identical &= strcmp(r1.res[i].msg, r2.res[i].msg) == 0;
        for (int k = 0; k < ev->nmetrics; k++) {
            identical &= same(r1.met[i * ev->nmetrics + k], r2.met[i * ev->nmetrics + k]);
        }
    }
    LF_CHECK(identical);
}

static void test_aero(void)
{
    const char *sets[] = {"sim.cycles=2", "sim.steps_per_cycle=64", NULL};
    const char *specs[] = {"wing.frequency_hz=5:15:3", "wing.theta_a_deg=0,4.5", NULL};
    lf_model *base = malloc(sizeof *base), *m = malloc(sizeof *m);
    lf_case_eval ev;
    lf_sweep *s = make(LF_SWEEP_STAGE_AERO, sets, specs, &ev, base);
    run r1 = run_all(s, &ev, 1), r2 = run_all(s, &ev, 2);
    compare_threads(s, &ev, r1, r2);
    int match = 1, all_ok = 1;
    for (long i = 0; i < lf_sweep_ncases(s); i++) {
        fresh_case(s, sets, i, m);
        lf_wing *w = NULL;
        lf_aero_summary sum;
        lf_error err;
        LF_CHECK(lf_wing_create(&m->wing, &m->air, &m->mst, &w, &err) == LF_OK);
        LF_CHECK(lf_aero_run(w, &m->aerocase, &sum, NULL, &err) == LF_OK);
        lf_wing_free(w);
        const double *v = r1.met + i * ev.nmetrics;
        all_ok &= r1.res[i].status == LF_OK;
        match &= same(v[0], sum.mean_lift_N) && same(v[1], sum.mean_thrust_N) &&
                 same(v[2], sum.mean_power_W) && same(v[3], sum.CL_mean) && same(v[4], sum.CT_mean);
    }
    LF_CHECK(all_ok);
    LF_CHECK(match);
    LF_CHECK(lf_sweep_ncases(s) == 6);
    LF_CHECK(distinct(r1.met, lf_sweep_ncases(s), ev.nmetrics, 0) == 6); /* mean lift */
    LF_CHECK(strcmp(ev.metrics[ev.headline], "mean_lift_N") == 0);
    free(r1.res), free(r1.met), free(r2.res), free(r2.met);
    lf_sweep_free(s);
    free(base);
    free(m);
}

static void test_leap(void)
{
    const char *sets[] = {NULL};
    const char *specs[] = {"spring.windup_rad=2.4,2.7", NULL};
    lf_model *base = malloc(sizeof *base), *m = malloc(sizeof *m);
    lf_case_eval ev;
    lf_sweep *s = make(LF_SWEEP_STAGE_LEAP, sets, specs, &ev, base);
    run r1 = run_all(s, &ev, 1), r2 = run_all(s, &ev, 2);
    compare_threads(s, &ev, r1, r2);
    int match = 1, all_lifted = 1;
    double speed[2] = {NAN, NAN};
    for (long i = 0; i < lf_sweep_ncases(s); i++) {
        fresh_case(s, sets, i, m);
        lf_leap_opts o;
        lf_leap_opts_default(&o);
        lf_leap_result lr;
        lf_error err;
        lf_status st = lf_leap_run(&m->leg, &m->body, &m->spring, &m->leap, &o, &lr, &err);
        match &= st == r1.res[i].status;
        all_lifted &= st == LF_OK && lr.lifted_off;
        if (st == LF_OK && i < 2) {
            speed[i] = lr.liftoff_speed_m_s;
        }
        if (st == LF_OK) {
            const double *v = r1.met + i * ev.nmetrics;
            match &= v[0] == lr.lifted_off;
            if (lr.lifted_off) {
                match &= same(v[2], lr.liftoff_speed_m_s) && same(v[4], lr.stance_time_s);
            }
            match &= strcmp(r1.res[i].msg, lr.reason) == 0;
        }
    }
    LF_CHECK(match);
    /* both windups lift off, and the spring wound further stores more energy: faster */
    LF_CHECK(lf_sweep_ncases(s) == 2 && all_lifted);
    LF_CHECK(speed[1] > speed[0]);
    free(r1.res), free(r1.met), free(r2.res), free(r2.met);
    lf_sweep_free(s);
    free(base);
    free(m);
}

/* flight (from the given state) and full (the model as configured) against
 * lf_pipeline_run on the same model */
static void test_pipeline(lf_sweep_stage stage)
{
    const char *sets[] = {"flight.t_end_s=0.6", "flight.mass_kg=0.066",
                          "flight.pitch_inertia_kg_m2=1e-4", "flight.speed0_m_s=8", NULL};
    const char *specs[] = {"wing.frequency_hz=2,6", "wing.theta_a_deg=0,4.5", NULL};
    lf_model *base = malloc(sizeof *base), *m = malloc(sizeof *m);
    lf_case_eval ev;
    lf_sweep *s = make(stage, sets, specs, &ev, base);
    run r1 = run_all(s, &ev, 1), r2 = run_all(s, &ev, 2);
    compare_threads(s, &ev, r1, r2);
    int off = stage == LF_SWEEP_STAGE_FULL ? 5 : 0, match = 1, all_ok = 1;
    for (long i = 0; i < lf_sweep_ncases(s); i++) {
        fresh_case(s, sets, i, m);
        if (stage == LF_SWEEP_STAGE_FLIGHT && m->flight.start == LF_START_LEAP) {
            m->flight.start = LF_START_GIVEN;
        }
        lf_pipeline_result pr;
        lf_error err;
        lf_error_clear(&err);
        lf_status st = lf_pipeline_run(m, NULL, &pr, &err);
        match &= st == r1.res[i].status;
        all_ok &= st == LF_OK && pr.flight.outcome != LF_OUT_NO_LIFTOFF;
        const double *v = r1.met + i * ev.nmetrics + off;
        if (st == LF_OK) {
            match &= v[0] == pr.flight.outcome && v[1] == pr.flight.steady.reached;
            match &= same(v[6], pr.flight.event_time_s);
            match &= pr.flight.outcome == LF_OUT_NO_LIFTOFF || same(v[10], pr.flight.range_m);
            match &= strstr(r1.res[i].msg, pr.flight.reason) != NULL;
        } else {
            match &= strcmp(r1.res[i].msg, err.msg) == 0;
        }
    }
    LF_CHECK(match);
    /* every case flew, and the four (frequency, theta_a) cases flew four different ranges */
    LF_CHECK(lf_sweep_ncases(s) == 4 && all_ok);
    LF_CHECK(distinct(r1.met + off, lf_sweep_ncases(s), ev.nmetrics, 10) == 4);
    LF_CHECK(strcmp(ev.metrics[ev.headline], "steady_climb_rate_m_s") == 0);
    free(r1.res), free(r1.met), free(r2.res), free(r2.met);
    lf_sweep_free(s);
    free(base);
    free(m);
}

static void test_flight(void)
{
    test_pipeline(LF_SWEEP_STAGE_FLIGHT);
}

static void test_full(void)
{
    test_pipeline(LF_SWEEP_STAGE_FULL);
}

int main(void)
{
    LF_RUN(test_aero);
    LF_RUN(test_leap);
    LF_RUN(test_flight);
    LF_RUN(test_full);
    LF_TEST_MAIN_END();
}
