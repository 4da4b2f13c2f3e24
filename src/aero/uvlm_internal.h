/* SPDX-License-Identifier: MIT */
/* Internal interface of the unsteady vortex-lattice wing (UVLM, docs/aero.md "Vortex-lattice
 * wing"): a lattice of ring vortices on one half-wing and its mirror image (symmetric flow,
 * y -> -y), a wake of ring vortices shed at every step and convected (prescribed: with the free
 * stream; free: with the free stream plus every induced velocity), loads by the Joukowski
 * force on every unique bound segment plus the unsteady-Bernoulli term rho A dGamma/dt n.
 * Frame W: x aft (downstream), y right, z up; the solver sees the wing only through a
 * surface function giving the position and the velocity of a point of the half-wing's mean
 * surface at chord fraction xi (0 leading edge, 1 trailing edge) and span fraction eta (0
 * root, 1 tip) at time t, so the same solver runs the flapping wing of lf_wing, Scherer's
 * heaving and pitching wing and the analytic cases of the tests. Not installed. */
#ifndef LF_UVLM_INTERNAL_H
#define LF_UVLM_INTERNAL_H

#include "aero/aero_internal.h"

/* Position p and velocity v (both m, m/s, frame W) of the surface point (xi, eta) at t. */
typedef void (*lfi_aero_uvlm_surf_fn)(void *ctx, double t, double xi, double eta, double p[3],
                                      double v[3]);

typedef struct lfi_aero_uvlm_opts {
    int nc, ns;          /* chordwise panels, spanwise panels of the half-wing */
    int cosine;          /* 1: spanwise stations eta_j = sin(pi j / (2 ns)) (cosine over the
                            whole span); 0: uniform */
    double fw;           /* trailing-edge back leg f_w |V_rel| dt behind the trailing edge */
    double rho;          /* fluid density, kg/m^3 */
    double bound_core_m; /* core radius of the bound segments (a numerical floor), m */
    double wake_core_m;  /* core radius of the wake segments, m */
    int max_rows;        /* wake rows kept (the oldest dropped); 0: every row */
    int free_wake;       /* 1: wake vertices move with the local velocity (explicit Euler) */
    int threads;         /* OpenMP threads (results are the same for any count) */
} lfi_aero_uvlm_opts;

/* Loads of the half-wing (the mirror half's are the same with F_y, M_x, M_z negated). */
typedef struct lfi_aero_uvlm_loads {
    double F[3]; /* force of the air on the half-wing, N, frame W */
    double M[3]; /* its moment about the origin, N m */
    double P;    /* input power -sum F . V_body, W */
} lfi_aero_uvlm_loads;

typedef struct lfi_aero_uvlm lfi_aero_uvlm;

/* A solver for @p o that can keep up to o->max_rows wake rows, or @p max_steps rows when
 * o->max_rows = 0 (the number of steps it will be run). */
lf_status lfi_aero_uvlm_create(const lfi_aero_uvlm_opts *o, int max_steps, lfi_aero_uvlm **out,
                               lf_error *err);
void lfi_aero_uvlm_free(lfi_aero_uvlm *u);

/* One time step at time t, dt after the previous one (the first step is an impulsive start
 * from rest: Gamma = 0 before it): geometry, solve, loads, then the wake shed and convected
 * over dt (the next step's dt must be the same for a consistent wake; any dt > 0 works).
 * @p vinf the free stream in W (velocity of the air relative to the frame). @p colJ, @p colU:
 * NULL or 3 ns doubles: the Joukowski and the dGamma/dt force of each spanwise column. */
lf_status lfi_aero_uvlm_step(lfi_aero_uvlm *u, lfi_aero_uvlm_surf_fn f, void *ctx, double t,
                             double dt, const double vinf[3], lfi_aero_uvlm_loads *out,
                             double *colJ, double *colU, lf_error *err);

/* The steady vortex lattice of the same half-wing at time t (no dGamma/dt term): each
 * trailing-edge ring's wake is one ring of the same strength reaching 1e4 spans downstream. */
lf_status lfi_aero_uvlm_steady(const lfi_aero_uvlm_opts *o, lfi_aero_uvlm_surf_fn f, void *ctx,
                               double t, const double vinf[3], lfi_aero_uvlm_loads *out,
                               double *colJ, lf_error *err);

/* Wake rings held now, bound circulations (nc ns, chordwise row-major: i ns + j). */
int lfi_aero_uvlm_wake_rows(const lfi_aero_uvlm *u);
const double *lfi_aero_uvlm_gamma(const lfi_aero_uvlm *u);

/* Segment evaluations of the last step (for the benchmark). */
double lfi_aero_uvlm_evals(const lfi_aero_uvlm *u);

/* The lf_wing flapping case of `leapflap aero` with wing.model = uvlm (uvlm_wing.c). */
lf_status lfi_aero_uvlm_run(const lf_wing *w, const lf_aero_case_def *c, lf_aero_summary *sum,
                            lf_aero_series *ser, lf_error *err);

/* Scherer's (1968) finite wing (spec aero-uvlm-dynstall.md section 6): rectangular AR 3,
 * c = 0.1016 m, water, U = 3.048 m/s, f = 5 Hz, heave h/c = 0.6 and pitch theta_max about
 * 0.75 c with phase psi; the inviscid mean thrust coefficient C_T,inv over the last of
 * @p cycles cycles of @p steps_per_cycle steps, for each of the n conditions. */
lf_status lfi_aero_uvlm_scherer_ct(const lfi_aero_uvlm_opts *o, int cycles, int steps_per_cycle,
                                   int n, const double *theta_max_rad, const double *psi_rad,
                                   double *ct_inv, lf_error *err);

/* Spec section 6 score: mean over the n markers of |C_T,inv - cd0 - C_T,measured|. */
double lfi_aero_uvlm_scherer_mae(int n, const double *ct_inv, const double *ct_measured,
                                 double cd0);

/* The settings of the spec's section 8.6 for lfi_aero_uvlm_scherer_ct: N_c 8, N_s 12 per
 * half-wing (cosine), f_w 0.25, water, cores 1e-6 c, 1 thread; use 4 cycles of 48 steps. */
void lfi_aero_uvlm_scherer_opts(lfi_aero_uvlm_opts *o);

/* Steady lift slope (per rad, at alpha = 1 deg) of a flat wing of aspect ratio @p ar, rectangular
 * or elliptical (straight quarter-chord line), N_c x N_s panels per half-wing (cosine), and its
 * induced-drag factor C_Di pi AR / C_L^2 (@p ind may be NULL). */
lf_status lfi_aero_uvlm_lift_slope(double ar, int elliptic, int nc, int ns, double *cla,
                                   double *ind, lf_error *err);

/* Garrick's case: a rigid rectangular wing of aspect ratio 200 in pure heave z = h cos wt at
 * reduced frequency k = w c / (2U), N_c chordwise panels, steps of dc / U, 4 cycles, 2 cycles
 * of wake kept; the mean thrust and power coefficients of the midspan strip over the last
 * cycle (C_T = T / (q c dy), C_P = P / (q U c dy)) and its mean lift coefficient. */
lf_status lfi_aero_uvlm_garrick(double k, double h_over_c, int nc, double *ct, double *cp,
                                double *cl, lf_error *err);

/* The solver options of the wing's [uvlm] keys. */
void lfi_aero_uvlm_opts_from_def(const lf_wing *w, lfi_aero_uvlm_opts *o);

#endif
