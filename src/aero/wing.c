/* SPDX-License-Identifier: MIT */
/* The prepared wing: creation, the flapping drive, and the evaluation of both
 * wings at one instant with forces in body and wind axes and the pitching
 * moment about the hinge. Geometry and signs: docs/aero.md "Wing loads". */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "aero/aero_internal.h"
#include "numeric/vmath.h"

lf_status lf_wing_create(const lf_wing_def *wd, const lf_air_def *air, const lf_mst_def *mst,
                         lf_wing **out, lf_error *err)
{
    if (!out) {
        return lf_error_set(err, LF_EINVAL, "lf_wing_create: out is NULL");
    }
    *out = NULL;
    lf_status s = lf_wing_validate(wd, air, mst, err);
    if (s == LF_OK && wd->model != LF_WING_MODEL_MST) {
        s = lfi_aero_uvlm_validate(wd, err);
    }
    if (s != LF_OK) {
        return s;
    }
    lf_wing *w = calloc(1, sizeof *w);
    if (!w) {
        return lf_error_set(err, LF_ENOMEM, "lf_wing_create: out of memory");
    }
    w->def = *wd;
    w->air = *air;
    w->mst = *mst;
    s = lfi_aero_planform(wd, &w->info, w->y, w->c, err);
    if (s != LF_OK) {
        free(w);
        return s;
    }
    w->n = wd->strips;
    w->dy = w->info.strip_width_m;
    lfi_aero_consts_init(&w->k, air, mst, w->info.aspect_ratio);
    w->cmp = cos(wd->mean_pitch_rad);
    w->smp = sin(wd->mean_pitch_rad);
    w->cinc = cos(wd->theta_a_rad);
    w->sinc = sin(wd->theta_a_rad);
    w->info.nstates = w->k.nstate ? w->n : 0;
    w->info.cd90 = w->k.ext ? w->k.cd90 : mst->cd_cf;
    if (wd->flap == LF_FLAP_TABLE) {
        /* real trigonometric interpolant of the n samples beta_j at phases 2 pi j / n */
        int n = wd->nflap;
        w->nharm = n / 2;
        for (int m = 0; m <= w->nharm; m++) {
            double a = 0, b = 0;
            for (int j = 0; j < n; j++) {
                double ph = 2 * LFI_AERO_PI * (double)((long)m * j % n) / n;
                a += wd->flap_table_rad[j] * cos(ph);
                b += wd->flap_table_rad[j] * sin(ph);
            }
            double scale = (m == 0 || (n % 2 == 0 && m == n / 2)) ? 1.0 / n : 2.0 / n;
            w->fa[m] = a * scale;
            w->fb[m] = (n % 2 == 0 && m == n / 2) ? 0 : b * scale;
        }
    }
    *out = w;
    return LF_OK;
}

void lf_wing_free(lf_wing *w)
{
    free(w);
}

int lf_wing_nstates(const lf_wing *w)
{
    return w->info.nstates;
}

void lf_wing_init_states(const lf_wing *w, double *x)
{
    for (int i = 0; i < w->info.nstates; i++) {
        x[i] = 1.0;
    }
}

int lf_wing_strips(const lf_wing *w)
{
    return w->n;
}

void lf_wing_get_info(const lf_wing *w, lf_wing_info *info)
{
    *info = w->info;
}

void lf_wing_strip_geometry(const lf_wing *w, double *y_m, double *chord_m)
{
    for (int i = 0; i < w->n; i++) {
        if (y_m) {
            y_m[i] = w->y[i];
        }
        if (chord_m) {
            chord_m[i] = w->c[i];
        }
    }
}

const lf_wing_def *lf_wing_get_def(const lf_wing *w)
{
    return &w->def;
}

const lf_mst_def *lf_wing_get_mst(const lf_wing *w)
{
    return &w->mst;
}

void lf_wing_flap(const lf_wing *w, double t_s, double frequency_hz, double *beta, double *betadot,
                  double *betaddot)
{
    double f = frequency_hz > 0 ? frequency_hz : w->def.frequency_hz;
    double om = 2 * LFI_AERO_PI * f;
    double b = 0, bd = 0, bdd = 0;
    if (w->def.flap == LF_FLAP_TABLE) {
        /* the phase of harmonic m is reduced modulo 2 pi before the trigonometric calls */
        double cyc = f * t_s - floor(f * t_s);
        b = w->fa[0];
        for (int m = 1; m <= w->nharm; m++) {
            double ph = 2 * LFI_AERO_PI * fmod(m * cyc, 1.0);
            double cm = cos(ph), sm = sin(ph), mo = m * om;
            b += w->fa[m] * cm + w->fb[m] * sm;
            bd += mo * (-w->fa[m] * sm + w->fb[m] * cm);
            bdd += -mo * mo * (w->fa[m] * cm + w->fb[m] * sm);
        }
    } else {
        double G = w->def.amplitude_rad, c = cos(om * t_s), s = sin(om * t_s);
        b = w->def.mean_dihedral_rad + G * c;
        bd = -G * om * s;
        bdd = -G * om * om * c;
    }
    if (beta) {
        *beta = b;
    }
    if (betadot) {
        *betadot = bd;
    }
    if (betaddot) {
        *betaddot = bdd;
    }
}

/* Sums over the strips of one wing. */
typedef struct wing_acc {
    double FxF, FzF, My, Mr, P, Lsum, Tsum, Xa, Asum;
} wing_acc;

/* The input check and everything common to the strips. */
static lf_status wing_level(const lf_wing *w, const lf_aero_input *in, lfi_aero_wing_level *lv,
                            lf_error *err)
{
    const double vals[] = {in->t_s,           in->u_air_m_s,       in->w_air_m_s,
                           in->q_rad_s,       in->qdot_rad_s2,     in->beta_rad,
                           in->betadot_rad_s, in->betaddot_rad_s2, in->frequency_hz};
    static const char *const names[] = {"t_s",           "u_air_m_s",       "w_air_m_s",
                                        "q_rad_s",       "qdot_rad_s2",     "beta_rad",
                                        "betadot_rad_s", "betaddot_rad_s2", "frequency_hz"};
    for (size_t j = 0; j < sizeof vals / sizeof vals[0]; j++) {
        if (!isfinite(vals[j])) {
            return lf_error_set(err, LF_EINVAL, "lf_wing_eval: input %s = %g is not finite",
                                names[j], vals[j]);
        }
    }
    const double U = hypot(in->u_air_m_s, in->w_air_m_s);
    if (!w->k.ext && !(U >= LF_WING_MIN_AIRSPEED_OFF)) {
        return lf_error_set(err, LF_EINVAL,
                            "airspeed U = %g m/s: with mst.dynamic_stall = off (DeLaurier's "
                            "small-angle MST, which divides by U) U must be >= %g m/s; turn "
                            "dynamic_stall on for launch and hover conditions",
                            U, LF_WING_MIN_AIRSPEED_OFF);
    }
    lv->U = U;
    lv->ab = U > 0 ? atan2(in->w_air_m_s, in->u_air_m_s) : 0;
    lv->inc = w->def.theta_a_rad; /* flapping axis relative to body x */
    lv->tha = lv->inc + lv->ab;   /* flapping axis relative to U */
    lv->cb = cos(in->beta_rad);
    lv->sb = sin(in->beta_rad);
    lv->ctha = cos(lv->tha);
    lv->stha = sin(lv->tha);
    const double f = in->frequency_hz > 0 ? in->frequency_hz : w->def.frequency_hz;
    lv->om = 2 * LFI_AERO_PI * f;
    lv->swt = sin(lv->om * in->t_s);
    lv->cwt = cos(lv->om * in->t_s);
    lv->cab = cos(lv->ab);
    lv->sab = sin(lv->ab);
    return LF_OK;
}

/* The separation states must be finite (values outside [0, 1] are clamped to it). */
static lf_status check_states(const lf_wing *w, const double *x, lf_error *err)
{
    for (int i = 0; x && i < w->info.nstates; i++) {
        if (!isfinite(x[i])) {
            return lf_error_set(err, LF_EINVAL,
                                "lf_wing_eval: separation state x[%d] = %g is not finite (allowed: "
                                "a finite attached fraction; values outside [0, 1] are clamped)",
                                i, x[i]);
        }
    }
    return LF_OK;
}

/* Every output finite: finite but huge inputs (|u|, |w| ~ 1e155, rates ~ 1e160) overflow. */
static lf_status check_outputs(const lf_wing *w, const lf_aero_input *in, const double *xdot,
                               const lf_aero_loads *out, const double *strips,
                               const double *attached, lf_error *err)
{
    const double lo[] = {out->fx_N,
                         out->fz_N,
                         out->my_Nm,
                         out->lift_N,
                         out->thrust_N,
                         out->power_W,
                         out->airspeed_m_s,
                         out->theta_a_rad,
                         out->hinge_moment_Nm,
                         out->attached_fraction};
    int ok = 1;
    for (size_t j = 0; j < sizeof lo / sizeof lo[0]; j++) {
        ok = ok && isfinite(lo[j]);
    }
    for (int i = 0; xdot && i < w->info.nstates; i++) {
        ok = ok && isfinite(xdot[i]);
    }
    for (size_t j = 0; strips && j < (size_t)(2 * w->n * LF_STRIP_NCOMP); j++) {
        ok = ok && isfinite(strips[j]);
    }
    for (int i = 0; attached && i < w->n; i++) {
        ok = ok && isfinite(attached[i]);
    }
    if (ok) {
        return LF_OK;
    }
    return lf_error_set(err, LF_EINVAL,
                        "lf_wing_eval: the loads are not finite (fx_N = %g, fz_N = %g, my_Nm = %g) "
                        "for the input u_air_m_s = %g, w_air_m_s = %g, q_rad_s = %g, "
                        "qdot_rad_s2 = %g, beta_rad = %g, betadot_rad_s = %g, betaddot_rad_s2 = "
                        "%g, frequency_hz = %g, t_s = %g: the input is out of the model's range",
                        out->fx_N, out->fz_N, out->my_Nm, in->u_air_m_s, in->w_air_m_s, in->q_rad_s,
                        in->qdot_rad_s2, in->beta_rad, in->betadot_rad_s, in->betaddot_rad_s2,
                        in->frequency_hz, in->t_s);
}

/* The block's results @p o (after lfi_aero_blk_wing; its strips are the wing's b ..
 * b + blk->n - 1) added to the sums, in strip order, and the optional outputs. */
static void block_sums(const lf_wing *w, int b, const lfi_aero_blk *blk, const lfi_aero_blk_out *o,
                       double *xdot, wing_acc *a, double *strips, double *attached)
{
    const int n = w->n, m = blk->n;
    const double *c = w->c + b;
    double My = a->My, Mr = a->Mr, FxF = a->FxF, FzF = a->FzF, P = a->P;
    double Lsum = a->Lsum, Tsum = a->Tsum, Xa = a->Xa, Asum = a->Asum;
    for (int j = 0; j < m; j++) {
        My += o->m[j];
        Mr += o->mr[j];
        FxF += o->fxs[j];
        FzF += o->fzs[j];
        P += o->power[j];
        Lsum += o->comp[LF_STRIP_DL][j];
        Tsum += o->comp[LF_STRIP_DT][j];
        Xa += o->X[j] * c[j];
        Asum += c[j];
    }
    const wing_acc r = {FxF, FzF, My, Mr, P, Lsum, Tsum, Xa, Asum};
    *a = r;
    if (attached) {
        for (int j = 0; j < m; j++) {
            attached[b + j] = o->X[j];
        }
    }
    if (strips) {
        for (int j = 0; j < m; j++) {
            lfi_aero_strip s;
            lfi_aero_blk_get(o, j, &s);
            memcpy(&strips[(size_t)(b + j) * LF_STRIP_NCOMP], s.comp, sizeof s.comp);
            memcpy(&strips[(size_t)(n + b + j) * LF_STRIP_NCOMP], s.comp, sizeof s.comp);
        }
    }
    if (xdot && w->k.nstate) {
        for (int j = 0; j < m; j++) {
            const double d = (o->X0[j] - blk->Xraw[j]) * o->rate[j];
            xdot[b + j] = blk->has_state ? d : 0;
        }
    }
}

/* Both wings from the sums; rotate from the flapping-axis frame (pitched by inc) to body
 * axes. */
static void wing_sum(const lf_wing *w, const lfi_aero_wing_level *lv, const wing_acc *a,
                     lf_aero_loads *out)
{
    const double cab = lv->cab, sab = lv->sab;
    const double FxF = 2 * a->FxF, FzF = 2 * a->FzF;
    const double fxb = FxF * w->cinc + FzF * w->sinc;
    const double fzb = -FxF * w->sinc + FzF * w->cinc;
    memset(out, 0, sizeof *out);
    if (w->k.ext) {
        out->fx_N = fxb;
        out->fz_N = fzb;
        out->thrust_N = fxb * cab + fzb * sab;
        out->lift_N = fxb * sab - fzb * cab;
    } else { /* DeLaurier's lift and thrust, then body axes as spec 5.1 */
        out->lift_N = 2 * a->Lsum;
        out->thrust_N = 2 * a->Tsum;
        out->fx_N = out->thrust_N * cab + out->lift_N * sab;
        out->fz_N = out->thrust_N * sab - out->lift_N * cab;
    }
    out->my_Nm = 2 * a->My;
    out->power_W = 2 * a->P;
    out->airspeed_m_s = lv->U;
    out->theta_a_rad = lv->tha;
    out->hinge_moment_Nm = a->Mr;
    out->attached_fraction = a->Asum > 0 ? a->Xa / a->Asum : 1;
}

lf_status lf_wing_eval(const lf_wing *w, const lf_aero_input *in, const double *x, double *xdot,
                       lf_aero_loads *out, double *strips, lf_error *err)
{
    return lfi_aero_wing_eval(w, in, x, xdot, out, strips, NULL, err);
}

/* The instant's wing-level quantities, after checking the input and the states. */
static lf_status wing_begin(const lf_wing *w, const lf_aero_input *in, const double *x,
                            lfi_aero_wing_level *lv, lf_error *err)
{
    if (w->def.model == LF_WING_MODEL_UVLM) {
        return lf_error_set(err, LF_EINVAL,
                            "wing.model = uvlm is a time-stepping model with a wake history: it "
                            "runs in `leapflap aero` (prescribed body motion) only; fly, trim, "
                            "sweep and optimize need wing.model = mst");
    }
    lf_status st = wing_level(w, in, lv, err);
    return st == LF_OK ? check_states(w, x, err) : st;
}

/* Strips b .. b+m-1 (m <= LFI_AERO_BLOCK) up to the pitch acceleration, into @p blk and
 * thwdd[0..m-1] (their twist accelerations): the kinematics in DeLaurier's frame, their
 * trigonometry (numeric/vmath.h), the strips' first part. */
static void prepare_block(const lf_wing *w, const lfi_aero_wing_level *lv, const lf_aero_input *in,
                          const double *x, int b, int m, lfi_aero_blk *blk, double *thwdd)
{
    const lf_wing_def *d = &w->def;
    const double om = lv->om, swt = lv->swt, cwt = lv->cwt;
    const double tw = d->twist_rad_per_m, thb = lv->tha + d->mean_pitch_rad;
    const double q = in->q_rad_s, bd = in->betadot_rad_s, bdd = in->betaddot_rad_s2;
    double phi[LFI_AERO_BLOCK], cphi[LFI_AERO_BLOCK], sphi[LFI_AERO_BLOCK];
    int rigid[LFI_AERO_BLOCK];
    blk->n = m;
    blk->dy = w->dy;
    for (int j = 0; j < m; j++) {
        const double y = w->y[b + j];
        /* twist: the chord's pitch relative to its mean, and its rates */
        const double thw = -tw * y * swt, thwd = -tw * y * om * cwt;
        thwdd[j] = tw * y * om * om * swt;
        blk->c[j] = w->c[b + j];
        blk->U[j] = lv->U;
        blk->omega[j] = om;
        blk->theta_bar[j] = thb;
        blk->theta[j] = thb + thw;
        blk->thetadot[j] = thwd + q;
        blk->phidot[j] = thwd;
        blk->hdot[j] = -y * bd;
        blk->hddot[j] = -y * bdd;
        phi[j] = d->mean_pitch_rad + thw; /* theta - theta_a */
        rigid[j] = thw == 0;              /* an untwisted chord (no twist, or not now) */
    }
    /* cos and sin of phi; an untwisted chord keeps the mean pitch's */
    if (tw != 0) {
        lfi_num_vcos(m, phi, cphi);
        lfi_num_vsin(m, phi, sphi);
    }
    for (int j = 0; j < m; j++) {
        if (tw == 0 || rigid[j]) {
            cphi[j] = w->cmp;
            sphi[j] = w->smp;
        }
    }
    for (int j = 0; j < m; j++) {
        const double cp = cphi[j], sp = sphi[j];
        blk->ct[j] = lv->ctha * cp - lv->stha * sp;
        blk->st[j] = lv->stha * cp + lv->ctha * sp;
        blk->cd[j] = cp;
        blk->sd[j] = sp;
    }
    lfi_aero_blk_pre(&w->k, blk, x ? x + b : NULL);
}

/* The same strips finished at body pitch acceleration qdot and added to the sums. */
static void finish_block(const lf_wing *w, const lfi_aero_wing_level *lv, int b,
                         const lfi_aero_blk *blk, const double *thwdd, double qdot, double *xdot,
                         wing_acc *a, double *strips, double *attached)
{
    double thdd[LFI_AERO_BLOCK];
    lfi_aero_blk_out o;
    if (blk->n <= 0) {
        return; /* (also tells the compiler that the loop fills thdd) */
    }
    for (int j = 0; j < blk->n; j++) {
        thdd[j] = thwdd[j] + qdot;
    }
    const lfi_aero_blk_frame f = {lv->cb, lv->sb, lv->ctha, lv->stha, w->def.axis_chord_frac};
    lfi_aero_blk_post(&w->k, blk, thdd, &o);
    lfi_aero_blk_wing(&w->k, &f, blk, w->y + b, &o);
    block_sums(w, b, blk, &o, xdot, a, strips, attached);
}

static int block_len(int n, int b)
{
    return n - b < LFI_AERO_BLOCK ? n - b : LFI_AERO_BLOCK;
}

lf_status lfi_aero_wing_eval(const lf_wing *w, const lf_aero_input *in, const double *x,
                             double *xdot, lf_aero_loads *out, double *strips, double *attached,
                             lf_error *err)
{
    lfi_aero_wing_level lv;
    lf_status st = wing_begin(w, in, x, &lv, err);
    if (st != LF_OK) {
        return st;
    }
    /* block by block: prepared and finished at once, nothing kept for a second finish */
    wing_acc a = {0};
    for (int b = 0; b < w->n; b += LFI_AERO_BLOCK) {
        lfi_aero_blk blk;
        double thwdd[LFI_AERO_BLOCK];
        prepare_block(w, &lv, in, x, b, block_len(w->n, b), &blk, thwdd);
        finish_block(w, &lv, b, &blk, thwdd, in->qdot_rad_s2, xdot, &a, strips, attached);
    }
    wing_sum(w, &lv, &a, out);
    return check_outputs(w, in, xdot, out, strips, attached, err);
}

lf_status lfi_aero_wing_prepare(const lf_wing *w, const lf_aero_input *in, const double *x,
                                lfi_aero_wing_cache *cache, lf_error *err)
{
    lf_status st = wing_begin(w, in, x, &cache->lv, err);
    if (st != LF_OK) {
        return st;
    }
    cache->n = w->n;
    for (int b = 0; b < w->n; b += LFI_AERO_BLOCK) {
        prepare_block(w, &cache->lv, in, x, b, block_len(w->n, b), &cache->blk[b / LFI_AERO_BLOCK],
                      cache->thwdd + b);
    }
    return LF_OK;
}

void lfi_aero_wing_finish(const lf_wing *w, const lfi_aero_wing_cache *cache, double qdot_rad_s2,
                          double *xdot, lf_aero_loads *out, double *strips, double *attached)
{
    wing_acc a = {0};
    for (int b = 0; b < cache->n; b += LFI_AERO_BLOCK) {
        finish_block(w, &cache->lv, b, &cache->blk[b / LFI_AERO_BLOCK], cache->thwdd + b,
                     qdot_rad_s2, xdot, &a, strips, attached);
    }
    wing_sum(w, &cache->lv, &a, out);
}
