/* SPDX-License-Identifier: MIT */
/* The leap stage's equations of motion against outside references:
 *  - spec/linkage.md §4.7 test vector D1 (Lagrange J, J', required input
 *    torque T12 = -1032.1057 N*m, and the 9x9 Newton-Euler joint forces);
 *  - Lagrange against Newton-Euler at states of the paper's vehicle (the
 *    input torque beyond the spring must vanish when th2'' comes from the
 *    Lagrange equation; the ground reaction of both must agree);
 *  - the two-degree-of-freedom (toe) terms against the one-degree form;
 *  - J' against a central difference of J. */
#include <complex.h>
#include <math.h>
#include <string.h>

#include "leap/leap_internal.h"
#include "leapflap/leap.h"
#include "lf_test.h"

#define DEG (M_PI / 180.0)

/* spec §4.7 D1: Norton E1 geometry in metres, uniform slender links with G at
 * mid-link and I_G = m L^2 / 12, spring k = 5 N*m/rad at O4 with rest 100 deg. */
static void d1_chain(lf_leap_chain *c)
{
    memset(c, 0, sizeof *c);
    c->fb = (lf_fourbar){.ground_m = 6.0, .crank_m = 2.0, .coupler_m = 7.0, .rocker_m = 9.0};
    c->branch = LF_BRANCH_OPEN;
    const double m[5] = {0, 0, 0.2, 0.7, 0.9};
    for (int l = LF_CRANK; l <= LF_ROCKER; l++) {
        double L = lf_fourbar_length(&c->fb, l);
        c->m[l].mass_kg = m[l];
        c->m[l].com_x_m = c->m[l].com_p_m = 0.5 * L;
        c->m[l].inertia_kg_m2 = m[l] * L * L / 12.0;
    }
    c->spring_joint = LF_JOINT_O4;
    c->spring_k_Nm_per_radian = 5.0;
    c->spring_rest_rad = 100.0 * DEG;
    c->spring_dir = 1;
    c->spring_phi0_rad = 117.0 * DEG;
    c->toe_x_m = 0.0;
    c->g_m_s2 = 0.0; /* D1 has no gravity */
}

static void test_d1_lagrange(void)
{
    lf_leap_chain c;
    d1_chain(&c);
    lf_leap_eom e;
    lf_error err;
    LF_CHECK(lf_leap_chain_eom(&c, 30.0 * DEG, 10.0, NULL, &e, &err) == LF_OK);
    LF_CHECK_NEAR(e.J_kg_m2, 8.004082, 5e-7);
    /* the spec's J' = -20.63007 and its Lagrange T12 = -1032.1057 carry the error
     * of its finite-difference accelerations (it states 1.7 ppm); exact here:
     * J' = -20.6300335, confirmed by a central difference of J (test_consistency)
     * and by an independent Richardson-extrapolated difference, -20.6300326 */
    LF_CHECK_REL(e.dJ_kg_m2, -20.63007, 2e-6);
    LF_CHECK_NEAR(e.kin.h[LF_ROCKER], -0.399173, 5e-7);
    /* required input torque for th2'' = 0: T12 = J'/2 w^2 - Q_spring */
    double T12 = 0.5 * e.dJ_kg_m2 * 100.0 - e.Q_spring_Nm - e.Q_grav_Nm;
    LF_CHECK_NEAR(T12, -1032.10, 0.005); /* printed value */
    LF_CHECK_REL(T12, -1032.1057, 2e-6); /* spec Lagrange, within its 1.7 ppm */
    LF_CHECK_REL(T12, -1032.1040, 5e-7); /* spec Newton-Euler */
    /* the spec's own form: J'/2 w^2 + k (th4 - th40) h4 */
    double th4 = e.kin.theta_rad[LF_ROCKER];
    LF_CHECK_NEAR(T12, 0.5 * e.dJ_kg_m2 * 100.0 + 5.0 * (th4 - 100.0 * DEG) * e.kin.h[LF_ROCKER],
                  1e-9);
}

static void test_d1_newton_euler(void)
{
    lf_leap_chain c;
    d1_chain(&c);
    lf_leap_joint_forces jf;
    lf_error err;
    LF_CHECK(lf_leap_chain_joint_forces(&c, 30.0 * DEG, 10.0, 0.0, NULL, &jf, &err) == LF_OK);
    /* spec: -1032.1040 (9x9 Newton-Euler with finite-difference accelerations) */
    LF_CHECK_NEAR(jf.T12_Nm, -1032.10, 0.005);
    LF_CHECK_REL(jf.T12_Nm, -1032.1040, 5e-7);
    /* joint forces, printed to 0.01 N (and 1.7 ppm of FD error) */
    const double tol = 0.006;
    LF_CHECK_NEAR(jf.F12[0], -111.74, tol);
    LF_CHECK_NEAR(jf.F12[1], -660.40, tol);
    LF_CHECK_NEAR(jf.F32[0], 94.42, tol);
    LF_CHECK_NEAR(jf.F32[1], 650.40, tol);
    LF_CHECK_NEAR(jf.F43[0], -92.50, tol);
    LF_CHECK_NEAR(jf.F43[1], 493.78, tol);
    LF_CHECK_NEAR(jf.F14[0], -254.87, tol);
    LF_CHECK_NEAR(jf.F14[1], 337.41, tol);
    /* Lagrange and Newton-Euler agree to rounding */
    lf_leap_eom e;
    LF_CHECK(lf_leap_chain_eom(&c, 30.0 * DEG, 10.0, NULL, &e, &err) == LF_OK);
    double T12 = 0.5 * e.dJ_kg_m2 * 100.0 - e.Q_spring_Nm;
    LF_CHECK_REL(jf.T12_Nm, T12, 1e-10);
}

static void paper_defaults(lf_leg_def *leg, lf_body_def *body, lf_spring_def *spring,
                           lf_leap_def *leap)
{
    lf_leg_default(leg);
    lf_body_default(body);
    lf_spring_default(spring);
    lf_leap_default(leap);
}

/* Lagrange vs Newton-Euler on the paper's vehicle, with gravity and an
 * external load, at several crank angles and rates. */
static void test_paper_lagrange_vs_newton_euler(void)
{
    lf_leg_def leg;
    lf_body_def body;
    lf_spring_def spring;
    lf_leap_def leap;
    paper_defaults(&leg, &body, &spring, &leap);
    spring.damping_Nms_per_radian = 1e-3;
    leap.legs = 2;
    lf_leap_chain c;
    lf_error err;
    LF_CHECK(lf_leap_chain_build(&leg, &body, &spring, &leap, &c, &err) == LF_OK);
    const double ext[3] = {0.3, 0.45, -0.002};
    for (int i = 0; i < 6; i++) {
        double th2 = (150.0 - 20.0 * i) * DEG, w2 = -50.0 * i;
        lf_leap_eom e;
        LF_CHECK(lf_leap_chain_eom(&c, th2, w2, ext, &e, &err) == LF_OK);
        lf_leap_joint_forces jf;
        LF_CHECK(lf_leap_chain_joint_forces(&c, th2, w2, e.alpha_rad_s2, ext, &jf, &err) == LF_OK);
        /* no torque beyond the spring is needed for the Lagrange acceleration */
        LF_CHECK_NEAR(jf.T12_Nm, 0.0, 1e-9 * fabs(e.spring_torque_Nm) + 1e-12);
        /* ground reaction: Newton-Euler (foot frame) vs sum m (a - g) - F_ext (world) */
        double complex gw = cexp(I * c.foot_angle_rad) * CMPLX(jf.ground[0], jf.ground[1]);
        double scale = fabs(e.grf_z_N) + fabs(e.grf_x_N);
        LF_CHECK_NEAR(creal(gw), e.grf_x_N, 1e-10 * scale);
        LF_CHECK_NEAR(cimag(gw), e.grf_z_N, 1e-10 * scale);
    }
}

/* J' against a central difference of J; the 2-DOF mass matrix with the foot
 * held equals the 1-DOF J and its velocity term equals J'/2 w^2. */
static void test_consistency(void)
{
    lf_leg_def leg;
    lf_body_def body;
    lf_spring_def spring;
    lf_leap_def leap;
    paper_defaults(&leg, &body, &spring, &leap);
    leap.foot_mode = LF_FOOT_TOE;
    lf_leap_chain c;
    lf_error err;
    LF_CHECK(lf_leap_chain_build(&leg, &body, &spring, &leap, &c, &err) == LF_OK);
    for (int i = 0; i < 5; i++) {
        double th2 = (155.0 - 30.0 * i) * DEG, h = 1e-5, w2 = -120.0;
        lfi_leap_ev e, ep, em;
        LF_CHECK(lfi_leap_eval(&c, th2, 0.0, w2, 0.0, &e, &err) == LF_OK);
        LF_CHECK(lfi_leap_eval(&c, th2 + h, 0.0, w2, 0.0, &ep, &err) == LF_OK);
        LF_CHECK(lfi_leap_eval(&c, th2 - h, 0.0, w2, 0.0, &em, &err) == LF_OK);
        LF_CHECK_REL(e.dJ, (ep.J - em.J) / (2.0 * h), 1e-6);
        LF_CHECK_REL(e.M[0][0], e.J, 1e-13);
        LF_CHECK_REL(e.bias[0], 0.5 * e.dJ * w2 * w2, 1e-12);
        /* gravity's generalised force is minus the derivative of m g z */
        LF_CHECK_REL(e.Qg[0], -(ep.Vg - em.Vg) / (2.0 * h), 1e-6);
        /* d/dpsi of the potential too */
        lfi_leap_ev pp, pm;
        LF_CHECK(lfi_leap_eval(&c, th2, h, w2, 0.0, &pp, &err) == LF_OK);
        LF_CHECK(lfi_leap_eval(&c, th2, -h, w2, 0.0, &pm, &err) == LF_OK);
        LF_CHECK_REL(e.Qg[1], -(pp.Vg - pm.Vg) / (2.0 * h), 1e-6);
        /* spring force is minus dV/dth2 */
        LF_CHECK_REL(e.Qs, -(ep.Vs - em.Vs) / (2.0 * h), 1e-6);
    }
}

/* A chain whose spring table length lies outside its arrays, and non-finite
 * rates, loads and foot angles: LF_EINVAL (or NaN from the void spring law),
 * never an out-of-bounds read or a non-finite result with LF_OK. */
static void test_bad_chain_input(void)
{
    lf_leg_def leg;
    lf_body_def body;
    lf_spring_def spring;
    lf_leap_def leap;
    paper_defaults(&leg, &body, &spring, &leap);
    lf_leap_chain c;
    lf_error err;
    LF_CHECK(lf_leap_chain_build(&leg, &body, &spring, &leap, &c, &err) == LF_OK);
    double T = 0, V = 0;
    lf_leap_spring_law(&c, 0.5, &T, &V);
    LF_CHECK(isfinite(T) && isfinite(V));
    lf_leap_chain bad = c;
    const int nbad[] = {1000, -5, 1, LF_SPRING_TABLE_MAX + 1};
    lf_leap_eom e;
    lf_leap_joint_forces jf;
    lf_leap_pose p;
    for (int i = 0; i < 4; i++) {
        bad.ntable = nbad[i];
        lf_leap_spring_law(&bad, 0.5, &T, &V);
        LF_CHECK(isnan(T) && isnan(V));
        lf_leap_spring_law(&bad, -0.5, &T, &V);
        LF_CHECK(isnan(T) && isnan(V));
        LF_CHECK(lf_leap_chain_eom(&bad, 150 * DEG, -10.0, NULL, &e, &err) == LF_EINVAL);
        LF_CHECK(strstr(err.msg, "ntable") != NULL);
        LF_CHECK(lf_leap_chain_joint_forces(&bad, 150 * DEG, -10.0, 0.0, NULL, &jf, &err) ==
                 LF_EINVAL);
        LF_CHECK(lf_leap_chain_pose(&bad, 150 * DEG, 0.0, &p, &err) == LF_EINVAL);
    }
    /* non-finite rate, load and foot angle */
    LF_CHECK(lf_leap_chain_eom(&c, 150 * DEG, -10.0, NULL, &e, &err) == LF_OK);
    LF_CHECK(lf_leap_chain_eom(&c, 150 * DEG, INFINITY, NULL, &e, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "omega2 = inf") != NULL);
    LF_CHECK(lf_leap_chain_eom(&c, 150 * DEG, NAN, NULL, &e, &err) == LF_EINVAL);
    const double ext_nan[3] = {NAN, 0, 0};
    LF_CHECK(lf_leap_chain_eom(&c, 150 * DEG, -10.0, ext_nan, &e, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "ext = (nan") != NULL);
    LF_CHECK(lf_leap_chain_joint_forces(&c, 150 * DEG, -10.0, 0.0, ext_nan, &jf, &err) ==
             LF_EINVAL);
    LF_CHECK(lf_leap_chain_eom(&c, 150 * DEG, 1e200, NULL, &e, &err) == LF_EINVAL);
    LF_CHECK(lf_leap_chain_pose(&c, 150 * DEG, 0.1, &p, &err) == LF_OK);
    LF_CHECK(lf_leap_chain_pose(&c, 150 * DEG, NAN, &p, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "psi = nan") != NULL);
}

int main(void)
{
    LF_RUN(test_d1_lagrange);
    LF_RUN(test_d1_newton_euler);
    LF_RUN(test_paper_lagrange_vs_newton_euler);
    LF_RUN(test_consistency);
    LF_RUN(test_bad_chain_input);
    LF_TEST_MAIN_END();
}
