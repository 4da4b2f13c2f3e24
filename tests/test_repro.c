/* SPDX-License-Identifier: MIT */
/* The reproduction module (include/leapflap/repro.h): the comparison rule
 * against hand-worked numbers, the verdict vocabulary, the row table; the
 * ballistic leap against the leap stage run on its own and against the
 * projectile formula z + vz^2 / (2 g) (the wings are off, nothing but gravity
 * acts in the air); the one definition of a no-leap lift-off against the
 * height the simulator's airborne test uses (the report's former definition)
 * and the paper's §6.1 outcome; and the run's rows when a case leaves the
 * paper's inputs. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "leapflap/leap.h"
#include "leapflap/model.h"
#include "leapflap/repro.h"
#include "lf_test.h"

static lf_model g_m;

static void test_verdict_names(void)
{
    const char *want[LF_NVERDICTS] = {"reproduced", "differs", "cannot be reproduced",
                                      "not computed", "inputs differ"};
    for (int v = 0; v < LF_NVERDICTS; v++) {
        LF_CHECK(strcmp(lf_verdict_name((lf_verdict)v), want[v]) == 0);
    }
    LF_CHECK(strcmp(lf_verdict_name((lf_verdict)LF_NVERDICTS), "?") == 0);
    LF_CHECK(strcmp(lf_verdict_name((lf_verdict)-1), "?") == 0);
}

/* lf_repro_row_compare against numbers worked by hand. */
static void test_row_compare(void)
{
    lf_repro_table t = {0};
    lf_repro_row *w = lf_repro_row_add(&t, "§6.1", "peak launch velocity", "m/s");
    LF_CHECK(w && strcmp(w->id, "R01") == 0 && w->verdict == LF_VERDICT_NOT_COMPUTED);
    LF_CHECK(w && isnan(w->paper) && isnan(w->ours) && isnan(w->diff) && isnan(w->rel));
    /* 11 against 10 within 10 %: the boundary |11 - 10| = 0.1 x 10 counts as reproduced */
    lf_repro_row_compare(w, 10.0, 11.0, 0.10, 3, LF_VERDICT_DIFFERS);
    LF_CHECK(w->verdict == LF_VERDICT_REPRODUCED);
    LF_CHECK(strcmp(w->paper_text, "10 m/s") == 0 && strcmp(w->ours_text, "11 m/s") == 0);
    LF_CHECK(strcmp(w->diff_text, "+1 m/s (+10.0 %)") == 0);
    LF_CHECK_NEAR(w->diff, 1.0, 0.0);
    LF_CHECK_NEAR(w->rel, 0.1, 0.0);
    LF_CHECK(strcmp(w->criterion, "reproduced if within 10 %") == 0);
    /* 8.5 against 10: outside, the verdict given for that case */
    w = lf_repro_row_add(&t, "", "x", "J");
    lf_repro_row_compare(w, 10.0, 8.5, 0.10, 3, LF_VERDICT_CANNOT);
    LF_CHECK(w->verdict == LF_VERDICT_CANNOT && strcmp(w->diff_text, "-1.5 J (-15.0 %)") == 0);
    /* no result: not computed, never a number */
    w = lf_repro_row_add(&t, "", "y", "s");
    lf_repro_row_compare(w, 0.005, NAN, 0.10, 3, LF_VERDICT_DIFFERS);
    LF_CHECK(w->verdict == LF_VERDICT_NOT_COMPUTED && strcmp(w->ours_text, "not computed") == 0);
    LF_CHECK(isnan(w->ours) && w->diff_text[0] == '\0');
    /* a paper value of 0 has a difference but no relative one */
    w = lf_repro_row_add(&t, "", "z", "1");
    lf_repro_row_compare(w, 0.0, 0.25, 0.10, 3, LF_VERDICT_DIFFERS);
    LF_CHECK(isnan(w->rel) && strcmp(w->diff_text, "+0.25") == 0);
    LF_CHECK(w->verdict == LF_VERDICT_DIFFERS);
    /* numbers: no "-0", no "nan" */
    char b[32];
    LF_CHECK(strcmp(lf_repro_num(b, sizeof b, -0.0, 3), "0") == 0);
    LF_CHECK(strcmp(lf_repro_num(b, sizeof b, NAN, 3), "\u2014") == 0);
    LF_CHECK(strcmp(lf_repro_num(b, sizeof b, 12.345, 3), "12.3") == 0);
    /* notes: sentences joined by a space; a full note stops growing, terminated */
    lf_repro_row_note(w, "One.");
    lf_repro_row_note(w, "Two %d.", 2);
    LF_CHECK(strcmp(w->note, "One. Two 2.") == 0);
    for (int i = 0; i < 200; i++) {
        lf_repro_row_note(w, "A sentence of some length to fill the note.");
    }
    LF_CHECK(strlen(w->note) < sizeof w->note && strlen(w->note) > sizeof w->note - 60);
    lf_repro_row_note(NULL, "ignored");
    /* the table grows past its first allocation, ids in order */
    for (int i = t.n; i < 100; i++) {
        LF_CHECK(lf_repro_row_add(&t, "", "q", "") != NULL);
    }
    LF_CHECK(t.n == 100 && strcmp(t.r[99].id, "R100") == 0 && strcmp(t.r[3].id, "R04") == 0);
    lf_repro_table_free(&t);
    LF_CHECK(t.n == 0 && t.r == NULL);
}

/* The ballistic leap: the leap stage's own run, and the wings-off flight as a projectile. */
static void test_ballistic(void)
{
    static lf_repro_ballistic b;
    lf_error err;
    lf_error_clear(&err);
    LF_CHECK(lf_repro_ballistic_run(&g_m, &b, &err) == LF_OK && b.ran && b.leap_ran);
    LF_CHECK(b.leap_n > 10 && b.n > 10 && b.leap_s && b.s);
    /* the same leap as the leap stage's, run without samples */
    lf_leap_opts lo;
    lf_leap_opts_default(&lo);
    lf_leap_result l;
    LF_CHECK(lf_leap_run(&g_m.leg, &g_m.body, &g_m.spring, &g_m.leap, &lo, &l, &err) == LF_OK);
    LF_CHECK(l.lifted_off && b.leap.lifted_off);
    LF_CHECK(l.liftoff_speed_m_s == b.leap.liftoff_speed_m_s);
    LF_CHECK(l.stance_time_s == b.leap.stance_time_s && l.apex_height_m == b.leap.apex_height_m);
    /* the pipeline's leap is the leap stage's */
    LF_CHECK(b.res.lifted_off);
    LF_CHECK_REL(b.res.liftoff_speed_m_s, l.liftoff_speed_m_s, 1e-9);
    /* no aerodynamics: the highest point is the projectile's, z + vz^2 / (2 g) */
    double apex = l.z_m + l.vz_m_s * l.vz_m_s / (2.0 * LF_G0);
    printf("ballistic: lift-off %.4f m/s, apex %.5f m (projectile %.5f m), flight max z %.5f m\n",
           l.liftoff_speed_m_s, l.apex_height_m, apex, b.res.flight.max_z_m);
    LF_CHECK_REL(b.res.flight.max_z_m, apex, 1e-3);
    lf_repro_ballistic_free(&b);
    LF_CHECK(b.s == NULL && b.leap_s == NULL);
    lf_repro_ballistic_free(&b); /* idempotent */
}

/* The no-leap lift-off count: the flight stage's outcome, and what it implies in height. */
static void test_noleap(void)
{
    static lf_model m;
    static lf_repro_noleap nl;
    lf_error err;
    lf_error_clear(&err);
    m = g_m;
    m.run.no_leap_count = 3;
    m.run.no_leap_min_hz = 6.0;
    m.run.no_leap_max_hz = 18.0;
    m.run.no_leap_time_s = 1.0;
    LF_CHECK(lf_repro_noleap_run(&m, &nl, &err) == LF_OK && nl.ran && nl.n == 3);
    LF_CHECK_NEAR(nl.f[1], 12.0, 1e-12);
    int count = 0;
    for (int i = 0; i < nl.n; i++) {
        count += nl.outcome[i] != LF_OUT_NO_LIFTOFF;
        LF_CHECK(lf_repro_noleap_lifted(&nl, i) == (nl.outcome[i] != LF_OUT_NO_LIFTOFF));
    }
    LF_CHECK(nl.lifted == count);
    /* the paper's §6.1: the wings alone do not lift the 66 g vehicle; the report's former
     * definition (a rise above [flight] liftoff_height_m) agrees run by run, and the wings
     * carry less than the weight (cycle mean) */
    LF_CHECK(nl.lifted == 0);
    for (int i = 0; i < nl.n; i++) {
        LF_CHECK((nl.height[i] > m.flight.liftoff_height_m) == lf_repro_noleap_lifted(&nl, i));
        LF_CHECK(nl.carry[i] < 1.0);
    }
    /* a frequency that cannot run is reported with its value, and the case did not run */
    m = g_m;
    m.run.no_leap_count = 2;
    m.flight.rtol = -1.0; /* refused by the flight stage's validation */
    LF_CHECK(lf_repro_noleap_run(&m, &nl, &err) == LF_EINVAL && !nl.ran);
    LF_CHECK(strstr(nl.why, "at 1 Hz: ") == nl.why && strstr(err.msg, "rtol") != NULL);
    printf("no leap, refused: %s\n", err.msg);
}

/* The run's rows: one per quantity of each case, the paper's values kept when a case
 * leaves the paper's inputs, and then no agreement claimed. */
static void test_table(void)
{
    static lf_model m;
    static lf_repro_results res;
    m = g_m;
    m.run.t_end_s = 2.0;
    m.run.case1_liftoff_m_s = 9.5; /* not the paper's 8.8 m/s */
    m.run.case1b_liftoff_m_s = 0;  /* not wanted */
    memset(&res, 0, sizeof res);
    res.have_ballistic = 1;
    LF_CHECK(lf_repro_ballistic_run(&m, &res.bal, NULL) == LF_OK);
    lf_paper_case pcs[LF_PAPER_NCASES];
    LF_CHECK(lf_paper_cases(&m.run, pcs) == 2);
    for (int k = 0; k < LF_PAPER_NCASES; k++) {
        res.c[k].pc = pcs[k];
        res.c[k].wanted = pcs[k].liftoff_m_s > 0;
        if (res.c[k].wanted) {
            LF_CHECK(lf_repro_case_fly(&m, 0, &res.c[k]) == 1);
        }
    }
    lf_repro_table t = {0};
    lf_error err;
    LF_CHECK(lf_repro_table_build(&m, &res, &t, &err) == LF_OK);
    LF_CHECK(t.n == 5 + 3 + 3); /* ballistic; case1 and case2, three rows each */
    int moved = 0, paper = 0;
    for (int i = 0; i < t.n; i++) {
        const lf_repro_row *r = &t.r[i];
        if (strcmp(r->case_id, "case1") == 0) {
            moved++;
            LF_CHECK(r->verdict == LF_VERDICT_INPUTS_DIFFER);
            LF_CHECK(strstr(r->note, "lift-off 9.5 m/s (the paper's 8.8 m/s)") != NULL);
        } else if (strcmp(r->case_id, "case2") == 0) {
            paper++;
            LF_CHECK(r->verdict != LF_VERDICT_INPUTS_DIFFER);
        }
        LF_CHECK(r->note[0] || r->verdict == LF_VERDICT_REPRODUCED);
    }
    LF_CHECK(moved == 3 && paper == 3);
    /* the paper column: the paper's lift-off speed, not the one flown */
    LF_CHECK(t.r[7].paper == LF_PAPER_C1_LIFTOFF_M_S && strstr(t.r[7].quantity, "lift-off"));
    LF_CHECK(t.r[5].paper == LF_PAPER_C1_SPEED_M_S && t.r[6].paper == LF_PAPER_C1_CLIMB_M_S);
    lf_repro_table_free(&t);
    lf_repro_ballistic_free(&res.bal);
    for (int k = 0; k < LF_PAPER_NCASES; k++) {
        lf_repro_case_free(&res.c[k]);
    }
}

int main(void)
{
    lf_config cfg;
    lf_error err;
    if (lf_model_init(&g_m, &cfg, &err) != LF_OK) {
        fprintf(stderr, "model: %s\n", err.msg);
        return 1;
    }
    LF_RUN(test_verdict_names);
    LF_RUN(test_row_compare);
    LF_RUN(test_ballistic);
    LF_RUN(test_noleap);
    LF_RUN(test_table);
    LF_TEST_MAIN_END();
}
