/* SPDX-License-Identifier: MIT */
/* The embedding API (include/leapflap/embed.h) and the buffer writers: the buffers hold
 * the bytes the FILE * writers write, a session gives what the stage functions give, and
 * bad input leaves a session as it was. The CLI comparison is in tests/python. */
#include "leapflap/leapflap.h"
#include "lf_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PAPER LF_SOURCE_DIR "/examples/paper.ini"

/* What @p write_fn wrote into a temporary file, malloc'd. */
static char *file_text(FILE *f)
{
    long n = ftell(f);
    rewind(f);
    char *t = calloc((size_t)n + 1, 1);
    if (t && fread(t, 1, (size_t)n, f) != (size_t)n) {
        t[0] = '\0';
    }
    fclose(f);
    return t;
}

static void test_config_dump_buf(void)
{
    lf_init();
    lf_init(); /* idempotent */
    lf_free(NULL);
    static lf_model m;
    lf_config cfg;
    lf_error err;
    LF_CHECK(lf_model_init(&m, &cfg, &err) == LF_OK);
    LF_CHECK(lf_config_load_file(&cfg, PAPER, &err) == LF_OK);
    FILE *f = tmpfile();
    LF_CHECK(f && lf_config_dump(&cfg, f) == LF_OK);
    char *want = file_text(f);
    char *got = NULL;
    size_t len = 0;
    LF_CHECK(lf_config_dump_buf(&cfg, &got, &len, &err) == LF_OK);
    LF_CHECK(got && want && strcmp(got, want) == 0 && len == strlen(want) && len > 1000);
    lf_free(got);
    /* the session's dump is the same text */
    lf_session *s = NULL;
    LF_CHECK(lf_session_create(PAPER, &s, &err) == LF_OK);
    LF_CHECK(lf_session_config_dump(s, &got, &err) == LF_OK && strcmp(got, want) == 0);
    lf_free(got);
    lf_session_free(s);
    free(want);
}

static void test_sweep_buf(void)
{
    lf_error err;
    lf_session *sess = NULL;
    LF_CHECK(lf_session_create(PAPER, &sess, &err) == LF_OK);
    static lf_model m;
    lf_config cfg;
    LF_CHECK(lf_model_init(&m, &cfg, &err) == LF_OK && lf_config_load_file(&cfg, PAPER, &err) == 0);
    lf_case_eval ev;
    LF_CHECK(lf_sweep_stage_eval(LF_SWEEP_STAGE_LEAP, &ev, &err) == LF_OK);
    lf_sweep *sw = NULL;
    LF_CHECK(lf_sweep_create(&m, &sw, &err) == LF_OK);
    LF_CHECK(lf_sweep_add_vary(sw, "spring.stiffness_Nm_per_radian=1.5,2", &err) == LF_OK);
    LF_CHECK(lf_sweep_prepare(sw, &err) == LF_OK && lf_sweep_ncases(sw) == 2);
    lf_case_result res[2];
    double *met = calloc(2 * (size_t)ev.nmetrics, sizeof *met);
    LF_CHECK(lf_sweep_run(sw, &ev, 0, 2, 1, res, met, &err) == LF_OK);
    FILE *f = tmpfile();
    lf_sweep_write_header(sw, &ev, f);
    for (long i = 0; i < 2; i++) {
        lf_sweep_write_row(sw, &ev, i, &res[i], met + i * ev.nmetrics, f);
    }
    char *want = file_text(f);
    char *h = NULL, *r0 = NULL, *r1 = NULL;
    size_t nh = 0;
    LF_CHECK(lf_sweep_write_header_buf(sw, &ev, &h, &nh, &err) == LF_OK && nh == strlen(h));
    LF_CHECK(lf_sweep_write_row_buf(sw, &ev, 0, &res[0], met, &r0, NULL, &err) == LF_OK);
    LF_CHECK(lf_sweep_write_row_buf(sw, &ev, 1, &res[1], met + ev.nmetrics, &r1, NULL, &err) ==
             LF_OK);
    char all[8192];
    snprintf(all, sizeof all, "%s%s%s", h, r0, r1);
    LF_CHECK(strcmp(all, want) == 0);
    /* the session's whole sweep: the same text */
    const char *vary[] = {"spring.stiffness_Nm_per_radian=1.5,2"};
    char *csv = NULL;
    LF_CHECK(lf_session_sweep(sess, "leap", vary, 1, 2, &csv, &err) == LF_OK);
    LF_CHECK(csv && strcmp(csv, want) == 0);
    lf_free(csv);
    const char *badv[] = {"spring.stiffness_Nm_per_radian=-1"};
    LF_CHECK(lf_session_sweep(sess, "leap", badv, 1, 1, &csv, &err) == LF_EINVAL && !csv);
    LF_CHECK(strstr(err.msg, "stiffness_Nm_per_radian") != NULL);
    LF_CHECK(lf_session_sweep(sess, "nonsense", vary, 1, 1, &csv, &err) != LF_OK && !csv);
    lf_free(h);
    lf_free(r0);
    lf_free(r1);
    free(want);
    free(met);
    lf_sweep_free(sw);
    lf_session_free(sess);
}

static void test_session_leap(void)
{
    lf_error err;
    lf_session *s = NULL, *c = NULL;
    LF_CHECK(lf_session_create(NULL, &s, &err) == LF_OK);
    LF_CHECK(lf_session_load_string(s, "[spring]\nstiffness_Nm_per_radian = 2\n", "inline", &err) ==
             LF_OK);
    double k = 0.0;
    LF_CHECK(lf_session_get(s, "spring.stiffness_Nm_per_radian", &k, &err) == LF_OK && k == 2.0);
    char *json = NULL;
    double *tab = NULL;
    size_t n = 0;
    LF_CHECK(lf_session_leap(s, &json, &tab, &n, &err) == LF_OK);
    int nc = lf_leap_series_ncols();
    LF_CHECK(nc == 29 && strcmp(lf_leap_series_name(0), "t_s") == 0 &&
             lf_leap_series_name(nc) == NULL && lf_leap_series_name(-1) == NULL);
    LF_CHECK(n > 100 && tab && json && strstr(json, "\"lifted_off\":\ttrue") != NULL);
    int mono = 1;
    for (size_t i = 1; i < n; i++) {
        mono &= tab[i * (size_t)nc] >= tab[(i - 1) * (size_t)nc]; /* a phase change repeats t */
    }
    LF_CHECK(mono && tab[(n - 1) * (size_t)nc] > tab[0]);
    /* the same run through the stage functions: the same result members */
    static lf_model m;
    lf_config cfg;
    LF_CHECK(lf_model_init(&m, &cfg, &err) == LF_OK);
    LF_CHECK(lf_config_set(&cfg, "spring.stiffness_Nm_per_radian=2", &err) == LF_OK);
    size_t cap = lf_leap_samples_bound(&m.leap);
    lf_leap_sample *sm = malloc(cap * sizeof *sm);
    lf_leap_opts lo;
    lf_leap_opts_default(&lo);
    lo.samples = sm;
    lo.samples_cap = cap;
    lf_leap_result r;
    LF_CHECK(lf_leap_run(&m.leg, &m.body, &m.spring, &m.leap, &lo, &r, &err) == LF_OK);
    LF_CHECK(r.nsamples == n && tab[(n - 1) * (size_t)nc] == sm[n - 1].t_s);
    char *members = NULL;
    LF_CHECK(lf_leap_result_json(&r, &m.spring, &members, &err) == LF_OK);
    char speed[64];
    snprintf(speed, sizeof speed, "\"liftoff_speed_m_s\":%.17g", r.liftoff_speed_m_s);
    LF_CHECK(members && strncmp(strstr(members, "\"liftoff_speed_m_s\""), speed, 20) == 0);
    free(sm);
    lf_free(members);
    /* a refused value leaves the session as it was; the clone is an equal copy */
    LF_CHECK(lf_session_set(s, "spring.stiffness_Nm_per_radian=-1", &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "(0, 10000]") != NULL);
    LF_CHECK(lf_session_set(s, "nosuch.key=1", &err) != LF_OK && strstr(err.msg, "nosuch"));
    LF_CHECK(lf_session_get(s, "nodot", &k, &err) == LF_EINVAL);
    LF_CHECK(lf_session_clone(s, &c, &err) == LF_OK);
    char *again = NULL, *cloned = NULL;
    LF_CHECK(lf_session_leap(s, &again, NULL, NULL, &err) == LF_OK && strcmp(again, json) == 0);
    LF_CHECK(lf_session_leap(c, &cloned, NULL, NULL, &err) == LF_OK && strcmp(cloned, json) == 0);
    lf_free(again);
    lf_free(cloned);
    lf_free(json);
    lf_free(tab);
    lf_session_free(c);
    lf_session_free(s);
    /* a file that is not there: the parser's message, no session */
    s = (lf_session *)&k;
    LF_CHECK(lf_session_create(LF_SOURCE_DIR "/no-such.ini", &s, &err) != LF_OK && s == NULL);
    LF_CHECK(strstr(err.msg, "no-such.ini") != NULL);
    lf_session_free(NULL);
}

int main(void)
{
    LF_RUN(test_config_dump_buf);
    LF_RUN(test_sweep_buf);
    LF_RUN(test_session_leap);
    LF_TEST_MAIN_END();
}
