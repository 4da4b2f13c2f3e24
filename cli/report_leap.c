/* SPDX-License-Identifier: MIT */
/* Report section: the leap with the wings off (the paper's Fig. 10 a-c and
 * the ground reaction). Its rows of the reproduction table (paper §2, §5
 * Table 1, §6.1; ERRATA #4-9) are the library's (lf_repro_rows_leap,
 * src/repro/rows_leap.c), made from the same ballistic leap. */
#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "leapflap/leap.h"
#include "report.h"

#define DEG (180.0 / M_PI)

/* What the paper reports for the leap: LF_PAPER_* (include/leapflap/repro.h). */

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
    /* the rows: the library's, from the same leap (repro.h) */
    lf_repro_rows_leap(&r->tab, r->m, L->ran ? &L->res : NULL, L->s, L->n, L->why);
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
