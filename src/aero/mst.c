/* SPDX-License-Identifier: MIT */
/* The strip kernel's constants, its small helpers (the angle wrap, the static
 * separation curve, the Jones/Scherer lag function) and the choice between the
 * kernel's two compilations; the kernel itself (DeLaurier's Modified Strip
 * Theory and the extension, spec aero-mst.md sections 1 and 2.3-2.4) is in
 * strip_block.c. */
#include <math.h>

#include "aero/aero_internal.h"
#include "numeric/vmath.h"

double lfi_aero_wrap_pi(double x)
{
    if (x > LFI_AERO_PI || x <= -LFI_AERO_PI) {
        x = fmod(x + LFI_AERO_PI, 2 * LFI_AERO_PI);
        if (x <= 0) {
            x += 2 * LFI_AERO_PI;
        }
        x -= LFI_AERO_PI;
    }
    return x;
}

void lf_jones_ck(const lf_mst_def *mst, double aspect_ratio, double k, double *F, double *G,
                 double *G_over_k)
{
    lf_mst_def d;
    if (!mst) {
        lf_mst_default(&d);
        mst = &d;
    }
    if (isnan(aspect_ratio) || aspect_ratio < 0 || isnan(k)) {
        /* outside the function's domain: flagged as NaN */
        if (F) {
            *F = NAN;
        }
        if (G) {
            *G = NAN;
        }
        if (G_over_k) {
            *G_over_k = NAN;
        }
        return;
    }
    /* AR = inf: the two-dimensional constants; AR = 0: c1 = 0, c2 = inf */
    double c1 = isinf(aspect_ratio) ? mst->jones_c1_num
                : aspect_ratio == 0
                    ? 0.0
                    : mst->jones_c1_num * aspect_ratio / (mst->jones_c1_den + aspect_ratio);
    double c2 = isinf(aspect_ratio) ? mst->jones_c2_const
                : aspect_ratio == 0 ? INFINITY
                                    : mst->jones_c2_const + mst->jones_c2_coef / aspect_ratio;
    if (!isfinite(c2) || isinf(k * k)) {
        /* the limits, where the formula would give inf / inf: AR -> 0 (c1 -> 0, c2 -> inf,
         * c1 c2 finite) F = 1; |k| -> inf F = 1 - c1; both G = G/k = 0 */
        if (F) {
            *F = isfinite(c2) ? 1 - c1 : 1.0;
        }
        if (G) {
            *G = 0.0;
        }
        if (G_over_k) {
            *G_over_k = 0.0;
        }
        return;
    }
    double den = k * k + c2 * c2;
    if (F) {
        *F = 1 - c1 * k * k / den;
    }
    if (G) {
        *G = -c1 * c2 * k / den;
    }
    if (G_over_k) {
        *G_over_k = -c1 * c2 / den;
    }
}

void lfi_aero_consts_init(lfi_aero_consts *k, const lf_air_def *air, const lf_mst_def *mst,
                          double ar)
{
    k->ext = mst->dynamic_stall ? 1 : 0;
    k->nstate = k->ext && mst->tau1 > 0;
    lfi_aero_bl_consts(k, mst); /* k->bl = 0 unless beddoes_leishman */
    k->rho = air->density_kg_m3;
    k->nu = air->kinematic_viscosity_m2_s;
    k->ar = ar;
    k->arfac = ar / (2 + ar);
    k->c1 = mst->jones_c1_num * ar / (mst->jones_c1_den + ar);
    k->c2 = mst->jones_c2_const + mst->jones_c2_coef / ar;
    k->eta_s = mst->eta_s;
    k->alpha0 = mst->alpha0_rad;
    k->cos_alpha0 = cos(mst->alpha0_rad);
    k->sin_alpha0 = sin(mst->alpha0_rad);
    k->smax = mst->stall_max_rad;
    k->smin = mst->stall_min_rad;
    k->cd_cf = mst->cd_cf;
    k->cmac = mst->cmac;
    k->cdf_coef = mst->cdf_coef;
    k->cdf_exp = mst->cdf_exp;
    k->re_min = mst->re_min;
    k->sep_am = mst->sep_apparent_factor;
    k->tau1 = mst->tau1;
    k->tau2 = mst->tau2;
    k->width = mst->stall_width_rad;
    k->finite_ar = mst->finite_ar_cd90 ? 1 : 0;
    k->cd90 = k->finite_ar ? mst->cd_cf - mst->cd90_ar_drop * (1 - exp(-mst->cd90_ar_scale / ar))
                           : mst->cd_cf;
    k->ds_a = mst->deep_stall_a;
    k->ds_b = mst->deep_stall_b;
}

/* The kernel's two compilations (strip_block.c): AVX2 where the processor has it and the
 * array functions of numeric/vmath.h are vectorised too (one switch for the whole vector
 * path), else the baseline one. They give the same bits. */
#ifdef LF_AVX2_VARIANTS
#define LFI_AERO_BLK_DISPATCH(fn, ...)                                                             \
    do {                                                                                           \
        if (lfi_num_vmath_vectorised()) {                                                          \
            fn##_avx2(__VA_ARGS__);                                                                \
        } else {                                                                                   \
            fn##_generic(__VA_ARGS__);                                                             \
        }                                                                                          \
    } while (0)
#else
#define LFI_AERO_BLK_DISPATCH(fn, ...) fn##_generic(__VA_ARGS__)
#endif

void lfi_aero_blk_pre(const lfi_aero_consts *k, lfi_aero_blk *b, const double *X)
{
    if (k->ext) {
        LFI_AERO_BLK_DISPATCH(lfi_aero_blk_pre, k, b, X);
    } else {
        b->has_state = 0; /* DeLaurier's model has no first part and no states */
    }
}

void lfi_aero_blk_post(const lfi_aero_consts *k, const lfi_aero_blk *b, const double *thetaddot,
                       lfi_aero_blk_out *o)
{
    if (k->bl) {
        lfi_aero_bl_post(k, b, thetaddot, o); /* scalar (bl.c) */
        return;
    }
    LFI_AERO_BLK_DISPATCH(lfi_aero_blk_post, k, b, thetaddot, o);
}

void lfi_aero_blk_wing(const lfi_aero_consts *k, const lfi_aero_blk_frame *f, const lfi_aero_blk *b,
                       const double *y, lfi_aero_blk_out *o)
{
    LFI_AERO_BLK_DISPATCH(lfi_aero_blk_wing, k, f, b, y, o);
}

void lfi_aero_blk_set(lfi_aero_blk *b, int i, double c, const lfi_aero_kin *s,
                      const lfi_aero_trig *tr)
{
    b->c[i] = c;
    b->U[i] = s->U;
    b->omega[i] = s->omega;
    b->theta_bar[i] = s->theta_bar;
    b->theta[i] = s->theta;
    b->thetadot[i] = s->thetadot;
    b->phidot[i] = s->phidot;
    b->hdot[i] = s->hdot;
    b->hddot[i] = s->hddot;
    b->ct[i] = tr->ct;
    b->st[i] = tr->st;
    b->cd[i] = tr->cd;
    b->sd[i] = tr->sd;
}

void lfi_aero_blk_get(const lfi_aero_blk_out *o, int i, lfi_aero_strip *s)
{
    for (int j = 0; j < LF_STRIP_NCOMP; j++) {
        s->comp[j] = o->comp[j][i];
    }
    s->dfx = o->dfx[i];
    s->n_qc = o->n_qc[i];
    s->n_hc = o->n_hc[i];
    s->couple = o->couple[i];
    s->power = o->power[i];
    s->X = o->X[i];
    s->X0 = o->X0[i];
    s->rate = o->rate[i];
    s->alpha_le = o->alpha_le[i];
    s->alpha_eff = o->alpha_eff[i];
}

void lfi_aero_strips_eval(const lfi_aero_consts *k, int n, const double *c, double dy,
                          const lfi_aero_kin *s, const lfi_aero_trig *tr, const double *X,
                          lfi_aero_strip *o)
{
    for (int b = 0; b < n; b += LFI_AERO_BLOCK) {
        const int m = n - b < LFI_AERO_BLOCK ? n - b : LFI_AERO_BLOCK;
        lfi_aero_blk blk;
        lfi_aero_blk_out bo;
        double thdd[LFI_AERO_BLOCK];
        blk.n = m;
        blk.dy = dy;
        for (int i = 0; i < m; i++) {
            lfi_aero_blk_set(&blk, i, c[b + i], &s[b + i], &tr[b + i]);
            thdd[i] = s[b + i].thetaddot;
        }
        lfi_aero_blk_pre(k, &blk, X ? X + b : NULL);
        lfi_aero_blk_post(k, &blk, thdd, &bo);
        for (int i = 0; i < m; i++) {
            lfi_aero_blk_get(&bo, i, &o[b + i]);
        }
    }
}

void lfi_aero_strip_eval(const lfi_aero_consts *k, double c, double dy, const lfi_aero_kin *s,
                         const double *X, lfi_aero_strip *o)
{
    lfi_aero_trig tr = {cos(s->theta), sin(s->theta), cos(s->theta - s->theta_a),
                        sin(s->theta - s->theta_a)};
    lfi_aero_strips_eval(k, 1, &c, dy, s, &tr, X, o);
}
