/* SPDX-License-Identifier: MIT */
/* The paper's cases run once (include/leapflap/repro.h): the ballistic leap,
 * the wings flapping with no leap, the leap cases with their models and time
 * series; and the one vocabulary of verdicts. `leapflap run` runs them and
 * hands them to the report, which runs them itself only when called alone:
 * one definition of each result. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "leapflap/model.h"
#include "leapflap/repro.h"

const char *lf_verdict_name(lf_verdict v)
{
    static const char *const names[LF_NVERDICTS] = {[LF_VERDICT_REPRODUCED] = "reproduced",
                                                    [LF_VERDICT_DIFFERS] = "differs",
                                                    [LF_VERDICT_CANNOT] = "cannot be reproduced",
                                                    [LF_VERDICT_NOT_COMPUTED] = "not computed",
                                                    [LF_VERDICT_INPUTS_DIFFER] = "inputs differ"};
    return (v >= 0 && v < LF_NVERDICTS) ? names[v] : "?";
}

/* ---- the ballistic leap -------------------------------------------------------- */

/* the leap stage's samples: its own bound, at most two million */
#define LEAP_SAMPLES_MAX 2000000

lf_status lf_repro_ballistic_run(const lf_model *base, lf_repro_ballistic *b, lf_error *err)
{
    memset(b, 0, sizeof *b);
    lf_error e;
    lf_error_clear(&e);
    lf_status st = LF_OK;
    lf_model *m = malloc(sizeof *m);
    size_t cap = lf_leap_samples_bound(&base->leap);
    if (cap > LEAP_SAMPLES_MAX) {
        cap = LEAP_SAMPLES_MAX;
    }
    b->leap_s = calloc(cap ? cap : 1, sizeof *b->leap_s);
    if (!m || !b->leap_s) {
        st = lf_error_set(&e, LF_ENOMEM, "out of memory for %zu leap samples", cap);
        goto done;
    }
    *m = *base;
    m->flight.aero = 0;
    m->flight.start = LF_START_LEAP;
    m->flight.t_end_s = base->run.t_end_s;
    lf_leap_opts lo;
    lf_leap_opts_default(&lo);
    lo.samples = b->leap_s;
    lo.samples_cap = cap;
    st = lf_leap_run(&m->leg, &m->body, &m->spring, &m->leap, &lo, &b->leap, &e);
    if (st != LF_OK) {
        goto done;
    }
    b->leap_ran = 1;
    b->leap_n = b->leap.nsamples;
    /* the stance and the flight at [flight] output_dt_s */
    size_t fcap =
        lf_leap_samples_bound(&m->leap) + (size_t)(m->flight.t_end_s / m->flight.output_dt_s) + 64;
    b->s = calloc(fcap, sizeof *b->s);
    if (!b->s) {
        st = lf_error_set(&e, LF_ENOMEM, "out of memory");
        goto done;
    }
    lf_pipeline_opts po;
    lf_pipeline_opts_default(&po);
    po.samples = b->s;
    po.samples_cap = fcap;
    st = lf_pipeline_run(m, &po, &b->res, &e);
    if (st != LF_OK) {
        goto done;
    }
    b->n = b->res.nsamples;
    b->ran = 1;
done:
    free(m);
    if (st != LF_OK) {
        snprintf(b->why, sizeof b->why, "%s", e.msg);
        return lf_error_set(err, st, "%s", e.msg);
    }
    return LF_OK;
}

void lf_repro_ballistic_free(lf_repro_ballistic *b)
{
    if (!b) {
        return;
    }
    free(b->leap_s);
    free(b->s);
    b->leap_s = NULL;
    b->s = NULL;
    b->leap_n = b->n = 0;
}

/* ---- the wings flapping with no leap ------------------------------------------- */

int lf_repro_noleap_lifted(const lf_repro_noleap *nl, int i)
{
    return nl->outcome[i] != LF_OUT_NO_LIFTOFF;
}

lf_status lf_repro_noleap_run(const lf_model *base, lf_repro_noleap *nl, lf_error *err)
{
    memset(nl, 0, sizeof *nl);
    const lf_run_def *rd = &base->run;
    lf_model *m = malloc(sizeof *m);
    if (!m) {
        snprintf(nl->why, sizeof nl->why, "out of memory");
        return lf_error_set(err, LF_ENOMEM, "%s", nl->why);
    }
    int n = rd->no_leap_count < LF_REPRO_MAX_NOLEAP ? rd->no_leap_count : LF_REPRO_MAX_NOLEAP;
    for (int i = 0; i < n; i++) {
        *m = *base;
        double f =
            n > 1 ? rd->no_leap_min_hz + (rd->no_leap_max_hz - rd->no_leap_min_hz) * i / (n - 1)
                  : rd->no_leap_min_hz;
        m->flight.start = LF_START_GROUND;
        m->flight.t_end_s = rd->no_leap_time_s;
        m->wing.frequency_hz = f;
        if (m->drive.schedule == LF_DRIVE_OFF) {
            m->drive.schedule = LF_DRIVE_CONSTANT; /* the case is about flapping wings */
        }
        m->drive.start = LF_DRIVE_AT_LIFTOFF; /* no stance: the drive starts at t = 0 */
        lf_pipeline_result r;
        lf_error e;
        lf_error_clear(&e);
        lf_status st = lf_pipeline_run(m, NULL, &r, &e);
        if (st != LF_OK) {
            snprintf(nl->why, sizeof nl->why, "at %.3g Hz: %.480s", f, e.msg);
            free(m);
            return lf_error_set(err, st, "no-leap case %s", nl->why);
        }
        nl->f[i] = f;
        nl->carry[i] = r.flight.max_carry_fraction;
        nl->height[i] = r.flight.max_z_m - m->flight.ground_z_m;
        nl->outcome[i] = r.flight.outcome;
        snprintf(nl->reason[i], sizeof nl->reason[i], "%s", r.flight.reason);
        nl->n = i + 1;
        nl->lifted += lf_repro_noleap_lifted(nl, i);
    }
    free(m);
    nl->ran = 1;
    return LF_OK;
}

/* ---- the leap cases -------------------------------------------------------------- */

int lf_repro_case_fly(const lf_model *base, int other_rotation, lf_repro_case *c)
{
    memset(&c->r, 0, sizeof c->r);
    c->m = malloc(sizeof *c->m);
    size_t cap = lf_paper_case_samples_bound(base);
    c->s = c->m ? calloc(cap, sizeof *c->s) : NULL;
    c->n = 0;
    if (!c->m || !c->s) {
        snprintf(c->r.why, sizeof c->r.why, "out of memory for %zu flight samples", cap);
        return 0;
    }
    lf_paper_case_opts po = {c->s, cap, other_rotation};
    if (lf_paper_case_run(base, &c->pc, &po, c->m, &c->r, NULL) == LF_OK) {
        c->n = c->r.res.nsamples;
    }
    return c->r.ran;
}

void lf_repro_case_free(lf_repro_case *c)
{
    if (!c) {
        return;
    }
    free(c->m);
    free(c->s);
    c->m = NULL;
    c->s = NULL;
    c->n = 0;
}
