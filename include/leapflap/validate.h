/* SPDX-License-Identifier: MIT */
/** @file
 *  `leapflap validate`: the published and analytic benchmarks, each computed by the
 *  library and returned as reference, ours, error, bound and a verdict (docs/cli.md
 *  "validate"). A bound is what the model achieves (rounded up), stated as such; the
 *  verdict is error <= bound. */
#ifndef LEAPFLAP_VALIDATE_H
#define LEAPFLAP_VALIDATE_H

#include "leapflap/aero.h"
#include "leapflap/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Verdict of one case. */
typedef enum lf_validate_verdict {
    LF_VALIDATE_PASS = 0, /**< error <= bound */
    LF_VALIDATE_FAIL = 1, /**< error > bound, or the computation failed */
    LF_VALIDATE_SKIP = 2  /**< not run here (e.g. the needed library is not built in) */
} lf_validate_verdict;

/** One benchmark. error = |ours - reference| (relative: divided by |reference|). */
typedef struct lf_validate_case {
    char id[48];      /**< stable key, e.g. "aero.scherer.mst_bl.cd0_057" */
    char group[16];   /**< linkage, leap, aero */
    char what[200];   /**< the case and its source */
    char unit[16];    /**< unit of reference and ours ("1" for dimensionless) */
    double reference; /**< the published or analytic value */
    double ours;      /**< what leapflap computes */
    double error;     /**< |ours - reference|, relative if relative */
    double bound;     /**< what the model achieves, rounded up: a regression bound */
    int relative;     /**< 1: error and bound relative to |reference| */
    lf_validate_verdict verdict;
    char note[200]; /**< why skipped or failed, or a remark; may be empty */
} lf_validate_case;

#define LF_VALIDATE_MAX_CASES 64

typedef struct lf_validate_report {
    int n;                   /**< cases filled */
    int npass, nfail, nskip; /**< verdict counts */
    lf_validate_case c[LF_VALIDATE_MAX_CASES];
} lf_validate_report;

/** Every case. Returns LF_OK when the report was filled (whatever the verdicts). */
LF_API lf_status lf_validate_run(lf_validate_report *rep, lf_error *err);

/* ---- Scherer's (1968) finite-wing thrust benchmark, one table of wing models ---- */

/** Scherer's 14 markers: theta_max (deg), psi (deg), measured C_T (Izraelevitz et al. 2017,
 *  Fig. 14). */
#define LF_SCHERER_NPOINTS 14
LF_API void lf_scherer_point(int i, double *theta_max_deg, double *psi_deg, double *ct);

/** A wing model that can fly Scherer's case: its name and its mean inviscid C_T at one
 *  condition (no friction; the caller subtracts C_d0). validate.c's table lists them; a new
 *  model (e.g. the vortex-lattice wing) is one row. */
typedef struct lf_wing_model_row {
    const char *name;  /**< key, e.g. "mst_bl" */
    const char *label; /**< e.g. "MST + Beddoes-Leishman" */
    lf_status (*scherer_ct)(const struct lf_wing_model_row *row, double theta_max_rad,
                            double psi_rad, double *ct, lf_error *err);
    int dynamic_stall; /**< for the MST rows: lf_mst_def.dynamic_stall */
    double bound_057;  /**< MAE with C_d0 = 0.057 this model achieves, rounded up */
    double bound_027;  /**< ... with C_d0 = 0.027 */
} lf_wing_model_row;

/** The table of wing models scored on Scherer (n rows). */
LF_API const lf_wing_model_row *lf_validate_wing_models(int *n);

/** Mean absolute error over the 14 markers of C_T - cd0 against the measured C_T; ct[14]
 *  (may be NULL) receives the model's inviscid C_T. */
LF_API lf_status lf_scherer_mae(const lf_wing_model_row *row, double cd0, double *mae, double *ct,
                                lf_error *err);

/** The MST rows' C_T (inviscid: friction off; alpha0 = cmac = 0, symmetric section; every
 *  other constant at the project default): the harness of tests/test_aero_scherer.c. */
LF_API lf_status lf_scherer_ct_mst(const lf_wing_model_row *row, double theta_max_rad,
                                   double psi_rad, double *ct, lf_error *err);

/** Mean thrust and input-power coefficients (per unit span, ref. 1/2 rho U^2 c and
 *  1/2 rho U^3 c) of MST's 2-D strip (AR -> infinity, attached, no friction, eta_s = 1)
 *  plunging h = h0 cos(wt) at reduced frequency k (dynamic_stall 0 or 1). */
LF_API lf_status lf_validate_garrick_mst(int dynamic_stall, double k, double h0_over_c, double *ct,
                                         double *cp, lf_error *err);

/** Theodorsen's exact C(k) = F + iG = H1(k) / (H1(k) + i H0(k)), H = Hankel of the 2nd kind. */
LF_API void lf_theodorsen(double k, double *F, double *G);

#ifdef __cplusplus
}
#endif
#endif
