/* SPDX-License-Identifier: MIT */
/* The sliding foot ([leap] slip = coulomb) against laws outside its code:
 *  - frictionless slide (mu = 0) under a constant horizontal push F on the body: the vehicle's
 *    CoM moves horizontally as a free particle, x_G = x_0 + F t^2 / 2M, v_G,x = F t / M
 *    (closed form), whatever the leg does; without the push it leaves vertically (90 deg);
 *  - Coulomb's law on every sample: |F_t| <= mu_s N while the foot sticks, F_t = -dir mu_k N
 *    while it slides (dir the slip direction);
 *  - the impulse law of a slide: over a slide that lasts to lift-off, the horizontal momentum
 *    gained is mu_k times the normal impulse, dP_x = mu_k (dP_z + M g dt) (momentum balance of
 *    the whole vehicle, gravity the only other force);
 *  - the energy balance: E(0) - E(t_L) = W_friction + W_damping - W_ext (friction work
 *    integrated as mu_k N |s'|, the external push's work on the slide too), flat and toe foot;
 *  - stick again: a push that drives the foot back, then stops: kinetic friction brings the
 *    slide to rest, the foot sticks (located at s' = 0 by root finding) and stays put while
 *    |F_t| <= mu_s N;
 *  - no Painlevé paradox on the paper's slides: the sliding contact's normal compliance with
 *    friction stays positive, so the contact solution is unique (and MuJoCo can agree);
 *  - slip = off is the old model: bit-identical to a run without the key (the CLI baseline
 *    checks the files; here the result struct). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "leap/leap_internal.h"
#include "leapflap/leap.h"
#include "lf_test.h"

#define NS 20000
static lf_leap_sample g_s[NS];

typedef struct vehicle {
    lf_leg_def leg;
    lf_body_def body;
    lf_spring_def spring;
    lf_leap_def leap;
} vehicle;

static void paper(vehicle *v, double mu)
{
    lf_leg_default(&v->leg);
    lf_body_default(&v->body);
    lf_spring_default(&v->spring);
    lf_leap_default(&v->leap);
    v->leg.joint_mass_kg = 1.33298e-3; /* examples/paper.ini: the leg at 11 g */
    v->leap.slip = LF_SLIP_COULOMB;
    v->leap.friction = mu;
}

/* a push on the body: fx, fz, my for t < t_end */
typedef struct push {
    double fx, fz, my, t_end;
} push;

static int push_fn(double t, const lf_leap_body_state *s, double *fx, double *fz, double *my,
                   void *user)
{
    const push *p = user;
    (void)s;
    int on = t < p->t_end;
    *fx = on ? p->fx : 0.0;
    *fz = on ? p->fz : 0.0;
    *my = on ? p->my : 0.0;
    return 0;
}

static lf_status run(vehicle *v, push *p, lf_leap_result *r)
{
    lf_leap_opts o;
    lf_leap_opts_default(&o);
    o.stance_only = 1;
    o.samples = g_s;
    o.samples_cap = NS;
    if (p) {
        o.ext = push_fn;
        o.ext_user = p;
    }
    lf_error err;
    lf_status s = lf_leap_run(&v->leg, &v->body, &v->spring, &v->leap, &o, r, &err);
    if (s != LF_OK) {
        fprintf(stderr, "leap: %s\n", err.msg);
    }
    return s;
}

static void test_frictionless_closed_form(void)
{
    const double F[2] = {0.0, 0.5};
    for (int k = 0; k < 2; k++) {
        vehicle v;
        paper(&v, 0.0);
        push p = {F[k], 0.0, 0.0, 1.0};
        lf_leap_result r;
        LF_CHECK(run(&v, &p, &r) == LF_OK);
        LF_CHECK(r.lifted_off && r.slip_phases == 1);
        double M = r.mass_kg, x0 = g_s[0].com_x_m, ex = 0.0, evx = 0.0;
        for (size_t i = 0; i < r.nsamples; i++) {
            const lf_leap_sample *s = &g_s[i];
            LF_CHECK(s->sliding == 1);
            double t = s->t_s;
            ex = fmax(ex, fabs(s->com_x_m - (x0 + F[k] * t * t / (2.0 * M))));
            evx = fmax(evx, fabs(s->com_vx_m_s - F[k] * t / M));
        }
        printf("mu = 0, push %.1f N: over %zu samples |x_G - (x0 + F t^2/2M)| <= %.2e m, "
               "|v_Gx - F t/M| <= %.2e m/s; slip %.4f mm; lift-off %.4f m/s at %.6f deg\n",
               F[k], r.nsamples, ex, evx, 1e3 * r.slip_distance_m, r.liftoff_speed_m_s,
               r.liftoff_angle_rad * 180.0 / M_PI);
        LF_CHECK(ex < 1e-10);
        LF_CHECK(evx < 1e-8 * r.liftoff_speed_m_s);
        LF_CHECK_NEAR(r.friction_loss_J, 0.0, 1e-15);
        if (F[k] == 0.0) {
            LF_CHECK_NEAR(r.liftoff_angle_rad, M_PI / 2.0, 1e-8);
        }
    }
}

/* Coulomb's law on every sample, and the impulse law over the slide that ends at lift-off. */
static void test_coulomb_and_impulse(void)
{
    const double mus[3] = {0.5, 1.0, 2.0};
    for (int k = 0; k < 3; k++) {
        vehicle v;
        paper(&v, mus[k]);
        lf_leap_result r;
        LF_CHECK(run(&v, NULL, &r) == LF_OK);
        LF_CHECK(r.lifted_off && r.slipped && r.slip_phases == 1);
        double stick = 0.0, slide = 0.0;
        const lf_leap_sample *a = NULL;
        for (size_t i = 0; i < r.nsamples; i++) {
            const lf_leap_sample *s = &g_s[i];
            double N = s->grf_n_N, Ft = s->grf_t_N;
            if (!s->sliding) {
                stick = fmax(stick, fabs(Ft) - mus[k] * N);
                LF_CHECK(s->slip_speed_m_s == 0.0);
            } else {
                if (!a) {
                    a = s - 1; /* the slip onset: the event sample, still sticking */
                }
                slide = fmax(slide, fabs(Ft - mus[k] * N)); /* slides back: F_t = +mu N */
                LF_CHECK(s->slip_speed_m_s <= 0.0);
            }
        }
        LF_CHECK(a != NULL);
        if (!a) {
            return;
        }
        LF_CHECK_NEAR(a->t_s, r.slip_time_s, 1e-15);
        double M = r.mass_kg, dt = r.t_s - a->t_s;
        double dPx = r.momentum_x_N_s - M * a->com_vx_m_s;
        double dPz = r.momentum_z_N_s - M * a->com_vz_m_s;
        double rhs = mus[k] * (dPz + M * LF_G0 * dt);
        printf("mu = %g: sticking max(|F_t| - mu N) = %.2e N, sliding max|F_t - mu N| = %.2e N; "
               "slide from %.4f ms: dP_x = %.9f N s, mu (dP_z + M g dt) = %.9f N s\n",
               mus[k], stick, slide, 1e3 * a->t_s, dPx, rhs);
        LF_CHECK(stick <= 1e-9 * r.peak_grf_N);
        LF_CHECK(slide <= 1e-9 * r.peak_grf_N);
        /* measured 1e-10 to 1.7e-9 relative: the states carry CVODE's rtol = 1e-10 over some
         * 300 steps */
        LF_CHECK_NEAR(dPx, rhs, 1e-8 * r.momentum_x_N_s);
    }
}

static double energy_residual(const lf_leap_result *r)
{
    const lf_leap_sample *s0 = &g_s[0], *sl = &g_s[r->nsamples - 1];
    return (s0->total_J - sl->total_J) - (r->friction_loss_J + r->damping_loss_J - r->ext_work_J);
}

static void test_energy_balance(void)
{
    /* flat foot, damping and a push with all three components */
    vehicle v;
    paper(&v, 0.7);
    v.spring.damping_Nms_per_radian = 2e-3;
    push p = {-3.0, 2.0, 0.01, 2e-3};
    lf_leap_result r;
    LF_CHECK(run(&v, &p, &r) == LF_OK);
    LF_CHECK(r.lifted_off && r.slipped);
    double e = energy_residual(&r);
    printf("energy, flat foot, mu 0.7, damping, push: E0 - E_L = %.9f J, W_fric %.6f + W_damp "
           "%.6f - W_ext %.6f J: residual %.2e J\n",
           g_s[0].total_J - g_s[r.nsamples - 1].total_J, r.friction_loss_J, r.damping_loss_J,
           r.ext_work_J, e);
    LF_CHECK(r.friction_loss_J > 0.05 && r.damping_loss_J > 0.01 && fabs(r.ext_work_J) > 1e-3);
    LF_CHECK(fabs(e) < 1e-8);
    /* the toe mode (examples/liftoff.ini's rotating foot), mu_k < mu_s */
    paper(&v, 0.8);
    v.leap.foot_mode = LF_FOOT_TOE;
    v.leap.toe_x_m = -0.044;
    v.leap.heel_x_m = 0.02;
    v.leap.foot_angle_rad = 6.0 * M_PI / 180.0;
    v.body.com_x_m = 0.045;
    v.body.com_y_m = -0.010;
    v.spring.stiffness_Nm_per_radian = 0.8;
    v.leap.friction_kinetic_ratio = 0.75;
    LF_CHECK(run(&v, NULL, &r) == LF_OK);
    LF_CHECK(r.lifted_off && r.slipped && r.heel_lifted);
    e = energy_residual(&r);
    printf("energy, toe mode, mu_s 0.8, mu_k 0.6: friction loss %.6f J, slip %.4f mm: residual "
           "%.2e J\n",
           r.friction_loss_J, 1e3 * r.slip_distance_m, e);
    LF_CHECK(r.friction_loss_J > 0.01);
    LF_CHECK(fabs(e) < 1e-8);
}

static void test_stick_again(void)
{
    /* a 150 N backward push on the body for 0.2 ms: the foot is driven back, then kinetic
     * friction (mu_k = 0.8) stops it and it sticks (mu_s = 1) until the slip near lift-off */
    vehicle v;
    paper(&v, 1.0);
    v.leap.friction_kinetic_ratio = 0.8;
    push p = {-150.0, 0.0, 0.0, 2e-4};
    lf_leap_result r;
    LF_CHECK(run(&v, &p, &r) == LF_OK);
    LF_CHECK(r.lifted_off && r.slip_phases == 2);
    /* the first slide's end: the stick event is the last sliding sample (root finding on s') */
    size_t k = 1;
    while (k + 1 < r.nsamples && !(g_s[k].sliding && !g_s[k + 1].sliding)) {
        k++;
    }
    LF_CHECK(k + 1 < r.nsamples);
    if (k + 1 >= r.nsamples) {
        return;
    }
    const lf_leap_sample *e = &g_s[k];
    double x_stick = e->slip_m, drift = 0.0, ratio = 0.0;
    size_t j = k + 1;
    for (; j < r.nsamples && !g_s[j].sliding; j++) {
        drift = fmax(drift, fabs(g_s[j].slip_m - x_stick));
        ratio = fmax(ratio, fabs(g_s[j].grf_t_N) / g_s[j].grf_n_N);
    }
    printf("stick again: slid %.4f mm until t = %.4f ms (slip speed there %.1e m/s, %.3f m/s "
           "one sample before), stuck until %.4f ms (drift %.1e m, max |F_t|/N %.6f); %d "
           "slides, slip at lift-off %.4f mm\n",
           1e3 * x_stick, 1e3 * e->t_s, e->slip_speed_m_s, g_s[k - 1].slip_speed_m_s,
           1e3 * g_s[j - 1].t_s, drift, ratio, r.slip_phases, 1e3 * r.slip_distance_m);
    LF_CHECK(x_stick < 0.0);
    LF_CHECK(g_s[k - 1].slip_speed_m_s < -1e-3);
    LF_CHECK(fabs(e->slip_speed_m_s) < 1e-9);
    LF_CHECK(e->t_s > p.t_end);
    LF_CHECK(drift == 0.0);
    LF_CHECK(ratio <= 1.0 + 1e-9);
    LF_CHECK(j - k > 10);
    LF_CHECK_NEAR(r.slip_duration_s, (e->t_s - r.slip_time_s) + (r.t_s - g_s[j - 1].t_s), 1e-15);
    LF_CHECK(fabs(energy_residual(&r)) < 1e-8);
}

/* Painlevé: free the flat foot vertically too (coordinates s_x, s_z, th2) and apply the unit
 * contact force (-d mu, 1): the foot's vertical acceleration per newton is
 * A = (M^-1)_zz - d mu (M^-1)_zx = (M J - a^2 - d mu a b) / det, det = M (M J - a^2 - b^2),
 * a = sum m Re v0, b = sum m Im v0 (the mass matrix [[M, 0, a], [0, M, b], [a, b, J]]).
 * A > 0 at every sliding sample: pressing harder pushes the foot up, the sliding contact is
 * consistent and its normal force unique. */
static void test_no_painleve(void)
{
    const double mus[3] = {0.5, 1.0, 2.0};
    for (int k = 0; k < 3; k++) {
        vehicle v;
        paper(&v, mus[k]);
        lf_leap_result r;
        LF_CHECK(run(&v, NULL, &r) == LF_OK);
        lf_leap_chain c;
        lf_error err;
        LF_CHECK(lf_leap_chain_build(&v.leg, &v.body, &v.spring, &v.leap, &c, &err) == LF_OK);
        double worst = INFINITY;
        int n = 0;
        for (size_t i = 0; i < r.nsamples; i++) {
            const lf_leap_sample *s = &g_s[i];
            if (!s->sliding) {
                continue;
            }
            lfi_leap_ev e;
            LF_CHECK(lfi_leap_eval(&c, s->crank_rad, 0.0, s->crank_rate_rad_s, 0.0, &e, &err) ==
                     LF_OK);
            double M = 0.0, a = 0.0, b = 0.0;
            for (int j = 0; j < LF_CHAIN_NBODIES; j++) {
                M += e.b[j].m;
                a += e.b[j].m * creal(e.b[j].v0);
                b += e.b[j].m * cimag(e.b[j].v0);
            }
            double J = e.M[0][0], d = s->slip_speed_m_s < 0.0 ? -1.0 : 1.0;
            double num = M * J - a * a - d * mus[k] * a * b, det = M * (M * J - a * a - b * b);
            worst = fmin(worst, num / (M * J - a * a));
            LF_CHECK(det > 0.0 && num > 0.0);
            n++;
        }
        printf("mu = %g: over %d sliding samples the normal compliance with friction is at least "
               "%.3f of the frictionless one (> 0: no Painleve paradox)\n",
               mus[k], n, worst);
        LF_CHECK(n > 50);
    }
}

static void test_off_is_old(void)
{
    vehicle v;
    paper(&v, 0.8);
    v.leap.slip = LF_SLIP_OFF;
    lf_leap_result a, b;
    LF_CHECK(run(&v, NULL, &a) == LF_OK);
    lf_leap_default(&v.leap); /* without the keys at all: defaults are slip = off */
    LF_CHECK(v.leap.slip == LF_SLIP_OFF && v.leap.friction_kinetic_ratio == 1.0);
    LF_CHECK(run(&v, NULL, &b) == LF_OK);
    LF_CHECK(a.liftoff_speed_m_s == b.liftoff_speed_m_s && a.t_s == b.t_s);
    LF_CHECK(a.slip_distance_m == 0.0 && a.slip_duration_s == 0.0 && a.friction_loss_J == 0.0);
    /* slip = off still reports the first instant of slip, as before */
    LF_CHECK(a.slipped && a.slip_time_s > 0.0);
}

static void test_bad_input(void)
{
    vehicle v;
    paper(&v, 0.8);
    lf_error err;
    v.leap.friction_kinetic_ratio = 0.0;
    LF_CHECK(lf_leap_validate(&v.leg, &v.body, &v.spring, &v.leap, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "friction_kinetic_ratio") != NULL);
    v.leap.friction_kinetic_ratio = 1.5;
    LF_CHECK(lf_leap_validate(&v.leg, &v.body, &v.spring, &v.leap, &err) == LF_EINVAL);
    v.leap.friction_kinetic_ratio = 1.0;
    v.leap.slip = 2;
    LF_CHECK(lf_leap_validate(&v.leg, &v.body, &v.spring, &v.leap, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "slip") != NULL);
}

int main(void)
{
    LF_RUN(test_frictionless_closed_form);
    LF_RUN(test_coulomb_and_impulse);
    LF_RUN(test_energy_balance);
    LF_RUN(test_stick_again);
    LF_RUN(test_no_painleve);
    LF_RUN(test_off_is_old);
    LF_RUN(test_bad_input);
    LF_TEST_MAIN_END();
}
