/* SPDX-License-Identifier: MIT */
/* Scherer's (1968) finite-wing thrust (tests/data/scherer1968_ct.csv) with the attached
 * vortex-lattice wing, scored as spec aero-uvlm-dynstall.md section 6 scores every model:
 * MAE of C_T,inv - C_d0 against the 14 measured markers, C_d0 = 0.057 (Izraelevitz's
 * convention, with which the published MAEs were made) and Scherer's static 0.027.
 * Settings of the spec's section 8.6: N_c 8, N_s 12 per half-wing (24 full span), cosine,
 * 48 steps per cycle, 4 cycles, prescribed wake, bound and wake core 1e-6 c. Published on
 * the same markers: QS + added mass 0.098, ULLT 0.050/0.046, UVLM + separation 0.018; the
 * spec's prototype of this attached UVLM: 0.038 (0.057 with C_d0 = 0.027). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aero/uvlm_internal.h"
#include "lf_test.h"

#define DEG (LFI_AERO_PI / 180.0)
#define NCOND 14

static int load_data(double *tm, double *ps, double *ct)
{
    const char *path = LF_SOURCE_DIR "/tests/data/scherer1968_ct.csv";
    FILE *f = fopen(path, "r");
    if (!f) {
        fprintf(stderr, "cannot open %s\n", path);
        return 0;
    }
    char line[512];
    int n = 0;
    while (fgets(line, sizeof line, f) && n < NCOND) {
        if (line[0] == '#' || strncmp(line, "theta", 5) == 0) {
            continue;
        }
        if (sscanf(line, "%lf,%lf,%lf", &tm[n], &ps[n], &ct[n]) == 3) {
            n++;
        }
    }
    fclose(f);
    return n;
}

/* Four of the markers with the spec's prototype values (section 8.6, T-U7: within 0.015),
 * and the score function on them. The whole 14-marker score takes about 15 s of CPU:
 * `bench_uvlm --scherer` (docs/performance.md). */
static void test_scherer_uvlm(void)
{
    double tm[NCOND], ps[NCOND], ct[NCOND];
    LF_CHECK(load_data(tm, ps, ct) == NCOND);
    static const int pick[4] = {0, 7, 9, 13}; /* 15/15, 15/90, 25/45, 25/105 */
    static const double proto[4] = {0.264, 0.175, 0.157, 0.038};
    double tmr[4], psr[4], meas[4], ci[4];
    for (int i = 0; i < 4; i++) {
        tmr[i] = tm[pick[i]] * DEG;
        psr[i] = ps[pick[i]] * DEG;
        meas[i] = ct[pick[i]];
    }
    LF_CHECK_NEAR(tm[0], 15, 0);
    LF_CHECK_NEAR(ps[7], 90, 0);
    LF_CHECK_NEAR(tm[9], 25, 0);
    LF_CHECK_NEAR(ps[9], 45, 0);
    LF_CHECK_NEAR(ps[13], 105, 0);
    lfi_aero_uvlm_opts o;
    lfi_aero_uvlm_scherer_opts(&o);
    lf_error e;
    LF_CHECK(lfi_aero_uvlm_scherer_ct(&o, 4, 48, 4, tmr, psr, ci, &e) == LF_OK);
    double mae = 0;
    for (int i = 0; i < 4; i++) {
        fprintf(stderr,
                "theta_max %2.0f psi %3.0f: measured %.3f  UVLM C_T,inv - 0.057 %.4f (spec "
                "prototype %.3f)\n",
                tm[pick[i]], ps[pick[i]], meas[i], ci[i] - 0.057, proto[i]);
        LF_CHECK_NEAR(ci[i] - 0.057, proto[i], 0.015);
        mae += fabs(ci[i] - 0.057 - meas[i]) / 4;
    }
    LF_CHECK_NEAR(lfi_aero_uvlm_scherer_mae(4, ci, meas, 0.057), mae, 1e-15);
    /* feathering (psi 90) reduces the thrust of psi 15 at theta_max 15; the larger pitch
     * amplitude lowers it further (spec 8.6 and the measurements) */
    LF_CHECK(ci[1] < ci[0] && ci[3] < ci[2]);
}

int main(void)
{
    LF_RUN(test_scherer_uvlm);
    LF_TEST_MAIN_END();
}
