/* SPDX-License-Identifier: MIT */
/* The per-strip kernel: DeLaurier's Modified Strip Theory exactly as spec
 * aero-mst.md section 1 (dynamic_stall = off) and the extension of sections
 * 2.3-2.4 (dynamic_stall = on). docs/aero.md writes out both equation sets. */
#include <math.h>

#include "aero/aero_internal.h"
#include "numeric/vmath.h"

double lfa_wrap_pi(double x)
{
    if (x > LFA_PI || x <= -LFA_PI) {
        x = fmod(x + LFA_PI, 2 * LFA_PI);
        if (x <= 0) {
            x += 2 * LFA_PI;
        }
        x -= LFA_PI;
    }
    return x;
}

/* 0 for z <= 0, 1 for z >= 1, C1 cubic between. */
static double smoothstep(double z)
{
    if (z <= 0) {
        return 0;
    }
    if (z >= 1) {
        return 1;
    }
    return z * z * (3 - 2 * z);
}

double lfa_sep_curve(double a, double amin, double amax, double width)
{
    if (width <= 0) {
        return (a >= amin && a <= amax) ? 1.0 : 0.0; /* DeLaurier's switch, limits inclusive */
    }
    return (1 - smoothstep((a - amax) / width)) * (1 - smoothstep((amin - a) / width));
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

void lfa_consts_init(lfa_consts *k, const lf_air_def *air, const lf_mst_def *mst, double ar)
{
    k->ext = mst->dynamic_stall ? 1 : 0;
    k->nstate = k->ext && mst->tau1 > 0;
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

/* Turbulent flat-plate friction coefficient (Hoerner), floored in Re. */
static double friction_cdf(const lfa_consts *k, double re)
{
    if (k->cdf_coef == 0) {
        return 0;
    }
    if (!(re > k->re_min)) {
        re = k->re_min;
    }
    /* coef / log10(Re)^e, written with exp and log (cheaper than pow and log10) */
    return k->cdf_coef * exp(-k->cdf_exp * log(log(re) * (1 / LFA_LN10)));
}

/* The strip's force terms before blending (spec 1.7, 1.8, 1.10). */
typedef struct parts {
    double q;                       /* reference dynamic pressure times strip area, N */
    double dNc, dNa, dTs, dDc, dDf; /* attached flow */
    double dNc_s, dNa_s;            /* separated flow */
} parts;

/* Moments and input power (spec 1.12), then the attached/separated blend with attached
 * fraction X (X is 0 or 1 in DeLaurier's model). cd, sd: cos and sin of theta - theta_a. */
static void finish(const lfa_consts *k, double c, double dy, const lfa_kin *s, double cd, double sd,
                   const parts *p, double X, lfa_strip *o)
{
    const double thd = s->thetadot, thdd = s->thetaddot, hd = s->hdot, rho = k->rho;
    const double dMac = k->cmac * p->q * c;
    const double dMa =
        -(rho * LFA_PI * c * c * c * thd * s->U / 16 + rho * LFA_PI * c * c * c * c * thdd / 128) *
        dy;
    const double dFx = p->dTs - p->dDc - p->dDf, dN = p->dNc + p->dNa;
    const double P_a = dFx * hd * sd + dN * (hd * cd + 0.25 * c * thd) + p->dNa * (0.25 * c * thd) -
                       (dMac + dMa) * thd;
    const double P_s = (p->dNc_s + p->dNa_s) * (hd * cd + 0.5 * c * thd);
    const double Y = 1 - X;
    o->comp[LF_STRIP_DNC] = X * p->dNc + Y * p->dNc_s;
    o->comp[LF_STRIP_DNA] = X * p->dNa + Y * p->dNa_s;
    o->comp[LF_STRIP_DTS] = X * p->dTs;
    o->comp[LF_STRIP_DDC] = X * p->dDc;
    o->comp[LF_STRIP_DDF] = X * p->dDf;
    o->comp[LF_STRIP_DN] = o->comp[LF_STRIP_DNC] + o->comp[LF_STRIP_DNA];
    o->comp[LF_STRIP_DL] = 0;
    o->comp[LF_STRIP_DT] = 0;
    o->dfx = X * dFx;
    o->n_qc = X * p->dNc;                             /* attached circulatory force at c/4 */
    o->n_hc = X * p->dNa + Y * (p->dNc_s + p->dNa_s); /* apparent mass, separated flow: c/2 */
    o->couple = X * (dMac + dMa);
    o->power = X * P_a + Y * P_s;
    o->X = X;
}

/* DeLaurier's MST, spec section 1, term by term. */
static void strip_delaurier(const lfa_consts *k, double c, double dy, const lfa_kin *s,
                            const lfa_trig *tr, lfa_strip *o)
{
    const double U = s->U, th = s->theta, thd = s->thetadot, thdd = s->thetaddot;
    const double thb = s->theta_bar, hd = s->hdot, hdd = s->hddot, rho = k->rho;
    const double cd = tr->cd, sd = tr->sd;

    /* 1.3 relative angle of attack at 3/4 chord (dynamic part) and its rate */
    double alpha = (hd * cd + 0.75 * c * thd + U * (th - thb)) / U;
    double alphadot = (hdd * cd - hd * thd * sd + 0.75 * c * thdd + U * thd) / U;
    /* 1.4 modified Theodorsen function, G'/k in closed form */
    double kk = c * s->omega / (2 * U);
    double den = kk * kk + k->c2 * k->c2;
    double Fp = 1 - k->c1 * kk * kk / den;
    double Gk = -k->c1 * k->c2 / den;
    /* 1.5 downwash and the lagged flow angle */
    double w0U = 2 * (k->alpha0 + thb) / (2 + k->ar);
    double alphap = k->arfac * (Fp * alpha + (c / (2 * U)) * Gk * alphadot) - w0U;
    /* 1.6 relative velocities */
    double Vx = U * tr->ct - hd * sd;
    double Vq = U * (alphap + thb) - 0.5 * c * thd;
    double V = sqrt(Vx * Vx + Vq * Vq);
    double Vn = hd * cd + 0.5 * c * thd + U * tr->st;
    double Vhat = sqrt(Vx * Vx + Vn * Vn);
    /* 1.7 attached normal force */
    double q = 0.5 * rho * U * V * c * dy;
    double ae = alphap + k->alpha0 + thb;
    double dNc = 2 * LFA_PI * ae * q;
    double v2dot = U * alphadot - 0.25 * c * thdd;
    double dNa = rho * LFA_PI * c * c / 4 * v2dot * dy;
    /* 1.8 chordwise forces */
    double as = alphap + thb - 0.25 * c * thd / U;
    double dTs = k->eta_s * 2 * LFA_PI * as * as * q;
    double dDc = -2 * LFA_PI * k->alpha0 * (alphap + thb) * q;
    double Cdf = friction_cdf(k, U * c / k->nu);
    double dDf = Cdf * 0.5 * rho * Vx * Vx * c * dy;
    /* 1.9 stall criterion */
    double ale = alphap + thb - 0.75 * c * thd / U;
    double X = (ale >= k->smin && ale <= k->smax) ? 1.0 : 0.0;
    /* 1.10 separated flow */
    parts p = {
        q, dNc, dNa, dTs, dDc, dDf, k->cd_cf * 0.5 * rho * Vhat * Vn * c * dy, k->sep_am * dNa};
    /* 1.12 moments and power, blend */
    finish(k, c, dy, s, cd, sd, &p, X, o);
    o->X0 = X;
    o->rate = 0;
    o->alpha_le = ale;
    o->alpha_eff = ae;
}

/* The extension (spec 2.3-2.4): exact relative-flow angle at 3/4 chord with the
 * C'(k) lag on its dynamic part, velocity-referenced forces (finite at U = 0),
 * a per-strip separation state, and a finite-AR post-stall normal force.
 * Split in two: everything that does not depend on the chord's pitch
 * acceleration (the costly angles, the friction, the separated-flow force),
 * then the rest at a given pitch acceleration. The flight stage evaluates the
 * second part twice per right-hand side (apparent-mass coupling), the first
 * once. Both parts work on blocks of strips so that their atan2, sin, cos, exp
 * and log go through the array functions of numeric/vmath.h. */
#define LFA_BLOCK 16

/* Up to the flow angle and the friction's Reynolds number; *ya, *xa: the
 * arguments of the dynamic flow angle atan2(ya, xa); *re: Re, floored. */
static void pre_ext_a(const lfa_consts *k, double c, double dy, const lfa_kin *s,
                      const lfa_trig *tr, const double *Xin, lfa_pre *p, double *ya, double *xa,
                      double *re)
{
    const double U = s->U, thd = s->thetadot, hd = s->hdot, hdd = s->hddot;
    const double rho = k->rho, phd = s->phidot;
    const double cd = tr->cd, sd = tr->sd, ct = tr->ct, st = tr->st;

    /* exact velocity of the air relative to the strip: tangential (toward the LE) and
     * normal at 3/4 chord, and their rates (U constant); the pitch-acceleration term of
     * the normal rate is added in the second part */
    double Vt = U * ct - hd * sd;
    double Vn3 = U * st + hd * cd + 0.75 * c * thd;
    p->Vtd = -U * st * thd - hdd * sd - hd * cd * phd;
    p->Vn3d0 = U * ct * thd + hdd * cd - hd * sd * phd;
    p->Vt = Vt;
    p->Vn3 = Vn3;
    p->V3s = Vt * Vt + Vn3 * Vn3;
    p->V3 = sqrt(p->V3s);
    *ya = Vn3;
    *xa = Vt;
    /* C'(k) lag of the dynamic part, as F' and G'/omega written without 1/U */
    double cw = c * s->omega, c2u = 2 * k->c2 * U;
    double den = cw * cw + c2u * c2u;
    p->Fp = den > 0 ? 1 - k->c1 * cw * cw / den : 1;
    p->KG = den > 0 ? -2 * k->c1 * k->c2 * c * U / den : 0; /* G'(k)/omega, s */
    double r = p->V3 * c / k->nu;
    *re = r > k->re_min ? r : k->re_min;
    /* separated flow: normal force from the flow at 1/2 chord */
    double Vn2 = U * st + hd * cd + 0.5 * c * thd;
    double Vhat = sqrt(Vt * Vt + Vn2 * Vn2);
    if (k->finite_ar) {
        double sn = Vhat > 0 ? fabs(Vn2) / Vhat : 0;
        p->dNc_s = k->cd90 * 0.5 * rho * Vhat * Vn2 / (k->ds_a + k->ds_b * sn) * c * dy;
    } else {
        p->dNc_s = k->cd_cf * 0.5 * rho * Vhat * Vn2 * c * dy;
    }
    p->X = p->Xraw = 1;
    p->rate = 0;
    p->has_state = 0;
    if (k->nstate) {
        p->rate = p->V3 / (k->tau1 * c);
        if (Xin) {
            p->Xraw = *Xin;
            p->X = *Xin < 0 ? 0 : (*Xin > 1 ? 1 : *Xin);
            p->has_state = 1;
        }
    }
}

/* n <= LFA_BLOCK strips of the extension, first part. */
static void pre_ext_block(const lfa_consts *k, int n, const double *c, double dy, const lfa_kin *s,
                          const lfa_trig *tr, const double *X, lfa_pre *p)
{
    double ya[LFA_BLOCK], xa[LFA_BLOCK], re[LFA_BLOCK], ang[LFA_BLOCK];
    if (n <= 0) {
        /* (also tells the compiler that the loops fill the array functions' inputs:
         * -Wmaybe-uninitialized at -O1 otherwise) */
        return;
    }
    for (int i = 0; i < n; i++) {
        pre_ext_a(k, c[i], dy, &s[i], &tr[i], X ? &X[i] : NULL, &p[i], &ya[i], &xa[i], &re[i]);
    }
    lf_vatan2(n, ya, xa, ang);
    for (int i = 0; i < n; i++) {
        p[i].adyn = lfa_wrap_pi(ang[i] - s[i].theta_bar);
    }
    /* turbulent flat-plate friction (Hoerner): coef / log10(Re)^e = coef exp(-e log(log(Re) /
     * ln 10)) */
    double l[LFA_BLOCK];
    if (k->cdf_coef != 0) {
        lf_vlog(n, re, l);
        for (int i = 0; i < n; i++) {
            l[i] = l[i] * (1 / LFA_LN10);
        }
        lf_vlog(n, l, l);
        for (int i = 0; i < n; i++) {
            l[i] = -k->cdf_exp * l[i];
        }
        lf_vexp(n, l, l);
    }
    for (int i = 0; i < n; i++) {
        double Cdf = k->cdf_coef != 0 ? k->cdf_coef * l[i] : 0;
        p[i].dDf = Cdf * 0.5 * k->rho * p[i].Vt * fabs(p[i].Vt) * c[i] * dy;
    }
}

/* What the second part carries between its array calls, per strip. */
typedef struct post_tmp {
    double agd, ae, a3, sa3, ca3, T3, W3, q, dNc, dNa, dTs, dDc, ale;
} post_tmp;

/* n <= LFA_BLOCK strips of the extension, second part, at pitch accelerations thdd[i]. */
static void post_ext_block(const lfa_consts *k, int n, const lfa_pre *pp, const double *thdd,
                           lfa_strip *out)
{
    post_tmp t[LFA_BLOCK];
    double a[LFA_BLOCK], sv[LFA_BLOCK], cv[LFA_BLOCK], ya[LFA_BLOCK], xa[LFA_BLOCK];
    if (n <= 0) {
        return; /* as in pre_ext_block */
    }
    for (int i = 0; i < n; i++) {
        const lfa_pre *p = &pp[i];
        const double c = p->c;
        double Vn3d = p->Vn3d0 + 0.75 * c * thdd[i];
        t[i].agd = p->V3s > 0 ? (p->Vt * Vn3d - p->Vn3 * p->Vtd) / p->V3s : 0;
        double alag = p->Fp * p->adyn + p->KG * t[i].agd;
        t[i].ae =
            k->arfac * (alag + p->kin.theta_bar + k->alpha0); /* alpha' + alpha0 + theta_bar */
        t[i].a3 = t[i].ae - k->alpha0;                        /* alpha' + theta_bar */
        a[i] = t[i].a3;
    }
    lf_vsin(n, a, sv);
    lf_vcos(n, a, cv);
    for (int i = 0; i < n; i++) {
        const lfa_pre *p = &pp[i];
        const lfa_kin *s = &p->kin;
        const double c = p->c, dy = p->dy, thd = s->thetadot, rho = k->rho, V3 = p->V3;
        double sa3 = sv[i], ca3 = cv[i];
        double sae = sa3 * k->cos_alpha0 + ca3 * k->sin_alpha0; /* sin(ae) */
        /* lagged flow at 3/4 chord as a vector; the 1/4-chord speed */
        double T3 = V3 * ca3, W3 = V3 * sa3;
        double Wq = W3 - 0.5 * c * thd;
        double V = sqrt(T3 * T3 + Wq * Wq);
        double q = 0.5 * rho * V3 * V * c * dy;
        t[i].q = q;
        /* attached forces */
        t[i].dNc = 2 * LFA_PI * sae * q;
        double v2dot = p->Vn3d0 + 0.5 * c * thdd[i];
        t[i].dNa = rho * LFA_PI * c * c / 4 * v2dot * dy;
        /* leading-edge suction: sin^2 of the 1/2-chord flow angle atan2(Ws, T3) (the
         * 3/4-chord flow shifted by c/4 * thetadot) */
        double Ws = W3 - 0.25 * c * thd, r2 = Ws * Ws + T3 * T3;
        double sas2 = r2 > 0 ? Ws * Ws / r2 : 0;
        t[i].dTs = k->eta_s * 2 * LFA_PI * sas2 * q;
        t[i].dDc = -2 * LFA_PI * k->alpha0 * sa3 * q;
        ya[i] = W3 - 0.75 * c * thd;
        xa[i] = T3;
    }
    lf_vatan2(n, ya, xa, a);
    for (int i = 0; i < n; i++) {
        const lfa_pre *p = &pp[i];
        const lfa_kin *s = &p->kin;
        const double c = p->c, V3 = p->V3, ale = a[i];
        /* separation state: static curve of the rate-lagged LE angle */
        double lagc = 0;
        if (k->tau2 > 0 && V3 > 0) {
            lagc = k->tau2 * c / V3 * t[i].agd;
            if (!(fabs(lagc) <= LFA_PI)) {
                lagc = lagc > 0 ? LFA_PI : -LFA_PI;
            }
        }
        double X0 = lfa_sep_curve(ale - lagc, k->smin, k->smax, k->width);
        double X = p->has_state ? p->X : X0;
        parts prt = {t[i].q,   t[i].dNc, t[i].dNa, t[i].dTs,
                     t[i].dDc, p->dDf,   p->dNc_s, k->sep_am * t[i].dNa};
        lfa_kin sk = *s;
        sk.thetaddot = thdd[i];
        finish(k, c, p->dy, &sk, p->tr.cd, p->tr.sd, &prt, X, &out[i]);
        out[i].X0 = X0;
        out[i].rate = p->rate;
        out[i].alpha_le = ale;
        out[i].alpha_eff = t[i].ae;
    }
}

void lfa_strips_pre(const lfa_consts *k, int n, const double *c, double dy, const lfa_kin *s,
                    const lfa_trig *tr, const double *X, lfa_pre *p)
{
    for (int i = 0; i < n; i++) {
        p[i].c = c[i];
        p[i].dy = dy;
        p[i].kin = s[i];
        p[i].tr = tr[i];
    }
    if (!k->ext) {
        return;
    }
    for (int b = 0; b < n; b += LFA_BLOCK) {
        int m = n - b < LFA_BLOCK ? n - b : LFA_BLOCK;
        pre_ext_block(k, m, c + b, dy, s + b, tr + b, X ? X + b : NULL, p + b);
    }
}

void lfa_strips_post(const lfa_consts *k, int n, const lfa_pre *p, const double *thetaddot,
                     lfa_strip *o)
{
    if (!k->ext) {
        for (int i = 0; i < n; i++) {
            lfa_kin s = p[i].kin;
            s.thetaddot = thetaddot[i];
            strip_delaurier(k, p[i].c, p[i].dy, &s, &p[i].tr, &o[i]);
        }
        return;
    }
    for (int b = 0; b < n; b += LFA_BLOCK) {
        int m = n - b < LFA_BLOCK ? n - b : LFA_BLOCK;
        post_ext_block(k, m, p + b, thetaddot + b, o + b);
    }
}

void lfa_strip_pre(const lfa_consts *k, double c, double dy, const lfa_kin *s, const lfa_trig *tr,
                   const double *X, lfa_pre *p)
{
    lfa_strips_pre(k, 1, &c, dy, s, tr, X, p);
}

void lfa_strip_post(const lfa_consts *k, const lfa_pre *p, double thetaddot, lfa_strip *o)
{
    lfa_strips_post(k, 1, p, &thetaddot, o);
}

void lfa_strip_eval(const lfa_consts *k, double c, double dy, const lfa_kin *s, const double *X,
                    lfa_strip *o)
{
    lfa_trig tr = {cos(s->theta), sin(s->theta), cos(s->theta - s->theta_a),
                   sin(s->theta - s->theta_a)};
    lfa_pre p;
    lfa_strip_pre(k, c, dy, s, &tr, X, &p);
    lfa_strip_post(k, &p, s->thetaddot, o);
}
