/* SPDX-License-Identifier: MIT */
/* The comparison rows of `leapflap run` (include/leapflap/repro.h): for each
 * of the paper's cases the paper's value beside ours, a verdict and, where
 * they differ, why, in numbers from the model itself. Built from the results
 * the cases gave (results.c); the CLI only renders them. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "leapflap/model.h"
#include "leapflap/repro.h"

#define RAD2DEG 57.29577951308232

/* A row of `leapflap run`: the paper's number beside ours, judged within LF_REPRO_RTOL. */
static lf_repro_row *row_add(lf_repro_table *t, const char *id, const char *q, const char *unit,
                             double paper, double ours)
{
    lf_repro_row *r = lf_repro_row_add(t, NULL, q, unit);
    if (!r) {
        return NULL;
    }
    snprintf(r->case_id, sizeof r->case_id, "%s", id);
    snprintf(r->criterion, sizeof r->criterion, "reproduced if within %g %%",
             100.0 * LF_REPRO_RTOL);
    r->paper = paper;
    r->ours = ours;
    if (isfinite(paper) && isfinite(ours)) {
        int ok = fabs(ours - paper) <= LF_REPRO_RTOL * fabs(paper);
        r->verdict = ok ? LF_VERDICT_REPRODUCED : LF_VERDICT_DIFFERS;
    } else {
        r->verdict = LF_VERDICT_DIFFERS;
    }
    return r;
}

/* A row whose result was not obtained because the leap did not lift off. */
static void no_liftoff_row(lf_repro_row *r, const char *reason)
{
    if (!r) {
        return;
    }
    snprintf(r->ours_text, sizeof r->ours_text, "n/a: no lift-off");
    if (strncmp(reason, "no lift-off", 11) == 0) {
        lf_repro_row_note(r, "Not obtained, %s.", reason);
    } else {
        lf_repro_row_note(r, "Not obtained, no lift-off: %s.", reason);
    }
}

/* ---- the ballistic leap ------------------------------------------------------------- */

static void ballistic_rows(const lf_repro_ballistic *b, lf_repro_table *t)
{
    const lf_leap_result *l = &b->leap;
    /* without a lift-off there is no launch, leap angle, apex or stance time to report:
     * words, never the zeros of an unfilled result */
    int up = l->lifted_off;
    int apex = up && l->apex_reached;
    lf_repro_row *w = row_add(t, "ballistic", "peak launch velocity", "m/s",
                              LF_PAPER_PEAK_SPEED_M_S, up ? l->peak_speed_m_s : NAN);
    if (up) {
        lf_repro_row_note(w,
                          "Lift-off at %.2f m/s (%s). ERRATA #6: 5.832 J into 66 g give at most "
                          "13.3 m/s; the leg releases %.2f J of the spring's %.2f J (the foot "
                          "unloads before the spring is spent, docs/leap.md).",
                          l->liftoff_speed_m_s, l->reason, l->spring_energy_J, l->spring_initial_J);
    } else {
        no_liftoff_row(w, l->reason);
    }
    w = row_add(t, "ballistic", "leap angle", "deg", LF_PAPER_LEAP_ANGLE_DEG,
                up ? l->liftoff_angle_rad * RAD2DEG : NAN);
    if (!up) {
        no_liftoff_row(w, l->reason);
    }
    w = row_add(t, "ballistic", "apex height", "m", LF_PAPER_APEX_M, apex ? l->apex_height_m : NAN);
    if (apex) {
        lf_repro_row_note(
            w,
            "ERRATA #8: 12.2 m/s at 45 deg rise (12.2 sin 45)^2/(2g) = 3.79 m; 0.86 m "
            "needs 5.8 m/s. Ours follows from its own lift-off speed: %.2f m/s at "
            "%.1f deg from %.3f m give %.2f m.",
            l->liftoff_speed_m_s, l->liftoff_angle_rad * RAD2DEG, l->z_m,
            l->z_m + pow(l->vz_m_s, 2) / (2 * LF_G0));
    } else if (up) {
        if (w) {
            snprintf(w->ours_text, sizeof w->ours_text, "n/a: no apex");
        }
        lf_repro_row_note(w, "No apex: the leap's flight did not reach its highest point (%s).",
                          l->reason);
    } else {
        no_liftoff_row(w, l->reason);
    }
    w = row_add(t, "ballistic", "peak kinetic energy", "J", LF_PAPER_PEAK_KE_J,
                up ? l->peak_kinetic_J : NAN);
    if (up) {
        lf_repro_row_note(w, "ERRATA #7: 1/2 0.066 12.2^2 = 4.91 J; 0.8186 J is 4.98 m/s for 66 g: "
                             "the paper's kinetic energy and speed cannot both hold.");
    } else {
        no_liftoff_row(w, l->reason);
    }
    w = row_add(t, "ballistic", "leaping (stance) time", "s", LF_PAPER_LEAP_TIME_S,
                up ? l->stance_time_s : NAN);
    if (up) {
        lf_repro_row_note(w, "ERRATA #9: the paper also says 12.2 m/s in 0.25 s; 5 ms is the "
                             "consistent reading.");
    } else {
        no_liftoff_row(w, l->reason);
    }
}

/* ---- the wings flapping with no leap ------------------------------------------------ */

static void noleap_row(const lf_repro_noleap *nl, lf_repro_table *t)
{
    int imax = 0;
    for (int i = 1; i < nl->n; i++) {
        imax = nl->carry[i] > nl->carry[imax] ? i : imax;
    }
    lf_repro_row *w = row_add(t, "no_leap", "lift-off with the wings alone", "", NAN, NAN);
    if (!w) {
        return;
    }
    snprintf(w->ours_text, sizeof w->ours_text, "%s at %d of %d frequencies",
             nl->lifted ? "lift-off" : "no lift-off", nl->lifted ? nl->lifted : nl->n, nl->n);
    snprintf(w->criterion, sizeof w->criterion, "no frequency lifts off");
    w->verdict = nl->lifted ? LF_VERDICT_DIFFERS : LF_VERDICT_REPRODUCED;
    lf_repro_row_note(w,
                      "Paper: \"even at high frequencies, the model was found to be unable to "
                      "produce adequate lift for lift-off\". Ours from %.3g to %.3g Hz at rest "
                      "on the ground: the cycle-mean vertical aerodynamic force reaches at most "
                      "%.1f %% of the weight (at %.3g Hz).",
                      nl->f[0], nl->f[nl->n - 1], 100 * nl->carry[imax], nl->f[imax]);
}

/* ---- the leap cases ------------------------------------------------------------------ */

static const char *rotation_name(int r)
{
    switch (r) {
    case LF_ROTATION_NONE: return "none (zero pitch rate at lift-off)";
    case LF_ROTATION_CONSERVE: return "conserved (the momenta of body and leg)";
    default: return "the leap's";
    }
}

/* A leap case's row: words where its value was not obtained (@p ours not
 * finite: @p miss), "not computed" when the flight was shorter than a flap
 * cycle, and "inputs differ" when the case was not flown with the paper's
 * inputs (@p ndiff of them, @p differ in words): the paper's value stays the
 * paper's, and no agreement is claimed for another case. */
static void case_row_status(lf_repro_row *w, double ours, const char *miss, int no_cycle, int ndiff,
                            const char *differ, const char *source)
{
    if (!w) {
        return;
    }
    if (!isfinite(ours)) {
        snprintf(w->ours_text, sizeof w->ours_text, "%s", miss);
        if (no_cycle) {
            w->verdict = LF_VERDICT_NOT_COMPUTED;
            lf_repro_row_note(
                w, "Not obtained: the flight ended before one complete flap cycle, so it "
                   "has no cycle-mean airspeed or climb rate; lengthen [run] t_end_s.");
        }
    }
    if (ndiff) {
        w->verdict = LF_VERDICT_INPUTS_DIFFER;
        lf_repro_row_note(
            w,
            "Inputs differ from the paper's: %s. The paper column is the paper's value "
            "for its own case (%s), so no agreement is claimed.",
            differ, source);
    }
}

/* Why a flying case differs, in the model's own numbers. */
static void why_flight(lf_repro_row *w, const lf_repro_case *rc, const lf_model *base)
{
    const lf_paper_case_result *c = &rc->r;
    const lf_paper_case *pc = &rc->pc;
    if (!w || !c->ran) {
        return;
    }
    const lf_flight_result *f = &c->res.flight;
    if (c->res.lifted_off) {
        lf_repro_row_note(
            w, "Lift-off %.2f m/s at %.1f deg (spring sized to k = %.4g N*m/rad); outcome: %s.",
            c->res.liftoff_speed_m_s, c->res.liftoff_angle_rad * RAD2DEG, c->sizing.value,
            f->reason);
    } else {
        lf_repro_row_note(w, "No lift-off (spring sized to k = %.4g N*m/rad): %s.", c->sizing.value,
                          f->reason);
    }
    /* max_carry_fraction is NAN when no cycle mean was taken (lf_paper_case_run) */
    if (c->res.lifted_off && f->carry_time_s < 0 && isfinite(f->max_carry_fraction)) {
        lf_repro_row_note(
            w,
            "The wings never carry the weight: the cycle-mean vertical aerodynamic force "
            "reaches at most %.0f %% of it.",
            100 * f->max_carry_fraction);
    }
    if (c->wing_ok && isfinite(pc->paper_speed_m_s)) {
        double rho = base->air.density_kg_m3, V = pc->paper_speed_m_s;
        double S = c->wing.dynamic_pressure_area_N / (0.5 * rho * V * V);
        double cl_need = c->weight_N / (0.5 * rho * V * V * S);
        double p_climb = c->weight_N * (isfinite(pc->paper_climb_m_s) ? pc->paper_climb_m_s : 0.0);
        lf_repro_row_note(
            w,
            "Why: the wing alone at the paper's U = %.1f m/s, f = %.3g Hz, theta_a = %.1f "
            "deg gives a cycle-mean lift of %.3f N (%.0f %% of the %.3f N weight, C_L = "
            "%.2f where level flight needs %.2f) and a mean thrust of %+.4f N; climbing at "
            "%.1f m/s takes m g v = %.2f W, the wings' mean aerodynamic power is %.4f W.",
            V, pc->frequency_hz, pc->theta_a_rad * RAD2DEG, c->wing.mean_lift_N,
            100 * c->wing.mean_lift_N / c->weight_N, c->weight_N, c->wing.CL_mean, cl_need,
            c->wing.mean_thrust_N, isfinite(pc->paper_climb_m_s) ? pc->paper_climb_m_s : 0.0,
            p_climb, c->wing.mean_power_W);
        lf_repro_row_note(
            w,
            "With this wing (%.4g m^2, AR %.3g, amplitude %.0f deg) the paper's climbing "
            "flight is out of reach of MST; the paper gives no tail, hinge position or "
            "amplitude (ERRATA #10-11; docs/flight.md).",
            S, base->wing.span_m * base->wing.span_m / S, base->wing.amplitude_rad * RAD2DEG);
    }
    if (c->alt_ran && c->res.lifted_off) {
        int other =
            base->flight.liftoff_rotation == LF_ROTATION_NONE ? LF_ROTATION_LEAP : LF_ROTATION_NONE;
        lf_repro_row_note(
            w,
            "The leap leaves the vehicle turning at %.1f rad/s; flown with liftoff_rotation "
            "= %s instead of %s: %s.",
            c->res.liftoff_q_rad_s, rotation_name(other),
            rotation_name(base->flight.liftoff_rotation), c->alt.flight.reason);
    }
}

static void case_rows(const lf_model *base, int k, const lf_repro_case *c, lf_repro_table *t)
{
    const lf_paper_case *pc = &c->pc;
    const lf_paper_case_result *cr = &c->r;
    const lf_run_def *rd = &base->run;
    lf_paper_inputs pin;
    lf_paper_case_inputs(k, &pin);
    char differ[256];
    int ndiff = lf_paper_case_differs(k, pc, differ, sizeof differ);
    double sp, cl;
    lf_paper_case_outcome(cr, &sp, &cl);
    const lf_flight_result *f = &cr->res.flight;
    /* still airborne at the end but no cycle means: the flight was shorter than a
     * flap cycle (lf_paper_case_run leaves them NAN) */
    int no_cycle =
        cr->res.lifted_off && f->outcome == LF_OUT_TIME_LIMIT && isnan(f->last_speed_m_s);
    char miss[200] = "";
    if (!cr->res.lifted_off) {
        snprintf(miss, sizeof miss, "n/a: no lift-off");
    } else if (no_cycle) {
        snprintf(miss, sizeof miss, "n/a: no complete flap cycle in %.3g s", rd->t_end_s);
    } else {
        snprintf(miss, sizeof miss, "no sustained flight: %s at t = %.2f s",
                 lf_flight_outcome_name(f->outcome), f->event_time_s);
    }
    char q[128];
    snprintf(q, sizeof q, "flight speed after a %.3g m/s leap, %.3g Hz", pc->liftoff_m_s,
             pc->frequency_hz);
    lf_repro_row *w = row_add(t, pc->id, q, "m/s", pc->paper_speed_m_s, sp);
    case_row_status(w, sp, miss, no_cycle, ndiff, differ, pin.source);
    why_flight(w, c, base);
    snprintf(q, sizeof q, "climb rate after a %.3g m/s leap, %.3g Hz", pc->liftoff_m_s,
             pc->frequency_hz);
    w = row_add(t, pc->id, q, "m/s", pc->paper_climb_m_s, cl);
    case_row_status(w, cl, miss, no_cycle, ndiff, differ, pin.source);
    lf_repro_row_note(w, "Outcome: %s.", f->reason);
    snprintf(q, sizeof q, "lift-off speed, %.3g Hz case", pc->frequency_hz);
    /* the paper column: the paper's lift-off speed, not the configured one */
    w = row_add(t, pc->id, q, "m/s", pin.liftoff_m_s,
                cr->res.lifted_off ? cr->res.liftoff_speed_m_s : NAN);
    case_row_status(w, cr->res.lifted_off ? 0.0 : NAN, "n/a: no lift-off", 0, ndiff, differ,
                    pin.source);
    if (ndiff && cr->res.lifted_off) {
        lf_repro_row_note(w, "Requested %.4g m/s ([run] %s_liftoff_m_s), got %.4g m/s.",
                          pc->liftoff_m_s, pc->id, cr->res.liftoff_speed_m_s);
    }
    if (cr->res.lifted_off) {
        lf_repro_row_note(
            w,
            "The spring is sized for the requested lift-off (stiffness %.4g N*m/rad); "
            "the wings act on the stance through the leap's force hook.",
            cr->sizing.value);
    } else {
        lf_repro_row_note(w, "Not obtained: %s.", f->reason);
    }
}

/* the rows lf_repro_table_build makes for @p res */
static int expected_rows(const lf_repro_results *res)
{
    int n = (res->have_ballistic && res->bal.ran ? 5 : 0) + (res->have_noleap && res->nl.ran);
    for (int k = 0; k < LF_PAPER_NCASES; k++) {
        n += res->c[k].wanted && res->c[k].r.ran ? 3 : 0;
    }
    return n;
}

lf_status lf_repro_table_build(const lf_model *base, const lf_repro_results *res, lf_repro_table *t,
                               lf_error *err)
{
    lf_repro_table_free(t);
    if (res->have_ballistic && res->bal.ran) {
        ballistic_rows(&res->bal, t);
    }
    if (res->have_noleap && res->nl.ran) {
        noleap_row(&res->nl, t);
    }
    for (int k = 0; k < LF_PAPER_NCASES; k++) {
        if (res->c[k].wanted && res->c[k].r.ran) {
            case_rows(base, k, &res->c[k], t);
        }
    }
    if (t->n != expected_rows(res)) {
        return lf_error_set(err, LF_ENOMEM, "out of memory for the comparison rows (%d made)",
                            t->n);
    }
    return LF_OK;
}
