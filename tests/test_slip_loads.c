/* SPDX-License-Identifier: MIT */
/* No phantom loads (issue 15.7): the stance rows of the pipeline (fly.csv) report the
 * aerodynamic force the leap integrated. The check is the impulse balance of the stance,
 * outside the row code: the vehicle's linear momentum at lift-off (the leap's, kept through
 * the lock) equals the time integral, over the rows, of the forces the rows say acted on it,
 *     P(t_L) = integral (F_leg + F_aero) dt - M g t_L e_z      (P(0) = 0, at rest),
 * by trapezoids over rows 0.5 us apart. The aerodynamic impulse is 2e-3 to 6e-3 N s; before
 * the fix the rows evaluated the loads at the vehicle CoM's velocity instead of the body CoM's
 * (where the hook applies them): residuals of 4e-5 to 3e-4 N s (3 to 5 % of the aerodynamic
 * impulse), against 1e-8 N s with the fix (printed). Run with the wings held (drive at lift-off)
 * and flapping in the stance (drive at the stance, 15 Hz). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "leapflap/config.h"
#include "leapflap/flight.h"
#include "leapflap/leap.h"
#include "leapflap/model.h"
#include "lf_test.h"

static lf_flight_sample g_smp[40000];

static void balance(const char *label, const char *const *sets)
{
    lf_model m;
    lf_config cfg;
    lf_error err;
    LF_CHECK(lf_model_init(&m, &cfg, &err) == LF_OK);
    LF_CHECK(lf_config_load_file(&cfg, LF_SOURCE_DIR "/examples/paper.ini", &err) == LF_OK);
    LF_CHECK(lf_config_set(&cfg, "flight.t_end_s=0.01", &err) == LF_OK);
    /* rows every 0.5 us: the trapezoids' error (dt^2) drops below 2e-7 N s */
    LF_CHECK(lf_config_set(&cfg, "leap.stance_dt_s=5e-7", &err) == LF_OK);
    for (int i = 0; sets && sets[i]; i++) {
        LF_CHECK(lf_config_set(&cfg, sets[i], &err) == LF_OK);
    }
    lf_pipeline_opts o;
    lf_pipeline_opts_default(&o);
    o.samples = g_smp;
    o.samples_cap = sizeof g_smp / sizeof g_smp[0];
    lf_pipeline_result r;
    LF_CHECK(lf_pipeline_run(&m, &o, &r, &err) == LF_OK);
    LF_CHECK(r.lifted_off);
    double Jx = 0.0, Jz = 0.0, Ax = 0.0, Az = 0.0, tL = 0.0;
    size_t k = 1, n = 0;
    for (; k < r.nsamples && g_smp[k].phase == LF_PHASE_STANCE; k++) {
        const lf_flight_sample *a = &g_smp[k - 1], *b = &g_smp[k];
        double dt = b->t_s - a->t_s;
        Jx += 0.5 * dt * (a->leg_fx_N + a->aero_fx_N + b->leg_fx_N + b->aero_fx_N);
        Jz += 0.5 * dt * (a->leg_fz_N + a->aero_fz_N + b->leg_fz_N + b->aero_fz_N);
        Ax += 0.5 * dt * (a->aero_fx_N + b->aero_fx_N);
        Az += 0.5 * dt * (a->aero_fz_N + b->aero_fz_N);
        tL = b->t_s;
        n++;
    }
    LF_CHECK(n > 9000);
    LF_CHECK_NEAR(tL, r.liftoff_time_s, 1e-12);
    double M = r.mass_kg;
    double Px = M * r.liftoff_speed_m_s * cos(r.liftoff_angle_rad);
    double Pz = M * r.liftoff_speed_m_s * sin(r.liftoff_angle_rad);
    Jz -= M * LF_G0 * tL;
    printf("%s: %zu stance rows; momentum at lift-off (%.7f, %.7f) N s, impulse of the rows' "
           "forces (%.7f, %.7f) N s: residual (%.2e, %.2e) N s; aerodynamic impulse (%.3e, "
           "%.3e) N s\n",
           label, n, Px, Pz, Jx, Jz, Jx - Px, Jz - Pz, Ax, Az);
    /* the aerodynamic impulse must matter for the test to mean anything */
    LF_CHECK(hypot(Ax, Az) > 5e-4);
    /* measured 1e-8 N s over 0.5 us rows (2e-6 N s over the default 2 us rows, the
     * trapezoids' error on the 112 N ground force); 3 % of the aerodynamic impulse is 5e-5 */
    LF_CHECK_NEAR(Jx, Px, 5e-7);
    LF_CHECK_NEAR(Jz, Pz, 5e-7);
}

static void test_wings_held(void)
{
    balance("paper.ini, wings held in the stance", NULL);
}

static void test_wings_flapping(void)
{
    const char *sets[] = {"drive.start=stance", "wing.frequency_hz=15", NULL};
    balance("paper.ini, wings flapping at 15 Hz in the stance", sets);
}

static void test_big_wing(void)
{
    /* the 0.45 m wing: the rows' lift is ~2 N there */
    const char *sets[] = {"wing.span_m=0.45", "wing.area_m2=0", NULL};
    balance("paper.ini with a 0.45 m wing, held", sets);
}

int main(void)
{
    LF_RUN(test_wings_held);
    LF_RUN(test_wings_flapping);
    LF_RUN(test_big_wing);
    LF_TEST_MAIN_END();
}
