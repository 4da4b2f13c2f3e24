/* SPDX-License-Identifier: MIT */
/* The hand-over from the leap to the flight (src/flight/pipeline.c,
 * [flight] liftoff_rotation) against conservation laws and analytic cases:
 *  - conserve: the flight starts with the linear and angular momentum of the
 *    moving chain (body + leg links) about its CoM at lift-off, to round-off;
 *    those momenta against an independent computation from the link
 *    positions (central differences of the chain's pose times the crank and
 *    foot rates), flat foot (1 DOF) and the rotating foot of
 *    examples/liftoff.ini (2 DOF);
 *  - the kinetic energy through the hand-over: before - after = lock loss +
 *    rotation removed, each accounted for; leap = conserve to round-off;
 *    none keeps P, drops H and exactly I_G q^2 / 2;
 *  - analytic: a parallelogram leg with massless links carries the body
 *    without turning it, so the ground force passes through the CG and the
 *    pitch rate is zero throughout the stance and at lift-off; a massless
 *    leg on the paper's linkage hands over the body's own rate;
 *  - the angular momentum about the CoM through the stance of the rotating
 *    foot = the time integral of the sampled ground force's moment about the
 *    sampled CoM (the toe pin takes no moment, gravity acts at the CoM);
 *  - examples/liftoff.ini leaves at |q| <= 5 rad/s, about 8 m/s and 45 deg;
 *  - lf_momenta_of rejects bad input with words. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "leap/leap_internal.h"
#include "leapflap/config.h"
#include "leapflap/flight.h"
#include "leapflap/leap.h"
#include "leapflap/model.h"
#include "lf_test.h"

#define DEG (M_PI / 180.0)

static lf_model g_m;
static lf_config g_cfg;

/* A fresh model: the defaults, optionally an INI file of the source tree, then assignments. */
static void model(const char *ini, const char *const *sets)
{
    lf_error err;
    if (lf_model_init(&g_m, &g_cfg, &err) != LF_OK) {
        fprintf(stderr, "model: %s\n", err.msg);
        exit(2);
    }
    if (ini) {
        char path[512];
        snprintf(path, sizeof path, "%s/%s", LF_SOURCE_DIR, ini);
        if (lf_config_load_file(&g_cfg, path, &err) != LF_OK) {
            fprintf(stderr, "load %s: %s\n", path, err.msg);
            exit(2);
        }
    }
    for (int i = 0; sets && sets[i]; i++) {
        if (lf_config_set(&g_cfg, sets[i], &err) != LF_OK) {
            fprintf(stderr, "set %s: %s\n", sets[i], err.msg);
            exit(2);
        }
    }
}

/* The pipeline with a sample buffer; the first flight sample is returned in *first. */
static lf_status pipeline(lf_pipeline_result *r, lf_flight_sample *first)
{
    size_t cap = lf_leap_samples_bound(&g_m.leap) +
                 (size_t)(g_m.flight.t_end_s / g_m.flight.output_dt_s) + 64;
    lf_flight_sample *s = calloc(cap, sizeof *s);
    lf_pipeline_opts o;
    lf_pipeline_opts_default(&o);
    o.samples = s;
    o.samples_cap = cap;
    lf_error err;
    lf_status st = lf_pipeline_run(&g_m, &o, r, &err);
    if (st != LF_OK) {
        fprintf(stderr, "pipeline: %s\n", err.msg);
    }
    memset(first, 0, sizeof *first);
    for (size_t i = 0; s && i < r->nsamples; i++) {
        if (s[i].phase != LF_PHASE_STANCE) {
            *first = s[i];
            break;
        }
    }
    free(s);
    return st;
}

/* The leap alone (stance only), with its samples: the last stance sample is the
 * chain at the lift-off instant. */
typedef struct leap_run {
    lf_leap_result r;
    lf_leap_sample last;
    double psi_rate_fd; /* backward difference of the foot rotation over the last samples */
} leap_run;

static void leap_alone(leap_run *x)
{
    size_t cap = lf_leap_samples_bound(&g_m.leap);
    lf_leap_sample *s = malloc(cap * sizeof *s);
    lf_leap_opts o;
    lf_leap_opts_default(&o);
    o.stance_only = 1;
    o.samples = s;
    o.samples_cap = cap;
    lf_error err;
    LF_CHECK(lf_leap_run(&g_m.leg, &g_m.body, &g_m.spring, &g_m.leap, &o, &x->r, &err) == LF_OK);
    LF_CHECK(x->r.lifted_off);
    size_t n = x->r.nsamples;
    LF_CHECK(n >= 3);
    x->last = s[n - 1];
    /* second-order backward difference on the (non-uniform) last three samples */
    double t0 = s[n - 3].t_s, t1 = s[n - 2].t_s, t2 = s[n - 1].t_s;
    double f0 = s[n - 3].foot_rad, f1 = s[n - 2].foot_rad, f2 = s[n - 1].foot_rad;
    double h1 = t1 - t0, h2 = t2 - t1;
    x->psi_rate_fd = f0 * h2 / (h1 * (h1 + h2)) - f1 * (h1 + h2) / (h1 * h2) +
                     f2 * (2.0 * h2 + h1) / (h2 * (h1 + h2));
    free(s);
}

/* Independent momenta of the chain at crank angle th, foot rotation psi and
 * rates (w2, wpsi): positions and angles of every body from the chain's
 * pose, their velocities by central differences in th and psi. */
typedef struct indep {
    double M, gx, gz, px, pz, H, IG, T;
    double x[LF_CHAIN_NBODIES], z[LF_CHAIN_NBODIES];
    double vx[LF_CHAIN_NBODIES], vz[LF_CHAIN_NBODIES], om[LF_CHAIN_NBODIES];
} indep;

static void independent(double th, double psi, double w2, double wpsi, indep *o)
{
    lf_leap_chain c;
    lf_error err;
    memset(o, 0, sizeof *o);
    LF_CHECK(lf_leap_chain_build(&g_m.leg, &g_m.body, &g_m.spring, &g_m.leap, &c, &err) == LF_OK);
    const double h = 1e-6;
    lfi_leap_ev e0, ep, em, fp, fm;
    LF_CHECK(lfi_leap_eval(&c, th, psi, 0.0, 0.0, &e0, &err) == LF_OK);
    LF_CHECK(lfi_leap_eval(&c, th + h, psi, 0.0, 0.0, &ep, &err) == LF_OK);
    LF_CHECK(lfi_leap_eval(&c, th - h, psi, 0.0, 0.0, &em, &err) == LF_OK);
    LF_CHECK(lfi_leap_eval(&c, th, psi + h, 0.0, 0.0, &fp, &err) == LF_OK);
    LF_CHECK(lfi_leap_eval(&c, th, psi - h, 0.0, 0.0, &fm, &err) == LF_OK);
    for (int i = 0; i < LF_CHAIN_NBODIES; i++) {
        double m = e0.b[i].m;
        o->x[i] = creal(e0.b[i].r);
        o->z[i] = cimag(e0.b[i].r);
        double complex v =
            w2 * (ep.b[i].r - em.b[i].r) / (2.0 * h) + wpsi * (fp.b[i].r - fm.b[i].r) / (2.0 * h);
        o->vx[i] = creal(v);
        o->vz[i] = cimag(v);
        o->om[i] = w2 * (ep.b[i].th - em.b[i].th) / (2.0 * h) +
                   wpsi * (fp.b[i].th - fm.b[i].th) / (2.0 * h);
        o->M += m;
        o->gx += m * o->x[i];
        o->gz += m * o->z[i];
    }
    o->gx /= o->M;
    o->gz /= o->M;
    for (int i = 0; i < LF_CHAIN_NBODIES; i++) {
        double m = e0.b[i].m, Iz = e0.b[i].Iz;
        double dx = o->x[i] - o->gx, dz = o->z[i] - o->gz;
        o->px += m * o->vx[i];
        o->pz += m * o->vz[i];
        o->H += Iz * o->om[i] + m * (dx * o->vz[i] - dz * o->vx[i]);
        o->IG += Iz + m * (dx * dx + dz * dz);
        o->T +=
            0.5 * m * (o->vx[i] * o->vx[i] + o->vz[i] * o->vz[i]) + 0.5 * Iz * o->om[i] * o->om[i];
    }
}

/* The checks common to every leap start: momentum before = after (round-off),
 * energy accounted for, the flight's first sample = the handed-over state. */
static void check_book(const lf_pipeline_result *r, const lf_flight_sample *f0, double scale_h)
{
    const lf_handover *b = &r->handover;
    LF_CHECK(b->valid);
    double P = hypot(b->px_before_N_s, b->pz_before_N_s);
    LF_CHECK_NEAR(b->px_after_N_s, b->px_before_N_s, 1e-13 * P);
    LF_CHECK_NEAR(b->pz_after_N_s, b->pz_before_N_s, 1e-13 * P);
    if (b->rotation != LF_ROTATION_NONE) {
        LF_CHECK_NEAR(b->h_after_kg_m2_s, b->h_before_kg_m2_s, 1e-13 * scale_h);
        LF_CHECK_NEAR(b->rotation_removed_J, 0.0, 1e-13 * b->kinetic_before_J);
    } else {
        LF_CHECK(b->h_after_kg_m2_s == 0.0 && b->q_after_rad_s == 0.0);
        LF_CHECK_REL(b->rotation_removed_J,
                     0.5 * b->h_before_kg_m2_s * b->h_before_kg_m2_s / r->inertia_kg_m2, 1e-12);
    }
    LF_CHECK(b->lock_loss_J >= 0.0);
    LF_CHECK_NEAR(b->kinetic_before_J - b->kinetic_after_J, b->lock_loss_J + b->rotation_removed_J,
                  1e-14 * b->kinetic_before_J);
    /* the flight integrates what was handed over */
    LF_CHECK_REL(r->flight.energy_initial_J,
                 b->kinetic_after_J + r->mass_kg * LF_G0 * r->liftoff_z_m, 1e-12);
    LF_CHECK_NEAR(f0->q_rad_s, b->q_after_rad_s, 1e-12 * fmax(1.0, fabs(b->q_after_rad_s)));
    LF_CHECK_NEAR(r->mass_kg * f0->vx_m_s, b->px_after_N_s, 1e-12 * P);
    LF_CHECK_NEAR(r->mass_kg * f0->vz_m_s, b->pz_after_N_s, 1e-12 * P);
}

/* The exported link states and the before-momenta against the independent computation. */
static void check_independent(const lf_pipeline_result *r, const leap_run *x, const indep *d)
{
    const lf_handover *b = &r->handover;
    double P = hypot(d->px, d->pz);
    /* a moment scale: the largest single term of H */
    double hs = 0.0;
    for (int i = 0; i < LF_CHAIN_NBODIES; i++) {
        const lf_leap_link_state *l = &x->r.links[i];
        LF_CHECK_NEAR(l->x_m, d->x[i], 1e-12);
        LF_CHECK_NEAR(l->z_m, d->z[i], 1e-12);
        LF_CHECK_NEAR(l->vx_m_s, d->vx[i], 1e-6 * hypot(d->vx[i], d->vz[i]) + 1e-9);
        LF_CHECK_NEAR(l->vz_m_s, d->vz[i], 1e-6 * hypot(d->vx[i], d->vz[i]) + 1e-9);
        LF_CHECK_NEAR(l->omega_rad_s, d->om[i], 1e-6 * fabs(d->om[i]) + 1e-9);
        hs = fmax(hs,
                  l->mass_kg * hypot(d->x[i] - d->gx, d->z[i] - d->gz) * hypot(d->vx[i], d->vz[i]));
        hs = fmax(hs, fabs(l->inertia_kg_m2 * d->om[i]));
    }
    LF_CHECK_NEAR(b->px_before_N_s, d->px, 1e-7 * P);
    LF_CHECK_NEAR(b->pz_before_N_s, d->pz, 1e-7 * P);
    LF_CHECK_NEAR(b->h_before_kg_m2_s, d->H, 1e-7 * hs);
    LF_CHECK_REL(b->kinetic_before_J, d->T, 1e-7);
    LF_CHECK_REL(r->inertia_kg_m2, d->IG, 1e-12);
    LF_CHECK_REL(r->mass_kg, d->M, 1e-14);
    /* and what the flight starts with: q0 = H / I_G of the independent sums */
    LF_CHECK_NEAR(b->q_after_rad_s, d->H / d->IG, 1e-7 * hs / d->IG);
}

static void test_conserve_flat_foot(void)
{
    /* the paper's flat-foot vehicle (defaults), wings off so that the leap alone is the
     * pipeline's leap */
    const char *sets[] = {"flight.aero=off", "flight.t_end_s=0.02", "flight.output_dt_s=0.001",
                          "flight.liftoff_rotation=conserve", NULL};
    model(NULL, sets);
    lf_pipeline_result r;
    lf_flight_sample f0;
    LF_CHECK(pipeline(&r, &f0) == LF_OK);
    LF_CHECK(r.lifted_off);
    leap_run x;
    leap_alone(&x);
    indep d;
    independent(x.last.crank_rad, 0.0, x.last.crank_rate_rad_s, 0.0, &d);
    LF_CHECK(r.handover.rotation == LF_ROTATION_CONSERVE);
    check_book(&r, &f0, fabs(d.H));
    check_independent(&r, &x, &d);
    /* the lock keeps the momenta: the leap's own numbers agree */
    LF_CHECK_REL(x.r.angular_momentum_kg_m2_s, d.H, 1e-7);
    LF_CHECK_REL(x.r.q_rad_s, d.H / d.IG, 1e-7);
    LF_CHECK_REL(r.handover.lock_loss_J, x.r.lock_loss_J, 1e-9);
    LF_CHECK(r.handover.q_after_rad_s < -80.0); /* the flat foot's spin */
    printf("flat foot: P = (%.6f, %.6f) N s, H = %.6e kg m^2/s, q %.3f rad/s (body %.3f before "
           "the lock), KE %.4f -> %.4f J (lock %.4f J)\n",
           r.handover.px_before_N_s, r.handover.pz_before_N_s, r.handover.h_before_kg_m2_s,
           r.handover.q_after_rad_s, r.handover.body_q_before_rad_s, r.handover.kinetic_before_J,
           r.handover.kinetic_after_J, r.handover.lock_loss_J);

    /* leap: the same state to round-off; none: P kept, H and its energy removed */
    lf_pipeline_result rl, rn;
    lf_flight_sample fl, fn;
    const char *sl[] = {"flight.aero=off", "flight.t_end_s=0.02", "flight.output_dt_s=0.001",
                        "flight.liftoff_rotation=leap", NULL};
    model(NULL, sl);
    LF_CHECK(pipeline(&rl, &fl) == LF_OK);
    check_book(&rl, &fl, fabs(d.H));
    LF_CHECK_NEAR(rl.handover.q_after_rad_s, r.handover.q_after_rad_s,
                  1e-12 * fabs(r.handover.q_after_rad_s));
    LF_CHECK_REL(rl.flight.energy_initial_J, r.flight.energy_initial_J, 1e-13);
    const char *sn[] = {"flight.aero=off", "flight.t_end_s=0.02", "flight.output_dt_s=0.001",
                        "flight.liftoff_rotation=none", NULL};
    model(NULL, sn);
    LF_CHECK(pipeline(&rn, &fn) == LF_OK);
    check_book(&rn, &fn, fabs(d.H));
    LF_CHECK(rn.handover.rotation == LF_ROTATION_NONE);
    LF_CHECK(rn.handover.rotation_removed_J > 0.35); /* the 16 % of issue 14 */
    printf("none removes %.4f J of %.4f J (%.1f %%)\n", rn.handover.rotation_removed_J,
           rn.handover.kinetic_before_J,
           100.0 * rn.handover.rotation_removed_J / rn.handover.kinetic_before_J);
}

static void test_conserve_rotating_foot(void)
{
    /* examples/liftoff.ini: the foot rotates about a pin behind O2 (2 DOF) */
    const char *sets[] = {"flight.aero=off", "flight.t_end_s=0.02", "flight.output_dt_s=0.001",
                          NULL};
    model("examples/liftoff.ini", sets);
    LF_CHECK(g_m.flight.liftoff_rotation == LF_ROTATION_CONSERVE);
    LF_CHECK(g_m.leap.foot_mode == LF_FOOT_TOE);
    lf_pipeline_result r;
    lf_flight_sample f0;
    LF_CHECK(pipeline(&r, &f0) == LF_OK);
    LF_CHECK(r.lifted_off);
    leap_run x;
    leap_alone(&x);
    LF_CHECK(x.r.heel_lifted);
    /* the foot's rate: its link's angular velocity, checked against the samples */
    double wpsi = x.r.links[LF_GROUND].omega_rad_s;
    LF_CHECK_NEAR(wpsi, x.psi_rate_fd, 1e-2 * fabs(wpsi));
    LF_CHECK(fabs(wpsi) > 10.0); /* it really turns */
    indep d;
    independent(x.last.crank_rad, x.last.foot_rad, x.last.crank_rate_rad_s, wpsi, &d);
    check_book(&r, &f0, fabs(d.IG * 10.0));
    check_independent(&r, &x, &d);
    printf("rotating foot: H = %.4e kg m^2/s, q %.4f rad/s (body %.3f before the lock), KE "
           "%.4f -> %.4f J (lock %.4f J)\n",
           r.handover.h_before_kg_m2_s, r.handover.q_after_rad_s, r.handover.body_q_before_rad_s,
           r.handover.kinetic_before_J, r.handover.kinetic_after_J, r.handover.lock_loss_J);
}

static void test_ground_moment_balance(void)
{
    /* examples/liftoff.ini: the heel lifts at once, so the ground acts on the foot only at
     * the toe pin, which takes no moment. Gravity acts at the CoM, so the angular momentum
     * about the CoM is the time integral of the ground force's moment about it:
     *   H_G(t) = int_0^t (r_toe - r_G) x F_ground dt
     * from the sampled force and CoM (trapezoids), against the sampled H_G. The pitch rate
     * at lift-off is small because this integral nearly cancels. */
    const char *sets[] = {"flight.aero=off", "leap.stance_dt_s=2e-6", "leap.max_stance_time_s=0.02",
                          "leap.max_flight_time_s=0", NULL};
    model("examples/liftoff.ini", sets);
    size_t cap = lf_leap_samples_bound(&g_m.leap);
    lf_leap_sample *s = malloc(cap * sizeof *s);
    lf_leap_opts o;
    lf_leap_opts_default(&o);
    o.stance_only = 1;
    o.samples = s;
    o.samples_cap = cap;
    lf_leap_result lr;
    lf_error err;
    LF_CHECK(lf_leap_run(&g_m.leg, &g_m.body, &g_m.spring, &g_m.leap, &o, &lr, &err) == LF_OK);
    LF_CHECK(lr.lifted_off && lr.heel_lifted && lr.heel_lift_time_s == 0.0);
    const double toe_x = g_m.leap.toe_x_m, toe_z = 0.0;
    double H = 0.0, scale = 0.0, worst = 0.0, mprev = 0.0;
    for (size_t i = 0; i < lr.nsamples; i++) {
        const lf_leap_sample *p = &s[i];
        /* (r_toe - r_G) x F, F = (grf_t, grf_n) */
        double m = (toe_x - p->com_x_m) * p->grf_n_N - (toe_z - p->com_z_m) * p->grf_t_N;
        if (i > 0) {
            double dt = p->t_s - s[i - 1].t_s;
            H += 0.5 * (m + mprev) * dt;
            scale += 0.5 * (fabs(m) + fabs(mprev)) * dt;
        }
        mprev = m;
        worst = fmax(worst, fabs(H - p->h_kg_m2_s));
    }
    /* the integral of |moment| is ~350x the final H: the balance is checked against it */
    LF_CHECK(scale > 100.0 * fabs(lr.angular_momentum_kg_m2_s));
    LF_CHECK(worst <= 1e-5 * scale);
    LF_CHECK_NEAR(H, lr.angular_momentum_kg_m2_s, 1e-5 * scale);
    printf("ground moment about the CoM, integrated: H_G = %.4e vs %.4e kg m^2/s at lift-off "
           "(worst difference %.2e, integral of |moment| %.3e)\n",
           H, lr.angular_momentum_kg_m2_s, worst, scale);
    free(s);
}

static void test_liftoff_example(void)
{
    /* the design of examples/liftoff.ini, as the example runs it (wings held in the stance) */
    model("examples/liftoff.ini", NULL);
    lf_leap_opts o;
    lf_leap_opts_default(&o);
    o.stance_only = 1;
    lf_leap_result lr;
    lf_error err;
    LF_CHECK(lf_leap_run(&g_m.leg, &g_m.body, &g_m.spring, &g_m.leap, &o, &lr, &err) == LF_OK);
    LF_CHECK(lr.lifted_off && lr.cause == LF_LIFTOFF_NORMAL);
    LF_CHECK(fabs(lr.q_rad_s) <= 5.0);
    LF_CHECK(lr.liftoff_speed_m_s > 7.5 && lr.liftoff_speed_m_s < 8.5);
    LF_CHECK(fabs(lr.liftoff_angle_rad - 45.0 * DEG) < 2.0 * DEG);
    LF_CHECK(fabs(lr.pitch_rad - lr.liftoff_angle_rad) < 1.0 * DEG); /* body along the path */
    lf_pipeline_result r;
    lf_flight_sample f0;
    const char *sets[] = {"flight.t_end_s=0.05", NULL};
    model("examples/liftoff.ini", sets);
    LF_CHECK(pipeline(&r, &f0) == LF_OK);
    LF_CHECK(r.lifted_off && fabs(r.handover.q_after_rad_s) <= 5.0);
    check_book(&r, &f0, r.inertia_kg_m2 * 10.0);
    printf("examples/liftoff.ini: %.4f m/s at %.3f deg, pitch %.3f deg, q %+.4f rad/s "
           "(with the held wings: %.4f m/s, q %+.4f)\n",
           lr.liftoff_speed_m_s, lr.liftoff_angle_rad / DEG, lr.pitch_rad / DEG, lr.q_rad_s,
           r.liftoff_speed_m_s, r.handover.q_after_rad_s);
}

static void test_parallelogram_no_rotation(void)
{
    /* A parallelogram leg (ground = coupler, crank = rocker) keeps the coupler parallel
     * to the foot: the body on it translates. With massless links the vehicle is the body
     * alone, so dH_G/dt = 0: the ground force passes through the CG at every instant and
     * the pitch rate is zero in the stance and at lift-off (analytic). */
    const char *sets[] = {"leg.ground_mm=35",
                          "leg.coupler_mm=35",
                          "leg.crank_mm=30",
                          "leg.rocker_mm=30",
                          "leg.density_kg_m3=1e-9",
                          "leg.joint_mass_g=0",
                          "leap.crouch_deg=150",
                          "leap.stop_deg=20",
                          "leap.foot_angle_deg=20",
                          "body.com_x_mm=17.5",
                          "body.com_y_mm=5",
                          "flight.aero=off",
                          "flight.t_end_s=0.02",
                          "flight.output_dt_s=0.001",
                          "flight.liftoff_rotation=conserve",
                          NULL};
    model(NULL, sets);
    size_t cap = lf_leap_samples_bound(&g_m.leap);
    lf_leap_sample *s = malloc(cap * sizeof *s);
    lf_leap_opts o;
    lf_leap_opts_default(&o);
    o.stance_only = 1;
    o.samples = s;
    o.samples_cap = cap;
    lf_leap_result lr;
    lf_error err;
    lf_status st = lf_leap_run(&g_m.leg, &g_m.body, &g_m.spring, &g_m.leap, &o, &lr, &err);
    if (st != LF_OK) {
        fprintf(stderr, "parallelogram: %s\n", err.msg);
    }
    LF_CHECK(st == LF_OK && lr.lifted_off);
    double wmax = 0.0;
    for (size_t i = 0; i < lr.nsamples; i++) {
        wmax = fmax(wmax, fabs(s[i].crank_rate_rad_s));
        LF_CHECK_NEAR(s[i].q_rad_s, 0.0, 1e-9 * fmax(1.0, fabs(s[i].crank_rate_rad_s)));
        LF_CHECK_NEAR(s[i].h_kg_m2_s, 0.0, 1e-12);
    }
    LF_CHECK(wmax > 50.0); /* the leg really extended fast */
    LF_CHECK_NEAR(lr.q_rad_s, 0.0, 1e-8);
    lf_pipeline_result r;
    lf_flight_sample f0;
    LF_CHECK(pipeline(&r, &f0) == LF_OK);
    LF_CHECK_NEAR(r.handover.q_after_rad_s, 0.0, 1e-8);
    LF_CHECK_NEAR(f0.q_rad_s, 0.0, 1e-8);
    check_book(&r, &f0, 1e-6);
    printf("parallelogram, massless links: lift-off %.4f m/s at %.2f deg, q = %.3g rad/s "
           "(peak crank rate %.1f rad/s)\n",
           lr.liftoff_speed_m_s, lr.liftoff_angle_rad / DEG, lr.q_rad_s, wmax);
    free(s);
}

static void test_massless_leg_hands_over_body_rate(void)
{
    /* massless links on the paper's linkage: the vehicle is the body alone, rigid, so the
     * handed-over rate is the body's own (the coupler's) and the lock loses nothing */
    const char *sets[] = {"leg.density_kg_m3=1e-9",
                          "leg.joint_mass_g=0",
                          "flight.aero=off",
                          "flight.t_end_s=0.02",
                          "flight.liftoff_rotation=conserve",
                          NULL};
    model(NULL, sets);
    lf_pipeline_result r;
    lf_flight_sample f0;
    LF_CHECK(pipeline(&r, &f0) == LF_OK);
    LF_CHECK(r.lifted_off);
    LF_CHECK_REL(r.handover.q_after_rad_s, r.handover.body_q_before_rad_s, 1e-9);
    LF_CHECK_NEAR(r.handover.lock_loss_J, 0.0, 1e-9 * r.handover.kinetic_before_J);
    LF_CHECK_REL(r.inertia_kg_m2, g_m.body.pitch_inertia_kg_m2, 1e-9);
    check_book(&r, &f0, fabs(r.handover.h_before_kg_m2_s));
}

static void test_momenta_bad_input(void)
{
    lf_leap_link_state b[2] = {{0.01, 1e-6, 0, 0, 1, 2, 3}, {0.02, 1e-6, 0.1, 0, 0, 0, 0}};
    lf_momenta m;
    lf_error err;
    LF_CHECK(lf_momenta_of(b, 2, &m, &err) == LF_OK);
    LF_CHECK_NEAR(m.mass_kg, 0.03, 1e-15);
    LF_CHECK_NEAR(m.x_m, 0.2 / 3.0, 1e-15);
    LF_CHECK_NEAR(m.px_N_s, 0.01, 1e-15);
    LF_CHECK_NEAR(m.pz_N_s, 0.02, 1e-15);
    /* H = 2e-6*3 + 0 + 0.01*((0 - 0.0667)*2 - 0*1) */
    LF_CHECK_NEAR(m.h_kg_m2_s, 3e-6 + 0.01 * (-0.2 / 3.0 * 2.0), 1e-15);
    LF_CHECK(lf_momenta_of(b, 0, &m, &err) == LF_EINVAL && strstr(err.msg, "no bodies"));
    b[1].mass_kg = -1.0;
    LF_CHECK(lf_momenta_of(b, 2, &m, &err) == LF_EINVAL && strstr(err.msg, "body 1") &&
             strstr(err.msg, ">= 0"));
    b[1].mass_kg = 0.0;
    b[0].mass_kg = 0.0;
    LF_CHECK(lf_momenta_of(b, 2, &m, &err) == LF_EINVAL && strstr(err.msg, "total mass"));
    b[0].mass_kg = 0.01;
    b[0].vz_m_s = NAN;
    LF_CHECK(lf_momenta_of(b, 2, &m, &err) == LF_EINVAL && strstr(err.msg, "body 0") &&
             strstr(err.msg, "non-finite"));
    LF_CHECK(strcmp(lf_liftoff_rotation_name(LF_ROTATION_CONSERVE), "conserve") == 0);
    LF_CHECK(strcmp(lf_liftoff_rotation_name(LF_ROTATION_NONE), "none") == 0);
    LF_CHECK(strcmp(lf_liftoff_rotation_name(7), "?") == 0);
}

int main(void)
{
    LF_RUN(test_conserve_flat_foot);
    LF_RUN(test_conserve_rotating_foot);
    LF_RUN(test_ground_moment_balance);
    LF_RUN(test_liftoff_example);
    LF_RUN(test_parallelogram_no_rotation);
    LF_RUN(test_massless_leg_hands_over_body_rate);
    LF_RUN(test_momenta_bad_input);
    LF_TEST_MAIN_END();
}
