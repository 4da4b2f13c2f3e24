/* SPDX-License-Identifier: MIT */
/* Report section: the wing alone by DeLaurier's Modified Strip Theory at the
 * paper's Fig. 12 condition (C_L(t), C_T(t), span loads, the 8 force
 * components per strip) and the weight determination of §5. The run and its
 * rows of the reproduction table (ERRATA #10, #11, #15) are the library's
 * (lf_repro_wing_run, lf_repro_rows_wing; src/repro/wing.c). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "leapflap/aero.h"
#include "report.h"

#define DEG (180.0 / M_PI)

static void wing_figures(cli_report *r, const lf_repro_wing *wr)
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
    /* the wing at the paper's condition and its rows: the library's (repro.h) */
    lf_repro_wing wr;
    lf_repro_wing_run(r->m, &wr, NULL);
    lf_repro_rows_wing(&r->tab, r->m, &wr);
    if (!wr.ran) {
        cli_rep_notice(r, "fail", "The wing could not be simulated: %s", wr.why);
        r->stage_failed++;
        lf_repro_wing_free(&wr);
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
    lf_repro_wing_free(&wr);
    cli_rep_section_end(r);
}
