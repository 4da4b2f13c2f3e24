/* SPDX-License-Identifier: MIT */
/* Internal interface of the aero stage: the per-strip MST kernel and the
 * prepared wing. Not installed; tests include it to exercise one strip with
 * arbitrary kinematics (e.g. heave + pitch of the Scherer benchmark). */
#ifndef LF_AERO_INTERNAL_H
#define LF_AERO_INTERNAL_H

#include "leapflap/aero.h"

#define LFI_AERO_PI 3.14159265358979323846
#define LFI_AERO_LN10 2.30258509299404568402

/* Constants of the strip kernel, prepared once per wing. */
typedef struct lfi_aero_consts {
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
} lfi_aero_consts;

/* Kinematics of one strip at one instant, in DeLaurier's frame (spec 1.1). */
typedef struct lfi_aero_kin {
    double U;                          /* free stream, >= 0 */
    double omega;                      /* flapping angular frequency for k, > 0 */
    double theta_a;                    /* flapping-axis pitch relative to U */
    double theta_bar;                  /* mean chord pitch relative to U (theta_a + theta_bar_w) */
    double theta, thetadot, thetaddot; /* chord pitch relative to U and its rates */
    double phidot;      /* rate of theta - theta_a (chord relative to the flapping axis) */
    double hdot, hddot; /* leading-edge plunge velocity and acceleration, down + */
} lfi_aero_kin;

/* Result of one strip. Forces in N, power in W, couple in N*m. */
typedef struct lfi_aero_strip {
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
} lfi_aero_strip;

/* Trigonometry of one strip's pitch: cos and sin of theta and of theta - theta_a. */
typedef struct lfi_aero_trig {
    double ct, st, cd, sd;
} lfi_aero_trig;

/* Strips in blocks of at most LFI_AERO_BLOCK, held as structures of arrays so that the
 * kernel's loops over them vectorise (strip_block.c). A block is filled with the strips'
 * chords, kinematics and trigonometry (lfi_aero_blk_set), prepared up to the pitch
 * acceleration (lfi_aero_blk_pre: in the extension every term that does not depend on
 * thetaddot: the relative flow, its angle, the friction and separated-flow forces, the
 * separation state) and then finished at given pitch accelerations (lfi_aero_blk_post) any
 * number of times. Strip i's result depends only on strip i, not on the block's length
 * or the strip's position in it (tests/test_vmath.c). */
#define LFI_AERO_BLOCK 16

typedef struct lfi_aero_blk {
    int n;         /* strips in the block, 1..LFI_AERO_BLOCK */
    int has_state; /* 1: X holds integrated separation states; 0: the static X0 is used */
    double dy;     /* strip width, m */
    double c[LFI_AERO_BLOCK];
    /* lfi_aero_kin and lfi_aero_trig, by field (thetaddot is lfi_aero_blk_post's argument) */
    double U[LFI_AERO_BLOCK], omega[LFI_AERO_BLOCK], theta_bar[LFI_AERO_BLOCK];
    double theta[LFI_AERO_BLOCK], thetadot[LFI_AERO_BLOCK], phidot[LFI_AERO_BLOCK];
    double hdot[LFI_AERO_BLOCK], hddot[LFI_AERO_BLOCK];
    double ct[LFI_AERO_BLOCK], st[LFI_AERO_BLOCK], cd[LFI_AERO_BLOCK], sd[LFI_AERO_BLOCK];
    /* lfi_aero_blk_pre, the extension: relative flow at 3/4 chord and its rates without
     * thetaddot; the dynamic flow angle and the C'(k) lag; friction drag, separated
     * normal force; separation state (clamped, as given) and its rate */
    double Vt[LFI_AERO_BLOCK], Vn3[LFI_AERO_BLOCK], Vtd[LFI_AERO_BLOCK], Vn3d0[LFI_AERO_BLOCK];
    double V3s[LFI_AERO_BLOCK], V3[LFI_AERO_BLOCK];
    double adyn[LFI_AERO_BLOCK], Fp[LFI_AERO_BLOCK], KG[LFI_AERO_BLOCK];
    double dDf[LFI_AERO_BLOCK], dNc_s[LFI_AERO_BLOCK];
    double X[LFI_AERO_BLOCK], Xraw[LFI_AERO_BLOCK], rate[LFI_AERO_BLOCK];
} lfi_aero_blk;

/* A block's results: lfi_aero_strip by field, and (lfi_aero_blk_wing) each strip's contributions
 * to the wing's sums. */
typedef struct lfi_aero_blk_out {
    double comp[LF_STRIP_NCOMP][LFI_AERO_BLOCK];
    double dfx[LFI_AERO_BLOCK], n_qc[LFI_AERO_BLOCK], n_hc[LFI_AERO_BLOCK], couple[LFI_AERO_BLOCK];
    double power[LFI_AERO_BLOCK], X[LFI_AERO_BLOCK], X0[LFI_AERO_BLOCK], rate[LFI_AERO_BLOCK];
    double alpha_le[LFI_AERO_BLOCK], alpha_eff[LFI_AERO_BLOCK];
    /* lfi_aero_blk_wing: moment about the hinge, hinge moment, force in the flapping-axis
     * frame (one wing) */
    double m[LFI_AERO_BLOCK], mr[LFI_AERO_BLOCK], fxs[LFI_AERO_BLOCK], fzs[LFI_AERO_BLOCK];
} lfi_aero_blk_out;

/* What lfi_aero_blk_wing needs of the wing at the instant. */
typedef struct lfi_aero_blk_frame {
    double cb, sb;          /* cos, sin of the flap angle */
    double ctha, stha;      /* cos, sin of the flapping axis's pitch relative to U */
    double axis_chord_frac; /* flapping axis's position along the chord */
} lfi_aero_blk_frame;

/* Strip i of @p b from its chord, kinematics and trigonometry. */
void lfi_aero_blk_set(lfi_aero_blk *b, int i, double c, const lfi_aero_kin *s,
                      const lfi_aero_trig *tr);
/* The first part; @p X: NULL or b->n separation states. */
void lfi_aero_blk_pre(const lfi_aero_consts *k, lfi_aero_blk *b, const double *X);
/* The second part at the pitch accelerations thetaddot[i]. */
void lfi_aero_blk_post(const lfi_aero_consts *k, const lfi_aero_blk *b, const double *thetaddot,
                       lfi_aero_blk_out *o);
/* Each strip's contributions to the wing's sums, and DL, DT (after lfi_aero_blk_post);
 * @p y: the strips' spanwise positions. */
void lfi_aero_blk_wing(const lfi_aero_consts *k, const lfi_aero_blk_frame *f, const lfi_aero_blk *b,
                       const double *y, lfi_aero_blk_out *o);
/* Strip i of @p o as an lfi_aero_strip. */
void lfi_aero_blk_get(const lfi_aero_blk_out *o, int i, lfi_aero_strip *s);

/* The two compilations of strip_block.c behind the three above (tests compare them); the
 * _avx2 ones exist when LF_AVX2_VARIANTS is defined and run only where lfi_num_vmath_vectorised().
 */
void lfi_aero_blk_pre_generic(const lfi_aero_consts *k, lfi_aero_blk *b, const double *X);
void lfi_aero_blk_post_generic(const lfi_aero_consts *k, const lfi_aero_blk *b,
                               const double *thetaddot, lfi_aero_blk_out *o);
void lfi_aero_blk_wing_generic(const lfi_aero_consts *k, const lfi_aero_blk_frame *f,
                               const lfi_aero_blk *b, const double *y, lfi_aero_blk_out *o);
#ifdef LF_AVX2_VARIANTS
void lfi_aero_blk_pre_avx2(const lfi_aero_consts *k, lfi_aero_blk *b, const double *X);
void lfi_aero_blk_post_avx2(const lfi_aero_consts *k, const lfi_aero_blk *b,
                            const double *thetaddot, lfi_aero_blk_out *o);
void lfi_aero_blk_wing_avx2(const lfi_aero_consts *k, const lfi_aero_blk_frame *f,
                            const lfi_aero_blk *b, const double *y, lfi_aero_blk_out *o);
#endif

/* Fill @p k from the definitions for whole-wing aspect ratio @p ar. */
void lfi_aero_consts_init(lfi_aero_consts *k, const lf_air_def *air, const lf_mst_def *mst,
                          double ar);

/* One strip of chord c and width dy. @p X: the separation state (NULL: the quasi-static X0).
 * Off mode needs U > 0 (the caller checks). */
void lfi_aero_strip_eval(const lfi_aero_consts *k, double c, double dy, const lfi_aero_kin *s,
                         const double *X, lfi_aero_strip *o);

/* The same for @p n strips (in blocks): chords c[i], kinematics s[i] (with their
 * thetaddot), trig tr[i], states X[i] (X NULL: none). Strip i's result is exactly what
 * lfi_aero_strip_eval gives for it. */
void lfi_aero_strips_eval(const lfi_aero_consts *k, int n, const double *c, double dy,
                          const lfi_aero_kin *s, const lfi_aero_trig *tr, const double *X,
                          lfi_aero_strip *o);

/* Derived planform: strip centres and chords. @p wd must have passed the [wing] table
 * check (lfi_cfg_check_struct, as lf_wing_validate does first): this checks only what
 * involves several fields (chord count against strips, area and aspect ratio against
 * the span or the chord table). Returns LF_OK or LF_EINVAL with a message. */
lf_status lfi_aero_planform(const lf_wing_def *wd, lf_wing_info *info, double *y, double *c,
                            lf_error *err);

/* lf_wing_eval that also returns the attached fraction of each strip (N values, may be NULL). */
lf_status lfi_aero_wing_eval(const lf_wing *w, const lf_aero_input *in, const double *x,
                             double *xdot, lf_aero_loads *out, double *strips, double *attached,
                             lf_error *err);

/* Both wings prepared at one instant up to the body's pitch acceleration (the only
 * input the apparent-mass coupling changes): lfi_aero_wing_prepare checks the input and does
 * everything else, lfi_aero_wing_finish completes the loads at a given qdot and may be called
 * any number of times on one preparation. lf_wing_eval is prepare + finish at
 * in->qdot_rad_s2 and gives bit-identical results. */
typedef struct lfi_aero_wing_level {
    double U, ab, tha, inc, cb, sb, ctha, stha; /* airspeed, angles and their trig */
    double om, swt, cwt;                        /* 2 pi f and the phase's sin and cos */
    double cab, sab;                            /* cos, sin of ab */
} lfi_aero_wing_level;

typedef struct lfi_aero_wing_cache {
    int n;
    lfi_aero_wing_level lv;
    double thwdd[LF_WING_MAX_STRIPS]; /* twist acceleration of each strip */
    lfi_aero_blk blk[(LF_WING_MAX_STRIPS + LFI_AERO_BLOCK - 1) / LFI_AERO_BLOCK];
} lfi_aero_wing_cache;

lf_status lfi_aero_wing_prepare(const lf_wing *w, const lf_aero_input *in, const double *x,
                                lfi_aero_wing_cache *cache, lf_error *err);
void lfi_aero_wing_finish(const lf_wing *w, const lfi_aero_wing_cache *cache, double qdot_rad_s2,
                          double *xdot, lf_aero_loads *out, double *strips, double *attached);

/* The summary of lf_aero_run from its samples: L holds 4 n values (lift, thrust, power and
 * the flapping rate, n = lf_aero_run_samples(c)); minX the smallest attached fraction. */
void lfi_aero_run_summary(const lf_wing *w, const lf_aero_case_def *c, const double *L, double minX,
                          lf_aero_summary *sum);

/* wing.model = uvlm: its keys checked (uvlm_wing.c). */
lf_status lfi_aero_uvlm_validate(const lf_wing_def *wd, lf_error *err);

/* x wrapped into (-pi, pi]. */
double lfi_aero_wrap_pi(double x);

/* 0 for z <= 0, 1 for z >= 1, C1 cubic between. */
static inline double lfi_aero_smoothstep(double z)
{
    double s = z * z * (3 - 2 * z);
    s = z >= 1 ? 1 : s;
    return z <= 0 ? 0 : s;
}

/* The static separation curve of the flow angle a: 1 attached, 0 separated; smoothstep
 * bands of @p width outside [amin, amax], or DeLaurier's switch (limits inclusive) for
 * width <= 0. Written as selects of computed values, so that the kernel's loops that call
 * it vectorise (strip_block.c); no division by a zero width. */
static inline double lfi_aero_sep_curve(double a, double amin, double amax, double width)
{
    const int sharp = width <= 0;
    const double wd = sharp ? 1 : width;
    const double sw = (a >= amin && a <= amax) ? 1.0 : 0.0;
    const double sm =
        (1 - lfi_aero_smoothstep((a - amax) / wd)) * (1 - lfi_aero_smoothstep((amin - a) / wd));
    return sharp ? sw : sm;
}

struct lf_wing {
    lf_wing_def def;
    lf_air_def air;
    lf_mst_def mst;
    lfi_aero_consts k;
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
