/* SPDX-License-Identifier: MIT */
/* The vehicle as a closed chain: stroke analysis, chain build (masses x
 * legs, spring law resolved), kinematics of every body in the world in the
 * generalised coordinates (th2, psi), the one-degree-of-freedom Lagrange
 * terms of spec §4.7 (J, J', Q), the two-degree-of-freedom terms (foot free
 * about its toe, Kane's form), the ground reaction F = sum m (a - g) - F_ext
 * and the Newton-Euler joint forces (Norton ch.11, spec §4.7). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "leap/leap_internal.h"
#include "numeric/linalg.h"

#define DEG (LFI_LEAP_PI / 180.0)

/* ---- stroke -------------------------------------------------------------------------------- */

static void range_text(const lf_fourbar *fb, char *buf, size_t n)
{
    lf_fourbar_range r;
    if (lf_fourbar_range_of(fb, &r, NULL) != LF_OK || r.nintervals == 0) {
        snprintf(buf, n, "none");
        return;
    }
    if (r.full_rotation) {
        snprintf(buf, n, "all (the crank turns fully)");
        return;
    }
    if (r.nintervals == 1) {
        snprintf(buf, n, "[%.3f, %.3f] deg", r.lo_rad[0] / DEG, r.hi_rad[0] / DEG);
    } else {
        snprintf(buf, n, "[%.3f, %.3f] and [%.3f, %.3f] deg", r.lo_rad[0] / DEG, r.hi_rad[0] / DEG,
                 r.lo_rad[1] / DEG, r.hi_rad[1] / DEG);
    }
}

/* A value printed with two decimals, without a "-0.00". */
static double shown(double x)
{
    return fabs(x) < 0.005 ? 0.0 : x;
}

/* Transmission angle at th2, or -1 if the chain cannot close there. */
static double mu_at(const lf_fourbar *fb, lf_branch br, double th2, lf_fourbar_kin *k)
{
    if (lf_fourbar_position(fb, br, th2, k, NULL) != LF_OK) {
        return -1.0;
    }
    return k->mu_rad;
}

/* Local minimum of mu near th (scan +-1 step at fine resolution). */
static double refine_min(const lf_fourbar *fb, lf_branch br, double th, double step, double *mu)
{
    lf_fourbar_kin k;
    double best = th, bm = mu_at(fb, br, th, &k);
    for (int pass = 0; pass < 3; pass++) {
        double lo = best - step, sub = step / 50.0;
        for (int i = 0; i <= 100; i++) {
            double x = lo + i * sub, m = mu_at(fb, br, x, &k);
            if (m >= 0.0 && m < bm) {
                bm = m;
                best = x;
            }
        }
        step = sub;
    }
    *mu = bm;
    return best;
}

lf_status lfi_leap_stroke_of(const lf_leg_def *leg, const lf_leap_def *leap, lfi_leap_stroke *st,
                             lf_error *err)
{
    memset(st, 0, sizeof *st);
    lf_fourbar fb;
    lf_leg_fourbar(leg, &fb);
    lf_branch br = (lf_branch)leg->branch;
    char rng[160];
    lf_fourbar_kin k0, k;
    st->crouch_rad = leap->crouch_rad;
    st->stop_req_rad = leap->stop_rad;
    st->dir = leap->stop_rad > leap->crouch_rad ? 1 : -1;
    if (lf_fourbar_position(&fb, br, leap->crouch_rad, &k0, NULL) != LF_OK) {
        range_text(&fb, rng, sizeof rng);
        return lf_error_set(err, LF_EASSEMBLY,
                            "[leap] crouch_rad = %g rad (%.3f deg): the leg cannot be assembled "
                            "at this crank angle; assemblable crank angles: %s",
                            leap->crouch_rad, leap->crouch_rad / DEG, rng);
    }
    if (k0.mu_rad < leap->collinear_mu_rad) {
        return lf_error_set(err, LF_ESINGULAR,
                            "[leap] crouch_rad = %g rad (%.3f deg): the crouch pose is collinear "
                            "(transmission angle %.3f deg < collinear_mu_rad = %.3f deg), where "
                            "the leg cannot be driven; choose another crouch",
                            leap->crouch_rad, leap->crouch_rad / DEG, k0.mu_rad / DEG,
                            leap->collinear_mu_rad / DEG);
    }
    /* Scan the stroke, up to a margin beyond the requested stop. */
    const double step = 0.05 * DEG;
    double span = fabs(leap->stop_rad - leap->crouch_rad) + leap->stop_margin_rad;
    int n = (int)ceil(span / step);
    double prev_th[5], turn[5] = {0};
    for (int l = 0; l < 5; l++) {
        prev_th[l] = k0.theta_rad[l];
    }
    double mu_prev = k0.mu_rad, mu_prev2 = k0.mu_rad;
    double reach_end = NAN; /* first pose beyond which the chain cannot close */
    for (int i = 1; i <= n; i++) {
        double th = leap->crouch_rad + st->dir * fmin(i * step, span);
        int before_stop = st->dir * (th - leap->stop_rad) <= 0.0;
        double mu = mu_at(&fb, br, th, &k);
        if (mu < 0.0) {
            if (before_stop) {
                range_text(&fb, rng, sizeof rng);
                return lf_error_set(err, LF_EASSEMBLY,
                                    "[leap] the stroke from crouch_rad = %.3f deg to stop_rad = "
                                    "%.3f deg leaves the assemblable range at %.3f deg; "
                                    "assemblable crank angles: %s",
                                    leap->crouch_rad / DEG, leap->stop_rad / DEG, th / DEG, rng);
            }
            reach_end = th - st->dir * step;
            break;
        }
        for (int l = LF_COUPLER; l <= LF_ROCKER; l++) {
            turn[l] += lfi_leap_wrap(k.theta_rad[l] - prev_th[l]);
            prev_th[l] = k.theta_rad[l];
            if (before_stop && fabs(turn[l]) > st->max_turn_rad[l]) {
                st->max_turn_rad[l] = fabs(turn[l]);
            }
        }
        /* a collinear pose: a local minimum of mu below the threshold */
        if (!st->has_collinear && mu_prev < leap->collinear_mu_rad && mu_prev <= mu_prev2 &&
            mu_prev <= mu) {
            double th_prev = th - st->dir * step, m;
            st->collinear_rad = refine_min(&fb, br, th_prev, step, &m);
            st->collinear_mu_rad = m;
            st->has_collinear = 1;
        }
        mu_prev2 = mu_prev;
        mu_prev = mu;
    }
    if (!st->has_collinear && (mu_prev < leap->collinear_mu_rad || isfinite(reach_end))) {
        /* the stroke ends at (or runs into) a toggle */
        double th_end = isfinite(reach_end) ? reach_end : leap->crouch_rad + st->dir * span;
        st->has_collinear = 1;
        st->collinear_rad = th_end;
        st->collinear_mu_rad = mu_at(&fb, br, th_end, &k);
        if (st->collinear_mu_rad < 0.0) {
            st->collinear_mu_rad = 0.0;
        }
    }
    st->stop_rad = leap->stop_rad;
    if (st->has_collinear) {
        double limit = st->collinear_rad - st->dir * leap->stop_margin_rad;
        if (st->dir * (limit - leap->stop_rad) < 0.0) {
            st->stop_rad = limit;
            st->stop_moved = 1;
            if (st->dir * (limit - leap->crouch_rad) <= 0.0) {
                return lf_error_set(err, LF_ESINGULAR,
                                    "[leap] a collinear pose at crank angle %.3f deg "
                                    "(transmission angle %.3f deg) lies within stop_margin_rad = "
                                    "%.3f deg of the crouch at %.3f deg: no stroke is left",
                                    st->collinear_rad / DEG, st->collinear_mu_rad / DEG,
                                    leap->stop_margin_rad / DEG, leap->crouch_rad / DEG);
            }
            snprintf(st->note, sizeof st->note,
                     "the requested stop at %.2f deg is within %.2f deg of a collinear pose at "
                     "%.2f deg (transmission angle %.3f deg), where the one-degree-of-freedom "
                     "equation is singular (spec 3.1); the mechanical stop is placed at %.2f deg",
                     shown(leap->stop_rad / DEG), leap->stop_margin_rad / DEG,
                     shown(st->collinear_rad / DEG), st->collinear_mu_rad / DEG,
                     shown(st->stop_rad / DEG));
        }
    }
    /* smallest transmission angle over the effective stroke */
    st->mu_min_rad = k0.mu_rad;
    int m = (int)ceil(fabs(st->stop_rad - leap->crouch_rad) / step);
    for (int i = 1; i <= m; i++) {
        double th =
            leap->crouch_rad + st->dir * fmin(i * step, fabs(st->stop_rad - st->crouch_rad));
        double mu = mu_at(&fb, br, th, &k);
        if (mu >= 0.0 && mu < st->mu_min_rad) {
            st->mu_min_rad = mu;
        }
    }
    return LF_OK;
}

/* ---- spring law ------------------------------------------------------------------------------ */

/* A table length the law can use: 0 (linear) or 2..LF_SPRING_TABLE_MAX points. */
static int ntable_ok(int n)
{
    return n == 0 || (n >= 2 && n <= LF_SPRING_TABLE_MAX);
}

static lf_status check_chain(const lf_leap_chain *c, lf_error *err)
{
    if (!c) {
        return lf_error_set(err, LF_EINVAL, "leap: no chain given (NULL)");
    }
    if (!ntable_ok(c->ntable)) {
        return lf_error_set(err, LF_EINVAL,
                            "leap: chain spring table ntable = %d points: must be 0 (linear law) "
                            "or 2 to %d (build the chain with lf_leap_chain_build)",
                            c->ntable, LF_SPRING_TABLE_MAX);
    }
    return LF_OK;
}

void lf_leap_spring_law(const lf_leap_chain *c, double w, double *torque, double *energy)
{
    double T, V;
    if (!ntable_ok(c->ntable)) {
        /* the table arrays hold LF_SPRING_TABLE_MAX points: no law to evaluate */
        T = V = NAN;
    } else if (c->ntable == 0) {
        T = c->spring_k_Nm_per_radian * w;
        V = 0.5 * c->spring_k_Nm_per_radian * w * w;
    } else if (w <= 0.0) {
        /* below rest: the first segment's slope, continued */
        double s = c->table_torque_Nm[1] / c->table_twist_rad[1];
        T = s * w;
        V = 0.5 * s * w * w;
    } else {
        int i = 0;
        while (i < c->ntable - 2 && w > c->table_twist_rad[i + 1]) {
            i++;
        }
        double w0 = c->table_twist_rad[i], w1 = c->table_twist_rad[i + 1];
        double T0 = c->table_torque_Nm[i], T1 = c->table_torque_Nm[i + 1];
        double s = (T1 - T0) / (w1 - w0), dw = w - w0;
        T = T0 + s * dw;
        V = c->table_energy_J[i] + T0 * dw + 0.5 * s * dw * dw;
    }
    if (torque) {
        *torque = T;
    }
    if (energy) {
        *energy = V;
    }
}

/* Twist at which the law (per-leg table or k) reaches @p torque (first crossing). */
static lf_status twist_for_torque(const lf_spring_def *s, double torque, double *w, lf_error *err)
{
    if (s->ntwist == 0) {
        *w = torque / s->stiffness_Nm_per_radian;
        return LF_OK;
    }
    for (int i = 1; i < s->ntwist; i++) {
        double T0 = s->torque_Nm[i - 1], T1 = s->torque_Nm[i];
        if (T1 >= torque && T1 > T0) {
            *w = s->twist_rad[i - 1] +
                 (torque - T0) / (T1 - T0) * (s->twist_rad[i] - s->twist_rad[i - 1]);
            return LF_OK;
        }
    }
    return lf_error_set(err, LF_EINVAL,
                        "[spring] preload_torque_Nm = %g N*m is never reached by the torque table "
                        "(largest torque %g N*m)",
                        torque, s->torque_Nm[s->ntwist - 1]);
}

static double joint_angle_raw(int joint, const lf_fourbar_kin *k, double *dphi)
{
    const double *t = k->theta_rad, *h = k->h;
    switch (joint) {
    case LF_JOINT_A: *dphi = h[LF_COUPLER] - 1.0; return t[LF_COUPLER] - t[LF_CRANK];
    case LF_JOINT_B: *dphi = h[LF_ROCKER] - h[LF_COUPLER]; return t[LF_ROCKER] - t[LF_COUPLER];
    case LF_JOINT_O4: *dphi = h[LF_ROCKER]; return t[LF_ROCKER];
    default: *dphi = 1.0; return t[LF_CRANK];
    }
}

void lf_leap_spring_angle(const lf_leap_chain *c, const lf_fourbar_kin *kin, double *phi,
                          double *dphi)
{
    double d, raw = joint_angle_raw(c->spring_joint, kin, &d);
    if (c->spring_joint == LF_JOINT_O2) {
        *phi = raw; /* the crank angle is continuous */
    } else {
        *phi = c->spring_phi0_rad + lfi_leap_wrap(raw - c->spring_phi0_rad);
    }
    if (dphi) {
        *dphi = d;
    }
}

/* ---- chain build ----------------------------------------------------------------------------- */

lf_status lfi_leap_setup(const lf_leg_def *leg, const lf_body_def *body,
                         const lf_spring_def *spring, const lf_leap_def *leap, lf_leap_chain *c,
                         lfi_leap_stroke *st, lf_error *err)
{
    lf_status s = lfi_leap_check_defs(leg, body, spring, leap, err);
    if (s == LF_OK) {
        s = lfi_leap_stroke_of(leg, leap, st, err);
    }
    if (s != LF_OK) {
        return s;
    }
    memset(c, 0, sizeof *c);
    lf_leg_fourbar(leg, &c->fb);
    c->branch = (lf_branch)leg->branch;
    c->crouch_rad = leap->crouch_rad;
    c->stop_rad = st->stop_rad;
    c->stroke_dir = st->dir;
    lf_leg_mass lm;
    s = lf_leg_masses(leg, &lm, err);
    if (s != LF_OK) {
        return s;
    }
    double nl = (double)leap->legs;
    for (int l = LF_GROUND; l <= LF_ROCKER; l++) {
        c->m[l] = lm.link[l];
        c->m[l].mass_kg *= nl;
        c->m[l].inertia_kg_m2 *= nl;
        c->m[l].tube_kg *= nl;
    }
    lf_link_mass *bm = &c->m[LF_CHAIN_BODY];
    bm->mass_kg = body->mass_kg;
    bm->inertia_kg_m2 = body->pitch_inertia_kg_m2;
    bm->com_x_m = body->com_x_m;
    bm->com_y_m = body->com_y_m;
    bm->com_p_m = hypot(body->com_x_m, body->com_y_m);
    bm->com_delta_rad = atan2(body->com_y_m, body->com_x_m);
    c->body_pitch_offset_rad = body->pitch_offset_rad;

    /* spring: joint angle and its direction at the crouch */
    c->spring_joint = spring->joint;
    lf_fourbar_kin k0;
    s = lf_fourbar_position(&c->fb, c->branch, leap->crouch_rad, &k0, err);
    if (s != LF_OK) {
        return s;
    }
    double dphi, phi0 = joint_angle_raw(spring->joint, &k0, &dphi);
    if (spring->joint != LF_JOINT_O2) {
        phi0 = lfi_leap_wrap(phi0);
        int link = spring->joint == LF_JOINT_A ? LF_COUPLER : LF_ROCKER;
        double turn = fmax(st->max_turn_rad[LF_COUPLER], st->max_turn_rad[LF_ROCKER]);
        (void)link;
        if (turn >= LFI_LEAP_PI - 1e-6) {
            return lf_error_set(err, LF_EINVAL,
                                "[spring] joint = %s: the coupler or rocker turns %.1f deg over "
                                "the stroke; a spring in this joint needs less than 180 deg "
                                "(put it at O2)",
                                lf_spring_joint_name(spring->joint), turn / DEG);
        }
    }
    c->spring_phi0_rad = phi0;
    if (!(fabs(dphi) > 1e-9)) {
        return lf_error_set(err, LF_ESINGULAR,
                            "[spring] joint = %s does not turn when the crank moves at the crouch "
                            "(d phi / d th2 = %g): a spring there cannot drive the leg",
                            lf_spring_joint_name(spring->joint), dphi);
    }
    c->spring_dir = (st->dir * dphi > 0.0) ? 1 : -1;
    double w0 = spring->windup_rad;
    if (spring->preload == LF_PRELOAD_TORQUE) {
        s = twist_for_torque(spring, spring->preload_torque_Nm, &w0, err);
        if (s != LF_OK) {
            return s;
        }
    } else if (spring->preload == LF_PRELOAD_REST) {
        w0 = c->spring_dir * (spring->rest_angle_rad - phi0);
        if (!(w0 > 0.0)) {
            return lf_error_set(err, LF_EINVAL,
                                "[spring] rest_angle_rad = %g rad: the joint angle at the crouch "
                                "is %g rad and extending moves it towards %s values, so the rest "
                                "angle must lie on that side (twist %g rad must be > 0)",
                                spring->rest_angle_rad, phi0,
                                c->spring_dir > 0 ? "larger" : "smaller", w0);
        }
    }
    c->spring_rest_rad = phi0 + c->spring_dir * w0;
    c->spring_k_Nm_per_radian = spring->stiffness_Nm_per_radian * nl;
    c->damping_Nms_per_radian = spring->damping_Nms_per_radian * nl;
    c->ntable = spring->ntwist;
    for (int i = 0; i < c->ntable; i++) {
        c->table_twist_rad[i] = spring->twist_rad[i];
        c->table_torque_Nm[i] = spring->torque_Nm[i] * nl;
        c->table_energy_J[i] = i == 0
                                   ? 0.0
                                   : c->table_energy_J[i - 1] +
                                         0.5 * (c->table_torque_Nm[i - 1] + c->table_torque_Nm[i]) *
                                             (c->table_twist_rad[i] - c->table_twist_rad[i - 1]);
    }

    c->foot_angle_rad = leap->foot_angle_rad;
    c->o2_x_m = 0.0;
    c->o2_z_m = leap->joint_height_m;
    c->toe_x_m = leap->toe_x_m;
    c->heel_x_m = leap->heel_x_m;
    c->foot_mode = leap->foot_mode;
    c->g_m_s2 = LF_G0;
    c->friction = leap->friction;
    c->slip = leap->slip;
    c->friction_kinetic = leap->friction * leap->friction_kinetic_ratio;

    /* the crouch pose must stand above the ground */
    lf_leap_pose p;
    s = lf_leap_chain_pose(c, leap->crouch_rad, 0.0, &p, err);
    if (s != LF_OK) {
        return s;
    }
    const char *names[] = {"joint A", "joint B", "joint O4", "the body CoM"};
    const double *zs[] = {p.a, p.b, p.o4, p.body};
    for (int i = 0; i < 4; i++) {
        if (zs[i][1] < -1e-9) {
            return lf_error_set(err, LF_EINVAL,
                                "[leap] at the crouch (crank %.2f deg, foot_angle_rad = %.2f deg) "
                                "%s is %.2f mm below the ground: change foot_angle_rad, "
                                "joint_height_m or the crouch",
                                leap->crouch_rad / DEG, leap->foot_angle_rad / DEG, names[i],
                                -zs[i][1] * 1e3);
        }
    }
    return LF_OK;
}

lf_status lf_leap_chain_build(const lf_leg_def *leg, const lf_body_def *body,
                              const lf_spring_def *spring, const lf_leap_def *leap,
                              lf_leap_chain *c, lf_error *err)
{
    lfi_leap_stroke st;
    return lfi_leap_setup(leg, body, spring, leap, c, &st, err);
}

lf_status lf_leap_validate(const lf_leg_def *leg, const lf_body_def *body,
                           const lf_spring_def *spring, const lf_leap_def *leap, lf_error *err)
{
    lf_leap_chain c;
    return lf_leap_chain_build(leg, body, spring, leap, &c, err);
}

/* ---- kinematics in the world ------------------------------------------------------------------
 */

double complex lfi_leap_world(const lf_leap_chain *c, double complex rf, double psi)
{
    double complex T = c->toe_x_m;
    double complex c0 = CMPLX(c->o2_x_m, c->o2_z_m) - T;
    return T + cexp(I * psi) * (c0 + cexp(I * c->foot_angle_rad) * rf);
}

int lfi_leap_heel_lift_dir(const lf_leap_chain *c)
{
    /* heel height = Im(e^{i psi} (H - T)), d/dpsi at 0 = H_x - T_x */
    return (c->heel_x_m - c->toe_x_m) >= 0.0 ? 1 : -1;
}

lf_status lfi_leap_eval(const lf_leap_chain *c, double th2, double psi, double w2, double wpsi,
                        lfi_leap_ev *e, lf_error *err)
{
    lf_status s = check_chain(c, err);
    if (s != LF_OK) {
        return s;
    }
    s = lf_fourbar_position(&c->fb, c->branch, th2, &e->kin, err);
    if (s != LF_OK) {
        return s;
    }
    if (!(e->kin.toggle_margin > 1e-12) || !isfinite(e->kin.h[LF_COUPLER]) ||
        !isfinite(e->kin.dh_per_rad[LF_ROCKER])) {
        return lf_error_set(err, LF_ESINGULAR,
                            "leap: the leg is at a toggle at crank angle %.6f deg (coupler and "
                            "rocker collinear): the one-degree-of-freedom equation is singular",
                            th2 / DEG);
    }
    e->th2 = th2;
    e->psi = psi;
    e->w2 = w2;
    e->wpsi = wpsi;
    double complex R = cexp(I * (c->foot_angle_rad + psi));
    double complex T = c->toe_x_m;
    double beta = c->foot_angle_rad;
    memset(e->M, 0, sizeof e->M);
    e->bias[0] = e->bias[1] = 0.0;
    e->Qg[0] = e->Qg[1] = 0.0;
    e->J = e->dJ = 0.0;
    e->Vg = 0.0;
    for (int i = 0; i < LF_CHAIN_NBODIES; i++) {
        lfi_leap_bk *b = &e->b[i];
        const lf_link_mass *mp = &c->m[i];
        int link = i == LF_CHAIN_BODY ? LF_COUPLER : i;
        double complex rf, k, dk;
        if (link == LF_GROUND) {
            rf = mp->com_p_m * cexp(I * mp->com_delta_rad);
            k = dk = 0.0;
            b->th = beta + psi;
            b->h = b->dh = 0.0;
        } else {
            lf_point_kin pt;
            s = lf_fourbar_link_point(&c->fb, &e->kin, link, mp->com_p_m, mp->com_delta_rad, &pt,
                                      err);
            if (s != LF_OK) {
                return s;
            }
            rf = CMPLX(pt.x_m, pt.y_m);
            k = CMPLX(pt.kx_m, pt.ky_m);
            dk = CMPLX(pt.dkx_m, pt.dky_m);
            b->th = e->kin.theta_rad[link] + beta + psi;
            b->h = e->kin.h[link];
            b->dh = e->kin.dh_per_rad[link];
        }
        b->m = mp->mass_kg;
        b->Iz = mp->inertia_kg_m2;
        b->r = lfi_leap_world(c, rf, psi);
        b->v0 = R * k;
        b->v1 = I * (b->r - T);
        b->c = R * dk * w2 * w2 + 2.0 * I * wpsi * w2 * R * k - wpsi * wpsi * (b->r - T);
        /* one degree of freedom, spec §4.7 */
        e->J += b->m * creal(k * conj(k)) + b->Iz * b->h * b->h;
        e->dJ += 2.0 * (b->m * creal(k * conj(dk)) + b->Iz * b->h * b->dh);
        /* two degrees of freedom (Kane) */
        e->M[0][0] += b->m * creal(conj(b->v0) * b->v0) + b->Iz * b->h * b->h;
        e->M[0][1] += b->m * creal(conj(b->v0) * b->v1) + b->Iz * b->h;
        e->M[1][1] += b->m * creal(conj(b->v1) * b->v1) + b->Iz;
        e->bias[0] += b->m * creal(conj(b->v0) * b->c) + b->Iz * b->h * b->dh * w2 * w2;
        e->bias[1] += b->m * creal(conj(b->v1) * b->c) + b->Iz * b->dh * w2 * w2;
        e->Qg[0] += -c->g_m_s2 * b->m * cimag(b->v0);
        e->Qg[1] += -c->g_m_s2 * b->m * cimag(b->v1);
        e->Vg += b->m * c->g_m_s2 * cimag(b->r);
    }
    e->M[1][0] = e->M[0][1];
    /* spring and damping (relative joint angle: no psi dependence) */
    lf_leap_spring_angle(c, &e->kin, &e->phi, &e->dphi);
    e->twist = c->spring_dir * (c->spring_rest_rad - e->phi);
    lf_leap_spring_law(c, e->twist, &e->torque, &e->Vs);
    e->Qs = e->torque * c->spring_dir * e->dphi;
    e->Qd = -c->damping_Nms_per_radian * e->dphi * e->dphi * w2;
    e->Qe[0] = e->Qe[1] = 0.0;
    e->ext[0] = e->ext[1] = e->ext[2] = 0.0;
    e->T = 0.5 * (e->M[0][0] * w2 * w2 + 2.0 * e->M[0][1] * w2 * wpsi + e->M[1][1] * wpsi * wpsi);
    return LF_OK;
}

void lfi_leap_ev_body_state(const lfi_leap_ev *e, lf_leap_body_state *s)
{
    const lfi_leap_bk *b = &e->b[LF_CHAIN_BODY];
    double complex v = b->v0 * e->w2 + b->v1 * e->wpsi;
    s->x_m = creal(b->r);
    s->z_m = cimag(b->r);
    s->vx_m_s = creal(v);
    s->vz_m_s = cimag(v);
    s->pitch_rad = 0.0; /* set by the caller (needs the offset) */
    s->q_rad_s = b->h * e->w2 + e->wpsi;
    s->on_ground = 1;
}

void lfi_leap_ev_add_ext(lfi_leap_ev *e, const double ext[3])
{
    const lfi_leap_bk *b = &e->b[LF_CHAIN_BODY];
    double complex F = CMPLX(ext[0], ext[1]);
    e->ext[0] = ext[0];
    e->ext[1] = ext[1];
    e->ext[2] = ext[2];
    e->Qe[0] = creal(conj(b->v0) * F) + ext[2] * b->h;
    e->Qe[1] = creal(conj(b->v1) * F) + ext[2];
}

lf_status lfi_leap_ev_accel(const lfi_leap_ev *e, int free, double *a2, double *apsi, lf_error *err)
{
    double Q0 = e->Qg[0] + e->Qs + e->Qd + e->Qe[0];
    if (!free) {
        if (!(e->J > 0.0)) {
            return lf_error_set(err, LF_ESINGULAR,
                                "leap: generalised inertia J = %g kg*m^2 at crank angle %.4f deg "
                                "(all masses zero?)",
                                e->J, e->th2 / DEG);
        }
        *a2 = (Q0 - 0.5 * e->dJ * e->w2 * e->w2) / e->J;
        *apsi = 0.0;
        return LF_OK;
    }
    double r0 = Q0 - e->bias[0], r1 = e->Qg[1] + e->Qe[1] - e->bias[1];
    double det = e->M[0][0] * e->M[1][1] - e->M[0][1] * e->M[1][0];
    if (!(fabs(det) > 1e-300)) {
        return lf_error_set(err, LF_ESINGULAR, "leap: singular 2-DOF mass matrix (det = %g)", det);
    }
    *a2 = (e->M[1][1] * r0 - e->M[0][1] * r1) / det;
    *apsi = (e->M[0][0] * r1 - e->M[1][0] * r0) / det;
    return LF_OK;
}

double complex lfi_leap_ev_grf(const lfi_leap_ev *e, const lf_leap_chain *c, double a2, double apsi)
{
    double complex F = 0.0, g = CMPLX(0.0, -c->g_m_s2);
    for (int i = 0; i < LF_CHAIN_NBODIES; i++) {
        const lfi_leap_bk *b = &e->b[i];
        F += b->m * (b->v0 * a2 + b->v1 * apsi + b->c - g);
    }
    return F - CMPLX(e->ext[0], e->ext[1]);
}

double lfi_leap_ev_heel(const lfi_leap_ev *e, double a2)
{
    return e->M[1][0] * a2 + e->bias[1] - e->Qg[1] - e->Qe[1];
}

/* ---- public evaluations ---------------------------------------------------------------------- */

lf_status lf_leap_chain_eom(const lf_leap_chain *c, double th2, double w2, const double ext[3],
                            lf_leap_eom *out, lf_error *err)
{
    if (!isfinite(w2)) {
        return lf_error_set(err, LF_EINVAL, "leap: crank rate omega2 = %g rad/s: must be finite",
                            w2);
    }
    if (ext && (!isfinite(ext[0]) || !isfinite(ext[1]) || !isfinite(ext[2]))) {
        return lf_error_set(err, LF_EINVAL,
                            "leap: external load ext = (%g N, %g N, %g N*m): must be finite",
                            ext[0], ext[1], ext[2]);
    }
    lfi_leap_ev e;
    lf_status s = lfi_leap_eval(c, th2, 0.0, w2, 0.0, &e, err);
    if (s != LF_OK) {
        return s;
    }
    if (ext) {
        lfi_leap_ev_add_ext(&e, ext);
    }
    double a2 = 0.0, ap = 0.0;
    s = lfi_leap_ev_accel(&e, 0, &a2, &ap, err);
    if (s != LF_OK) {
        return s;
    }
    double complex F = lfi_leap_ev_grf(&e, c, a2, 0.0);
    if (!isfinite(a2) || !isfinite(creal(F)) || !isfinite(cimag(F)) || !isfinite(e.T) ||
        !isfinite(e.Qs) || !isfinite(e.Qd) || !isfinite(e.Qe[0])) {
        return lf_error_set(err, LF_EINVAL,
                            "leap: at crank angle %.4f deg, omega2 = %g rad/s and ext gives a "
                            "non-finite acceleration %g rad/s^2 or ground reaction (%g, %g) N: "
                            "reduce the rate or the load",
                            th2 / DEG, w2, a2, creal(F), cimag(F));
    }
    out->kin = e.kin;
    out->J_kg_m2 = e.J;
    out->dJ_kg_m2 = e.dJ;
    out->Q_grav_Nm = e.Qg[0];
    out->Q_spring_Nm = e.Qs;
    out->Q_damp_Nm = e.Qd;
    out->Q_ext_Nm = e.Qe[0];
    out->alpha_rad_s2 = a2;
    out->phi_rad = e.phi;
    out->twist_rad = e.twist;
    out->spring_torque_Nm = e.torque;
    out->kinetic_J = e.T;
    out->spring_J = e.Vs;
    out->gravity_J = e.Vg;
    out->grf_x_N = creal(F);
    out->grf_z_N = cimag(F);
    return LF_OK;
}

lf_status lf_leap_chain_pose(const lf_leap_chain *c, double th2, double psi, lf_leap_pose *p,
                             lf_error *err)
{
    if (!isfinite(psi)) {
        return lf_error_set(err, LF_EINVAL,
                            "leap: foot rotation psi = %g rad about the toe: must be finite", psi);
    }
    lfi_leap_ev e;
    lf_status s = lfi_leap_eval(c, th2, psi, 0.0, 0.0, &e, err);
    if (s != LF_OK) {
        return s;
    }
    double complex pts[6] = {0.0, CMPLX(e.kin.ax_m, e.kin.ay_m), CMPLX(e.kin.bx_m, e.kin.by_m),
                             c->fb.ground_m};
    double *out[4] = {p->o2, p->a, p->b, p->o4};
    for (int i = 0; i < 4; i++) {
        double complex w = lfi_leap_world(c, pts[i], psi);
        out[i][0] = creal(w);
        out[i][1] = cimag(w);
    }
    /* contacts rotate rigidly with the foot about the toe */
    double complex T = c->toe_x_m, H = T + cexp(I * psi) * (c->heel_x_m - c->toe_x_m);
    p->toe[0] = creal(T);
    p->toe[1] = cimag(T);
    p->heel[0] = creal(H);
    p->heel[1] = cimag(H);
    double complex rb = e.b[LF_CHAIN_BODY].r, rg = 0.0;
    double M = 0.0;
    for (int i = 0; i < LF_CHAIN_NBODIES; i++) {
        rg += e.b[i].m * e.b[i].r;
        M += e.b[i].m;
    }
    rg = M > 0.0 ? rg / M : rb;
    p->body[0] = creal(rb);
    p->body[1] = cimag(rb);
    p->com[0] = creal(rg);
    p->com[1] = cimag(rg);
    p->pitch_rad = e.b[LF_CHAIN_BODY].th + c->body_pitch_offset_rad;
    return LF_OK;
}

/* ---- Newton-Euler ------------------------------------------------------------------------------
 */

static double cross(double complex r, double complex f)
{
    return creal(r) * cimag(f) - cimag(r) * creal(f);
}

lf_status lf_leap_chain_joint_forces(const lf_leap_chain *c, double th2, double w2, double a2,
                                     const double ext[3], lf_leap_joint_forces *jf, lf_error *err)
{
    lf_status s = check_chain(c, err);
    if (s != LF_OK) {
        return s;
    }
    lf_fourbar_kin k;
    s = lf_fourbar_kinematics(&c->fb, c->branch, th2, w2, a2, &k, err);
    if (s != LF_OK) {
        return s;
    }
    /* everything in the foot frame */
    double complex g = cexp(-I * c->foot_angle_rad) * CMPLX(0.0, -c->g_m_s2);
    double complex FP = 0.0;
    double MP = 0.0;
    if (ext) {
        FP = cexp(-I * c->foot_angle_rad) * CMPLX(ext[0], ext[1]);
        MP = ext[2];
    }
    /* link 3 = coupler + body, combined */
    const lf_link_mass *mc = &c->m[LF_COUPLER], *mb = &c->m[LF_CHAIN_BODY];
    double m3 = mc->mass_kg + mb->mass_kg;
    double complex rc = mc->com_p_m * cexp(I * mc->com_delta_rad);
    double complex rbody = mb->com_p_m * cexp(I * mb->com_delta_rad);
    double complex r3 = m3 > 0.0 ? (mc->mass_kg * rc + mb->mass_kg * rbody) / m3 : rc;
    double I3 = mc->inertia_kg_m2 + mc->mass_kg * creal((rc - r3) * conj(rc - r3)) +
                mb->inertia_kg_m2 + mb->mass_kg * creal((rbody - r3) * conj(rbody - r3));
    lf_point_kin G[5], P;
    double mass[5] = {0, 0, c->m[LF_CRANK].mass_kg, m3, c->m[LF_ROCKER].mass_kg};
    double inertia[5] = {0, 0, c->m[LF_CRANK].inertia_kg_m2, I3, c->m[LF_ROCKER].inertia_kg_m2};
    s = lf_fourbar_link_point(&c->fb, &k, LF_CRANK, c->m[LF_CRANK].com_p_m,
                              c->m[LF_CRANK].com_delta_rad, &G[2], err);
    if (s == LF_OK) {
        s = lf_fourbar_link_point(&c->fb, &k, LF_COUPLER, cabs(r3), carg(r3), &G[3], err);
    }
    if (s == LF_OK) {
        s = lf_fourbar_link_point(&c->fb, &k, LF_ROCKER, c->m[LF_ROCKER].com_p_m,
                                  c->m[LF_ROCKER].com_delta_rad, &G[4], err);
    }
    if (s == LF_OK) {
        s = lf_fourbar_link_point(&c->fb, &k, LF_COUPLER, mb->com_p_m, mb->com_delta_rad, &P, err);
    }
    if (s != LF_OK) {
        return s;
    }
    double complex rG[5], at[5];
    for (int l = 2; l <= 4; l++) {
        rG[l] = CMPLX(G[l].x_m, G[l].y_m);
        at[l] = CMPLX(G[l].ax_m_s2, G[l].ay_m_s2) - g;
    }
    double complex O2 = 0.0, A = CMPLX(k.ax_m, k.ay_m), B = CMPLX(k.bx_m, k.by_m),
                   O4 = c->fb.ground_m, rP = CMPLX(P.x_m, P.y_m);
    /* known joint torques: spring and damping between links i and j */
    double tq[5] = {0};
    double phi, dphi;
    lf_leap_spring_angle(c, &k, &phi, &dphi);
    double T, V;
    lf_leap_spring_law(c, c->spring_dir * (c->spring_rest_rad - phi), &T, &V);
    double tau_j = c->spring_dir * T - c->damping_Nms_per_radian * dphi * w2;
    int li = 1, lj = 2;
    switch (c->spring_joint) {
    case LF_JOINT_A: li = 2, lj = 3; break;
    case LF_JOINT_B: li = 3, lj = 4; break;
    case LF_JOINT_O4: li = 1, lj = 4; break;
    default: li = 1, lj = 2; break;
    }
    tq[lj] += tau_j;
    tq[li] -= tau_j;
    tq[3] += MP;
    /* unknowns: F12x F12y F32x F32y F43x F43y F14x F14y T12 */
    double Am[81] = {0}, bv[9];
#define AM(r, col) Am[(r)*9 + (col)]
    double complex R;
    /* link 2 */
    AM(0, 0) = 1, AM(0, 2) = 1, bv[0] = mass[2] * creal(at[2]);
    AM(1, 1) = 1, AM(1, 3) = 1, bv[1] = mass[2] * cimag(at[2]);
    R = O2 - rG[2];
    AM(2, 0) = -cimag(R), AM(2, 1) = creal(R);
    R = A - rG[2];
    AM(2, 2) = -cimag(R), AM(2, 3) = creal(R), AM(2, 8) = 1;
    bv[2] = inertia[2] * k.alpha_rad_s2[LF_CRANK] - tq[2];
    /* link 3 */
    AM(3, 4) = 1, AM(3, 2) = -1, bv[3] = mass[3] * creal(at[3]) - creal(FP);
    AM(4, 5) = 1, AM(4, 3) = -1, bv[4] = mass[3] * cimag(at[3]) - cimag(FP);
    R = B - rG[3];
    AM(5, 4) = -cimag(R), AM(5, 5) = creal(R);
    R = A - rG[3];
    AM(5, 2) = cimag(R), AM(5, 3) = -creal(R);
    bv[5] = inertia[3] * k.alpha_rad_s2[LF_COUPLER] - cross(rP - rG[3], FP) - tq[3];
    /* link 4 */
    AM(6, 6) = 1, AM(6, 4) = -1, bv[6] = mass[4] * creal(at[4]);
    AM(7, 7) = 1, AM(7, 5) = -1, bv[7] = mass[4] * cimag(at[4]);
    R = O4 - rG[4];
    AM(8, 6) = -cimag(R), AM(8, 7) = creal(R);
    R = B - rG[4];
    AM(8, 4) = cimag(R), AM(8, 5) = -creal(R);
    bv[8] = inertia[4] * k.alpha_rad_s2[LF_ROCKER] - tq[4];
#undef AM
    double xs[9], det = 0.0;
    /* exact singularity (a zero pivot) is caught by the solve; a determinant
     * that vanishes to underflow counts as singular too (a toggle) */
    lf_status ls = lfi_num_linsolve(9, Am, bv, xs, 0.0, &det, NULL);
    if (ls == LF_ESINGULAR || (ls == LF_OK && !(fabs(det) > 1e-300))) {
        return lf_error_set(err, LF_ESINGULAR,
                            "leap: the Newton-Euler system is singular at crank angle %.4f deg "
                            "(a toggle?)",
                            th2 / DEG);
    }
    if (ls != LF_OK) {
        return lf_error_set(err, ls,
                            "leap: the Newton-Euler system at crank angle %.4f deg has a "
                            "non-finite coefficient (a non-finite mass, inertia or state)",
                            th2 / DEG);
    }
    jf->F12[0] = xs[0], jf->F12[1] = xs[1];
    jf->F32[0] = xs[2], jf->F32[1] = xs[3];
    jf->F43[0] = xs[4], jf->F43[1] = xs[5];
    jf->F14[0] = xs[6], jf->F14[1] = xs[7];
    jf->T12_Nm = xs[8];
    double m1 = c->m[LF_GROUND].mass_kg;
    jf->ground[0] = xs[0] + xs[6] - m1 * creal(g);
    jf->ground[1] = xs[1] + xs[7] - m1 * cimag(g);
    return LF_OK;
}
