/* SPDX-License-Identifier: MIT */
/* The paper's leap cases (§6.2; ERRATA #13), defined once for `leapflap run`
 * and the report: case 1, the 8.8 m/s leap with 1 Hz flapping at theta_a
 * 4.5 deg; case 1b, the same at the Fig. 13 caption's 10 m/s; case 2, the
 * 9.2 m/s leap with 5 Hz. Each case's model is the configured vehicle with
 * the case's drive, a leap start and the spring sized for the case's lift-off
 * speed; the case runs the pipeline leap -> flight, optionally the other
 * lift-off rotation, and the wing alone at the paper's reported speed. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "config/config_internal.h"
#include "leapflap/model.h"
#include "leapflap/repro.h"

/* The paper's values (LF_PAPER_*) are in include/leapflap/repro.h. */

int lf_paper_cases(const lf_run_def *rd, lf_paper_case cs[LF_PAPER_NCASES])
{
    cs[LF_PAPER_CASE1] =
        (lf_paper_case){.id = "case1",
                        .title = "8.8 m/s leap, 1 Hz, theta_a 4.5 deg (paper 6.2, Fig. 13 text)",
                        .paper_fig = "Fig. 13",
                        .liftoff_m_s = rd->case1_liftoff_m_s,
                        .frequency_hz = rd->case1_hz,
                        .theta_a_rad = rd->case1_theta_a_rad,
                        .paper_speed_m_s = LF_PAPER_C1_SPEED_M_S,
                        .paper_climb_m_s = LF_PAPER_C1_CLIMB_M_S};
    cs[LF_PAPER_CASE1B] =
        (lf_paper_case){.id = "case1b",
                        .title = "10 m/s leap, 1 Hz, theta_a 4.5 deg (Fig. 13 caption, ERRATA #13)",
                        .paper_fig = "Fig. 13",
                        .liftoff_m_s = rd->case1b_liftoff_m_s,
                        .frequency_hz = rd->case1_hz,
                        .theta_a_rad = rd->case1_theta_a_rad,
                        .paper_speed_m_s = LF_PAPER_C1_SPEED_M_S,
                        .paper_climb_m_s = LF_PAPER_C1_CLIMB_M_S};
    cs[LF_PAPER_CASE2] = (lf_paper_case){.id = "case2",
                                         .title = "9.2 m/s leap, 5 Hz (paper 6.2, Fig. 14)",
                                         .paper_fig = "Fig. 14",
                                         .liftoff_m_s = rd->case2_liftoff_m_s,
                                         .frequency_hz = rd->case2_hz,
                                         .theta_a_rad = rd->case2_theta_a_rad,
                                         .paper_speed_m_s = LF_PAPER_C2_SPEED_M_S,
                                         .paper_climb_m_s = LF_PAPER_C2_CLIMB_M_S};
    int wanted = 0;
    for (int k = 0; k < LF_PAPER_NCASES; k++) {
        wanted += cs[k].liftoff_m_s > 0;
    }
    return wanted;
}

void lf_paper_case_inputs(int k, lf_paper_inputs *in)
{
    static const lf_paper_inputs tab[LF_PAPER_NCASES] = {
        [LF_PAPER_CASE1] = {LF_PAPER_C1_LIFTOFF_M_S, LF_PAPER_C1_HZ, LF_PAPER_THETA_A_RAD,
                            "paper 6.2, Fig. 13 text"},
        [LF_PAPER_CASE1B] = {LF_PAPER_C1B_LIFTOFF_M_S, LF_PAPER_C1_HZ, LF_PAPER_THETA_A_RAD,
                             "Fig. 13 caption, ERRATA #13"},
        [LF_PAPER_CASE2] = {LF_PAPER_C2_LIFTOFF_M_S, LF_PAPER_C2_HZ, LF_PAPER_THETA_A_RAD,
                            "paper 6.2, Fig. 14"},
    };
    *in = tab[k >= 0 && k < LF_PAPER_NCASES ? k : LF_PAPER_CASE1];
}

/* a configured input equals the paper's (theta_a is given in degrees and converted) */
static int same_input(double v, double paper)
{
    return fabs(v - paper) <= 1e-9 * fmax(1.0, fabs(paper));
}

int lf_paper_case_differs(int k, const lf_paper_case *pc, char *buf, size_t len)
{
    lf_paper_inputs in;
    lf_paper_case_inputs(k, &in);
    int n = 0;
    size_t used = 0;
    if (buf && len) {
        buf[0] = '\0';
    }
    const double deg = 180.0 / 3.14159265358979323846;
    const struct {
        const char *what, *unit;
        double v, paper, scale;
    } q[3] = {{"lift-off", "m/s", pc->liftoff_m_s, in.liftoff_m_s, 1.0},
              {"frequency", "Hz", pc->frequency_hz, in.frequency_hz, 1.0},
              {"theta_a", "deg", pc->theta_a_rad, in.theta_a_rad, deg}};
    for (int i = 0; i < 3; i++) {
        if (same_input(q[i].v, q[i].paper)) {
            continue;
        }
        if (buf && used < len) {
            int w = snprintf(buf + used, len - used, "%s%s %.4g %s (the paper's %.4g %s)",
                             n ? ", " : "", q[i].what, q[i].v * q[i].scale, q[i].unit,
                             q[i].paper * q[i].scale, q[i].unit);
            used += w > 0 ? (size_t)w : 0;
        }
        n++;
    }
    return n;
}

void lf_paper_case_label(int k, const lf_paper_case *pc, char *buf, size_t len)
{
    lf_paper_inputs in;
    lf_paper_case_inputs(k, &in);
    const double deg = 180.0 / 3.14159265358979323846;
    int w = snprintf(buf, len, "%.4g m/s leap, %.4g Hz, theta_a %.4g deg", pc->liftoff_m_s,
                     pc->frequency_hz, pc->theta_a_rad * deg);
    size_t used = w > 0 && (size_t)w < len ? (size_t)w : len;
    if (used >= len) {
        return;
    }
    if (lf_paper_case_differs(k, pc, NULL, 0) == 0) {
        snprintf(buf + used, len - used, " (%s)", in.source);
    } else {
        snprintf(buf + used, len - used,
                 " (inputs differ from the paper's %.4g m/s leap, %.4g Hz, theta_a %.4g deg of %s)",
                 in.liftoff_m_s, in.frequency_hz, in.theta_a_rad * deg, in.source);
    }
}

lf_status lf_paper_case_model(const lf_model *base, const lf_paper_case *pc, lf_model *m,
                              lf_leap_sizing *sz, lf_error *err)
{
    lf_error e;
    lf_error_clear(&e);
    memset(sz, 0, sizeof *sz);
    /* the case's inputs have the ranges of the [run] keys they come from */
    const struct {
        const char *key, *name;
        double v;
    } in[3] = {{"case1_liftoff_m_s", "liftoff_m_s", pc->liftoff_m_s},
               {"case1_hz", "frequency_hz", pc->frequency_hz},
               {"case1_theta_a_rad", "theta_a_rad", pc->theta_a_rad}};
    for (int i = 0; i < 3; i++) {
        char what[96];
        snprintf(what, sizeof what, "paper case %.16s: %s", pc->id ? pc->id : "?", in[i].name);
        lf_status st = lfi_cfg_check_value(&lf_run_table, in[i].key, in[i].v, what, err);
        if (st != LF_OK) {
            return st;
        }
    }
    *m = *base;
    m->wing.frequency_hz = pc->frequency_hz;
    m->wing.theta_a_rad = pc->theta_a_rad;
    m->flight.start = LF_START_LEAP;
    m->flight.t_end_s = base->run.t_end_s;
    lf_spring_def sized;
    lf_status st = lf_leap_size_spring(&m->leg, &m->body, &m->spring, &m->leap, pc->liftoff_m_s,
                                       &sized, sz, &e);
    if (st != LF_OK || !sz->found) {
        return lf_error_set(err, LF_EMODEL,
                            "the spring cannot be sized for a %.2f m/s lift-off: %.400s",
                            pc->liftoff_m_s, sz->reason[0] ? sz->reason : e.msg);
    }
    m->spring = sized;
    return LF_OK;
}

size_t lf_paper_case_samples_bound(const lf_model *base)
{
    double dt = base->flight.output_dt_s > 0 ? base->flight.output_dt_s : 0.005;
    double nf = base->run.t_end_s / dt;
    if (!(nf <= LF_FLIGHT_MAX_SAMPLES)) {
        nf = LF_FLIGHT_MAX_SAMPLES; /* lf_pipeline_run refuses more (NaN too) */
    }
    return lf_leap_samples_bound(&base->leap) + (size_t)nf + 64;
}

lf_status lf_paper_case_run(const lf_model *base, const lf_paper_case *pc,
                            const lf_paper_case_opts *o, lf_model *m, lf_paper_case_result *r,
                            lf_error *err)
{
    memset(r, 0, sizeof *r);
    lf_error e;
    lf_error_clear(&e);
    lf_status st = lf_paper_case_model(base, pc, m, &r->sizing, &e);
    if (st == LF_OK) {
        lf_pipeline_opts po;
        lf_pipeline_opts_default(&po);
        if (o) {
            po.samples = o->samples;
            po.samples_cap = o->samples ? o->samples_cap : 0;
        }
        st = lf_pipeline_run(m, &po, &r->res, &e);
    }
    if (st != LF_OK) {
        snprintf(r->why, sizeof r->why, "%s", e.msg);
        return lf_error_set(err, st, "%s", e.msg);
    }
    r->ran = 1;
    r->weight_N = r->res.mass_kg * LF_G0;
    if (o && o->other_rotation) {
        int mine = m->flight.liftoff_rotation;
        m->flight.liftoff_rotation = mine == LF_ROTATION_NONE ? LF_ROTATION_LEAP : LF_ROTATION_NONE;
        r->alt_ran = lf_pipeline_run(m, NULL, &r->alt, NULL) == LF_OK;
        m->flight.liftoff_rotation = mine;
    }
    /* the wing alone at the paper's reported speed, frequency and theta_a */
    if (isfinite(pc->paper_speed_m_s)) {
        lf_wing *w = NULL;
        lf_aero_case_def ac = m->aerocase;
        ac.speed_m_s = pc->paper_speed_m_s;
        if (lf_wing_create(&m->wing, &m->air, &m->mst, &w, NULL) == LF_OK) {
            r->wing_ok = lf_aero_run(w, &ac, &r->wing, NULL, NULL) == LF_OK;
            lf_wing_free(w);
        }
    }
    return LF_OK;
}

int lf_paper_case_outcome(const lf_paper_case_result *r, double *speed_m_s, double *climb_m_s)
{
    const lf_flight_result *f = &r->res.flight;
    *speed_m_s = *climb_m_s = NAN;
    if (!r->ran || !r->res.lifted_off) {
        return 0; /* no flight to measure */
    }
    if (f->outcome == LF_OUT_STEADY) {
        *speed_m_s = f->steady.speed_m_s;
        *climb_m_s = f->steady.climb_rate_m_s;
    } else if (f->outcome == LF_OUT_TIME_LIMIT) {
        *speed_m_s = f->last_speed_m_s;
        *climb_m_s = f->last_climb_m_s;
    }
    /* steady.reached holds exactly when the outcome is LF_OUT_STEADY (fl_sim.c) */
    return f->steady.reached;
}
