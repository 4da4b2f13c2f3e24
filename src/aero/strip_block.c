/* SPDX-License-Identifier: MIT */
/* The per-strip kernel on blocks of strips held as structures of arrays
 * (lfi_aero_blk): DeLaurier's Modified Strip Theory exactly as spec aero-mst.md
 * section 1 (dynamic_stall = off) and the extension of sections 2.3-2.4
 * (dynamic_stall = on); docs/aero.md writes out both equation sets.
 *
 * The extension's loops over the strips of a block have no calls and no
 * branches (a choice between two values is a select of values both computed),
 * so that the compiler vectorises them. The value not chosen may have divided
 * by zero: the kernel raises floating-point exception flags that the chosen
 * values do not explain (as libmvec does), and a program must not run it with
 * floating-point traps enabled (docs/numerics.md). DeLaurier's model calls its
 * scalar friction law inside its loop, which therefore stays scalar.
 *
 * This file is compiled twice: as it is (functions named *_generic) and, on
 * x86-64, by strip_block_avx2.c with -mavx2 (functions *_avx2, four strips
 * per instruction); mst.c chooses at run time. Both are compiled without FMA
 * contraction and evaluate every expression in the same order, so they give
 * the same bits: IEEE addition, multiplication, division and square root are
 * correctly rounded whether done one or four at a time. Sums over strips stay
 * in strip order (the caller's scalar loops), as the compiler does not
 * reassociate them. */
#include <math.h>

#include "aero/aero_internal.h"
#include "numeric/vmath.h"

/* each operation rounded on its own (also -ffp-contract=off in CMakeLists.txt) */
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

#ifndef LFI_AERO_BLK_SUFFIX
#define LFI_AERO_BLK_SUFFIX _generic
#endif
#define LFI_AERO_CAT2(a, b) a##b
#define LFI_AERO_CAT(a, b) LFI_AERO_CAT2(a, b)
#define LFI_AERO_FN(name) LFI_AERO_CAT(name, LFI_AERO_BLK_SUFFIX)

/* Turbulent flat-plate friction coefficient (Hoerner), floored in Re. */
static double friction_cdf(const lfi_aero_consts *k, double re)
{
    if (k->cdf_coef == 0) {
        return 0;
    }
    if (!(re > k->re_min)) {
        re = k->re_min;
    }
    /* coef / log10(Re)^e, written with exp and log (cheaper than pow and log10) */
    return k->cdf_coef * exp(-k->cdf_exp * log(log(re) * (1 / LFI_AERO_LN10)));
}

/* The strips' force terms before blending (spec 1.7, 1.8, 1.10), by strip. */
typedef struct parts {
    double q[LFI_AERO_BLOCK];                        /* dynamic pressure times strip area, N */
    double dNc[LFI_AERO_BLOCK], dNa[LFI_AERO_BLOCK]; /* attached normal forces */
    double dTs[LFI_AERO_BLOCK], dDc[LFI_AERO_BLOCK]; /* attached chordwise forces */
    double dNa_s[LFI_AERO_BLOCK];                    /* separated flow: apparent mass */
    const double *dDf;                               /* friction drag */
    const double *dNc_s;                             /* separated flow: normal force */
} parts;

/* Moments and input power (spec 1.12), then the attached/separated blend with attached
 * fractions X (0 or 1 in DeLaurier's model). */
static void finish(const lfi_aero_consts *k, const lfi_aero_blk *restrict b,
                   const double *restrict thdd, const parts *restrict p, const double *restrict Xv,
                   lfi_aero_blk_out *restrict o)
{
    const int n = b->n;
    const double rho = k->rho, dy = b->dy;
    for (int i = 0; i < n; i++) {
        const double c = b->c[i], thd = b->thetadot[i], hd = b->hdot[i], X = Xv[i];
        const double cd = b->cd[i], sd = b->sd[i];
        const double q = p->q[i], dNc = p->dNc[i], dNa = p->dNa[i], dTs = p->dTs[i];
        const double dDc = p->dDc[i], dDf = p->dDf[i], dNc_s = p->dNc_s[i], dNa_s = p->dNa_s[i];
        const double dMac = k->cmac * q * c;
        const double dMa = -(rho * LFI_AERO_PI * c * c * c * thd * b->U[i] / 16 +
                             rho * LFI_AERO_PI * c * c * c * c * thdd[i] / 128) *
                           dy;
        const double dFx = dTs - dDc - dDf, dN = dNc + dNa;
        const double P_a = dFx * hd * sd + dN * (hd * cd + 0.25 * c * thd) +
                           dNa * (0.25 * c * thd) - (dMac + dMa) * thd;
        const double P_s = (dNc_s + dNa_s) * (hd * cd + 0.5 * c * thd);
        const double Y = 1 - X;
        const double cNc = X * dNc + Y * dNc_s, cNa = X * dNa + Y * dNa_s;
        o->comp[LF_STRIP_DNC][i] = cNc;
        o->comp[LF_STRIP_DNA][i] = cNa;
        o->comp[LF_STRIP_DTS][i] = X * dTs;
        o->comp[LF_STRIP_DDC][i] = X * dDc;
        o->comp[LF_STRIP_DDF][i] = X * dDf;
        o->comp[LF_STRIP_DN][i] = cNc + cNa;
        o->comp[LF_STRIP_DL][i] = 0;
        o->comp[LF_STRIP_DT][i] = 0;
        o->dfx[i] = X * dFx;
        o->n_qc[i] = X * dNc;                       /* attached circulatory force at c/4 */
        o->n_hc[i] = X * dNa + Y * (dNc_s + dNa_s); /* apparent mass, separated flow: c/2 */
        o->couple[i] = X * (dMac + dMa);
        o->power[i] = X * P_a + Y * P_s;
        o->X[i] = X;
    }
}

/* DeLaurier's MST, spec section 1, term by term (its friction law is scalar: not
 * vectorised). */
static void post_delaurier(const lfi_aero_consts *k, const lfi_aero_blk *restrict b,
                           const double *restrict thddv, lfi_aero_blk_out *restrict o)
{
    parts p;
    double dDf[LFI_AERO_BLOCK], dNc_s[LFI_AERO_BLOCK], X[LFI_AERO_BLOCK];
    const double rho = k->rho, dy = b->dy;
    for (int i = 0; i < b->n; i++) {
        const double U = b->U[i], th = b->theta[i], thd = b->thetadot[i], thdd = thddv[i];
        const double thb = b->theta_bar[i], hd = b->hdot[i], hdd = b->hddot[i], c = b->c[i];
        const double cd = b->cd[i], sd = b->sd[i];
        /* 1.3 relative angle of attack at 3/4 chord (dynamic part) and its rate */
        double alpha = (hd * cd + 0.75 * c * thd + U * (th - thb)) / U;
        double alphadot = (hdd * cd - hd * thd * sd + 0.75 * c * thdd + U * thd) / U;
        /* 1.4 modified Theodorsen function, G'/k in closed form */
        double kk = c * b->omega[i] / (2 * U);
        double den = kk * kk + k->c2 * k->c2;
        double Fp = 1 - k->c1 * kk * kk / den;
        double Gk = -k->c1 * k->c2 / den;
        /* 1.5 downwash and the lagged flow angle */
        double w0U = 2 * (k->alpha0 + thb) / (2 + k->ar);
        double alphap = k->arfac * (Fp * alpha + (c / (2 * U)) * Gk * alphadot) - w0U;
        /* 1.6 relative velocities */
        double Vx = U * b->ct[i] - hd * sd;
        double Vq = U * (alphap + thb) - 0.5 * c * thd;
        double V = sqrt(Vx * Vx + Vq * Vq);
        double Vn = hd * cd + 0.5 * c * thd + U * b->st[i];
        double Vhat = sqrt(Vx * Vx + Vn * Vn);
        /* 1.7 attached normal force */
        double q = 0.5 * rho * U * V * c * dy;
        double ae = alphap + k->alpha0 + thb;
        double v2dot = U * alphadot - 0.25 * c * thdd;
        p.q[i] = q;
        p.dNc[i] = 2 * LFI_AERO_PI * ae * q;
        p.dNa[i] = rho * LFI_AERO_PI * c * c / 4 * v2dot * dy;
        /* 1.8 chordwise forces */
        double as = alphap + thb - 0.25 * c * thd / U;
        p.dTs[i] = k->eta_s * 2 * LFI_AERO_PI * as * as * q;
        p.dDc[i] = -2 * LFI_AERO_PI * k->alpha0 * (alphap + thb) * q;
        double Cdf = friction_cdf(k, U * c / k->nu);
        dDf[i] = Cdf * 0.5 * rho * Vx * Vx * c * dy;
        /* 1.9 stall criterion */
        double ale = alphap + thb - 0.75 * c * thd / U;
        X[i] = (ale >= k->smin && ale <= k->smax) ? 1.0 : 0.0;
        /* 1.10 separated flow */
        dNc_s[i] = k->cd_cf * 0.5 * rho * Vhat * Vn * c * dy;
        p.dNa_s[i] = k->sep_am * p.dNa[i];
        o->X0[i] = X[i];
        o->rate[i] = 0;
        o->alpha_le[i] = ale;
        o->alpha_eff[i] = ae;
    }
    p.dDf = dDf;
    p.dNc_s = dNc_s;
    /* 1.12 moments and power, blend */
    finish(k, b, thddv, &p, X, o);
}

/* The extension (spec 2.3-2.4), first part: everything that does not depend on the
 * chord's pitch acceleration (exact relative flow at 3/4 chord and its rates, the C'(k)
 * lag, the dynamic flow angle, the friction, the separated-flow normal force, the
 * separation state). */
void LFI_AERO_FN(lfi_aero_blk_pre)(const lfi_aero_consts *k, lfi_aero_blk *restrict b,
                                   const double *restrict Xin)
{
    const int n = b->n;
    const double rho = k->rho, dy = b->dy;
    double ya[LFI_AERO_BLOCK], xa[LFI_AERO_BLOCK], re[LFI_AERO_BLOCK], ang[LFI_AERO_BLOCK],
        l[LFI_AERO_BLOCK];
    if (n <= 0) {
        /* (also tells the compiler that the loops fill the array functions' inputs:
         * -Wmaybe-uninitialized at -O1 otherwise) */
        return;
    }
    for (int i = 0; i < n; i++) {
        const double U = b->U[i], thd = b->thetadot[i], hd = b->hdot[i], hdd = b->hddot[i];
        const double phd = b->phidot[i], c = b->c[i];
        const double cd = b->cd[i], sd = b->sd[i], ct = b->ct[i], st = b->st[i];
        /* exact velocity of the air relative to the strip: tangential (toward the LE) and
         * normal at 3/4 chord, and their rates (U constant); the pitch-acceleration term
         * of the normal rate is added in the second part */
        double Vt = U * ct - hd * sd;
        double Vn3 = U * st + hd * cd + 0.75 * c * thd;
        b->Vtd[i] = -U * st * thd - hdd * sd - hd * cd * phd;
        b->Vn3d0[i] = U * ct * thd + hdd * cd - hd * sd * phd;
        b->Vt[i] = Vt;
        b->Vn3[i] = Vn3;
        double V3s = Vt * Vt + Vn3 * Vn3, V3 = sqrt(V3s);
        b->V3s[i] = V3s;
        b->V3[i] = V3;
        ya[i] = Vn3;
        xa[i] = Vt;
        /* C'(k) lag of the dynamic part, as F' and G'/omega written without 1/U */
        double cw = c * b->omega[i], c2u = 2 * k->c2 * U;
        double den = cw * cw + c2u * c2u;
        double fp = 1 - k->c1 * cw * cw / den;
        double kg = -2 * k->c1 * k->c2 * c * U / den; /* G'(k)/omega, s */
        b->Fp[i] = den > 0 ? fp : 1;
        b->KG[i] = den > 0 ? kg : 0;
        double r = V3 * c / k->nu;
        re[i] = r > k->re_min ? r : k->re_min;
        /* separated flow: normal force from the flow at 1/2 chord */
        double Vn2 = U * st + hd * cd + 0.5 * c * thd;
        double Vhat = sqrt(Vt * Vt + Vn2 * Vn2);
        double sq = fabs(Vn2) / Vhat;
        double sn = Vhat > 0 ? sq : 0;
        double fin = k->cd90 * 0.5 * rho * Vhat * Vn2 / (k->ds_a + k->ds_b * sn) * c * dy;
        double inf = k->cd_cf * 0.5 * rho * Vhat * Vn2 * c * dy;
        b->dNc_s[i] = k->finite_ar ? fin : inf;
        /* separation state */
        double rate = V3 / (k->tau1 * c);
        b->rate[i] = k->nstate ? rate : 0;
    }
    b->has_state = k->nstate && Xin;
    if (b->has_state) {
        for (int i = 0; i < n; i++) {
            const double x = Xin[i];
            b->Xraw[i] = x;
            b->X[i] = x < 0 ? 0 : (x > 1 ? 1 : x);
        }
    } else {
        for (int i = 0; i < n; i++) {
            b->Xraw[i] = b->X[i] = 1;
        }
    }
    lfi_num_vatan2(n, ya, xa, ang);
    for (int i = 0; i < n; i++) {
        b->adyn[i] = ang[i] - b->theta_bar[i];
    }
    for (int i = 0; i < n; i++) {
        const double a = b->adyn[i];
        if (a > LFI_AERO_PI || a <= -LFI_AERO_PI) { /* rare: not in the vectorised loop */
            b->adyn[i] = lfi_aero_wrap_pi(a);
        }
    }
    /* turbulent flat-plate friction (Hoerner): coef / log10(Re)^e = coef exp(-e log(log(Re) /
     * ln 10)) */
    if (k->cdf_coef != 0) {
        lfi_num_vlog(n, re, l);
        for (int i = 0; i < n; i++) {
            l[i] = l[i] * (1 / LFI_AERO_LN10);
        }
        lfi_num_vlog(n, l, l);
        for (int i = 0; i < n; i++) {
            l[i] = -k->cdf_exp * l[i];
        }
        lfi_num_vexp(n, l, l);
        for (int i = 0; i < n; i++) {
            const double Vt = b->Vt[i];
            b->dDf[i] = k->cdf_coef * l[i] * 0.5 * k->rho * Vt * fabs(Vt) * b->c[i] * dy;
        }
    } else {
        /* (a zero coefficient times the same factors, as the scalar code had: the sign of
         * zero and a NaN carry over) */
        for (int i = 0; i < n; i++) {
            const double Vt = b->Vt[i];
            b->dDf[i] = 0 * 0.5 * k->rho * Vt * fabs(Vt) * b->c[i] * dy;
        }
    }
}

/* The extension, second part, at the chords' pitch accelerations thdd[i]. */
static void post_ext(const lfi_aero_consts *k, const lfi_aero_blk *restrict b,
                     const double *restrict thdd, lfi_aero_blk_out *restrict o)
{
    const int n = b->n;
    const double rho = k->rho, dy = b->dy;
    parts p;
    double agd[LFI_AERO_BLOCK], ae[LFI_AERO_BLOCK], a[LFI_AERO_BLOCK], sv[LFI_AERO_BLOCK],
        cv[LFI_AERO_BLOCK];
    double ya[LFI_AERO_BLOCK], xa[LFI_AERO_BLOCK], X[LFI_AERO_BLOCK];
    if (n <= 0) {
        return; /* as in lfi_aero_blk_pre */
    }
    for (int i = 0; i < n; i++) {
        const double c = b->c[i], V3s = b->V3s[i];
        double Vn3d = b->Vn3d0[i] + 0.75 * c * thdd[i];
        double g = (b->Vt[i] * Vn3d - b->Vn3[i] * b->Vtd[i]) / V3s;
        agd[i] = V3s > 0 ? g : 0;
        double alag = b->Fp[i] * b->adyn[i] + b->KG[i] * agd[i];
        ae[i] = k->arfac * (alag + b->theta_bar[i] + k->alpha0); /* alpha' + alpha0 + theta_bar */
        a[i] = ae[i] - k->alpha0;                                /* alpha' + theta_bar */
    }
    lfi_num_vsin(n, a, sv);
    lfi_num_vcos(n, a, cv);
    for (int i = 0; i < n; i++) {
        const double c = b->c[i], thd = b->thetadot[i], V3 = b->V3[i];
        const double sa3 = sv[i], ca3 = cv[i];
        double sae = sa3 * k->cos_alpha0 + ca3 * k->sin_alpha0; /* sin(ae) */
        /* lagged flow at 3/4 chord as a vector; the 1/4-chord speed */
        double T3 = V3 * ca3, W3 = V3 * sa3;
        double Wq = W3 - 0.5 * c * thd;
        double V = sqrt(T3 * T3 + Wq * Wq);
        double q = 0.5 * rho * V3 * V * c * dy;
        p.q[i] = q;
        /* attached forces */
        p.dNc[i] = 2 * LFI_AERO_PI * sae * q;
        double v2dot = b->Vn3d0[i] + 0.5 * c * thdd[i];
        double dNa = rho * LFI_AERO_PI * c * c / 4 * v2dot * dy;
        p.dNa[i] = dNa;
        p.dNa_s[i] = k->sep_am * dNa;
        /* leading-edge suction: sin^2 of the 1/2-chord flow angle atan2(Ws, T3) (the
         * 3/4-chord flow shifted by c/4 * thetadot) */
        double Ws = W3 - 0.25 * c * thd, r2 = Ws * Ws + T3 * T3;
        double s2 = Ws * Ws / r2;
        double sas2 = r2 > 0 ? s2 : 0;
        p.dTs[i] = k->eta_s * 2 * LFI_AERO_PI * sas2 * q;
        p.dDc[i] = -2 * LFI_AERO_PI * k->alpha0 * sa3 * q;
        ya[i] = W3 - 0.75 * c * thd;
        xa[i] = T3;
    }
    lfi_num_vatan2(n, ya, xa, a);
    const int lag = k->tau2 > 0;
    for (int i = 0; i < n; i++) {
        const double c = b->c[i], V3 = b->V3[i], ale = a[i];
        /* separation state: static curve of the rate-lagged LE angle */
        double lg = k->tau2 * c / V3 * agd[i];
        lg = fabs(lg) <= LFI_AERO_PI ? lg : (lg > 0 ? LFI_AERO_PI : -LFI_AERO_PI);
        double lagc = lag && V3 > 0 ? lg : 0;
        double X0 = lfi_aero_sep_curve(ale - lagc, k->smin, k->smax, k->width);
        X[i] = b->has_state ? b->X[i] : X0;
        o->X0[i] = X0;
        o->rate[i] = b->rate[i];
        o->alpha_le[i] = ale;
        o->alpha_eff[i] = ae[i];
    }
    p.dDf = b->dDf;
    p.dNc_s = b->dNc_s;
    finish(k, b, thdd, &p, X, o);
}

void LFI_AERO_FN(lfi_aero_blk_post)(const lfi_aero_consts *k, const lfi_aero_blk *restrict b,
                                    const double *restrict thdd, lfi_aero_blk_out *restrict o)
{
    if (k->ext) {
        post_ext(k, b, thdd, o);
    } else {
        post_delaurier(k, b, thdd, o);
    }
}

void LFI_AERO_FN(lfi_aero_blk_wing)(const lfi_aero_consts *k, const lfi_aero_blk_frame *f,
                                    const lfi_aero_blk *restrict b, const double *restrict y,
                                    lfi_aero_blk_out *restrict o)
{
    const double cb = f->cb, sb = f->sb, ctha = f->ctha, stha = f->stha, xf = f->axis_chord_frac;
    for (int i = 0; i < b->n; i++) {
        const double yi = y[i], c = b->c[i];
        /* strip force in the flapping-axis frame (right wing): n = (-sin phi, -cos phi sin
         * b, -cos phi cos b), t = (cos phi, -sin phi sin b, -sin phi cos b) */
        const double cp = b->cd[i], sp = b->sd[i];
        const double N = o->comp[LF_STRIP_DN][i], Fc = o->dfx[i];
        const double fxs = -N * sp + Fc * cp, fzs = -cb * (N * cp + Fc * sp);
        /* pitching moment about the hinge: forces at c/4 (attached circulation), c/2
         * (apparent mass, separated flow) and the LE (chordwise), plus the couple */
        const double xle = xf * c, zle = -yi * sb;
        const double nx = -sp, nz = -cp * cb, tx = cp, tz = -sp * cb;
        const double x1 = 0.25 * c, x2 = 0.5 * c, n1 = o->n_qc[i], n2 = o->n_hc[i];
        double m = 0;
        m += (zle - x1 * tz) * (n1 * nx) - (xle - x1 * tx) * (n1 * nz);
        m += (zle - x2 * tz) * (n2 * nx) - (xle - x2 * tx) * (n2 * nz);
        m += zle * (Fc * tx) - xle * (Fc * tz);
        m += o->couple[i] * cb;
        o->m[i] = m;
        o->mr[i] = yi * (N * cp + Fc * sp);
        o->fxs[i] = fxs;
        o->fzs[i] = fzs;
        /* wind-axis contributions (off mode, spec 1.11: relative to U; cos(beta) on lift
         * only) */
        const double ct = b->ct[i], st = b->st[i];
        const double dTe = fxs * ctha + fzs * stha, dLe = fxs * stha - fzs * ctha;
        const double dTd = Fc * ct - N * st, dLd = cb * (N * ct + Fc * st);
        o->comp[LF_STRIP_DL][i] = k->ext ? dLe : dLd;
        o->comp[LF_STRIP_DT][i] = k->ext ? dTe : dTd;
    }
}
