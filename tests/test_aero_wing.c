/* SPDX-License-Identifier: MIT */
/* The wing as a whole: planforms from independent inputs and their derived
 * values (ERRATA #11), bad input, the configuration keys, the flapping-angle
 * table, the paper's weight determination (0.660 N) and the paper's MST case
 * (f 15 Hz, U 10 m/s, elliptical AR 4.8, 12 strips: larger lift on the
 * downstroke than on the upstroke). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "aero/aero_internal.h"
#include "leapflap/model.h"
#include "lf_test.h"

#define DEG (LFI_AERO_PI / 180.0)

static lf_status create(const lf_wing_def *w, lf_wing **out, lf_error *e)
{
    lf_air_def a;
    lf_mst_def m;
    lf_air_default(&a);
    lf_mst_default(&m);
    return lf_wing_create(w, &a, &m, out, e);
}

static void test_planform_elliptical(void)
{
    lf_wing_def w;
    lf_wing_default(&w);
    lf_wing *wg;
    lf_error e;
    /* defaults: span 0.241 m and the paper's 0.0121 m^2 -> AR 4.8 */
    LF_CHECK(create(&w, &wg, &e) == LF_OK);
    lf_wing_info in;
    lf_wing_get_info(wg, &in);
    LF_CHECK_REL(in.area_m2, 0.0121, 1e-14); /* area-preserving strip chords */
    LF_CHECK_NEAR(in.aspect_ratio, 4.8, 1e-3);
    LF_CHECK_REL(in.root_chord_m, 4 * 0.0121 / (LFI_AERO_PI * 0.241), 1e-14);
    LF_CHECK_REL(in.mean_chord_m, 0.0121 / 0.241, 1e-14);
    LF_CHECK_REL(in.mac_m, 8 * in.root_chord_m / (3 * LFI_AERO_PI), 1e-14);
    LF_CHECK(in.strips == 12);
    double y[12], c[12];
    lf_wing_strip_geometry(wg, y, c);
    LF_CHECK_NEAR(y[0], 0.241 / 48, 1e-15);
    /* pitfall P18: mid-point chords do not preserve the area. The chord is concave in y, so
     * the tip strip's mean chord is below its mid-point chord (Jensen), by 6 % here, and the
     * mid-point chords overfill the wing */
    double eta = y[11] / 0.1205, mid = 0;
    LF_CHECK(c[11] < 0.95 * in.root_chord_m * sqrt(1 - eta * eta));
    for (int i = 0; i < 12; i++) {
        double ei = y[i] / 0.1205;
        mid += 2 * in.root_chord_m * sqrt(1 - ei * ei) * in.strip_width_m;
    }
    LF_CHECK(mid > 1.001 * in.area_m2);
    lf_wing_free(wg);
    /* span + aspect ratio gives the same wing as span + area */
    w.area_m2 = 0;
    w.aspect_ratio = 0.241 * 0.241 / 0.0121;
    LF_CHECK(create(&w, &wg, &e) == LF_OK);
    double c2[12];
    lf_wing_strip_geometry(wg, NULL, c2);
    for (int i = 0; i < 12; i++) {
        LF_CHECK_REL(c2[i], c[i], 1e-14);
    }
    lf_wing_free(wg);
    /* the paper's Table 1 (span 0.45 m, area 0.0121 m^2) is a valid input: derived AR 16.7 */
    w.span_m = 0.45;
    w.area_m2 = 0.0121;
    w.aspect_ratio = 0;
    LF_CHECK(create(&w, &wg, &e) == LF_OK);
    lf_wing_get_info(wg, &in);
    LF_CHECK_NEAR(in.aspect_ratio, 16.74, 0.01);
    LF_CHECK_NEAR(in.mean_chord_m, 0.0269, 1e-4);
    lf_wing_free(wg);
}

static void test_planform_others(void)
{
    lf_wing_def w;
    lf_wing_default(&w);
    lf_wing *wg;
    lf_error e;
    lf_wing_info in;
    double c[12], ct[12];
    /* rectangular: constant chord S/b */
    w.planform = LF_PLANFORM_RECTANGULAR;
    w.span_m = 0.3048;
    w.area_m2 = 0;
    w.aspect_ratio = 3;
    LF_CHECK(create(&w, &wg, &e) == LF_OK);
    lf_wing_get_info(wg, &in);
    LF_CHECK_REL(in.root_chord_m, 0.1016, 1e-14);
    LF_CHECK_REL(in.area_m2, 0.03096768, 1e-14);
    lf_wing_free(wg);
    /* tapered 0.5 and the same as a two-station chord table */
    w.planform = LF_PLANFORM_TAPERED;
    w.taper_ratio = 0.5;
    w.span_m = 0.4;
    w.area_m2 = 0.03;
    w.aspect_ratio = 0;
    LF_CHECK(create(&w, &wg, &e) == LF_OK);
    lf_wing_get_info(wg, &in);
    lf_wing_strip_geometry(wg, NULL, c);
    double cr = 2 * 0.03 / (0.4 * 1.5);
    LF_CHECK_REL(in.root_chord_m, cr, 1e-14);
    LF_CHECK_REL(in.tip_chord_m, 0.5 * cr, 1e-14);
    LF_CHECK_REL(in.mac_m, 2.0 / 3 * cr * (1 + 0.5 + 0.25) / 1.5, 1e-14);
    LF_CHECK_REL(in.area_m2, 0.03, 1e-14);
    lf_wing_free(wg);
    w.planform = LF_PLANFORM_TABLE;
    w.area_m2 = 0;
    w.nchords = 2;
    w.chord_table_m[0] = cr;
    w.chord_table_m[1] = 0.5 * cr;
    LF_CHECK(create(&w, &wg, &e) == LF_OK);
    lf_wing_get_info(wg, &in);
    lf_wing_strip_geometry(wg, NULL, ct);
    for (int i = 0; i < 12; i++) {
        LF_CHECK_REL(ct[i], c[i], 1e-13);
    }
    LF_CHECK_REL(in.area_m2, 0.03, 1e-13);
    LF_CHECK_REL(in.mac_m, 2.0 / 3 * cr * (1 + 0.5 + 0.25) / 1.5, 1e-13);
    lf_wing_free(wg);
    /* a table of 3 stations: strip mean chords integrate the piecewise-linear chord */
    w.nchords = 3;
    w.chord_table_m[0] = 0.10;
    w.chord_table_m[1] = 0.10;
    w.chord_table_m[2] = 0.0;
    w.strips = 4;
    LF_CHECK(create(&w, &wg, &e) == LF_OK);
    lf_wing_strip_geometry(wg, NULL, ct);
    LF_CHECK_REL(ct[0], 0.10, 1e-14);
    LF_CHECK_REL(ct[2], 0.075, 1e-14);
    LF_CHECK_REL(ct[3], 0.025, 1e-14);
    lf_wing_get_info(wg, &in);
    LF_CHECK_REL(in.area_m2, 2 * 0.2 * (0.5 * 0.1 + 0.5 * 0.05), 1e-14);
    lf_wing_free(wg);
    /* strip chords given directly (DeLaurier's sample case style) */
    w.planform = LF_PLANFORM_STRIPS;
    w.strips = 3;
    w.nchords = 3;
    w.chord_table_m[0] = 0.3;
    w.chord_table_m[1] = 0.2;
    w.chord_table_m[2] = 0.1;
    w.span_m = 1.2;
    LF_CHECK(create(&w, &wg, &e) == LF_OK);
    lf_wing_get_info(wg, &in);
    LF_CHECK_REL(in.area_m2, 2 * 0.2 * 0.6, 1e-14);
    LF_CHECK_REL(in.aspect_ratio, 1.44 / 0.24, 1e-14);
    lf_wing_free(wg);
}

/* Expect LF_EINVAL and a message containing every one of the given words. */
static void expect_error(const lf_wing_def *w, const lf_mst_def *m, const char *w1, const char *w2)
{
    lf_air_def a;
    lf_mst_def md;
    lf_air_default(&a);
    lf_mst_default(&md);
    lf_wing *wg = (lf_wing *)&a; /* must be set to NULL on failure */
    lf_error e;
    lf_error_clear(&e);
    lf_status s = lf_wing_create(w, &a, m ? m : &md, &wg, &e);
    LF_CHECK(s == LF_EINVAL);
    LF_CHECK(wg == NULL);
    LF_CHECK(strstr(e.msg, w1) != NULL);
    LF_CHECK(w2 == NULL || strstr(e.msg, w2) != NULL);
    if (s != LF_EINVAL || strstr(e.msg, w1) == NULL || (w2 && strstr(e.msg, w2) == NULL)) {
        fprintf(stderr, "  message was: %s\n", e.msg);
    }
    if (s == LF_OK) {
        lf_wing_free(wg);
    }
}

static void test_bad_input(void)
{
    lf_wing_def w, d;
    lf_wing_default(&d);
    w = d, w.span_m = 0;
    expect_error(&w, NULL, "[wing] span_m = 0", "(0, 100] m");
    w = d, w.span_m = -0.3;
    expect_error(&w, NULL, "[wing] span_m = -0.3", "out of range");
    w = d, w.area_m2 = -0.01;
    expect_error(&w, NULL, "area_m2 = -0.01", NULL);
    w = d, w.area_m2 = 0, w.aspect_ratio = 0;
    expect_error(&w, NULL, "area_m2", "aspect_ratio");
    w = d, w.frequency_hz = 0;
    expect_error(&w, NULL, "frequency_hz = 0", "(0, 1000]");
    w = d, w.frequency_hz = -5;
    expect_error(&w, NULL, "frequency_hz = -5", NULL);
    w = d, w.strips = 0;
    expect_error(&w, NULL, "strips = 0", "[1, 200]");
    w = d, w.strips = -3;
    expect_error(&w, NULL, "strips = -3", NULL);
    w = d, w.strips = 201;
    expect_error(&w, NULL, "strips = 201", NULL);
    /* the paper's Table 1: span 0.45 m, area 0.0121 m^2 and AR 4.8 contradict each other */
    w = d, w.span_m = 0.45, w.area_m2 = 0.0121, w.aspect_ratio = 4.8;
    expect_error(&w, NULL, "aspect_ratio = 4.8 contradicts", "16.7355");
    w = d, w.planform = LF_PLANFORM_TABLE, w.nchords = 1, w.chord_table_m[0] = 0.05;
    expect_error(&w, NULL, "chord_table_m has 1 entries", NULL);
    w = d, w.planform = LF_PLANFORM_STRIPS, w.nchords = 5;
    for (int i = 0; i < 5; i++) {
        w.chord_table_m[i] = 0.05;
    }
    expect_error(&w, NULL, "one chord per strip", "strips = 12");
    w = d, w.planform = LF_PLANFORM_TABLE, w.nchords = 2, w.chord_table_m[0] = 0.05;
    w.chord_table_m[1] = 0.05, w.area_m2 = 0.02;
    expect_error(&w, NULL, "area_m2 = 0.02 m^2 contradicts the chord table", NULL);
    w = d, w.flap = LF_FLAP_TABLE, w.nflap = 0;
    expect_error(&w, NULL, "flap_table_rad has 0 entries", NULL);
    lf_mst_def m;
    lf_mst_default(&m);
    m.stall_min_rad = 0;
    m.stall_max_rad = 0;
    expect_error(&d, &m, "stall_min_rad", "stall_max_rad");
    lf_mst_default(&m);
    m.eta_s = 1.5;
    expect_error(&d, &m, "eta_s = 1.5", "[0, 1]");
    /* the table's bound (0, 10], which a hand-written check once left open above */
    lf_mst_default(&m);
    m.jones_c1_num = 11;
    expect_error(&d, &m, "[mst] jones_c1_num = 11", "(0, 10]");
    /* non-finite eval input */
    lf_wing *wg;
    lf_error e;
    LF_CHECK(create(&d, &wg, &e) == LF_OK);
    lf_aero_input in = {0};
    lf_aero_loads ld;
    in.u_air_m_s = NAN;
    LF_CHECK(lf_wing_eval(wg, &in, NULL, NULL, &ld, NULL, &e) == LF_EINVAL);
    LF_CHECK(strstr(e.msg, "u_air_m_s") != NULL);
    lf_aero_case_def c;
    lf_aero_case_default(&c);
    c.cycles = 0;
    lf_aero_summary sm;
    LF_CHECK(lf_aero_run(wg, &c, &sm, NULL, &e) == LF_EINVAL && strstr(e.msg, "cycles = 0"));
    lf_wing_free(wg);
}

/* lf_wing_create refuses a value outside every single row of [air], [wing] and [mst]
 * (NaN for a double, one past the range for an int, 2 for a boolean, -1 for a choice,
 * cap + 1 values for a list), naming "[section] key" as an INI file's error would. */
static void test_every_row_checked(void)
{
    const lf_param_table *tabs[] = {&lf_air_table, &lf_wing_table, &lf_mst_table};
    int nrows = 0;
    for (int t = 0; t < 3; t++) {
        for (size_t i = 0; i < tabs[t]->nrows; i++) {
            const lf_param *p = &tabs[t]->rows[i];
            lf_air_def a;
            lf_wing_def w;
            lf_mst_def m;
            lf_air_default(&a);
            lf_wing_default(&w);
            lf_mst_default(&m);
            char *base = t == 0 ? (char *)&a : t == 1 ? (char *)&w : (char *)&m;
            switch (p->type) {
            case LF_PT_DOUBLE: {
                double v = NAN;
                memcpy(base + p->offset, &v, sizeof v);
                break;
            }
            case LF_PT_INT: {
                int v = (int)p->max + 1;
                memcpy(base + p->offset, &v, sizeof v);
                break;
            }
            case LF_PT_BOOL: {
                int v = 2;
                memcpy(base + p->offset, &v, sizeof v);
                break;
            }
            case LF_PT_ENUM: {
                int v = -1;
                memcpy(base + p->offset, &v, sizeof v);
                break;
            }
            case LF_PT_DLIST: {
                int v = p->cap + 1;
                memcpy(base + p->count_offset, &v, sizeof v);
                break;
            }
            }
            lf_wing *wg = NULL;
            lf_error e;
            lf_error_clear(&e);
            char want[128];
            snprintf(want, sizeof want, "[%s] %s", p->section, p->key);
            lf_status s = lf_wing_create(&w, &a, &m, &wg, &e);
            LF_CHECK(s == LF_EINVAL && wg == NULL && strncmp(e.msg, want, strlen(want)) == 0);
            if (s != LF_EINVAL || strncmp(e.msg, want, strlen(want)) != 0) {
                fprintf(stderr, "  %s: status %d, message: %s\n", want, (int)s, e.msg);
            }
            if (s == LF_OK) {
                lf_wing_free(wg);
            }
            nrows++;
        }
    }
    LF_CHECK(nrows == (int)(lf_air_table.nrows + lf_wing_table.nrows + lf_mst_table.nrows));
    LF_CHECK(nrows > 40);
}

/* Every output of lf_wing_eval is finite, or the call is LF_EINVAL naming the input. */
static int eval_finite(const lf_wing *wg, const lf_aero_loads *ld, const double *xd,
                       const double *st)
{
    const double v[] = {
        ld->fx_N,    ld->fz_N,         ld->my_Nm,       ld->lift_N,          ld->thrust_N,
        ld->power_W, ld->airspeed_m_s, ld->theta_a_rad, ld->hinge_moment_Nm, ld->attached_fraction};
    int ok = 1;
    for (size_t j = 0; j < sizeof v / sizeof v[0]; j++) {
        ok = ok && isfinite(v[j]);
    }
    for (int i = 0; i < lf_wing_nstates(wg); i++) {
        ok = ok && isfinite(xd[i]);
    }
    for (int j = 0; j < 2 * lf_wing_strips(wg) * LF_STRIP_NCOMP; j++) {
        ok = ok && isfinite(st[j]);
    }
    return ok;
}

/* lf_wing_eval refuses what it cannot compute: a non-finite separation state, an airspeed
 * too small for DeLaurier's MST (dynamic_stall = off divides by U), and finite inputs so large
 * that a load overflows; out-of-range states are clamped (documented). On/off fields of
 * [mst] must be 0 or 1. */
static void test_eval_validation(void)
{
    lf_mst_def m;
    lf_wing_def d;
    lf_wing_default(&d);
    lf_mst_default(&m);
    m.dynamic_stall = 9;
    expect_error(&d, &m, "[mst] dynamic_stall = 9", "unknown choice");
    lf_mst_default(&m);
    m.finite_ar_cd90 = -1;
    expect_error(&d, &m, "[mst] finite_ar_cd90 = -1", "not a boolean");

    lf_wing *wg;
    lf_error e;
    LF_CHECK(create(&d, &wg, &e) == LF_OK);
    const int ns = lf_wing_nstates(wg);
    LF_CHECK(ns == 12);
    double x[LF_WING_MAX_STRIPS], xd[LF_WING_MAX_STRIPS], st[2 * 12 * LF_STRIP_NCOMP];
    lf_wing_init_states(wg, x);
    lf_aero_input in = {0};
    in.t_s = 0.01;
    in.u_air_m_s = 10;
    lf_wing_flap(wg, in.t_s, 0, &in.beta_rad, &in.betadot_rad_s, &in.betaddot_rad_s2);
    lf_aero_loads ld, l0;
    /* a NaN separation state */
    x[0] = NAN;
    LF_CHECK(lf_wing_eval(wg, &in, x, xd, &ld, st, &e) == LF_EINVAL);
    LF_CHECK(strstr(e.msg, "separation state x[0] = nan") != NULL);
    x[0] = INFINITY;
    LF_CHECK(lf_wing_eval(wg, &in, x, xd, &ld, st, &e) == LF_EINVAL);
    /* out of [0, 1]: clamped for the loads, the rate relaxes the given value */
    x[0] = 0;
    LF_CHECK(lf_wing_eval(wg, &in, x, xd, &l0, NULL, &e) == LF_OK);
    double xd0 = xd[0];
    x[0] = -5;
    LF_CHECK(lf_wing_eval(wg, &in, x, xd, &ld, st, &e) == LF_OK && eval_finite(wg, &ld, xd, st));
    LF_CHECK(ld.fx_N == l0.fx_N && ld.fz_N == l0.fz_N && ld.my_Nm == l0.my_Nm);
    LF_CHECK(xd[0] > xd0);
    x[0] = 1;
    /* finite but huge inputs: an error naming the inputs, never NaN loads with LF_OK */
    const char *names[] = {"u_air_m_s", "w_air_m_s", "q_rad_s", "betadot_rad_s", "frequency_hz"};
    const double huge[] = {1e155, 1e155, 1e160, 1e160, 1e160};
    for (int k = 0; k < 5; k++) {
        lf_aero_input h = in;
        double *f[] = {&h.u_air_m_s, &h.w_air_m_s, &h.q_rad_s, &h.betadot_rad_s, &h.frequency_hz};
        *f[k] = huge[k];
        lf_status s = lf_wing_eval(wg, &h, x, xd, &ld, st, &e);
        LF_CHECK(s == LF_EINVAL);
        LF_CHECK(s != LF_EINVAL || (strstr(e.msg, "not finite") && strstr(e.msg, names[k])));
        LF_CHECK(s != LF_OK || eval_finite(wg, &ld, xd, st));
    }
    printf("eval validation: %s\n", e.msg);
    lf_wing_free(wg);
    /* DeLaurier's MST: an airspeed below LF_WING_MIN_AIRSPEED_OFF is refused, not only 0 */
    lf_mst_default(&m);
    m.dynamic_stall = 0;
    lf_air_def a;
    lf_air_default(&a);
    LF_CHECK(lf_wing_create(&d, &a, &m, &wg, &e) == LF_OK);
    in.u_air_m_s = 1e-200;
    LF_CHECK(lf_wing_eval(wg, &in, NULL, NULL, &ld, st, &e) == LF_EINVAL);
    LF_CHECK(strstr(e.msg, "U = 1e-200") != NULL && strstr(e.msg, "dynamic_stall") != NULL);
    in.u_air_m_s = 0.5 * LF_WING_MIN_AIRSPEED_OFF;
    LF_CHECK(lf_wing_eval(wg, &in, NULL, NULL, &ld, st, &e) == LF_EINVAL);
    in.u_air_m_s = LF_WING_MIN_AIRSPEED_OFF;
    lf_status s = lf_wing_eval(wg, &in, NULL, NULL, &ld, st, &e);
    LF_CHECK(s == LF_EINVAL || (s == LF_OK && eval_finite(wg, &ld, xd, st)));
    printf("eval validation: %s\n", e.msg);
    lf_wing_free(wg);
}

/* The fixed configuration keys exist, take the _deg spellings and reach the structs. */
static void test_config_keys(void)
{
    lf_model mdl;
    lf_config cfg;
    lf_error e;
    LF_CHECK(lf_model_init(&mdl, &cfg, &e) == LF_OK);
    static const char *const keys[][2] = {{"air", "density_kg_m3"},
                                          {"air", "kinematic_viscosity_m2_s"},
                                          {"wing", "planform"},
                                          {"wing", "span_m"},
                                          {"wing", "area_m2"},
                                          {"wing", "aspect_ratio"},
                                          {"wing", "strips"},
                                          {"wing", "amplitude_deg"},
                                          {"wing", "frequency_hz"},
                                          {"wing", "theta_a_deg"},
                                          {"wing", "mean_pitch_deg"},
                                          {"wing", "twist_deg_per_m"},
                                          {"flight", "speed_m_s"},
                                          {"mst", "eta_s"},
                                          {"mst", "alpha0_deg"},
                                          {"mst", "stall_max_deg"},
                                          {"mst", "stall_min_deg"},
                                          {"mst", "cd_cf"},
                                          {"mst", "cmac"},
                                          {"mst", "dynamic_stall"},
                                          {"sim", "cycles"},
                                          {"sim", "steps_per_cycle"}};
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
        const lf_param *p = lf_config_find(&cfg, keys[i][0], keys[i][1], NULL, NULL);
        LF_CHECK(p != NULL);
        if (!p) {
            fprintf(stderr, "  missing key [%s] %s\n", keys[i][0], keys[i][1]);
        }
    }
    const char *ini = "[wing]\nplanform = tapered\namplitude_deg = 30\ntwist_deg_per_m = 10\n"
                      "chord_table_mm = 50, 40\n[mst]\ndynamic_stall = off\nalpha0_deg = 1\n"
                      "[flight]\nspeed_m_s = 7\n[sim]\ncycles = 6\n[size]\nweight_N = 0.66\n";
    LF_CHECK(lf_config_load_string(&cfg, ini, "test.ini", &e) == LF_OK);
    LF_CHECK(mdl.wing.planform == LF_PLANFORM_TAPERED);
    LF_CHECK_NEAR(mdl.wing.amplitude_rad, 30 * DEG, 1e-15);
    LF_CHECK_NEAR(mdl.wing.twist_rad_per_m, 10 * DEG, 1e-15);
    LF_CHECK(mdl.wing.nchords == 2);
    LF_CHECK_NEAR(mdl.wing.chord_table_m[1], 0.040, 1e-15);
    LF_CHECK(mdl.mst.dynamic_stall == 0);
    LF_CHECK_NEAR(mdl.mst.alpha0_rad, DEG, 1e-15);
    LF_CHECK(mdl.aerocase.speed_m_s == 7 && mdl.aerocase.cycles == 6);
    LF_CHECK(mdl.size.weight_N == 0.66);
    LF_CHECK(lf_config_set(&cfg, "wing.span_m=0", &e) != LF_OK); /* range of the row */
    LF_CHECK(strstr(e.msg, "span_m") != NULL);
    LF_CHECK(lf_config_set(&cfg, "wing.strips=0", &e) != LF_OK);
    LF_CHECK(lf_config_set(&cfg, "wing.frequency_hz=0", &e) != LF_OK);
    /* the table defaults equal the default functions */
    lf_wing_def w;
    lf_mst_def m;
    lf_model m2;
    lf_config cfg2;
    lf_model_init(&m2, &cfg2, &e);
    lf_wing_default(&w);
    lf_mst_default(&m);
    LF_CHECK(w.span_m == m2.wing.span_m && w.strips == m2.wing.strips && m.tau1 == m2.mst.tau1 &&
             m.dynamic_stall == m2.mst.dynamic_stall);
}

static void test_flap_table(void)
{
    lf_wing_def w;
    lf_wing_default(&w);
    lf_wing *ws, *wt;
    lf_error e;
    LF_CHECK(create(&w, &ws, &e) == LF_OK);
    /* samples of the sine law: the trigonometric interpolant is the sine law itself */
    w.flap = LF_FLAP_TABLE;
    w.nflap = 16;
    for (int j = 0; j < 16; j++) {
        w.flap_table_rad[j] = w.amplitude_rad * cos(2 * LFI_AERO_PI * j / 16);
    }
    LF_CHECK(create(&w, &wt, &e) == LF_OK);
    for (int j = 0; j < 13; j++) {
        double t = 0.0123 * j, b1, d1, a1, b2, d2, a2;
        lf_wing_flap(ws, t, 0, &b1, &d1, &a1);
        lf_wing_flap(wt, t, 0, &b2, &d2, &a2);
        LF_CHECK_NEAR(b2, b1, 1e-14);
        LF_CHECK_NEAR(d2, d1, 1e-11);
        LF_CHECK_NEAR(a2, a1, 1e-8);
    }
    lf_wing_free(wt);
    /* a non-sinusoidal history (fast downstroke): interpolates the samples, analytic rates
     * agree with central differences */
    w.nflap = 9;
    for (int j = 0; j < 9; j++) {
        double ph = 2 * LFI_AERO_PI * j / 9;
        w.flap_table_rad[j] = 0.3 * cos(ph) + 0.08 * sin(2 * ph) - 0.02 * cos(3 * ph);
    }
    LF_CHECK(create(&w, &wt, &e) == LF_OK);
    const double f = w.frequency_hz;
    for (int j = 0; j < 9; j++) {
        double b;
        lf_wing_flap(wt, j / (9 * f), 0, &b, NULL, NULL);
        LF_CHECK_NEAR(b, w.flap_table_rad[j], 1e-14);
    }
    const double h = 1e-6 / f;
    for (int j = 0; j < 7; j++) {
        double t = 0.0071 * j + 0.001, bp, bm, b, bd, bdd, dp, dm;
        lf_wing_flap(wt, t, 0, &b, &bd, &bdd);
        lf_wing_flap(wt, t + h, 0, &bp, &dp, NULL);
        lf_wing_flap(wt, t - h, 0, &bm, &dm, NULL);
        LF_CHECK_REL(bd, (bp - bm) / (2 * h), 1e-7);
        LF_CHECK_REL(bdd, (dp - dm) / (2 * h), 1e-6);
    }
    lf_wing_free(wt);
    lf_wing_free(ws);
}

/* The paper's weight determination, eq. (11): 1/2 0.873 1.25 10^2 0.0121 = 0.660 N. */
static void test_size(void)
{
    double W, V;
    lf_error e;
    LF_CHECK(lf_size_weight(0.873, 1.25, 10, 0.0121, &W, &e) == LF_OK);
    LF_CHECK_NEAR(W, 0.66020625, 1e-12);
    LF_CHECK_NEAR(W, 0.660, 5e-4);
    LF_CHECK(lf_size_speed(0.873, 1.25, 0.660, 0.0121, &V, &e) == LF_OK);
    LF_CHECK_NEAR(V, 9.99844, 1e-5);
    LF_CHECK(lf_size_speed(0.873, 1.25, W, 0.0121, &V, &e) == LF_OK);
    LF_CHECK_NEAR(V, 10, 1e-12);
    /* the 66 g of Table 1 (0.647 N) needs 9.90 m/s */
    LF_CHECK(lf_size_speed(0.873, 1.25, 0.066 * 9.81, 0.0121, &V, &e) == LF_OK);
    LF_CHECK_NEAR(V, 9.90300, 1e-5);
    LF_CHECK(lf_size_weight(0.873, 1.25, 10, 0, &W, &e) == LF_EINVAL);
    LF_CHECK(strstr(e.msg, "area") != NULL);
    LF_CHECK(lf_size_speed(0.873, 1.25, -1, 0.0121, &V, &e) == LF_EINVAL);
    LF_CHECK(strstr(e.msg, "weight_N = -1") != NULL);
}

/* The paper's MST case: f 15 Hz, U 10 m/s, elliptical AR 4.8, 12 strips per wing. */
static void test_paper_case(void)
{
    for (int ext = 0; ext < 2; ext++) {
        lf_wing_def w;
        lf_air_def a;
        lf_mst_def m;
        lf_wing_default(&w);
        lf_air_default(&a);
        lf_mst_default(&m);
        a.density_kg_m3 = 1.25;
        m.dynamic_stall = ext;
        lf_wing *wg;
        lf_error e;
        LF_CHECK(lf_wing_create(&w, &a, &m, &wg, &e) == LF_OK);
        lf_aero_case_def c;
        lf_aero_case_default(&c);
        LF_CHECK(c.speed_m_s == 10 && w.frequency_hz == 15 && w.strips == 12);
        lf_aero_summary s;
        LF_CHECK(lf_aero_run(wg, &c, &s, NULL, &e) == LF_OK);
        fprintf(stderr,
                "paper case (dynamic_stall %s): CL %.4f CT %.4f L %.4f N T %.5f N P %.4f W "
                "eta %.3f; |L| max downstroke %.4f N, upstroke %.4f N; min attached %.2f; k_root "
                "%.3f\n",
                ext ? "on" : "off", s.CL_mean, s.CT_mean, s.mean_lift_N, s.mean_thrust_N,
                s.mean_power_W, s.efficiency, s.lift_down_amp_N, s.lift_up_amp_N,
                s.min_attached_fraction, s.reduced_frequency_root);
        LF_CHECK(s.lift_down_amp_N > 1.5 * s.lift_up_amp_N);
        LF_CHECK(s.lift_max_N > -s.lift_min_N);
        LF_CHECK(s.min_attached_fraction < 0.5); /* the downstroke stalls, as in the paper */
        LF_CHECK(s.mean_lift_N > 0 && s.mean_power_W > 0);
        LF_CHECK(s.cycle_change < 1e-3);
        lf_wing_free(wg);
    }
}

int main(void)
{
    LF_RUN(test_planform_elliptical);
    LF_RUN(test_planform_others);
    LF_RUN(test_bad_input);
    LF_RUN(test_eval_validation);
    LF_RUN(test_every_row_checked);
    LF_RUN(test_config_keys);
    LF_RUN(test_flap_table);
    LF_RUN(test_size);
    LF_RUN(test_paper_case);
    LF_TEST_MAIN_END();
}
