/* SPDX-License-Identifier: MIT */
/* Report section: the wing alone by DeLaurier's Modified Strip Theory at the
 * paper's Fig. 12 condition (C_L(t), C_T(t), span loads, the 8 force
 * components per strip), the weight determination of §5, and their rows of
 * the reproduction table (ERRATA #10, #11, #15). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "leapflap/aero.h"
#include "report.h"

#define DEG (180.0 / M_PI)

/* The paper's MST case (§6.2) and weight determination (§5, Table 1): LF_PAPER_*
 * (include/leapflap/repro.h). */

/* The wing run at the Fig. 12 condition. */
typedef struct wing_run {
    lf_wing *w;
    lf_wing_info info;
    lf_aero_case_def c;
    lf_aero_summary sum;
    int n, N;
    double *t, *lift, *thrust, *cl, *ct, *beta, *strips, *attached;
    double *mem;
} wing_run;

static void wing_run_free(wing_run *wr)
{
    lf_wing_free(wr->w);
    free(wr->mem);
    memset(wr, 0, sizeof *wr);
}

static int wing_run_do(const lf_model *m, wing_run *wr, char *why, size_t n)
{
    memset(wr, 0, sizeof *wr);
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
static void stroke_attachment(const wing_run *wr, double *down, double *up)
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

static void wing_rows(cli_report *r, const wing_run *wr, int ok, const char *why)
{
    const lf_model *m = r->m;
    char a[48], b[48], c[48], d[48];
    lf_repro_row *w;

    /* §5: weight from the lift equation */
    w = cli_rep_row_add(r, "§5, eq. (11)", "weight carried, L = ½ C_L rho V² S", "N");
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
    w = cli_rep_row_add(r, "§5", "lift coefficient at the angle of attack 1/22.5 rad", "1");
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
    w = cli_rep_row_add(r, "Table 1; §6.2",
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
    w = cli_rep_row_add(r, "Table 1", "mean chord", "m");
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
    w = cli_rep_row_add(r, "§6.2", "aerodynamic force inputs: 8 per strip, 12 strips per wing",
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
        w = cli_rep_row_add(r, "§6.2, Fig. 12", "MST wing C_L(t), C_T(t)", "");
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
    w = cli_rep_row_add(
        r, "§6.2, Fig. 12",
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
    w = cli_rep_row_add(r, "§6.2, Fig. 12",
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
        cli_rep_row_plotted(r, "§6.2, Fig. 12",
                            "C_L(t) and C_T(t) over time (values of the figure)",
                            "wing-coefficients", ours);
    }
}

static void wing_figures(cli_report *r, const wing_run *wr)
{
    int n = wr->n, N = wr->N, per = wr->c.steps_per_cycle;
    double T = 1.0 / LF_PAPER_MST_HZ;
    char cap[600];
    cli_rep_figs_begin(r);
    {
        cli_series s[2] = {{wr->t, wr->cl, n, "lift coefficient C_L", 0},
                           {wr->t, wr->ct, n, "thrust coefficient C_T", 0}};
        cli_axes ax = {0};
        ax.title = "Lift and thrust coefficients (paper Fig. 12)";
        ax.xlabel = "time t [s]";
        ax.ylabel = "C_L, C_T [1]";
        snprintf(cap, sizeof cap,
                 "Whole-wing lift and thrust coefficients C_L = L/(½ rho U² S), C_T = T/(½ rho "
                 "U² S) over %d flapping cycles at f = %g Hz, U = %g m/s, elliptical wing of AR "
                 "%.2f (span %.3f m, area %.4f m²), %d strips per wing, from attached flow at "
                 "t = 0. Cycle means C_L = %.3f, C_T = %.3f.",
                 wr->c.cycles, LF_PAPER_MST_HZ, LF_PAPER_MST_U_M_S, wr->info.aspect_ratio,
                 wr->info.span_m, wr->info.area_m2, N, wr->sum.CL_mean, wr->sum.CT_mean);
        cli_rep_fig_lines(r, "wing-coefficients", cap, &ax, s, 2);
    }
    /* span loads of the right wing at four phases of the last cycle */
    double *y = malloc((size_t)N * 10 * sizeof *y);
    if (y) {
        double *chord = y + N, *dl[4] = {y + 2 * N, y + 3 * N, y + 4 * N, y + 5 * N};
        double *dt[4] = {y + 6 * N, y + 7 * N, y + 8 * N, y + 9 * N};
        lf_wing_strip_geometry(wr->w, y, chord);
        double width = wr->info.strip_width_m;
        static const char *const phase_name[4] = {
            "t/T = 0 (top, downstroke starts)", "t/T = 0.25 (mid-downstroke)",
            "t/T = 0.5 (bottom, upstroke starts)", "t/T = 0.75 (mid-upstroke)"};
        int i0 = n - 1 - per;
        for (int p = 0; p < 4; p++) {
            int i = i0 + (per * p) / 4;
            if (i < 0) {
                i = 0;
            }
            const double *row = wr->strips + (size_t)i * 2 * N * LF_STRIP_NCOMP;
            for (int k = 0; k < N; k++) {
                dl[p][k] = row[k * LF_STRIP_NCOMP + LF_STRIP_DL] / width;
                dt[p][k] = row[k * LF_STRIP_NCOMP + LF_STRIP_DT] / width;
            }
        }
        cli_series sl[4], st[4];
        for (int p = 0; p < 4; p++) {
            sl[p] = (cli_series){y, dl[p], N, phase_name[p], 4};
            st[p] = (cli_series){y, dt[p], N, phase_name[p], 4};
        }
        cli_axes ax = {0};
        ax.title = "Lift along the span (one wing)";
        ax.xlabel = "distance from the wing root y [m]";
        ax.ylabel = "lift per unit span dL/dy [N/m]";
        snprintf(cap, sizeof cap,
                 "Lift per unit span of one wing (strip lift including cos beta, divided by the "
                 "strip width %.4f m) at four phases of the last cycle (T = %.4f s); one marker "
                 "per strip.",
                 width, T);
        cli_rep_fig_lines(r, "wing-span-lift", cap, &ax, sl, 4);
        ax.title = "Thrust along the span (one wing)";
        ax.ylabel = "thrust per unit span dT/dy [N/m]";
        snprintf(cap, sizeof cap,
                 "Thrust per unit span of one wing (strip thrust divided by the strip width) at "
                 "the same four phases of the last cycle.");
        cli_rep_fig_lines(r, "wing-span-thrust", cap, &ax, st, 4);
        free(y);
    }
    /* the 8 components of one strip over the last cycle */
    {
        int k = (3 * N) / 4;
        if (k >= N) {
            k = N - 1;
        }
        int i0 = n - 1 - per;
        if (i0 < 0) {
            i0 = 0;
        }
        int m = n - i0;
        double *c = malloc((size_t)m * (LF_STRIP_NCOMP + 1) * sizeof *c);
        if (c) {
            double *tt = c + (size_t)m * LF_STRIP_NCOMP;
            for (int i = 0; i < m; i++) {
                tt[i] = (wr->t[i0 + i] - wr->t[i0]) / T;
                const double *row = wr->strips + (size_t)(i0 + i) * 2 * N * LF_STRIP_NCOMP;
                for (int q = 0; q < LF_STRIP_NCOMP; q++) {
                    c[(size_t)q * m + i] = 1e3 * row[k * LF_STRIP_NCOMP + q]; /* mN */
                }
            }
            cli_series s[LF_STRIP_NCOMP];
            for (int q = 0; q < LF_STRIP_NCOMP; q++) {
                s[q] = (cli_series){tt, c + (size_t)q * m, m, lf_strip_comp_name(q), q < 5 ? 0 : 1};
            }
            cli_axes ax = {0};
            ax.title = "The 8 force components of one strip";
            ax.xlabel = "phase t/T of the last cycle [1]";
            ax.ylabel = "force [mN]";
            snprintf(
                cap, sizeof cap,
                "The eight force components (mN) the MST reports for strip %d of %d (from "
                "the root) of the right wing over the last cycle: circulatory and apparent-mass "
                "normal force, leading-edge suction, camber and friction drag, total "
                "normal, and the strip's lift and thrust (2 x %d x 8 = %d per instant).",
                k + 1, N, N, 2 * N * LF_STRIP_NCOMP);
            cli_rep_fig_lines(r, "wing-strip", cap, &ax, s, LF_STRIP_NCOMP);
            free(c);
        }
    }
    cli_rep_figs_end(r);
}

void cli_rep_section_wing(cli_report *r)
{
    cli_rep_section_begin(
        r, "wing", "The wing: Modified Strip Theory (paper Fig. 12)",
        "DeLaurier's Modified Strip Theory, each wing divided into strips; per strip the "
        "circulatory and apparent-mass normal forces, leading-edge suction, camber and friction "
        "drag, attached or separated flow, with the extension for high relative angle of "
        "attack and dynamic stall. The paper's case: f = 15 Hz, U = 10 m/s, elliptical wing of "
        "aspect ratio 4.8, 12 strips per wing, the body held fixed.");
    wing_run wr;
    char why[LF_ERROR_MSG_SIZE] = "";
    int ok = wing_run_do(r->m, &wr, why, sizeof why) == 0;
    wing_rows(r, &wr, ok, why);
    if (!ok) {
        cli_rep_notice(r, "fail", "The wing could not be simulated: %s", why);
        r->stage_failed++;
        wing_run_free(&wr);
        cli_rep_section_end(r);
        return;
    }
    const lf_aero_summary *s = &wr.sum;
    cli_rep_kv_begin(r);
    cli_rep_kv(r, "mean lift", "%.3f N", s->mean_lift_N);
    cli_rep_kv(r, "mean thrust", "%.3f N", s->mean_thrust_N);
    cli_rep_kv(r, "mean input power", "%.2f W", s->mean_power_W);
    if (s->efficiency_valid) {
        cli_rep_kv(r, "propulsive efficiency", "%.0f %%", 100.0 * s->efficiency);
    }
    cli_rep_kv(r, "reduced frequency (root)", "%.3f", s->reduced_frequency_root);
    cli_rep_kv(r, "span / area / AR", "%.3f m / %.4f m² / %.2f", wr.info.span_m, wr.info.area_m2,
               wr.info.aspect_ratio);
    cli_rep_kv_end(r);
    wing_figures(r, &wr);
    wing_run_free(&wr);
    cli_rep_section_end(r);
}
