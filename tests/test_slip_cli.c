/* SPDX-License-Identifier: MIT */
/* The sliding foot through the CLI: `leapflap leap` reports the slide in its JSON (always) and
 * leap.csv (three columns, only with slip = coulomb, so slip = off keeps its bytes); the JSON
 * agrees with the library's result; bad keys exit 2 naming the key; `export mjcf` writes the
 * contact model (no pins, the level constraint). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "leapflap/leap.h"
#include "lf_test.h"

static char g_out[1 << 20];

/* Run a shell command, capture stdout (and stderr with 2>&1 in cmd); return the exit code. */
static int sh(const char *cmd)
{
    g_out[0] = '\0';
    FILE *p = popen(cmd, "r");
    if (!p) {
        return -1;
    }
    size_t n = fread(g_out, 1, sizeof g_out - 1, p);
    g_out[n] = '\0';
    int st = pclose(p);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static double json_num(const char *key)
{
    char pat[100];
    snprintf(pat, sizeof pat, "\"%s\":", key);
    const char *s = strstr(g_out, pat);
    if (!s) {
        fprintf(stderr, "no key %s in the JSON\n", key);
        return NAN;
    }
    s += strlen(pat);
    while (*s == ' ' || *s == '\t') {
        s++;
    }
    return strtod(s, NULL);
}

/* the JSON string value of @p key is @p val */
static int json_str_is(const char *key, const char *val)
{
    char pat[100];
    snprintf(pat, sizeof pat, "\"%s\":", key);
    const char *s = strstr(g_out, pat);
    if (!s) {
        return 0;
    }
    s += strlen(pat);
    while (*s == ' ' || *s == '\t') {
        s++;
    }
    return *s == '"' && strncmp(s + 1, val, strlen(val)) == 0 && s[1 + strlen(val)] == '"';
}

#define CLI LF_CLI_PATH " "
#define PAPER " --config " LF_SOURCE_DIR "/examples/paper.ini"

static void test_json(void)
{
    LF_CHECK(sh(CLI "leap" PAPER " --json") == 0);
    LF_CHECK(json_str_is("slip_model", "off"));
    LF_CHECK(json_num("slip_distance_m") == 0.0);
    LF_CHECK(sh(CLI "leap" PAPER " --set leap.slip=coulomb --set leap.friction=1 --json") == 0);
    LF_CHECK(json_str_is("slip_model", "coulomb"));
    double d = json_num("slip_distance_m"), T = json_num("slip_duration_s");
    double v = json_num("liftoff_speed_m_s"), Ef = json_num("friction_loss_J");
    /* the library on the same vehicle */
    lf_leg_def leg;
    lf_body_def body;
    lf_spring_def sp;
    lf_leap_def lp;
    lf_leg_default(&leg);
    lf_body_default(&body);
    lf_spring_default(&sp);
    lf_leap_default(&lp);
    leg.joint_mass_kg = 1.33298e-3; /* paper.ini */
    lp.slip = LF_SLIP_COULOMB;
    lp.friction = 1.0;
    lf_leap_result r;
    lf_error err;
    LF_CHECK(lf_leap_run(&leg, &body, &sp, &lp, NULL, &r, &err) == LF_OK);
    printf("CLI mu = 1: slip %.6f mm in %.4f ms, lift-off %.6f m/s, friction %.6f J (library "
           "%.6f mm, %.4f ms, %.6f m/s, %.6f J)\n",
           1e3 * d, 1e3 * T, v, Ef, 1e3 * r.slip_distance_m, 1e3 * r.slip_duration_s,
           r.liftoff_speed_m_s, r.friction_loss_J);
    LF_CHECK_REL(d, r.slip_distance_m, 1e-9);
    LF_CHECK_REL(T, r.slip_duration_s, 1e-9);
    LF_CHECK_REL(v, r.liftoff_speed_m_s, 1e-9);
    LF_CHECK_REL(Ef, r.friction_loss_J, 1e-9);
    LF_CHECK(json_num("slip_phases") == 1.0);
}

static void test_csv(void)
{
    char dir[64] = "/tmp/leapflap_slip_cli_XXXXXX";
    LF_CHECK(mkdtemp(dir) != NULL);
    char cmd[1000];
    snprintf(cmd, sizeof cmd,
             "rm -rf %s && " CLI "leap" PAPER " --set leap.slip=coulomb --set leap.friction=0.5 "
             "--no-figures --quiet --out %s >/dev/null && head -1 %s/leap.csv",
             dir, dir, dir);
    LF_CHECK(sh(cmd) == 0);
    LF_CHECK(strstr(g_out, ",h_kg_m2_s,slip_m,slip_speed_m_s,sliding\n") != NULL);
    /* the last stance row: sliding, slipped back */
    snprintf(cmd, sizeof cmd, "awk -F, '$2 == 0 {last = $0} END {print last}' %s/leap.csv", dir);
    LF_CHECK(sh(cmd) == 0);
    const char *c = strrchr(g_out, ',');
    LF_CHECK(c && c[1] == '1');
    snprintf(cmd, sizeof cmd,
             "rm -rf %s && " CLI "leap" PAPER " --no-figures --quiet --out %s >/dev/null && "
             "head -1 %s/leap.csv",
             dir, dir, dir);
    LF_CHECK(sh(cmd) == 0);
    LF_CHECK(strstr(g_out, ",mu_rad,h_kg_m2_s\n") != NULL && !strstr(g_out, "slip_m"));
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    LF_CHECK(sh(cmd) == 0);
}

static void test_bad_input(void)
{
    LF_CHECK(sh(CLI "leap" PAPER " --set leap.slip=sometimes --json 2>&1") == 2);
    LF_CHECK(strstr(g_out, "slip") && strstr(g_out, "coulomb"));
    LF_CHECK(sh(CLI "leap" PAPER " --set leap.friction_kinetic_ratio=0 --json 2>&1") == 2);
    LF_CHECK(strstr(g_out, "friction_kinetic_ratio") != NULL);
    LF_CHECK(sh(CLI "leap" PAPER " --set leap.friction_kinetic_ratio=1.2 --json 2>&1") == 2);
}

static void test_mjcf(void)
{
    LF_CHECK(sh(CLI "export mjcf" PAPER " --set leap.slip=coulomb --set leap.friction=0.5 "
                    "--stdout") == 0);
    LF_CHECK(strstr(g_out, "foot_level") != NULL && strstr(g_out, "toe_hold") == NULL);
    LF_CHECK(strstr(g_out, "name=\"toe\" type=\"sphere\"") &&
             strstr(g_out, "friction=\"0.5 0.005 0.0001\""));
    LF_CHECK(sh(CLI "export mjcf" PAPER " --stdout") == 0);
    LF_CHECK(strstr(g_out, "toe_hold") != NULL && strstr(g_out, "foot_level") == NULL);
}

int main(void)
{
    LF_RUN(test_json);
    LF_RUN(test_csv);
    LF_RUN(test_bad_input);
    LF_RUN(test_mjcf);
    LF_TEST_MAIN_END();
}
