/* SPDX-License-Identifier: MIT */
/* Internal ODE integrator interface: the only code that includes SUNDIALS
 * headers is in src/ode/ (ode.c: CVODE, BDF or Adams, dense linear solver,
 * root finding for events; nvec.c: the state vectors' arithmetic). Each
 * lfi_ode owns its own SUNContext, so integrators in different threads never
 * share state. */
#ifndef LF_ODE_H
#define LF_ODE_H

#include "leapflap/common.h"

/* Right-hand side ydot = f(t, y). Return 0 on success, >0 for a recoverable
 * error (the solver retries with a smaller step), <0 to abort. */
typedef int (*lfi_ode_rhs_fn)(double t, const double *y, double *ydot, void *user);
/* Event functions g[0..nroots-1](t, y); an event is a sign change of g[i]. */
typedef int (*lfi_ode_root_fn)(double t, const double *y, double *g, void *user);

typedef enum lfi_ode_method { LFI_ODE_BDF = 0, LFI_ODE_ADAMS = 1 } lfi_ode_method;

/* Nonlinear iteration of each implicit step: Newton with a dense
 * difference-quotient Jacobian (robust for stiff terms), or fixed-point
 * (functional) iteration, which needs no Jacobian and suits non-stiff
 * problems integrated with Adams (far fewer right-hand-side evaluations
 * when the state is large). */
typedef enum lfi_ode_iteration { LFI_ODE_NEWTON = 0, LFI_ODE_FIXEDPOINT = 1 } lfi_ode_iteration;

typedef struct lfi_ode_opts {
    double rtol;           /* relative tolerance, default 1e-9 */
    double atol;           /* absolute tolerance (all components), default 1e-12 */
    double max_step;       /* largest step, s (0: no limit) */
    double init_step;      /* first step, s (0: solver's choice) */
    long max_steps;        /* steps per advance call before giving up (default 100000) */
    lfi_ode_method method; /* default LFI_ODE_ADAMS (non-stiff mechanics) */
    int nroots;            /* number of event functions (0: none) */
    lfi_ode_root_fn roots;
    const int *root_dir; /* per event: +1 rising only, -1 falling only, 0 both; NULL: both */
    lfi_ode_iteration iteration; /* nonlinear solver of each step, default LFI_ODE_NEWTON */
    double nonlin_conv_coef;     /* coefficient of the corrector's convergence test relative to
                                  * the local error test (CVODE nlscoef); 0: CVODE's 0.1 */
} lfi_ode_opts;

typedef struct lfi_ode lfi_ode;

void lfi_ode_opts_default(lfi_ode_opts *o);

/* Create an integrator for @p n states starting at (t0, y0). */
lfi_ode *lfi_ode_create(int n, lfi_ode_rhs_fn rhs, void *user, const lfi_ode_opts *opts, double t0,
                        const double *y0, lf_error *err);
void lfi_ode_free(lfi_ode *ode);

/* Integrate towards @p tout. Returns LF_OK with *t == tout, or LF_OK with
 * *event >= 0 when event function *event fired first (then *t is the event
 * time, located by CVODE's root finder to within its tolerance, and y the
 * state there; events[i] (if non-NULL, length nroots) is +1/-1/0 for each
 * function: rising, falling, none). *event is -1 when no event fired.
 * On failure returns LF_ESOLVER with a message naming t and the CVODE flag. */
lf_status lfi_ode_advance(lfi_ode *ode, double tout, double *t, double *y, int *event, int *events,
                          lf_error *err);

/* One internal step towards @p tout (CV_ONE_STEP); same returns as advance. */
lf_status lfi_ode_step(lfi_ode *ode, double tout, double *t, double *y, int *event, int *events,
                       lf_error *err);

/* Restart from (t0, y0), e.g. after a discontinuity or an event handled by the caller. */
lf_status lfi_ode_reinit(lfi_ode *ode, double t0, const double *y0, lf_error *err);

/* Statistics: number of steps and of RHS evaluations so far. */
void lfi_ode_stats(const lfi_ode *ode, long *nsteps, long *nrhs);

/* ---- added by the infrastructure engineer (ode.c) ----
 * Change the largest step (s) from now on; 0 removes the limit. */
lf_status lfi_ode_set_max_step(lfi_ode *ode, double max_step_s, lf_error *err);
/* Never integrate past @p tstop_s (e.g. a known discontinuity): advance to a
 * tout beyond it returns LF_OK with *t == tstop_s and *event == -1. NAN
 * clears it. A stop time at or behind the current time is ignored. */
lf_status lfi_ode_set_stop_time(lfi_ode *ode, double tstop_s, lf_error *err);

/* ---- added by the performance engineer (ode.c) ----
 * Per-component tolerances from now on: relative @p rtol, absolute atol[i] for
 * component i (all n > 0; e.g. a looser absolute tolerance on dimensionless
 * fractions than on states in SI units). Kept across lfi_ode_reinit. */
lf_status lfi_ode_set_tolerances(lfi_ode *ode, double rtol, const double *atol, lf_error *err);

/* Fixed-step classical RK4 (for reference solutions and cheap inner loops):
 * integrate n states from t0 to t1 in nsteps steps, in place. */
lf_status lfi_ode_rk4(int n, lfi_ode_rhs_fn rhs, void *user, double t0, double t1, int nsteps,
                      double *y, lf_error *err);

#endif
