/* SPDX-License-Identifier: MIT */
/* Kinematic inversion: the same chain with any link fixed and an adjacent
 * link as input, mapped back to the original link numbers and directions. */
#include <math.h>
#include <string.h>

#include "leapflap/linkage.h"
#include "linkage/linkage_internal.h"

/* Joints are numbered j_k = joint between link k and link k+1 (cyclic):
 * j1 = O2, j2 = A, j3 = B, j4 = O4. Link k runs from start_joint[k] to
 * end_joint[k] in Norton's directions (1: O2->O4, 2: O2->A, 3: A->B, 4: O4->B);
 * the same pattern holds for the roles of the inverted chain. */
static const int start_joint[5] = {0, 1, 1, 2, 4};

static int cyc(int k) /* into 1..4 */
{
    return ((k - 1) % 4 + 4) % 4 + 1;
}

lf_status lf_fourbar_invert(const lf_fourbar *fb, int fixed, int input, lf_fourbar_inv *inv,
                            lf_error *err)
{
    lf_status s = lf_fourbar_check(fb, err);
    if (s != LF_OK) {
        return s;
    }
    if (fixed < LF_GROUND || fixed > LF_ROCKER || input < LF_GROUND || input > LF_ROCKER) {
        return lf_error_set(err, LF_EINVAL,
                            "four-bar inversion: fixed link = %d, input link = %d: both must be "
                            "1 (ground), 2 (crank), 3 (coupler) or 4 (rocker)",
                            fixed, input);
    }
    int fwd = input == cyc(fixed + 1), rev = input == cyc(fixed - 1);
    if (!fwd && !rev) {
        return lf_error_set(err, LF_EINVAL,
                            "four-bar inversion: input link %d (%s) is not adjacent to the fixed "
                            "link %d (%s); the input must share a joint with the fixed link",
                            input, lfi_link_name(input), fixed, lfi_link_name(fixed));
    }
    memset(inv, 0, sizeof *inv);
    inv->fixed = fixed;
    inv->input = input;
    double L[5];
    for (int r = 1; r <= 4; r++) {
        int k = fwd ? cyc(fixed + r - 1) : cyc(fixed - (r - 1)); /* original link in role r */
        inv->role[k] = r;
        L[r] = lf_fourbar_length(fb, k);
    }
    inv->chain.ground_m = L[1];
    inv->chain.crank_m = L[2];
    inv->chain.coupler_m = L[3];
    inv->chain.rocker_m = L[4];
    for (int k = 1; k <= 4; k++) {
        /* chain index of original joint m: forward J'_r = j_{f-1+r}; reversed J'_r = j_{f-r} */
        int m = start_joint[k];
        int r = fwd ? cyc(m - fixed + 1) : cyc(fixed - m);
        inv->flip[k] = r != start_joint[inv->role[k]];
    }
    return LF_OK;
}

static lf_status check_link(int link, lf_error *err)
{
    if (link < LF_GROUND || link > LF_ROCKER) {
        return lf_error_set(err, LF_EINVAL, "four-bar inversion: link = %d: must be 1..4", link);
    }
    return LF_OK;
}

/* An inversion as lf_fourbar_invert builds it: fixed and input adjacent links in 1..4, every
 * role in 1..4 and every flip 0 or 1 (the role indexes the [5] arrays of a state). */
static lf_status check_inv(const lf_fourbar_inv *inv, lf_error *err)
{
    if (!inv) {
        return lf_error_set(err, LF_EINVAL, "four-bar inversion: no inversion given (NULL)");
    }
    if (inv->fixed < LF_GROUND || inv->fixed > LF_ROCKER || inv->input < LF_GROUND ||
        inv->input > LF_ROCKER ||
        (inv->input != cyc(inv->fixed + 1) && inv->input != cyc(inv->fixed - 1))) {
        return lf_error_set(err, LF_EINVAL,
                            "four-bar inversion: fixed link = %d, input link = %d: must be "
                            "adjacent links in 1..4 (build the inversion with lf_fourbar_invert)",
                            inv->fixed, inv->input);
    }
    for (int k = LF_GROUND; k <= LF_ROCKER; k++) {
        if (inv->role[k] < LF_GROUND || inv->role[k] > LF_ROCKER) {
            return lf_error_set(err, LF_EINVAL,
                                "four-bar inversion: role[%d] (%s) = %d: must be 1..4 (build the "
                                "inversion with lf_fourbar_invert)",
                                k, lfi_link_name(k), inv->role[k]);
        }
        if (inv->flip[k] != 0 && inv->flip[k] != 1) {
            return lf_error_set(err, LF_EINVAL,
                                "four-bar inversion: flip[%d] (%s) = %d: must be 0 or 1", k,
                                lfi_link_name(k), inv->flip[k]);
        }
    }
    return LF_OK;
}

lf_status lf_fourbar_inv_link(const lf_fourbar_inv *inv, const lf_fourbar_kin *kin, int link,
                              double *theta_rad, double *h, double *dh_per_rad, lf_error *err)
{
    lf_status s = check_link(link, err);
    if (s == LF_OK) {
        s = check_inv(inv, err);
    }
    if (s != LF_OK) {
        return s;
    }
    if (!kin) {
        return lf_error_set(err, LF_EINVAL, "four-bar inversion: no kinematic state given (NULL)");
    }
    int r = inv->role[link];
    if (!isfinite(kin->theta_rad[r]) || !isfinite(kin->h[r]) || !isfinite(kin->dh_per_rad[r])) {
        return lf_error_set(err, LF_EINVAL,
                            "four-bar inversion: kinematic state of chain link %d: theta = %g "
                            "rad, h = %g, h' = %g: must be finite",
                            r, kin->theta_rad[r], kin->h[r], kin->dh_per_rad[r]);
    }
    if (theta_rad) {
        *theta_rad = lfi_link_wrap_pi(kin->theta_rad[r] + (inv->flip[link] ? LFI_LINK_PI : 0.0));
    }
    if (h) {
        *h = kin->h[r];
    }
    if (dh_per_rad) {
        *dh_per_rad = kin->dh_per_rad[r];
    }
    return LF_OK;
}

lf_status lf_fourbar_inv_point(const lf_fourbar_inv *inv, const lf_fourbar_kin *kin, int link,
                               double p_m, double delta_rad, lf_point_kin *pt, lf_error *err)
{
    lf_status s = check_link(link, err);
    if (s == LF_OK) {
        s = check_inv(inv, err);
    }
    if (s != LF_OK) {
        return s;
    }
    int r = inv->role[link];
    if (inv->flip[link]) {
        /* measured from the role link's far joint, backwards: q = L - p e^{i delta}
         * from the role's base joint along the role's direction */
        double L = lf_fourbar_length(&inv->chain, r);
        double qx = L - p_m * cos(delta_rad), qy = -p_m * sin(delta_rad);
        p_m = hypot(qx, qy);
        delta_rad = atan2(qy, qx);
    }
    return lf_fourbar_link_point(&inv->chain, kin, r, p_m, delta_rad, pt, err);
}

lf_status lf_fourbar_inv_from_original(const lf_fourbar_inv *inv, const lf_fourbar_kin *orig,
                                       double *theta_in_rad, lf_branch *br, lf_error *err)
{
    lf_status s0 = check_inv(inv, err);
    if (s0 != LF_OK) {
        return s0;
    }
    if (!orig) {
        return lf_error_set(err, LF_EINVAL, "four-bar inversion: no configuration given (NULL)");
    }
    for (int k = LF_GROUND; k <= LF_ROCKER; k++) {
        if (!isfinite(orig->theta_rad[k])) {
            return lf_error_set(err, LF_EINVAL,
                                "four-bar inversion: original %s angle theta_rad[%d] = %g: must "
                                "be finite",
                                lfi_link_name(k), k, orig->theta_rad[k]);
        }
    }
    if (!isfinite(orig->ax_m) || !isfinite(orig->ay_m) || !isfinite(orig->bx_m) ||
        !isfinite(orig->by_m)) {
        return lf_error_set(err, LF_EINVAL,
                            "four-bar inversion: original joints A = (%g, %g), B = (%g, %g): "
                            "must be finite",
                            orig->ax_m, orig->ay_m, orig->bx_m, orig->by_m);
    }
    /* original joints j1..j4 in the original ground frame */
    double jx[5], jy[5];
    jx[1] = 0.0;
    jy[1] = 0.0;
    jx[2] = orig->ax_m;
    jy[2] = orig->ay_m;
    jx[3] = orig->bx_m;
    jy[3] = orig->by_m;
    /* O4 = j4 from A and B: |O4| is the ground length, recovered from the chain */
    double d = lf_fourbar_length(&inv->chain, inv->role[LF_GROUND]);
    jx[4] = d;
    jy[4] = 0.0;
    int fwd = inv->input == cyc(inv->fixed + 1);
    int J[5]; /* chain joint r is original joint J[r] */
    for (int r = 1; r <= 4; r++) {
        J[r] = fwd ? cyc(inv->fixed - 1 + r) : cyc(inv->fixed - r);
    }
    double ox = jx[J[1]], oy = jy[J[1]];
    double phi = atan2(jy[J[4]] - oy, jx[J[4]] - ox);
    double c = cos(phi), s = sin(phi);
#define TX(i) (c * (jx[i] - ox) + s * (jy[i] - oy))
#define TY(i) (-s * (jx[i] - ox) + c * (jy[i] - oy))
    double ax = TX(J[2]), ay = TY(J[2]), bx = TX(J[3]), by = TY(J[3]), o4x = TX(J[4]);
#undef TX
#undef TY
    double th = atan2(ay, ax);
    /* branch: open when B is left of A->O4' */
    double cr = (o4x - ax) * (by - ay) - (0.0 - ay) * (bx - ax);
    lf_branch b = cr >= 0.0 ? LF_BRANCH_OPEN : LF_BRANCH_CROSSED;
    /* confirm by re-analysis of the chain */
    lf_fourbar_kin k;
    lf_status st = lf_fourbar_position(&inv->chain, b, th, &k, err);
    if (st != LF_OK) {
        return st;
    }
    double scale =
        inv->chain.ground_m + inv->chain.crank_m + inv->chain.coupler_m + inv->chain.rocker_m;
    if (hypot(k.bx_m - bx, k.by_m - by) > 1e-6 * scale) {
        return lf_error_set(err, LF_EINVAL,
                            "four-bar inversion: the given configuration does not close with the "
                            "chain's link lengths (joint B off by %.3g)",
                            hypot(k.bx_m - bx, k.by_m - by));
    }
    *theta_in_rad = th;
    *br = b;
    return LF_OK;
}
