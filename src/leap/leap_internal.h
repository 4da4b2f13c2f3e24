/* SPDX-License-Identifier: MIT */
/* Internal interface of the leap stage: the stroke analysis, the kinematic
 * evaluation of the vehicle in one or two degrees of freedom, and helpers
 * shared by the run, the sizing and the MJCF export. */
#ifndef LF_LEAP_INTERNAL_H
#define LF_LEAP_INTERNAL_H

#include <complex.h>

#include "leapflap/leap.h"

#define LFI_LEAP_PI 3.14159265358979323846

/* C11's CMPLX; glibc leaves it undefined for some compilers (clang). A complex
 * is laid out as two doubles (C17 6.2.5p13). */
#ifndef CMPLX
static inline double complex lfi_leap_cmplx(double re, double im)
{
    double complex z;
    double *p = (double *)&z;
    p[0] = re;
    p[1] = im;
    return z;
}
#define CMPLX(re, im) lfi_leap_cmplx((re), (im))
#endif

/* The stroke from the crouch to the mechanical stop, checked for assembly
 * and for collinear (singular) poses. */
typedef struct lfi_leap_stroke {
    double crouch_rad;
    double stop_req_rad;     /* requested stop */
    double stop_rad;         /* effective stop */
    int dir;                 /* +1 / -1 */
    int stop_moved;          /* 1: moved short of a collinear pose */
    int has_collinear;       /* a collinear pose was found within reach */
    double collinear_rad;    /* crank angle of it */
    double collinear_mu_rad; /* transmission angle there */
    double mu_min_rad;       /* smallest transmission angle over the effective stroke */
    double max_turn_rad[5];  /* largest |turn| of link angles from the crouch (unwrapped) */
    char note[LF_LEAP_TEXT_SIZE];
} lfi_leap_stroke;

lf_status lfi_leap_stroke_of(const lf_leg_def *leg, const lf_leap_def *leap, lfi_leap_stroke *st,
                             lf_error *err);

/* Range checks of the four definitions against their tables (params.c). */
lf_status lfi_leap_check_defs(const lf_leg_def *leg, const lf_body_def *body,
                              const lf_spring_def *spring, const lf_leap_def *leap, lf_error *err);

/* Chain build with the stroke it used. */
lf_status lfi_leap_setup(const lf_leg_def *leg, const lf_body_def *body,
                         const lf_spring_def *spring, const lf_leap_def *leap, lf_leap_chain *c,
                         lfi_leap_stroke *st, lf_error *err);

/* Kinematics of one rigid body of the chain in the world. Generalised
 * coordinates q = (th2, psi): crank angle, foot rotation about the toe. */
typedef struct lfi_leap_bk {
    double complex r;  /* position */
    double complex v0; /* d r / d th2 */
    double complex v1; /* d r / d psi */
    double complex c;  /* acceleration at zero q'' (velocity products) */
    double th;         /* world angle of the body's link */
    double h, dh;      /* d th / d th2, d^2 th / d th2^2 */
    double m, Iz;      /* mass, inertia about its CoM */
} lfi_leap_bk;

/* Everything the dynamics needs at one state. */
typedef struct lfi_leap_ev {
    lf_fourbar_kin kin;
    lfi_leap_bk b[LF_CHAIN_NBODIES]; /* [1..4] links, [0] body */
    double th2, psi, w2, wpsi;
    double phi, dphi, twist, torque, Vs;
    double J, dJ;            /* 1-DOF: M00 and its derivative */
    double M[2][2], bias[2]; /* 2-DOF mass matrix and velocity terms */
    double Qg[2], Qs, Qd, Qe[2];
    double ext[3]; /* fx, fz, my on the body */
    double T, Vg;  /* kinetic and gravitational energy */
} lfi_leap_ev;

/* Kinematics and the ext-free generalised forces at (th2, psi, w2, wpsi). */
lf_status lfi_leap_eval(const lf_leap_chain *c, double th2, double psi, double w2, double wpsi,
                        lfi_leap_ev *e, lf_error *err);
/* The body state seen by the external-force hook. */
void lfi_leap_ev_body_state(const lfi_leap_ev *e, lf_leap_body_state *s);
/* Add an external load on the body (fx_N, fz_N, my_Nm). */
void lfi_leap_ev_add_ext(lfi_leap_ev *e, const double ext[3]);
/* Accelerations: free = 0 foot held (psi'' = 0), 1 foot free about the toe. */
lf_status lfi_leap_ev_accel(const lfi_leap_ev *e, int free, double *a2, double *apsi,
                            lf_error *err);
/* Ground reaction on the foot (world) for the accelerations. */
double complex lfi_leap_ev_grf(const lfi_leap_ev *e, const lf_leap_chain *c, double a2,
                               double apsi);
/* Generalised force the heel must supply on psi when the foot is held. */
double lfi_leap_ev_heel(const lfi_leap_ev *e, double a2);

/* Direction of psi that lifts the heel (+1 / -1). */
int lfi_leap_heel_lift_dir(const lf_leap_chain *c);

/* World transform of a foot-frame point at foot rotation psi. */
double complex lfi_leap_world(const lf_leap_chain *c, double complex rf, double psi);

static inline double lfi_leap_wrap(double x)
{
    while (x > LFI_LEAP_PI) {
        x -= 2.0 * LFI_LEAP_PI;
    }
    while (x <= -LFI_LEAP_PI) {
        x += 2.0 * LFI_LEAP_PI;
    }
    return x;
}

#endif
