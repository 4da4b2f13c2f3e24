/* SPDX-License-Identifier: MIT */
/* Flight control (docs/control.md): the DARE against the sampled-data LQR numbers of spec
 * trim-control-optim 5.1 and its own residual; the period map against the trim's Floquet
 * multipliers; the closed-loop multipliers of the designed loop from the nonlinear
 * closed-loop simulation; controlled flights: the orbit held after a disturbance, the energy
 * balance with the motor's power limit active, the actuator limits never exceeded, sensor
 * noise reproducible by its seed, bad input. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "leapflap/control.h"
#include "leapflap/flight.h"
#include "leapflap/model.h"
#include "lf_test.h"
#include "numeric/linalg.h"

static lf_model g_m;
static lf_config g_cfg;

/* examples/controlled.ini with assignments "section.key=value". */
static void model(const char *const *sets)
{
    lf_error err;
    lf_model_init(&g_m, &g_cfg, &err);
    if (lf_config_load_file(&g_cfg, LF_SOURCE_DIR "/examples/controlled.ini", &err) != LF_OK) {
        fprintf(stderr, "controlled.ini: %s\n", err.msg);
        exit(2);
    }
    for (int i = 0; sets && sets[i]; i++) {
        if (lf_config_set(&g_cfg, sets[i], &err) != LF_OK) {
            fprintf(stderr, "set %s: %s\n", sets[i], err.msg);
            exit(2);
        }
    }
}

static void mat_mul(int n, int k, int m, const double *A, const double *B, double *C)
{
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < m; j++) {
            double s = 0.0;
            for (int l = 0; l < k; l++) {
                s += A[i * k + l] * B[l * m + j];
            }
            C[i * m + j] = s;
        }
    }
}

/* Moduli of eig(A - B K), 2 states, 1 input, descending. */
static void cl_moduli(const double *A, const double *B, const double *K, double *mu)
{
    double C[4];
    for (int i = 0; i < 2; i++) {
        for (int j = 0; j < 2; j++) {
            C[i * 2 + j] = A[i * 2 + j] - B[i] * K[j];
        }
    }
    double re[2], im[2];
    lf_error err;
    LF_CHECK(lfi_num_eig_nonsym(2, C, re, im, &err) == LF_OK);
    mu[0] = hypot(re[0], im[0]);
    mu[1] = hypot(re[1], im[1]);
    if (mu[1] > mu[0]) {
        double t = mu[0];
        mu[0] = mu[1];
        mu[1] = t;
    }
}

/* |P - (Q + A'PA - A'PB (R + B'PB)^-1 B'PA)| for one input, computed here. */
static double dare_residual(int n, const double *A, const double *B, const double *Q, double R,
                            const double *P)
{
    double At[16], PA[16], AtPA[16], PB[4], AtPB[4], s = R;
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++) {
            At[i * n + j] = A[j * n + i];
        }
    }
    mat_mul(n, n, n, P, A, PA);
    mat_mul(n, n, n, At, PA, AtPA);
    mat_mul(n, n, 1, P, B, PB);
    mat_mul(n, n, 1, At, PB, AtPB);
    for (int i = 0; i < n; i++) {
        s += B[i] * PB[i];
    }
    double r = 0.0;
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++) {
            double rhs = Q[i * n + j] + AtPA[i * n + j] - AtPB[i] * AtPB[j] / s;
            r = fmax(r, fabs(P[i * n + j] - rhs));
        }
    }
    return r;
}

/* Spec 5.1: x'' = a x + b x' + u sampled with a zero-order hold at T = 0.2 s, Q_d = Q T,
 * R_d = R T (the spec's SciPy/GSL numbers, 10 digits). */
static void test_dare_sampled(void)
{
    const double T = 0.2;
    const double Q[4] = {T, 0, 0, T}, R = T;
    lf_error err;
    /* unstable plant a = 4, b = -1 */
    const double A[4] = {1.0759136944, 0.1861386555, 0.7445546219, 0.8897750389};
    const double B[2] = {0.0189784236, 0.1861386555};
    double P[4], K[2], mu[2];
    int it = 0;
    LF_CHECK(lf_dare(2, 1, A, B, Q, &R, 1e-14, 10000, P, K, &it, &err) == LF_OK);
    LF_CHECK_NEAR(K[0], 6.9734456241, 2e-8);
    LF_CHECK_NEAR(K[1], 2.7763186455, 2e-8);
    cl_moduli(A, B, K, mu);
    LF_CHECK_NEAR(mu[0], 0.7450485, 1e-6);
    LF_CHECK_NEAR(mu[1], 0.5715150, 1e-6);
    LF_CHECK(dare_residual(2, A, B, Q, R, P) < 1e-12);
    LF_CHECK(P[0] > 0 && P[0] * P[3] - P[1] * P[2] > 0); /* positive definite */
    LF_CHECK_NEAR(P[1], P[2], 0.0);
    printf("DARE a=4 b=-1 T=0.2: K = [%.10f, %.10f] (spec 6.9734456241, 2.7763186455), "
           "|mu| %.7f %.7f, %d Riccati iterations (spec: 61)\n",
           K[0], K[1], mu[0], mu[1], it);

    /* double integrator */
    const double A2[4] = {1, T, 0, 1}, B2[2] = {0.5 * T * T, T};
    LF_CHECK(lf_dare(2, 1, A2, B2, Q, &R, 1e-14, 10000, P, K, &it, &err) == LF_OK);
    LF_CHECK_NEAR(K[0], 0.8412068059, 2e-9);
    LF_CHECK_NEAR(K[1], 1.5459762294, 2e-9);
    LF_CHECK(dare_residual(2, A2, B2, Q, R, P) < 1e-12);
    printf("DARE double integrator: K = [%.10f, %.10f] (spec 0.8412068059, 1.5459762294), %d "
           "iterations (spec: 95)\n",
           K[0], K[1], it);

    /* invariance under an orthogonal change of state x' = S x: K' = K S' */
    double c = cos(0.7), s = sin(0.7);
    const double S[4] = {c, -s, s, c}, St[4] = {c, s, -s, c};
    double SA[4], As[4], Bs[2], SQ[4], Qs[4], Ps[4], Ks[2], KSt[2];
    mat_mul(2, 2, 2, S, A, SA);
    mat_mul(2, 2, 2, SA, St, As);
    mat_mul(2, 2, 1, S, B, Bs);
    mat_mul(2, 2, 2, S, Q, SQ);
    mat_mul(2, 2, 2, SQ, St, Qs);
    LF_CHECK(lf_dare(2, 1, A, B, Q, &R, 1e-14, 10000, P, K, &it, &err) == LF_OK);
    LF_CHECK(lf_dare(2, 1, As, Bs, Qs, &R, 1e-14, 10000, Ps, Ks, &it, &err) == LF_OK);
    mat_mul(1, 2, 2, K, St, KSt);
    LF_CHECK_NEAR(Ks[0], KSt[0], 1e-9);
    LF_CHECK_NEAR(Ks[1], KSt[1], 1e-9);

    /* not stabilisable: an unstable mode the input cannot reach */
    const double A3[4] = {1.2, 0, 0, 0.5}, B3[2] = {0, 1};
    LF_CHECK(lf_dare(2, 1, A3, B3, Q, &R, 1e-14, 2000, P, K, &it, &err) == LF_EMODEL);
    LF_CHECK(strstr(err.msg, "DARE") != NULL);
}

/* The designed loop on the trimmed orbit of examples/controlled.ini. */
static void test_design_and_floquet(void)
{
    model(NULL);
    lf_error err;
    static lf_control_design d;
    lf_status s = lf_control_design_run(&g_m, &d, &err);
    LF_CHECK(s == LF_OK);
    if (s != LF_OK) {
        fprintf(stderr, "design: %s\n", err.msg);
        return;
    }
    /* the period map's plant multipliers (u, w, q, pitch, height, actuators; the separation
     * states left to settle within the period) against the trim's own monodromy matrix
     * (central differences with the separation states, trim.c): the phugoid pair */
    LF_CHECK_NEAR(d.open_mult_abs[0], 1.0, 1e-5); /* height: neutral (FD noise ~1e-6) */
    LF_CHECK_NEAR(d.open_mult_abs[1], d.trim_max_abs_multiplier, 2e-4);
    double mu[LF_CTRL_MAX_CL];
    int n = 0;
    s = lf_control_floquet(&g_m, &d, mu, &n, &err);
    LF_CHECK(s == LF_OK);
    if (s != LF_OK) {
        fprintf(stderr, "floquet: %s\n", err.msg);
        return;
    }
    LF_CHECK(n == 7 + 12 + 2);
    /* stable with the loop closed, and the nonlinear closed loop agrees with the design
     * model's eig(Phi - Gamma K) for the slow modes (spec 2.6: within 1e-3) */
    LF_CHECK(mu[0] < 1.0);
    LF_CHECK_NEAR(mu[0], d.design_mult_abs[0], 1e-3);
    LF_CHECK_NEAR(mu[2], d.design_mult_abs[2], 1e-3);
    printf("trim %.4f Hz, elevator %.3f deg; open loop |mu| %.5f (trim.c %.5f), height 1; "
           "design |mu| %.5f %.5f %.5f; closed loop (nonlinear) |mu| %.5f %.5f %.5f; %d "
           "Riccati iterations\n",
           d.frequency_hz, d.elevator_trim_rad * 57.29577951308232, d.open_mult_abs[1],
           d.trim_max_abs_multiplier, d.design_mult_abs[0], d.design_mult_abs[2],
           d.design_mult_abs[3], mu[0], mu[2], mu[3], d.riccati_iterations);

    /* robustness (spec 2.6 (i)): still stable with the loop gains halved and doubled; with
     * no feedback the height and the integrators are neutral (|mu| = 1) */
    static lf_control_design ds;
    const double scale[3] = {0.5, 2.0, 0.0};
    double mus[3];
    for (int k = 0; k < 3; k++) {
        ds = d;
        for (int i = 0; i < LF_CTRL_NU * LF_CTRL_NX; i++) {
            ds.K[i] *= scale[k];
        }
        mus[k] = NAN;
        if (lf_control_floquet(&g_m, &ds, mu, &n, &err) == LF_OK) {
            mus[k] = mu[0];
        }
    }
    LF_CHECK(mus[0] < 1.0);
    LF_CHECK(mus[1] < 1.0);
    LF_CHECK_NEAR(mus[2], 1.0, 1e-5);
    printf("closed loop with K x 0.5: |mu| %.5f; K x 2: %.5f; K x 0: %.6f\n", mus[0], mus[1],
           mus[2]);

    /* manual gains: exactly the named gains in K */
    const char *const man[] = {"control.gains=manual", "control.k_elevator_pitch=0.5",
                               "control.k_elevator_rate=0.01", "control.k_frequency_height=0.2",
                               NULL};
    model(man);
    static lf_control_design dm;
    LF_CHECK(lf_control_design_run(&g_m, &dm, &err) == LF_OK);
    LF_CHECK_NEAR(dm.K[0 * LF_CTRL_NX + 3], 0.5, 0.0);
    LF_CHECK_NEAR(dm.K[0 * LF_CTRL_NX + 2], 0.01, 0.0);
    LF_CHECK_NEAR(dm.K[1 * LF_CTRL_NX + 4], 0.2, 0.0);
    LF_CHECK_NEAR(dm.K[1 * LF_CTRL_NX + 0], 0.0, 0.0);
    LF_CHECK(dm.riccati_iterations == 0);
}

static size_t g_cap;
static lf_flight_sample *g_smp;

static lf_status fly(lf_pipeline_result *r, lf_error *err)
{
    g_cap = (size_t)(g_m.flight.t_end_s / g_m.flight.output_dt_s) + 64;
    free(g_smp);
    g_smp = calloc(g_cap, sizeof *g_smp);
    lf_pipeline_opts o;
    lf_pipeline_opts_default(&o);
    o.samples = g_smp;
    o.samples_cap = g_cap;
    return lf_pipeline_run(&g_m, &o, r, err);
}

/* Every sample within the actuator limits; returns 1 if so. */
static int within_limits(const lf_control_def *cd, const lf_flight_sample *s, size_t n)
{
    const double e = 1e-9;
    for (size_t i = 0; i < n; i++) {
        if (s[i].elevator_rad < cd->elevator_min_rad - e ||
            s[i].elevator_rad > cd->elevator_max_rad + e ||
            fabs(s[i].elevator_rate_rad_s) > cd->elevator_rate_rad_s + e ||
            s[i].frequency_hz > cd->frequency_max_hz + e || s[i].frequency_hz < 0 ||
            fabs(s[i].frequency_rate_hz_s) > cd->frequency_rate_hz_s + e ||
            s[i].frequency_cmd_hz > cd->frequency_max_hz + e ||
            s[i].elevator_cmd_rad < cd->elevator_min_rad - e ||
            s[i].elevator_cmd_rad > cd->elevator_max_rad + e) {
            fprintf(stderr, "sample %zu at t = %g s beyond a limit\n", i, s[i].t_s);
            return 0;
        }
    }
    return 1;
}

static double energy_gap(const lf_flight_result *f)
{
    double d = f->energy_final_J - f->energy_initial_J - f->work_aero_J - f->work_ground_J;
    return fabs(d) / fmax(fabs(f->energy_final_J - f->energy_initial_J), fabs(f->work_aero_J));
}

/* The demonstration: 30 s from the disturbed orbit. */
static void test_flight_holds(void)
{
    model(NULL);
    lf_pipeline_result r;
    lf_error err;
    LF_CHECK(fly(&r, &err) == LF_OK);
    const lf_flight_result *f = &r.flight;
    const lf_flight_control *c = &f->control;
    LF_CHECK(f->outcome == LF_OUT_STEADY);
    LF_CHECK_NEAR(f->t_end_s, 30.0, 1e-9);
    LF_CHECK_NEAR(f->steady.speed_m_s, 10.0, 0.05);
    LF_CHECK_NEAR(f->steady.climb_rate_m_s, 0.0, 0.05);
    LF_CHECK_NEAR(f->final[1], g_m.flight.z0_m, 1.0);
    LF_CHECK(c->enabled && c->updates > 100);
    LF_CHECK(within_limits(&g_m.control, g_smp, r.nsamples));
    /* the integrator's error at rtol 1e-8 over 30 s and ~130 restarts: against the energy */
    LF_CHECK(fabs(f->energy_final_J - f->energy_initial_J - f->work_aero_J) <
             1e-7 * f->energy_initial_J);
    printf("controlled flight: %s; final height %.3f m (start %.1f), elevator %.2f..%.2f deg, "
           "max rate %.1f deg/s, f %.3f..%.3f Hz, max |f'| %.2f Hz/s, max cycle P_el %.2f W; "
           "energy gap %.2g\n",
           f->reason, f->final[1], g_m.flight.z0_m, c->elevator_min_rad * 57.29577951308232,
           c->elevator_max_rad * 57.29577951308232,
           c->max_abs_elevator_rate_rad_s * 57.29577951308232, c->frequency_min_hz,
           c->frequency_max_hz, c->max_abs_frequency_rate_hz_s, c->max_cycle_elec_power_W,
           energy_gap(f));
}

/* The limits active: a slow servo and a power limit below what the disturbance asks for. */
static void test_limits_active(void)
{
    const char *const sets[] = {"flight.t_end_s=8",
                                "flight.rtol=1e-10",
                                "control.elevator_rate_deg_s=20",
                                "control.power_max_W=2.45",
                                "control.frequency_rate_hz_s=1",
                                NULL};
    model(sets);
    lf_pipeline_result r;
    lf_error err;
    LF_CHECK(fly(&r, &err) == LF_OK);
    const lf_flight_result *f = &r.flight;
    const lf_flight_control *c = &f->control;
    LF_CHECK(c->time_elevator_rate_s > 0);
    LF_CHECK(c->time_power_limit_s > 0);
    LF_CHECK(within_limits(&g_m.control, g_smp, r.nsamples));
    LF_CHECK(c->max_abs_elevator_rate_rad_s <= g_m.control.elevator_rate_rad_s + 1e-9);
    /* rtol 1e-10: the gap shrinks with the tolerance (5.5e-7 J at 1e-8, 3.5e-9 J at 1e-10 on
     * a 10 s flight): integration error, no energy lost in the actuators */
    LF_CHECK(energy_gap(f) < 1e-6);
    printf("limits active: %s; %.3f s at the servo rate limit, %.3f s at the power limit, %.3f "
           "s at the spin-up limit; max cycle P_el %.3f W; energy gap %.2g\n",
           f->reason, c->time_elevator_rate_s, c->time_power_limit_s, c->time_frequency_rate_s,
           c->max_cycle_elec_power_W, energy_gap(f));
}

/* Sensor noise and delay: the same seed flies the same flight, another seed another. */
static void test_noise_seeded(void)
{
    const char *const a[] = {"flight.t_end_s=4",
                             "control.gyro_noise_rad_s=0.05",
                             "control.airspeed_noise_m_s=0.1",
                             "control.attitude_noise_deg=0.5",
                             "control.delay_s=0.01",
                             "control.command_rate_hz=50",
                             "control.seed=7",
                             NULL};
    double fin[3][6];
    for (int k = 0; k < 3; k++) {
        model(a);
        if (k == 2) {
            lf_error e2;
            LF_CHECK(lf_config_set(&g_cfg, "control.seed=8", &e2) == LF_OK);
        }
        lf_pipeline_result r;
        lf_error err;
        LF_CHECK(fly(&r, &err) == LF_OK);
        memcpy(fin[k], r.flight.final, sizeof fin[k]);
        LF_CHECK(within_limits(&g_m.control, g_smp, r.nsamples));
    }
    LF_CHECK(memcmp(fin[0], fin[1], sizeof fin[0]) == 0);
    LF_CHECK(memcmp(fin[0], fin[2], sizeof fin[0]) != 0);
}

static void test_bad_input(void)
{
    const char *const a[] = {"control.start_on_trim=on", "flight.start=leap", NULL};
    model(a);
    lf_pipeline_result r;
    lf_error err;
    LF_CHECK(lf_pipeline_run(&g_m, NULL, &r, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "start_on_trim") != NULL);
    const char *const b[] = {"drive.schedule=off", NULL};
    model(b);
    LF_CHECK(lf_pipeline_run(&g_m, NULL, &r, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "[drive] schedule") != NULL);
    model(NULL);
    LF_CHECK(lf_config_set(&g_cfg, "control.elevator_max_deg=90", &err) != LF_OK);
    LF_CHECK(strstr(err.msg, "elevator_max") != NULL);
    const char *const c[] = {"control.frequency_max_hz=3", NULL};
    model(c);
    LF_CHECK(lf_pipeline_run(&g_m, NULL, &r, &err) == LF_EMODEL);
    LF_CHECK(strstr(err.msg, "frequency_max_hz") != NULL);
}

int main(void)
{
    LF_RUN(test_dare_sampled);
    LF_RUN(test_design_and_floquet);
    LF_RUN(test_flight_holds);
    LF_RUN(test_limits_active);
    LF_RUN(test_noise_seeded);
    LF_RUN(test_bad_input);
    free(g_smp);
    LF_TEST_MAIN_END();
}
