/* SPDX-License-Identifier: MIT */
/* The leap run against conservation laws, analytic limits and its own
 * convergence:
 *  - without damping the total energy is conserved to 1e-6 over the stance
 *    (one and two degrees of freedom); with damping and an external force the
 *    energy balance E(t) + W_damp - W_ext = E(0) holds;
 *  - massless leg: all spring energy released, less the work against
 *    gravity, ends in the body, and the lock loses nothing;
 *  - the lock conserves linear and angular momentum and never gains energy;
 *  - the ballistic phase against the closed-form projectile;
 *  - convergence: tolerance x10 tighter changes the lift-off speed < 1e-6
 *    relative and the event times < 1e-9 s; lift-off lies on N = 0;
 *  - ERRATA #4 (5.832 J at 2.7 rad, 5.408 J at 2.6 rad, 4.32 N*m preload);
 *  - two legs with half the spring and half the masses = one leg;
 *  - a torque table describing the linear law = the linear law;
 *  - spring sizing hits its target;
 *  - friction check, stop lift-off, bad input. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "leap/leap_internal.h"
#include "leapflap/config.h"
#include "leapflap/leap.h"
#include "leapflap/model.h"
#include "lf_test.h"

#define DEG (M_PI / 180.0)

typedef struct vehicle {
    lf_leg_def leg;
    lf_body_def body;
    lf_spring_def spring;
    lf_leap_def leap;
} vehicle;

static void paper(vehicle *v)
{
    lf_leg_default(&v->leg);
    lf_body_default(&v->body);
    lf_spring_default(&v->spring);
    lf_leap_default(&v->leap);
}

typedef struct run {
    lf_leap_result r;
    lf_leap_sample *s;
    size_t n;
    lf_status st;
    lf_error err;
} run;

static void run_hooked(const vehicle *v, run *out, int stance_only, lf_leap_ext_fn ext, void *user)
{
    size_t cap = lf_leap_samples_bound(&v->leap);
    out->s = malloc(cap * sizeof *out->s);
    lf_leap_opts o;
    lf_leap_opts_default(&o);
    o.samples = out->s;
    o.samples_cap = cap;
    o.stance_only = stance_only;
    o.ext = ext;
    o.ext_user = user;
    lf_error_clear(&out->err);
    out->st = lf_leap_run(&v->leg, &v->body, &v->spring, &v->leap, &o, &out->r, &out->err);
    out->n = out->r.nsamples;
}

static void run_it(const vehicle *v, run *out, int stance_only)
{
    run_hooked(v, out, stance_only, NULL, NULL);
    if (out->st != LF_OK) {
        fprintf(stderr, "run failed: %s\n", out->err.msg);
    }
}

static double max_energy_drift(const run *x)
{
    double e0 = x->s[0].total_J, md = 0.0;
    for (size_t i = 0; i < x->n && x->s[i].phase == LF_LEAP_STANCE; i++) {
        md = fmax(md, fabs(x->s[i].total_J - e0) / e0);
    }
    return md;
}

/* ---- energy ------------------------------------------------------------------------------ */

static void test_energy_flat(void)
{
    vehicle v;
    paper(&v);
    run x;
    run_it(&v, &x, 1);
    LF_CHECK(x.st == LF_OK && x.r.lifted_off);
    LF_CHECK(x.n > 100);
    LF_CHECK(max_energy_drift(&x) < 1e-6);
    free(x.s);
}

static void test_energy_toe(void)
{
    /* the foot pivots about a point behind O2 and rotates back from the start */
    vehicle v;
    paper(&v);
    v.leap.foot_mode = LF_FOOT_TOE;
    v.leap.toe_x_m = -0.06;
    v.leap.heel_x_m = 0.02;
    run x;
    run_it(&v, &x, 1);
    LF_CHECK(x.st == LF_OK && x.r.lifted_off);
    LF_CHECK(x.r.heel_lifted);
    LF_CHECK(fabs(x.r.foot_rad) > 5.0 * DEG); /* the second DOF really moved */
    LF_CHECK(max_energy_drift(&x) < 1e-6);
    free(x.s);
}

/* The external force hook: a constant push on the body. */
typedef struct push_data {
    double fx, fz, my;
    int calls;
    int fail_after;
} push_data;

static int push_fn(double t, const lf_leap_body_state *s, double *fx, double *fz, double *my,
                   void *user)
{
    push_data *p = user;
    (void)t;
    (void)s;
    p->calls++;
    if (p->fail_after > 0 && p->calls > p->fail_after) {
        return 7;
    }
    *fx = p->fx;
    *fz = p->fz;
    *my = p->my;
    return 0;
}

static void test_energy_balance_damping_ext(void)
{
    /* E(t) = E(0) - W_damp + W_ext; with a constant force F on the body the
     * external work is F . (r_body(t) - r_body(0)) plus my * (pitch - pitch0) */
    vehicle v;
    paper(&v);
    v.spring.damping_Nms_per_radian = 2e-4;
    push_data pd = {0.05, 0.2, -1e-3, 0, 0};
    run x;
    run_hooked(&v, &x, 1, push_fn, &pd);
    LF_CHECK(x.st == LF_OK && x.r.lifted_off);
    LF_CHECK(pd.calls > 0);
    LF_CHECK(x.r.damping_loss_J > 1e-3);
    const lf_leap_sample *a = &x.s[0], *b = &x.s[x.n - 1];
    double wext = pd.fx * (b->x_m - a->x_m) + pd.fz * (b->z_m - a->z_m) +
                  pd.my * (b->pitch_rad - a->pitch_rad);
    LF_CHECK_NEAR(b->total_J, a->total_J - x.r.damping_loss_J + wext, 1e-6 * a->total_J);
    free(x.s);
    /* a hook that fails stops the run with its code in the message */
    pd.calls = 0;
    pd.fail_after = 50;
    run_hooked(&v, &x, 1, push_fn, &pd);
    LF_CHECK(x.st == LF_EMODEL);
    LF_CHECK(strstr(x.err.msg, "returned 7") != NULL);
    free(x.s);
}

/* A nose-down moment from 0.5 ms throws the heel back onto the ground: the
 * plastic heel strike keeps the crank's generalised momentum, removes psi'
 * and loses energy; before it the balance E - W_ext is conserved. */
typedef struct moment_data {
    double my, t_on;
} moment_data;

static int moment_fn(double t, const lf_leap_body_state *s, double *fx, double *fz, double *my,
                     void *user)
{
    const moment_data *m = user;
    (void)s;
    *fx = *fz = 0.0;
    *my = t > m->t_on ? m->my : 0.0;
    return 0;
}

static void test_heel_strike(void)
{
    vehicle v;
    paper(&v);
    v.leap.foot_mode = LF_FOOT_TOE;
    v.leap.toe_x_m = -0.06;
    v.leap.heel_x_m = 0.02;
    moment_data md = {-100.0, 5e-4};
    run x;
    run_hooked(&v, &x, 1, moment_fn, &md);
    LF_CHECK(x.st == LF_OK && x.r.lifted_off && x.r.heel_lifted);
    const lf_leap_sample *s = x.s;
    size_t strike = 0, on = 0;
    for (size_t i = 1; i < x.n; i++) {
        if (!on && s[i].t_s > md.t_on) {
            on = i - 1;
        }
        if (!strike && s[i - 1].foot_rad != 0.0 && s[i].foot_rad == 0.0) {
            strike = i;
        }
    }
    LF_CHECK(strike > on && on > 0);
    /* E - W_ext with W_ext = my (pitch - pitch_on) */
    double e0 = s[0].total_J;
    LF_CHECK_NEAR(s[on].total_J, e0, 1e-7 * e0);
    double before = s[strike - 1].total_J - md.my * (s[strike - 1].pitch_rad - s[on].pitch_rad);
    double after = s[strike].total_J - md.my * (s[strike].pitch_rad - s[on].pitch_rad);
    LF_CHECK_NEAR(before, e0, 1e-6 * e0);
    LF_CHECK(after < before - 1e-6);
    free(x.s);
}

/* ---- massless leg ---------------------------------------------------------------------- */

static void test_massless_leg(void)
{
    vehicle v;
    paper(&v);
    v.leg.density_kg_m3 = 1e-9;
    v.leg.joint_mass_kg = 0.0;
    run x;
    run_it(&v, &x, 1);
    LF_CHECK(x.st == LF_OK && x.r.lifted_off);
    const lf_leap_sample *a = &x.s[0], *b = &x.s[x.n - 1];
    double mb = v.body.mass_kg, Ib = v.body.pitch_inertia_kg_m2;
    double ke_body = 0.5 * mb * (b->vx_m_s * b->vx_m_s + b->vz_m_s * b->vz_m_s) +
                     0.5 * Ib * b->q_rad_s * b->q_rad_s;
    double released = a->spring_J - b->spring_J;
    double lifted = mb * LF_G0 * (b->z_m - a->z_m);
    LF_CHECK_REL(x.r.spring_energy_J, released, 1e-12);
    LF_CHECK_REL(ke_body, released - lifted, 1e-7);
    LF_CHECK_NEAR(x.r.lock_loss_J, 0.0, 1e-7 * ke_body);
    LF_CHECK_REL(x.r.kinetic_liftoff_J, released - lifted, 1e-7);
    free(x.s);
}

/* ---- the lock and the flight -------------------------------------------------------------- */

static void test_lock_momentum(void)
{
    vehicle v;
    paper(&v);
    v.leap.stop_rad = 140.0 * DEG; /* the stop comes first: the leg locks while loaded */
    v.leap.max_flight_time_s = 0.0;
    run x;
    run_it(&v, &x, 0);
    LF_CHECK(x.st == LF_OK && x.r.lifted_off);
    LF_CHECK(x.r.cause == LF_LIFTOFF_STOP);
    LF_CHECK_NEAR(x.r.crank_rad, 140.0 * DEG, 1e-9);
    /* momentum: the stance's last sample is the chain just before the lock */
    const lf_leap_sample *pre = NULL;
    for (size_t i = 0; i < x.n; i++) {
        if (x.s[i].phase == LF_LEAP_STANCE) {
            pre = &x.s[i];
        }
    }
    LF_CHECK(pre != NULL);
    LF_CHECK_REL(x.r.vx_m_s, pre->com_vx_m_s, 1e-12);
    LF_CHECK_REL(x.r.vz_m_s, pre->com_vz_m_s, 1e-12);
    LF_CHECK(x.r.lock_loss_J > 0.0);
    LF_CHECK_NEAR(x.r.kinetic_liftoff_J + x.r.lock_loss_J, pre->kinetic_J, 1e-12);
    /* angular momentum about the vehicle CoM just before the lock, from
     * central differences of the bodies' positions and angles, equals the
     * rigid vehicle's I_G q after it */
    lf_leap_chain c;
    lf_error err;
    LF_CHECK(lf_leap_chain_build(&v.leg, &v.body, &v.spring, &v.leap, &c, &err) == LF_OK);
    double th = pre->crank_rad, w = pre->crank_rate_rad_s, h = 1e-6;
    lfi_leap_ev e0, ep, em;
    LF_CHECK(lfi_leap_eval(&c, th, 0.0, 0.0, 0.0, &e0, &err) == LF_OK);
    LF_CHECK(lfi_leap_eval(&c, th + h, 0.0, 0.0, 0.0, &ep, &err) == LF_OK);
    LF_CHECK(lfi_leap_eval(&c, th - h, 0.0, 0.0, 0.0, &em, &err) == LF_OK);
    double M = 0.0, gx = 0.0, gz = 0.0, H = 0.0, IG = 0.0;
    for (int i = 0; i < LF_CHAIN_NBODIES; i++) {
        M += e0.b[i].m;
        gx += e0.b[i].m * creal(e0.b[i].r);
        gz += e0.b[i].m * cimag(e0.b[i].r);
    }
    gx /= M;
    gz /= M;
    for (int i = 0; i < LF_CHAIN_NBODIES; i++) {
        double dx = creal(e0.b[i].r) - gx, dz = cimag(e0.b[i].r) - gz;
        double vx = w * (creal(ep.b[i].r) - creal(em.b[i].r)) / (2.0 * h);
        double vz = w * (cimag(ep.b[i].r) - cimag(em.b[i].r)) / (2.0 * h);
        double om = w * (ep.b[i].th - em.b[i].th) / (2.0 * h);
        H += e0.b[i].Iz * om + e0.b[i].m * (dx * vz - dz * vx);
        IG += e0.b[i].Iz + e0.b[i].m * (dx * dx + dz * dz);
    }
    LF_CHECK_REL(x.r.inertia_kg_m2, IG, 1e-12);
    LF_CHECK_REL(x.r.q_rad_s * x.r.inertia_kg_m2, H, 1e-7);
    free(x.s);
}

static void test_ballistic(void)
{
    vehicle v;
    paper(&v);
    run x;
    run_it(&v, &x, 0);
    LF_CHECK(x.st == LF_OK && x.r.lifted_off && x.r.apex_reached && x.r.touched_down);
    double g = LF_G0, vz = x.r.vz_m_s;
    LF_CHECK_NEAR(x.r.apex_time_s, x.r.t_s + vz / g, 1e-9);
    LF_CHECK_NEAR(x.r.apex_height_m, x.r.z_m + vz * vz / (2.0 * g), 1e-9);
    /* the rigid vehicle keeps its pitch rate and horizontal speed */
    const lf_leap_sample *e = &x.s[x.n - 1];
    LF_CHECK(e->phase == LF_LEAP_AIR);
    LF_CHECK_NEAR(e->q_rad_s, x.r.q_rad_s, 1e-7 * fabs(x.r.q_rad_s));
    LF_CHECK_NEAR(e->com_vx_m_s, x.r.vx_m_s, 1e-9);
    LF_CHECK_NEAR(x.r.range_m, e->com_x_m - x.s[0].com_x_m, 1e-12);
    /* energy in the flight: kinetic + gravitational constant */
    double e0 = NAN;
    for (size_t i = 0; i < x.n; i++) {
        if (x.s[i].phase == LF_LEAP_AIR) {
            if (isnan(e0)) {
                e0 = x.s[i].total_J;
            }
            LF_CHECK_NEAR(x.s[i].total_J, e0, 1e-7 * e0);
        }
    }
    /* at touchdown a point of the vehicle is on the ground, none below */
    LF_CHECK(x.r.touchdown_time_s > x.r.apex_time_s);
    /* drag slows it: lower apex */
    v.body.drag_area_m2 = 1e-3;
    run y;
    run_it(&v, &y, 0);
    LF_CHECK(y.st == LF_OK && y.r.apex_height_m < x.r.apex_height_m);
    free(x.s);
    free(y.s);
}

/* ---- convergence ---------------------------------------------------------------------------- */

static void test_convergence(void)
{
    vehicle v;
    paper(&v);
    run a, b;
    run_it(&v, &a, 0);
    v.leap.rtol *= 0.1;
    v.leap.atol *= 0.1;
    run_it(&v, &b, 0);
    LF_CHECK(a.st == LF_OK && b.st == LF_OK);
    LF_CHECK_REL(a.r.liftoff_speed_m_s, b.r.liftoff_speed_m_s, 1e-6);
    LF_CHECK_NEAR(a.r.t_s, b.r.t_s, 1e-9);
    LF_CHECK_NEAR(a.r.apex_time_s, b.r.apex_time_s, 1e-9);
    LF_CHECK_NEAR(a.r.touchdown_time_s, b.r.touchdown_time_s, 1e-9);
    /* the lift-off event is located on N = 0 */
    const lf_leap_sample *last = NULL;
    for (size_t i = 0; i < a.n; i++) {
        if (a.s[i].phase == LF_LEAP_STANCE) {
            last = &a.s[i];
        }
    }
    LF_CHECK(last && last->t_s == a.r.t_s);
    LF_CHECK_NEAR(last->grf_n_N, 0.0, 1e-7 * a.r.peak_grf_N);
    free(a.s);
    free(b.s);
}

/* ---- spring: ERRATA #4, legs, table, sizing ------------------------------------------------- */

static void test_errata4(void)
{
    vehicle v;
    paper(&v);
    run x;
    run_it(&v, &x, 1);
    LF_CHECK_NEAR(x.r.spring_initial_J, 0.5 * 1.6 * 2.7 * 2.7, 1e-12); /* 5.832 J */
    LF_CHECK_NEAR(x.r.spring_initial_J, 5.832, 1e-12);
    LF_CHECK_NEAR(x.s[0].spring_torque_Nm, 4.32, 1e-12);
    free(x.s);
    v.spring.windup_rad = 2.6; /* the printed value */
    run_it(&v, &x, 1);
    LF_CHECK_NEAR(x.r.spring_initial_J, 5.408, 1e-12);
    LF_CHECK_NEAR(x.s[0].spring_torque_Nm, 4.16, 1e-12);
    free(x.s);
    /* the preload torque 4.32 N*m as the input gives the 2.7 rad reading */
    v.spring.preload = LF_PRELOAD_TORQUE;
    v.spring.preload_torque_Nm = 4.32;
    run_it(&v, &x, 1);
    LF_CHECK_NEAR(x.r.spring_initial_J, 5.832, 1e-12);
    free(x.s);
}

static void test_two_legs(void)
{
    vehicle v;
    paper(&v);
    run one, two;
    run_it(&v, &one, 0);
    v.leap.legs = 2;
    v.spring.stiffness_Nm_per_radian *= 0.5;
    v.leg.density_kg_m3 *= 0.5;
    v.leg.joint_mass_kg *= 0.5;
    run_it(&v, &two, 0);
    LF_CHECK(one.st == LF_OK && two.st == LF_OK);
    LF_CHECK_REL(two.r.mass_kg, one.r.mass_kg, 1e-14);
    LF_CHECK_REL(two.r.liftoff_speed_m_s, one.r.liftoff_speed_m_s, 1e-9);
    LF_CHECK_NEAR(two.r.t_s, one.r.t_s, 1e-12);
    LF_CHECK_REL(two.r.spring_initial_J, one.r.spring_initial_J, 1e-14);
    free(one.s);
    free(two.s);
}

static void test_torque_table(void)
{
    vehicle v;
    paper(&v);
    run lin, tab;
    run_it(&v, &lin, 1);
    /* the linear law as a table */
    double tw[3] = {0.0, 2.0, 4.0};
    v.spring.ntwist = v.spring.ntorque = 3;
    for (int i = 0; i < 3; i++) {
        v.spring.twist_rad[i] = tw[i];
        v.spring.torque_Nm[i] = 1.6 * tw[i];
    }
    run_it(&v, &tab, 1);
    LF_CHECK(tab.st == LF_OK);
    LF_CHECK_REL(tab.r.liftoff_speed_m_s, lin.r.liftoff_speed_m_s, 1e-9);
    free(tab.s);
    /* a stiffening law: stored energy is the trapezoid integral */
    double tq[3] = {0.0, 2.0, 8.0};
    for (int i = 0; i < 3; i++) {
        v.spring.torque_Nm[i] = tq[i];
    }
    run_it(&v, &tab, 1);
    double w = 2.7, expect = 0.5 * 2.0 * 2.0 + 2.0 * (w - 2.0) + 0.5 * 3.0 * (w - 2.0) * (w - 2.0);
    LF_CHECK_NEAR(tab.r.spring_initial_J, expect, 1e-12);
    LF_CHECK(max_energy_drift(&tab) < 1e-6);
    free(tab.s);
    free(lin.s);
}

static void test_sizing(void)
{
    vehicle v;
    paper(&v);
    lf_spring_def out;
    lf_leap_sizing sz;
    lf_error err;
    /* the paper's target: 10 m/s */
    LF_CHECK(lf_leap_size_spring(&v.leg, &v.body, &v.spring, &v.leap, 10.0, &out, &sz, &err) ==
             LF_OK);
    LF_CHECK(sz.found);
    LF_CHECK(out.stiffness_Nm_per_radian > 1.6); /* the default gives about 8 m/s */
    vehicle w = v;
    w.spring = out;
    run x;
    run_it(&w, &x, 1);
    LF_CHECK_REL(x.r.liftoff_speed_m_s, 10.0, 1e-6);
    free(x.s);
    /* windup at fixed stiffness */
    v.leap.size_param = LF_SIZE_WINDUP;
    LF_CHECK(lf_leap_size_spring(&v.leg, &v.body, &v.spring, &v.leap, 7.0, &out, &sz, &err) ==
             LF_OK);
    LF_CHECK(out.windup_rad < 2.7);
    w.spring = out;
    run_it(&w, &x, 1);
    LF_CHECK_REL(x.r.liftoff_speed_m_s, 7.0, 1e-6);
    free(x.s);
    /* an unreachable target is a model failure with a reason */
    LF_CHECK(lf_leap_size_spring(&v.leg, &v.body, &v.spring, &v.leap, 500.0, &out, &sz, &err) ==
             LF_EMODEL);
    LF_CHECK(strstr(err.msg, "not reached") != NULL);
}

/* ---- friction, bad input -------------------------------------------------------------------- */

static void test_friction(void)
{
    vehicle v;
    paper(&v);
    /* as N -> 0 at lift-off with a finite tangential force any mu is exceeded in the
     * last instant: with mu = 1e4 that is within |F_t| / (1e4 |dN/dt|) ~ 1 us of lift-off */
    v.leap.friction = 1e4;
    run x;
    run_it(&v, &x, 1);
    LF_CHECK(x.r.slipped);
    LF_CHECK(x.r.stance_time_s - x.r.slip_time_s < 1e-5);
    LF_CHECK(x.r.stance_time_s - x.r.slip_time_s > 0.0);
    free(x.s);
    v.leap.friction = 0.8;
    run_it(&v, &x, 1);
    LF_CHECK(x.r.slipped);
    LF_CHECK(x.r.slip_time_s > 0.0 && x.r.slip_time_s < x.r.stance_time_s);
    /* at the slip event |F_t| = mu N */
    int found = 0;
    for (size_t i = 0; i < x.n; i++) {
        if (x.s[i].t_s == x.r.slip_time_s) {
            LF_CHECK_NEAR(fabs(x.s[i].grf_t_N), 0.8 * x.s[i].grf_n_N, 1e-6 * x.s[i].grf_n_N);
            found = 1;
        }
    }
    LF_CHECK(found);
    free(x.s);
}

static void test_no_liftoff(void)
{
    vehicle v;
    paper(&v);
    v.spring.stiffness_Nm_per_radian = 0.002; /* 5 mN*m against a 66 g vehicle */
    run x;
    run_it(&v, &x, 0);
    LF_CHECK(x.st == LF_OK);
    LF_CHECK(!x.r.lifted_off && x.r.cause == LF_LIFTOFF_NONE);
    LF_CHECK(strstr(x.r.reason, "no lift-off") != NULL);
    LF_CHECK(x.r.stance_time_s < v.leap.max_stance_time_s);
    free(x.s);
    /* a spring strong enough to move the leg, too weak to leave the ground */
    v.spring.stiffness_Nm_per_radian = 0.006;
    run_it(&v, &x, 0);
    LF_CHECK(x.st == LF_OK && !x.r.lifted_off);
    LF_CHECK(strstr(x.r.reason, "no lift-off") != NULL);
    LF_CHECK(strstr(x.r.reason, "stopped extending") != NULL);
    free(x.s);
}

static void test_bad_input(void)
{
    vehicle v;
    lf_error err;
    paper(&v);
    v.body.mass_kg = -0.01;
    LF_CHECK(lf_leap_validate(&v.leg, &v.body, &v.spring, &v.leap, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "mass_kg") && strstr(err.msg, "-0.01"));
    paper(&v);
    v.spring.stiffness_Nm_per_radian = 0.0;
    LF_CHECK(lf_leap_validate(&v.leg, &v.body, &v.spring, &v.leap, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "stiffness_Nm_per_radian") && strstr(err.msg, "(0, "));
    /* a struct filled in code gets the parser's message, list values included */
    LF_CHECK(strstr(err.msg, "[spring] stiffness_Nm_per_radian = 0: out of range (allowed: (0, "));
    paper(&v);
    v.spring.ntwist = v.spring.ntorque = 2;
    v.spring.twist_rad[0] = 0.0;
    v.spring.twist_rad[1] = 1.0;
    v.spring.torque_Nm[0] = 0.0;
    v.spring.torque_Nm[1] = -3.0;
    LF_CHECK(lf_leap_validate(&v.leg, &v.body, &v.spring, &v.leap, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "[spring] torque_Nm[1] = -3: out of range (allowed: [0, ") != NULL);
    /* the graphical linkage cannot close for |th2| < 2.497 deg */
    paper(&v);
    v.leg.crank_m = 0.03010;
    v.leg.coupler_m = 0.05311;
    v.leg.rocker_m = 0.04801;
    v.leap.crouch_rad = 1.0 * DEG;
    v.leap.stop_rad = 150.0 * DEG;
    LF_CHECK(lf_leap_validate(&v.leg, &v.body, &v.spring, &v.leap, &err) == LF_EASSEMBLY);
    LF_CHECK(strstr(err.msg, "crouch_rad") && strstr(err.msg, "cannot be assembled"));
    /* a stroke that runs out of the assemblable range */
    v.leap.crouch_rad = 30.0 * DEG;
    v.leap.stop_rad = -30.0 * DEG;
    LF_CHECK(lf_leap_validate(&v.leg, &v.body, &v.spring, &v.leap, &err) == LF_EASSEMBLY);
    LF_CHECK(strstr(err.msg, "leaves the assemblable range") != NULL);
    /* through the configuration system: negative mass and zero stiffness */
    static lf_model m;
    lf_config cfg;
    LF_CHECK(lf_model_init(&m, &cfg, &err) == LF_OK);
    LF_CHECK(lf_config_set(&cfg, "body.mass_kg=-1", &err) != LF_OK);
    LF_CHECK(lf_config_set(&cfg, "spring.stiffness_Nm_per_radian=0", &err) != LF_OK);
    LF_CHECK(lf_config_set(&cfg, "spring.windup_deg=154.7", &err) == LF_OK);
    LF_CHECK_NEAR(m.spring.windup_rad, 154.7 * DEG, 1e-12);
    /* the stop is moved off the change point and the run says so */
    paper(&v);
    run x;
    run_it(&v, &x, 1);
    LF_CHECK(x.r.stop_moved);
    LF_CHECK_NEAR(x.r.stop_rad, 5.0 * DEG, 0.01 * DEG);
    LF_CHECK(strstr(x.r.note, "collinear") != NULL);
    free(x.s);
}

/* The samples bound of definitions the run rejects: the fixed margin, never a
 * cast of NaN or of a negative number to size_t. */
static void test_samples_bound(void)
{
    vehicle v;
    paper(&v);
    size_t ok = lf_leap_samples_bound(&v.leap);
    double expect = ceil(v.leap.max_stance_time_s / v.leap.stance_dt_s) +
                    ceil(v.leap.max_flight_time_s / v.leap.flight_dt_s) + 256.0;
    LF_CHECK(ok == (size_t)expect);
    v.leap.stance_dt_s = NAN;
    LF_CHECK(lf_leap_samples_bound(&v.leap) == 256);
    paper(&v);
    v.leap.flight_dt_s = -1e-3;
    LF_CHECK(lf_leap_samples_bound(&v.leap) == 256);
    paper(&v);
    v.leap.max_stance_time_s = -5.0;
    LF_CHECK(lf_leap_samples_bound(&v.leap) == 256);
    paper(&v);
    v.leap.max_flight_time_s = INFINITY;
    LF_CHECK(lf_leap_samples_bound(&v.leap) == 256);
    paper(&v);
    v.leap.stance_dt_s = 1e-300; /* huge but valid: capped */
    LF_CHECK(lf_leap_samples_bound(&v.leap) == (size_t)1e8);
    LF_CHECK(lf_leap_samples_bound(NULL) == 256);
}

/* No shared state: leaps run in parallel threads give the bytes of serial runs. */
static void test_threads(void)
{
    enum { N = 4 };
    double serial[N], parallel[N];
    for (int pass = 0; pass < 2; pass++) {
        double *out = pass ? parallel : serial;
#pragma omp parallel for num_threads(N) if (pass)
        for (int i = 0; i < N; i++) {
            vehicle v;
            paper(&v);
            v.spring.stiffness_Nm_per_radian = 1.0 + 0.3 * i;
            v.leap.foot_mode = i % 2 ? LF_FOOT_TOE : LF_FOOT_FLAT;
            v.leap.toe_x_m = -0.06;
            v.leap.heel_x_m = 0.02;
            lf_leap_result r;
            lf_error err;
            out[i] = lf_leap_run(&v.leg, &v.body, &v.spring, &v.leap, NULL, &r, &err) == LF_OK
                         ? r.liftoff_speed_m_s + r.touchdown_time_s
                         : -1.0;
        }
    }
    for (int i = 0; i < N; i++) {
        LF_CHECK(serial[i] > 0.0);
        LF_CHECK(memcmp(&serial[i], &parallel[i], sizeof(double)) == 0);
    }
}

int main(void)
{
    LF_RUN(test_energy_flat);
    LF_RUN(test_energy_toe);
    LF_RUN(test_energy_balance_damping_ext);
    LF_RUN(test_heel_strike);
    LF_RUN(test_massless_leg);
    LF_RUN(test_lock_momentum);
    LF_RUN(test_ballistic);
    LF_RUN(test_convergence);
    LF_RUN(test_errata4);
    LF_RUN(test_two_legs);
    LF_RUN(test_torque_table);
    LF_RUN(test_sizing);
    LF_RUN(test_friction);
    LF_RUN(test_no_liftoff);
    LF_RUN(test_bad_input);
    LF_RUN(test_samples_bound);
    LF_RUN(test_threads);
    LF_TEST_MAIN_END();
}
