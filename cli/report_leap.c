/* SPDX-License-Identifier: MIT */
/* Report section: the leap with the wings off (the paper's Fig. 10 a-c and
 * the ground reaction), and its rows of the reproduction table (paper §2,
 * §5 Table 1, §6.1; ERRATA #4-9). */
#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "leapflap/leap.h"
#include "report.h"

#define DEG (180.0 / M_PI)

/* What the paper reports for the leap: LF_PAPER_* (include/leapflap/repro.h). */

/* Criteria: the paper's own arithmetic within 1 %; an outcome of the model
 * (the leap, the sized spring) within 10 %, as `leapflap run` judges them. */
#define RTOL_ARITH 0.01
#define RTOL_MODEL LF_REPRO_RTOL

void cli_rep_leap_free(cli_rep_leap *l)
{
    lf_repro_ballistic_free(&l->own);
    l->s = NULL;
    l->n = 0;
}

void cli_rep_leap_compute(cli_report *r)
{
    const lf_model *m = r->m;
    cli_rep_leap *L = &r->leap;
    memset(L, 0, sizeof *L);
    lf_error err;
    lf_error_clear(&err);
    if (lf_leap_chain_build(&m->leg, &m->body, &m->spring, &m->leap, &L->chain, &err) != LF_OK) {
        snprintf(L->why, sizeof L->why, "%s", err.msg);
        return;
    }
    L->have_chain = 1;
    /* the ballistic leap, one definition: `leapflap run`'s (handed over) or our own run
     * of the same library function */
    const lf_repro_ballistic *b = &L->own;
    if (r->res && r->res->have_ballistic) {
        b = &r->res->bal;
    } else {
        lf_repro_ballistic_run(m, &L->own, NULL);
    }
    if (!b->leap_ran) {
        snprintf(L->why, sizeof L->why, "%s", b->why);
        return;
    }
    L->ran = 1;
    L->res = b->leap;
    L->s = b->leap_s;
    L->n = b->leap_n;
}

/* R^2 of a least-squares line through the stance speed: 1 for constant acceleration. */
static double stance_linearity(const cli_rep_leap *L)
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

static double max_kinetic(const cli_rep_leap *L)
{
    double k = NAN;
    for (size_t i = 0; i < L->n; i++) {
        if (!(L->s[i].kinetic_J <= k)) {
            k = L->s[i].kinetic_J;
        }
    }
    return k;
}

static void leap_rows(cli_report *r)
{
    const lf_model *m = r->m;
    const cli_rep_leap *L = &r->leap;
    const lf_leap_result *res = &L->res;
    int ok = L->ran;
    int lifted = ok && res->lifted_off;
    double legs = m->leap.legs > 0 ? m->leap.legs : 1;
    char a[64], b[64], c[64];

    /* ---- masses (Table 1, abstract) ---- */
    double mass = ok ? res->mass_kg : NAN;
    lf_repro_row *w = cli_rep_row_add(r, "Table 1", "vehicle mass: body 55 g + leg 11 g", "g");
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
    w = cli_rep_row_add(r, "Table 1; §6.1", "leg mass (\"the model weighs about 11 grams\")", "g");
    if (w) {
        lf_repro_row_compare(w, 1e3 * LF_PAPER_LEG_KG, 1e3 * (mass - m->body.mass_kg), 0.05, 3,
                             LF_VERDICT_DIFFERS);
        lf_repro_row_note(w, "Leg links as hollow carbon-fibre tubes with joint masses "
                             "(docs/linkage.md); the paper gives no tube sizes.");
    }
    w = cli_rep_row_add(r, "abstract",
                        "vehicle mass (\"the 30-gram flapping-wing aerial vehicle\")", "g");
    if (w) {
        lf_repro_row_compare(w, 1e3 * LF_PAPER_ABSTRACT_KG, 1e3 * mass, 0.05, 4, LF_VERDICT_CANNOT);
        lf_repro_row_note(
            w, "ERRATA #5: the abstract's 30 g contradicts Table 1 (55 g + 11 g = 66 g); "
               "we model Table 1.");
    }
    w = cli_rep_row_add(r, "Table 1", "total weight", "N");
    if (w) {
        lf_repro_row_compare(w, LF_PAPER_WEIGHT_N, mass * LF_G0, RTOL_ARITH, 4, LF_VERDICT_DIFFERS);
        lf_repro_row_note(w, "ERRATA #5: 0.660 N corresponds to 67.3 g, not the 66 g of the same "
                             "table (g = 9.81 m/s²); the weight follows from the mass here.");
    }

    /* ---- the spring (§6.1, ERRATA #4) ---- */
    const lf_leap_sample *s0 = (ok && L->n > 0) ? &L->s[0] : NULL;
    w = cli_rep_row_add(r, "§6.1", "spring maximum twist theta_max", "rad");
    if (w) {
        double wind = s0 ? s0->twist_rad : NAN;
        lf_repro_row_compare(w, LF_PAPER_THETA_MAX_RAD, wind, 0.005, 3, LF_VERDICT_CANNOT);
        lf_repro_row_note(w,
                          "ERRATA #4: the printed 2.6 rad contradicts the paper's own 4.32 N·m "
                          "and 5.832 J, which both follow from 2.7 rad with k = 1.6 N·m/rad; 2.7 "
                          "is the default ([spring] windup_rad; --set spring.windup_rad=2.6 runs "
                          "the printed value).");
    }
    w = cli_rep_row_add(r, "§6.1", "spring preload torque at the crouch", "N*m");
    if (w) {
        lf_repro_row_compare(w, LF_PAPER_PRELOAD_NM, s0 ? s0->spring_torque_Nm / legs : NAN,
                             RTOL_ARITH, 4, LF_VERDICT_DIFFERS);
        lf_repro_row_note(w, "k x twist at the crouch, per leg. 1.6 x 2.6 = 4.16 N·m; 1.6 x 2.7 = "
                             "4.32 N·m (ERRATA #4).");
    }
    w = cli_rep_row_add(r, "§6.1", "elastic energy stored in the spring", "J");
    if (w) {
        lf_repro_row_compare(w, LF_PAPER_SPRING_J, ok ? res->spring_initial_J / legs : NAN,
                             RTOL_ARITH, 4, LF_VERDICT_DIFFERS);
        lf_repro_row_note(w, "The printed formula E = ½k(theta_max) lacks the square (ERRATA #4): "
                             "½ 1.6 2.6² = 5.408 J, ½ 1.6 2.7² = 5.832 J. Per leg.");
    }
    /* spring sizing for the paper's design lift-off speed */
    w = cli_rep_row_add(r, "§6.1", "stiffness that gives the 10 m/s design lift-off speed",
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
    w = cli_rep_row_add(r, "§6.1, Fig. 10(b)", "peak launch velocity (wings off)", "m/s");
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
    w = cli_rep_row_add(r, "§6.1", "leap angle (direction of the lift-off velocity)", "deg");
    if (w) {
        lf_repro_row_compare(w, LF_PAPER_LEAP_ANGLE_DEG,
                             lifted ? res->liftoff_angle_rad * DEG : NAN, RTOL_MODEL, 3,
                             LF_VERDICT_DIFFERS);
        lf_repro_row_note(w, "Set by the foot inclination [leap] foot_angle_rad and the leg's "
                             "geometry; the paper does not give its leg pose.");
    }
    w = cli_rep_row_add(r, "§6.1, Fig. 10(b)", "time to reach the peak velocity", "s");
    if (w) {
        lf_repro_row_compare(w, LF_PAPER_PEAK_TIME_S, lifted ? res->stance_time_s : NAN, RTOL_MODEL,
                             3, LF_VERDICT_CANNOT);
        lf_repro_row_note(w,
                          "Ours is the stance time, from the crouch to lift-off, out of the "
                          "dynamics. ERRATA #9: 12.2 m/s in 0.25 s is 48.8 m/s² (about 5 g); the "
                          "same paragraph calls the leap 5 ms, so the two cannot both hold.");
    }
    w = cli_rep_row_add(r, "§6.1", "\"time of leaping, which is five milliseconds\"", "s");
    if (w) {
        lf_repro_row_compare(w, LF_PAPER_LEAP_TIME_S, lifted ? res->stance_time_s : NAN, RTOL_MODEL,
                             3, LF_VERDICT_CANNOT);
        lf_repro_row_note(w, "ERRATA #9: 12.2 m/s in 5 ms would be about 250 g; the stance time "
                             "comes out of the dynamics, it is not set.");
    }
    w = cli_rep_row_add(r, "§6.1, Fig. 10(a)", "maximum height of the ballistic leap", "m");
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
    w = cli_rep_row_add(r, "§6.1, Fig. 10(c)", "peak kinetic energy", "J");
    if (w) {
        lf_repro_row_compare(w, LF_PAPER_PEAK_KE_J, lifted ? max_kinetic(L) : NAN, RTOL_MODEL, 4,
                             LF_VERDICT_CANNOT);
        snprintf(w->fig, sizeof w->fig, "leap-energy");
        lf_repro_row_note(w, "ERRATA #7: ½ 0.066 12.2² = 4.91 J; 0.8186 J corresponds to 4.98 m/s "
                             "for 66 g. The kinetic-energy and velocity figures cannot both hold.");
    }
    w = cli_rep_row_add(
        r, "§6.1, Fig. 10(b)",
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
    w = cli_rep_row_add(r, "§2 (pigeon [11])", "peak ground reaction in body weights", "1");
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

/* ---- figures ----------------------------------------------------------------- */

static int stance_end(const cli_rep_leap *L)
{
    int k = 0;
    for (size_t i = 0; i < L->n; i++) {
        if (L->s[i].phase == LF_LEAP_STANCE) {
            k = (int)i + 1;
        }
    }
    return k;
}

static void leap_figures(cli_report *r)
{
    const cli_rep_leap *L = &r->leap;
    const lf_leap_result *res = &L->res;
    int n = (int)L->n;
    double *buf = malloc((size_t)n * 12 * sizeof *buf);
    if (!buf || n < 2) {
        free(buf);
        cli_rep_notice(r, "fail", "No leap samples to draw.");
        return;
    }
    double *t = buf, *z = buf + n, *x = buf + 2 * n, *v = buf + 3 * n, *ke = buf + 4 * n;
    double *se = buf + 5 * n, *ge = buf + 6 * n, *te = buf + 7 * n, *gn = buf + 8 * n;
    double *gt = buf + 9 * n, *tq = buf + 10 * n, *mu = buf + 11 * n;
    for (int i = 0; i < n; i++) {
        const lf_leap_sample *s = &L->s[i];
        t[i] = s->t_s;
        z[i] = s->com_z_m;
        x[i] = s->com_x_m;
        v[i] = s->speed_m_s;
        ke[i] = s->kinetic_J;
        se[i] = s->spring_J;
        ge[i] = s->gravity_J - L->s[0].gravity_J;
        te[i] = s->total_J - L->s[0].gravity_J;
        gn[i] = s->grf_n_bw;
        gt[i] = s->grf_t_bw;
        tq[i] = s->spring_torque_Nm;
        mu[i] = s->mu_rad * DEG;
    }
    double tl[2] = {res->t_s, res->t_s};
    double t_end = t[n - 1];
    double ref_t[2] = {t[0], t_end};
    char cap[600];

    cli_rep_figs_begin(r);
    /* Fig. 10(a): height */
    {
        double apex_x[1] = {res->apex_time_s}, apex_y[1] = {res->apex_height_m};
        double paper_y[2] = {LF_PAPER_APEX_M, LF_PAPER_APEX_M};
        cli_series s[3] = {{t, z, n, "height of the vehicle CG", 0},
                           {ref_t, paper_y, 2, "paper: maximum height 0.86 m", 2},
                           {apex_x, apex_y, res->apex_reached ? 1 : 0, "apex (event)", 3}};
        cli_axes ax = {0};
        ax.title = "Leap height (paper Fig. 10 a)";
        ax.xlabel = "time t [s]";
        ax.ylabel = "height z [m]";
        snprintf(cap, sizeof cap,
                 "Height of the vehicle's centre of gravity over time, wings off (ballistic "
                 "after lift-off at t = %.4f s); apex %.3f m at %.3f s. Dotted: the paper's "
                 "0.86 m.",
                 res->t_s, res->apex_height_m, res->apex_time_s);
        cli_rep_fig_lines(r, "leap-height", cap, &ax, s, res->apex_reached ? 3 : 2);
    }
    /* trajectory */
    {
        cli_series s[1] = {{x, z, n, "vehicle CG", 0}};
        cli_axes ax = {0};
        ax.title = "Leap trajectory";
        ax.xlabel = "horizontal distance x [m]";
        ax.ylabel = "height z [m]";
        ax.equal_aspect = 1;
        snprintf(cap, sizeof cap,
                 "Path of the vehicle's centre of gravity in the vertical plane, same scale on "
                 "both axes; range %.3f m.",
                 res->range_m);
        cli_rep_fig_lines(r, "leap-trajectory", cap, &ax, s, 1);
    }
    /* Fig. 10(b): speed */
    {
        double paper_y[2] = {LF_PAPER_PEAK_SPEED_M_S, LF_PAPER_PEAK_SPEED_M_S};
        double vl[2] = {0.0, res->liftoff_speed_m_s};
        double ppx[1] = {LF_PAPER_PEAK_TIME_S}, ppy[1] = {LF_PAPER_PEAK_SPEED_M_S};
        cli_series s[4] = {{t, v, n, "speed of the vehicle CG", 0},
                           {ref_t, paper_y, 2, "paper: peak 12.2 m/s", 2},
                           {ppx, ppy, 1, "paper: peak reached at 0.25 s", 3},
                           {tl, vl, 2, "lift-off", 1}};
        cli_axes ax = {0};
        ax.title = "Launch velocity (paper Fig. 10 b)";
        ax.xlabel = "time t [s]";
        ax.ylabel = "speed [m/s]";
        snprintf(cap, sizeof cap,
                 "Speed of the vehicle's centre of gravity over time: it grows in the stance "
                 "(%.1f ms) to %.2f m/s at lift-off and decays under gravity after. Dotted and "
                 "marker: the paper's 12.2 m/s reached at 0.25 s.",
                 1e3 * res->stance_time_s, res->liftoff_speed_m_s);
        cli_rep_fig_lines(r, "leap-speed", cap, &ax, s, 4);
    }
    /* Fig. 10(c): energies */
    {
        double paper_y[2] = {LF_PAPER_PEAK_KE_J, LF_PAPER_PEAK_KE_J};
        cli_series s[5] = {{t, ke, n, "kinetic", 0},
                           {t, se, n, "spring", 1},
                           {t, ge, n, "gravitational (from the crouch)", 0},
                           {t, te, n, "total", 1},
                           {ref_t, paper_y, 2, "paper: peak kinetic 0.8186 J", 2}};
        cli_axes ax = {0};
        ax.title = "Energies (paper Fig. 10 c)";
        ax.xlabel = "time t [s]";
        ax.ylabel = "energy [J]";
        snprintf(cap, sizeof cap,
                 "Kinetic, spring and gravitational energy of the vehicle and their total over "
                 "time. The total drops at lift-off by the %.3f J lost when the leg locks (the "
                 "moving leg links stop relative to the body). Dotted: the paper's peak "
                 "kinetic energy.",
                 res->lock_loss_J);
        cli_rep_fig_lines(r, "leap-energy", cap, &ax, s, 5);
    }
    /* the stance: ground reaction, speed, spring torque, transmission angle */
    {
        int ns = stance_end(L);
        if (ns < 2) {
            ns = n < 2 ? n : 2;
        }
        double *tms = malloc((size_t)ns * sizeof *tms);
        if (tms) {
            for (int i = 0; i < ns; i++) {
                tms[i] = 1e3 * t[i];
            }
            double bw_x[2] = {tms[0], tms[ns - 1]}, bw_y[2] = {LF_PAPER_GRF_BW, LF_PAPER_GRF_BW};
            cli_series s[6] = {{tms, gn, ns, "normal", 0},
                               {tms, gt, ns, "tangential", 1},
                               {bw_x, bw_y, 2, "pigeon: about 4 body weights", 2},
                               {tms, v, ns, "speed of the vehicle CG", 0},
                               {tms, tq, ns, "spring torque", 0},
                               {tms, mu, ns, "transmission angle", 0}};
            const char *yl[4] = {"ground force [weights]", "speed [m/s]", "torque [N*m]",
                                 "mu [deg]"};
            int first[4] = {0, 3, 4, 5}, count[4] = {3, 1, 1, 1};
            snprintf(cap, sizeof cap,
                     "The stance, from the crouch to lift-off (%s): ground reaction on the "
                     "foot (normal and tangential, in vehicle weights; peak %.1f), the speed of "
                     "the vehicle's CG, the spring torque (all legs, N*m) and the leg's "
                     "transmission angle mu (deg), over time in milliseconds.",
                     res->cause == LF_LIFTOFF_STOP ? "the leg reaches its stop"
                                                   : "the normal force reaches zero",
                     res->peak_grf_bw);
            cli_rep_fig_panels(r, "leap-stance", cap, "The stance: ground reaction and leg",
                               "time t [ms]", 4, yl, s, first, count);
            free(tms);
        }
    }
    cli_rep_figs_end(r);
    free(buf);
}

void cli_rep_section_leap(cli_report *r)
{
    const cli_rep_leap *L = &r->leap;
    const lf_leap_result *res = &L->res;
    cli_rep_section_begin(
        r, "leap", "The leap (wings off)",
        "The torsion spring drives the leg from the crouch; the foot stands on the ground and "
        "the body rides on the coupler (one degree of freedom, Lagrange's equation with the "
        "four-bar's kinematic coefficients). Lift-off is located by root finding where the "
        "normal ground force reaches zero or the leg reaches its stop; then the leg locks and "
        "the vehicle flies ballistically. These are the analogues of the paper's Fig. 10 "
        "(a) height, (b) velocity and (c) kinetic energy, and the ground reaction.");
    leap_rows(r);
    if (!L->ran) {
        cli_rep_notice(r, "fail", "The leap could not be simulated: %s", L->why);
        r->stage_failed++;
        cli_rep_section_end(r);
        return;
    }
    char a[32];
    cli_rep_kv_begin(r);
    if (res->lifted_off) {
        cli_rep_kv(r, "lift-off speed", "%.2f m/s", res->liftoff_speed_m_s);
        cli_rep_kv(r, "lift-off angle", "%.1f deg", res->liftoff_angle_rad * DEG);
        cli_rep_kv(r, "stance time", "%.1f ms", 1e3 * res->stance_time_s);
        cli_rep_kv(r, "apex height (CG)", "%s m", lf_repro_num(a, sizeof a, res->apex_height_m, 3));
        cli_rep_kv(r, "peak ground reaction", "%.1f body weights", res->peak_grf_bw);
        cli_rep_kv(r, "spring energy to kinetic", "%.0f %%", 100.0 * res->energy_efficiency);
    } else {
        cli_rep_kv(r, "outcome", "no lift-off");
    }
    cli_rep_kv(r, "vehicle mass", "%.1f g", 1e3 * res->mass_kg);
    cli_rep_kv_end(r);
    cli_rep_puts(&r->body, "<p>");
    cli_rep_esc(&r->body, res->reason);
    if (res->note[0]) {
        size_t k = strlen(res->reason);
        cli_rep_puts(&r->body, k && res->reason[k - 1] == '.' ? " " : ". ");
        char first[2] = {(char)toupper((unsigned char)res->note[0]), '\0'};
        cli_rep_esc(&r->body, first);
        cli_rep_esc(&r->body, res->note + 1);
        k = strlen(res->note);
        cli_rep_puts(&r->body, k && res->note[k - 1] == '.' ? "" : ".");
    }
    if (res->slipped) {
        cli_rep_printf(&r->body, " The foot would slip from t = %.4f s (|F_t|/N up to %.2f).",
                       res->slip_time_s, res->max_friction_ratio);
    }
    cli_rep_puts(&r->body, "</p>\n");
    leap_figures(r);
    cli_rep_section_end(r);
}
