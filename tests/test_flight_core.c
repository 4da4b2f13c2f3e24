/* SPDX-License-Identifier: MIT */
/* The flight simulator's body dynamics, independent of the aero stage: a
 * small quasi-steady flat-plate wing stands in for the MST wing here (the
 * real wing is tested in test_flight.c). Checks against analytic
 * results: projectile and impact times, bounce heights and the sliding
 * distance under Coulomb friction, the glide equilibrium of the stand-in's
 * coefficients, the energy balance, the drive's phase, tolerance convergence. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "flight/fl_sim.h"
#include "leapflap/aero.h"
#include "lf_test.h"

#define PI 3.14159265358979323846
#define G 9.81

/* ---- stand-in wing: one representative section at 60 % semi-span ---------------- */
typedef struct standin {
    double rho, S, AR, cla, cd0, incidence, amp, chord, semispan;
} standin;

static lf_status si_eval(void *ctx, const lfi_flight_aero_in *in, const double *x, double *xdot,
                         lfi_flight_aero_out *out, lf_error *err)
{
    (void)x;
    (void)xdot;
    (void)err;
    const standin *w = ctx;
    double r = 0.6 * w->semispan;
    double ua = in->u_air_m_s;
    double wa = in->w_air_m_s - r * in->betadot_rad_s * cos(in->beta_rad);
    double V = hypot(ua, wa);
    double phi = atan2(wa, ua);
    double a = phi + w->incidence;
    double cl = w->cla * sin(a) * cos(a);
    double cd = w->cd0 + cl * cl / (PI * w->AR) + 1.2 * sin(a) * sin(a);
    double qS = 0.5 * w->rho * V * V * w->S;
    double L = qS * cl * cos(in->beta_rad), D = qS * cd;
    double fx = L * sin(phi) - D * cos(phi), fz = -L * cos(phi) - D * sin(phi);
    memset(out, 0, sizeof *out);
    out->fx_N = fx;
    out->fz_N = fz;
    out->my_Nm = 0.25 * w->chord * fz; /* force at the quarter chord behind the hinge */
    double Uh = hypot(in->u_air_m_s, in->w_air_m_s);
    if (Uh > 0) {
        double ex = in->u_air_m_s / Uh, ez = in->w_air_m_s / Uh;
        out->thrust_N = fx * ex + fz * ez;
        out->lift_N = fx * ez - fz * ex;
    }
    out->airspeed_m_s = Uh;
    out->theta_a_rad = w->incidence + atan2(in->w_air_m_s, in->u_air_m_s);
    return LF_OK;
}

static void si_init(void *ctx, double *x)
{
    (void)ctx;
    (void)x;
}

static void si_flap(void *ctx, double t, double f, double *b, double *bd, double *bdd)
{
    const standin *w = ctx;
    double om = 2 * PI * f;
    *b = w->amp * cos(om * t);
    *bd = -w->amp * om * sin(om * t);
    *bdd = -w->amp * om * om * cos(om * t);
}

typedef struct rig {
    lf_flight_def fd;
    lf_tail_def td;
    standin si;
    lfi_flight_wingmodel wm;
    lfi_flight_setup s;
    lfi_flight_sim sim;
    double y[LFI_FLIGHT_NBASE + LF_WING_MAX_STRIPS]; /* base states and the wing's, if any */
} rig;

static void rig_init(rig *k, int aero)
{
    memset(k, 0, sizeof *k);
    lf_flight_default(&k->fd);
    lf_tail_default(&k->td);
    k->fd.rtol = 1e-10;
    k->fd.atol = 1e-12;
    k->si = (standin){1.225, 0.0121, 4.8, 2 * PI * 4.8 / 6.8, 0.02, 4 * PI / 180, 0.0, 0.03, 0.12};
    k->wm = (lfi_flight_wingmodel){.ctx = &k->si,
                                   .nstates = 0,
                                   .eval = si_eval,
                                   .init_states = si_init,
                                   .flap = si_flap,
                                   .area_m2 = 0.0121,
                                   .aspect_ratio = 4.8};
    k->s.fd = &k->fd;
    k->s.td = &k->td;
    k->s.wing = aero ? &k->wm : NULL;
    k->s.drive = (lfi_flight_drive){LF_DRIVE_OFF, 0.0, 0.0, 0.0, 1.0};
    k->s.rho_kg_m3 = 1.225;
    k->s.mass_kg = 0.066;
    k->s.inertia_kg_m2 = 1.5e-4;
    k->s.g_m_s2 = G;
    k->s.aero = aero;
    k->s.ground_z_m = 0.03;
    k->s.airborne_at_start = 1;
    k->s.tail_incidence_rad = 0.0;
}

static lf_status rig_run(rig *k, double x, double z, double vx, double vz, double pitch,
                         double t_end, int mode, lf_flight_result *r, lf_flight_sample *smp,
                         size_t cap)
{
    lf_error err;
    lf_status s = lfi_flight_sim_init(&k->sim, &k->s, &err);
    if (s != LF_OK) {
        return s;
    }
    lfi_flight_sim_state(&k->sim, x, z, vx, vz, pitch, 0.0, k->y);
    lfi_flight_run_opts o = {0};
    o.t0_s = 0.0;
    o.t_end_s = t_end;
    o.sample_dt_s = 0.01;
    o.samples = smp;
    o.samples_cap = cap;
    o.start_mode = mode;
    s = lfi_flight_sim_run(&k->sim, k->y, &o, r, &err);
    if (s != LF_OK) {
        fprintf(stderr, "run failed: %s\n", err.msg);
    }
    lfi_flight_sim_free(&k->sim);
    return s;
}

/* Projectile: the touchdown is located at the analytic instant; a crash in words. */
static void test_ballistic(void)
{
    rig k;
    rig_init(&k, 0);
    lf_flight_result r;
    double z0 = 1.0, vx = 6.0, vz = 5.0;
    LF_CHECK(rig_run(&k, 0, z0, vx, vz, 0.3, 5.0, LFI_FLIGHT_MODE_AIR, &r, NULL, 0) == LF_OK);
    double h = z0 - k.s.ground_z_m;
    double t_hit = (vz + sqrt(vz * vz + 2 * G * h)) / G;
    LF_CHECK(r.outcome == LF_OUT_CRASH);
    LF_CHECK_NEAR(r.event_time_s, t_hit, 1e-9);
    LF_CHECK_NEAR(r.final[LFI_FLIGHT_X], vx * t_hit, 1e-8);
    LF_CHECK_NEAR(r.max_z_m, z0 + vz * vz / (2 * G), 1e-4); /* sampled at root-located apex? */
    LF_CHECK(strstr(r.reason, "crashed") != NULL);
    char tbuf[32];
    snprintf(tbuf, sizeof tbuf, "t = %.3f s", t_hit);
    LF_CHECK(strstr(r.reason, tbuf) != NULL);
    printf("ballistic: touchdown at %.12f s (analytic %.12f); reason: %s\n", r.event_time_s, t_hit,
           r.reason);
}

/* Bounces with restitution e, then sliding to rest under Coulomb friction:
 * rebound speeds e^n v0, sliding decelerates at mu g, never below the ground. */
static void test_bounce_slide(void)
{
    rig k;
    rig_init(&k, 0);
    k.fd.touchdown = LF_TOUCHDOWN_CONTINUE;
    k.fd.restitution = 0.5;
    k.fd.friction = 0.4;
    k.fd.bounce_min_m_s = 0.3;
    k.s.airborne_at_start = 0; /* a drop, not a flight: it hops */
    k.fd.liftoff_height_m = 100.0;
    lf_flight_result r;
    static lf_flight_sample smp[4000];
    double z0 = 0.5, vx0 = 3.0;
    LF_CHECK(rig_run(&k, 0, z0, vx0, 0.0, 0.0, 3.0, LFI_FLIGHT_MODE_AIR, &r, smp, 4000) == LF_OK);
    /* analytic: impacts at v_n = sqrt(2 g h), e^k v_n; bounce while e v >= 0.3 */
    double h = z0 - k.s.ground_z_m, vn = sqrt(2 * G * h), vx = vx0;
    int n = 0;
    for (;;) {
        n++;
        double e = 0.5, mu = 0.4;
        if (e * vn >= 0.3) {
            vx = fmax(vx - mu * (1 + e) * vn, 0.0);
            vn *= e;
        } else {
            vx = fmax(vx - mu * vn, 0.0);
            break;
        }
    }
    double x_rest_slide = vx * vx / (2 * 0.4 * G);
    /* the x where it lands plastically: integrate the flights */
    double xa = 0.0, vxa = vx0, vna = sqrt(2 * G * h), ta = sqrt(2 * h / G);
    xa = vx0 * ta;
    for (int i = 0; i < n - 1; i++) {
        vxa = fmax(vxa - 0.4 * 1.5 * vna, 0.0);
        vna *= 0.5;
        xa += vxa * 2 * vna / G;
    }
    double x_rest = xa + x_rest_slide;
    LF_CHECK(r.touchdowns == n);
    LF_CHECK_NEAR(r.final[LFI_FLIGHT_X], x_rest, 1e-6);
    LF_CHECK_NEAR(r.final[LFI_FLIGHT_Z], k.s.ground_z_m, 1e-12);
    double zmin = 1e9;
    for (size_t i = 0; i < r.nsamples; i++) {
        zmin = fmin(zmin, smp[i].z_m);
    }
    LF_CHECK(zmin >= k.s.ground_z_m - 1e-9);
    /* energy: the ground took exactly what was lost */
    double dE = r.energy_final_J - r.energy_initial_J;
    LF_CHECK_REL(dE, r.work_ground_J, 1e-7);
    printf("bounce/slide: %d impacts (analytic %d), rest at x = %.9f m (analytic %.9f), "
           "dE = %.9g J, ground work %.9g J, z_min = %.6f m\n",
           r.touchdowns, n, r.final[LFI_FLIGHT_X], x_rest, dE, r.work_ground_J, zmin);
}

/* Wings held still, pitch held by a huge inertia: the glide converges to the
 * equilibrium of the stand-in's own coefficients: theta = gamma + alpha with
 * tan(gamma) = -D/L, and L = W cos(gamma). */
static void test_glide_standin(void)
{
    rig k;
    rig_init(&k, 1);
    k.td.enabled = 0;
    k.fd.body_cda_m2 = 0.0;
    k.fd.hinge_x_m = 0.0;
    k.fd.hinge_z_m = 0.0;
    k.s.inertia_kg_m2 = 1e12;
    k.fd.z0_m = 1000;
    double pitch = 0.0;
    /* equilibrium: find alpha with pitch = gamma(alpha) + alpha */
    double lo = -0.2, hi = 0.6;
    const standin *w = &k.si;
    for (int it = 0; it < 200; it++) {
        double a = 0.5 * (lo + hi), ae = a + w->incidence;
        double cl = w->cla * sin(ae) * cos(ae);
        double cd = w->cd0 + cl * cl / (PI * w->AR) + 1.2 * sin(ae) * sin(ae);
        double gam = -atan(cd / cl);
        if (gam + a - pitch > 0) {
            hi = a;
        } else {
            lo = a;
        }
    }
    double a = 0.5 * (lo + hi), ae = a + w->incidence;
    double cl = w->cla * sin(ae) * cos(ae);
    double cd = w->cd0 + cl * cl / (PI * w->AR) + 1.2 * sin(ae) * sin(ae);
    double gam = -atan(cd / cl);
    double V = sqrt(2 * 0.066 * G * cos(gam) / (1.225 * 0.0121 * cl));
    lf_flight_result r;
    k.fd.steady_tol_m_s = 1e-4;
    k.fd.steady_window_s = 0.5;
    LF_CHECK(rig_run(&k, 0, 1000, V * 1.3, 0.0, pitch, 60.0, LFI_FLIGHT_MODE_AIR, &r, NULL, 0) ==
             LF_OK);
    double u = r.final[LFI_FLIGHT_U], ww = r.final[LFI_FLIGHT_W];
    double th = r.final[LFI_FLIGHT_TH];
    double vx = u * cos(th) + ww * sin(th), vz = u * sin(th) - ww * cos(th);
    LF_CHECK(r.steady.reached);
    LF_CHECK_REL(hypot(u, ww), V, 1e-5);
    LF_CHECK_NEAR(atan2(vz, vx), gam, 1e-5);
    LF_CHECK_REL(r.steady.speed_m_s, V, 1e-5);
    printf("glide (stand-in): V = %.8f m/s (equilibrium %.8f), gamma = %.8f deg (%.8f)\n",
           hypot(u, ww), V, atan2(vz, vx) * 180 / PI, gam * 180 / PI);
}

/* Energy balance with flapping wings, tail and body drag: work of the
 * aerodynamic forces (at their points of application) = change of kinetic +
 * potential energy. */
static void test_energy(void)
{
    rig k;
    rig_init(&k, 1);
    k.si.amp = 30 * PI / 180;
    k.s.drive = (lfi_flight_drive){LF_DRIVE_RAMP, 0.1, 6.0, 1.0, 0.5};
    k.fd.touchdown = LF_TOUCHDOWN_STOP;
    lf_flight_result r;
    LF_CHECK(rig_run(&k, 0, 20, 8.0, 1.0, 0.1, 3.0, LFI_FLIGHT_MODE_AIR, &r, NULL, 0) == LF_OK);
    double dE = r.energy_final_J - r.energy_initial_J;
    LF_CHECK(fabs(r.work_aero_J) > 0.1);
    LF_CHECK_NEAR(dE, r.work_aero_J + r.work_ground_J, 1e-6 * fabs(r.work_aero_J));
    printf("energy: dE = %.10f J, aerodynamic work %.10f J, rel. gap %.2e (%ld steps)\n", dE,
           r.work_aero_J, fabs(dE - r.work_aero_J) / fabs(r.work_aero_J), r.nsteps);
}

/* The drive: cycle times invert the phase; phase derivatives by differences. */
static void test_drive(void)
{
    lfi_flight_drive d = {LF_DRIVE_RAMP, 0.2, 5.0, 1.0, 0.8};
    double maxerr = 0.0;
    for (long kc = 1; kc < 20; kc++) {
        double t = lfi_flight_drive_cycle_time(&d, kc), f, tau, td, tdd;
        lfi_flight_drive_at(&d, t, &f, &tau, &td, &tdd);
        maxerr = fmax(maxerr, fabs(tau * d.f_hz - (double)kc));
    }
    LF_CHECK(maxerr < 1e-12);
    double h = 1e-6, t = 0.5, f, t0, t1, td, tdd, dum;
    lfi_flight_drive_at(&d, t - h, &f, &t0, &dum, &dum);
    lfi_flight_drive_at(&d, t + h, &f, &t1, &dum, &dum);
    lfi_flight_drive_at(&d, t, &f, &dum, &td, &tdd);
    LF_CHECK_NEAR((t1 - t0) / (2 * h), td, 1e-8);
    LF_CHECK_NEAR(f, 1.0 + 4.0 * (0.3 / 0.8), 1e-12);
    lfi_flight_drive c = {LF_DRIVE_CONSTANT, 0.2, 5.0, 0.0, 1.0};
    LF_CHECK_NEAR(lfi_flight_drive_cycle_time(&c, 3), 0.2 + 0.6, 1e-15);
}

/* A vehicle that cannot fly stalls, in words, with the time. */
static void test_stall(void)
{
    rig k;
    rig_init(&k, 1);
    k.fd.stall_speed_m_s = 2.0;
    k.s.inertia_kg_m2 = 1e12;
    lf_flight_result r;
    LF_CHECK(rig_run(&k, 0, 500, 3.0, 0.0, 1.2, 30.0, LFI_FLIGHT_MODE_AIR, &r, NULL, 0) == LF_OK);
    LF_CHECK(r.outcome == LF_OUT_STALL);
    LF_CHECK(strstr(r.reason, "stalled") != NULL && strstr(r.reason, "t = ") != NULL);
    printf("stall: %s\n", r.reason);
}

/* Tolerance convergence: final state at rtol 1e-8 vs 1e-11. */
static void test_convergence(void)
{
    double fin[2][6];
    double tols[2] = {1e-8, 1e-11};
    for (int i = 0; i < 2; i++) {
        rig k;
        rig_init(&k, 1);
        k.si.amp = 30 * PI / 180;
        k.s.drive = (lfi_flight_drive){LF_DRIVE_CONSTANT, 0.0, 4.0, 0.0, 1.0};
        k.fd.rtol = tols[i];
        k.fd.atol = tols[i] * 1e-2;
        lf_flight_result r;
        LF_CHECK(rig_run(&k, 0, 50, 8.0, 0.0, 0.05, 2.0, LFI_FLIGHT_MODE_AIR, &r, NULL, 0) ==
                 LF_OK);
        memcpy(fin[i], r.final, sizeof fin[i]);
    }
    double dmax = 0.0;
    for (int j = 0; j < 6; j++) {
        dmax = fmax(dmax, fabs(fin[0][j] - fin[1][j]) / (1.0 + fabs(fin[1][j])));
    }
    LF_CHECK(dmax < 1e-5);
    printf("convergence: rtol 1e-8 vs 1e-11 final state differs by %.2e (scaled)\n", dmax);
}

/* The MST wing through its split evaluation (prepared once per right-hand side, finished at
 * both trial pitch accelerations of the apparent-mass coupling) flies exactly the flight of
 * two full evaluations per right-hand side: same steps, same final state. */
static void test_split_wing(void)
{
    lf_wing_def wd;
    lf_air_def ad;
    lf_mst_def md;
    lf_wing_default(&wd);
    lf_air_default(&ad);
    lf_mst_default(&md);
    wd.frequency_hz = 9;
    lf_wing *w = NULL;
    LF_CHECK(lf_wing_create(&wd, &ad, &md, &w, NULL) == LF_OK);
    if (!w) {
        return;
    }
    lf_flight_result r[2];
    for (int pass = 0; pass < 2; pass++) {
        rig k;
        rig_init(&k, 1);
        k.fd.added_mass_coupling = 1;
        k.fd.rtol = 1e-8;
        k.fd.atol = 1e-10;
        lfi_flight_wingmodel_from_wing(&k.wm, w);
        LF_CHECK(k.wm.prepare != NULL && k.wm.finish != NULL && k.wm.nstates == wd.strips);
        if (pass == 1) {
            k.wm.prepare = NULL; /* two full evaluations per right-hand side */
            k.wm.finish = NULL;
            k.wm.cache_bytes = 0;
        }
        k.s.drive = (lfi_flight_drive){LF_DRIVE_CONSTANT, 0.0, 9.0, 9.0, 1.0};
        LF_CHECK(rig_run(&k, 0.0, 50.0, 10.0, 0.0, 0.0, 0.5, LFI_FLIGHT_MODE_AIR, &r[pass], NULL,
                         0) == LF_OK);
    }
    LF_CHECK(r[0].nsteps == r[1].nsteps && r[0].nsteps > 100);
    LF_CHECK(memcmp(r[0].final, r[1].final, sizeof r[0].final) == 0);
    lf_wing_free(w);
}

int main(void)
{
    LF_RUN(test_split_wing);
    LF_RUN(test_drive);
    LF_RUN(test_ballistic);
    LF_RUN(test_bounce_slide);
    LF_RUN(test_glide_standin);
    LF_RUN(test_energy);
    LF_RUN(test_stall);
    LF_RUN(test_convergence);
    LF_TEST_MAIN_END();
}
