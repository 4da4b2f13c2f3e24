/* SPDX-License-Identifier: MIT */
/* Circuit, branch and order defects of precision positions (spec §2.5). */
#include <math.h>
#include <string.h>

#include "leapflap/linkage.h"
#include "linkage/linkage_internal.h"

/* x shifted by whole turns into [lo, lo + 2 pi). */
static double into(double x, double lo)
{
    double t = fmod(x - lo, 2.0 * LFI_LINK_PI);
    if (t < 0.0) {
        t += 2.0 * LFI_LINK_PI;
    }
    return lo + t;
}

/* 1 if the crank turning in direction @p dir visits t[0..n-1] in order within one turn. */
static int cyclic_order(const double *t, int n, int dir)
{
    double sum = 0.0;
    for (int j = 0; j + 1 < n; j++) {
        double step = into(dir * (t[j + 1] - t[j]), 0.0);
        sum += step;
    }
    return sum < 2.0 * LFI_LINK_PI;
}

lf_status lf_fourbar_defects(const lf_fourbar *fb, const double *theta2_rad, const lf_branch *br,
                             int n, lf_defects *def, lf_error *err)
{
    lf_fourbar_range r;
    lf_status s = lf_fourbar_range_of(fb, &r, err);
    if (s != LF_OK) {
        return s;
    }
    if (n < 1) {
        return lf_error_set(err, LF_EINVAL,
                            "four-bar defects: n = %d precision positions: must be >= 1", n);
    }
    if (!theta2_rad || !br || !def) {
        return lf_error_set(err, LF_EINVAL,
                            "four-bar defects: the angles, branches or result is NULL");
    }
    for (int j = 0; j < n; j++) {
        if (!isfinite(theta2_rad[j])) {
            return lf_error_set(err, LF_EINVAL,
                                "four-bar defects: theta2[%d] = %g rad: must be finite", j,
                                theta2_rad[j]);
        }
        if (br[j] != LF_BRANCH_OPEN && br[j] != LF_BRANCH_CROSSED) {
            return lf_error_set(err, LF_EINVAL,
                                "four-bar defects: branch[%d] = %d: must be 0 (open) or 1 "
                                "(crossed)",
                                j, (int)br[j]);
        }
    }
    memset(def, 0, sizeof *def);
    int same_label = 1;
    for (int j = 1; j < n; j++) {
        same_label &= br[j] == br[0];
    }
    if (r.full_rotation) {
        def->circuit = !same_label;
        if (cyclic_order(theta2_rad, n, +1)) {
            def->direction = +1;
        } else if (cyclic_order(theta2_rad, n, -1)) {
            def->direction = -1;
        } else {
            def->order = 1;
        }
        return LF_OK;
    }
    /* limited range: which interval holds each position (unwrapped into it) */
    int iv[64];
    double u[64];
    int m = n < 64 ? n : 64;
    for (int j = 0; j < m; j++) {
        iv[j] = -1;
        for (int q = 0; q < r.nintervals; q++) {
            double x = into(theta2_rad[j], r.lo_rad[q] - 1e-9);
            if (x <= r.hi_rad[q] + 1e-9) {
                iv[j] = q;
                u[j] = x;
            }
        }
    }
    for (int j = 1; j < m; j++) {
        if (iv[j] != iv[0]) {
            def->circuit = 1;
        }
    }
    if (def->circuit) {
        return LF_OK;
    }
    if (!same_label) {
        def->branch = 1;
        return LF_OK;
    }
    int up = 1, down = 1;
    for (int j = 0; j + 1 < m; j++) {
        up &= u[j + 1] > u[j];
        down &= u[j + 1] < u[j];
    }
    def->direction = up ? +1 : down ? -1 : 0;
    def->order = !up && !down;
    return LF_OK;
}
