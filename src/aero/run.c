/* SPDX-License-Identifier: MIT */
/* One flapping condition over a few cycles (`leapflap aero`): the body is held
 * at constant speed U, the drive flaps the wings, the separation states are
 * integrated in time (CVODE through src/ode) from attached flow, and the
 * cycle means are taken over the last cycle without its end point. */
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "aero/aero_internal.h"
#include "aero/uvlm_internal.h"
#include "config/config_internal.h"
#include "ode/ode.h"

typedef struct run_ctx {
    const lf_wing *w;
    double U;
    lf_error err;
} run_ctx;

static void input_at(const lf_wing *w, double U, double t, lf_aero_input *in)
{
    memset(in, 0, sizeof *in);
    in->t_s = t;
    in->u_air_m_s = U;
    lf_wing_flap(w, t, 0, &in->beta_rad, &in->betadot_rad_s, &in->betaddot_rad_s2);
}

static int rhs(double t, const double *y, double *ydot, void *user)
{
    run_ctx *r = user;
    lf_aero_input in;
    lf_aero_loads ld;
    input_at(r->w, r->U, t, &in);
    return lf_wing_eval(r->w, &in, y, ydot, &ld, NULL, &r->err) == LF_OK ? 0 : -1;
}

int lf_aero_run_samples(const lf_aero_case_def *c)
{
    /* in a wider type: cycles * steps_per_cycle may overflow int for cases lf_aero_run rejects
     * (it accepts at most 10000 x 100000) */
    if (!c || c->cycles < 0 || c->steps_per_cycle < 0) {
        return 0;
    }
    long long n = (long long)c->cycles * (long long)c->steps_per_cycle + 1;
    return n > INT_MAX ? INT_MAX : (int)n;
}

lf_status lf_aero_run(const lf_wing *w, const lf_aero_case_def *c, lf_aero_summary *sum,
                      lf_aero_series *ser, lf_error *err)
{
    if (!w || !c || !sum) {
        return lf_error_set(err, LF_EINVAL, "lf_aero_run: a required argument is NULL");
    }
    lf_status cs = lfi_cfg_check_struct(&lf_aero_case_table, c, err);
    if (cs != LF_OK) {
        return cs;
    }
    if (!(w->def.frequency_hz >= 1e-9)) {
        /* in range for the parameter table ((0, 1000] Hz), but the integrator's step
         * (one cycle / steps_per_cycle) and its error estimates overflow long before */
        return lf_error_set(err, LF_EINVAL,
                            "wing.frequency_hz = %g Hz: one flap cycle would last %g s; the "
                            "aerodynamic run takes cycles of at most 1e9 s (wing.frequency_hz >= "
                            "1e-09 Hz): far slower flapping overflows the integrator's time "
                            "steps to infinity",
                            w->def.frequency_hz, 1.0 / w->def.frequency_hz);
    }
    if (w->def.model == LF_WING_MODEL_UVLM) {
        return lfi_aero_uvlm_run(w, c, sum, ser, err);
    }
    if (!w->k.ext && !(c->speed_m_s > 0)) {
        return lf_error_set(err, LF_EINVAL,
                            "flight.speed_m_s = %g m/s: with mst.dynamic_stall = off (DeLaurier's "
                            "small-angle MST divides by U) the speed must be > 0; turn "
                            "dynamic_stall on for U = 0",
                            c->speed_m_s);
    }
    const int n = lf_aero_run_samples(c), spc = c->steps_per_cycle, N = w->n;
    const int ns = lf_wing_nstates(w);
    const double f = w->def.frequency_hz, dt = 1.0 / (f * spc), U = c->speed_m_s;
    double *L = malloc(sizeof(double) * (size_t)n * 4);
    double *x = malloc(sizeof(double) * (size_t)(ns > 0 ? ns : 1));
    if (!L || !x) {
        free(L);
        free(x);
        return lf_error_set(err, LF_ENOMEM, "lf_aero_run: out of memory for %d samples", n);
    }
    double *T = L + n, *P = T + n, *BD = P + n;
    lf_wing_init_states(w, x);
    run_ctx ctx = {w, U, {LF_OK, ""}};
    lfi_ode *ode = NULL;
    if (ns > 0) {
        lfi_ode_opts o;
        lfi_ode_opts_default(&o);
        o.rtol = 1e-8;
        o.atol = 1e-10;
        o.max_step = dt;
        o.method = LFI_ODE_ADAMS;
        ode = lfi_ode_create(ns, rhs, &ctx, &o, 0.0, x, err);
        if (!ode) {
            free(L);
            free(x);
            return err ? err->code : LF_ESOLVER;
        }
    }
    double minX = 1;
    lf_status st = LF_OK;
    double *strow = NULL;
    for (int j = 0; j < n; j++) {
        double t = j * dt;
        if (ode && j > 0) {
            double tt;
            int ev;
            st = lfi_ode_advance(ode, t, &tt, x, &ev, NULL, err);
            if (st != LF_OK) {
                if (ctx.err.code != LF_OK) {
                    lf_error_set(err, ctx.err.code, "%s", ctx.err.msg);
                    st = ctx.err.code;
                }
                break;
            }
        }
        lf_aero_input in;
        lf_aero_loads ld;
        input_at(w, U, t, &in);
        strow = ser && ser->strips ? ser->strips + (size_t)j * 2 * N * LF_STRIP_NCOMP : NULL;
        double Xs[LF_WING_MAX_STRIPS];
        st = lfi_aero_wing_eval(w, &in, ns > 0 ? x : NULL, NULL, &ld, strow, Xs, err);
        if (st != LF_OK) {
            break;
        }
        L[j] = ld.lift_N;
        T[j] = ld.thrust_N;
        P[j] = ld.power_W;
        BD[j] = in.betadot_rad_s;
        /* attached fractions of the strips */
        for (int i = 0; i < N; i++) {
            if (ser && ser->attached) {
                ser->attached[(size_t)j * N + i] = Xs[i];
            }
            if (j >= (c->cycles - 1) * spc && Xs[i] < minX) {
                minX = Xs[i];
            }
        }
        if (ser) {
            double qS = 0.5 * w->air.density_kg_m3 * U * U * w->info.area_m2;
            if (ser->t_s) {
                ser->t_s[j] = t;
            }
            if (ser->lift_N) {
                ser->lift_N[j] = ld.lift_N;
            }
            if (ser->thrust_N) {
                ser->thrust_N[j] = ld.thrust_N;
            }
            if (ser->power_W) {
                ser->power_W[j] = ld.power_W;
            }
            if (ser->cl) {
                ser->cl[j] = qS > 0 ? ld.lift_N / qS : 0;
            }
            if (ser->ct) {
                ser->ct[j] = qS > 0 ? ld.thrust_N / qS : 0;
            }
            if (ser->beta_rad) {
                ser->beta_rad[j] = in.beta_rad;
            }
        }
    }
    lfi_ode_free(ode);
    free(x);
    if (st != LF_OK) {
        free(L);
        return st;
    }
    lfi_aero_run_summary(w, c, L, minX, sum);
    free(L);
    return LF_OK;
}

void lfi_aero_run_summary(const lf_wing *w, const lf_aero_case_def *c, const double *L, double minX,
                          lf_aero_summary *sum)
{
    const int n = lf_aero_run_samples(c), spc = c->steps_per_cycle;
    const double f = w->def.frequency_hz, U = c->speed_m_s;
    const double *T = L + n, *P = T + n, *BD = P + n;
    /* means over the last cycle (end point excluded: periodic rectangle rule) */
    const int j0 = (c->cycles - 1) * spc, j1 = j0 + spc;
    double ml = 0, mt = 0, mp = 0;
    for (int j = j0; j < j1; j++) {
        ml += L[j];
        mt += T[j];
        mp += P[j];
    }
    ml /= spc;
    mt /= spc;
    mp /= spc;
    memset(sum, 0, sizeof *sum);
    sum->speed_m_s = U;
    sum->frequency_hz = f;
    sum->reduced_frequency_root = U > 0 ? w->info.root_chord_m * 2 * LFI_AERO_PI * f / (2 * U) : 0;
    sum->dynamic_pressure_area_N = 0.5 * w->air.density_kg_m3 * U * U * w->info.area_m2;
    sum->mean_lift_N = ml;
    sum->mean_thrust_N = mt;
    sum->mean_power_W = mp;
    if (sum->dynamic_pressure_area_N > 0) {
        sum->CL_mean = ml / sum->dynamic_pressure_area_N;
        sum->CT_mean = mt / sum->dynamic_pressure_area_N;
    }
    sum->efficiency_valid = mt > 0 && mp > 0 && U > 0;
    sum->efficiency = sum->efficiency_valid ? mt * U / mp : 0;
    sum->lift_max_N = sum->lift_min_N = L[j0];
    sum->thrust_max_N = sum->thrust_min_N = T[j0];
    double lmax = 0;
    for (int j = j0; j < j1; j++) {
        sum->lift_max_N = fmax(sum->lift_max_N, L[j]);
        sum->lift_min_N = fmin(sum->lift_min_N, L[j]);
        sum->thrust_max_N = fmax(sum->thrust_max_N, T[j]);
        sum->thrust_min_N = fmin(sum->thrust_min_N, T[j]);
        lmax = fmax(lmax, fabs(L[j]));
        if (BD[j] < 0) { /* downstroke: beta decreasing */
            sum->lift_down_amp_N = fmax(sum->lift_down_amp_N, fabs(L[j]));
        } else if (BD[j] > 0) {
            sum->lift_up_amp_N = fmax(sum->lift_up_amp_N, fabs(L[j]));
        }
    }
    sum->min_attached_fraction = minX;
    if (c->cycles >= 2) {
        double mprev = 0;
        for (int j = j0 - spc; j < j0; j++) {
            mprev += L[j];
        }
        mprev /= spc;
        sum->cycle_change = lmax > 0 ? fabs(ml - mprev) / lmax : 0;
    }
}
