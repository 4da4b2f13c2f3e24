/* SPDX-License-Identifier: MIT */
/* Four-bar analysis: Freudenstein constants, Grashof/Barker classification,
 * closed-form position on both branches, velocity, acceleration, kinematic
 * coefficients, link points, range/toggles/limits, branch-keeping tracker,
 * coupler curve. Norton's convention (see include/leapflap/linkage.h). */
#include "leapflap/linkage.h"

#include <math.h>
#include <string.h>

#include "linkage/linkage_internal.h"

#define RAD2DEG (180.0 / LFI_LINK_PI)

double lf_fourbar_length(const lf_fourbar *fb, int link)
{
    switch (link) {
    case LF_GROUND: return fb->ground_m;
    case LF_CRANK: return fb->crank_m;
    case LF_COUPLER: return fb->coupler_m;
    case LF_ROCKER: return fb->rocker_m;
    default: return 0.0;
    }
}

const char *lfi_link_name(int link)
{
    switch (link) {
    case LF_GROUND: return "ground";
    case LF_CRANK: return "crank";
    case LF_COUPLER: return "coupler";
    case LF_ROCKER: return "rocker";
    default: return "link";
    }
}

lf_status lf_fourbar_check(const lf_fourbar *fb, lf_error *err)
{
    if (!fb) {
        return lf_error_set(err, LF_EINVAL, "four-bar: no link lengths given (NULL)");
    }
    int is = LF_GROUND, il = LF_GROUND;
    for (int k = LF_GROUND; k <= LF_ROCKER; k++) {
        double L = lf_fourbar_length(fb, k);
        if (!isfinite(L) || !(L > 0.0)) {
            return lf_error_set(err, LF_EINVAL, "four-bar: %s length = %g: must be finite and > 0",
                                lfi_link_name(k), L);
        }
        if (!(L >= LF_LENGTH_MIN && L <= LF_LENGTH_MAX)) {
            return lf_error_set(err, LF_EINVAL,
                                "four-bar: %s length = %g: must lie in [%g, %g] (any one length "
                                "unit; choose a unit that brings the lengths into this range)",
                                lfi_link_name(k), L, LF_LENGTH_MIN, LF_LENGTH_MAX);
        }
        if (L < lf_fourbar_length(fb, is)) {
            is = k;
        }
        if (L > lf_fourbar_length(fb, il)) {
            il = k;
        }
    }
    double ratio = lf_fourbar_length(fb, il) / lf_fourbar_length(fb, is);
    if (!(ratio <= LF_LENGTH_RATIO_MAX)) {
        return lf_error_set(err, LF_EINVAL,
                            "four-bar: the longest link (%s %g) is %.3g times the shortest (%s "
                            "%g): the ratio must be at most %g (a degenerate chain)",
                            lfi_link_name(il), lf_fourbar_length(fb, il), ratio, lfi_link_name(is),
                            lf_fourbar_length(fb, is), LF_LENGTH_RATIO_MAX);
    }
    return LF_OK;
}

/* Lengths in [2^-64, 2^64] are used as given; others are scaled by a power of two (exact) so
 * that the longest link lies in [0.5, 1): the analysis is homogeneous of degree 0 in the
 * lengths (angles, h, h') or 1 (points), and the scaling keeps squares and the products in
 * tri_angle() finite and normal for any valid chain. Returns the factor s, fb = s * out. */
static double fb_normalise(const lf_fourbar *fb, lf_fourbar *out)
{
    double l = fmax(fmax(fb->ground_m, fb->crank_m), fmax(fb->coupler_m, fb->rocker_m));
    *out = *fb;
    if (l >= 0x1p-64 && l <= 0x1p64) {
        return 1.0;
    }
    int e;
    frexp(l, &e);
    double s = ldexp(1.0, e);
    out->ground_m = fb->ground_m / s;
    out->crank_m = fb->crank_m / s;
    out->coupler_m = fb->coupler_m / s;
    out->rocker_m = fb->rocker_m / s;
    return s;
}

void lf_fourbar_k(const lf_fourbar *fb_in, lf_freudenstein_k *k)
{
    lf_fourbar fbn, *fb = &fbn;
    fb_normalise(fb_in, &fbn); /* the constants are ratios of lengths */
    double a = fb->crank_m, b = fb->coupler_m, c = fb->rocker_m, d = fb->ground_m;
    k->K1 = d / a;
    k->K2 = d / c;
    k->K3 = (a * a - b * b + c * c + d * d) / (2.0 * a * c);
    k->K4 = d / b;
    k->K5 = (c * c - d * d - a * a - b * b) / (2.0 * a * b);
}

/* ---------------------------------------------------------------------------------------------- */
/* Classification                                                                                 */

static const struct {
    const char *code;
    const char *name;
} barker_tab[15] = {
    {"", ""},
    {"GCCC", "Grashof double-crank"},
    {"GCRR", "Grashof crank-rocker"},
    {"GRCR", "Grashof double-rocker"},
    {"GRRC", "Grashof rocker-crank"},
    {"RRR1", "non-Grashof triple-rocker (ground longest)"},
    {"RRR2", "non-Grashof triple-rocker (input longest)"},
    {"RRR3", "non-Grashof triple-rocker (coupler longest)"},
    {"RRR4", "non-Grashof triple-rocker (output longest)"},
    {"SCCC", "change-point double-crank"},
    {"SCRR", "change-point crank-rocker"},
    {"SRCR", "change-point double-rocker"},
    {"SRRC", "change-point rocker-crank"},
    {"S2X", "change-point with two equal pairs (parallelogram or deltoid)"},
    {"S3X", "change-point with all links equal (square)"},
};

/* Joint between links i and j (adjacent) makes full turns: the chain with i
 * fixed and j as input has a full input range. */
static int joint_full(const lf_fourbar *fb, int fixed, int input, double tol)
{
    int opp = (fixed + 1) % 4 + 1; /* link opposite to fixed */
    int other = 10 - fixed - input - opp;
    double f = lf_fourbar_length(fb, fixed), g = lf_fourbar_length(fb, input);
    double u = lf_fourbar_length(fb, opp), v = lf_fourbar_length(fb, other);
    return (f + g <= u + v + tol) && (fabs(f - g) >= fabs(u - v) - tol);
}

lf_status lf_fourbar_classify(const lf_fourbar *fb_in, double rtol, lf_fourbar_class *cls,
                              lf_error *err)
{
    lf_status s = lf_fourbar_check(fb_in, err);
    if (s != LF_OK) {
        return s;
    }
    if (!isfinite(rtol) || rtol < 0.0 || rtol > 0.1) {
        return lf_error_set(err, LF_EINVAL,
                            "four-bar classification: relative tolerance = %g: must be in [0, 0.1]",
                            rtol);
    }
    lf_fourbar fbn, *fb = &fbn;
    double scale = fb_normalise(fb_in, &fbn);
    memset(cls, 0, sizeof *cls);
    double L[5];
    int is = LF_GROUND, il = LF_GROUND;
    double sum = 0.0;
    for (int k = LF_GROUND; k <= LF_ROCKER; k++) {
        L[k] = lf_fourbar_length(fb, k);
        sum += L[k];
        if (L[k] < L[is]) {
            is = k;
        }
        if (L[k] > L[il]) {
            il = k;
        }
    }
    double sl = L[is] + L[il];
    double margin = sl - (sum - sl);
    double tol = rtol * L[il];
    cls->grashof_margin_m = margin * scale;
    cls->shortest = is;
    cls->longest = il;
    int type;
    if (margin < -tol) {
        cls->barker_class = 1;
        type = is - LF_GROUND + 1; /* ground 1, input 2, coupler 3, output 4 */
    } else if (margin > tol) {
        cls->barker_class = 2;
        type = il - LF_GROUND + 5;
    } else {
        cls->barker_class = 3;
        /* equal pairs within the tolerance */
        int neq = 0;
        for (int i = LF_GROUND; i <= LF_ROCKER; i++) {
            for (int j = i + 1; j <= LF_ROCKER; j++) {
                if (fabs(L[i] - L[j]) <= tol) {
                    neq++;
                }
            }
        }
        if (neq == 6) {
            type = 14;
        } else if (neq >= 2) {
            type = 13;
        } else {
            type = is - LF_GROUND + 9;
        }
    }
    cls->grashof = cls->barker_class != 2;
    cls->barker_type = type;
    strncpy(cls->barker_code, barker_tab[type].code, sizeof cls->barker_code - 1);
    cls->name = barker_tab[type].name;

    /* Rotation relative to the ground, from which joints make full turns. */
    double jt = tol;
    int jO2 = joint_full(fb, LF_GROUND, LF_CRANK, jt);
    int jO4 = joint_full(fb, LF_GROUND, LF_ROCKER, jt);
    int jA = joint_full(fb, LF_CRANK, LF_COUPLER, jt);
    int jB = joint_full(fb, LF_ROCKER, LF_COUPLER, jt);
    cls->rotates[LF_CRANK] = jO2;
    cls->rotates[LF_ROCKER] = jO4;
    /* coupler angle = (joint A) + (joint O2) = (joint B) + (joint O4): full
     * if exactly one of a pair is full; neither of a pair: oscillates. */
    int p1 = jO2 + jA, p2 = jO4 + jB;
    if (p1 == 1 || p2 == 1) {
        cls->rotates[LF_COUPLER] = 1;
    } else {
        cls->rotates[LF_COUPLER] = 0; /* both oscillate, or branch dependent (S2X/S3X) */
    }
    return LF_OK;
}

/* ---------------------------------------------------------------------------------------------- */
/* Position                                                                                       */

/* Relative slack of the closure test: the triangle A, B, O4 may be degenerate
 * by this much (relative to its longest side) and is then taken as flat. */
#define LF_CLOSE_SLACK 1e-10

double lfi_link_wrap_pi(double x)
{
    double r = remainder(x, 2.0 * LFI_LINK_PI);
    if (r <= -LFI_LINK_PI) {
        r += 2.0 * LFI_LINK_PI;
    }
    return r;
}

/* Angle at the vertex between sides y and z of a triangle with sides y, z and
 * opposite side x, in [0, pi], by Kahan's stable area formula (accurate near
 * degenerate triangles). Returns -1 if the sides violate the triangle
 * inequality beyond the slack. */
static double tri_angle(double y, double z, double x)
{
    double s[3] = {x, y, z};
    /* sort descending */
    for (int i = 0; i < 2; i++) {
        for (int j = i + 1; j < 3; j++) {
            if (s[j] > s[i]) {
                double t = s[i];
                s[i] = s[j];
                s[j] = t;
            }
        }
    }
    double p = s[0], q = s[1], r = s[2];
    double f1 = p + (q + r), f2 = r - (p - q), f3 = r + (p - q), f4 = p + (q - r);
    double slack = LF_CLOSE_SLACK * p;
    if (f2 < -slack) {
        return -1.0;
    }
    if (f2 < 0.0) {
        f2 = 0.0;
    }
    double area4 = sqrt(f1 * f2 * f3 * f4); /* 4 * area */
    /* sin(angle) = 2 area / (y z); cos(angle) = (y^2 + z^2 - x^2) / (2 y z) */
    return atan2(area4, y * y + z * z - x * x);
}

/* Fill h and dh (coefficients) from angles; returns 0 if finite. */
static int coefficients(const lf_fourbar *fb, lf_fourbar_kin *k, double w2, double a2)
{
    double a = fb->crank_m, b = fb->coupler_m, c = fb->rocker_m;
    double t2 = k->theta_rad[LF_CRANK], t3 = k->theta_rad[LF_COUPLER], t4 = k->theta_rad[LF_ROCKER];
    double s34 = sin(t3 - t4);
    if (fabs(s34) < 1e-12) {
        return -1;
    }
    /* velocity: b w3 i e^{i t3} - c w4 i e^{i t4} = -a w2 i e^{i t2} */
    double w3 = a * w2 * sin(t4 - t2) / (b * s34);
    double w4 = a * w2 * sin(t2 - t3) / (c * -s34);
    /* acceleration: i b al3 e^{it3} - i c al4 e^{it4} = R,
     * R = -i a al2 e^{it2} + a w2^2 e^{it2} + b w3^2 e^{it3} - c w4^2 e^{it4};
     * al3 = -Re(R e^{-it4}) / (b sin(t3 - t4)), al4 = Re(R e^{-it3}) / (c sin(t4 - t3)). */
    double Rx =
        a * a2 * sin(t2) + a * w2 * w2 * cos(t2) + b * w3 * w3 * cos(t3) - c * w4 * w4 * cos(t4);
    double Ry =
        -a * a2 * cos(t2) + a * w2 * w2 * sin(t2) + b * w3 * w3 * sin(t3) - c * w4 * w4 * sin(t4);
    double re4 = Rx * cos(t4) + Ry * sin(t4);
    double re3 = Rx * cos(t3) + Ry * sin(t3);
    double al3 = -re4 / (b * s34);
    double al4 = re3 / (c * -s34);
    k->omega_rad_s[LF_CRANK] = w2;
    k->omega_rad_s[LF_COUPLER] = w3;
    k->omega_rad_s[LF_ROCKER] = w4;
    k->alpha_rad_s2[LF_CRANK] = a2;
    k->alpha_rad_s2[LF_COUPLER] = al3;
    k->alpha_rad_s2[LF_ROCKER] = al4;
    return 0;
}

lf_status lf_fourbar_position(const lf_fourbar *fb_in, lf_branch br, double theta2_rad,
                              lf_fourbar_kin *kin, lf_error *err)
{
    lf_status s = lf_fourbar_check(fb_in, err);
    if (s != LF_OK) {
        return s;
    }
    if (!isfinite(theta2_rad)) {
        return lf_error_set(err, LF_EINVAL, "four-bar position: input angle = %g: must be finite",
                            theta2_rad);
    }
    if (br != LF_BRANCH_OPEN && br != LF_BRANCH_CROSSED) {
        return lf_error_set(err, LF_EINVAL,
                            "four-bar position: branch = %d: must be 0 (open) or 1 "
                            "(crossed)",
                            (int)br);
    }
    lf_fourbar fbn, *fb = &fbn;
    double sc = fb_normalise(fb_in, &fbn);
    double a = fb->crank_m, b = fb->coupler_m, c = fb->rocker_m, d = fb->ground_m;
    double ax = a * cos(theta2_rad), ay = a * sin(theta2_rad);
    double ex = d - ax, ey = -ay;
    double e = hypot(ex, ey);
    double scale = a + b + c + d;
    if (e <= 1e-14 * scale) {
        return lf_error_set(err, LF_ESINGULAR,
                            "four-bar position at input angle %.6g deg: joint A coincides with the "
                            "fixed pivot O4, the coupler direction is undetermined",
                            theta2_rad * RAD2DEG);
    }
    double gam = tri_angle(b, e, c);
    if (gam < 0.0) {
        return lf_error_set(err, LF_EASSEMBLY,
                            "four-bar %g/%g/%g/%g cannot be assembled at input angle %.6g deg: "
                            "distance A-O4 = %.6g must lie in [|coupler - rocker|, coupler + "
                            "rocker] = [%.6g, %.6g]",
                            fb_in->ground_m, fb_in->crank_m, fb_in->coupler_m, fb_in->rocker_m,
                            theta2_rad * RAD2DEG, e * sc, fabs(b - c) * sc, (b + c) * sc);
    }
    double psi = atan2(ey, ex);
    double t3 = lfi_link_wrap_pi(br == LF_BRANCH_OPEN ? psi + gam : psi - gam);
    double bx = ax + b * cos(t3), by = ay + b * sin(t3);
    double t4 = atan2(by, bx - d);
    memset(kin, 0, sizeof *kin);
    kin->branch = br;
    kin->theta_rad[LF_CRANK] = theta2_rad;
    kin->theta_rad[LF_COUPLER] = t3;
    kin->theta_rad[LF_ROCKER] = t4;
    kin->ax_m = ax * sc;
    kin->ay_m = ay * sc;
    kin->bx_m = bx * sc;
    kin->by_m = by * sc;
    kin->mu_rad = fabs(remainder(t3 - t4, LFI_LINK_PI));
    double m = sin(t4 - t3);
    kin->toggle_margin = br == LF_BRANCH_OPEN ? m : -m;
    if (kin->toggle_margin < 0.0) {
        kin->toggle_margin = 0.0;
    }
    lf_fourbar_kin tmp = *kin;
    if (coefficients(fb, &tmp, 1.0, 0.0) == 0) {
        kin->h[LF_CRANK] = 1.0;
        kin->h[LF_COUPLER] = tmp.omega_rad_s[LF_COUPLER];
        kin->h[LF_ROCKER] = tmp.omega_rad_s[LF_ROCKER];
        kin->dh_per_rad[LF_COUPLER] = tmp.alpha_rad_s2[LF_COUPLER];
        kin->dh_per_rad[LF_ROCKER] = tmp.alpha_rad_s2[LF_ROCKER];
    }
    return LF_OK;
}

lf_status lf_fourbar_kinematics(const lf_fourbar *fb, lf_branch br, double theta2_rad,
                                double omega2_rad_s, double alpha2_rad_s2, lf_fourbar_kin *kin,
                                lf_error *err)
{
    if (!isfinite(omega2_rad_s) || !isfinite(alpha2_rad_s2)) {
        return lf_error_set(err, LF_EINVAL,
                            "four-bar kinematics: input rate = %g rad/s, acceleration = %g "
                            "rad/s^2: must be finite",
                            omega2_rad_s, alpha2_rad_s2);
    }
    lf_status s = lf_fourbar_position(fb, br, theta2_rad, kin, err);
    if (s != LF_OK) {
        return s;
    }
    lf_fourbar fbn;
    fb_normalise(fb, &fbn); /* the rates depend on ratios of lengths only */
    if (coefficients(&fbn, kin, omega2_rad_s, alpha2_rad_s2) != 0) {
        return lf_error_set(err, LF_ESINGULAR,
                            "four-bar kinematics at input angle %.6g deg: coupler and rocker are "
                            "collinear (toggle, |sin(theta3 - theta4)| = %.3g), rates unbounded",
                            theta2_rad * RAD2DEG,
                            fabs(sin(kin->theta_rad[LF_COUPLER] - kin->theta_rad[LF_ROCKER])));
    }
    for (int k = LF_COUPLER; k <= LF_ROCKER; k++) {
        if (!isfinite(kin->omega_rad_s[k]) || !isfinite(kin->alpha_rad_s2[k])) {
            return lf_error_set(err, LF_EINVAL,
                                "four-bar kinematics at input angle %.6g deg: input rate = %g "
                                "rad/s, acceleration = %g rad/s^2 give a %s rate %g rad/s and "
                                "acceleration %g rad/s^2 beyond the double range: reduce the "
                                "input rate or acceleration",
                                theta2_rad * RAD2DEG, omega2_rad_s, alpha2_rad_s2, lfi_link_name(k),
                                kin->omega_rad_s[k], kin->alpha_rad_s2[k]);
        }
    }
    return LF_OK;
}

/* P = S + p e^{i(th + de)}, with S's first and second "rates" (sv, sa) and the
 * link's (w, al): V = Sv + i w q, A = Sa + (i al - w^2) q, q = p e^{i(th+de)}. */
static void carry(double sx, double sy, double svx, double svy, double sax, double say, double th,
                  double w, double al, double p, double de, double *x, double *y, double *vx,
                  double *vy, double *axo, double *ayo)
{
    double qx = p * cos(th + de), qy = p * sin(th + de);
    *x = sx + qx;
    *y = sy + qy;
    *vx = svx - w * qy;
    *vy = svy + w * qx;
    *axo = sax - al * qy - w * w * qx;
    *ayo = say + al * qx - w * w * qy;
}

lf_status lf_fourbar_link_point(const lf_fourbar *fb, const lf_fourbar_kin *kin, int link,
                                double p_m, double delta_rad, lf_point_kin *pt, lf_error *err)
{
    if (link < LF_GROUND || link > LF_ROCKER) {
        return lf_error_set(err, LF_EINVAL, "link point: link = %d: must be 1..4", link);
    }
    if (!isfinite(p_m) || !isfinite(delta_rad)) {
        return lf_error_set(err, LF_EINVAL, "link point: p = %g, delta = %g rad: must be finite",
                            p_m, delta_rad);
    }
    lf_status st = lf_fourbar_check(fb, err);
    if (st != LF_OK) {
        return st;
    }
    if (!kin) {
        return lf_error_set(err, LF_EINVAL, "link point: no kinematic state given (NULL)");
    }
    /* the state must be one lf_fourbar_position/kinematics can produce: all finite */
    static const char *const fields[] = {"theta_rad", "omega_rad_s", "alpha_rad_s2", "h",
                                         "dh_per_rad"};
    for (int k = LF_GROUND; k <= LF_ROCKER; k++) {
        const double v[5] = {kin->theta_rad[k], kin->omega_rad_s[k], kin->alpha_rad_s2[k],
                             kin->h[k], kin->dh_per_rad[k]};
        for (int f = 0; f < 5; f++) {
            if (!isfinite(v[f])) {
                return lf_error_set(err, LF_EINVAL,
                                    "link point: kinematic state %s[%d] (%s) = %g: must be finite",
                                    fields[f], k, lfi_link_name(k), v[f]);
            }
        }
    }
    if (!isfinite(kin->ax_m) || !isfinite(kin->ay_m)) {
        return lf_error_set(err, LF_EINVAL,
                            "link point: kinematic state joint A = (%g, %g): must be finite",
                            kin->ax_m, kin->ay_m);
    }
    double a = fb->crank_m, t2 = kin->theta_rad[LF_CRANK];
    double w2 = kin->omega_rad_s[LF_CRANK], al2 = kin->alpha_rad_s2[LF_CRANK];
    double sx = 0, sy = 0, svx = 0, svy = 0, sax = 0, say = 0; /* base joint rates */
    double skx = 0, sky = 0, sdkx = 0, sdky = 0;               /* base joint coefficients */
    switch (link) {
    case LF_GROUND:
    case LF_CRANK: break;
    case LF_ROCKER: sx = fb->ground_m; break;
    case LF_COUPLER: {
        sx = kin->ax_m;
        sy = kin->ay_m;
        double dx, dy;
        carry(0, 0, 0, 0, 0, 0, t2, w2, al2, a, 0, &dx, &dy, &svx, &svy, &sax, &say);
        carry(0, 0, 0, 0, 0, 0, t2, 1.0, 0.0, a, 0, &dx, &dy, &skx, &sky, &sdkx, &sdky);
        break;
    }
    }
    double th = kin->theta_rad[link];
    carry(sx, sy, svx, svy, sax, say, th, kin->omega_rad_s[link], kin->alpha_rad_s2[link], p_m,
          delta_rad, &pt->x_m, &pt->y_m, &pt->vx_m_s, &pt->vy_m_s, &pt->ax_m_s2, &pt->ay_m_s2);
    double x, y;
    carry(sx, sy, skx, sky, sdkx, sdky, th, kin->h[link], kin->dh_per_rad[link], p_m, delta_rad, &x,
          &y, &pt->kx_m, &pt->ky_m, &pt->dkx_m, &pt->dky_m);
    const double out[10] = {pt->x_m,     pt->y_m,  pt->vx_m_s, pt->vy_m_s, pt->ax_m_s2,
                            pt->ay_m_s2, pt->kx_m, pt->ky_m,   pt->dkx_m,  pt->dky_m};
    for (int i = 0; i < 10; i++) {
        if (!isfinite(out[i])) {
            return lf_error_set(err, LF_EINVAL,
                                "link point: p = %g on the %s gives a position, velocity or "
                                "acceleration beyond the double range: reduce p or the rates",
                                p_m, lfi_link_name(link));
        }
    }
    return LF_OK;
}

/* ---------------------------------------------------------------------------------------------- */
/* Range, toggles, limits                                                                         */

/* Bounds on cos(theta2) for closure: lo <= cos th2 <= hi. */
static void cos_bounds(const lf_fourbar *fb_in, double *lo, double *hi)
{
    lf_fourbar fbn, *fb = &fbn;
    fb_normalise(fb_in, &fbn);
    double a = fb->crank_m, b = fb->coupler_m, c = fb->rocker_m, d = fb->ground_m;
    double den = 2.0 * a * d;
    *lo = (a * a + d * d - (b + c) * (b + c)) / den;
    *hi = (a * a + d * d - (b - c) * (b - c)) / den;
}

#define LF_RANGE_SLACK 1e-12

int lf_fourbar_assemblable(const lf_fourbar *fb, double theta2_rad)
{
    if (lf_fourbar_check(fb, NULL) != LF_OK || !isfinite(theta2_rad)) {
        return 0;
    }
    double lo, hi, cs = cos(theta2_rad);
    cos_bounds(fb, &lo, &hi);
    return cs >= lo - LF_RANGE_SLACK && cs <= hi + LF_RANGE_SLACK;
}

lf_status lf_fourbar_range_of(const lf_fourbar *fb_in, lf_fourbar_range *r, lf_error *err)
{
    lf_status s = lf_fourbar_check(fb_in, err);
    if (s != LF_OK) {
        return s;
    }
    /* every result is an angle: work on the normalised chain */
    lf_fourbar fbn, *fb = &fbn;
    fb_normalise(fb_in, &fbn);
    memset(r, 0, sizeof *r);
    double lo, hi;
    cos_bounds(fb, &lo, &hi);
    int through0 = hi >= 1.0 - LF_RANGE_SLACK;
    int throughpi = lo <= -1.0 + LF_RANGE_SLACK;
    if (lo > 1.0 + LF_RANGE_SLACK || hi < -1.0 - LF_RANGE_SLACK) {
        r->nintervals = 0;
    } else if (through0 && throughpi) {
        r->full_rotation = 1;
        r->nintervals = 1;
        r->lo_rad[0] = -LFI_LINK_PI;
        r->hi_rad[0] = LFI_LINK_PI;
        /* change points (branches meet while the input keeps turning) */
        if (fabs(hi - 1.0) <= LF_RANGE_SLACK) {
            r->toggle_rad[r->ntoggles++] = 0.0;
        }
        if (fabs(lo + 1.0) <= LF_RANGE_SLACK) {
            r->toggle_rad[r->ntoggles++] = LFI_LINK_PI;
        }
    } else if (through0) {
        double t = acos(fmax(-1.0, fmin(1.0, lo)));
        r->nintervals = 1;
        r->lo_rad[0] = -t;
        r->hi_rad[0] = t;
        r->toggle_rad[r->ntoggles++] = -t;
        r->toggle_rad[r->ntoggles++] = t;
        if (fabs(hi - 1.0) <= LF_RANGE_SLACK) {
            r->toggle_rad[r->ntoggles++] = 0.0;
        }
    } else if (throughpi) {
        double t = acos(fmax(-1.0, fmin(1.0, hi)));
        r->nintervals = 1;
        r->lo_rad[0] = t;
        r->hi_rad[0] = 2.0 * LFI_LINK_PI - t;
        r->toggle_rad[r->ntoggles++] = t;
        r->toggle_rad[r->ntoggles++] = 2.0 * LFI_LINK_PI - t;
        if (fabs(lo + 1.0) <= LF_RANGE_SLACK) {
            r->toggle_rad[r->ntoggles++] = LFI_LINK_PI;
        }
    } else {
        double t1 = acos(fmax(-1.0, fmin(1.0, hi))), t2 = acos(fmax(-1.0, fmin(1.0, lo)));
        r->nintervals = 2;
        r->lo_rad[0] = t1;
        r->hi_rad[0] = t2;
        r->lo_rad[1] = 2.0 * LFI_LINK_PI - t2;
        r->hi_rad[1] = 2.0 * LFI_LINK_PI - t1;
        r->toggle_rad[r->ntoggles++] = t1;
        r->toggle_rad[r->ntoggles++] = t2;
        r->toggle_rad[r->ntoggles++] = 2.0 * LFI_LINK_PI - t2;
        r->toggle_rad[r->ntoggles++] = 2.0 * LFI_LINK_PI - t1;
    }

    /* Output limits: crank and coupler collinear, O2B = a + b or |b - a|. */
    double a = fb->crank_m, b = fb->coupler_m, c = fb->rocker_m, d = fb->ground_m;
    for (int ext = 1; ext >= 0; ext--) {
        double rr = ext ? a + b : fabs(b - a);
        if (rr <= 1e-14 * (a + b + c + d)) {
            continue;
        }
        double cphi = (rr * rr + d * d - c * c) / (2.0 * rr * d);
        if (cphi > 1.0 + LF_RANGE_SLACK || cphi < -1.0 - LF_RANGE_SLACK) {
            continue;
        }
        double phi = acos(fmax(-1.0, fmin(1.0, cphi)));
        int nsol = phi > 0.0 && phi < LFI_LINK_PI ? 2 : 1;
        for (int sgn = 0; sgn < nsol; sgn++) {
            double ang = sgn ? -phi : phi; /* direction of O2->B */
            double bx = rr * cos(ang), by = rr * sin(ang);
            double t2 = (ext || a > b) ? ang : ang + LFI_LINK_PI;
            t2 = lfi_link_wrap_pi(t2);
            double t4 = atan2(by, bx - d);
            /* which branch holds this pose */
            int found = 0;
            for (int br = 0; br < 2 && !found; br++) {
                lf_fourbar_kin k;
                if (lf_fourbar_position(fb, (lf_branch)br, t2, &k, NULL) != LF_OK) {
                    continue;
                }
                if (hypot(k.bx_m - bx, k.by_m - by) <= 1e-7 * (a + b + c + d)) {
                    found = 1;
                    if (r->nlimits < 4) {
                        int i = r->nlimits++;
                        /* express the input angle in the turn of its range interval */
                        for (int q = 0; q < r->nintervals && !r->full_rotation; q++) {
                            double u = t2;
                            while (u < r->lo_rad[q] - 1e-9) {
                                u += 2.0 * LFI_LINK_PI;
                            }
                            if (u <= r->hi_rad[q] + 1e-9) {
                                t2 = u;
                            }
                        }
                        r->limit_theta2_rad[i] = t2;
                        r->limit_theta4_rad[i] = t4;
                        r->limit_branch[i] = (lf_branch)br;
                        r->limit_extended[i] = ext;
                    }
                }
            }
        }
    }
    return LF_OK;
}

/* ---------------------------------------------------------------------------------------------- */
/* Tracker                                                                                        */

lf_status lf_fourbar_track_init(lf_fourbar_tracker *t, const lf_fourbar *fb, lf_branch br,
                                double theta2_rad, lf_error *err)
{
    lf_fourbar_kin k;
    lf_status s = lf_fourbar_position(fb, br, theta2_rad, &k, err);
    if (s != LF_OK) {
        return s;
    }
    memset(t, 0, sizeof *t);
    t->fb = *fb;
    t->branch = br;
    t->theta2_rad = theta2_rad;
    t->toggle_tol = 1e-9;
    t->kin = k;
    return LF_OK;
}

/* 1 if the closed interval [u, v] (u <= v) contains x + 2 pi n for some n. */
static int arc_contains(double u, double v, double x)
{
    double n = ceil((u - x) / (2.0 * LFI_LINK_PI));
    return x + n * 2.0 * LFI_LINK_PI <= v;
}

lf_status lf_fourbar_track(lf_fourbar_tracker *t, double theta2_rad, lf_fourbar_kin *kin,
                           unsigned *events, lf_error *err)
{
    unsigned ev = 0;
    if (events) {
        *events = 0;
    }
    lf_fourbar_kin k;
    lf_status s = lf_fourbar_position(&t->fb, t->branch, theta2_rad, &k, err);
    if (s != LF_OK) {
        return s;
    }
    double prev = t->theta2_rad, step = theta2_rad - prev;
    double u = fmin(prev, theta2_rad), v = fmax(prev, theta2_rad);
    /* the swept arc must stay assemblable: max/min of cos over it */
    double lo, hi;
    cos_bounds(&t->fb, &lo, &hi);
    double cmax = arc_contains(u, v, 0.0) ? 1.0 : fmax(cos(u), cos(v));
    double cmin = arc_contains(u, v, LFI_LINK_PI) ? -1.0 : fmin(cos(u), cos(v));
    if (cmax > hi + LF_RANGE_SLACK || cmin < lo - LF_RANGE_SLACK) {
        return lf_error_set(err, LF_EASSEMBLY,
                            "four-bar tracking: the step of the input from %.6g deg to %.6g deg "
                            "passes through angles where the chain cannot be assembled (a toggle "
                            "is crossed); use smaller steps or reverse at the toggle",
                            prev * RAD2DEG, theta2_rad * RAD2DEG);
    }
    lf_fourbar_range r;
    if (lf_fourbar_range_of(&t->fb, &r, NULL) == LF_OK) {
        for (int i = 0; i < r.ntoggles; i++) {
            int at_start = fabs(lfi_link_wrap_pi(prev - r.toggle_rad[i])) <= 1e-12;
            if (step != 0.0 && !at_start && arc_contains(u, v, r.toggle_rad[i])) {
                ev |= LF_TRACK_TOGGLE;
            }
        }
    }
    if (k.toggle_margin <= t->toggle_tol) {
        ev |= LF_TRACK_TOGGLE;
    }
    if (step != 0.0 && t->last_step_rad != 0.0 && (step > 0.0) != (t->last_step_rad > 0.0)) {
        ev |= LF_TRACK_REVERSED;
    }
    if (ev & LF_TRACK_TOGGLE) {
        t->ntoggles_passed++;
    }
    if (step != 0.0) {
        t->last_step_rad = step;
    }
    t->theta2_rad = theta2_rad;
    t->kin = k;
    if (kin) {
        *kin = k;
    }
    if (events) {
        *events = ev;
    }
    return LF_OK;
}

int lf_fourbar_coupler_curve(const lf_fourbar *fb, lf_branch br, double p_m, double delta3_rad,
                             double theta_from_rad, double theta_to_rad, int n, double *x_m,
                             double *y_m)
{
    int m = 0;
    for (int i = 0; i < n; i++) {
        double t =
            n > 1 ? theta_from_rad + (theta_to_rad - theta_from_rad) * i / (n - 1) : theta_from_rad;
        lf_fourbar_kin k;
        lf_point_kin pt;
        if (lf_fourbar_position(fb, br, t, &k, NULL) != LF_OK) {
            continue;
        }
        if (lf_fourbar_link_point(fb, &k, LF_COUPLER, p_m, delta3_rad, &pt, NULL) != LF_OK) {
            continue;
        }
        x_m[m] = pt.x_m;
        y_m[m] = pt.y_m;
        m++;
    }
    return m;
}
