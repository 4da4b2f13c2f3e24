/* SPDX-License-Identifier: MIT */
/* The report's reproduction rows of the paper's flights (§6.1, §6.2, Figs.
 * 13 and 14, the abstract; ERRATA #13, #14), made from the results the cases
 * gave (results.c): the leap cases against the paper's speeds and climb
 * rates, the wings flapping with no leap, the design space the paper swept.
 * The report renders them (cli/report_flight.c draws the figures the rows
 * name: flight-<case>-displacement, flight-<case>-lift, flight-noleap). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "leapflap/config.h"
#include "leapflap/model.h"
#include "leapflap/repro.h"

#define DEG (180.0 / 3.14159265358979323846)

#define FLIGHT_RTOL LF_REPRO_RTOL /* our criterion for a flight outcome: within 10 % */

enum { CASE1 = LF_PAPER_CASE1, CASE1B = LF_PAPER_CASE1B, CASE2 = LF_PAPER_CASE2, NCASES = 3 };

/* One leap case as the rows see it (a view of an lf_repro_case). */
typedef struct fcase {
    const char *id; /* figure ids: flight-<id>-... */
    double hz, theta_a_rad;
    int wanted; /* in [run] (lift-off speed > 0) */
    int ran;    /* the pipeline ran */
    const char *why;
    const lf_paper_case_result *r;
    lf_leap_sizing sz;
    lf_pipeline_result res;
    double paper_speed_m_s, paper_climb_m_s; /* what the paper reports for the case */
    int wing_ok;                             /* the wing alone at that speed was computed */
    lf_aero_summary wing;                    /* its cycle means */
    int ndiff;                               /* inputs that differ from the paper's case */
    char differ[256];                        /* ... in words */
} fcase;

static void fcase_of(int k, const lf_repro_case *q, fcase *f)
{
    memset(f, 0, sizeof *f);
    f->id = q->pc.id;
    f->hz = q->pc.frequency_hz;
    f->theta_a_rad = q->pc.theta_a_rad;
    f->paper_speed_m_s = q->pc.paper_speed_m_s;
    f->paper_climb_m_s = q->pc.paper_climb_m_s;
    f->wanted = q->wanted;
    f->r = &q->r;
    f->ran = q->r.ran;
    f->why = q->r.why;
    f->sz = q->r.sizing;
    f->res = q->r.res;
    f->wing_ok = q->r.wing_ok;
    f->wing = q->r.wing;
    f->ndiff = lf_paper_case_differs(k, &q->pc, f->differ, sizeof f->differ);
}

/* Speed and climb rate the case settled to: the steady state if reached,
 * else the mean over the last flap cycle (lf_paper_case_outcome). */
static void case_outcome(const fcase *c, double *speed, double *climb, int *steady)
{
    *steady = lf_paper_case_outcome(c->r, speed, climb);
}

/* A case flown with other inputs than the paper's (a [run] key moved) is not the paper's
 * case: no agreement or disagreement is claimed, whatever the numbers. */
static void inputs_note(lf_repro_row *w, const fcase *c)
{
    if (c->ndiff) {
        w->verdict = LF_VERDICT_INPUTS_DIFFER;
        lf_repro_row_note(w,
                          "Not the paper's case: the inputs differ (%s), so the paper's value is "
                          "not compared.",
                          c->differ);
    }
}

static void outcome_note(lf_repro_row *w, const fcase *c)
{
    if (!c->ran) {
        lf_repro_row_note(w, "%.500s", c->why);
        return;
    }
    const lf_flight_result *f = &c->res.flight;
    char a[32], b[32];
    lf_repro_row_note(w, "Lift-off at %s m/s (spring sized to k = %s N·m/rad); outcome: %s.",
                      lf_repro_num(a, sizeof a, c->res.liftoff_speed_m_s, 3),
                      lf_repro_num(b, sizeof b, c->sz.value, 3), f->reason);
    if (f->outcome == LF_OUT_TIME_LIMIT) {
        lf_repro_row_note(w, "No steady state: the value is the mean over the last flap cycle.");
    }
    if (c->wing_ok && c->res.mass_kg > 0) {
        double wt = c->res.mass_kg * LF_G0;
        lf_repro_row_note(w,
                          "Why, in the model's numbers: the wings alone at the paper's U = %s m/s, "
                          "f = %s Hz, theta_a = %.1f° give a cycle-mean lift of %.3f N, %.0f %% of "
                          "the %.3f N weight, and a mean thrust of %.3f N.",
                          lf_repro_num(a, sizeof a, c->paper_speed_m_s, 3),
                          lf_repro_num(b, sizeof b, c->hz, 3), c->theta_a_rad * DEG,
                          c->wing.mean_lift_N, 100.0 * c->wing.mean_lift_N / wt, wt,
                          c->wing.mean_thrust_N);
    }
}

/* What the paper's own numbers say about a steady flight at airspeed V with
 * climb rate w: its eq. (11) lift at V (C_L 0.873, rho 1.25, S 0.0121) against
 * its weight 0.660 N, and the thrust a steady climb needs, W sin(gamma). */
static void paper_arithmetic_note(lf_repro_row *w, double V, double climb)
{
    const double W = LF_PAPER_WEIGHT_N,
                 L = 0.5 * LF_PAPER_RHO_KG_M3 * V * V * LF_PAPER_AREA_M2 * LF_PAPER_CL;
    double gamma = asin(climb / V);
    lf_repro_row_note(w,
                      "By the paper's own numbers: its eq. (11) gives a lift of %.3f N at %.1f m/s "
                      "(%.0f %% of its 0.660 N weight), and a steady climb at %.1f m/s (path angle "
                      "%.0f°) needs a thrust of at least W sin(gamma) = %.2f N beyond the drag.",
                      L, V, 100.0 * L / W, climb, gamma * DEG, W * sin(gamma));
}

/* Compare a flight outcome; a case that ran but did not fly on is "differs"
 * with the outcome in words (never a made-up number). */
static void flight_compare(lf_repro_row *w, const fcase *c, double paper, double ours)
{
    lf_repro_row_compare(w, paper, ours, FLIGHT_RTOL, 3, LF_VERDICT_DIFFERS);
    if (c->ran && !isfinite(ours)) {
        const lf_flight_result *f = &c->res.flight;
        if (c->res.lifted_off && f->outcome == LF_OUT_TIME_LIMIT) {
            /* still flying when the run ended, before one complete flap cycle: no cycle
             * mean to compare, which says nothing about the flight */
            snprintf(w->ours_text, sizeof w->ours_text, "no complete flap cycle by t = %.2f s",
                     f->event_time_s);
            w->verdict = LF_VERDICT_NOT_COMPUTED;
            lf_repro_row_note(w, "Not obtained: the run ended before one complete flap cycle; "
                                 "lengthen [run] t_end_s.");
            return;
        }
        snprintf(w->ours_text, sizeof w->ours_text, "no sustained flight: %s at t = %.2f s",
                 lf_flight_outcome_name(f->outcome), f->event_time_s);
        w->verdict = LF_VERDICT_DIFFERS;
    }
}

static void case_rows(lf_repro_table *t, const fcase *cs)
{
    const fcase *c1 = &cs[CASE1], *c1b = &cs[CASE1B], *c2 = &cs[CASE2];
    double sp, cl;
    int st;
    lf_repro_row *w;
    const char *why_model =
        "The paper gives neither the tail, the body drag, the wing's hinge position nor the "
        "flapping amplitude, so the outcome depends on assumed parameters (docs/flight.md).";
    if (c1->wanted) {
        case_outcome(c1, &sp, &cl, &st);
        w = lf_repro_row_add(t, "§6.2, Fig. 13(a)",
                             "flight speed after an 8.8 m/s leap, 1 Hz, theta_a 4.5°", "m/s");
        if (w) {
            flight_compare(w, c1, c1->paper_speed_m_s, sp);
            snprintf(w->fig, sizeof w->fig, "flight-%s-displacement", c1->id);
            outcome_note(w, c1);
            inputs_note(w, c1);
            paper_arithmetic_note(w, c1->paper_speed_m_s, c1->paper_climb_m_s);
            lf_repro_row_note(w, "%s", why_model);
        }
        w = lf_repro_row_add(t, "§6.2, Fig. 13(a)",
                             "climb rate after an 8.8 m/s leap, 1 Hz, theta_a 4.5°", "m/s");
        if (w) {
            flight_compare(w, c1, c1->paper_climb_m_s, cl);
            snprintf(w->fig, sizeof w->fig, "flight-%s-displacement", c1->id);
            outcome_note(w, c1);
            inputs_note(w, c1);
        }
        w = lf_repro_row_add(t, "§6.2, Fig. 13(a)",
                             "\"a constant increase in height and distance\" (1 Hz, 8.8 m/s leap)",
                             "");
        if (w) {
            snprintf(w->paper_text, sizeof w->paper_text, "height and distance keep increasing");
            if (c1->ran && c1->res.lifted_off) {
                const lf_flight_result *f = &c1->res.flight;
                int climbing =
                    cl > 0 && (f->outcome == LF_OUT_STEADY || f->outcome == LF_OUT_TIME_LIMIT);
                w->verdict = climbing ? LF_VERDICT_REPRODUCED : LF_VERDICT_DIFFERS;
                if (isfinite(cl)) {
                    snprintf(w->ours_text, sizeof w->ours_text,
                             "%s at t = %.2f s; climb %.2f m/s at the end",
                             lf_flight_outcome_name(f->outcome), f->event_time_s, cl);
                } else if (f->outcome == LF_OUT_TIME_LIMIT) {
                    snprintf(w->ours_text, sizeof w->ours_text,
                             "no complete flap cycle by t = %.2f s", f->event_time_s);
                    w->verdict = LF_VERDICT_NOT_COMPUTED;
                } else {
                    snprintf(w->ours_text, sizeof w->ours_text,
                             "no sustained flight: %s at t = %.2f s",
                             lf_flight_outcome_name(f->outcome), f->event_time_s);
                }
            } else {
                snprintf(w->ours_text, sizeof w->ours_text, "not computed");
                w->verdict = LF_VERDICT_NOT_COMPUTED;
            }
            snprintf(w->criterion, sizeof w->criterion, "airborne and climbing at the end");
            snprintf(w->fig, sizeof w->fig, "flight-%s-displacement", c1->id);
            outcome_note(w, c1);
            inputs_note(w, c1);
        }
        {
            char fig[40];
            snprintf(fig, sizeof fig, "flight-%s-lift", c1->id);
            lf_repro_row_plotted(
                t, "§6.2, Fig. 13(b)",
                "lift at 1 Hz: \"limited fluctuation in amplitude due to low theta_a\"", fig,
                "lift over time in the figure");
        }
    }
    if (c1b->wanted) {
        case_outcome(c1b, &sp, &cl, &st);
        w = lf_repro_row_add(t, "Fig. 13 caption",
                             "flight speed after a 10 m/s leap, 1 Hz (caption)", "m/s");
        if (w) {
            flight_compare(w, c1b, c1b->paper_speed_m_s, sp);
            snprintf(w->fig, sizeof w->fig, "flight-%s-displacement", c1b->id);
            lf_repro_row_note(
                w, "ERRATA #13: the caption says 1 Hz and 10 m/s, the text 1 Hz and "
                   "8.8 m/s; we run both, the paper's outcome is stated for the text's.");
            outcome_note(w, c1b);
            inputs_note(w, c1b);
        }
        w = lf_repro_row_add(t, "Fig. 13 caption", "climb rate after a 10 m/s leap, 1 Hz (caption)",
                             "m/s");
        if (w) {
            flight_compare(w, c1b, c1b->paper_climb_m_s, cl);
            snprintf(w->fig, sizeof w->fig, "flight-%s-displacement", c1b->id);
            outcome_note(w, c1b);
            inputs_note(w, c1b);
        }
    }
    if (c2->wanted) {
        case_outcome(c2, &sp, &cl, &st);
        w = lf_repro_row_add(t, "§6.2, Fig. 14(a)",
                             "steady flight speed after a 9.2 m/s leap, 5 Hz", "m/s");
        if (w) {
            flight_compare(w, c2, c2->paper_speed_m_s, sp);
            snprintf(w->fig, sizeof w->fig, "flight-%s-displacement", c2->id);
            outcome_note(w, c2);
            inputs_note(w, c2);
            paper_arithmetic_note(w, c2->paper_speed_m_s, c2->paper_climb_m_s);
            lf_repro_row_note(w, "%s", why_model);
        }
        w = lf_repro_row_add(t, "§6.2, Fig. 14(a)", "steady climb rate after a 9.2 m/s leap, 5 Hz",
                             "m/s");
        if (w) {
            flight_compare(w, c2, c2->paper_climb_m_s, cl);
            snprintf(w->fig, sizeof w->fig, "flight-%s-displacement", c2->id);
            outcome_note(w, c2);
            inputs_note(w, c2);
        }
        w = lf_repro_row_add(t, "§6.2, Fig. 14(a)",
                             "a steady state is reached (5 Hz, 9.2 m/s leap)", "");
        if (w) {
            snprintf(w->paper_text, sizeof w->paper_text, "steady flight");
            if (c2->ran) {
                const lf_flight_result *f = &c2->res.flight;
                snprintf(w->ours_text, sizeof w->ours_text, "%s",
                         lf_flight_outcome_name(f->outcome));
                w->verdict = f->steady.reached ? LF_VERDICT_REPRODUCED : LF_VERDICT_DIFFERS;
            } else {
                snprintf(w->ours_text, sizeof w->ours_text, "not computed");
                w->verdict = LF_VERDICT_NOT_COMPUTED;
            }
            snprintf(w->criterion, sizeof w->criterion, "steady-state criterion of docs/flight.md");
            outcome_note(w, c2);
            inputs_note(w, c2);
        }
        {
            char fig[40];
            snprintf(fig, sizeof fig, "flight-%s-lift", c2->id);
            lf_repro_row_plotted(t, "§6.2, Fig. 14(b)", "lift at 5 Hz after a 9.2 m/s leap", fig,
                                 "lift over time in the figure");
        }
    }
    w = lf_repro_row_add(t, "abstract; ERRATA #14",
                         "abstract's cases: 45°, 12 m/s leap against 5 Hz with an 11 m/s leap", "");
    if (w) {
        snprintf(w->paper_text, sizeof w->paper_text,
                 "\"attains a steady-state flight which almost equals "
                 "its initial velocity\"");
        snprintf(w->ours_text, sizeof w->ours_text, "not run (the text's cases are run instead)");
        w->verdict = LF_VERDICT_CANNOT;
        lf_repro_row_note(w,
                          "ERRATA #14: the abstract's 12 m/s and 11 m/s leaps contradict the body "
                          "text (8.8 m/s at 1 Hz, 9.2 m/s at 5 Hz), which is where outcomes are "
                          "reported; run them with --set run.case2_liftoff_m_s=11 if wanted.");
    }
}

/* ---- wings flapping, no leap -------------------------------------------------- */

static void noleap_row(lf_repro_table *t, const lf_repro_noleap *nl)
{
    lf_repro_row *w =
        lf_repro_row_add(t, "§6.1", "wings flapping, no leap: lift-off at some frequency?", "");
    if (!w) {
        return;
    }
    snprintf(w->paper_text, sizeof w->paper_text, "no lift-off at any frequency");
    snprintf(w->fig, sizeof w->fig, "flight-noleap");
    if (!nl->ran) {
        snprintf(w->ours_text, sizeof w->ours_text, "not computed");
        w->verdict = LF_VERDICT_NOT_COMPUTED;
        lf_repro_row_note(w, "%.500s", nl->why);
        return;
    }
    double cmax = 0;
    for (int i = 0; i < nl->n; i++) {
        cmax = fmax(cmax, nl->carry[i]);
    }
    snprintf(w->ours_text, sizeof w->ours_text, "lift-off at %d of %d frequencies (%.2f-%.2f Hz)",
             nl->lifted, nl->n, nl->f[0], nl->f[nl->n - 1]);
    w->ours = nl->lifted;
    snprintf(w->criterion, sizeof w->criterion, "no frequency lifts off");
    w->verdict = nl->lifted == 0 ? LF_VERDICT_REPRODUCED : LF_VERDICT_DIFFERS;
    lf_repro_row_note(w,
                      "Vehicle at rest on the ground, wings flapping from t = 0; the largest "
                      "cycle-mean vertical aerodynamic force was %.2f of the weight. The paper ran "
                      "up to 18 Hz (its sweep range).",
                      cmax);
}

static void sweep_range_row(lf_repro_table *t, const lf_model *m)
{
    lf_repro_row *w = lf_repro_row_add(
        t, "§6.2", "design space swept: f 0.2-18 Hz, U 0.05-20 m/s, theta_a 0-10°", "");
    if (!w) {
        return;
    }
    lf_model *copy = malloc(sizeof *copy);
    lf_config cfg;
    lf_error err;
    lf_error_clear(&err);
    snprintf(w->paper_text, sizeof w->paper_text, "f 0.2-18 Hz, U 0.05-20 m/s, theta_a 0-10°");
    if (!copy) {
        snprintf(w->ours_text, sizeof w->ours_text, "not computed");
        lf_repro_row_note(w, "out of memory");
        return;
    }
    *copy = *m;
    if (lf_model_bind(copy, &cfg, &err) != LF_OK) {
        free(copy);
        snprintf(w->ours_text, sizeof w->ours_text, "not computed");
        lf_repro_row_note(w, "%.500s", err.msg);
        return;
    }
    static const char *const keys[3][2] = {
        {"wing", "frequency_hz"}, {"flight", "speed0_m_s"}, {"wing", "theta_a_rad"}};
    static const double lo[3] = {0.2, 0.05, 0.0}, hi[3] = {18.0, 20.0, 10.0 / DEG};
    int okc = 1;
    char txt[3][48];
    for (int k = 0; k < 3; k++) {
        void *base;
        double scale;
        const lf_param *p = lf_config_find(&cfg, keys[k][0], keys[k][1], &base, &scale);
        if (!p || p->min > lo[k] || p->max < hi[k]) {
            okc = 0;
        }
        snprintf(txt[k], sizeof txt[k], "%s.%s [%g, %g]", keys[k][0], keys[k][1], p ? p->min : NAN,
                 p ? p->max : NAN);
    }
    free(copy);
    snprintf(w->ours_text, sizeof w->ours_text, "accepted: %s, %s, %s %s", txt[0], txt[1], txt[2],
             "rad");
    snprintf(w->criterion, sizeof w->criterion, "the ranges are valid inputs");
    w->verdict = okc ? LF_VERDICT_REPRODUCED : LF_VERDICT_DIFFERS;
    lf_repro_row_note(w,
                      "`leapflap sweep --vary wing.frequency_hz=0.2:18:90 --vary "
                      "flight.speed0_m_s=0.05:20:100 --vary wing.theta_a_deg=0:10:11` runs the "
                      "paper's full grid (docs/sweep.md); give its output to `report --sweep` for "
                      "maps.");
}

void lf_repro_rows_flights(lf_repro_table *t, const lf_model *m, const lf_repro_results *res,
                           const lf_repro_noleap *nl)
{
    fcase *cs = malloc(NCASES * sizeof *cs);
    if (cs) {
        for (int k = 0; k < NCASES; k++) {
            fcase_of(k, &res->c[k], &cs[k]);
        }
        case_rows(t, cs);
        free(cs);
    }
    if (nl) {
        noleap_row(t, nl);
    }
    sweep_range_row(t, m);
}
