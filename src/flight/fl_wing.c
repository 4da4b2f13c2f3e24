/* SPDX-License-Identifier: MIT */
/* The aero stage's MST wing (include/leapflap/aero.h) as the flight
 * simulator's wing model: a thin adapter, no physics of its own. */
#include <string.h>

#include "aero/aero_internal.h"
#include "flight/fl_sim.h"
#include "leapflap/aero.h"

static void to_input(const lfi_flight_aero_in *in, lf_aero_input *ai_out)
{
    lf_aero_input ai = {0};
    ai.t_s = in->t_s;
    ai.u_air_m_s = in->u_air_m_s;
    ai.w_air_m_s = in->w_air_m_s;
    ai.q_rad_s = in->q_rad_s;
    ai.qdot_rad_s2 = in->qdot_rad_s2;
    ai.beta_rad = in->beta_rad;
    ai.betadot_rad_s = in->betadot_rad_s;
    ai.betaddot_rad_s2 = in->betaddot_rad_s2;
    ai.frequency_hz = in->frequency_hz;
    *ai_out = ai;
}

static void to_output(const lf_aero_loads *lo, lfi_flight_aero_out *out)
{
    out->fx_N = lo->fx_N;
    out->fz_N = lo->fz_N;
    out->my_Nm = lo->my_Nm;
    out->lift_N = lo->lift_N;
    out->thrust_N = lo->thrust_N;
    out->power_W = lo->power_W;
    out->airspeed_m_s = lo->airspeed_m_s;
    out->theta_a_rad = lo->theta_a_rad;
}

static lf_status rw_eval(void *ctx, const lfi_flight_aero_in *in, const double *x, double *xdot,
                         lfi_flight_aero_out *out, lf_error *err)
{
    lf_aero_input ai;
    to_input(in, &ai);
    lf_aero_loads lo;
    lf_status s = lf_wing_eval(ctx, &ai, x, xdot, &lo, NULL, err);
    if (s == LF_OK) {
        to_output(&lo, out);
    }
    return s;
}

static lf_status rw_prepare(void *ctx, const lfi_flight_aero_in *in, const double *x, void *cache,
                            lf_error *err)
{
    lf_aero_input ai;
    to_input(in, &ai);
    return lfi_aero_wing_prepare(ctx, &ai, x, cache, err);
}

static void rw_finish(void *ctx, const void *cache, double qdot_rad_s2, double *xdot,
                      lfi_flight_aero_out *out)
{
    lf_aero_loads lo;
    lfi_aero_wing_finish(ctx, cache, qdot_rad_s2, xdot, &lo, NULL, NULL);
    to_output(&lo, out);
}

static void rw_init(void *ctx, double *x)
{
    lf_wing_init_states(ctx, x);
}

static void rw_flap(void *ctx, double t, double f, double *b, double *bd, double *bdd)
{
    lf_wing_flap(ctx, t, f, b, bd, bdd);
}

void lfi_flight_wingmodel_from_wing(lfi_flight_wingmodel *wm, const struct lf_wing *w)
{
    lf_wing_info info;
    lf_wing_get_info(w, &info);
    memset(wm, 0, sizeof *wm);
    wm->ctx = (void *)w; /* read-only: lf_wing_eval is thread-safe on a shared wing */
    wm->nstates = lf_wing_nstates(w);
    wm->eval = rw_eval;
    wm->cache_bytes = sizeof(lfi_aero_wing_cache);
    wm->prepare = rw_prepare;
    wm->finish = rw_finish;
    wm->init_states = rw_init;
    wm->flap = rw_flap;
    wm->area_m2 = info.area_m2;
    wm->aspect_ratio = info.aspect_ratio;
}
