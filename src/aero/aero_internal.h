/* SPDX-License-Identifier: MIT */
/* Internal interface of the aero stage: the per-strip MST kernel and the
 * prepared wing. Not installed; tests include it to exercise one strip with
 * arbitrary kinematics (e.g. heave + pitch of the Scherer benchmark). */
#ifndef LF_AERO_INTERNAL_H
#define LF_AERO_INTERNAL_H

#include "leapflap/aero.h"

#define LFA_PI 3.14159265358979323846
#define LFA_LN10 2.30258509299404568402

/* Constants of the strip kernel, prepared once per wing. */
typedef struct lfa_consts {
    int ext;    /* 1: the extension (dynamic_stall = on) */
    int nstate; /* 1: separation states are integrated (ext and tau1 > 0) */
    double rho, nu;
    double ar, arfac; /* whole-wing AR and AR/(2+AR) */
    double c1, c2;    /* Jones/Scherer constants at this AR */
    double eta_s, alpha0, smax, smin, cd_cf, cmac;
    double cos_alpha0, sin_alpha0;
    double cdf_coef, cdf_exp, re_min, sep_am;
    double tau1, tau2, width;
    int finite_ar;
    double cd90, ds_a, ds_b;
} lfa_consts;

/* Kinematics of one strip at one instant, in DeLaurier's frame (spec 1.1). */
typedef struct lfa_kin {
    double U;                          /* free stream, >= 0 */
    double omega;                      /* flapping angular frequency for k, > 0 */
    double theta_a;                    /* flapping-axis pitch relative to U */
    double theta_bar;                  /* mean chord pitch relative to U (theta_a + theta_bar_w) */
    double theta, thetadot, thetaddot; /* chord pitch relative to U and its rates */
    double phidot;      /* rate of theta - theta_a (chord relative to the flapping axis) */
    double hdot, hddot; /* leading-edge plunge velocity and acceleration, down + */
} lfa_kin;

/* Result of one strip. Forces in N, power in W, couple in N*m. */
typedef struct lfa_strip {
    double comp[LF_STRIP_NCOMP]; /* DNC..DN filled; DL, DT by the caller */
    double dfx;                  /* chordwise force acting (toward the LE) */
    double n_qc;                 /* normal force acting at c/4 */
    double n_hc;                 /* normal force acting at c/2 */
    double couple;               /* dMac + dMa acting (nose-up +) */
    double power;                /* input power */
    double X;                    /* attached fraction used */
    double X0;                   /* static (target) attached fraction */
    double rate;                 /* 1/s: Xdot = (X0 - X) * rate (0 without states) */
    double alpha_le;             /* flow angle at the leading edge, rad */
    double alpha_eff;            /* alpha' + alpha0 + theta_bar, rad */
} lfa_strip;

/* Trigonometry of one strip's pitch: cos and sin of theta and of theta - theta_a. */
typedef struct lfa_trig {
    double ct, st, cd, sd;
} lfa_trig;

/* One strip prepared at one instant up to its pitch acceleration: the
 * kinematics, and in the extension every term that does not depend on
 * thetaddot (the relative flow, its angle, the friction and separated-flow
 * forces, the separation state). lfa_strip_post completes it. */
typedef struct lfa_pre {
    double c, dy;
    lfa_kin kin;
    lfa_trig tr;
    double Vt, Vn3, Vtd, Vn3d0, V3s, V3; /* relative flow at 3/4 chord and rates w/o thetaddot */
    double adyn, Fp, KG;                 /* dynamic flow angle and the C'(k) lag */
    double dDf, dNc_s;                   /* friction drag, separated normal force */
    double X, Xraw, rate;                /* separation state (clamped, as given), its rate */
    int has_state;                       /* 1: X is the integrated state, 0: use X0 */
} lfa_pre;

/* Fill @p k from the definitions for whole-wing aspect ratio @p ar. */
void lfa_consts_init(lfa_consts *k, const lf_air_def *air, const lf_mst_def *mst, double ar);

/* One strip of chord c and width dy. @p X: the separation state (NULL: the quasi-static X0).
 * Off mode needs U > 0 (the caller checks). */
void lfa_strip_eval(const lfa_consts *k, double c, double dy, const lfa_kin *s, const double *X,
                    lfa_strip *o);

/* The same in two parts: lfa_strip_pre at the instant (trig of s->theta given in @p tr;
 * s->thetaddot is not used), then lfa_strip_post at pitch acceleration @p thetaddot. The
 * pair gives exactly what lfa_strip_eval gives (which is built from them). */
void lfa_strip_pre(const lfa_consts *k, double c, double dy, const lfa_kin *s, const lfa_trig *tr,
                   const double *X, lfa_pre *p);
void lfa_strip_post(const lfa_consts *k, const lfa_pre *p, double thetaddot, lfa_strip *o);

/* The same for @p n strips at once: chords c[i], kinematics s[i], trig tr[i], states X[i]
 * (X NULL: none), pitch accelerations thetaddot[i]. Strip i's result is exactly what the
 * one-strip functions give for it (their elementary functions work on arrays, and every
 * element goes through the same one: numeric/vmath.h), whatever n. */
void lfa_strips_pre(const lfa_consts *k, int n, const double *c, double dy, const lfa_kin *s,
                    const lfa_trig *tr, const double *X, lfa_pre *p);
void lfa_strips_post(const lfa_consts *k, int n, const lfa_pre *p, const double *thetaddot,
                     lfa_strip *o);

/* Derived planform: strip centres and chords. Returns LF_OK or LF_EINVAL with a message. */
lf_status lfa_planform(const lf_wing_def *wd, lf_wing_info *info, double *y, double *c,
                       lf_error *err);

/* lf_wing_eval that also returns the attached fraction of each strip (N values, may be NULL). */
lf_status lfa_wing_eval(const lf_wing *w, const lf_aero_input *in, const double *x, double *xdot,
                        lf_aero_loads *out, double *strips, double *attached, lf_error *err);

/* Both wings prepared at one instant up to the body's pitch acceleration (the only
 * input the apparent-mass coupling changes): lfa_wing_prepare checks the input and does
 * everything else, lfa_wing_finish completes the loads at a given qdot and may be called
 * any number of times on one preparation. lf_wing_eval is prepare + finish at
 * in->qdot_rad_s2 and gives bit-identical results. */
typedef struct lfa_wing_level {
    double U, ab, tha, inc, cb, sb, ctha, stha; /* airspeed, angles and their trig */
    double om, swt, cwt;                        /* 2 pi f and the phase's sin and cos */
    double cab, sab;                            /* cos, sin of ab */
} lfa_wing_level;

typedef struct lfa_wing_cache {
    int n;
    lfa_wing_level lv;
    double thwdd[LF_WING_MAX_STRIPS]; /* twist acceleration of each strip */
    lfa_pre s[LF_WING_MAX_STRIPS];
} lfa_wing_cache;

lf_status lfa_wing_prepare(const lf_wing *w, const lf_aero_input *in, const double *x,
                           lfa_wing_cache *cache, lf_error *err);
void lfa_wing_finish(const lf_wing *w, const lfa_wing_cache *cache, double qdot_rad_s2,
                     double *xdot, lf_aero_loads *out, double *strips, double *attached);

/* x wrapped into (-pi, pi]. */
double lfa_wrap_pi(double x);

/* smoothstep-based static separation curve: 1 attached, 0 separated. */
double lfa_sep_curve(double a, double amin, double amax, double width);

struct lf_wing {
    lf_wing_def def;
    lf_air_def air;
    lf_mst_def mst;
    lfa_consts k;
    lf_wing_info info;
    int n;
    double y[LF_WING_MAX_STRIPS], c[LF_WING_MAX_STRIPS], dy;
    double cmp, smp;   /* cos, sin of def.mean_pitch_rad */
    double cinc, sinc; /* cos, sin of def.theta_a_rad (the flapping axis's incidence) */
    /* flap = table: trigonometric interpolant beta = a0 + sum a_m cos + b_m sin */
    int nharm;
    double fa[LF_WING_MAX_FLAP / 2 + 1], fb[LF_WING_MAX_FLAP / 2 + 1];
};

#endif
