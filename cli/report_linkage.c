/* SPDX-License-Identifier: MIT */
/* Report section: the leg synthesis (the four-bar at its three poses, the
 * coupler curve, the transmission angle over the stroke, the synthesis
 * through its poses). Its rows of the reproduction table (paper §3.2,
 * ERRATA #1-3) and the synthesis are the library's (src/repro/linkage.c). */
#include <math.h>
#include <string.h>

#include "leapflap/linkage.h"
#include "report.h"

#define DEG (180.0 / M_PI)

/* The stroke of the leg: the input angles of the three poses (crouch, mid,
 * lift-off) and the range of the full coupler curve. From the leap stage
 * (crouch_rad to the lift-off crank angle, or to the effective stop) when it
 * ran; otherwise 5 % inside the ends of the assemblable range. */
typedef struct stroke {
    double pose_rad[3];
    const char *pose_name[3];
    double from_rad, to_rad; /* assemblable range (coupler curve) */
    int from_leap;
} stroke;

static int find_stroke(const cli_report *r, const lf_fourbar *fb, stroke *s, char *why, size_t n)
{
    lf_fourbar_range rg;
    lf_error err;
    lf_error_clear(&err);
    if (lf_fourbar_range_of(fb, &rg, &err) != LF_OK) {
        snprintf(why, n, "%s", err.msg);
        return -1;
    }
    if (rg.nintervals == 0) {
        snprintf(why, n, "the linkage cannot be assembled at any input angle");
        return -1;
    }
    double lo = rg.lo_rad[0], hi = rg.hi_rad[0];
    if (rg.full_rotation) {
        lo = -M_PI;
        hi = M_PI;
    }
    s->from_rad = lo;
    s->to_rad = hi;
    const cli_rep_leap *L = &r->leap;
    if (L->have_chain) {
        double c = r->m->leap.crouch_rad;
        double e =
            L->ran ? (L->res.lifted_off ? L->res.crank_rad : L->res.stop_rad) : r->m->leap.stop_rad;
        s->pose_rad[0] = c;
        s->pose_rad[1] = 0.5 * (c + e);
        s->pose_rad[2] = e;
        s->pose_name[0] = "crouch";
        s->pose_name[1] = "mid-stroke";
        s->pose_name[2] = L->ran && L->res.lifted_off ? "lift-off" : "stop";
        s->from_leap = 1;
        /* the curve must cover the stroke even when it wraps past the range ends */
        if (rg.full_rotation) {
            double mid = 0.5 * (c + e);
            s->from_rad = mid - M_PI;
            s->to_rad = mid + M_PI;
        }
        return 0;
    }
    double pad = 0.05 * (hi - lo);
    s->pose_rad[0] = lo + pad;
    s->pose_rad[1] = 0.5 * (lo + hi);
    s->pose_rad[2] = hi - pad;
    s->pose_name[0] = "pose 1";
    s->pose_name[1] = "pose 2";
    s->pose_name[2] = "pose 3";
    s->from_leap = 0;
    return 0;
}

static void pose_series(const lf_fourbar *fb, lf_branch br, double th2, double *x, double *y)
{
    lf_fourbar_kin k;
    for (int i = 0; i < 5; i++) {
        x[i] = y[i] = NAN;
    }
    if (lf_fourbar_position(fb, br, th2, &k, NULL) != LF_OK) {
        return;
    }
    /* O2 -> A -> B -> O4 -> O2 */
    x[0] = 0.0;
    y[0] = 0.0;
    x[1] = k.ax_m;
    y[1] = k.ay_m;
    x[2] = k.bx_m;
    y[2] = k.by_m;
    x[3] = fb->ground_m;
    y[3] = 0.0;
    x[4] = 0.0;
    y[4] = 0.0;
}

#define NCURVE 361

/* The leg standing on the ground at the three poses, world frame (x forward,
 * z up), from the leap stage's placement of the foot. */
static void world_poses(cli_report *r, const stroke *st)
{
    const lf_leap_chain *c = &r->leap.chain;
    double px[3][7], pz[3][7], bx[3], bz[3];
    int nb = 0;
    double xmin = 0.0, xmax = 0.0;
    for (int p = 0; p < 3; p++) {
        lf_leap_pose q;
        for (int i = 0; i < 7; i++) {
            px[p][i] = pz[p][i] = NAN;
        }
        if (lf_leap_chain_pose(c, st->pose_rad[p], 0.0, &q, NULL) != LF_OK) {
            continue;
        }
        const double *pts[7] = {q.toe, q.heel, q.o2, q.a, q.b, q.o4, q.o2};
        for (int i = 0; i < 7; i++) {
            px[p][i] = 1e3 * pts[i][0];
            pz[p][i] = 1e3 * pts[i][1];
            xmin = fmin(xmin, px[p][i]);
            xmax = fmax(xmax, px[p][i]);
        }
        bx[nb] = 1e3 * q.body[0];
        bz[nb] = 1e3 * q.body[1];
        xmin = fmin(xmin, bx[nb]);
        xmax = fmax(xmax, bx[nb]);
        nb++;
    }
    double cx[NCURVE], cz[NCURVE];
    int nc = 0;
    for (int i = 0; i < NCURVE; i++) {
        double t = st->pose_rad[0] + (st->pose_rad[2] - st->pose_rad[0]) * i / (NCURVE - 1);
        lf_leap_pose q;
        if (lf_leap_chain_pose(c, t, 0.0, &q, NULL) == LF_OK) {
            cx[nc] = 1e3 * q.body[0];
            cz[nc] = 1e3 * q.body[1];
            xmin = fmin(xmin, cx[nc]);
            xmax = fmax(xmax, cx[nc]);
            nc++;
        }
    }
    double pad = 0.08 * (xmax - xmin + 1.0);
    double gx[2] = {xmin - pad, xmax + pad}, gz[2] = {0.0, 0.0};
    char lab[3][64];
    cli_series s[6];
    int ns = 0;
    for (int p = 0; p < 3; p++) {
        snprintf(lab[p], sizeof lab[p], "%s", st->pose_name[p]);
        s[ns++] = (cli_series){px[p], pz[p], 7, lab[p], 4};
    }
    if (nc > 1) {
        s[ns++] = (cli_series){cx, cz, nc, "path of the body CoM", 1};
    }
    if (nb > 0) {
        s[ns++] = (cli_series){bx, bz, nb, "body CoM", 3};
    }
    s[ns++] = (cli_series){gx, gz, 2, "ground", 0};
    cli_axes ax = {0};
    ax.title = "The leg on the ground: crouch, mid-stroke, lift-off";
    ax.xlabel = "x [mm] (forward)";
    ax.ylabel = "height z [mm]";
    ax.equal_aspect = 1;
    char cap[400];
    snprintf(cap, sizeof cap,
             "The leg at the crouch (crank %.1f deg), mid-stroke and %s (crank %.1f deg), "
             "standing on its foot (toe, heel, O2, A, B, O4), with the path of the body's "
             "centre of mass over the stroke; foot line inclined %.1f deg, in mm.",
             st->pose_rad[0] * DEG, st->pose_name[2], st->pose_rad[2] * DEG,
             r->m->leap.foot_angle_rad * DEG);
    cli_rep_fig_lines(r, "linkage-poses", cap, &ax, s, ns);
}

/* The analytical synthesis of §3.2.2 (the library's, lf_repro_synthesis_run) through the
 * three poses of the configured leg (the paper does not print its precision positions): a
 * table in the page and one row of the reproduction table (lf_repro_rows_synthesis). */
static void synthesis(cli_report *r, const lf_fourbar *fb, lf_branch br, const stroke *st,
                      double cp, double cd)
{
    lf_repro_synthesis sy;
    if (lf_repro_synthesis_run(fb, br, st->pose_rad, cp, cd, &sy, NULL) != LF_OK) {
        cli_rep_notice(r, "fail", "The %s pose cannot be assembled; no synthesis.",
                       st->pose_name[sy.failed_pose]);
        return;
    }
    const double *th2 = sy.th2, *th4 = sy.th4;
    const lf_fgen fg = sy.fg;
    const lf_mgen mg = sy.mg;
    const int okf = sy.fgen_ok, okm = sy.mgen_ok;
    const lf_error e1 = sy.fgen_err, e2 = sy.mgen_err;
    cli_rep_puts(&r->body, "<h3>Synthesis through the three poses</h3>\n<div class=\"tablewrap\">"
                           "<table><thead><tr><th>method</th><th>precision positions</th>"
                           "<th>ground d</th><th>crank a</th><th>coupler b</th><th>rocker c</th>"
                           "<th>check</th></tr></thead><tbody>\n");
    cli_rep_printf(&r->body,
                   "<tr><td>paper §3.2.2 (analytical)</td><td>not printed</td><td>35.00 mm</td>"
                   "<td>30.08 mm</td><td>53.06 mm</td><td>48.15 mm</td><td></td></tr>\n");
    if (okf) {
        cli_rep_printf(&r->body,
                       "<tr><td>Freudenstein function generation, K1 = d/a, K2 = d/c, K3 = "
                       "(a²-b²+c²+d²)/(2ac)</td><td>(theta2, theta4) = (%.2f, %.2f), (%.2f, %.2f), "
                       "(%.2f, %.2f) deg</td><td>%.2f mm</td><td>%.3f mm</td><td>%.3f mm</td>"
                       "<td>%.3f mm</td><td>K1 = %.4f, K2 = %.4f, K3 = %.4f</td></tr>\n",
                       th2[0] * DEG, th4[0] * DEG, th2[1] * DEG, th4[1] * DEG, th2[2] * DEG,
                       th4[2] * DEG, 1e3 * fg.fb.ground_m, 1e3 * fg.fb.crank_m,
                       1e3 * fg.fb.coupler_m, 1e3 * fg.fb.rocker_m, fg.K1, fg.K2, fg.K3);
    } else {
        cli_rep_puts(&r->body, "<tr><td>Freudenstein function generation</td><td colspan=\"6\">");
        cli_rep_esc(&r->body, e1.msg);
        cli_rep_puts(&r->body, "</td></tr>\n");
    }
    if (okm) {
        cli_rep_printf(&r->body,
                       "<tr><td>three-position motion generation (inversion, fixed pivots O2, O4)"
                       "</td><td>body CoM (x, y) and coupler angle at the three poses</td>"
                       "<td>%.2f mm</td><td>%.3f mm</td><td>%.3f mm</td><td>%.3f mm</td>"
                       "<td>pose error %.1e mm</td></tr>\n",
                       1e3 * mg.fb.ground_m, 1e3 * mg.fb.crank_m, 1e3 * mg.fb.coupler_m,
                       1e3 * mg.fb.rocker_m, 1e3 * mg.pose_error_m);
    } else {
        cli_rep_puts(&r->body, "<tr><td>three-position motion generation</td><td colspan=\"6\">");
        cli_rep_esc(&r->body, e2.msg);
        cli_rep_puts(&r->body, "</td></tr>\n");
    }
    cli_rep_puts(&r->body, "</tbody></table></div>\n");

    lf_repro_rows_synthesis(&r->tab, fb, &sy);
}

void cli_rep_section_linkage(cli_report *r)
{
    const lf_leg_def *leg = &r->m->leg;
    cli_rep_section_begin(
        r, "linkage", "Leg synthesis: the four-bar",
        "The leg is a planar four-bar (Norton's convention: ground O2&rarr;O4 along +x, crank "
        "O2&rarr;A, coupler A&rarr;B, rocker O4&rarr;B, angles counter-clockwise from the ground "
        "line). The foot is the ground link standing on the ground; the body rides on the "
        "coupler. The three poses are the leap's crouch, mid-stroke and lift-off.");
    lf_repro_rows_linkage(&r->tab); /* the paper's linkages: the library's rows (repro.h) */

    lf_fourbar fb;
    lf_leg_fourbar(leg, &fb);
    lf_error err;
    lf_error_clear(&err);
    lf_fourbar_class cls;
    if (lf_fourbar_classify(&fb, leg->grashof_rtol, &cls, &err) != LF_OK) {
        cli_rep_notice(r, "fail", "The configured leg cannot be analysed: %s", err.msg);
        r->stage_failed++;
        cli_rep_section_end(r);
        return;
    }
    lf_leg_mass lm;
    int have_mass = lf_leg_masses(leg, &lm, &err) == LF_OK;
    cli_rep_kv_begin(r);
    cli_rep_kv(r, "ground / crank / coupler / rocker", "%.2f / %.2f / %.2f / %.2f mm",
               1e3 * fb.ground_m, 1e3 * fb.crank_m, 1e3 * fb.coupler_m, 1e3 * fb.rocker_m);
    cli_rep_kv(r, cls.name ? cls.name : "class", "%s (type %d)", cls.barker_code, cls.barker_type);
    cli_rep_kv(r, "Grashof margin s+l-(p+q)", "%+.3f mm", 1e3 * cls.grashof_margin_m);
    if (have_mass) {
        cli_rep_kv(r, "mass of one leg (tubes + joints)", "%.2f g", 1e3 * lm.total_kg);
    }
    cli_rep_kv_end(r);

    stroke st;
    char why[LF_ERROR_MSG_SIZE];
    if (find_stroke(r, &fb, &st, why, sizeof why) != 0) {
        cli_rep_notice(r, "fail", "No stroke to draw: %s", why);
        r->stage_failed++;
        cli_rep_section_end(r);
        return;
    }
    lf_branch br = leg->branch == 1 ? LF_BRANCH_CROSSED : LF_BRANCH_OPEN;
    if (!st.from_leap) {
        cli_rep_notice(r, "info",
                       "The leap stage could not place the leg (%s); the poses below are spread "
                       "over the assemblable range instead of the crouch and lift-off.",
                       r->leap.why[0] ? r->leap.why : "no chain");
    }
    /* the body's centre of mass on the coupler (polar from A along A->B) */
    double cp = hypot(r->m->body.com_x_m, r->m->body.com_y_m);
    double cd = atan2(r->m->body.com_y_m, r->m->body.com_x_m);

    if (st.from_leap) {
        synthesis(r, &fb, br, &st, cp, cd);
    }
    cli_rep_figs_begin(r);
    if (st.from_leap) {
        world_poses(r, &st);
    }

    /* poses in the foot (ground-link) frame, mm */
    double px[3][5], py[3][5];
    for (int p = 0; p < 3; p++) {
        pose_series(&fb, br, st.pose_rad[p], px[p], py[p]);
        for (int i = 0; i < 5; i++) {
            px[p][i] *= 1e3;
            py[p][i] *= 1e3;
        }
    }
    /* coupler curve of the body's CoM over the whole range, and over the stroke, mm */
    double cx[NCURVE], cy[NCURVE], sx[NCURVE], sy[NCURVE];
    int nc = lf_fourbar_coupler_curve(&fb, br, cp, cd, st.from_rad, st.to_rad, NCURVE, cx, cy);
    int nsx =
        lf_fourbar_coupler_curve(&fb, br, cp, cd, st.pose_rad[0], st.pose_rad[2], NCURVE, sx, sy);
    for (int i = 0; i < nc; i++) {
        cx[i] *= 1e3;
        cy[i] *= 1e3;
    }
    for (int i = 0; i < nsx; i++) {
        sx[i] *= 1e3;
        sy[i] *= 1e3;
    }
    char lab[3][64];
    cli_series s[5];
    int ns = 0;
    for (int p = 0; p < 3; p++) {
        snprintf(lab[p], sizeof lab[p], "%s, crank %.1f deg", st.pose_name[p],
                 st.pose_rad[p] * DEG);
        s[ns++] = (cli_series){px[p], py[p], 5, lab[p], 4};
    }
    if (nc > 1) {
        s[ns++] = (cli_series){cx, cy, nc, "coupler curve of the body CoM (full range)", 2};
    }
    if (nsx > 1) {
        s[ns++] = (cli_series){sx, sy, nsx, "body CoM over the stroke", 0};
    }
    cli_axes ax = {0};
    ax.title = "Leg four-bar in the frame of the foot";
    ax.xlabel = "x [mm] (along the foot link O2-O4)";
    ax.ylabel = "y [mm]";
    ax.equal_aspect = 1;
    cli_rep_fig_lines(
        r, "linkage-coupler",
        "The four-bar in the frame of its ground link (the foot; O2 at the origin, O4 "
        "on +x) at the three poses, with the coupler curve traced by the body's "
        "centre of mass (dotted: the whole assemblable range; solid: the stroke from "
        "crouch to lift-off), in mm.",
        &ax, s, ns);
    /* transmission angle over the stroke, degrees (the crossed branch is the
     * mirror image of the open one: the same folded mu) */
    double thd[NCURVE], mu[NCURVE];
    int nmu = 0;
    for (int i = 0; i < NCURVE; i++) {
        double t = st.pose_rad[0] + (st.pose_rad[2] - st.pose_rad[0]) * i / (NCURVE - 1);
        lf_fourbar_kin k;
        if (lf_fourbar_position(&fb, br, t, &k, NULL) == LF_OK) {
            thd[nmu] = t * DEG;
            mu[nmu] = k.mu_rad * DEG;
            nmu++;
        }
    }
    double guide_x[2] = {st.pose_rad[0] * DEG, st.pose_rad[2] * DEG}, guide_y[2] = {40.0, 40.0};
    double mark_x[3], mark_y[3];
    int nmark = 0;
    for (int p = 0; p < 3; p++) {
        lf_fourbar_kin k;
        if (lf_fourbar_position(&fb, br, st.pose_rad[p], &k, NULL) == LF_OK) {
            mark_x[nmark] = st.pose_rad[p] * DEG;
            mark_y[nmark] = k.mu_rad * DEG;
            nmark++;
        }
    }
    cli_series m[3];
    int nm = 0;
    if (nmu > 1) {
        m[nm++] = (cli_series){thd, mu, nmu, "transmission angle", 0};
    }
    if (nmark > 0) {
        m[nm++] = (cli_series){mark_x, mark_y, nmark, "the three poses", 3};
    }
    m[nm++] = (cli_series){guide_x, guide_y, 2, "40 deg (usual lower limit)", 2};
    cli_axes ax2 = {0};
    ax2.title = "Transmission angle over the stroke";
    ax2.xlabel = "crank angle theta2 [deg]";
    ax2.ylabel = "transmission angle mu [deg]";
    ax2.have_yrange = 1;
    ax2.ymin = 0.0;
    ax2.ymax = 90.0;
    double lo = fmin(st.pose_rad[0], st.pose_rad[2]) * DEG,
           hi = fmax(st.pose_rad[0], st.pose_rad[2]) * DEG;
    double pad = 0.05 * (hi - lo) + 0.5;
    ax2.have_xrange = 1;
    ax2.xmin = lo - pad;
    ax2.xmax = hi + pad;
    cli_rep_fig_lines(
        r, "linkage-transmission",
        "Transmission angle mu (coupler against rocker, folded into 0-90 deg; the same "
        "on both assembly branches) over the stroke of the crank from the crouch to "
        "lift-off, with the three poses marked; near 0 the leg is at a toggle and "
        "transmits no torque.",
        &ax2, m, nm);
    cli_rep_figs_end(r);
    cli_rep_section_end(r);
}
