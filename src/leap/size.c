/* SPDX-License-Identifier: MIT */
/* Spring sizing: the stiffness (windup kept) or the windup (stiffness kept)
 * that gives a target lift-off speed. The speed grows with either parameter
 * (more stored energy), so the target is bracketed by geometric steps from
 * the configured value and then located by regula falsi with the Illinois
 * modification (a bracketing method: it cannot leave the bracket, needs no
 * error handler and converges superlinearly on a smooth speed curve). A
 * jump of the speed across the target (the lift-off cause changing from the
 * normal force to the stop) is reported, not papered over. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "leap/leap_internal.h"

typedef struct size_ctx {
    const lf_leg_def *leg;
    const lf_body_def *body;
    const lf_leap_def *leap;
    lf_spring_def sp; /* trial spring */
    int param;
    int evals;
} size_ctx;

static void set_param(size_ctx *z, double p)
{
    if (z->param == LF_SIZE_STIFFNESS) {
        z->sp.stiffness_Nm_per_radian = p;
    } else {
        z->sp.windup_rad = p;
    }
}

/* Lift-off speed for parameter value p (0 when there is no lift-off). */
static lf_status speed_at(size_ctx *z, double p, double *v, lf_error *err)
{
    set_param(z, p);
    lf_leap_opts o;
    lf_leap_opts_default(&o);
    o.stance_only = 1;
    lf_leap_result r;
    z->evals++;
    lf_status s = lf_leap_run(z->leg, z->body, &z->sp, z->leap, &o, &r, err);
    *v = (s == LF_OK && r.lifted_off) ? r.liftoff_speed_m_s : 0.0;
    return s;
}

lf_status lf_leap_size_spring(const lf_leg_def *leg, const lf_body_def *body,
                              const lf_spring_def *spring, const lf_leap_def *leap, double target,
                              lf_spring_def *out, lf_leap_sizing *res, lf_error *err)
{
    memset(res, 0, sizeof *res);
    res->param = leap->size_param;
    if (!isfinite(target) || !(target > 0.0) || target > 1000.0) {
        return lf_error_set(err, LF_EINVAL,
                            "spring sizing: target lift-off speed = %g m/s is out of range (0, "
                            "1000]",
                            target);
    }
    lf_leap_chain c;
    lf_status s = lf_leap_chain_build(leg, body, spring, leap, &c, err);
    if (s != LF_OK) {
        return s;
    }
    size_ctx z = {leg, body, leap, *spring, leap->size_param, 0};
    /* the sized spring keeps the windup at the crouch explicitly */
    double w0 = c.spring_dir * (c.spring_rest_rad - c.spring_phi0_rad);
    z.sp.preload = LF_PRELOAD_WINDUP;
    z.sp.windup_rad = w0;
    double lo_lim, hi_lim, p0;
    if (z.param == LF_SIZE_STIFFNESS) {
        if (spring->ntwist > 0) {
            return lf_error_set(err, LF_EINVAL,
                                "spring sizing: size_param = stiffness needs the linear law, but "
                                "a torque table (twist_rad, torque_Nm) is given; size the windup "
                                "instead");
        }
        lo_lim = 1e-6;
        hi_lim = 1e4;
        p0 = spring->stiffness_Nm_per_radian;
    } else {
        lo_lim = 1e-6;
        hi_lim = spring->ntwist > 0 ? spring->twist_rad[spring->ntwist - 1] : 2.0 * LFI_LEAP_PI;
        p0 = fmin(fmax(w0, lo_lim), hi_lim);
    }
    const char *pname = z.param == LF_SIZE_STIFFNESS ? "stiffness" : "windup";
    const char *punit = z.param == LF_SIZE_STIFFNESS ? "N*m/rad" : "rad";
    double v0;
    s = speed_at(&z, p0, &v0, err);
    if (s != LF_OK) {
        return s;
    }
    /* bracket: f = v - target changes sign between a and b */
    double a = p0, fa = v0 - target, b = p0, fb = fa;
    int up = fa < 0.0;
    for (int i = 0; i < 80 && (fa < 0.0) == (fb < 0.0); i++) {
        a = b;
        fa = fb;
        b = up ? fmin(b * 1.5, hi_lim) : fmax(b / 1.5, lo_lim);
        double vb;
        s = speed_at(&z, b, &vb, err);
        if (s != LF_OK) {
            return s;
        }
        fb = vb - target;
        if ((b == hi_lim || b == lo_lim) && (fa < 0.0) == (fb < 0.0)) {
            break;
        }
    }
    res->iterations = z.evals;
    if ((fa < 0.0) == (fb < 0.0)) {
        snprintf(res->reason, sizeof res->reason,
                 "the target lift-off speed %.4g m/s is not reached for %s in [%g, %g] %s (speed "
                 "%.4g m/s at %s = %g %s)",
                 target, pname, lo_lim, hi_lim, punit, fb + target, pname, b, punit);
        return lf_error_set(err, LF_EMODEL, "spring sizing: %s", res->reason);
    }
    /* regula falsi, Illinois */
    int side = 0;
    double p = b, fp = fb, va = fa + target, vb = fb + target; /* actual speeds at a, b */
    for (int it = 0; it < 200; it++) {
        p = (a * fb - b * fa) / (fb - fa);
        if (!(p > fmin(a, b) && p < fmax(a, b))) {
            p = 0.5 * (a + b);
        }
        double vp;
        s = speed_at(&z, p, &vp, err);
        if (s != LF_OK) {
            return s;
        }
        fp = vp - target;
        if (fabs(fp) <= 1e-10 * target || fabs(b - a) <= 1e-13 * fabs(p)) {
            break;
        }
        if ((fp < 0.0) == (fb < 0.0)) {
            b = p;
            fb = fp;
            vb = vp;
            if (side == -1) {
                fa *= 0.5;
            }
            side = -1;
        } else {
            a = p;
            fa = fp;
            va = vp;
            if (side == +1) {
                fb *= 0.5;
            }
            side = +1;
        }
    }
    res->iterations = z.evals;
    res->value = p;
    res->speed_m_s = fp + target;
    if (fabs(fp) > 1e-6 * target) {
        snprintf(res->reason, sizeof res->reason,
                 "the lift-off speed jumps across the target %.4g m/s at %s = %.6g %s (from %.4g "
                 "to %.4g m/s: the lift-off cause changes there); no %s gives the target exactly",
                 target, pname, p, punit, fmin(va, vb), fmax(va, vb), pname);
        return lf_error_set(err, LF_EMODEL, "spring sizing: %s", res->reason);
    }
    res->found = 1;
    set_param(&z, p);
    *out = z.sp;
    snprintf(res->reason, sizeof res->reason,
             "%s = %.6g %s gives a lift-off speed of %.6g m/s (target %.6g m/s, %d runs)", pname, p,
             punit, res->speed_m_s, target, res->iterations);
    return LF_OK;
}
