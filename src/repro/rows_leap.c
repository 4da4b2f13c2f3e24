/* SPDX-License-Identifier: MIT */
/* The report's reproduction rows of the vehicle and the leap with the wings
 * off (paper §2, §5 Table 1, §6.1, Fig. 10; ERRATA #4-9), made from the
 * ballistic leap the report draws (results.c: lf_repro_ballistic_run) and,
 * for the design stiffness, the leap stage's spring sizing. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "leapflap/leap.h"
#include "leapflap/model.h"
#include "leapflap/repro.h"

#define DEG (180.0 / 3.14159265358979323846)

/* Criteria: the paper's own arithmetic within 1 %; an outcome of the model
 * (the leap, the sized spring) within 10 %, as `leapflap run` judges them. */
#define RTOL_ARITH 0.01
#define RTOL_MODEL LF_REPRO_RTOL

/* The leap as the rows see it. */
typedef struct leapview {
    int ran;                   /* the leap was simulated (whatever its outcome) */
    const lf_leap_result *res; /* its result (zeros when !ran) */
    const lf_leap_sample *s;   /* its samples */
    size_t n;
    const char *why; /* why not, when !ran */
} leapview;

/* R^2 of a least-squares line through the stance speed: 1 for constant acceleration. */
static double stance_linearity(const leapview *L)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
    int n = 0;
    for (size_t i = 0; i < L->n; i++) {
        if (L->s[i].phase != LF_LEAP_STANCE) {
            continue;
        }
        double x = L->s[i].t_s, y = L->s[i].speed_m_s;
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
        syy += y * y;
        n++;
    }
    if (n < 3) {
        return NAN;
    }
    double cxx = sxx - sx * sx / n, cxy = sxy - sx * sy / n, cyy = syy - sy * sy / n;
    if (cxx <= 0 || cyy <= 0) {
        return NAN;
    }
    return cxy * cxy / (cxx * cyy);
}

static double max_kinetic(const leapview *L)
{
    double k = NAN;
    for (size_t i = 0; i < L->n; i++) {
        if (!(L->s[i].kinetic_J <= k)) {
            k = L->s[i].kinetic_J;
        }
    }
    return k;
}

void lf_repro_rows_leap(lf_repro_table *t, const lf_model *m, const lf_leap_result *leap,
                        const lf_leap_sample *samples, size_t nsamples, const char *why)
{
    const lf_leap_result none = {0};
    const leapview view = {leap != NULL, leap ? leap : &none, samples, leap ? nsamples : 0,
                           why ? why : ""};
    const leapview *L = &view;
    const lf_leap_result *res = L->res;
    int ok = L->ran;
    int lifted = ok && res->lifted_off;
    double legs = m->leap.legs > 0 ? m->leap.legs : 1;
    char a[64], b[64], c[64];

    /* ---- masses (Table 1, abstract) ---- */
    double mass = ok ? res->mass_kg : NAN;
    lf_repro_row *w = lf_repro_row_add(t, "Table 1", "vehicle mass: body 55 g + leg 11 g", "g");
    if (w) {
        lf_repro_row_compare(w, 1e3 * (LF_PAPER_BODY_KG + LF_PAPER_LEG_KG), 1e3 * mass, RTOL_ARITH,
                             4, LF_VERDICT_DIFFERS);
        lf_repro_row_note(w,
                          "ERRATA #5: the 66 g of Table 1 is the model's mass. Ours: body %s g "
                          "([body] mass_kg) + %g leg(s) of %s g (hollow carbon-fibre tubes and "
                          "joint masses, [leg]).",
                          lf_repro_num(a, sizeof a, 1e3 * m->body.mass_kg, 4), legs,
                          lf_repro_num(b, sizeof b, 1e3 * (mass - m->body.mass_kg) / legs, 3));
    }
    w = lf_repro_row_add(t, "Table 1; §6.1", "leg mass (\"the model weighs about 11 grams\")", "g");
    if (w) {
        lf_repro_row_compare(w, 1e3 * LF_PAPER_LEG_KG, 1e3 * (mass - m->body.mass_kg), 0.05, 3,
                             LF_VERDICT_DIFFERS);
        lf_repro_row_note(w, "Leg links as hollow carbon-fibre tubes with joint masses "
                             "(docs/linkage.md); the paper gives no tube sizes.");
    }
    w = lf_repro_row_add(t, "abstract",
                         "vehicle mass (\"the 30-gram flapping-wing aerial vehicle\")", "g");
    if (w) {
        lf_repro_row_compare(w, 1e3 * LF_PAPER_ABSTRACT_KG, 1e3 * mass, 0.05, 4, LF_VERDICT_CANNOT);
        lf_repro_row_note(
            w, "ERRATA #5: the abstract's 30 g contradicts Table 1 (55 g + 11 g = 66 g); "
               "we model Table 1.");
    }
    w = lf_repro_row_add(t, "Table 1", "total weight", "N");
    if (w) {
        lf_repro_row_compare(w, LF_PAPER_WEIGHT_N, mass * LF_G0, RTOL_ARITH, 4, LF_VERDICT_DIFFERS);
        lf_repro_row_note(w, "ERRATA #5: 0.660 N corresponds to 67.3 g, not the 66 g of the same "
                             "table (g = 9.81 m/s²); the weight follows from the mass here.");
    }

    /* ---- the spring (§6.1, ERRATA #4) ---- */
    const lf_leap_sample *s0 = (ok && L->n > 0) ? &L->s[0] : NULL;
    w = lf_repro_row_add(t, "§6.1", "spring maximum twist theta_max", "rad");
    if (w) {
        double wind = s0 ? s0->twist_rad : NAN;
        lf_repro_row_compare(w, LF_PAPER_THETA_MAX_RAD, wind, 0.005, 3, LF_VERDICT_CANNOT);
        lf_repro_row_note(w,
                          "ERRATA #4: the printed 2.6 rad contradicts the paper's own 4.32 N·m "
                          "and 5.832 J, which both follow from 2.7 rad with k = 1.6 N·m/rad; 2.7 "
                          "is the default ([spring] windup_rad; --set spring.windup_rad=2.6 runs "
                          "the printed value).");
    }
    w = lf_repro_row_add(t, "§6.1", "spring preload torque at the crouch", "N*m");
    if (w) {
        lf_repro_row_compare(w, LF_PAPER_PRELOAD_NM, s0 ? s0->spring_torque_Nm / legs : NAN,
                             RTOL_ARITH, 4, LF_VERDICT_DIFFERS);
        lf_repro_row_note(w, "k x twist at the crouch, per leg. 1.6 x 2.6 = 4.16 N·m; 1.6 x 2.7 = "
                             "4.32 N·m (ERRATA #4).");
    }
    w = lf_repro_row_add(t, "§6.1", "elastic energy stored in the spring", "J");
    if (w) {
        lf_repro_row_compare(w, LF_PAPER_SPRING_J, ok ? res->spring_initial_J / legs : NAN,
                             RTOL_ARITH, 4, LF_VERDICT_DIFFERS);
        lf_repro_row_note(w, "The printed formula E = ½k(theta_max) lacks the square (ERRATA #4): "
                             "½ 1.6 2.6² = 5.408 J, ½ 1.6 2.7² = 5.832 J. Per leg.");
    }
    /* spring sizing for the paper's design lift-off speed */
    w = lf_repro_row_add(t, "§6.1", "stiffness that gives the 10 m/s design lift-off speed",
                         "N*m/rad");
    if (w) {
        lf_leap_def ld = m->leap;
        ld.size_param = LF_SIZE_STIFFNESS;
        lf_spring_def sized;
        lf_leap_sizing sz;
        lf_error err;
        lf_error_clear(&err);
        memset(&sz, 0, sizeof sz);
        lf_status st = lf_leap_size_spring(&m->leg, &m->body, &m->spring, &ld,
                                           LF_PAPER_DESIGN_SPEED_M_S, &sized, &sz, &err);
        if (st == LF_OK && sz.found) {
            lf_repro_row_compare(w, LF_PAPER_K_NM_RAD, sz.value, RTOL_MODEL, 3, LF_VERDICT_DIFFERS);
            lf_repro_row_note(
                w,
                "Our spring sizing (Brent's method on the lift-off speed, windup "
                "%s rad kept) gives %s m/s with this stiffness.",
                lf_repro_num(a, sizeof a, s0 ? s0->twist_rad : m->spring.windup_rad, 3),
                lf_repro_num(b, sizeof b, sz.speed_m_s, 4));
        } else {
            lf_repro_row_compare(w, LF_PAPER_K_NM_RAD, NAN, RTOL_MODEL, 3, LF_VERDICT_DIFFERS);
            lf_repro_row_note(w, "Sizing failed: %.300s", sz.reason[0] ? sz.reason : err.msg);
        }
    }

    /* ---- the leap (§6.1, Fig. 10) ---- */
    double peak_v = NAN;
    if (lifted) {
        peak_v = fmax(res->peak_speed_m_s, res->liftoff_speed_m_s);
    }
    w = lf_repro_row_add(t, "§6.1, Fig. 10(b)", "peak launch velocity (wings off)", "m/s");
    if (w) {
        lf_repro_row_compare(w, LF_PAPER_PEAK_SPEED_M_S, peak_v, RTOL_MODEL, 3, LF_VERDICT_DIFFERS);
        snprintf(w->fig, sizeof w->fig, "leap-speed");
        if (lifted) {
            lf_repro_row_note(
                w,
                "Of the %s J stored, the spring releases %s J before lift-off (%s at "
                "crank %.1f° of a stroke from %.1f° towards the stop at %.1f°); %s %% "
                "of that reaches the vehicle as kinetic energy. ERRATA #6: 5.832 J "
                "into 66 g with no losses gives at most 13.3 m/s; 12.2 m/s needs 84 %%.",
                lf_repro_num(a, sizeof a, res->spring_initial_J, 4),
                lf_repro_num(b, sizeof b, res->spring_energy_J, 3),
                res->cause == LF_LIFTOFF_STOP ? "the leg reaches its stop"
                                              : "the ground force vanishes",
                res->crank_rad * DEG, m->leap.crouch_rad * DEG, res->stop_rad * DEG,
                lf_repro_num(c, sizeof c, 100.0 * res->energy_efficiency, 3));
        } else {
            lf_repro_row_note(w, "%.400s", ok ? res->reason : L->why);
        }
    }
    w = lf_repro_row_add(t, "§6.1", "leap angle (direction of the lift-off velocity)", "deg");
    if (w) {
        lf_repro_row_compare(w, LF_PAPER_LEAP_ANGLE_DEG,
                             lifted ? res->liftoff_angle_rad * DEG : NAN, RTOL_MODEL, 3,
                             LF_VERDICT_DIFFERS);
        lf_repro_row_note(w, "Set by the foot inclination [leap] foot_angle_rad and the leg's "
                             "geometry; the paper does not give its leg pose.");
    }
    w = lf_repro_row_add(t, "§6.1, Fig. 10(b)", "time to reach the peak velocity", "s");
    if (w) {
        lf_repro_row_compare(w, LF_PAPER_PEAK_TIME_S, lifted ? res->stance_time_s : NAN, RTOL_MODEL,
                             3, LF_VERDICT_CANNOT);
        lf_repro_row_note(w,
                          "Ours is the stance time, from the crouch to lift-off, out of the "
                          "dynamics. ERRATA #9: 12.2 m/s in 0.25 s is 48.8 m/s² (about 5 g); the "
                          "same paragraph calls the leap 5 ms, so the two cannot both hold.");
    }
    w = lf_repro_row_add(t, "§6.1", "\"time of leaping, which is five milliseconds\"", "s");
    if (w) {
        lf_repro_row_compare(w, LF_PAPER_LEAP_TIME_S, lifted ? res->stance_time_s : NAN, RTOL_MODEL,
                             3, LF_VERDICT_CANNOT);
        lf_repro_row_note(w, "ERRATA #9: 12.2 m/s in 5 ms would be about 250 g; the stance time "
                             "comes out of the dynamics, it is not set.");
    }
    w = lf_repro_row_add(t, "§6.1, Fig. 10(a)", "maximum height of the ballistic leap", "m");
    if (w) {
        lf_repro_row_compare(w, LF_PAPER_APEX_M,
                             lifted && res->apex_reached ? res->apex_height_m : NAN, RTOL_MODEL, 3,
                             LF_VERDICT_CANNOT);
        snprintf(w->fig, sizeof w->fig, "leap-height");
        double v45 = LF_PAPER_PEAK_SPEED_M_S * sin(45.0 / DEG);
        lf_repro_row_note(w,
                          "ERRATA #8: 12.2 m/s at 45° rises %s m; 0.86 m needs 5.8 m/s. The "
                          "paper's apex contradicts its own lift-off velocity.",
                          lf_repro_num(a, sizeof a, v45 * v45 / (2.0 * LF_G0), 3));
    }
    w = lf_repro_row_add(t, "§6.1, Fig. 10(c)", "peak kinetic energy", "J");
    if (w) {
        lf_repro_row_compare(w, LF_PAPER_PEAK_KE_J, lifted ? max_kinetic(L) : NAN, RTOL_MODEL, 4,
                             LF_VERDICT_CANNOT);
        snprintf(w->fig, sizeof w->fig, "leap-energy");
        lf_repro_row_note(w, "ERRATA #7: ½ 0.066 12.2² = 4.91 J; 0.8186 J corresponds to 4.98 m/s "
                             "for 66 g. The kinetic-energy and velocity figures cannot both hold.");
    }
    w = lf_repro_row_add(
        t, "§6.1, Fig. 10(b)",
        "\"sharp linear growth\" of the launch velocity (constant acceleration): R² "
        "of a straight line through the stance speed",
        "1");
    if (w) {
        snprintf(w->paper_text, sizeof w->paper_text, "linear (R² = 1)");
        lf_repro_row_compare(w, 1.0, lifted ? stance_linearity(L) : NAN, 0.02, 4,
                             LF_VERDICT_DIFFERS);
        snprintf(w->criterion, sizeof w->criterion, "R² >= 0.98");
        snprintf(w->fig, sizeof w->fig, "leap-stance");
        lf_repro_row_note(w,
                          "A torsion spring through a four-bar gives a torque that falls as it "
                          "unwinds and a leverage that changes with the pose; the acceleration is "
                          "constant only if the two compensate.");
    }
    w = lf_repro_row_add(t, "§2 (pigeon [11])", "peak ground reaction in body weights", "1");
    if (w) {
        snprintf(w->paper_text, sizeof w->paper_text, "about 4 body weights (bird)");
        lf_repro_row_compare(w, LF_PAPER_GRF_BW, lifted ? res->peak_grf_bw : NAN, 0.25, 3,
                             LF_VERDICT_DIFFERS);
        snprintf(w->fig, sizeof w->fig, "leap-stance");
        lf_repro_row_note(
            w,
            "A measurement on rock pigeons the paper cites, not a result for its "
            "vehicle. The spring-driven leg throws the vehicle to %s m/s in %s ms, a "
            "mean acceleration of %s g: far harder than a bird's push.",
            lf_repro_num(a, sizeof a, lifted ? res->liftoff_speed_m_s : NAN, 3),
            lf_repro_num(b, sizeof b, lifted ? 1e3 * res->stance_time_s : NAN, 3),
            lf_repro_num(c, sizeof c,
                         lifted ? res->liftoff_speed_m_s / res->stance_time_s / LF_G0 : NAN, 3));
    }
}
