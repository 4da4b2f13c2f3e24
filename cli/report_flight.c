/* SPDX-License-Identifier: MIT */
/* Report section: the paper's flights (Figs. 13 and 14: displacements and
 * lift; the hand-over from the leg to the wings; wings flapping with no
 * leap) and the animation of the leap and the first wing beats. Their rows
 * of the reproduction table (paper §6.2; ERRATA #13, #14) are the library's
 * (lf_repro_rows_flights, src/repro/rows_flight.c), made from the same results.
 *
 * The cases are those of [run], defined once in the library
 * (include/leapflap/repro.h: lf_paper_cases, lf_repro_case_fly): for each leap case the spring is
 * sized for the case's lift-off speed, the wings flap at the case's frequency and theta_a, and the
 * whole pipeline leap -> flight runs. `leapflap run` flies them itself and hands them over
 * (cli_report_write_cases); otherwise they are flown here. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "leapflap/aero.h"
#include "leapflap/flight.h"
#include "leapflap/leap.h"
#include "leapflap/repro.h"
#include "report.h"

#define DEG (180.0 / M_PI)

enum { CASE1 = LF_PAPER_CASE1, CASE1B = LF_PAPER_CASE1B, CASE2 = LF_PAPER_CASE2, NCASES = 3 };

/* One leap case as the section draws it (a view of an lf_repro_case; the rows have their
 * own, src/repro/rows_flight.c). */
typedef struct fcase {
    const char *id;    /* figure ids: flight-<id>-... */
    const char *label; /* legend text */
    const char *paper_fig;
    double liftoff_m_s, hz;
    int wanted; /* in [run] (lift-off speed > 0) */
    int ran;    /* the pipeline ran */
    const char *why;
    const lf_model *m; /* the case's model (sized spring, case drive) */
    const lf_paper_case_result *r;
    lf_leap_sizing sz;
    lf_pipeline_result res;
    const lf_flight_sample *s;
    size_t n;
} fcase;

/* Speed and climb rate the case settled to: the steady state if reached,
 * else the mean over the last flap cycle (lf_paper_case_outcome). */
static void case_outcome(const fcase *c, double *speed, double *climb, int *steady)
{
    *steady = lf_paper_case_outcome(c->r, speed, climb);
}

/* ---- figures -------------------------------------------------------------------- */

static void case_figures(cli_report *r, const fcase *c)
{
    int n = (int)c->n;
    if (n < 2) {
        cli_rep_notice(r, "fail", "%s: no samples to draw.", c->label);
        return;
    }
    double *b = malloc((size_t)n * 4 * sizeof *b);
    if (!b) {
        return;
    }
    double *t = b, *x = b + n, *z = b + 2 * n, *lift = b + 3 * n;
    for (int i = 0; i < n; i++) {
        t[i] = c->s[i].t_s;
        x[i] = c->s[i].x_m;
        z[i] = c->s[i].z_m;
        lift[i] = c->s[i].lift_N;
    }
    double wt = c->res.mass_kg * LF_G0;
    double wtx[2] = {t[0], t[n - 1]}, wty[2] = {wt, wt};
    char cap[700], title[160];
    const lf_flight_result *f = &c->res.flight;
    {
        cli_series s[2] = {{t, x, n, "horizontal distance x", 0}, {t, z, n, "height z", 0}};
        cli_axes ax = {0};
        snprintf(title, sizeof title, "Displacements, %s (paper %s a)", c->label, c->paper_fig);
        ax.title = title;
        ax.xlabel = "time t [s]";
        ax.ylabel = "displacement [m]";
        snprintf(cap, sizeof cap,
                 "Horizontal and vertical displacement of the vehicle's CG over time: %s; "
                 "leap and flight as one run (lift-off at %.3f s). Outcome: %s",
                 c->label, c->res.liftoff_time_s, f->reason);
        char id[40];
        snprintf(id, sizeof id, "flight-%s-displacement", c->id);
        cli_rep_fig_lines(r, id, cap, &ax, s, 2);
    }
    {
        cli_series s[2] = {{t, lift, n, "lift of the wings", 0}, {wtx, wty, 2, "weight", 2}};
        cli_axes ax = {0};
        snprintf(title, sizeof title, "Lift, %s (paper %s b)", c->label, c->paper_fig);
        ax.title = title;
        ax.xlabel = "time t [s]";
        ax.ylabel = "lift [N]";
        snprintf(cap, sizeof cap,
                 "Lift of both wings (perpendicular to the relative wind) over time, %s, beside "
                 "the vehicle's weight %.3f N. The wings are held during the stance unless "
                 "[drive] start = stance.",
                 c->label, wt);
        char id[40];
        snprintf(id, sizeof id, "flight-%s-lift", c->id);
        cli_rep_fig_lines(r, id, cap, &ax, s, 2);
    }
    free(b);
}

/* Airspeed and climb rate of all cases, two panels. */
static void speeds_figure(cli_report *r, const fcase *cs)
{
    cli_series s[2 * NCASES];
    double *mem[NCASES] = {0};
    int nser = 0, k = 0;
    for (int c = 0; c < NCASES; c++) {
        if (!cs[c].ran || cs[c].n < 2) {
            continue;
        }
        int n = (int)cs[c].n;
        mem[c] = malloc((size_t)n * 3 * sizeof(double));
        if (!mem[c]) {
            continue;
        }
        double *t = mem[c], *v = t + n, *w = t + 2 * n;
        for (int i = 0; i < n; i++) {
            t[i] = cs[c].s[i].t_s;
            v[i] = cs[c].s[i].airspeed_m_s;
            w[i] = cs[c].s[i].vz_m_s;
        }
        s[k] = (cli_series){t, v, n, cs[c].label, c == CASE1B ? 1 : 0};
        k++;
    }
    int nv = k;
    for (int c = 0; c < NCASES; c++) {
        if (!mem[c]) {
            continue;
        }
        int n = (int)cs[c].n;
        s[k++] = (cli_series){mem[c], mem[c] + 2 * n, n, NULL, c == CASE1B ? 1 : 0};
    }
    nser = k;
    if (nv > 0) {
        const char *yl[2] = {"airspeed [m/s]", "climb rate [m/s]"};
        int first[2] = {0, nv}, count[2] = {nv, nser - nv};
        cli_rep_fig_panels(
            r, "flight-speeds",
            "Airspeed and climb rate (vertical speed of the CG) over time for the "
            "paper's leap cases; the paper reports 7.8 m/s and 4.8 m/s climb at 1 Hz, "
            "8.2 m/s and 4.5 m/s climb at 5 Hz.",
            "Airspeed and climb rate", "time t [s]", 2, yl, s, first, count);
    }
    for (int c = 0; c < NCASES; c++) {
        free(mem[c]);
    }
}

/* The hand-over, in two figures with their own time scales (the stance lasts
 * milliseconds, a flap period up to a second): (1) the stance, vertical leg
 * force and vertical aerodynamic force in vehicle weights over time in ms;
 * (2) after lift-off, the vertical aerodynamic force against the weight for
 * three flap periods (at least a second). One panel per case. */
static void handover_figures(cli_report *r, const fcase *cs)
{
    for (int fig = 0; fig < 2; fig++) {
        cli_series s[3 * NCASES];
        double *mem[NCASES] = {0};
        const char *yl[NCASES];
        int first[NCASES], count[NCASES], np = 0, k = 0;
        char ylab[NCASES][64];
        for (int c = 0; c < NCASES; c++) {
            const fcase *q = &cs[c];
            if (!q->ran || q->n < 2 || c == CASE1B || !q->res.lifted_off) {
                continue;
            }
            double tlo = q->res.liftoff_time_s;
            double t0 = fig == 0 ? 0.0 : tlo;
            double t1 = fig == 0 ? 1.5 * tlo + 0.002 : tlo + fmax(3.0 / q->hz, 1.0);
            int i0 = 0, n = 0;
            while (i0 < (int)q->n && q->s[i0].t_s < t0) {
                i0++;
            }
            while (i0 + n < (int)q->n && q->s[i0 + n].t_s <= t1) {
                n++;
            }
            if (n < 2) {
                continue;
            }
            mem[c] = malloc(((size_t)n * 3 + 4) * sizeof(double));
            if (!mem[c]) {
                continue;
            }
            double *t = mem[c], *leg = t + n, *aero = t + 2 * n, *wl = t + 3 * n;
            double wt = q->res.mass_kg * LF_G0;
            for (int i = 0; i < n; i++) {
                const lf_flight_sample *p = &q->s[i0 + i];
                t[i] = fig == 0 ? 1e3 * p->t_s : p->t_s;
                leg[i] = p->leg_fz_N / wt;
                aero[i] = p->aero_fz_N / wt;
            }
            wl[0] = t[0];
            wl[1] = t[n - 1];
            wl[2] = wl[3] = 1.0;
            first[np] = k;
            if (fig == 0) {
                s[k++] =
                    (cli_series){t, leg, n, np == 0 ? "leg (ground) force, vertical" : NULL, 0};
            }
            s[k++] = (cli_series){t, aero, n, np == 0 ? "aerodynamic force, vertical" : NULL, 0};
            s[k++] = (cli_series){wl, wl + 2, 2, np == 0 ? "weight" : NULL, 2};
            count[np] = fig == 0 ? 3 : 2;
            snprintf(ylab[np], sizeof ylab[np], "%.3g Hz: force/weight", q->hz);
            yl[np] = ylab[np];
            np++;
        }
        if (np > 0 && fig == 0) {
            cli_rep_fig_panels(
                r, "flight-handover",
                "The hand-over, stance: the vertical force of the leg on the vehicle "
                "(the ground reaction through the leg) and the vertical aerodynamic "
                "force of wings, tail and body, in vehicle weights, from the crouch "
                "to just after lift-off (time in ms), one panel per leap case. The "
                "wings are held in the stance unless [drive] start = stance.",
                "Hand-over: the stance", "time t [ms]", np, yl, s, first, count);
        } else if (np > 0) {
            char cap[700];
            size_t used = (size_t)snprintf(
                cap, sizeof cap,
                "The hand-over, after lift-off: the vertical aerodynamic force of wings, tail and "
                "body in vehicle weights for three flap periods (at least 1 s), one panel per "
                "leap case; the wings carry the weight where it reaches 1.");
            for (int c = 0; c < NCASES && used < sizeof cap; c++) {
                const fcase *q = &cs[c];
                if (mem[c]) {
                    double ct = q->res.flight.carry_time_s;
                    char a[32];
                    used += (size_t)snprintf(
                        cap + used, sizeof cap - used,
                        " %.3g Hz: the cycle mean reaches the weight %s.", q->hz,
                        ct >= 0 ? (snprintf(a, sizeof a, "at t = %.2f s", ct), a) : "never");
                }
            }
            cli_rep_fig_panels(r, "flight-carry", cap, "Hand-over: the wings after lift-off",
                               "time t [s]", np, yl, s, first, count);
        }
        for (int c = 0; c < NCASES; c++) {
            free(mem[c]);
        }
    }
}

static void noleap_figure(cli_report *r, const lf_repro_noleap *nl)
{
    if (!nl->ran || nl->n < 1) {
        return;
    }
    double one_x[2] = {nl->f[0], nl->f[nl->n - 1]}, one_y[2] = {1.0, 1.0};
    cli_series s[3] = {
        {nl->f, nl->carry, nl->n, "largest cycle-mean vertical aero force / weight", 4},
        {one_x, one_y, 2, "weight (lift-off needs > 1)", 2},
        {nl->f, nl->height, nl->n, NULL, 4}};
    const char *yl[2] = {"aero force / weight [1]", "highest CG rise [m]"};
    int first[2] = {0, 2}, count[2] = {2, 1};
    cli_rep_fig_panels(r, "flight-noleap",
                       "Wings flapping with the vehicle at rest on the ground and no leap: the "
                       "largest cycle-mean vertical aerodynamic force as a fraction of the weight, "
                       "and the highest rise of the CG, against the flapping frequency.",
                       "Wings on, no leap", "flapping frequency f [Hz]", 2, yl, s, first, count);
}

/* ---- animation ------------------------------------------------------------------- */

static void rotate(double a, double x, double z, double *ox, double *oz)
{
    *ox = cos(a) * x - sin(a) * z;
    *oz = sin(a) * x + cos(a) * z;
}

/* Frames of case @p c: the stance drawn from the leap stage (crank angle over
 * time, the leg at each instant), then the rigid vehicle with the locked leg
 * and the flapping wings for a few beats. */
static void animation(cli_report *r, const fcase *c)
{
    const lf_model *m = c->m;
    lf_leap_chain chain;
    lf_error err;
    lf_error_clear(&err);
    if (lf_leap_chain_build(&m->leg, &m->body, &m->spring, &m->leap, &chain, &err) != LF_OK) {
        cli_rep_notice(r, "fail", "No animation: %s", err.msg);
        return;
    }
    size_t cap = lf_leap_samples_bound(&m->leap);
    lf_leap_sample *ls = calloc(cap ? cap : 1, sizeof *ls);
    int maxf = 900;
    cli_rep_anim_frame *fr = calloc((size_t)maxf, sizeof *fr);
    if (!ls || !fr) {
        free(ls);
        free(fr);
        return;
    }
    lf_leap_opts lo;
    lf_leap_opts_default(&lo);
    lo.samples = ls;
    lo.samples_cap = cap;
    lo.stance_only = 1;
    lf_leap_result lr;
    int nf = 0;
    if (lf_leap_run(&m->leg, &m->body, &m->spring, &m->leap, &lo, &lr, &err) == LF_OK &&
        lr.lifted_off) {
        /* stance: about 40 frames */
        size_t ns = lr.nsamples;
        size_t step = ns / 40 + 1;
        for (size_t i = 0; i < ns && nf < maxf; i += step) {
            const lf_leap_sample *q = &ls[i];
            lf_leap_pose p;
            if (q->phase != LF_LEAP_STANCE ||
                lf_leap_chain_pose(&chain, q->crank_rad, q->foot_rad, &p, NULL) != LF_OK) {
                continue;
            }
            cli_rep_anim_frame *f = &fr[nf++];
            f->t_s = q->t_s;
            f->x_m = q->x_m;
            f->z_m = q->z_m;
            f->pitch_rad = q->pitch_rad;
            const double *pts[CLI_REP_ANIM_NPTS] = {p.toe, p.heel, p.o2, p.a, p.b, p.o4, p.o2};
            for (int k = 0; k < CLI_REP_ANIM_NPTS; k++) {
                f->leg_x_m[k] = pts[k][0];
                f->leg_z_m[k] = pts[k][1];
            }
            f->beta_rad = 0.0;
            f->phase = 0;
        }
        /* the locked leg in the body frame at lift-off */
        lf_leap_pose p;
        double off_x[CLI_REP_ANIM_NPTS], off_z[CLI_REP_ANIM_NPTS], bdx = 0, bdz = 0;
        int have = lf_leap_chain_pose(&chain, lr.crank_rad, lr.foot_rad, &p, NULL) == LF_OK;
        if (have) {
            const double *pts[CLI_REP_ANIM_NPTS] = {p.toe, p.heel, p.o2, p.a, p.b, p.o4, p.o2};
            for (int k = 0; k < CLI_REP_ANIM_NPTS; k++) {
                rotate(-p.pitch_rad, pts[k][0] - p.com[0], pts[k][1] - p.com[1], &off_x[k],
                       &off_z[k]);
            }
            rotate(-p.pitch_rad, p.body[0] - p.com[0], p.body[1] - p.com[1], &bdx, &bdz);
        }
        /* flight: the pipeline's samples after lift-off, a few beats */
        double t_lo = c->res.liftoff_time_s;
        double t_stop = t_lo + fmin(fmax(4.0 / c->hz, 0.6), 2.5);
        double dt = fmin(1.0 / (16.0 * c->hz), 0.02);
        double next = t_lo;
        lf_wing *wing = NULL;
        lf_wing_create(&m->wing, &m->air, &m->mst, &wing, NULL);
        for (size_t i = 0; i < c->n && nf < maxf; i++) {
            const lf_flight_sample *q = &c->s[i];
            if (q->phase == LF_PHASE_STANCE || q->t_s < next) {
                continue;
            }
            if (q->t_s > t_stop) {
                break;
            }
            next = q->t_s + dt;
            cli_rep_anim_frame *f = &fr[nf++];
            f->t_s = q->t_s;
            double ox, oz;
            rotate(q->pitch_rad, bdx, bdz, &ox, &oz);
            f->x_m = q->x_m + ox;
            f->z_m = q->z_m + oz;
            f->pitch_rad = q->pitch_rad;
            for (int k = 0; k < CLI_REP_ANIM_NPTS; k++) {
                double lx = have ? off_x[k] : 0.0, lz = have ? off_z[k] : 0.0;
                rotate(q->pitch_rad, lx, lz, &ox, &oz);
                f->leg_x_m[k] = q->x_m + ox;
                f->leg_z_m[k] = q->z_m + oz;
            }
            f->beta_rad = q->beta_rad;
            f->phase = 1;
        }
        double span = m->wing.span_m, chord = 0.05;
        if (wing) {
            lf_wing_info wi;
            lf_wing_get_info(wing, &wi);
            span = wi.span_m;
            chord = wi.root_chord_m;
            lf_wing_free(wing);
        }
        char caption[400];
        snprintf(caption, sizeof caption,
                 "%s: the stance from the crouch to lift-off at %.3f s (slow motion), then the "
                 "vehicle with its leg locked and the wings beating at %g Hz for the first "
                 "%.2f s of flight. Side view following the vehicle (ground ticks every 0.1 m) "
                 "and, right, a front view of the wings.",
                 c->label, t_lo, c->hz, t_stop - t_lo);
        cli_rep_anim_write(r, fr, nf, span, chord, m->flight.hinge_x_m, m->flight.hinge_z_m,
                           caption);
    } else {
        cli_rep_notice(r, "fail", "No animation: the leap of %s did not lift off (%s).", c->label,
                       err.msg[0] ? err.msg : lr.reason);
    }
    free(ls);
    free(fr);
}

/* ---- the section ----------------------------------------------------------------- */

void cli_rep_section_flight(cli_report *r)
{
    const lf_model *m = r->m;
    const lf_run_def *rn = &m->run;
    /* the leap cases: flown by `leapflap run` and handed over, or flown here */
    lf_paper_case pcs[NCASES];
    lf_paper_cases(rn, pcs);
    char lab[NCASES][64];
    /* the paper's cases: run by `leapflap run` and handed over, or run here by the same
     * library functions (repro.h) */
    lf_repro_results *own = calloc(1, sizeof *own);
    if (!own) {
        cli_rep_notice(r, "fail", "The flights: out of memory.");
        r->stage_failed++;
        return;
    }
    const lf_repro_results *src = r->res ? r->res : own;
    fcase cs[NCASES];
    memset(cs, 0, sizeof cs);
    for (int c = 0; c < NCASES; c++) {
        snprintf(lab[c], sizeof lab[c], "%.3g m/s leap, %.3g Hz", pcs[c].liftoff_m_s,
                 pcs[c].frequency_hz);
        if (!r->res) {
            own->c[c].pc = pcs[c];
            own->c[c].wanted = pcs[c].liftoff_m_s > 0;
            if (own->c[c].wanted) {
                cli_info(r->o, "report section: flight %s", lab[c]);
                lf_repro_case_fly(m, 0, &own->c[c]);
            }
        }
        const lf_repro_case *q = &src->c[c];
        fcase *f = &cs[c];
        f->id = q->pc.id;
        f->label = lab[c];
        f->paper_fig = q->pc.paper_fig;
        f->liftoff_m_s = q->pc.liftoff_m_s;
        f->hz = q->pc.frequency_hz;
        f->wanted = q->wanted;
        f->m = q->m;
        f->r = &q->r;
        f->ran = q->r.ran;
        f->why = q->r.why;
        f->sz = q->r.sizing;
        f->res = q->r.res;
        f->s = q->s;
        f->n = q->n;
    }
    const lf_repro_noleap *nl = &src->nl;
    if (rn->no_leap && !(r->res && r->res->have_noleap)) {
        cli_info(r->o, "report section: wings on, no leap (%d frequencies)", rn->no_leap_count);
        lf_repro_noleap_run(m, &own->nl, NULL);
        nl = &own->nl;
    }

    cli_rep_section_begin(
        r, "flight", "The flights (paper Figs. 13 and 14)",
        "Longitudinal flight of body, wings and tail after lift-off; the leap's lift-off state "
        "seeds the flight. For each of the paper's leap cases the spring is sized for the "
        "case's lift-off speed, the wings flap at the case's frequency and flapping-axis pitch "
        "theta_a, and the pipeline runs leap and flight as one simulation. Steady flight is "
        "declared when the cycle-averaged airspeed and climb rate stop changing.");
    /* the rows: the library's, from the same results (repro.h) */
    lf_repro_rows_flights(&r->tab, m, src, rn->no_leap ? nl : NULL);

    cli_rep_puts(&r->body, "<div class=\"tablewrap\"><table><thead><tr><th>case</th><th>lift-off "
                           "speed</th><th>spring k</th><th>outcome</th><th>speed</th><th>climb "
                           "rate</th><th>range</th><th>highest CG</th></tr></thead><tbody>\n");
    for (int c = 0; c < NCASES; c++) {
        const fcase *q = &cs[c];
        if (!q->wanted) {
            continue;
        }
        cli_rep_puts(&r->body, "<tr><td>");
        cli_rep_esc(&r->body, q->label);
        if (!q->ran) {
            cli_rep_puts(&r->body, "</td><td colspan=\"7\">not computed: ");
            cli_rep_esc(&r->body, q->why);
            cli_rep_puts(&r->body, "</td></tr>\n");
            r->stage_failed++;
            continue;
        }
        double sp, cl;
        int st;
        case_outcome(q, &sp, &cl, &st);
        char a[32], b[32];
        cli_rep_printf(
            &r->body,
            "</td><td>%.2f m/s</td><td>%.3g N·m/rad</td><td>%s</td><td>%s m/s%s</td>"
            "<td>%s m/s</td><td>%.1f m</td><td>%.2f m</td></tr>\n",
            q->res.liftoff_speed_m_s, q->sz.value, lf_flight_outcome_name(q->res.flight.outcome),
            lf_repro_num(a, sizeof a, sp, 3), st ? " (steady)" : " (last cycle)",
            lf_repro_num(b, sizeof b, cl, 3), q->res.flight.range_m, q->res.flight.max_z_m);
    }
    cli_rep_puts(&r->body, "</tbody></table></div>\n");
    for (int c = 0; c < NCASES; c++) {
        if (cs[c].wanted && cs[c].ran) {
            cli_rep_printf(&r->body, "<h3>%s</h3>\n", cs[c].label);
            cli_rep_puts(&r->body, "<p>");
            cli_rep_esc(&r->body, cs[c].res.flight.reason);
            cli_rep_puts(&r->body, "</p>\n");
            cli_rep_figs_begin(r);
            case_figures(r, &cs[c]);
            cli_rep_figs_end(r);
        }
    }
    cli_rep_puts(&r->body, "<h3>All cases: speeds and the hand-over of forces</h3>\n");
    cli_rep_figs_begin(r);
    speeds_figure(r, cs);
    handover_figures(r, cs);
    if (rn->no_leap) {
        if (nl->ran) {
            noleap_figure(r, nl);
        } else {
            cli_rep_notice(r, "fail", "Wings on, no leap: not computed (%s).", nl->why);
        }
    }
    cli_rep_figs_end(r);
    cli_rep_section_end(r);

    /* the animation: the 5 Hz case if it flew, else the first that did */
    const fcase *an = NULL;
    int order[NCASES] = {CASE2, CASE1, CASE1B};
    for (int k = 0; k < NCASES && !an; k++) {
        if (cs[order[k]].ran && cs[order[k]].res.lifted_off) {
            an = &cs[order[k]];
        }
    }
    cli_rep_section_begin(r, "animation", "Animation: the leap and the first wing beats", "");
    if (an) {
        animation(r, an);
    } else {
        cli_rep_notice(r, "fail", "No leap case lifted off, so there is nothing to animate.");
    }
    cli_rep_section_end(r);
    for (int c = 0; c < NCASES; c++) {
        lf_repro_case_free(&own->c[c]);
    }
    free(own);
}
