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

/* Strips in blocks of at most LFA_BLOCK, held as structures of arrays so that the
 * kernel's loops over them vectorise (strip_block.c). A block is filled with the strips'
 * chords, kinematics and trigonometry (lfa_blk_set), prepared up to the pitch
 * acceleration (lfa_blk_pre: in the extension every term that does not depend on
 * thetaddot: the relative flow, its angle, the friction and separated-flow forces, the
 * separation state) and then finished at given pitch accelerations (lfa_blk_post) any
 * number of times. Strip i's result depends only on strip i, not on the block's length
 * or the strip's position in it (tests/test_vmath.c). */
#define LFA_BLOCK 16

typedef struct lfa_blk {
    int n;         /* strips in the block, 1..LFA_BLOCK */
    int has_state; /* 1: X holds integrated separation states; 0: the static X0 is used */
    double dy;     /* strip width, m */
    double c[LFA_BLOCK];
    /* lfa_kin and lfa_trig, by field (thetaddot is lfa_blk_post's argument) */
    double U[LFA_BLOCK], omega[LFA_BLOCK], theta_bar[LFA_BLOCK];
    double theta[LFA_BLOCK], thetadot[LFA_BLOCK], phidot[LFA_BLOCK];
    double hdot[LFA_BLOCK], hddot[LFA_BLOCK];
    double ct[LFA_BLOCK], st[LFA_BLOCK], cd[LFA_BLOCK], sd[LFA_BLOCK];
    /* lfa_blk_pre, the extension: relative flow at 3/4 chord and its rates without
     * thetaddot; the dynamic flow angle and the C'(k) lag; friction drag, separated
     * normal force; separation state (clamped, as given) and its rate */
    double Vt[LFA_BLOCK], Vn3[LFA_BLOCK], Vtd[LFA_BLOCK], Vn3d0[LFA_BLOCK];
    double V3s[LFA_BLOCK], V3[LFA_BLOCK];
    double adyn[LFA_BLOCK], Fp[LFA_BLOCK], KG[LFA_BLOCK];
    double dDf[LFA_BLOCK], dNc_s[LFA_BLOCK];
    double X[LFA_BLOCK], Xraw[LFA_BLOCK], rate[LFA_BLOCK];
} lfa_blk;

/* A block's results: lfa_strip by field, and (lfa_blk_wing) each strip's contributions
 * to the wing's sums. */
typedef struct lfa_blk_out {
    double comp[LF_STRIP_NCOMP][LFA_BLOCK];
    double dfx[LFA_BLOCK], n_qc[LFA_BLOCK], n_hc[LFA_BLOCK], couple[LFA_BLOCK];
    double power[LFA_BLOCK], X[LFA_BLOCK], X0[LFA_BLOCK], rate[LFA_BLOCK];
    double alpha_le[LFA_BLOCK], alpha_eff[LFA_BLOCK];
    /* lfa_blk_wing: moment about the hinge, hinge moment, force in the flapping-axis
     * frame (one wing) */
    double m[LFA_BLOCK], mr[LFA_BLOCK], fxs[LFA_BLOCK], fzs[LFA_BLOCK];
} lfa_blk_out;

/* What lfa_blk_wing needs of the wing at the instant. */
typedef struct lfa_blk_frame {
    double cb, sb;          /* cos, sin of the flap angle */
    double ctha, stha;      /* cos, sin of the flapping axis's pitch relative to U */
    double axis_chord_frac; /* flapping axis's position along the chord */
} lfa_blk_frame;

/* Strip i of @p b from its chord, kinematics and trigonometry. */
void lfa_blk_set(lfa_blk *b, int i, double c, const lfa_kin *s, const lfa_trig *tr);
/* The first part; @p X: NULL or b->n separation states. */
void lfa_blk_pre(const lfa_consts *k, lfa_blk *b, const double *X);
/* The second part at the pitch accelerations thetaddot[i]. */
void lfa_blk_post(const lfa_consts *k, const lfa_blk *b, const double *thetaddot, lfa_blk_out *o);
/* Each strip's contributions to the wing's sums, and DL, DT (after lfa_blk_post);
 * @p y: the strips' spanwise positions. */
void lfa_blk_wing(const lfa_consts *k, const lfa_blk_frame *f, const lfa_blk *b, const double *y,
                  lfa_blk_out *o);
/* Strip i of @p o as an lfa_strip. */
void lfa_blk_get(const lfa_blk_out *o, int i, lfa_strip *s);

/* The two compilations of strip_block.c behind the three above (tests compare them); the
 * _avx2 ones exist when LF_AVX2_VARIANTS is defined and run only where lf_vmath_vectorised(). */
void lfa_blk_pre_generic(const lfa_consts *k, lfa_blk *b, const double *X);
void lfa_blk_post_generic(const lfa_consts *k, const lfa_blk *b, const double *thetaddot,
                          lfa_blk_out *o);
void lfa_blk_wing_generic(const lfa_consts *k, const lfa_blk_frame *f, const lfa_blk *b,
                          const double *y, lfa_blk_out *o);
#ifdef LF_AVX2_VARIANTS
void lfa_blk_pre_avx2(const lfa_consts *k, lfa_blk *b, const double *X);
void lfa_blk_post_avx2(const lfa_consts *k, const lfa_blk *b, const double *thetaddot,
                       lfa_blk_out *o);
void lfa_blk_wing_avx2(const lfa_consts *k, const lfa_blk_frame *f, const lfa_blk *b,
                       const double *y, lfa_blk_out *o);
#endif

/* Fill @p k from the definitions for whole-wing aspect ratio @p ar. */
void lfa_consts_init(lfa_consts *k, const lf_air_def *air, const lf_mst_def *mst, double ar);

/* One strip of chord c and width dy. @p X: the separation state (NULL: the quasi-static X0).
 * Off mode needs U > 0 (the caller checks). */
void lfa_strip_eval(const lfa_consts *k, double c, double dy, const lfa_kin *s, const double *X,
                    lfa_strip *o);

/* The same for @p n strips (in blocks): chords c[i], kinematics s[i] (with their
 * thetaddot), trig tr[i], states X[i] (X NULL: none). Strip i's result is exactly what
 * lfa_strip_eval gives for it. */
void lfa_strips_eval(const lfa_consts *k, int n, const double *c, double dy, const lfa_kin *s,
                     const lfa_trig *tr, const double *X, lfa_strip *o);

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
    lfa_blk blk[(LF_WING_MAX_STRIPS + LFA_BLOCK - 1) / LFA_BLOCK];
} lfa_wing_cache;

lf_status lfa_wing_prepare(const lf_wing *w, const lf_aero_input *in, const double *x,
                           lfa_wing_cache *cache, lf_error *err);
void lfa_wing_finish(const lf_wing *w, const lfa_wing_cache *cache, double qdot_rad_s2,
                     double *xdot, lf_aero_loads *out, double *strips, double *attached);

/* x wrapped into (-pi, pi]. */
double lfa_wrap_pi(double x);

/* 0 for z <= 0, 1 for z >= 1, C1 cubic between. */
static inline double lfa_smoothstep(double z)
{
    double s = z * z * (3 - 2 * z);
    s = z >= 1 ? 1 : s;
    return z <= 0 ? 0 : s;
}

/* The static separation curve of the flow angle a: 1 attached, 0 separated; smoothstep
 * bands of @p width outside [amin, amax], or DeLaurier's switch (limits inclusive) for
 * width <= 0. Written as selects of computed values, so that the kernel's loops that call
 * it vectorise (strip_block.c); no division by a zero width. */
static inline double lfa_sep_curve(double a, double amin, double amax, double width)
{
    const int sharp = width <= 0;
    const double wd = sharp ? 1 : width;
    const double sw = (a >= amin && a <= amax) ? 1.0 : 0.0;
    const double sm = (1 - lfa_smoothstep((a - amax) / wd)) * (1 - lfa_smoothstep((amin - a) / wd));
    return sharp ? sw : sm;
}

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
