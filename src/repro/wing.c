/* SPDX-License-Identifier: MIT */
/* The wing alone at the paper's Fig. 12 condition (DeLaurier's MST: 15 Hz,
 * 10 m/s, elliptical wing of aspect ratio 4.8 with the configured area, 12
 * strips, the body fixed) run once for the report, and the report's
 * reproduction rows of the wing: the weight determination of §5, the
 * planform of Table 1, the strip forces and Fig. 12 (ERRATA #10, #11, #15). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "leapflap/aero.h"
#include "leapflap/model.h"
#include "leapflap/repro.h"

void lf_repro_wing_free(lf_repro_wing *wr)
{
    if (!wr) {
        return;
    }
    lf_wing_free(wr->w);
    free(wr->mem);
    memset(wr, 0, sizeof *wr);
}

/* The run; -1 with the reason in @p why (@p n bytes). */
static int wing_run_do(const lf_model *m, lf_repro_wing *wr, char *why, size_t n)
{
    lf_wing_def wd = m->wing;
    wd.frequency_hz = LF_PAPER_MST_HZ;
    wd.strips = LF_PAPER_MST_STRIPS;
    wd.planform = LF_PLANFORM_ELLIPTICAL;
    double area = wd.area_m2 > 0.0 ? wd.area_m2 : wd.span_m * wd.span_m / wd.aspect_ratio;
    wd.area_m2 = area;
    wd.aspect_ratio = LF_PAPER_MST_AR;
    wd.span_m = sqrt(LF_PAPER_MST_AR * area);
    lf_error err;
    lf_error_clear(&err);
    if (lf_wing_create(&wd, &m->air, &m->mst, &wr->w, &err) != LF_OK) {
        snprintf(why, n, "%s", err.msg);
        return -1;
    }
    lf_wing_get_info(wr->w, &wr->info);
    wr->c = m->aerocase;
    wr->c.speed_m_s = LF_PAPER_MST_U_M_S;
    if (wr->c.cycles < 3) {
        wr->c.cycles = 3;
    }
    wr->n = lf_aero_run_samples(&wr->c);
    wr->N = lf_wing_strips(wr->w);
    size_t per = (size_t)wr->n;
    size_t total = 6 * per + per * 2 * (size_t)wr->N * LF_STRIP_NCOMP + per * (size_t)wr->N;
    wr->mem = malloc(total * sizeof(double));
    if (!wr->mem) {
        snprintf(why, n, "out of memory for %d wing samples", wr->n);
        return -1;
    }
    wr->t = wr->mem;
    wr->lift = wr->t + per;
    wr->thrust = wr->lift + per;
    wr->cl = wr->thrust + per;
    wr->ct = wr->cl + per;
    wr->beta = wr->ct + per;
    wr->strips = wr->beta + per;
    wr->attached = wr->strips + per * 2 * (size_t)wr->N * LF_STRIP_NCOMP;
    lf_aero_series ser = {0};
    ser.t_s = wr->t;
    ser.lift_N = wr->lift;
    ser.thrust_N = wr->thrust;
    ser.cl = wr->cl;
    ser.ct = wr->ct;
    ser.beta_rad = wr->beta;
    ser.strips = wr->strips;
    ser.attached = wr->attached;
    if (lf_aero_run(wr->w, &wr->c, &wr->sum, &ser, &err) != LF_OK) {
        snprintf(why, n, "%s", err.msg);
        return -1;
    }
    return 0;
}

/* Mean attached fraction over the last cycle, on the downstroke (beta falling)
 * and on the upstroke. */
static void stroke_attachment(const lf_repro_wing *wr, double *down, double *up)
{
    int per = wr->c.steps_per_cycle;
    int i0 = wr->n - 1 - per;
    double sd = 0, su = 0;
    int nd = 0, nu = 0;
    for (int i = i0 < 1 ? 1 : i0; i < wr->n; i++) {
        double a = 0;
        for (int k = 0; k < wr->N; k++) {
            a += wr->attached[(size_t)i * wr->N + k];
        }
        a /= wr->N;
        if (wr->beta[i] < wr->beta[i - 1]) {
            sd += a;
            nd++;
        } else {
            su += a;
            nu++;
        }
    }
    *down = nd ? sd / nd : NAN;
    *up = nu ? su / nu : NAN;
}

void lf_repro_rows_wing(lf_repro_table *t, const lf_model *m, const lf_repro_wing *wr)
{
    int ok = wr->ran;
    const char *why = wr->why;
    char a[48], b[48], c[48], d[48];
    lf_repro_row *w;

    /* §5: weight from the lift equation */
    w = lf_repro_row_add(t, "§5, eq. (11)", "weight carried, L = ½ C_L rho V² S", "N");
    if (w) {
        double wt = NAN;
        lf_error err;
        lf_error_clear(&err);
        double area = m->wing.area_m2 > 0 ? m->wing.area_m2
                                          : m->wing.span_m * m->wing.span_m / m->wing.aspect_ratio;
        if (lf_size_weight(m->size.lift_coefficient, m->air.density_kg_m3, m->aerocase.speed_m_s,
                           area, &wt, &err) != LF_OK) {
            wt = NAN;
        }
        lf_repro_row_compare(w, LF_PAPER_WEIGHT_N, wt, 0.01, 4, LF_VERDICT_DIFFERS);
        lf_repro_row_note(w,
                          "With the configured C_L = %s ([size] lift_coefficient), rho = %s kg/m³, "
                          "V = %s m/s and S = %s m² (paper: 0.873, 1.25, 10, 0.0121).",
                          lf_repro_num(a, sizeof a, m->size.lift_coefficient, 4),
                          lf_repro_num(b, sizeof b, m->air.density_kg_m3, 4),
                          lf_repro_num(c, sizeof c, m->aerocase.speed_m_s, 4),
                          lf_repro_num(d, sizeof d, area, 4));
    }
    w = lf_repro_row_add(t, "§5", "lift coefficient at the angle of attack 1/22.5 rad", "1");
    if (w) {
        lf_repro_row_compare(w, LF_PAPER_CL, 2.0 * M_PI * LF_PAPER_AOA_RAD, 0.05, 3,
                             LF_VERDICT_CANNOT);
        snprintf(w->ours_text, sizeof w->ours_text, "2 pi alpha = %.3f (thin aerofoil)",
                 2.0 * M_PI * LF_PAPER_AOA_RAD);
        lf_repro_row_note(w,
                          "ERRATA #10: 0.873 is not a thin-aerofoil C_L at 1/22.5 rad (that is "
                          "0.279); the weight 0.660 N follows from 0.873, which we take as a given "
                          "cruise coefficient.");
    }
    w = lf_repro_row_add(t, "Table 1; §6.2",
                         "aspect ratio of the wing (span 0.45 m, area 0.0121 m²)", "1");
    if (w) {
        lf_repro_row_compare(w, LF_PAPER_MST_AR,
                             LF_PAPER_SPAN_M * LF_PAPER_SPAN_M / LF_PAPER_AREA_M2, 0.01, 3,
                             LF_VERDICT_CANNOT);
        snprintf(w->ours_text, sizeof w->ours_text,
                 "b²/S = %.1f from the paper's own span and area",
                 LF_PAPER_SPAN_M * LF_PAPER_SPAN_M / LF_PAPER_AREA_M2);
        lf_repro_row_note(
            w,
            "ERRATA #11: AR 4.8 with S = 0.0121 m² needs b = 0.241 m. The planform "
            "is defined by independent inputs; the Fig. 12 case below keeps S and "
            "AR 4.8 (b = %s m).",
            lf_repro_num(a, sizeof a,
                         ok ? wr->info.span_m : sqrt(LF_PAPER_MST_AR * LF_PAPER_AREA_M2), 3));
    }
    w = lf_repro_row_add(t, "Table 1", "mean chord", "m");
    if (w) {
        lf_repro_row_compare(w, LF_PAPER_CHORD_M, LF_PAPER_AREA_M2 / LF_PAPER_SPAN_M, 0.01, 3,
                             LF_VERDICT_CANNOT);
        snprintf(w->ours_text, sizeof w->ours_text,
                 "S/b = %.4f m from the paper's own span and area",
                 LF_PAPER_AREA_M2 / LF_PAPER_SPAN_M);
        lf_repro_row_note(w,
                          "ERRATA #11: b x c = 0.0338 m², not 0.0121 m²; no planform matches all "
                          "three numbers. Ours, Fig. 12 case: mean chord %s m, root chord %s m.",
                          lf_repro_num(a, sizeof a, ok ? wr->info.mean_chord_m : NAN, 3),
                          lf_repro_num(b, sizeof b, ok ? wr->info.root_chord_m : NAN, 3));
    }
    w = lf_repro_row_add(t, "§6.2", "aerodynamic force inputs: 8 per strip, 12 strips per wing",
                         "1");
    if (w) {
        lf_repro_row_compare(w, 192.0, ok ? 2.0 * wr->N * LF_STRIP_NCOMP : NAN, 0.0, 4,
                             LF_VERDICT_DIFFERS);
        snprintf(w->criterion, sizeof w->criterion, "exactly 2 x 12 x 8");
        lf_repro_row_note(w,
                          "ERRATA #15: 2 wings x 12 strips x 8 = 192. Each strip reports dNc, dNa, "
                          "dTs, dDc, dDf, dN, dL, dT (figure: the components of one strip).");
        snprintf(w->fig, sizeof w->fig, "wing-strip");
    }
    if (!ok) {
        w = lf_repro_row_add(t, "§6.2, Fig. 12", "MST wing C_L(t), C_T(t)", "");
        if (w) {
            snprintf(w->paper_text, sizeof w->paper_text,
                     "sinusoidal, larger amplitude on the downstroke");
            snprintf(w->ours_text, sizeof w->ours_text, "not computed");
            w->verdict = LF_VERDICT_NOT_COMPUTED;
            lf_repro_row_note(w, "%.600s", why);
        }
        return;
    }
    const lf_aero_summary *s = &wr->sum;
    w = lf_repro_row_add(
        t, "§6.2, Fig. 12",
        "lift amplitude larger on the downstroke than on the upstroke (15 Hz, 10 m/s, "
        "AR 4.8, 12 strips)",
        "N");
    if (w) {
        snprintf(w->paper_text, sizeof w->paper_text, "downstroke > upstroke");
        snprintf(w->ours_text, sizeof w->ours_text,
                 "downstroke %.3f N, upstroke %.3f N (ratio %.2f)", s->lift_down_amp_N,
                 s->lift_up_amp_N,
                 s->lift_up_amp_N > 0 ? s->lift_down_amp_N / s->lift_up_amp_N : NAN);
        w->ours = s->lift_down_amp_N - s->lift_up_amp_N;
        snprintf(w->criterion, sizeof w->criterion, "downstroke amplitude > upstroke");
        w->verdict =
            s->lift_down_amp_N > s->lift_up_amp_N ? LF_VERDICT_REPRODUCED : LF_VERDICT_DIFFERS;
        snprintf(w->fig, sizeof w->fig, "wing-coefficients");
        lf_repro_row_note(w, "Amplitudes about the cycle mean (%s N), over the last of %d cycles.",
                          lf_repro_num(a, sizeof a, s->mean_lift_N, 3), wr->c.cycles);
    }
    double down, up;
    stroke_attachment(wr, &down, &up);
    w = lf_repro_row_add(
        t, "§6.2, Fig. 12",
        "trough on the upstroke in attached flow, crest on the downstroke in stall "
        "(mean attached fraction of the strips)",
        "1");
    if (w) {
        snprintf(w->paper_text, sizeof w->paper_text, "downstroke stalled, upstroke attached");
        snprintf(w->ours_text, sizeof w->ours_text, "downstroke %.2f, upstroke %.2f attached", down,
                 up);
        w->ours = down - up;
        snprintf(w->criterion, sizeof w->criterion, "less attached on the downstroke");
        w->verdict = down < up ? LF_VERDICT_REPRODUCED : LF_VERDICT_DIFFERS;
        lf_repro_row_note(w,
                          "Separation state of the extension ([mst] dynamic_stall = %s), 1 = fully "
                          "attached; smallest attached fraction of any strip over the cycle %.2f.",
                          m->mst.dynamic_stall ? "on" : "off", s->min_attached_fraction);
    }
    {
        char ours[160];
        snprintf(ours, sizeof ours, "mean C_L %.3f, C_T %.3f; C_L from %.2f to %.2f", s->CL_mean,
                 s->CT_mean, s->lift_min_N / s->dynamic_pressure_area_N,
                 s->lift_max_N / s->dynamic_pressure_area_N);
        lf_repro_row_plotted(t, "§6.2, Fig. 12",
                             "C_L(t) and C_T(t) over time (values of the figure)",
                             "wing-coefficients", ours);
    }
}

lf_status lf_repro_wing_run(const lf_model *m, lf_repro_wing *wr, lf_error *err)
{
    memset(wr, 0, sizeof *wr);
    if (wing_run_do(m, wr, wr->why, sizeof wr->why) != 0) {
        return lf_error_set(err, LF_EMODEL, "the wing at the paper's Fig. 12 condition: %s",
                            wr->why);
    }
    wr->ran = 1;
    return LF_OK;
}
