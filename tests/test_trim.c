/* SPDX-License-Identifier: MIT */
/* The periodic trim (src/flight/trim.c, trim_avg.c), against things outside it:
 *  - level trims of the 0.45 m, AR 4.8 wing at 10, 12 and 14 m/s: periodicity,
 *    the requested cycle means, and each trim flown again for 20 periods by the
 *    flight simulator (lfi_flight_sim_run through lf_trim_orbit), the state back at x0 to
 *    integrator level;
 *  - where no orbit exists, the averaged model's reason: the paper's wing at
 *    7.8 m/s and the 0.45 m wing at 8 m/s, with the required C_L against
 *    2 m g cos(gamma) / (rho V^2 S) from the wing's own area;
 *  - a case the earlier solver could not do in its budget (14 m/s, max_iter 6:
 *    "did not converge in 6 iterations") converges from the averaged guess;
 *  - the averaged model's frozen-state cycle means against the aero stage's own
 *    cycle means (lf_aero_run: a different integration of the same wing);
 *  - the forward-difference shooting Jacobian against a central-difference one. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flight/fl_case.h"
#include "flight/trim_internal.h"
#include "leapflap/aero.h"
#include "leapflap/config.h"
#include "leapflap/flight.h"
#include "leapflap/model.h"
#include "lf_test.h"

static lf_model g_m;
static lf_config g_cfg;

/* The model from examples/paper.ini and the assignments (NULL-terminated lists). */
static void model(const char *const *a, const char *const *b)
{
    lf_error err;
    lf_model_init(&g_m, &g_cfg, &err);
    if (lf_config_load_file(&g_cfg, LF_SOURCE_DIR "/examples/paper.ini", &err) != LF_OK) {
        fprintf(stderr, "paper.ini: %s\n", err.msg);
        exit(2);
    }
    const char *const *l[2] = {a, b};
    for (int k = 0; k < 2; k++) {
        for (int i = 0; l[k] && l[k][i]; i++) {
            if (lf_config_set(&g_cfg, l[k][i], &err) != LF_OK) {
                fprintf(stderr, "set %s: %s\n", l[k][i], err.msg);
                exit(2);
            }
        }
    }
}

/* The paper's printed 0.45 m span at AR 4.8 (issue 14), level flight, f and tail. */
static const char *const k_wide[] = {"wing.area_m2=0",
                                     "wing.span_m=0.45",
                                     "wing.amplitude_deg=40",
                                     "trim.condition=level",
                                     "trim.unknowns=frequency_tail_incidence",
                                     "flight.rtol=1e-11",
                                     "flight.atol=1e-13",
                                     NULL};

static void test_speeds(void)
{
    static const double speeds[] = {10.0, 12.0, 14.0};
    for (int k = 0; k < 3; k++) {
        char sv[64];
        snprintf(sv, sizeof sv, "trim.speed_m_s=%g", speeds[k]);
        const char *extra[] = {sv, NULL};
        model(k_wide, extra);
        lf_error err;
        static lf_trim_result t;
        LF_CHECK(lf_trim_run(&g_m, &t, &err) == LF_OK);
        LF_CHECK(t.found && t.stop == LF_TRIM_STOP_CONVERGED);
        LF_CHECK(t.residual < 1e-8);
        LF_CHECK_NEAR(t.mean_speed_m_s, speeds[k], 1e-8);
        LF_CHECK_NEAR(t.mean_climb_m_s, 0.0, 1e-8);
        LF_CHECK(t.verify_drift < 1e-6); /* 20 periods by the shooting's own integrator */
        LF_CHECK(t.avg.evaluated && t.avg.feasible && t.avg.margin_lift > 0);
        LF_CHECK(t.mean_power_W > 0);
        /* the flight simulator (events, sampling: lfi_flight_sim_run) from x0 for 20 periods */
        size_t cap = 20 * 100 + 16, n = 0;
        lf_flight_sample *s = calloc(cap, sizeof *s);
        LF_CHECK(s != NULL);
        if (!s) {
            return;
        }
        LF_CHECK(lf_trim_orbit(&g_m, &t, 20, s, cap, &n, &err) == LF_OK);
        double d = INFINITY;
        for (size_t i = 0; i < n; i++) {
            if (fabs(s[i].t_s - 20 * t.period_s) < 1e-9 * t.period_s) {
                const lf_flight_sample *q = &s[i];
                d = fmax(fmax(fabs(q->u_m_s - t.x0[0]), fabs(q->w_m_s - t.x0[1])),
                         fmax(fabs(q->q_rad_s - t.x0[2]), fabs(q->pitch_rad - t.x0[3])));
            }
        }
        LF_CHECK(d < 1e-6);
        printf("%4.1f m/s: %.4f Hz, tail %.3f deg, max|mu| %.4f, P %.3f W; drift over 20 "
               "periods: shooting %.1e, flight simulator %.1e; averaged guess %.3f Hz, %.3f deg\n",
               speeds[k], t.frequency_hz, t.tail_incidence_rad * 57.29577951308232,
               t.max_abs_multiplier, t.mean_power_W, t.verify_drift, d, t.avg.frequency_hz,
               t.avg.tail_incidence_rad * 57.29577951308232);
        free(s);
    }
}

/* The required C_L from the vehicle's mass and the wing's own area. */
static double cl_required(double V)
{
    lf_error err;
    double mass, inertia;
    LF_CHECK(lfi_flight_vehicle_mass(&g_m, &mass, &inertia, &err) == LF_OK);
    lf_wing *w = NULL;
    LF_CHECK(lf_wing_create(&g_m.wing, &g_m.air, &g_m.mst, &w, &err) == LF_OK);
    lf_wing_info wi;
    lf_wing_get_info(w, &wi);
    lf_wing_free(w);
    return 2.0 * mass * 9.80665 / (g_m.air.density_kg_m3 * V * V * wi.area_m2);
}

static void test_no_orbit(void)
{
    /* the paper's own wing at 7.8 m/s level (issue 14: C_L 1.41 needed) */
    const char *a[] = {"trim.speed_m_s=7.8", NULL};
    model(a, NULL);
    lf_error err;
    static lf_trim_result t;
    LF_CHECK(lf_trim_run(&g_m, &t, &err) == LF_EMODEL);
    LF_CHECK(!t.found && t.stop == LF_TRIM_STOP_NO_ORBIT && t.iterations == 0);
    LF_CHECK(!t.avg.feasible);
    LF_CHECK(strstr(t.reason, "no periodic trim can exist") != NULL);
    LF_CHECK(strstr(err.msg, "trim not found") != NULL);
    LF_CHECK(fmin(t.avg.margin_lift, t.avg.margin_thrust) < -g_m.trim.margin_tolerance);
    LF_CHECK_REL(t.avg.cl_required, cl_required(7.8), 1e-3); /* g 9.80665 vs the model's g */
    printf("paper wing, 7.8 m/s: C_L required %.3f (by hand %.3f), largest mean C_L %.3f; %s\n",
           t.avg.cl_required, cl_required(7.8), t.avg.cl_max, t.reason);
    /* the 0.45 m wing at 8 m/s (issue 14: "continuation stopped at 0 %"): the tail
     * cannot zero the cycle-mean pitching moment within its travel */
    const char *b[] = {"trim.speed_m_s=8", NULL};
    model(k_wide, b);
    LF_CHECK(lf_trim_run(&g_m, &t, &err) == LF_EMODEL);
    LF_CHECK(t.stop == LF_TRIM_STOP_NO_ORBIT && t.avg.margin_pitch == -1.0);
    LF_CHECK(strstr(t.reason, "no pitch trim") != NULL);
    LF_CHECK(t.avg.margin_lift > 0.1); /* lift is not the limit: C_L 0.38 needed */
    LF_CHECK_REL(t.avg.cl_required, cl_required(8.0), 1e-3);
    printf("0.45 m wing, 8 m/s: C_L required %.3f; %s\n", t.avg.cl_required, t.reason);
}

/* The earlier solver (settled guess, any max-norm decrease) stopped after its 6
 * iterations here ("did not converge in 6 iterations: residual 0.0123"). */
static void test_converges_now(void)
{
    const char *a[] = {"trim.speed_m_s=14", "trim.max_iter=6", NULL};
    model(k_wide, a);
    lf_error err;
    static lf_trim_result t;
    LF_CHECK(lf_trim_run(&g_m, &t, &err) == LF_OK);
    LF_CHECK(t.found && t.iterations <= 6 && t.residual < 1e-8);
    printf("14 m/s in %d iterations (budget 6): %s\n", t.iterations, t.reason);
}

/* The averaged model's frozen-state means against lf_aero_run: wings only (tail off,
 * no body drag), theta_a held, alpha = 0, q = 0: the wings see the free stream V at
 * theta_a, which is what the aero stage flies. */
static void test_averaged_vs_aero(void)
{
    const char *a[] = {"tail.enabled=off",
                       "flight.body_cda_m2=0",
                       "drive.theta_a_mode=hold",
                       "mst.dynamic_stall=on",
                       "trim.rtol=1e-10",
                       "flight.mass_kg=0.066",
                       "flight.pitch_inertia_kg_m2=1.2e-4",
                       NULL};
    model(a, NULL);
    lf_error err;
    double mass, inertia;
    LF_CHECK(lfi_flight_vehicle_mass(&g_m, &mass, &inertia, &err) == LF_OK);
    lfi_flight_case c;
    LF_CHECK(lfi_flight_case_init(&c, &g_m, mass, inertia, 0.0, &err) == LF_OK);
    c.s.drive.schedule = LF_DRIVE_CONSTANT;
    c.s.drive.t0_s = 0.0;
    c.s.airborne_at_start = 1;
    c.s.legs_out_in_air = 0;
    lfi_flight_sim sim;
    LF_CHECK(lfi_flight_sim_init(&sim, &c.s, &err) == LF_OK);
    lfi_flight_avg_problem ap;
    memset(&ap, 0, sizeof ap);
    ap.sim = &sim;
    ap.td = &g_m.trim;
    ap.flapping = 1;
    ap.mass_kg = mass;
    ap.g_m_s2 = c.s.g_m_s2;
    ap.nw = c.s.wing->nstates;
    ap.work = calloc(lfi_flight_avg_work_size(ap.nw, sim.n), sizeof(double));
    double xw[LF_TRIM_MAX_STATES];
    c.s.wing->init_states(c.s.wing->ctx, xw);
    double V = 10.0, f = g_m.wing.frequency_hz, p[3] = {f, 0.0, 0.0};
    lfi_flight_avg_out o;
    LF_CHECK(lfi_flight_avg_eval(&ap, V, 0.0, 0.0, p, xw, 6, 12, &o) == LF_OK);
    /* the aero stage: the same wing over 8 cycles, means of the last */
    lf_aero_case_def ac = g_m.aerocase;
    ac.speed_m_s = V;
    ac.cycles = 8;
    ac.steps_per_cycle = 400;
    lf_aero_summary sum;
    LF_CHECK(lf_aero_run(c.wing, &ac, &sum, NULL, &err) == LF_OK);
    double scale = fmax(fabs(sum.mean_lift_N), 1e-3);
    LF_CHECK(fabs(o.lift_N - sum.mean_lift_N) < 2e-3 * scale);
    LF_CHECK(fabs(o.thrust_N - sum.mean_thrust_N) < 2e-3 * scale);
    LF_CHECK(fabs(o.power_W - sum.mean_power_W) < 2e-3 * fabs(sum.mean_power_W) + 1e-9);
    printf("averaged model vs aero stage at %.1f m/s, %.1f Hz: lift %.6f / %.6f N, thrust "
           "%.6f / %.6f N, power %.6f / %.6f W\n",
           V, f, o.lift_N, sum.mean_lift_N, o.thrust_N, sum.mean_thrust_N, o.power_W,
           sum.mean_power_W);
    free(ap.work);
    lfi_flight_sim_free(&sim);
    lfi_flight_case_free(&c);
}

/* Forward against central differences of the shooting residual at the averaged guess. */
static void test_jacobian(void)
{
    const char *a[] = {"trim.speed_m_s=12", NULL};
    model(k_wide, a);
    static double Jf[LF_TRIM_MAX_STATES * 8], Jc[LF_TRIM_MAX_STATES * 8];
    int nf = 0, nc = 0;
    lf_error err;
    LF_CHECK(lfi_flight_trim_probe_jacobian(&g_m, 0, Jf, sizeof Jf / sizeof Jf[0], &nf, &err) ==
             LF_OK);
    LF_CHECK(lfi_flight_trim_probe_jacobian(&g_m, 1, Jc, sizeof Jc / sizeof Jc[0], &nc, &err) ==
             LF_OK);
    LF_CHECK(nf == nc && nf == 6);
    double dmax = 0.0, jmax = 0.0;
    for (int i = 0; i < nf * nf; i++) {
        dmax = fmax(dmax, fabs(Jf[i] - Jc[i]));
        jmax = fmax(jmax, fabs(Jc[i]));
    }
    LF_CHECK(jmax > 0 && dmax < 1e-4 * jmax);
    printf("shooting Jacobian %dx%d: forward vs central differences %.2e of its largest "
           "element %.3g\n",
           nf, nf, dmax / jmax, jmax);
}

int main(void)
{
    LF_RUN(test_speeds);
    LF_RUN(test_no_orbit);
    LF_RUN(test_converges_now);
    LF_RUN(test_averaged_vs_aero);
    LF_RUN(test_jacobian);
    LF_TEST_MAIN_END();
}
