/* SPDX-License-Identifier: MIT */
/* Planform from independent inputs, area-preserving strip chords, and the
 * validation of the wing, air and MST definitions. */
#include <math.h>
#include <string.h>

#include "aero/aero_internal.h"
#include "config/config_internal.h"

/* Relative tolerance within which a given aspect ratio must agree with b^2/S. */
#define AR_TOL 1e-3

static const char *const k_planform_names[] = {"elliptical", "rectangular", "tapered", "table",
                                               "strips"};

/* Area of both wings from the span and area/aspect ratio inputs. */
static lf_status nominal_area(const lf_wing_def *wd, double *S, lf_error *err)
{
    double b = wd->span_m;
    if (wd->area_m2 > 0 && wd->aspect_ratio > 0) {
        double ar = b * b / wd->area_m2;
        if (fabs(ar - wd->aspect_ratio) > AR_TOL * wd->aspect_ratio) {
            return lf_error_set(err, LF_EINVAL,
                                "wing.aspect_ratio = %g contradicts wing.span_m = %g m and "
                                "wing.area_m2 = %g m^2 (b^2/S = %.6g): give one of area_m2 and "
                                "aspect_ratio (the other 0) or make them agree within %.1f%%",
                                wd->aspect_ratio, b, wd->area_m2, ar, 100 * AR_TOL);
        }
        *S = wd->area_m2;
    } else if (wd->area_m2 > 0) {
        *S = wd->area_m2;
    } else if (wd->aspect_ratio > 0) {
        *S = b * b / wd->aspect_ratio;
    } else {
        return lf_error_set(err, LF_EINVAL,
                            "wing: the %s planform needs wing.area_m2 > 0 or wing.aspect_ratio > "
                            "0 beside wing.span_m (both are 0)",
                            k_planform_names[wd->planform]);
    }
    return LF_OK;
}

/* Integral of the chord from the root to eta = y/s, for the table of M stations, times 1/s. */
static double table_cum(const double *ct, int m, double eta)
{
    double h = 1.0 / (m - 1), sum = 0;
    for (int j = 0; j < m - 1; j++) {
        double e0 = j * h, e1 = e0 + h;
        if (eta <= e0) {
            break;
        }
        double e = eta < e1 ? eta : e1;
        double t = (e - e0) / h;
        /* integral of linear c from e0 to e: h * (c0 t + (c1 - c0) t^2 / 2) */
        sum += h * (ct[j] * t + (ct[j + 1] - ct[j]) * t * t / 2);
    }
    return sum;
}

static double ellipse_cum(double eta)
{
    if (eta >= 1) {
        return LFI_AERO_PI / 4; /* (eta sqrt(1 - eta^2) + asin eta) / 2 at 1 */
    }
    return (eta * sqrt(1 - eta * eta) + asin(eta)) / 2;
}

lf_status lfi_aero_planform(const lf_wing_def *wd, lf_wing_info *info, double *y, double *c,
                            lf_error *err)
{
    const int n = wd->strips;
    const double b = wd->span_m, s = b / 2, dy = s / n;
    double S = 0, cr = 0, ctip = 0, c2int = 0; /* c2int: integral of c^2 over one wing */

    switch (wd->planform) {
    case LF_PLANFORM_ELLIPTICAL: {
        if (nominal_area(wd, &S, err) != LF_OK) {
            return err ? err->code : LF_EINVAL;
        }
        cr = 4 * S / (LFI_AERO_PI * b); /* S = pi s c_r / 2 */
        for (int i = 0; i < n; i++) {
            double e0 = (double)i / n, e1 = (double)(i + 1) / n;
            c[i] = cr * s * (ellipse_cum(e1) - ellipse_cum(e0)) / dy;
        }
        ctip = 0;
        c2int = cr * cr * s * 2.0 / 3.0;
        break;
    }
    case LF_PLANFORM_RECTANGULAR: {
        if (nominal_area(wd, &S, err) != LF_OK) {
            return err ? err->code : LF_EINVAL;
        }
        cr = ctip = S / b;
        for (int i = 0; i < n; i++) {
            c[i] = cr;
        }
        c2int = cr * cr * s;
        break;
    }
    case LF_PLANFORM_TAPERED: {
        double lam = wd->taper_ratio;
        if (nominal_area(wd, &S, err) != LF_OK) {
            return err ? err->code : LF_EINVAL;
        }
        cr = 2 * S / (b * (1 + lam));
        ctip = lam * cr;
        for (int i = 0; i < n; i++) {
            double eta = (i + 0.5) / n; /* the mean of a linear chord is its mid-point value */
            c[i] = cr * (1 - (1 - lam) * eta);
        }
        c2int = cr * cr * s * (1 + lam + lam * lam) / 3;
        break;
    }
    case LF_PLANFORM_TABLE:
    case LF_PLANFORM_STRIPS: {
        int m = wd->nchords;
        int is_strips = wd->planform == LF_PLANFORM_STRIPS;
        if (is_strips ? m != n : (m < 2 || m > LF_WING_MAX_CHORDS)) {
            if (is_strips) {
                return lf_error_set(err, LF_EINVAL,
                                    "wing.chord_table_m has %d entries: the strips planform needs "
                                    "one chord per strip (wing.strips = %d)",
                                    m, n);
            }
            return lf_error_set(err, LF_EINVAL,
                                "wing.chord_table_m has %d entries: the table planform needs 2 to "
                                "%d chords (stations from root to tip)",
                                m, LF_WING_MAX_CHORDS);
        }
        double sum = 0;
        for (int j = 0; j < m; j++) {
            sum += wd->chord_table_m[j];
        }
        if (!(sum > 0)) {
            return lf_error_set(err, LF_EINVAL, "wing.chord_table_m: all chords are zero");
        }
        if (is_strips) {
            S = 0;
            for (int i = 0; i < n; i++) {
                c[i] = wd->chord_table_m[i];
                S += 2 * c[i] * dy;
                c2int += c[i] * c[i] * dy;
            }
            cr = c[0];
            ctip = c[n - 1];
        } else {
            const double *ct = wd->chord_table_m;
            for (int i = 0; i < n; i++) {
                double e0 = (double)i / n, e1 = (double)(i + 1) / n;
                c[i] = s * (table_cum(ct, m, e1) - table_cum(ct, m, e0)) / dy;
            }
            S = 2 * s * table_cum(ct, m, 1.0);
            double h = s / (m - 1);
            for (int j = 0; j < m - 1; j++) {
                double a = ct[j], bb = ct[j + 1];
                c2int += h * (a * a + a * bb + bb * bb) / 3;
            }
            cr = ct[0];
            ctip = ct[m - 1];
        }
        /* given area or aspect ratio must agree with the table */
        double ar = b * b / S;
        if (wd->area_m2 > 0 && fabs(wd->area_m2 - S) > AR_TOL * S) {
            return lf_error_set(err, LF_EINVAL,
                                "wing.area_m2 = %g m^2 contradicts the chord table (its area is "
                                "%.6g m^2 for span %g m): set area_m2 = 0 or make them agree",
                                wd->area_m2, S, b);
        }
        if (wd->aspect_ratio > 0 && fabs(wd->aspect_ratio - ar) > AR_TOL * ar) {
            return lf_error_set(err, LF_EINVAL,
                                "wing.aspect_ratio = %g contradicts the chord table and span "
                                "(b^2/S = %.6g): set aspect_ratio = 0 or make them agree",
                                wd->aspect_ratio, ar);
        }
        break;
    }
    }
    if (!(S > 0) || !isfinite(S)) {
        return lf_error_set(err, LF_EINVAL, "wing: the planform has no area (S = %g m^2)", S);
    }
    for (int i = 0; i < n; i++) {
        y[i] = (i + 0.5) * dy;
    }
    /* the strips carry the exact area: recompute S from them (identical up to rounding) */
    double Ss = 0;
    for (int i = 0; i < n; i++) {
        Ss += 2 * c[i] * dy;
    }
    memset(info, 0, sizeof *info);
    info->span_m = b;
    info->semi_span_m = s;
    info->area_m2 = Ss;
    info->aspect_ratio = b * b / Ss;
    info->root_chord_m = cr;
    info->tip_chord_m = ctip;
    info->mean_chord_m = Ss / b;
    info->mac_m = 2 * c2int / Ss;
    info->strip_width_m = dy;
    info->strips = n;
    return LF_OK;
}

#define CHECK(x)                                                                                   \
    do {                                                                                           \
        lf_status s_ = (x);                                                                        \
        if (s_ != LF_OK) {                                                                         \
            return s_;                                                                             \
        }                                                                                          \
    } while (0)

lf_status lf_wing_validate(const lf_wing_def *wd, const lf_air_def *air, const lf_mst_def *mst,
                           lf_error *err)
{
    if (!wd || !air || !mst) {
        return lf_error_set(err, LF_EINVAL, "lf_wing_validate: a definition is NULL");
    }
    /* every field against its table row (range, finiteness, enum, boolean, list count and
     * values): the messages an INI file would get */
    CHECK(lfi_cfg_check_struct(&lf_air_table, air, err));
    CHECK(lfi_cfg_check_struct(&lf_wing_table, wd, err));
    CHECK(lfi_cfg_check_struct(&lf_mst_table, mst, err));
    lf_wing_info info;
    double y[LF_WING_MAX_STRIPS], c[LF_WING_MAX_STRIPS];
    CHECK(lfi_aero_planform(wd, &info, y, c, err));
    if (mst->dynamic_stall == LF_DYNSTALL_BL) {
        CHECK(lfi_aero_bl_validate(wd, mst, err));
    }
    if (wd->flap == LF_FLAP_TABLE && wd->nflap < 2) {
        return lf_error_set(err, LF_EINVAL,
                            "wing.flap_table_rad has %d entries: flap = table needs 2 to %d "
                            "flapping angles over one period",
                            wd->nflap, LF_WING_MAX_FLAP);
    }
    /* cross-field checks */
    if (!(mst->stall_min_rad < mst->stall_max_rad)) {
        return lf_error_set(err, LF_EINVAL,
                            "mst.stall_min_rad = %g rad must be below mst.stall_max_rad = %g rad",
                            mst->stall_min_rad, mst->stall_max_rad);
    }
    if (mst->dynamic_stall && mst->finite_ar_cd90) {
        double cd90 =
            mst->cd_cf - mst->cd90_ar_drop * (1 - exp(-mst->cd90_ar_scale / info.aspect_ratio));
        if (!(cd90 > 0)) {
            return lf_error_set(err, LF_EINVAL,
                                "mst: the finite-AR post-stall coefficient CD90 = cd_cf - "
                                "cd90_ar_drop (1 - exp(-cd90_ar_scale/AR)) = %g is not positive "
                                "(cd_cf %g, drop %g, AR %g)",
                                cd90, mst->cd_cf, mst->cd90_ar_drop, info.aspect_ratio);
        }
    }
    return LF_OK;
}
