/* SPDX-License-Identifier: MIT */
/* Three-position motion generation (spec §2): circle points -> centre points
 * (circumcentre), inversion (fixed pivots -> moving pivots), standard-form
 * dyads with free choices; every result re-analysed and checked for
 * circuit, branch and order defects. Complex numbers as (x, y) pairs. */
#include <math.h>
#include <string.h>

#include "leapflap/linkage.h"
#include "linkage/linkage_internal.h"

#define RAD2DEG (180.0 / LFI_LINK_PI)

lf_status lf_circumcenter(const double p[3][2], double c[2], lf_error *err)
{
    double x1 = p[0][0], y1 = p[0][1], x2 = p[1][0], y2 = p[1][1], x3 = p[2][0], y3 = p[2][1];
    double scale = 0.0;
    for (int i = 0; i < 3; i++) {
        int j = (i + 1) % 3;
        double dij = hypot(p[i][0] - p[j][0], p[i][1] - p[j][1]);
        if (!isfinite(dij)) {
            return lf_error_set(err, LF_EINVAL, "circumcentre: point coordinates are not finite");
        }
        scale = fmax(scale, dij);
    }
    double mag = 0.0;
    for (int i = 0; i < 3; i++) {
        mag = fmax(mag, hypot(p[i][0], p[i][1]));
    }
    for (int i = 0; i < 3; i++) {
        int j = (i + 1) % 3;
        if (hypot(p[i][0] - p[j][0], p[i][1] - p[j][1]) <= 1e-12 * fmax(mag, scale)) {
            return lf_error_set(err, LF_ESINGULAR,
                                "circumcentre: points %d and %d coincide at (%g, %g): the circle "
                                "through them is undetermined",
                                i < j ? i + 1 : j + 1, i < j ? j + 1 : i + 1, p[i][0], p[i][1]);
        }
    }
    /* relative to point 1 for accuracy */
    double bx = x2 - x1, by = y2 - y1, cx = x3 - x1, cy = y3 - y1;
    double D = 2.0 * (bx * cy - by * cx);
    if (fabs(D) <= 1e-10 * scale * scale) {
        return lf_error_set(err, LF_ESINGULAR,
                            "circumcentre: the points (%g, %g), (%g, %g), (%g, %g) are collinear: "
                            "the centre is at infinity (a slider, not a pivot, would guide them)",
                            x1, y1, x2, y2, x3, y3);
    }
    double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
    c[0] = x1 + (cy * b2 - by * c2) / D;
    c[1] = y1 + (bx * c2 - cx * b2) / D;
    return LF_OK;
}

static lf_status check_poses(const lf_pose poses[3], lf_error *err)
{
    double scale = 0.0;
    for (int j = 0; j < 3; j++) {
        if (!isfinite(poses[j].x_m) || !isfinite(poses[j].y_m) || !isfinite(poses[j].angle_rad)) {
            return lf_error_set(err, LF_EINVAL,
                                "motion generation: pose %d (%g, %g, %g rad) is not finite", j + 1,
                                poses[j].x_m, poses[j].y_m, poses[j].angle_rad);
        }
        scale = fmax(scale, hypot(poses[j].x_m - poses[0].x_m, poses[j].y_m - poses[0].y_m));
    }
    for (int i = 0; i < 3; i++) {
        for (int j = i + 1; j < 3; j++) {
            double dp = hypot(poses[i].x_m - poses[j].x_m, poses[i].y_m - poses[j].y_m);
            double da = fabs(lfi_link_wrap_pi(poses[i].angle_rad - poses[j].angle_rad));
            if (dp <= 1e-12 * fmax(scale, 1e-300) && da <= 1e-12) {
                return lf_error_set(err, LF_ESINGULAR,
                                    "motion generation: precision poses %d and %d coincide (%g, "
                                    "%g, %.6g deg): three distinct poses are needed",
                                    i + 1, j + 1, poses[i].x_m, poses[i].y_m,
                                    poses[i].angle_rad * RAD2DEG);
            }
        }
    }
    return LF_OK;
}

/* Image at pose j of a point given at pose 1: Pj + e^{i alpha_j} (X1 - P1). */
static void carry_point(const lf_pose poses[3], int j, const double x1[2], double out[2])
{
    double al = poses[j].angle_rad - poses[0].angle_rad;
    double rx = x1[0] - poses[0].x_m, ry = x1[1] - poses[0].y_m;
    out[0] = poses[j].x_m + cos(al) * rx - sin(al) * ry;
    out[1] = poses[j].y_m + sin(al) * rx + cos(al) * ry;
}

/* Build the linkage from pivots and moving pivots at pose 1; analyse. */
static lf_status finish(const lf_pose poses[3], const double o2[2], const double o4[2],
                        const double a1[2], const double b1[2], lf_mgen *res, lf_error *err)
{
    memset(res, 0, sizeof *res);
    res->o2_m[0] = o2[0];
    res->o2_m[1] = o2[1];
    res->o4_m[0] = o4[0];
    res->o4_m[1] = o4[1];
    for (int j = 0; j < 3; j++) {
        carry_point(poses, j, a1, res->a_m[j]);
        carry_point(poses, j, b1, res->b_m[j]);
    }
    res->fb.ground_m = hypot(o4[0] - o2[0], o4[1] - o2[1]);
    res->fb.crank_m = hypot(a1[0] - o2[0], a1[1] - o2[1]);
    res->fb.coupler_m = hypot(b1[0] - a1[0], b1[1] - a1[1]);
    res->fb.rocker_m = hypot(b1[0] - o4[0], b1[1] - o4[1]);
    double scale = res->fb.ground_m + res->fb.crank_m + res->fb.coupler_m + res->fb.rocker_m +
                   hypot(poses[1].x_m - poses[0].x_m, poses[1].y_m - poses[0].y_m) +
                   hypot(poses[2].x_m - poses[0].x_m, poses[2].y_m - poses[0].y_m);
    for (int k = LF_GROUND; k <= LF_ROCKER; k++) {
        double L = lf_fourbar_length(&res->fb, k);
        if (!isfinite(L) || L <= 1e-12 * scale) {
            static const char *const what[5] = {
                "", "the two fixed pivots coincide", "the crank's fixed and moving pivots coincide",
                "the two moving pivots coincide", "the rocker's fixed and moving pivots coincide"};
            return lf_error_set(err, LF_ESINGULAR,
                                "motion generation: %s length = %g: %s; choose other pivots or "
                                "free choices",
                                lfi_link_name(k), L, what[k]);
        }
    }
    double phi = atan2(o4[1] - o2[1], o4[0] - o2[0]);
    res->ground_angle_rad = phi;
    double ang_a1 = atan2(b1[1] - a1[1], b1[0] - a1[0]);
    res->coupler_p_m = hypot(poses[0].x_m - a1[0], poses[0].y_m - a1[1]);
    res->coupler_delta_rad =
        lfi_link_wrap_pi(atan2(poses[0].y_m - a1[1], poses[0].x_m - a1[0]) - ang_a1);
    double cphi = cos(phi), sphi = sin(phi);
    for (int j = 0; j < 3; j++) {
        const double *A = res->a_m[j], *B = res->b_m[j];
        double t2 = atan2(A[1] - o2[1], A[0] - o2[0]) - phi;
        double t3 = atan2(B[1] - A[1], B[0] - A[0]) - phi;
        double t4 = atan2(B[1] - o4[1], B[0] - o4[0]) - phi;
        res->theta2_rad[j] = lfi_link_wrap_pi(t2);
        res->theta3_rad[j] = lfi_link_wrap_pi(t3);
        res->theta4_rad[j] = lfi_link_wrap_pi(t4);
        res->branch[j] = sin(t4 - t3) >= 0.0 ? LF_BRANCH_OPEN : LF_BRANCH_CROSSED;
        /* re-analysis: the linkage on this branch must carry P to the pose */
        lf_fourbar_kin k;
        lf_status s = lf_fourbar_position(&res->fb, res->branch[j], res->theta2_rad[j], &k, err);
        if (s != LF_OK) {
            return s;
        }
        lf_point_kin P;
        lf_fourbar_link_point(&res->fb, &k, LF_COUPLER, res->coupler_p_m, res->coupler_delta_rad,
                              &P, NULL);
        double px = o2[0] + cphi * P.x_m - sphi * P.y_m, py = o2[1] + sphi * P.x_m + cphi * P.y_m;
        double ep = hypot(px - poses[j].x_m, py - poses[j].y_m);
        /* the coupler line turns with the coupler */
        double ea = fabs(lfi_link_wrap_pi((k.theta_rad[LF_COUPLER] + phi - ang_a1) -
                                          (poses[j].angle_rad - poses[0].angle_rad)));
        res->pose_error_m = fmax(res->pose_error_m, ep);
        res->pose_error_rad = fmax(res->pose_error_rad, ea);
    }
    return lf_fourbar_defects(&res->fb, res->theta2_rad, res->branch, 3, &res->defects, err);
}

static lf_status pivot_check(const double v[2][2], const char *what, lf_error *err)
{
    for (int i = 0; i < 2; i++) {
        if (!isfinite(v[i][0]) || !isfinite(v[i][1])) {
            return lf_error_set(err, LF_EINVAL,
                                "motion generation: %s pivot %d (%g, %g) is not "
                                "finite",
                                what, i + 1, v[i][0], v[i][1]);
        }
    }
    return LF_OK;
}

lf_status lf_mgen_circle_points(const lf_pose poses[3], const double moving_m[2][2], lf_mgen *res,
                                lf_error *err)
{
    lf_status s = check_poses(poses, err);
    if (s == LF_OK) {
        s = pivot_check(moving_m, "moving", err);
    }
    if (s != LF_OK) {
        return s;
    }
    double centre[2][2];
    for (int side = 0; side < 2; side++) {
        double img[3][2];
        for (int j = 0; j < 3; j++) {
            carry_point(poses, j, moving_m[side], img[j]);
        }
        lf_error e2;
        if (lf_circumcenter((const double(*)[2])img, centre[side], &e2) != LF_OK) {
            return lf_error_set(err, e2.code,
                                "motion generation: %s moving pivot (%g, %g): its three positions "
                                "give no centre point: %s",
                                side ? "rocker" : "crank", moving_m[side][0], moving_m[side][1],
                                e2.msg);
        }
    }
    return finish(poses, centre[0], centre[1], moving_m[0], moving_m[1], res, err);
}

lf_status lf_mgen_inversion(const lf_pose poses[3], const double fixed_m[2][2], lf_mgen *res,
                            lf_error *err)
{
    lf_status s = check_poses(poses, err);
    if (s == LF_OK) {
        s = pivot_check(fixed_m, "fixed", err);
    }
    if (s != LF_OK) {
        return s;
    }
    double moving[2][2];
    for (int side = 0; side < 2; side++) {
        double q[3][2], qs[2];
        for (int j = 0; j < 3; j++) {
            /* q_j = e^{-i th_cj} (O - P_j): the fixed pivot seen from the coupler */
            double th = poses[j].angle_rad;
            double rx = fixed_m[side][0] - poses[j].x_m, ry = fixed_m[side][1] - poses[j].y_m;
            q[j][0] = cos(th) * rx + sin(th) * ry;
            q[j][1] = -sin(th) * rx + cos(th) * ry;
        }
        lf_error e2;
        if (lf_circumcenter((const double(*)[2])q, qs, &e2) != LF_OK) {
            return lf_error_set(err, e2.code,
                                "motion generation by inversion: %s fixed pivot (%g, %g): its "
                                "images in the coupler frame give no moving pivot: %s",
                                side ? "rocker" : "crank", fixed_m[side][0], fixed_m[side][1],
                                e2.msg);
        }
        double th = poses[0].angle_rad;
        moving[side][0] = poses[0].x_m + cos(th) * qs[0] - sin(th) * qs[1];
        moving[side][1] = poses[0].y_m + sin(th) * qs[0] + cos(th) * qs[1];
    }
    return finish(poses, fixed_m[0], fixed_m[1], moving[0], moving[1], res, err);
}

/* complex helpers */
typedef struct {
    double re, im;
} cx;
static cx cmul(cx a, cx b)
{
    return (cx){a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
static cx csub(cx a, cx b)
{
    return (cx){a.re - b.re, a.im - b.im};
}
static cx cexpm1i(double t) /* e^{it} - 1 */
{
    return (cx){cos(t) - 1.0, sin(t)};
}

/* Solve W (e^{i rho_j} - 1) + Z (e^{i alpha_j} - 1) = delta_j, j = 2, 3. */
static int dyad(cx d2, cx d3, double al2, double al3, double r2, double r3, cx *W, cx *Z)
{
    cx eb2 = cexpm1i(r2), eb3 = cexpm1i(r3), ea2 = cexpm1i(al2), ea3 = cexpm1i(al3);
    cx D = csub(cmul(eb2, ea3), cmul(eb3, ea2));
    double den = D.re * D.re + D.im * D.im;
    double sc = (fabs(eb2.re) + fabs(eb2.im) + fabs(eb3.re) + fabs(eb3.im)) *
                (fabs(ea2.re) + fabs(ea2.im) + fabs(ea3.re) + fabs(ea3.im));
    if (!(sqrt(den) > 1e-12 * sc) || sc == 0.0) {
        return -1;
    }
    cx wn = csub(cmul(d2, ea3), cmul(d3, ea2));
    cx zn = csub(cmul(eb2, d3), cmul(eb3, d2));
    cx Dc = {D.re / den, -D.im / den}; /* 1 / D */
    *W = cmul(wn, Dc);
    *Z = cmul(zn, Dc);
    return 0;
}

lf_status lf_mgen_dyads(const lf_pose poses[3], const double free_rad[4], lf_mgen *res,
                        lf_error *err)
{
    lf_status s = check_poses(poses, err);
    if (s != LF_OK) {
        return s;
    }
    for (int i = 0; i < 4; i++) {
        if (!isfinite(free_rad[i])) {
            return lf_error_set(err, LF_EINVAL,
                                "motion generation (dyads): free choice %d = %g is not finite",
                                i + 1, free_rad[i]);
        }
    }
    cx d2 = {poses[1].x_m - poses[0].x_m, poses[1].y_m - poses[0].y_m};
    cx d3 = {poses[2].x_m - poses[0].x_m, poses[2].y_m - poses[0].y_m};
    double al2 = poses[1].angle_rad - poses[0].angle_rad;
    double al3 = poses[2].angle_rad - poses[0].angle_rad;
    cx W, Z, U, S;
    static const char *const side[2] = {"crank (beta2, beta3)", "rocker (gamma2, gamma3)"};
    for (int sd = 0; sd < 2; sd++) {
        double r2 = free_rad[2 * sd], r3 = free_rad[2 * sd + 1];
        if (dyad(d2, d3, al2, al3, r2, r3, sd ? &U : &W, sd ? &S : &Z) != 0) {
            return lf_error_set(err, LF_ESINGULAR,
                                "motion generation (dyads): the %s dyad equations are singular "
                                "for the free choices %.6g, %.6g deg with coupler rotations %.6g, "
                                "%.6g deg; choose other free angles",
                                side[sd], r2 * RAD2DEG, r3 * RAD2DEG, al2 * RAD2DEG, al3 * RAD2DEG);
        }
    }
    double a1[2] = {poses[0].x_m - Z.re, poses[0].y_m - Z.im};
    double o2[2] = {a1[0] - W.re, a1[1] - W.im};
    double b1[2] = {poses[0].x_m - S.re, poses[0].y_m - S.im};
    double o4[2] = {b1[0] - U.re, b1[1] - U.im};
    return finish(poses, o2, o4, a1, b1, res, err);
}
