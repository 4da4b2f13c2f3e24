/* SPDX-License-Identifier: MIT */
/* The flight stage with the real stages (aero MST wing, leap): checks
 * against things outside the flight code:
 *  - the glide with the wings held still converges to the equilibrium that
 *    the aero stage's own force coefficients predict (solved here from
 *    lf_wing_eval, independently of the flight integrator);
 *  - energy balance: work of the aerodynamic (and ground) forces = change of
 *    kinetic + potential energy, 1e-6 relative;
 *  - tolerance convergence;
 *  - periodic trim: periodicity residual < 1e-8, the orbit re-simulated by
 *    the flight simulator for 20 periods stays on it, the dominant Floquet
 *    multiplier pair agrees with the decay of a disturbance flown by the
 *    flight simulator (Prony fit), the trim's cycle means agree with a long
 *    time simulation's steady state;
 *  - a trim that cannot converge says so and why; bad input gives errors;
 *  - the pipeline leap -> flight: the flight starts exactly from the leap's
 *    lift-off state, the hand-over time series, crash reported with the time. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "leapflap/aero.h"
#include "leapflap/flight.h"
#include "leapflap/leap.h"
#include "leapflap/model.h"
#include "leapflap/repro.h"
#include "lf_test.h"

#ifdef _OPENMP
#include <omp.h>
#endif

#define PI 3.14159265358979323846

static lf_model g_m;
static lf_config g_cfg;

/* A fresh default model with assignments "section.key=value". */
static void model(const char *const *sets)
{
    lf_error err;
    lf_model_init(&g_m, &g_cfg, &err);
    for (int i = 0; sets && sets[i]; i++) {
        if (lf_config_set(&g_cfg, sets[i], &err) != LF_OK) {
            fprintf(stderr, "set %s: %s\n", sets[i], err.msg);
            exit(2);
        }
    }
}

/* Wind-axis lift and drag of the held wings at airspeed V and body angle of
 * attack a, from the aero stage directly (steady flow: separation quasi-static). */
static void held_wing_LD(const lf_wing *w, double V, double a, double *L, double *D)
{
    lf_aero_input in = {0};
    in.u_air_m_s = V * cos(a);
    in.w_air_m_s = V * sin(a);
    in.frequency_hz = 1e-6;
    lf_aero_loads lo;
    lf_error err;
    if (lf_wing_eval(w, &in, NULL, NULL, &lo, NULL, &err) != LF_OK) {
        fprintf(stderr, "wing eval: %s\n", err.msg);
        exit(2);
    }
    *L = lo.lift_N;
    *D = -lo.thrust_N;
}

/* Glide at a pitch held by a huge pitch inertia, tail and body drag off:
 * equilibrium L(V, a) = W cos(gamma), D(V, a) = -W sin(gamma), gamma = pitch - a. */
static void test_glide_equilibrium(void)
{
    const char *sets[] = {"flight.start=given",         "drive.schedule=off",
                          "tail.enabled=off",           "flight.body_cda_m2=0",
                          "flight.hinge_x_m=0",         "flight.hinge_z_m=0",
                          "flight.mass_kg=0.066",       "flight.pitch_inertia_kg_m2=1e9",
                          "flight.z0_m=2000",           "flight.pitch0_deg=-2",
                          "flight.speed0_m_s=12",       "flight.t_end_s=120",
                          "flight.steady_tol_m_s=1e-6", "flight.steady_cycles=6",
                          "flight.steady_window_s=1",   "flight.rtol=1e-10",
                          "flight.atol=1e-12",          NULL};
    model(sets);
    lf_error err;
    lf_wing *w;
    LF_CHECK(lf_wing_create(&g_m.wing, &g_m.air, &g_m.mst, &w, &err) == LF_OK);
    double W = 0.066 * LF_G0, th = -2 * PI / 180;
    /* g(a) = D - W sin(a - pitch) along the speed that carries the weight at
     * each a (fixed point on L = W cos(gamma)); the glide is the first root
     * of g above zero lift (a scan, then bisection) */
    double V = 10, L, D;
#define GLIDE_G(a_, g_)                                                                            \
    do {                                                                                           \
        for (int k_ = 0; k_ < 80; k_++) {                                                          \
            held_wing_LD(w, V, (a_), &L, &D);                                                      \
            V *= sqrt(W * cos(th - (a_)) / L);                                                     \
        }                                                                                          \
        held_wing_LD(w, V, (a_), &L, &D);                                                          \
        (g_) = D - W * sin((a_)-th);                                                               \
    } while (0)
    double lo = 0.005, glo, hi = lo, ghi = 0.0;
    GLIDE_G(lo, glo);
    for (int i = 1; i <= 40; i++) {
        hi = lo + 0.005;
        GLIDE_G(hi, ghi);
        if ((ghi > 0) != (glo > 0)) {
            break;
        }
        lo = hi;
        glo = ghi;
    }
    LF_CHECK((ghi > 0) != (glo > 0));
    double a = lo;
    for (int it = 0; it < 60; it++) {
        a = 0.5 * (lo + hi);
        double g;
        GLIDE_G(a, g);
        if ((g > 0) == (glo > 0)) {
            lo = a;
        } else {
            hi = a;
        }
    }
    GLIDE_G(a, glo);
#undef GLIDE_G
    double gam = th - a;
    lf_wing_free(w);
    lf_pipeline_result r;
    LF_CHECK(lf_pipeline_run(&g_m, NULL, &r, &err) == LF_OK);
    const double *f = r.flight.final;
    double Vs = hypot(f[2], f[3]);
    double vx = f[2] * cos(f[4]) + f[3] * sin(f[4]), vz = f[2] * sin(f[4]) - f[3] * cos(f[4]);
    double gs = atan2(vz, vx);
    LF_CHECK(r.flight.outcome == LF_OUT_STEADY);
    LF_CHECK_REL(Vs, V, 1e-5);
    LF_CHECK_NEAR(gs, gam, 1e-5);
    LF_CHECK_REL(r.flight.steady.speed_m_s, V, 1e-5);
    LF_CHECK_NEAR(r.flight.steady.path_angle_rad, gam, 1e-5);
    printf("glide: simulated %.7f m/s at %.6f deg; aero coefficients predict %.7f m/s at %.6f "
           "deg (alpha %.4f deg); %s\n",
           Vs, gs * 180 / PI, V, gam * 180 / PI, a * 180 / PI, r.flight.reason);
}

/* Energy: flapping wings, tail, body drag, a ground it lands and slides on. */
static void test_energy_balance(void)
{
    const char *sets[] = {"flight.start=given",
                          "flight.mass_kg=0.066",
                          "flight.pitch_inertia_kg_m2=1.2e-4",
                          "flight.z0_m=3",
                          "flight.speed0_m_s=9",
                          "wing.frequency_hz=5",
                          "flight.touchdown=continue",
                          "flight.t_end_s=4",
                          "flight.rtol=1e-10",
                          "flight.atol=1e-12",
                          NULL};
    model(sets);
    lf_error err;
    lf_pipeline_result r;
    LF_CHECK(lf_pipeline_run(&g_m, NULL, &r, &err) == LF_OK);
    const lf_flight_result *f = &r.flight;
    double dE = f->energy_final_J - f->energy_initial_J, W = f->work_aero_J + f->work_ground_J;
    double scale = fabs(f->work_aero_J) + fabs(f->work_ground_J);
    LF_CHECK(f->touchdowns >= 1);
    LF_CHECK(scale > 0.1);
    LF_CHECK_NEAR(dE, W, 1e-6 * scale);
    printf("energy: dE = %.9f J, aero work %.9f J + ground work %.9f J: gap %.2e relative "
           "(%d touchdowns; %s)\n",
           dE, f->work_aero_J, f->work_ground_J, fabs(dE - W) / scale, f->touchdowns, f->reason);
}

/* Tolerance: the final state changes little when rtol is tightened 100x. */
static void test_tolerance_convergence(void)
{
    double fin[2][6];
    const char *tols[2][2] = {{"flight.rtol=1e-8", "flight.atol=1e-10"},
                              {"flight.rtol=1e-10", "flight.atol=1e-12"}};
    for (int k = 0; k < 2; k++) {
        const char *sets[] = {"flight.start=given",
                              "flight.mass_kg=0.066",
                              "flight.pitch_inertia_kg_m2=1.2e-4",
                              "flight.z0_m=100",
                              "flight.speed0_m_s=9",
                              "wing.frequency_hz=5",
                              "flight.t_end_s=2",
                              tols[k][0],
                              tols[k][1],
                              NULL};
        model(sets);
        lf_error err;
        lf_pipeline_result r;
        LF_CHECK(lf_pipeline_run(&g_m, NULL, &r, &err) == LF_OK);
        memcpy(fin[k], r.flight.final, sizeof fin[k]);
    }
    double d = 0.0;
    for (int i = 0; i < 6; i++) {
        d = fmax(d, fabs(fin[0][i] - fin[1][i]) / (1.0 + fabs(fin[1][i])));
    }
    LF_CHECK(d < 1e-6);
    printf("tolerance: rtol 1e-8 vs 1e-10 after 2 s of flapping flight: %.2e (scaled max)\n", d);
}

/* The trim's Floquet multipliers (finite-difference Jacobian of the period map, eigenvalues)
 * against the flight simulator alone: a small speed disturbance of the trimmed state, flown
 * for 120 periods, decays as the dominant multiplier pair says. At the period ends the
 * disturbance of u follows s[n+2] = 2 Re(mu) s[n+1] - |mu|^2 s[n] once the fast modes have
 * died out (Prony's method); a least-squares fit of that recurrence gives |mu| and Re(mu).
 * @p sim holds the assignments that fly the trimmed orbit from its state (its speed0_m_s
 * and t_end_s are replaced here for the run, then put back). */
static int find_set(const char **sim, const char *prefix)
{
    int i = 0;
    while (sim[i] && strncmp(sim[i], prefix, strlen(prefix)) != 0) {
        i++;
    }
    return i;
}

static void check_multipliers(const lf_trim_result *t, const char **sim)
{
    enum { NPER = 120, PER_SAMPLES = 8, N1 = 10 };
    const double T = t->period_s, du = 1e-3;
    int ispeed = find_set(sim, "flight.speed0_m_s="), ntend = find_set(sim, "flight.t_end_s=");
    LF_CHECK(sim[ispeed] && sim[ntend]);
    if (!sim[ispeed] || !sim[ntend]) {
        return;
    }
    char speed[64], tend[64];
    const char *old_speed = sim[ispeed], *old_tend = sim[ntend];
    snprintf(speed, sizeof speed, "flight.speed0_m_s=%.17g", hypot(t->x0[0], t->x0[1]) + du);
    sim[ispeed] = speed;
    snprintf(tend, sizeof tend, "flight.t_end_s=%.17g", (NPER + 0.5) * T);
    sim[ntend] = tend;
    model(sim);
    sim[ispeed] = old_speed;
    sim[ntend] = old_tend;
    size_t cap = (NPER + 2) * PER_SAMPLES + 16;
    lf_flight_sample *smp = malloc(cap * sizeof *smp);
    lf_pipeline_opts o;
    lf_pipeline_opts_default(&o);
    o.samples = smp;
    o.samples_cap = cap;
    o.sample_dt_s = T / PER_SAMPLES;
    lf_pipeline_result r;
    lf_error err;
    LF_CHECK(smp && lf_pipeline_run(&g_m, &o, &r, &err) == LF_OK);
    /* the airspeed disturbance at the period ends */
    double sn[NPER + 1];
    int nfound = 0;
    for (int n = 0; n <= NPER; n++) {
        sn[n] = NAN;
        for (size_t k = 0; smp && k < r.nsamples; k++) {
            if (fabs(smp[k].t_s - n * T) < 0.25 * o.sample_dt_s) {
                sn[n] = smp[k].u_m_s - t->x0[0];
                nfound++;
            }
        }
    }
    free(smp);
    LF_CHECK(nfound == NPER + 1);
    /* least squares for (a, b) in s[n+2] = a s[n+1] + b s[n], n = N1 .. NPER-2 */
    double A11 = 0, A12 = 0, A22 = 0, r1 = 0, r2 = 0;
    for (int n = N1; n + 2 <= NPER; n++) {
        A11 += sn[n + 1] * sn[n + 1];
        A12 += sn[n + 1] * sn[n];
        A22 += sn[n] * sn[n];
        r1 += sn[n + 1] * sn[n + 2];
        r2 += sn[n] * sn[n + 2];
    }
    double det = A11 * A22 - A12 * A12;
    double a = (r1 * A22 - r2 * A12) / det, b = (A11 * r2 - A12 * r1) / det;
    double mod = sqrt(-b), re = 0.5 * a;
    /* the dominant pair of the trim */
    int imax = 0;
    for (int i = 1; i < t->nmult; i++) {
        if (hypot(t->mult_re[i], t->mult_im[i]) > hypot(t->mult_re[imax], t->mult_im[imax])) {
            imax = i;
        }
    }
    printf("Floquet: trim |mu| %.6f Re %.6f; decay of a %.0e m/s disturbance over %d periods "
           "(Prony): |mu| %.6f Re %.6f\n",
           t->max_abs_multiplier, t->mult_re[imax], du, NPER, mod, re);
    LF_CHECK_NEAR(mod, t->max_abs_multiplier, 1e-4);
    LF_CHECK_NEAR(re, t->mult_re[imax], 1e-4);
    /* stable means the disturbance dies out: its envelope over the last 25 periods (longer
     * than one oscillation of the dominant pair here) is below that over the first 25 */
    double first = 0, last = 0;
    for (int n = 0; n < 25; n++) {
        first = fmax(first, fabs(sn[N1 + n]));
        last = fmax(last, fabs(sn[NPER - n]));
    }
    LF_CHECK(t->stable == (last < first));
}

/* Trim at 5 Hz for a requested speed and climb rate, solving for frequency and
 * theta_a; Floquet; re-simulation by the flight simulator; a long simulation
 * at the trimmed parameters settles to the same cycle means. */
static void test_trim(void)
{
    const char *sets[] = {"flight.mass_kg=0.066",
                          "flight.pitch_inertia_kg_m2=1.2e-4",
                          "wing.frequency_hz=5",
                          "trim.condition=speed_climb",
                          "trim.unknowns=frequency_theta_a",
                          "trim.speed_m_s=10.5",
                          "trim.climb_rate_m_s=-1.3",
                          NULL};
    model(sets);
    lf_error err;
    static lf_trim_result t;
    LF_CHECK(lf_trim_run(&g_m, &t, &err) == LF_OK);
    LF_CHECK(t.found);
    LF_CHECK(t.residual < 1e-8);
    LF_CHECK_NEAR(t.mean_speed_m_s, 10.5, 1e-8);
    LF_CHECK_NEAR(t.mean_climb_m_s, -1.3, 1e-8);
    LF_CHECK(t.nmult == t.nstates && t.nmult >= 4);
    LF_CHECK(t.verify_drift < 1e-6);
    printf("trim: %s\n      mean alpha %.4f deg, |mu| max %.6f, drift over %d periods %.2e\n",
           t.reason, t.mean_alpha_rad * 180 / PI, t.max_abs_multiplier, g_m.trim.verify_periods,
           t.verify_drift);
    /* the flight simulator from the trimmed state, 20 periods */
    char s1[64], s2[64], s3[64], s4[64], s5[64], s6[64];
    double u = t.x0[0], w = t.x0[1], q = t.x0[2], th = t.x0[3];
    snprintf(s1, sizeof s1, "wing.frequency_hz=%.17g", t.frequency_hz);
    snprintf(s2, sizeof s2, "wing.theta_a_rad=%.17g", t.theta_a_rad);
    snprintf(s3, sizeof s3, "flight.speed0_m_s=%.17g", hypot(u, w));
    snprintf(s4, sizeof s4, "flight.pitch0_rad=%.17g", th);
    snprintf(s5, sizeof s5, "flight.path0_rad=%.17g", th - atan2(w, u));
    snprintf(s6, sizeof s6, "flight.q0_rad_s=%.17g", q);
    char s7[64];
    snprintf(s7, sizeof s7, "flight.t_end_s=%.17g", 20.0 / t.frequency_hz);
    const char *sim[] = {"flight.mass_kg=0.066",
                         "flight.pitch_inertia_kg_m2=1.2e-4",
                         "flight.start=given",
                         "flight.z0_m=500",
                         "flight.rtol=1e-11",
                         "flight.atol=1e-13",
                         s1,
                         s2,
                         s3,
                         s4,
                         s5,
                         s6,
                         s7,
                         NULL};
    model(sim);
    lf_pipeline_result r;
    LF_CHECK(lf_pipeline_run(&g_m, NULL, &r, &err) == LF_OK);
    double d = fmax(fmax(fabs(r.flight.final[2] - u), fabs(r.flight.final[3] - w)),
                    fmax(fabs(r.flight.final[5] - q), fabs(r.flight.final[4] - th)));
    LF_CHECK(d < 1e-6);
    printf("trim re-simulated by the flight simulator for 20 periods: state returns to %.2e\n", d);
    check_multipliers(&t, sim);
    /* a long simulation from a disturbed state at the trimmed parameters settles to the orbit */
    const char *lng[] = {"flight.mass_kg=0.066",
                         "flight.pitch_inertia_kg_m2=1.2e-4",
                         "flight.start=given",
                         "flight.z0_m=500",
                         "flight.speed0_m_s=10.2",
                         "flight.t_end_s=90",
                         "flight.steady_tol_m_s=1e-4",
                         "flight.steady_cycles=10",
                         s1,
                         s2,
                         NULL};
    model(lng);
    LF_CHECK(lf_pipeline_run(&g_m, NULL, &r, &err) == LF_OK);
    LF_CHECK(r.flight.steady.reached);
    LF_CHECK_NEAR(r.flight.steady.speed_m_s, 10.5, 2e-4);
    LF_CHECK_NEAR(r.flight.steady.climb_rate_m_s, -1.3, 2e-4);
    printf("long simulation at the trimmed parameters: %s\n", r.flight.reason);
}

/* Level flight at a given speed (two unknowns: frequency and theta_a) for a
 * vehicle light enough to fly level with this wing. */
static void test_trim_level(void)
{
    const char *sets[] = {"flight.mass_kg=0.015",    "flight.pitch_inertia_kg_m2=3e-5",
                          "wing.frequency_hz=8",     "wing.amplitude_deg=35",
                          "flight.body_cda_m2=1e-4", "trim.condition=level",
                          "trim.speed_m_s=8",        NULL};
    model(sets);
    lf_error err;
    static lf_trim_result t;
    LF_CHECK(lf_trim_run(&g_m, &t, &err) == LF_OK);
    LF_CHECK(t.found && t.residual < 1e-8);
    LF_CHECK_NEAR(t.mean_climb_m_s, 0.0, 1e-8);
    LF_CHECK_NEAR(t.mean_speed_m_s, 8.0, 1e-8);
    LF_CHECK(t.verify_drift < 1e-6);
    printf("trim, level: %s\n", t.reason);
}

/* A trim that cannot be reached says so and why. */
static void test_trim_failure(void)
{
    const char *sets[] = {"flight.mass_kg=0.066",  "flight.pitch_inertia_kg_m2=1.2e-4",
                          "wing.frequency_hz=5",   "trim.condition=level",
                          "trim.speed_m_s=9",      "trim.max_iter=4",
                          "trim.settle_periods=5", NULL};
    model(sets);
    lf_error err;
    static lf_trim_result t;
    lf_status s = lf_trim_run(&g_m, &t, &err);
    LF_CHECK(s == LF_EMODEL);
    LF_CHECK(!t.found);
    LF_CHECK(strlen(t.reason) > 20);
    LF_CHECK(strstr(err.msg, "trim not found") != NULL);
    printf("trim failure: %s\n", t.reason);
}

/* Bad input: clear errors naming the quantity. */
static void test_bad_input(void)
{
    lf_error err;
    lf_pipeline_result r;
    const char *a[] = {"flight.start=given", "flight.z0_m=0.01", "flight.ground_z_m=0.05", NULL};
    model(a);
    LF_CHECK(lf_pipeline_run(&g_m, NULL, &r, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "z0_m") != NULL);
    const char *b[] = {"trim.condition=level", "trim.unknowns=frequency", NULL};
    model(b);
    static lf_trim_result t;
    LF_CHECK(lf_trim_run(&g_m, &t, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "unknowns") != NULL);
    const char *c[] = {"mst.dynamic_stall=off", "flight.start=ground", NULL};
    model(c);
    LF_CHECK(lf_pipeline_run(&g_m, NULL, &r, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "dynamic_stall") != NULL);
    const char *d[] = {"flight.mass_kg=0.05", NULL};
    model(d);
    LF_CHECK(lf_pipeline_run(&g_m, NULL, &r, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "pitch_inertia_kg_m2") != NULL);
    LF_CHECK(lf_config_set(&g_cfg, "flight.t_end_s=-1", &err) != LF_OK);
    printf("bad input: %s\n", err.msg);
}

/* The struct fields set in code (not through the parser) are range-checked against their
 * parameter table rows, by lf_flight_validate, lf_pipeline_run and lf_trim_run alike: each
 * bad value gives LF_EINVAL naming the key, the value and the allowed range, and none hangs. */
typedef struct bad_field {
    const char *key;  /* expected in the message */
    const char *want; /* another expected fragment (the allowed range), or NULL */
    void (*set)(lf_model *m);
} bad_field;

/* one setter per bad value */
#define BAD_FIELD(name, ...)                                                                       \
    static void bf_##name(lf_model *m)                                                             \
    {                                                                                              \
        __VA_ARGS__;                                                                               \
    }
BAD_FIELD(t_end_nan, m->flight.t_end_s = NAN)
BAD_FIELD(t_end_neg, m->flight.t_end_s = -1)
BAD_FIELD(t_end_huge, m->flight.t_end_s = 1e300)
BAD_FIELD(mass_nan, m->flight.mass_kg = NAN)
BAD_FIELD(mass_neg, m->flight.mass_kg = -1)
BAD_FIELD(inertia, m->flight.pitch_inertia_kg_m2 = -1)
BAD_FIELD(start, m->flight.start = 9)
BAD_FIELD(aero, m->flight.aero = 9)
BAD_FIELD(touchdown, m->flight.touchdown = 9)
BAD_FIELD(rotation, m->flight.liftoff_rotation = 9)
BAD_FIELD(steady0, m->flight.steady_cycles = 0)
BAD_FIELD(steady_neg, m->flight.steady_cycles = -5)
BAD_FIELD(max_step, m->flight.max_step_s = -1)
BAD_FIELD(restitution, m->flight.restitution = 5)
BAD_FIELD(nlscoef, m->flight.nonlin_conv_coef = 0)
BAD_FIELD(out_dt0, m->flight.output_dt_s = 0)
BAD_FIELD(out_dt_tiny, m->flight.output_dt_s = 1e-300)
BAD_FIELD(tail_area, m->tail.area_m2 = NAN)
BAD_FIELD(tail_on, m->tail.enabled = 2)
BAD_FIELD(schedule, m->drive.schedule = 9)
BAD_FIELD(drive_start, m->drive.start = 9)
BAD_FIELD(theta_mode, m->drive.theta_a_mode = 9)
BAD_FIELD(ramp, m->drive.ramp_time_s = 0)
BAD_FIELD(condition, m->trim.condition = 9)
BAD_FIELD(unknowns, m->trim.unknowns = -1)
BAD_FIELD(tol, m->trim.tol = NAN)
BAD_FIELD(settle, m->trim.settle_periods = 2000000000)
BAD_FIELD(run_hz, m->run.case2_hz = NAN)
/* the drive still counts flap cycles: this one hung */
BAD_FIELD(ballistic_hz, m->flight.aero = 0; m->wing.frequency_hz = 1e300)
#undef BAD_FIELD

static void test_api_ranges(void)
{
    static const bad_field bf[] = {
        {"[flight] t_end_s = nan", "(allowed: (0, 3600] s)", bf_t_end_nan},
        {"[flight] t_end_s = -1", "(0, 3600] s", bf_t_end_neg},
        {"[flight] t_end_s = 1e+300", "(0, 3600] s", bf_t_end_huge},
        {"[flight] mass_kg = nan", "[0, 100] kg", bf_mass_nan},
        {"[flight] mass_kg = -1", "[0, 100] kg", bf_mass_neg},
        {"[flight] pitch_inertia_kg_m2 = -1", "[0, 1e+12] kg*m^2", bf_inertia},
        {"[flight] start = 9", "leap (0), given (1), ground (2)", bf_start},
        {"[flight] aero = 9", "not a boolean", bf_aero},
        {"[flight] touchdown = 9", "stop (0), continue (1)", bf_touchdown},
        {"[flight] liftoff_rotation = 9", "leap (0), none (1)", bf_rotation},
        {"[flight] steady_cycles = 0", "(allowed: [2, 1000])", bf_steady0},
        {"[flight] steady_cycles = -5", "[2, 1000]", bf_steady_neg},
        {"[flight] max_step_s = -1", "[0, 10] s", bf_max_step},
        {"[flight] restitution = 5", "[0, 1] 1", bf_restitution},
        {"[flight] nonlin_conv_coef = 0", "[0.001, 10]", bf_nlscoef},
        {"[flight] output_dt_s = 0", "(allowed: (0, 10] s)", bf_out_dt0},
        {"[flight] output_dt_s = 1e-300", "at most 1e+07 samples", bf_out_dt_tiny},
        {"[tail] area_m2 = nan", "(0, 1] m^2", bf_tail_area},
        {"[tail] enabled = 2", "not a boolean", bf_tail_on},
        {"[drive] schedule = 9", "off (0), constant (1), ramp (2)", bf_schedule},
        {"[drive] start = 9", "liftoff (0), stance (1)", bf_drive_start},
        {"[drive] theta_a_mode = 9", "body (0), hold (1)", bf_theta_mode},
        {"[drive] ramp_time_s = 0", "(0, 100] s", bf_ramp},
        {"[trim] condition = 9", "level (0), climb (1)", bf_condition},
        {"[trim] unknowns = -1", "frequency (0)", bf_unknowns},
        {"[trim] tol = nan", "(0, 0.01]", bf_tol},
        {"[trim] settle_periods = 2000000000", "[0, 100000]", bf_settle},
        {"[run] case2_hz = nan", "(0, 100] Hz", bf_run_hz},
        {"[wing] frequency_hz = 1e+300", "(0, 1000] Hz", bf_ballistic_hz},
    };
    lf_error err;
    lf_pipeline_result r;
    static lf_trim_result t;
    for (size_t i = 0; i < sizeof bf / sizeof bf[0]; i++) {
        model(NULL);
        bf[i].set(&g_m);
        lf_error_clear(&err);
        LF_CHECK(lf_flight_validate(&g_m, &err) == LF_EINVAL);
        int ok = strstr(err.msg, bf[i].key) != NULL && strstr(err.msg, bf[i].want) != NULL;
        if (!ok) {
            fprintf(stderr, "case %zu: '%s' lacks '%s' / '%s'\n", i, err.msg, bf[i].key,
                    bf[i].want);
        }
        LF_CHECK(ok);
        /* the runs check the same before they start (none of these may hang) */
        LF_CHECK(lf_pipeline_run(&g_m, NULL, &r, &err) == LF_EINVAL);
        LF_CHECK(strstr(err.msg, bf[i].key) != NULL);
        /* the trim writes no time series and needs the aerodynamics */
        if (strstr(bf[i].key, "output_dt_s") == NULL && g_m.flight.aero) {
            LF_CHECK(lf_trim_run(&g_m, &t, &err) == LF_EINVAL && !t.found);
            LF_CHECK(strstr(err.msg, bf[i].key) != NULL);
        }
    }
    printf("api ranges: %s\n", err.msg);
    /* the options' sample spacing: 0 is output_dt_s; NaN, negative, or too many samples */
    model(NULL);
    lf_pipeline_opts o;
    lf_pipeline_opts_default(&o);
    const double dts[] = {NAN, -1, 1e-300, INFINITY};
    const char *want[] = {"sample_dt_s = nan", "sample_dt_s = -1", "samples", "sample_dt_s = inf"};
    for (int i = 0; i < 4; i++) {
        o.sample_dt_s = dts[i];
        LF_CHECK(lf_pipeline_run(&g_m, &o, &r, &err) == LF_EINVAL);
        LF_CHECK(strstr(err.msg, "sample_dt_s") != NULL && strstr(err.msg, want[i]) != NULL);
    }
    printf("api ranges: %s\n", err.msg);
    /* a trim orbit of absurd length is refused before it starts */
    static lf_trim_result ft;
    memset(&ft, 0, sizeof ft);
    ft.found = 1;
    ft.period_s = 0.2;
    ft.nstates = 4;
    size_t n = 1;
    LF_CHECK(lf_trim_orbit(&g_m, &ft, 2000000000, NULL, 0, &n, &err) == LF_EINVAL && n == 0);
    LF_CHECK(strstr(err.msg, "periods = 2000000000") != NULL);
    ft.period_s = NAN;
    LF_CHECK(lf_trim_orbit(&g_m, &ft, 2, NULL, 0, &n, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "period_s = nan") != NULL);
    /* a paper case's inputs have the ranges of their [run] keys */
    lf_paper_case pc[LF_PAPER_NCASES];
    lf_paper_cases(&g_m.run, pc);
    static lf_model cm;
    lf_leap_sizing sz;
    const double bad[3] = {NAN, -1, 1e300};
    for (int k = 0; k < 3; k++) {
        lf_paper_case p = pc[LF_PAPER_CASE2];
        if (k == 0) {
            p.frequency_hz = bad[0];
        } else if (k == 1) {
            p.liftoff_m_s = bad[1];
        } else {
            p.theta_a_rad = bad[2];
        }
        sz.found = 1;
        LF_CHECK(lf_paper_case_model(&g_m, &p, &cm, &sz, &err) == LF_EINVAL && !sz.found);
        LF_CHECK(strstr(err.msg, "paper case case2: ") != NULL);
    }
    LF_CHECK(strstr(err.msg, "theta_a_rad = 1e+300: out of range (allowed: [-0.7, 0.7] rad)"));
    printf("api ranges: %s\n", err.msg);
}

/* Leap -> flight: the flight starts from the lift-off state; hand-over series. */
static void test_pipeline_handover(void)
{
    const char *sets[] = {"flight.t_end_s=3", NULL};
    model(sets);
    lf_error err;
    static lf_flight_sample smp[20000];
    lf_pipeline_opts o;
    lf_pipeline_opts_default(&o);
    o.samples = smp;
    o.samples_cap = 20000;
    lf_pipeline_result r;
    LF_CHECK(lf_pipeline_run(&g_m, &o, &r, &err) == LF_OK);
    LF_CHECK(r.leap_run && r.lifted_off);
    /* the leap alone (no aerodynamics) for the lift-off comparison */
    lf_leap_opts lo;
    lf_leap_opts_default(&lo);
    lo.stance_only = 1;
    lf_leap_result lr;
    LF_CHECK(lf_leap_run(&g_m.leg, &g_m.body, &g_m.spring, &g_m.leap, &lo, &lr, &err) == LF_OK);
    LF_CHECK(r.nsamples > 2 && r.nsamples <= 20000);
    size_t k = 0;
    int monotonic = 1, stance_legs = 1;
    while (k < r.nsamples && smp[k].phase == LF_PHASE_STANCE) {
        if (smp[k].leg_fz_N < -1e-9 || (k > 0 && smp[k].t_s < smp[k - 1].t_s)) {
            fprintf(stderr, "stance sample %zu: t = %.9g s, leg force %.6g N (previous t %.9g)\n",
                    k, smp[k].t_s, smp[k].leg_fz_N, k > 0 ? smp[k - 1].t_s : 0.0);
        }
        stance_legs = stance_legs && smp[k].leg_fz_N >= -1e-9; /* zero at lift-off */
        if (k > 0) {
            monotonic = monotonic && smp[k].t_s >= smp[k - 1].t_s;
        }
        k++;
    }
    LF_CHECK(k > 2 && k < r.nsamples);
    LF_CHECK(stance_legs && monotonic);
    /* first flight sample = lift-off state */
    const lf_flight_sample *f0 = &smp[k];
    LF_CHECK_NEAR(f0->t_s, r.liftoff_time_s, 1e-12);
    LF_CHECK_NEAR(hypot(f0->vx_m_s, f0->vz_m_s), r.liftoff_speed_m_s, 1e-9);
    LF_CHECK_NEAR(f0->leg_fz_N, 0.0, 0.0);
    LF_CHECK(f0->phase == LF_PHASE_AIR);
    LF_CHECK(r.flight.reason[0] != '\0');
    LF_CHECK(strstr(r.flight.reason, "t = ") != NULL);
    /* the held wings changed the stance only a little: compare with the bare leap */
    LF_CHECK_REL(r.liftoff_speed_m_s, lr.liftoff_speed_m_s, 0.05);
    printf("pipeline: lift-off at %.4f s, %.3f m/s (bare leap %.3f m/s), %zu stance + %zu flight "
           "samples; %s: %s\n",
           r.liftoff_time_s, r.liftoff_speed_m_s, lr.liftoff_speed_m_s, k, r.nsamples - k,
           lf_flight_outcome_name(r.flight.outcome), r.flight.reason);
    /* ballistic: aero off, the flight ends in a crash located at the analytic instant */
    const char *bal[] = {"flight.aero=off", "flight.t_end_s=5", "flight.rtol=1e-11",
                         "flight.atol=1e-13", NULL};
    model(bal);
    LF_CHECK(lf_pipeline_run(&g_m, NULL, &r, &err) == LF_OK);
    LF_CHECK(r.flight.outcome == LF_OUT_CRASH);
    double vz = r.liftoff_speed_m_s * sin(r.liftoff_angle_rad);
    double h = r.liftoff_z_m - fmin(g_m.flight.ground_z_m, r.liftoff_z_m);
    double t_hit = r.liftoff_time_s + (vz + sqrt(vz * vz + 2 * LF_G0 * h)) / LF_G0;
    LF_CHECK_NEAR(r.flight.event_time_s, t_hit, 1e-8);
    printf("ballistic: %s (analytic touchdown %.6f s)\n", r.flight.reason, t_hit);
}

/* The wings flapping in the stance: their force enters the leap through the
 * hook (stance samples show the drive and an aerodynamic force), and a light
 * vehicle reports the instant from which the wings carry its weight. */
static void test_stance_flapping_and_carry(void)
{
    const char *sets[] = {"drive.start=stance", "wing.frequency_hz=15", "flight.t_end_s=0.5",
                          "flight.liftoff_rotation=none", NULL};
    model(sets);
    lf_error err;
    static lf_flight_sample smp[20000];
    lf_pipeline_opts o;
    lf_pipeline_opts_default(&o);
    o.samples = smp;
    o.samples_cap = 20000;
    lf_pipeline_result r;
    LF_CHECK(lf_pipeline_run(&g_m, &o, &r, &err) == LF_OK);
    int flapping = 0;
    double fz_max = 0.0;
    for (size_t k = 0; k < r.nsamples && smp[k].phase == LF_PHASE_STANCE; k++) {
        flapping += smp[k].frequency_hz > 0;
        fz_max = fmax(fz_max, fabs(smp[k].aero_fz_N));
    }
    LF_CHECK(flapping > 10);
    LF_CHECK(fz_max > 0.0);
    LF_CHECK(fabs(r.peak_aero_fz_N) > 0.0 || fz_max > 0.0);
    const char *held[] = {"drive.start=liftoff", "wing.frequency_hz=15", "flight.t_end_s=0.5",
                          "flight.liftoff_rotation=none", NULL};
    model(held);
    lf_pipeline_result rh;
    LF_CHECK(lf_pipeline_run(&g_m, NULL, &rh, &err) == LF_OK);
    LF_CHECK(r.liftoff_speed_m_s != rh.liftoff_speed_m_s);
    printf("stance flapping: lift-off %.6f m/s (wings held in the stance: %.6f m/s), largest "
           "vertical aero force in the stance %.4f N\n",
           r.liftoff_speed_m_s, rh.liftoff_speed_m_s, fz_max);
    /* a 20 g vehicle at 10 m/s: the wings carry its weight, and we say from when */
    const char *light[] = {"flight.start=given",
                           "flight.mass_kg=0.02",
                           "flight.pitch_inertia_kg_m2=4e-5",
                           "flight.z0_m=100",
                           "flight.speed0_m_s=10",
                           "wing.frequency_hz=5",
                           "flight.t_end_s=3",
                           NULL};
    model(light);
    LF_CHECK(lf_pipeline_run(&g_m, NULL, &r, &err) == LF_OK);
    LF_CHECK(r.flight.carry_time_s >= 0.0 && r.flight.carry_time_s <= 3.0);
    LF_CHECK(r.flight.max_carry_fraction >= 1.0);
    printf("carry: a 20 g vehicle: the wings carry the weight from t = %.3f s (largest cycle-mean "
           "share %.3f)\n",
           r.flight.carry_time_s, r.flight.max_carry_fraction);
}

/* theta_a as the strips see it: body mode = wing incidence + the hinge's angle
 * of attack; hold mode = the wing's theta_a whatever the attitude. */
static void test_theta_a_modes(void)
{
    static lf_flight_sample smp[4000];
    for (int hold = 0; hold < 2; hold++) {
        const char *sets[] = {"flight.start=given",
                              "flight.mass_kg=0.066",
                              "flight.pitch_inertia_kg_m2=1.2e-4",
                              "flight.z0_m=100",
                              "flight.speed0_m_s=9",
                              "flight.pitch0_deg=10",
                              "wing.frequency_hz=5",
                              "flight.t_end_s=1",
                              hold ? "drive.theta_a_mode=hold" : "drive.theta_a_mode=body",
                              NULL};
        model(sets);
        lf_error err;
        lf_pipeline_opts o;
        lf_pipeline_opts_default(&o);
        o.samples = smp;
        o.samples_cap = 4000;
        lf_pipeline_result r;
        LF_CHECK(lf_pipeline_run(&g_m, &o, &r, &err) == LF_OK);
        double dmax = 0.0, amax = 0.0;
        const double xh = g_m.flight.hinge_x_m, zh = g_m.flight.hinge_z_m;
        for (size_t k = 0; k < r.nsamples; k++) {
            const lf_flight_sample *q = &smp[k];
            double ah = atan2(q->w_m_s - q->q_rad_s * xh, q->u_m_s + q->q_rad_s * zh);
            double want = g_m.wing.theta_a_rad + (hold ? 0.0 : ah);
            dmax = fmax(dmax, fabs(q->theta_a_rad - want));
            amax = fmax(amax, fabs(ah));
        }
        LF_CHECK(r.nsamples > 100);
        LF_CHECK(dmax < 1e-12);
        LF_CHECK(amax > 0.02); /* the attitude did move */
        printf("theta_a %s: the strips' theta_a matches to %.1e (hinge angle of attack up to "
               "%.2f deg)\n",
               hold ? "hold" : "body", dmax, amax * 180 / PI);
    }
}

/* Thread safety: pipelines run in parallel threads give the bytes of serial runs. */
static void test_threads(void)
{
    enum { N = 4 };
    static lf_model ms[N];
    static lf_pipeline_result ser[N], par[N];
    const double hz[N] = {1, 5, 9, 15};
    for (int i = 0; i < N; i++) {
        const char *sets[] = {"flight.t_end_s=1.5", "flight.liftoff_rotation=none", NULL};
        model(sets);
        ms[i] = g_m;
        ms[i].wing.frequency_hz = hz[i];
        lf_error err;
        LF_CHECK(lf_pipeline_run(&ms[i], NULL, &ser[i], &err) == LF_OK);
    }
    int threads = 1;
#pragma omp parallel for schedule(static, 1)
    for (int i = 0; i < N; i++) {
        lf_error err;
        lf_pipeline_run(&ms[i], NULL, &par[i], &err);
#ifdef _OPENMP
#pragma omp critical
        threads = omp_get_num_threads() > threads ? omp_get_num_threads() : threads;
#endif
    }
    for (int i = 0; i < N; i++) {
        LF_CHECK(memcmp(&ser[i].flight, &par[i].flight, sizeof ser[i].flight) == 0);
        LF_CHECK(ser[i].liftoff_speed_m_s == par[i].liftoff_speed_m_s);
    }
    printf("threads: %d pipelines in %d threads equal the serial runs byte for byte\n", N, threads);
}

int main(void)
{
    LF_RUN(test_bad_input);
    LF_RUN(test_api_ranges);
    LF_RUN(test_glide_equilibrium);
    LF_RUN(test_energy_balance);
    LF_RUN(test_tolerance_convergence);
    LF_RUN(test_trim);
    LF_RUN(test_trim_level);
    LF_RUN(test_trim_failure);
    LF_RUN(test_pipeline_handover);
    LF_RUN(test_stance_flapping_and_carry);
    LF_RUN(test_theta_a_modes);
    LF_RUN(test_threads);
    LF_TEST_MAIN_END();
}
