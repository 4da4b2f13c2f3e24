/* SPDX-License-Identifier: MIT */
/* The report's reproduction rows of the leg linkages (paper §3.2; ERRATA
 * #1-3) and the analytical synthesis of §3.2.2 done through three poses of
 * the configured leg (the corrected Freudenstein equation and three-position
 * motion generation). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "leapflap/linkage.h"
#include "leapflap/repro.h"

/* The paper's two linkages, mm (§3.2.1 graphical, §3.2.2 analytical). */
static const lf_fourbar k_graphical = LF_PAPER_LINKAGE_GRAPHICAL_MM;
static const lf_fourbar k_analytical = LF_PAPER_LINKAGE_ANALYTICAL_MM;

static void describe_class(const lf_fourbar *fb, double rtol, char *txt, size_t n, double *margin,
                           int *grashof)
{
    lf_fourbar_class c;
    lf_error err;
    lf_error_clear(&err);
    if (lf_fourbar_classify(fb, rtol, &c, &err) != LF_OK) {
        snprintf(txt, n, "not classified: %.120s", err.msg);
        *margin = NAN;
        *grashof = -1;
        return;
    }
    *margin = c.grashof_margin_m;
    *grashof = c.grashof;
    snprintf(txt, n, "%s, s+l-(p+q) = %+.2f mm, Barker %s (type %d)",
             c.barker_class == 3 ? "change point" : (c.grashof ? "Grashof" : "non-Grashof"),
             c.grashof_margin_m, c.barker_code, c.barker_type);
}

void lf_repro_rows_linkage(lf_repro_table *t)
{
    char txt[160];
    double margin;
    int grashof;

    lf_repro_row *w =
        lf_repro_row_add(t, "§3.2.2, eq. (1)", "Freudenstein's equation constants", "");
    if (w) {
        lf_freudenstein_k k;
        lf_fourbar_k(&k_analytical, &k);
        snprintf(w->paper_text, sizeof w->paper_text, "K1 = da, K2 = dc, K3 = 2ac(a²-b²+c²+d²)");
        snprintf(w->ours_text, sizeof w->ours_text, "K1 = d/a = %.4f, K2 = d/c = %.4f, K3 = %.4f",
                 k.K1, k.K2, k.K3);
        w->verdict = LF_VERDICT_CANNOT;
        lf_repro_row_note(w, "ERRATA #1: with the printed products eqs. (2)-(4) do not yield link "
                             "lengths; we implement the standard (Norton) form K1 = d/a, K2 = d/c, "
                             "K3 = (a²-b²+c²+d²)/(2ac), shown here for the analytical linkage.");
    }

    w = lf_repro_row_add(t, "§3.2.1", "graphical linkage 35/30.10/53.11/48.01 mm: Grashof class",
                         "mm");
    if (w) {
        describe_class(&k_graphical, LF_GRASHOF_RTOL_DEFAULT, txt, sizeof txt, &margin, &grashof);
        snprintf(w->paper_text, sizeof w->paper_text, "Grashof type III");
        snprintf(w->ours_text, sizeof w->ours_text, "%s", txt);
        w->ours = margin;
        w->verdict = grashof == 1 ? LF_VERDICT_REPRODUCED
                                  : (grashof == 0 ? LF_VERDICT_CANNOT : LF_VERDICT_NOT_COMPUTED);
        lf_repro_row_note(
            w, "ERRATA #2: s+l = 83.21 mm > p+q = 83.01 mm, so the printed lengths form a "
               "non-Grashof triple rocker; the label \"Grashof type III\" contradicts "
               "them. We classify by computation, never by label.");
    }

    w = lf_repro_row_add(t, "§3.2.2", "analytical linkage 35.0/30.08/53.06/48.15 mm: Grashof class",
                         "mm");
    if (w) {
        describe_class(&k_analytical, LF_GRASHOF_RTOL_DEFAULT, txt, sizeof txt, &margin, &grashof);
        snprintf(w->paper_text, sizeof w->paper_text,
                 "verifies the graphical linkage (Grashof type III)");
        snprintf(w->ours_text, sizeof w->ours_text, "%s", txt);
        w->ours = margin;
        w->verdict = grashof == 1 ? LF_VERDICT_REPRODUCED
                                  : (grashof == 0 ? LF_VERDICT_DIFFERS : LF_VERDICT_NOT_COMPUTED);
        lf_repro_row_note(w,
                          "ERRATA #3: s+l = 83.14 mm < p+q = 83.15 mm, Grashof by 0.01 mm, "
                          "practically a change-point linkage; the two printed sets differ by up "
                          "to 0.14 mm (rocker) and straddle the Grashof boundary.");
    }
}

lf_status lf_repro_synthesis_run(const lf_fourbar *fb, lf_branch br, const double pose_rad[3],
                                 double cp_m, double cd_rad, lf_repro_synthesis *s, lf_error *err)
{
    memset(s, 0, sizeof *s);
    lf_error_clear(&s->fgen_err);
    lf_error_clear(&s->mgen_err);
    for (int p = 0; p < 3; p++) {
        lf_fourbar_kin k;
        lf_point_kin pt;
        if (lf_fourbar_position(fb, br, pose_rad[p], &k, NULL) != LF_OK ||
            lf_fourbar_link_point(fb, &k, LF_COUPLER, cp_m, cd_rad, &pt, NULL) != LF_OK) {
            s->failed_pose = p;
            return lf_error_set(err, LF_EMODEL,
                                "synthesis: pose %d (crank %g rad) cannot be assembled", p + 1,
                                pose_rad[p]);
        }
        s->th2[p] = k.theta_rad[LF_CRANK];
        s->th4[p] = k.theta_rad[LF_ROCKER];
        s->poses[p] = (lf_pose){pt.x_m, pt.y_m, k.theta_rad[LF_COUPLER]};
    }
    const double fixed[2][2] = {{0.0, 0.0}, {fb->ground_m, 0.0}};
    s->fgen_ok = lf_fgen_synth(s->th2, s->th4, 3, fb->ground_m, LF_FGEN_NORTON, &s->fg,
                               &s->fgen_err) == LF_OK;
    s->mgen_ok = lf_mgen_inversion(s->poses, fixed, &s->mg, &s->mgen_err) == LF_OK;
    s->ran = 1;
    return LF_OK;
}

void lf_repro_rows_synthesis(lf_repro_table *t, const lf_fourbar *fb, const lf_repro_synthesis *s)
{
    lf_repro_row *w =
        lf_repro_row_add(t, "§3.2.2", "analytical synthesis: crank / coupler / rocker", "mm");
    if (!w) {
        return;
    }
    snprintf(w->paper_text, sizeof w->paper_text, "30.08 / 53.06 / 48.15 mm");
    if (!s->fgen_ok) {
        snprintf(w->ours_text, sizeof w->ours_text, "not computed");
        lf_repro_row_note(w, "%.500s", s->fgen_err.msg);
        return;
    }
    const double paper[3] = {k_analytical.crank_m, k_analytical.coupler_m, k_analytical.rocker_m};
    const double ours[3] = {1e3 * s->fg.fb.crank_m, 1e3 * s->fg.fb.coupler_m,
                            1e3 * s->fg.fb.rocker_m};
    double dmax = 0.0;
    for (int i = 0; i < 3; i++) {
        dmax = fmax(dmax, fabs(ours[i] - paper[i]));
    }
    snprintf(w->ours_text, sizeof w->ours_text, "%.3f / %.3f / %.3f mm", ours[0], ours[1], ours[2]);
    snprintf(w->diff_text, sizeof w->diff_text, "largest %.3f mm", dmax);
    w->diff = dmax;
    snprintf(w->criterion, sizeof w->criterion, "each within 0.05 mm");
    w->verdict = dmax <= 0.05 ? LF_VERDICT_REPRODUCED : LF_VERDICT_DIFFERS;
    lf_repro_row_note(w,
                      "Function generation with the corrected Freudenstein equation through the "
                      "(theta2, theta4) pairs of the configured leg's crouch, mid-stroke and "
                      "lift-off poses (ground d = %.2f mm). The paper does not print its precision "
                      "positions, so this shows that its lengths follow from three poses of its "
                      "stroke; it does not recover the paper's own poses.",
                      1e3 * fb->ground_m);
}
