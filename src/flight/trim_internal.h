/* SPDX-License-Identifier: MIT */
/* Internal interface of the trim (trim.c, trim_avg.c): the cycle-averaged
 * quasi-steady model at a frozen body state (spec trim-control-optim 1.3), its
 * trim and the infeasibility margins (1.4), and a probe of the shooting
 * Jacobian for the tests. docs/flight.md has the equations. */
#ifndef LF_TRIM_INTERNAL_H
#define LF_TRIM_INTERNAL_H

#include "flight/fl_sim.h"
#include "leapflap/flight.h"

/* Indices of the three trim parameters. */
enum { LFI_FLIGHT_TP_FREQ = 0, LFI_FLIGHT_TP_THETA_A = 1, LFI_FLIGHT_TP_TAIL = 2 };

/* Cycle means of the loads at a frozen body state (u, w, q = 0, pitch). */
typedef struct lfi_flight_avg_out {
    double udot, wdot, qdot; /* mean accelerations of the simulator's equations, SI */
    double fx_N, fz_N;       /* mean aerodynamic force, body axes FRD */
    double lift_N, thrust_N; /* the same in wind axes: normal to the velocity (up), along it */
    double power_W;          /* mean wing (shaft) power */
    double xw_change;        /* max |X(end) - X(start)| of the separation states, last cycle */
    int cycles;              /* cycles integrated */
} lfi_flight_avg_out;

/* The averaged problem: the simulator (its setup's parameters are changed by
 * the evaluations) and what the trim asks for. */
typedef struct lfi_flight_avg_problem {
    lfi_flight_sim *sim;
    const lf_trim_def *td;
    int flapping;
    double period_fixed_s; /* averaging period when the wings do not flap */
    double p0[3];          /* configured parameters (frequency, theta_a offset, tail) */
    int np, pid[2];        /* unknown parameters */
    double mass_kg, g_m_s2, rho_kg_m3, area_m2, theta_a_base_rad;
    int nw;        /* separation states */
    double *work;  /* lfi_flight_avg_work_size doubles, caller-owned */
    lf_error err;  /* the last evaluation's failure */
    long nperiods; /* periods integrated */
} lfi_flight_avg_problem;

/* Doubles of work lfi_flight_avg_problem needs for @p nw separation states and @p n simulator
 * states. */
size_t lfi_flight_avg_work_size(int nw, int n);

/* Cycle means at speed V, body angle of attack alpha, path angle gamma and the
 * parameters p[3]; the separation states start from xw (nw) and are returned
 * periodic (to 1e-9 or after max_cycles) in xw. LF_OK or the integration's failure. */
lf_status lfi_flight_avg_eval(lfi_flight_avg_problem *ap, double V, double alpha, double gamma,
                              const double *p, double *xw, int min_cycles, int max_cycles,
                              lfi_flight_avg_out *o);

/* The averaged trim and the margins into @p a. On success (a->found) the
 * shooting guess: the body state x0[4] = (u, w, q = 0, pitch), the separation
 * states at phase 0 (xw, nw) and the parameters p[3]. Returns LF_OK whether or
 * not the averaged trim converged (a->found, a->feasible, a->verdict say);
 * an error only for an integration failure or bad input. */
lf_status lfi_flight_avg_trim(lfi_flight_avg_problem *ap, lf_trim_avg *a, double *x0, double *xw,
                              double *p);

/* For the tests: the scaled shooting Jacobian at the averaged guess of @p m,
 * by forward (central = 0) or central differences; J is n x n row-major
 * (capacity cap doubles), n = 4 + the unknown parameters (+ the separation
 * states with [trim] separation = newton). */
lf_status lfi_flight_trim_probe_jacobian(const struct lf_model *m, int central, double *J,
                                         size_t cap, int *n, lf_error *err);

#endif
