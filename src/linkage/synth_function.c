/* SPDX-License-Identifier: MIT */
/* Freudenstein function generation (spec §1): exact for three precision
 * pairs, linear least squares (SVD, src/numeric/linalg.h) for more; signed links kept until b^2
 * is formed, datum flips reported; Uicker-form conversion; Chebyshev spacing. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "leapflap/linkage.h"
#include "linkage/linkage_internal.h"
#include "numeric/linalg.h"

#define RAD2DEG (180.0 / LFI_LINK_PI)
#define LF_FGEN_MAX_POINTS 100000
/* K1 or K2 below this many units of cond * eps (relative to the solution's scale) is zero */
#define LF_FGEN_NOISE 1e3

lf_status lf_chebyshev_points(double xs, double xf, int n, double *x, lf_error *err)
{
    if (n < 1 || !isfinite(xs) || !isfinite(xf)) {
        return lf_error_set(err, LF_EINVAL,
                            "Chebyshev spacing: n = %d on [%g, %g]: need n >= 1 and a finite range",
                            n, xs, xf);
    }
    if (!isfinite(0.5 * (xs + xf)) || !isfinite(0.5 * (xf - xs))) {
        /* xs + xf or xf - xs overflows: the formula's midpoint or half width is not a double */
        return lf_error_set(err, LF_EINVAL,
                            "Chebyshev spacing: range [%g, %g]: the sum and difference of the "
                            "ends must be finite (|xs| + |xf| <= %g)",
                            xs, xf, DBL_MAX);
    }
    for (int j = 1; j <= n; j++) {
        x[j - 1] =
            0.5 * (xs + xf) - 0.5 * (xf - xs) * cos((2.0 * j - 1.0) * LFI_LINK_PI / (2.0 * n));
    }
    return LF_OK;
}

lf_status lf_fgen_uicker_lengths(double K1U, double K2U, double K3U, double ground_m, double *r2_m,
                                 double *r3_m, double *r4_m, lf_error *err)
{
    if (!isfinite(K1U) || !isfinite(K2U) || !isfinite(K3U) || K1U == 0.0 || K2U == 0.0 ||
        !(ground_m > 0.0) || !isfinite(ground_m)) {
        return lf_error_set(err, LF_EINVAL,
                            "Uicker lengths: K1U = %g, K2U = %g, K3U = %g, ground = %g: need "
                            "finite non-zero K1U, K2U and ground > 0",
                            K1U, K2U, K3U, ground_m);
    }
    double d = ground_m, r2 = d / K2U, r4 = d / K1U;
    double r3sq = 2.0 * r2 * r4 * K3U + d * d + r2 * r2 + r4 * r4;
    if (!isfinite(r2) || !isfinite(r4) || !isfinite(r3sq)) {
        return lf_error_set(err, LF_EINVAL,
                            "Uicker lengths: K1U = %g, K2U = %g, K3U = %g, ground = %g give "
                            "r2 = %g, r4 = %g, r3^2 = %g beyond the double range: |K1U|, |K2U| "
                            "too small for the ground length or |K3U| too large",
                            K1U, K2U, K3U, ground_m, r2, r4, r3sq);
    }
    if (!(r3sq > 0.0)) {
        return lf_error_set(err, LF_EASSEMBLY,
                            "Uicker lengths: coupler length squared = %g <= 0: no linkage", r3sq);
    }
    *r2_m = r2;
    *r3_m = sqrt(r3sq);
    *r4_m = r4;
    return LF_OK;
}

lf_status lf_fgen_synth(const double *theta2_rad, const double *theta4_rad, int n, double ground_m,
                        lf_fgen_form form, lf_fgen *res, lf_error *err)
{
    if (n < 3 || n > LF_FGEN_MAX_POINTS) {
        return lf_error_set(err, LF_EINVAL,
                            "function generation: %d precision pairs: need 3 (exact) to %d (least "
                            "squares)",
                            n, LF_FGEN_MAX_POINTS);
    }
    if (!isfinite(ground_m) || !(ground_m > 0.0)) {
        return lf_error_set(err, LF_EINVAL,
                            "function generation: ground length = %g: must be finite and > 0",
                            ground_m);
    }
    if (!(ground_m >= LF_LENGTH_MIN && ground_m <= LF_LENGTH_MAX)) {
        return lf_error_set(err, LF_EINVAL,
                            "function generation: ground length = %g: must lie in [%g, %g] (any "
                            "one length unit; choose a unit that brings it into this range)",
                            ground_m, LF_LENGTH_MIN, LF_LENGTH_MAX);
    }
    if (form != LF_FGEN_NORTON && form != LF_FGEN_UICKER) {
        return lf_error_set(err, LF_EINVAL,
                            "function generation: form = %d: must be 0 (Norton) "
                            "or 1 (Uicker)",
                            (int)form);
    }
    for (int j = 0; j < n; j++) {
        if (!isfinite(theta2_rad[j]) || !isfinite(theta4_rad[j])) {
            return lf_error_set(err, LF_EINVAL,
                                "function generation: precision pair %d (%g, %g rad) is not finite",
                                j + 1, theta2_rad[j], theta4_rad[j]);
        }
    }
    /* coinciding angles make two rows of the system equal (or nearly) */
    for (int i = 0; i < n; i++) {
        for (int j = i + 1; j < n; j++) {
            int same2 = fabs(lfi_link_wrap_pi(theta2_rad[i] - theta2_rad[j])) < 1e-9;
            int same4 = fabs(lfi_link_wrap_pi(theta4_rad[i] - theta4_rad[j])) < 1e-9;
            if (n == 3 && (same2 || same4)) {
                return lf_error_set(err, LF_ESINGULAR,
                                    "function generation: precision points %d and %d have the "
                                    "same %s angle (%.6g deg): the three equations are singular; "
                                    "choose distinct input and output angles",
                                    i + 1, j + 1, same2 ? "input" : "output",
                                    (same2 ? theta2_rad[i] : theta4_rad[i]) * RAD2DEG);
            }
        }
    }
    double *buf = malloc(sizeof(double) * (size_t)n * 5);
    if (!buf) {
        return lf_error_set(err, LF_ENOMEM, "function generation: out of memory for %d pairs", n);
    }
    double *Am = buf, *bv = buf + 3 * n, *t4 = buf + 4 * n;
    for (int j = 0; j < n; j++) {
        t4[j] = form == LF_FGEN_UICKER ? theta4_rad[j] - LFI_LINK_PI : theta4_rad[j];
        Am[3 * j + 0] = cos(t4[j]);
        Am[3 * j + 1] = -cos(theta2_rad[j]);
        Am[3 * j + 2] = 1.0;
        bv[j] = cos(theta2_rad[j] - t4[j]);
    }
    double Kb[3], cond = INFINITY;
    lf_error lerr;
    lf_status ls = lfi_num_lstsq(n, 3, Am, bv, Kb, 1e-12, &cond, &lerr);
    if (ls == LF_ESINGULAR) {
        free(buf);
        return lf_error_set(err, LF_ESINGULAR,
                            "function generation: the %d precision pairs do not determine K1, K2, "
                            "K3 (condition number %.3g); spread the input and output angles",
                            n, cond);
    }
    if (ls != LF_OK) {
        free(buf);
        return lf_error_set(err, ls, "function generation: %s", lerr.msg);
    }
    double ss = 0.0;
    for (int j = 0; j < n; j++) {
        double r = Am[3 * j] * Kb[0] + Am[3 * j + 1] * Kb[1] + Am[3 * j + 2] * Kb[2] -
                   cos(theta2_rad[j] - t4[j]);
        ss += r * r;
    }

    memset(res, 0, sizeof *res);
    res->npoints = n;
    res->least_squares = n > 3;
    res->K1 = Kb[0];
    res->K2 = Kb[1];
    res->K3 = Kb[2];
    res->K1U = Kb[1];
    res->K2U = Kb[0];
    res->K3U = -Kb[2];
    res->residual_rms = sqrt(ss / n);
    res->branch = -1;
    double d = ground_m;
    /* K1 = d/a and K2 = d/c are zero for an infinitely long crank or rocker. The solve
     * determines K only to about cond * eps relative to its scale (the right-hand side and
     * the solution, both O(1) for a real linkage), so a constant below that is rounding
     * noise, not a long link: e.g. output = input + const makes cos(th2 - th4) constant and
     * K1 = K2 = 0 exactly, which the solve returns as ~1e-15. */
    double kscale = fmax(1.0, fmax(fabs(Kb[2]), fmax(fabs(Kb[0]), fabs(Kb[1]))));
    double knoise = LF_FGEN_NOISE * DBL_EPSILON * fmax(1.0, cond) * kscale;
    int k1zero = !(fabs(Kb[0]) > knoise), k2zero = !(fabs(Kb[1]) > knoise);
    if (k1zero || k2zero) {
        int shifted = 1; /* th4 - th2 the same for every pair */
        for (int q = 1; q < n; q++) {
            shifted &=
                fabs(lfi_link_wrap_pi((t4[q] - theta2_rad[q]) - (t4[0] - theta2_rad[0]))) < 1e-9;
        }
        char hint[96] = "";
        if (shifted) {
            snprintf(hint, sizeof hint,
                     " (the Norton output is the input plus a constant %.6g deg: cos(th2 - th4) "
                     "is constant)",
                     lfi_link_wrap_pi(t4[0] - theta2_rad[0]) * RAD2DEG);
        }
        free(buf);
        return lf_error_set(
            err, LF_EASSEMBLY,
            "function generation: K1 = %.3g, K2 = %.3g: %s zero to within rounding (|K| <= "
            "%.3g for these pairs, condition number %.3g), so the %s would be infinitely long "
            "(a = d/K1, c = d/K2): no four-bar with finite links generates these pairs%s",
            Kb[0], Kb[1],
            k1zero && k2zero ? "both are"
            : k1zero         ? "K1 is"
                             : "K2 is",
            knoise, cond,
            k1zero && k2zero ? "crank and the rocker"
            : k1zero         ? "crank"
                             : "rocker",
            hint);
    }
    double a = d / Kb[0], c = d / Kb[1];
    double bsq = a * a + c * c + d * d - 2.0 * a * c * Kb[2]; /* signed a, c */
    res->crank_signed_m = a;
    res->rocker_signed_m = c;
    res->coupler_sq_m2 = bsq;
    if (!(bsq > 0.0)) {
        free(buf);
        return lf_error_set(err, LF_EASSEMBLY,
                            "function generation: coupler length squared b^2 = %g <= 0 (K1 = %g, "
                            "K2 = %g, K3 = %g): no four-bar generates these pairs",
                            bsq, Kb[0], Kb[1], Kb[2]);
    }
    res->fb.ground_m = d;
    res->fb.crank_m = fabs(a);
    res->fb.coupler_m = sqrt(bsq);
    res->fb.rocker_m = fabs(c);
    lf_error ferr;
    if (lf_fourbar_check(&res->fb, &ferr) != LF_OK) {
        /* e.g. a nearly constant output offset: finite K, but absurdly long links */
        free(buf);
        return lf_error_set(err, LF_EASSEMBLY,
                            "function generation: the four-bar found (ground %g, crank %g, "
                            "coupler %g, rocker %g) is degenerate: %s; no usable four-bar "
                            "generates these pairs",
                            d, fabs(a), sqrt(bsq), fabs(c), ferr.msg);
    }
    res->crank_flipped = a < 0.0;
    res->rocker_flipped = c < 0.0;

    /* Which branch generates the pairs: analyse the physical linkage. */
    double off2 = res->crank_flipped ? LFI_LINK_PI : 0.0,
           off4 = res->rocker_flipped ? LFI_LINK_PI : 0.0;
    double maxerr[2] = {0.0, 0.0};
    int ok[2] = {1, 1};
    lf_branch *pb = malloc(sizeof(lf_branch) * (size_t)n);
    double *pt2 = malloc(sizeof(double) * (size_t)n);
    if (!pb || !pt2) {
        free(pb);
        free(pt2);
        free(buf);
        return lf_error_set(err, LF_ENOMEM, "function generation: out of memory for %d pairs", n);
    }
    for (int j = 0; j < n; j++) {
        double best = INFINITY;
        pt2[j] = theta2_rad[j] + off2;
        pb[j] = LF_BRANCH_OPEN;
        for (int br = 0; br < 2; br++) {
            lf_fourbar_kin k;
            double e = INFINITY;
            if (lf_fourbar_position(&res->fb, (lf_branch)br, pt2[j], &k, NULL) == LF_OK) {
                e = fabs(lfi_link_wrap_pi(k.theta_rad[LF_ROCKER] - off4 - t4[j]));
            } else {
                ok[br] = 0;
            }
            if (e > maxerr[br]) {
                maxerr[br] = e;
            }
            if (e < best) {
                best = e;
                pb[j] = (lf_branch)br;
            }
        }
    }
    int bsel = maxerr[0] <= maxerr[1] ? 0 : 1;
    if (ok[bsel] || ok[1 - bsel]) {
        res->branch = ok[bsel] ? bsel : 1 - bsel;
    }
    res->max_error_rad = res->branch >= 0 ? maxerr[res->branch] : INFINITY;
    /* per-point branches give the defects (in the given order) */
    lf_status s = lf_fourbar_defects(&res->fb, pt2, pb, n, &res->defects, err);
    /* an exact synthesis whose points need two branches has no single branch */
    int mixed = 0;
    for (int j = 1; j < n; j++) {
        mixed |= pb[j] != pb[0];
    }
    if (s == LF_OK && mixed && !res->least_squares) {
        res->branch = -1;
        res->max_error_rad = fmin(maxerr[0], maxerr[1]);
    }
    free(pb);
    free(pt2);
    free(buf);
    return s;
}
