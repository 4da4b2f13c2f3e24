/* SPDX-License-Identifier: MIT */
/* Beddoes-Leishman dynamic stall per strip (mst.dynamic_stall = beddoes_leishman):
 * the continuous, incompressible state-space form of spec aero-uvlm-dynstall.md
 * section 3 (the structure of OpenFAST UnsteadyAero's 5-state model and of
 * Hansen-Gaunaa-Madsen, with the original model's leading-edge vortex), on the
 * extension's exact relative flow (strip_block.c, lfi_aero_blk_pre). Five
 * states per strip, every rate written as lambda (target - state) / T with
 * lambda = 2 V / c, so the right-hand side is finite at V = 0 (the states
 * freeze there). docs/aero.md "Beddoes-Leishman" writes out the equations.
 *
 *   x4 = f''  separation point (1 attached, 0 separated), lagged by T_f
 *   x1        the finite-span C'(k) lag (B4): alpha_E = AR/(AR+2) ((1 - C1) a + x1)
 *   x3 = Cn'  the lagged ("leading-edge pressure") normal force, lag T_p
 *   x5 = Cnv  the leading-edge vortex lift, fed while the vortex is on, decaying with T_v
 *   tau_v     the vortex clock in semichords (runs while on and settles at T_VL + 1,
 *             relaxes to 0 when off)
 *
 * Scalar code (not vectorised): the option costs about twice the extension. */
#include <math.h>

#include "aero/aero_internal.h"

void lfi_aero_bl_consts(lfi_aero_consts *k, const lf_mst_def *mst)
{
    k->bl = mst->dynamic_stall == LF_DYNSTALL_BL;
    if (k->bl) {
        k->nstate = 1; /* the states are always integrated */
    }
    k->bl_tp = mst->bl_tp;
    k->bl_tf = mst->bl_tf;
    k->bl_tv = mst->bl_tv;
    k->bl_tvl = mst->bl_tvl;
    k->bl_cn1 = mst->bl_cn1;
    k->bl_cn2 = mst->bl_cn2;
    k->bl_alpha1 = mst->bl_alpha1_rad;
    k->bl_s1 = mst->bl_s1_rad;
    k->bl_s2 = mst->bl_s2_rad;
    k->bl_xcp = mst->bl_xcp;
    k->bl_w = mst->bl_onset_width;
}

lf_status lfi_aero_bl_validate(const lf_wing_def *wd, const lf_mst_def *mst, lf_error *err)
{
    if (wd->strips > LF_BL_MAX_STRIPS) {
        return lf_error_set(err, LF_EINVAL,
                            "wing.strips = %d with mst.dynamic_stall = beddoes_leishman: at most "
                            "%d strips (its 5 states per strip must fit the trim's state vector)",
                            wd->strips, LF_BL_MAX_STRIPS);
    }
    const struct {
        const char *name;
        double v, lo, hi;
    } r[] = {{"mst.bl_tp (semichords)", mst->bl_tp, 0, 100},
             {"mst.bl_tf (semichords)", mst->bl_tf, 0, 100},
             {"mst.bl_tv (semichords)", mst->bl_tv, 0, 100},
             {"mst.bl_tvl (semichords)", mst->bl_tvl, 0, 100},
             {"mst.bl_cn1", mst->bl_cn1, 0, 10},
             {"mst.bl_cn2", mst->bl_cn2, 0, 10},
             {"mst.bl_alpha1_rad (rad)", mst->bl_alpha1_rad, 0, LFI_AERO_PI / 2},
             {"mst.bl_s1_rad (rad)", mst->bl_s1_rad, 0, 1},
             {"mst.bl_s2_rad (rad)", mst->bl_s2_rad, 0, 1},
             {"mst.bl_onset_width", mst->bl_onset_width, 0, 1}};
    for (size_t j = 0; j < sizeof r / sizeof r[0]; j++) {
        if (!(r[j].v > r[j].lo && r[j].v <= r[j].hi)) {
            return lf_error_set(err, LF_EINVAL, "%s = %g must be in (%g, %g]", r[j].name, r[j].v,
                                r[j].lo, r[j].hi);
        }
    }
    if (!(mst->bl_xcp >= 0 && mst->bl_xcp <= 1)) {
        return lf_error_set(err, LF_EINVAL, "mst.bl_xcp = %g must be in [0, 1] (chords)",
                            mst->bl_xcp);
    }
    return LF_OK;
}

double lfi_aero_bl_fst(const lfi_aero_consts *k, double a)
{
    /* OpenFAST Get_f ("Eqn 1.33"): f = 0.7 at |a| = alpha1, exponential on each side; below
     * alpha1 rescaled so that f = 1 at a = 0 (the raw form, 1 - 0.3 exp((|a| - alpha1)/S1),
     * gives 0.9945 there at the defaults and would take 0.5 % of the attached lift) */
    const double x = fabs(a);
    if (x <= k->bl_alpha1) {
        const double e0 = exp(-k->bl_alpha1 / k->bl_s1);
        return 1 - 0.3 * (exp((x - k->bl_alpha1) / k->bl_s1) - e0) / (1 - e0);
    }
    return 0.04 + 0.66 * exp((k->bl_alpha1 - x) / k->bl_s2);
}

/* 1 / (1 + e^-z), without overflow to NaN */
static double logistic(double z)
{
    return z >= 0 ? 1 / (1 + exp(-z)) : exp(z) / (1 + exp(z));
}

void lfi_aero_bl_load(lfi_aero_blk *blk, const double *x, int n, int b)
{
    for (int s = 0; s < LF_BL_STATES_PER_STRIP - 1; s++) {
        for (int j = 0; j < blk->n; j++) {
            blk->bl_x[s][j] = x ? x[(size_t)(s + 1) * (size_t)n + (size_t)(b + j)] : 0;
        }
    }
}

void lfi_aero_bl_store(const lfi_aero_blk *blk, const lfi_aero_blk_out *o, double *xdot, int n,
                       int b)
{
    for (int s = 0; s < LF_BL_STATES_PER_STRIP - 1; s++) {
        for (int j = 0; j < blk->n; j++) {
            xdot[(size_t)(s + 1) * (size_t)n + (size_t)(b + j)] =
                blk->has_state ? o->bl_xd[s][j] : 0;
        }
    }
}

void lfi_aero_bl_init(int n, double *x)
{
    for (int i = 0; i < n; i++) {
        x[i] = 1; /* f'' attached */
    }
    for (int i = n; i < LF_BL_STATES_PER_STRIP * n; i++) {
        x[i] = 0;
    }
}

void lfi_aero_bl_post(const lfi_aero_consts *k, const lfi_aero_blk *restrict b,
                      const double *restrict thdd, lfi_aero_blk_out *restrict o)
{
    const double rho = k->rho, dy = b->dy, two_pi = 2 * LFI_AERO_PI;
    for (int i = 0; i < b->n; i++) {
        const double c = b->c[i], thd = b->thetadot[i], V3 = b->V3[i], V3s = b->V3s[i];
        const double hd = b->hdot[i], cd = b->cd[i], sd = b->sd[i];
        /* the 3/4-chord flow angle from zero lift and its rate (as the extension) */
        const double Vn3d = b->Vn3d0[i] + 0.75 * c * thdd[i];
        const double agd = V3s > 0 ? (b->Vt[i] * Vn3d - b->Vn3[i] * b->Vtd[i]) / V3s : 0;
        const double atot = atan2(b->Vn3[i], b->Vt[i]) + k->alpha0;
        const double lam = 2 * V3 / c; /* 1/s: one semichord travelled per 1/lam */
        double x1, x3, x5, tv, f, x4;
        const int st = b->has_state;
        if (st) {
            x4 = b->Xraw[i];
            f = b->X[i]; /* clamped to [0, 1] */
            x1 = b->bl_x[0][i];
            x3 = b->bl_x[1][i];
            x5 = b->bl_x[2][i];
            tv = b->bl_x[3][i];
        } else { /* quasi-static: every lag at its steady value, no vortex */
            x1 = k->c1 * atot;
            const double ae = k->arfac * ((1 - k->c1) * atot + x1);
            x3 = two_pi * sin(ae);
            f = x4 = lfi_aero_bl_fst(k, x3 / two_pi);
            x5 = 0;
            tv = 0;
        }
        /* (B4) the finite-span shed-wake lag; (B5) circulatory normal force; (B6) its lag */
        const double x1d = lam * k->c2 * (k->c1 * atot - x1);
        const double aE = k->arfac * ((1 - k->c1) * atot + x1);
        const double aEd = k->arfac * ((1 - k->c1) * agd + x1d);
        const double Cnc = two_pi * sin(aE), Cncd = two_pi * cos(aE) * aEd;
        const double x3d = lam * (Cnc - x3) / k->bl_tp;
        /* (B7), (B8) separation point from the lagged pressure */
        const double fst = lfi_aero_bl_fst(k, x3 / two_pi);
        const double x4d = lam * (fst - x4) / k->bl_tf;
        const double fd = (x4 > 0 && x4 < 1) ? x4d : 0;
        /* (B10), (B11) the vortex: fed by the lift deficit of the separated flow while on */
        const double sf = sqrt(f);
        const double KN = 0.25 * (1 + sf) * (1 + sf);
        const double KNd = (1 + sf) / (4 * sqrt(f > 1e-4 ? f : 1e-4)) * fd;
        const double Cvd = Cncd * (1 - KN) - Cnc * KNd;
        const double on =
            logistic((x3 - k->bl_cn1) / k->bl_w) + logistic((-x3 - k->bl_cn2) / k->bl_w);
        const double Sv = on * (1 - lfi_aero_smoothstep(tv - k->bl_tvl));
        const double x5d = Sv * Cvd - lam * x5 / k->bl_tv;
        /* the clock runs at one semichord per semichord until T_VL, then settles at T_VL + 1
         * (so that a vortex that stays on gives a periodic state), and relaxes to 0 with T_v
         * when off (re-arming) */
        const double run = k->bl_tvl + 1 - tv;
        const double tvd =
            lam * (on * (run < 0 ? 0 : (run > 1 ? 1 : run)) - (1 - on) * tv / k->bl_tv);
        const double tc = tv < 0 ? 0 : (tv > k->bl_tvl ? k->bl_tvl : tv);
        const double Cmv = -k->bl_xcp * (1 - cos(LFI_AERO_PI * tc / k->bl_tvl)) * x5;
        /* dynamic pressure from the lagged flow, as the extension */
        const double a = aE - k->alpha0, ca = cos(a), sa = sin(a);
        const double T3 = V3 * ca, W3 = V3 * sa, Wq = W3 - 0.5 * c * thd;
        const double q = 0.5 * rho * V3 * sqrt(T3 * T3 + Wq * Wq) * c * dy;
        const double dNc = two_pi * sin(aE) * q;
        const double dNa = rho * LFI_AERO_PI * c * c / 4 * (b->Vn3d0[i] + 0.5 * c * thdd[i]) * dy;
        const double dNa_s = k->sep_am * dNa, dNc_s = b->dNc_s[i], dDf = b->dDf[i];
        const double Ws = W3 - 0.25 * c * thd, r2 = Ws * Ws + T3 * T3;
        const double dTs = k->eta_s * two_pi * (r2 > 0 ? Ws * Ws / r2 : 0) * q;
        const double dDc = -two_pi * k->alpha0 * sa * q;
        const double dMac = k->cmac * q * c;
        const double dMa = -(rho * LFI_AERO_PI * c * c * c * thd * b->U[i] / 16 +
                             rho * LFI_AERO_PI * c * c * c * c * thdd[i] / 128) *
                           dy;
        /* (B9), (B12)-(B14): attached share f, separated share (the extension's finite-AR
         * cross-flow force), vortex lift at c/4 with its moving centre of pressure as a
         * couple; Kirchhoff's sqrt(f) on the suction */
        const double Y = 1 - f;
        const double Nv = x5 * q;
        const double cNc = f * dNc + Y * dNc_s + Nv, cNa = f * dNa + Y * dNa_s;
        const double dfx = sf * dTs - f * dDc - f * dDf;
        const double nq = f * dNc + Nv, nh = f * dNa + Y * (dNc_s + dNa_s);
        const double cpl = f * (dMac + dMa) + Cmv * q * c;
        o->comp[LF_STRIP_DNC][i] = cNc;
        o->comp[LF_STRIP_DNA][i] = cNa;
        o->comp[LF_STRIP_DTS][i] = sf * dTs;
        o->comp[LF_STRIP_DDC][i] = f * dDc;
        o->comp[LF_STRIP_DDF][i] = f * dDf;
        o->comp[LF_STRIP_DN][i] = cNc + cNa;
        o->comp[LF_STRIP_DL][i] = 0;
        o->comp[LF_STRIP_DT][i] = 0;
        o->dfx[i] = dfx;
        o->n_qc[i] = nq;
        o->n_hc[i] = nh;
        o->couple[i] = cpl;
        o->power[i] = dfx * hd * sd + nq * (hd * cd + 0.25 * c * thd) +
                      nh * (hd * cd + 0.5 * c * thd) - cpl * thd;
        o->X[i] = f;
        o->X0[i] = fst;
        o->rate[i] = st ? lam / k->bl_tf : 0; /* x4d = (X0 - x4) rate */
        o->alpha_le[i] = atan2(W3 - 0.75 * c * thd, T3);
        o->alpha_eff[i] = aE;
        o->bl_xd[0][i] = st ? x1d : 0;
        o->bl_xd[1][i] = st ? x3d : 0;
        o->bl_xd[2][i] = st ? x5d : 0;
        o->bl_xd[3][i] = st ? tvd : 0;
    }
}

void lfi_aero_bl_strip_eval(const lfi_aero_consts *k, double c, double dy, const lfi_aero_kin *s,
                            const double *x, lfi_aero_strip *o, double *xdot)
{
    const lfi_aero_trig tr = {cos(s->theta), sin(s->theta), cos(s->theta - s->theta_a),
                              sin(s->theta - s->theta_a)};
    lfi_aero_blk blk;
    lfi_aero_blk_out bo;
    const double thdd = s->thetaddot;
    blk.n = 1;
    blk.dy = dy;
    lfi_aero_blk_set(&blk, 0, c, s, &tr);
    lfi_aero_blk_pre(k, &blk, x);
    lfi_aero_bl_load(&blk, x, 1, 0);
    lfi_aero_blk_post(k, &blk, &thdd, &bo);
    lfi_aero_blk_get(&bo, 0, o);
    if (xdot) {
        xdot[0] = blk.has_state ? (bo.X0[0] - blk.Xraw[0]) * bo.rate[0] : 0;
        lfi_aero_bl_store(&blk, &bo, xdot, 1, 0);
    }
}
