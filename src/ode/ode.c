/* SPDX-License-Identifier: MIT */
/* CVODE (SUNDIALS 6.x) behind the lfi_ode interface. The files of src/ode/
 * (this one and nvec.c) are the only ones of the project that include
 * SUNDIALS headers.
 *
 * Choices (see docs/numerics.md):
 *  - each lfi_ode owns its SUNContext, vectors, matrix, linear solver and
 *    CVODE memory, so integrators in different threads share nothing;
 *  - Adams or BDF, with Newton iteration (dense linear solver, difference-
 *    quotient Jacobian: robust when a stiff ground-contact spring appears in
 *    otherwise non-stiff mechanics) or fixed-point iteration (lfi_ode_opts);
 *  - the state vectors are serial vectors whose arithmetic is compiled with
 *    the project (nvec.h: Debian's SUNDIALS is built without optimisation);
 *  - SUNDIALS' own messages are captured by an error handler into the lfi_ode
 *    (the library never prints) and quoted in error messages;
 *  - a right-hand side that returns a non-finite derivative is treated as a
 *    recoverable failure (CVODE retries with a smaller step) and named in the
 *    message if the step still fails. */
#include "ode/ode.h"
#include "ode/nvec.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct lfi_ode {
    int n;
    lfi_ode_rhs_fn rhs;
    lfi_ode_root_fn roots;
    void *user;
    int nroots;
    int method;

    SUNContext ctx;
    void *mem;
    N_Vector y;
    SUNMatrix A;
    SUNLinearSolver LS;
    SUNNonlinearSolver NLS; /* fixed-point iteration only */
    int *rootsfound;
    int *rootdir;

    double t;                /* time of the state last returned (or t0) */
    double tstop_user;       /* user stop time, NAN when none */
    int tstop_set;           /* a stop time is currently set inside CVODE */
    long nst_base, nfe_base; /* counters accumulated over re-initialisations */

    /* diagnostics filled by the callbacks */
    char cv_msg[256];    /* last message from SUNDIALS' error handler */
    int rhs_status;      /* last non-zero return of the user RHS */
    double rhs_fail_t;   /* time of that return */
    int nonfinite_idx;   /* component of a non-finite derivative, or -1 */
    double nonfinite_t;  /* time of it */
    int nonfinite_count; /* non-finite derivatives during the current call */
};

/* Non-finite derivatives tolerated (as recoverable) per advance/step call. */
#define LF_ODE_MAX_NONFINITE 20

/* ---- callbacks -------------------------------------------------------- */

static void err_handler(int error_code, const char *module, const char *function, char *msg,
                        void *data)
{
    lfi_ode *ode = data;
    (void)error_code;
    snprintf(ode->cv_msg, sizeof ode->cv_msg, "%s: %s", function ? function : "?", msg ? msg : "");
    (void)module;
}

static int rhs_wrap(sunrealtype t, N_Vector y, N_Vector ydot, void *data)
{
    lfi_ode *ode = data;
    double *yd = N_VGetArrayPointer(ydot);
    int rc = ode->rhs(t, N_VGetArrayPointer(y), yd, ode->user);
    if (rc != 0) {
        ode->rhs_status = rc;
        ode->rhs_fail_t = t;
        return rc;
    }
    for (int i = 0; i < ode->n; i++) {
        if (!isfinite(yd[i])) {
            ode->nonfinite_idx = i;
            ode->nonfinite_t = t;
            ode->rhs_fail_t = t;
            /* recoverable: CVODE retries with a smaller step (a step that
             * overshot into an undefined region); but a derivative that stays
             * non-finite however small the step gets is a model failure. */
            ode->rhs_status = ++ode->nonfinite_count > LF_ODE_MAX_NONFINITE ? -1 : 1;
            return ode->rhs_status;
        }
    }
    return 0;
}

static int root_wrap(sunrealtype t, N_Vector y, sunrealtype *g, void *data)
{
    lfi_ode *ode = data;
    return ode->roots(t, N_VGetArrayPointer(y), g, ode->user);
}

/* ---- helpers ---------------------------------------------------------- */

/* Fill err with a message naming the time, the CVODE flag and its detail. */
static lf_status cv_fail(lfi_ode *ode, lf_error *err, const char *what, double t, int flag)
{
    char *name = CVodeGetReturnFlagName(flag); /* malloc'ed by SUNDIALS 6 */
    char detail[320] = "";
    if (ode->nonfinite_idx >= 0) {
        snprintf(detail, sizeof detail,
                 "the right-hand side gave a non-finite derivative of state %d at t = %.10g s",
                 ode->nonfinite_idx, ode->nonfinite_t);
    } else if (flag == CV_RHSFUNC_FAIL || flag == CV_FIRST_RHSFUNC_ERR ||
               flag == CV_UNREC_RHSFUNC_ERR) {
        snprintf(detail, sizeof detail, "the right-hand side returned %d at t = %.10g s",
                 ode->rhs_status, ode->rhs_fail_t);
    } else if (flag == CV_REPTD_RHSFUNC_ERR) {
        snprintf(detail, sizeof detail,
                 "the right-hand side kept reporting a recoverable error (last %d at t = %.10g s)",
                 ode->rhs_status, ode->rhs_fail_t);
    } else if (flag == CV_TOO_MUCH_WORK) {
        snprintf(detail, sizeof detail,
                 "the step limit (max_steps) was reached; raise it or check the model");
    } else if (ode->cv_msg[0]) {
        snprintf(detail, sizeof detail, "%s", ode->cv_msg);
    }
    lf_error_set(err, LF_ESOLVER, "ODE %s failed at t = %.10g s (CVODE %s)%s%s", what, t,
                 name ? name : "unknown flag", detail[0] ? ": " : "", detail);
    free(name);
    return LF_ESOLVER;
}

static lf_status check_opts(const lfi_ode_opts *o, lf_error *err)
{
    if (!(o->rtol > 0.0 && o->rtol <= 0.1))
        return lf_error_set(err, LF_EINVAL, "ODE rtol = %g is out of range (0, 0.1]", o->rtol);
    if (!(o->atol >= 0.0 && isfinite(o->atol)))
        return lf_error_set(err, LF_EINVAL, "ODE atol = %g is out of range [0, inf)", o->atol);
    if (!(o->max_step >= 0.0 && isfinite(o->max_step)))
        return lf_error_set(err, LF_EINVAL, "ODE max_step = %g s is out of range [0, inf)",
                            o->max_step);
    if (!(o->init_step >= 0.0 && isfinite(o->init_step)))
        return lf_error_set(err, LF_EINVAL, "ODE init_step = %g s is out of range [0, inf)",
                            o->init_step);
    if (o->max_steps < 1)
        return lf_error_set(err, LF_EINVAL, "ODE max_steps = %ld is out of range [1, inf)",
                            o->max_steps);
    if (o->method != LFI_ODE_BDF && o->method != LFI_ODE_ADAMS)
        return lf_error_set(err, LF_EINVAL,
                            "ODE method = %d is not LFI_ODE_BDF (0) or LFI_ODE_ADAMS (1)",
                            (int)o->method);
    if (!(o->nonlin_conv_coef >= 0.0 && isfinite(o->nonlin_conv_coef)))
        return lf_error_set(err, LF_EINVAL,
                            "ODE nonlin_conv_coef = %g is out of range [0, inf) (0: CVODE's 0.1)",
                            o->nonlin_conv_coef);
    if (o->nroots < 0 || o->nroots > 1000)
        return lf_error_set(err, LF_EINVAL, "ODE nroots = %d is out of range [0, 1000]", o->nroots);
    if (o->nroots > 0 && !o->roots)
        return lf_error_set(err, LF_EINVAL,
                            "ODE nroots = %d but no event function (roots) was given", o->nroots);
    if (o->root_dir) {
        for (int i = 0; i < o->nroots; i++)
            if (o->root_dir[i] < -1 || o->root_dir[i] > 1)
                return lf_error_set(err, LF_EINVAL, "ODE root_dir[%d] = %d is not -1, 0 or +1", i,
                                    o->root_dir[i]);
    }
    return LF_OK;
}

static lf_status check_state(int n, const double *y, double t, lf_error *err)
{
    if (!isfinite(t))
        return lf_error_set(err, LF_EINVAL, "ODE initial time t0 = %g s is not finite", t);
    for (int i = 0; i < n; i++)
        if (!isfinite(y[i]))
            return lf_error_set(err, LF_EINVAL,
                                "ODE initial state y0[%d] = %g is not finite at t0 = %g s", i, y[i],
                                t);
    return LF_OK;
}

/* ---- public ----------------------------------------------------------- */

void lfi_ode_opts_default(lfi_ode_opts *o)
{
    memset(o, 0, sizeof *o);
    o->rtol = 1e-9;
    o->atol = 1e-12;
    o->max_step = 0.0;
    o->init_step = 0.0;
    o->max_steps = 100000;
    o->method = LFI_ODE_ADAMS;
    o->nroots = 0;
    o->roots = NULL;
    o->root_dir = NULL;
}

void lfi_ode_free(lfi_ode *ode)
{
    if (!ode)
        return;
    if (ode->mem)
        CVodeFree(&ode->mem);
    if (ode->LS)
        SUNLinSolFree(ode->LS);
    if (ode->NLS)
        SUNNonlinSolFree(ode->NLS);
    if (ode->A)
        SUNMatDestroy(ode->A);
    if (ode->y)
        N_VDestroy(ode->y);
    if (ode->ctx)
        SUNContext_Free(&ode->ctx);
    free(ode->rootsfound);
    free(ode->rootdir);
    free(ode);
}

lfi_ode *lfi_ode_create(int n, lfi_ode_rhs_fn rhs, void *user, const lfi_ode_opts *opts, double t0,
                        const double *y0, lf_error *err)
{
    lfi_ode_opts def;
    if (!opts) {
        lfi_ode_opts_default(&def);
        opts = &def;
    }
    if (n < 1) {
        lf_error_set(err, LF_EINVAL, "ODE state size n = %d is out of range [1, inf)", n);
        return NULL;
    }
    if (!rhs || !y0) {
        lf_error_set(err, LF_EINVAL, "ODE needs a right-hand side and an initial state (got %s)",
                     !rhs ? "no right-hand side" : "no initial state");
        return NULL;
    }
    if (check_opts(opts, err) != LF_OK || check_state(n, y0, t0, err) != LF_OK)
        return NULL;

    lfi_ode *ode = calloc(1, sizeof *ode);
    if (!ode) {
        lf_error_set(err, LF_ENOMEM, "ODE: out of memory allocating the integrator");
        return NULL;
    }
    ode->n = n;
    ode->rhs = rhs;
    ode->roots = opts->roots;
    ode->user = user;
    ode->nroots = opts->nroots;
    ode->method = opts->method;
    ode->t = t0;
    ode->tstop_user = NAN;
    ode->nonfinite_idx = -1;

    const char *stage = "SUNContext_Create";
    int flag = 0;
    if (SUNContext_Create(NULL, &ode->ctx) != 0)
        goto fail_mem;
    stage = "N_VNew_Serial";
    ode->y = lfi_ode_nvec_new(n, ode->ctx);
    if (!ode->y)
        goto fail_mem;
    memcpy(N_VGetArrayPointer(ode->y), y0, (size_t)n * sizeof(double));
    stage = "CVodeCreate";
    ode->mem = CVodeCreate(opts->method == LFI_ODE_BDF ? CV_BDF : CV_ADAMS, ode->ctx);
    if (!ode->mem)
        goto fail_mem;
    /* From here on SUNDIALS reports through err_handler, never to stderr. */
    flag = CVodeSetErrHandlerFn(ode->mem, err_handler, ode);
    if (flag != CV_SUCCESS)
        goto fail_flag;
    stage = "CVodeInit";
    flag = CVodeInit(ode->mem, rhs_wrap, t0, ode->y);
    if (flag != CV_SUCCESS)
        goto fail_flag;
    flag = CVodeSetUserData(ode->mem, ode);
    if (flag != CV_SUCCESS)
        goto fail_flag;
    stage = "CVodeSStolerances";
    flag = CVodeSStolerances(ode->mem, opts->rtol, opts->atol);
    if (flag != CV_SUCCESS)
        goto fail_flag;
    if (opts->iteration == LFI_ODE_FIXEDPOINT) {
        stage = "SUNNonlinSol_FixedPoint";
        ode->NLS = SUNNonlinSol_FixedPoint(ode->y, 0, ode->ctx);
        if (!ode->NLS)
            goto fail_mem;
        flag = CVodeSetNonlinearSolver(ode->mem, ode->NLS);
        if (flag != CV_SUCCESS)
            goto fail_flag;
    } else {
        stage = "SUNDenseMatrix";
        ode->A = SUNDenseMatrix(n, n, ode->ctx);
        if (!ode->A)
            goto fail_mem;
        ode->LS = SUNLinSol_Dense(ode->y, ode->A, ode->ctx);
        if (!ode->LS)
            goto fail_mem;
        stage = "CVodeSetLinearSolver";
        flag = CVodeSetLinearSolver(ode->mem, ode->LS, ode->A); /* DQ Jacobian: none given */
        if (flag != CV_SUCCESS)
            goto fail_flag;
    }
    if (opts->nonlin_conv_coef > 0.0) {
        stage = "CVodeSetNonlinConvCoef";
        flag = CVodeSetNonlinConvCoef(ode->mem, opts->nonlin_conv_coef);
        if (flag != CV_SUCCESS)
            goto fail_flag;
    }
    stage = "CVodeSetMaxNumSteps";
    flag = CVodeSetMaxNumSteps(ode->mem, opts->max_steps);
    if (flag != CV_SUCCESS)
        goto fail_flag;
    if (opts->max_step > 0.0) {
        stage = "CVodeSetMaxStep";
        flag = CVodeSetMaxStep(ode->mem, opts->max_step);
        if (flag != CV_SUCCESS)
            goto fail_flag;
    }
    if (opts->init_step > 0.0) {
        stage = "CVodeSetInitStep";
        flag = CVodeSetInitStep(ode->mem, opts->init_step);
        if (flag != CV_SUCCESS)
            goto fail_flag;
    }
    /* The "t + h = t" warning only goes to the handler; silence it entirely. */
    CVodeSetMaxHnilWarns(ode->mem, -1);
    if (ode->nroots > 0) {
        stage = "CVodeRootInit";
        ode->rootsfound = calloc((size_t)ode->nroots, sizeof(int));
        ode->rootdir = calloc((size_t)ode->nroots, sizeof(int));
        if (!ode->rootsfound || !ode->rootdir)
            goto fail_mem;
        flag = CVodeRootInit(ode->mem, ode->nroots, root_wrap);
        if (flag != CV_SUCCESS)
            goto fail_flag;
        if (opts->root_dir) {
            memcpy(ode->rootdir, opts->root_dir, (size_t)ode->nroots * sizeof(int));
            flag = CVodeSetRootDirection(ode->mem, ode->rootdir);
            if (flag != CV_SUCCESS)
                goto fail_flag;
        }
        /* An event function that is zero at t0 (e.g. restart on the ground
         * after a bounce) is expected here, not worth a warning. */
        CVodeSetNoInactiveRootWarn(ode->mem);
    }
    return ode;

fail_mem:
    lf_error_set(err, LF_ENOMEM, "ODE: %s failed (out of memory) creating a %d-state integrator",
                 stage, n);
    lfi_ode_free(ode);
    return NULL;
fail_flag:
    cv_fail(ode, err, stage, t0, flag);
    lfi_ode_free(ode);
    return NULL;
}

/* Make CVODE's stop time @p ts (NAN: none). 6.4.1 has no CVodeClearStopTime,
 * so "none" is a stop time out of reach in the direction of integration. */
static int apply_stop(lfi_ode *ode, double ts, double dir)
{
    if (isnan(ts)) {
        if (!ode->tstop_set)
            return CV_SUCCESS;
        ode->tstop_set = 0;
        return CVodeSetStopTime(ode->mem, dir >= 0 ? 0.5 * DBL_MAX : -0.5 * DBL_MAX);
    }
    ode->tstop_set = 1;
    return CVodeSetStopTime(ode->mem, ts);
}

static lf_status advance_impl(lfi_ode *ode, double tout, double *t, double *y, int *event,
                              int *events, lf_error *err, int one_step)
{
    if (event)
        *event = -1;
    if (events)
        for (int i = 0; i < ode->nroots; i++)
            events[i] = 0;
    if (!ode || !t || !y)
        return lf_error_set(err, LF_EINVAL, "ODE advance: integrator, t and y must not be NULL");
    if (!isfinite(tout))
        return lf_error_set(err, LF_EINVAL, "ODE advance: tout = %g s is not finite", tout);

    double dir = tout >= ode->t ? 1.0 : -1.0;
    double ts = ode->tstop_user;
    /* a user stop time at or behind the current time no longer applies */
    if (!isnan(ts) && (ts - ode->t) * dir <= 0.0)
        ts = NAN;
    if (one_step && (isnan(ts) || (tout - ts) * dir < 0.0))
        ts = tout; /* a single step never passes tout */
    double target = tout;
    if (!isnan(ts) && (target - ts) * dir > 0.0)
        target = ts;

    if (target == ode->t) { /* nothing to integrate: hand back the current state */
        memcpy(y, N_VGetArrayPointer(ode->y), (size_t)ode->n * sizeof(double));
        *t = ode->t;
        return LF_OK;
    }
    int flag = apply_stop(ode, ts, dir);
    if (flag != CV_SUCCESS)
        return cv_fail(ode, err, "stop time", ode->t, flag);

    ode->cv_msg[0] = '\0';
    ode->nonfinite_idx = -1;
    ode->nonfinite_count = 0;
    ode->rhs_status = 0;
    sunrealtype tret = ode->t;
    flag = CVode(ode->mem, target, ode->y, &tret, one_step ? CV_ONE_STEP : CV_NORMAL);
    if (flag < 0) {
        sunrealtype tcur = ode->t;
        CVodeGetCurrentTime(ode->mem, &tcur);
        return cv_fail(ode, err, "integration", tcur, flag);
    }
    ode->t = tret;
    *t = tret;
    memcpy(y, N_VGetArrayPointer(ode->y), (size_t)ode->n * sizeof(double));
    if (flag == CV_ROOT_RETURN) {
        flag = CVodeGetRootInfo(ode->mem, ode->rootsfound);
        if (flag != CV_SUCCESS)
            return cv_fail(ode, err, "root information", tret, flag);
        int first = -1;
        for (int i = 0; i < ode->nroots; i++) {
            if (ode->rootsfound[i] != 0 && first < 0)
                first = i;
            if (events)
                events[i] = ode->rootsfound[i];
        }
        if (event)
            *event = first;
    }
    return LF_OK;
}

lf_status lfi_ode_advance(lfi_ode *ode, double tout, double *t, double *y, int *event, int *events,
                          lf_error *err)
{
    return advance_impl(ode, tout, t, y, event, events, err, 0);
}

lf_status lfi_ode_step(lfi_ode *ode, double tout, double *t, double *y, int *event, int *events,
                       lf_error *err)
{
    return advance_impl(ode, tout, t, y, event, events, err, 1);
}

/* ---- added by the performance engineer ---- */
lf_status lfi_ode_set_tolerances(lfi_ode *ode, double rtol, const double *atol, lf_error *err)
{
    if (!ode || !atol)
        return lf_error_set(err, LF_EINVAL, "ODE tolerances: integrator and atol must not be NULL");
    if (!(rtol >= 0 && rtol < 1))
        return lf_error_set(err, LF_EINVAL, "ODE tolerances: rtol = %g, allowed [0, 1)", rtol);
    for (int i = 0; i < ode->n; i++) {
        if (!(atol[i] > 0 && isfinite(atol[i])))
            return lf_error_set(err, LF_EINVAL, "ODE tolerances: atol[%d] = %g, allowed (0, inf)",
                                i, atol[i]);
    }
    N_Vector av = N_VClone(ode->y);
    if (!av)
        return lf_error_set(err, LF_ENOMEM, "ODE tolerances: out of memory");
    memcpy(N_VGetArrayPointer(av), atol, (size_t)ode->n * sizeof(double));
    int flag = CVodeSVtolerances(ode->mem, rtol, av); /* CVODE keeps its own copy */
    N_VDestroy(av);
    if (flag != CV_SUCCESS)
        return cv_fail(ode, err, "tolerances", ode->t, flag);
    return LF_OK;
}

lf_status lfi_ode_reinit(lfi_ode *ode, double t0, const double *y0, lf_error *err)
{
    if (!ode || !y0)
        return lf_error_set(err, LF_EINVAL, "ODE reinit: integrator and y0 must not be NULL");
    lf_status st = check_state(ode->n, y0, t0, err);
    if (st != LF_OK)
        return st;
    long nst = 0, nfe = 0, nfeLS = 0;
    CVodeGetNumSteps(ode->mem, &nst);
    CVodeGetNumRhsEvals(ode->mem, &nfe);
    CVodeGetNumLinRhsEvals(ode->mem, &nfeLS);
    memcpy(N_VGetArrayPointer(ode->y), y0, (size_t)ode->n * sizeof(double));
    int flag = CVodeReInit(ode->mem, t0, ode->y);
    if (flag != CV_SUCCESS)
        return cv_fail(ode, err, "re-initialisation", t0, flag);
    ode->nst_base += nst;
    ode->nfe_base += nfe + nfeLS;
    ode->t = t0;
    ode->tstop_set = 1; /* force apply_stop to reset CVODE's stop time */
    return LF_OK;
}

void lfi_ode_stats(const lfi_ode *ode, long *nsteps, long *nrhs)
{
    long nst = 0, nfe = 0, nfeLS = 0;
    if (ode) {
        CVodeGetNumSteps(ode->mem, &nst);
        CVodeGetNumRhsEvals(ode->mem, &nfe);
        CVodeGetNumLinRhsEvals(ode->mem, &nfeLS);
    }
    if (nsteps)
        *nsteps = ode ? ode->nst_base + nst : 0;
    if (nrhs)
        *nrhs = ode ? ode->nfe_base + nfe + nfeLS : 0;
}

lf_status lfi_ode_set_max_step(lfi_ode *ode, double max_step_s, lf_error *err)
{
    if (!ode)
        return lf_error_set(err, LF_EINVAL, "ODE set_max_step: integrator must not be NULL");
    if (!(max_step_s >= 0.0 && isfinite(max_step_s)))
        return lf_error_set(err, LF_EINVAL, "ODE max_step = %g s is out of range [0, inf)",
                            max_step_s);
    int flag = CVodeSetMaxStep(ode->mem, max_step_s); /* 0 means no limit in CVODE too */
    if (flag != CV_SUCCESS)
        return cv_fail(ode, err, "set_max_step", ode->t, flag);
    return LF_OK;
}

lf_status lfi_ode_set_stop_time(lfi_ode *ode, double tstop_s, lf_error *err)
{
    if (!ode)
        return lf_error_set(err, LF_EINVAL, "ODE set_stop_time: integrator must not be NULL");
    if (!isnan(tstop_s) && !isfinite(tstop_s))
        return lf_error_set(err, LF_EINVAL, "ODE stop time = %g s is not finite (NAN clears it)",
                            tstop_s);
    ode->tstop_user = tstop_s;
    return LF_OK;
}

lf_status lfi_ode_rk4(int n, lfi_ode_rhs_fn rhs, void *user, double t0, double t1, int nsteps,
                      double *y, lf_error *err)
{
    if (n < 1)
        return lf_error_set(err, LF_EINVAL, "RK4: state size n = %d is out of range [1, inf)", n);
    if (nsteps < 1)
        return lf_error_set(err, LF_EINVAL, "RK4: nsteps = %d is out of range [1, inf)", nsteps);
    if (!rhs || !y)
        return lf_error_set(err, LF_EINVAL, "RK4: right-hand side and state must not be NULL");
    if (!isfinite(t0) || !isfinite(t1))
        return lf_error_set(err, LF_EINVAL, "RK4: t0 = %g s and t1 = %g s must be finite", t0, t1);
    double *w = malloc(5 * (size_t)n * sizeof(double));
    if (!w)
        return lf_error_set(err, LF_ENOMEM, "RK4: out of memory for %d states", n);
    double *k1 = w, *k2 = w + n, *k3 = w + 2 * n, *k4 = w + 3 * n, *yt = w + 4 * n;
    const double h = (t1 - t0) / nsteps;
    lf_status st = LF_OK;
    for (int s = 0; s < nsteps; s++) {
        const double t = t0 + s * h; /* no accumulated round-off in t */
        int rc = rhs(t, y, k1, user);
        for (int i = 0; rc == 0 && i < n; i++)
            yt[i] = y[i] + 0.5 * h * k1[i];
        if (rc == 0)
            rc = rhs(t + 0.5 * h, yt, k2, user);
        for (int i = 0; rc == 0 && i < n; i++)
            yt[i] = y[i] + 0.5 * h * k2[i];
        if (rc == 0)
            rc = rhs(t + 0.5 * h, yt, k3, user);
        for (int i = 0; rc == 0 && i < n; i++)
            yt[i] = y[i] + h * k3[i];
        if (rc == 0)
            rc = rhs(t + h, yt, k4, user);
        if (rc != 0) {
            st = lf_error_set(err, LF_ESOLVER,
                              "RK4 failed at t = %.10g s: the right-hand side returned %d", t, rc);
            break;
        }
        for (int i = 0; i < n; i++)
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        for (int i = 0; i < n; i++) {
            if (!isfinite(y[i])) {
                st = lf_error_set(err, LF_ESOLVER,
                                  "RK4 failed at t = %.10g s: state %d became %g (step %g s "
                                  "too large?)",
                                  t + h, i, y[i], h);
                break;
            }
        }
        if (st != LF_OK)
            break;
    }
    free(w);
    return st;
}
