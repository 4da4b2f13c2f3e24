/* SPDX-License-Identifier: MIT */
/* The configuration system against a fixture table: defaults, INI parsing,
 * unit spellings, range/type errors naming file:line, key, value and range,
 * --set, the dump reading back to the same values, and the malformed-config
 * corpus under tests/data/config_bad (each file carries its expected error). */
#include <dirent.h>
#include <math.h>
#include <stdlib.h>

#include "leapflap/config.h"
#include "leapflap/model.h"
#include "lf_test.h"

typedef struct fix_def {
    double span_m;
    double amp_rad;
    double twist_rad_per_m;
    double mass_kg;
    double k_Nm_rad;
    int strips;
    int stall;
    int planform;
    double chords_m[8];
    int nchords;
} fix_def;

static const char *const k_planforms[] = {"elliptical", "rectangular", "tapered", NULL};

static const lf_param k_rows[] = {
    LF_R_DOUBLE_F("wing", "m", 0.45, 0, 10, fix_def, span_m, LF_PF_MIN_EXCL, "span, tip to tip"),
    LF_P_DOUBLE("wing", "amplitude_rad", "rad", 0.5, 0, 1.5, fix_def, amp_rad, "amplitude"),
    LF_R_DOUBLE("wing", "rad/m", 0, -10, 10, fix_def, twist_rad_per_m, "twist"),
    LF_R_DOUBLE("body", "kg", 0.055, 0, 10, fix_def, mass_kg, "body mass"),
    LF_R_DOUBLE("body", "N*m/rad", 1.6, 0, 10, fix_def, k_Nm_rad, "per radian"),
    LF_R_INT("wing", 12, 1, 200, fix_def, strips, "strips per wing"),
    LF_P_BOOL("mst", "dynamic_stall", 1, fix_def, stall, "extension on/off"),
    LF_R_ENUM("wing", 0, k_planforms, fix_def, planform, "planform"),
    LF_R_DLIST("wing", "m", 0, 1, fix_def, chords_m, nchords, 8, "chord table"),
};
static const lf_param_table k_table = {"fixture", k_rows, sizeof k_rows / sizeof k_rows[0]};

static fix_def g_def; /* test fixture storage (test programs only) */

static void setup(lf_config *cfg)
{
    lf_config_init(cfg);
    lf_error err;
    LF_CHECK(lf_config_bind(cfg, &k_table, &g_def, &err) == LF_OK);
}

static void test_defaults(void)
{
    lf_config cfg;
    setup(&cfg);
    LF_CHECK_NEAR(g_def.span_m, 0.45, 0);
    LF_CHECK(g_def.strips == 12);
    LF_CHECK(g_def.stall == 1);
    LF_CHECK(g_def.planform == 0);
    LF_CHECK(g_def.nchords == 0);
}

static void test_parse_and_units(void)
{
    lf_config cfg;
    lf_error err;
    setup(&cfg);
    const char *ini = "; comment\n# another\n[wing]\nspan_mm = 300 ; inline comment\n"
                      "amplitude_deg = 30\ntwist_deg_per_m = 10\nstrips = 24\n"
                      "planform = Rectangular\nchords_mm = 10, 20,30\n[body]\nmass_g = 66\n"
                      "[mst]\ndynamic_stall = off\n";
    LF_CHECK(lf_config_load_string(&cfg, ini, "t.ini", &err) == LF_OK);
    LF_CHECK_NEAR(g_def.span_m, 0.3, 1e-15);
    LF_CHECK_NEAR(g_def.amp_rad, M_PI / 6, 1e-15);
    LF_CHECK_NEAR(g_def.twist_rad_per_m, 10 * M_PI / 180, 1e-15);
    LF_CHECK_NEAR(g_def.mass_kg, 0.066, 1e-15);
    LF_CHECK(g_def.strips == 24);
    LF_CHECK(g_def.planform == 1);
    LF_CHECK(g_def.stall == 0);
    LF_CHECK(g_def.nchords == 3);
    LF_CHECK_NEAR(g_def.chords_m[2], 0.03, 1e-15);
    double v = 0;
    LF_CHECK(lf_config_get(&cfg, "wing", "span_mm", &v, &err) == LF_OK);
    LF_CHECK_NEAR(v, 300, 1e-12);
}

/* Expect failure with every fragment present in the message. */
static void expect_error(const char *ini, lf_status code, const char *f1, const char *f2,
                         const char *f3)
{
    lf_config cfg;
    lf_error err;
    setup(&cfg);
    lf_error_clear(&err);
    lf_status s = lf_config_load_string(&cfg, ini, "bad.ini", &err);
    LF_CHECK(s == code);
    const char *frags[] = {f1, f2, f3};
    for (int i = 0; i < 3; i++) {
        if (frags[i] && !strstr(err.msg, frags[i])) {
            fprintf(stderr, "message '%s' lacks '%s'\n", err.msg, frags[i]);
            LF_CHECK(0);
        }
    }
}

static void test_errors(void)
{
    expect_error("[wing]\nspan_m = -1\n", LF_EINVAL, "bad.ini:2", "span_m = -1", "(0, 10]");
    expect_error("[wing]\n\nspan_m = nan\n", LF_EINVAL, "bad.ini:3", "not a finite number", NULL);
    expect_error("[wing]\nspan_m = inf\n", LF_EINVAL, "bad.ini:2", "not a finite number", NULL);
    expect_error("[wing]\nspan_m = 0.3m\n", LF_EINVAL, "bad.ini:2", "not a number", NULL);
    expect_error("[wing]\nspam_m = 1\n", LF_ENOTFOUND, "bad.ini:2", "unknown key 'spam_m'",
                 "[wing]");
    expect_error("[wign]\nspan_m = 1\n", LF_ENOTFOUND, "bad.ini:2", "unknown section [wign]", NULL);
    expect_error("[wing]\nstrips = 2.5\n", LF_EINVAL, "bad.ini:2", "not an integer", "[1, 200]");
    expect_error("[wing]\nstrips = 0\n", LF_EINVAL, "bad.ini:2", "out of range", "[1, 200]");
    expect_error("[wing]\nplanform = round\n", LF_EINVAL, "bad.ini:2", "unknown choice",
                 "elliptical, rectangular, tapered");
    expect_error("[mst]\ndynamic_stall = maybe\n", LF_EINVAL, "bad.ini:2", "not a boolean", NULL);
    expect_error("[wing]\nspan_m =\n", LF_EINVAL, "bad.ini:2", "empty value", NULL);
    expect_error("span_m = 1\n", LF_EINVAL, "bad.ini:1", "before any [section]", NULL);
    expect_error("[wing]\nthis line has no equals sign\n", LF_EINVAL, "bad.ini:2", "syntax error",
                 NULL);
    expect_error("[wing\nspan_m = 1\n", LF_EINVAL, "bad.ini:1", "syntax error", NULL);
    {
        lf_config cfg;
        lf_error err;
        setup(&cfg);
        g_def.nchords = 3;
        LF_CHECK(lf_config_load_string(&cfg, "[wing]\nchords_m =\n", "e.ini", &err) == LF_OK);
        LF_CHECK(g_def.nchords == 0); /* an empty list is a valid list */
    }
    /* a per-radian unit is not an angle: no _deg spelling for it */
    expect_error("[body]\nk_Nm_deg = 1\n", LF_ENOTFOUND, "bad.ini:2", "unknown key 'k_Nm_deg'",
                 NULL);
    expect_error("[wing]\nspan_m = 0.3\n  strips = 3\n", LF_EINVAL, "bad.ini:3",
                 "indented line continues [wing] span_m", NULL);
    expect_error("[wing]\nchords_m = 0.1,,0.2\n", LF_EINVAL, "bad.ini:2", "value 2", NULL);
    expect_error("[wing]\nchords_m = .1,.2,.3,.4,.5,.6,.7,.8,.9\n", LF_EINVAL, "more than 8", NULL,
                 NULL);
    expect_error("[wing]\namplitude_deg = 100\n", LF_EINVAL, "amplitude_deg = 100", "out of range",
                 "85.9");
    /* an over-long line is an error, not a silent split */
    char longline[600];
    snprintf(longline, sizeof longline, "[wing]\nspan_m = 0.%0500d\n", 1);
    expect_error(longline, LF_EINVAL, "bad.ini:2", "line too long", NULL);
}

/* Numbers are decimal; overflow and underflow are out of range; a key in
 * another unit shows its range in that unit and in SI. */
/* lf_parse_decimal reads a number as a key's value is read (the CLI's numeric options) */
static void test_parse_decimal(void)
{
    double v = 0;
    const char *why = NULL;
    LF_CHECK(lf_parse_decimal(" 1.5e-3 ", &v, &why) == LF_OK && v == 1.5e-3);
    LF_CHECK(lf_parse_decimal("-2", &v, &why) == LF_OK && v == -2);
    static const struct {
        const char *s, *why;
    } bad[] = {{"0x10", "hexadecimal"},
               {"1e999", "too large to represent"},
               {"1e-400", "too small to represent"},
               {"nan", "not a finite number"},
               {"inf", "not a finite number"},
               {"abc", "not a number"},
               {"1.5x", "not a number"},
               {"", "not a number"}};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        v = 7;
        why = NULL;
        LF_CHECK(lf_parse_decimal(bad[i].s, &v, &why) == LF_EINVAL);
        LF_CHECK(why && strstr(why, bad[i].why) != NULL);
        LF_CHECK(v == 7); /* untouched on error */
    }
    LF_CHECK(lf_parse_decimal(NULL, &v, &why) == LF_EINVAL);
}

static void test_numbers(void)
{
    expect_error("[wing]\nspan_m = 1e999\n", LF_EINVAL, "bad.ini:2: [wing] span_m = 1e999",
                 "out of range: too large to represent", "(allowed: (0, 10] m)");
    expect_error("[wing]\nspan_m = -1e999\n", LF_EINVAL, "span_m = -1e999",
                 "too large to represent", "(0, 10] m");
    expect_error("[wing]\nspan_m = 1e-400\n", LF_EINVAL, "bad.ini:2: [wing] span_m = 1e-400",
                 "out of range: nonzero but too small to represent", "(allowed: (0, 10] m)");
    expect_error("[wing]\nstrips = 1e999\n", LF_EINVAL, "strips = 1e999", "too large",
                 "(allowed: [1, 200])");
    expect_error("[wing]\nstrips = 0x10\n", LF_EINVAL, "bad.ini:2: [wing] strips = 0x10",
                 "not a decimal number", "[1, 200]");
    expect_error("[wing]\nspan_m = 0x1p-2\n", LF_EINVAL, "span_m = 0x1p-2", "not a decimal number",
                 NULL);
    expect_error("[wing]\nspan_m = -0X.8\n", LF_EINVAL, "not a decimal number", NULL, NULL);
    expect_error("[wing]\nchords_m = 0.1, 0x10\n", LF_EINVAL, "value 2 '0x10'",
                 "not a decimal number", "each in [0, 1] m");
    expect_error("[wing]\nchords_m = 0.1, 1e999\n", LF_EINVAL, "value 2", "too large", NULL);
    expect_error("[wing]\nspan_m = infinity\n", LF_EINVAL, "not a finite number", NULL, NULL);
    expect_error("[wing]\nspan_m = 1e\n", LF_EINVAL, "span_m = 1e: not a number", NULL, NULL);
    expect_error("[wing]\nspan_m = .\n", LF_EINVAL, "span_m = .: not a number", NULL, NULL);
    /* the range of a key written in another unit is given in that unit and in SI */
    expect_error("[wing]\namplitude_deg = 100\n", LF_EINVAL, "out of range",
                 "(allowed: [0, 85.94366926962348] deg = [0, 1.5] rad)", NULL);
    expect_error("[wing]\namplitude_deg = 20=3\n", LF_EINVAL, "amplitude_deg = 20=3: not a number",
                 "[0, 85.94366926962348] deg = [0, 1.5] rad", NULL);
    expect_error("[wing]\nspan_mm = 2e4\n", LF_EINVAL, "(allowed: (0, 10000] mm = (0, 10] m)", NULL,
                 NULL);
    expect_error("[wing]\ntwist_deg_per_m =\n", LF_EINVAL, "empty value", "deg/m = [-10, 10] rad/m",
                 NULL);
    expect_error("[wing]\nchords_mm = 1, 2000\n", LF_EINVAL, "value 2 = 2000 out of range",
                 "each in [0, 1000] mm = [0, 1] m", NULL);
    expect_error("[wing]\nspan_m = 20\n", LF_EINVAL, "(allowed: (0, 10] m)", NULL, NULL);
    lf_config cfg;
    lf_error err;
    setup(&cfg);
    LF_CHECK(lf_config_set(&cfg, "wing.amplitude_deg=20=3", &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "--set: [wing] amplitude_deg = 20=3: not a number (allowed: [0, "
                             "85.94366926962348] deg = [0, 1.5] rad)") != NULL);
    /* decimal spellings that are fine */
    LF_CHECK(lf_config_load_string(&cfg, "[wing]\nspan_m = +.5e-0\nstrips = 1E2\n", "ok.ini",
                                   &err) == LF_OK);
    LF_CHECK(g_def.span_m == 0.5 && g_def.strips == 100);
    LF_CHECK(lf_config_load_string(&cfg, "[wing]\nspan_m = 7.\namplitude_rad = 0e-999\n", "ok.ini",
                                   &err) == LF_OK);
    LF_CHECK(g_def.span_m == 7.0 && g_def.amp_rad == 0.0);
}

/* Inline comments start with ';' or '#' after white space. */
static void test_inline_comments(void)
{
    lf_config cfg;
    lf_error err;
    setup(&cfg);
    LF_CHECK(lf_config_load_string(&cfg,
                                   "[wing] # the wing\nspan_m = 0.3 # metres\n"
                                   "strips = 24\t# strips\nplanform = tapered # a choice\n"
                                   "chords_m = 0.1, 0.2, # more below\n  0.3 ; and the last\n"
                                   "# a comment line\n[mst]\ndynamic_stall = off # on/off\n",
                                   "c.ini", &err) == LF_OK);
    LF_CHECK_NEAR(g_def.span_m, 0.3, 0);
    LF_CHECK(g_def.strips == 24 && g_def.planform == 2 && g_def.stall == 0);
    LF_CHECK(g_def.nchords == 3 && g_def.chords_m[2] == 0.3);
    /* '#' not after white space is part of the value */
    expect_error("[wing]\nspan_m = 0.3#metres\n", LF_EINVAL, "bad.ini:2",
                 "span_m = 0.3#metres: not a number", NULL);
    /* a value that is all comment is empty */
    expect_error("[wing]\nspan_m = # metres\n", LF_EINVAL, "bad.ini:2", "span_m has an empty value",
                 NULL);
}

/* A parameter given twice in one input, under any spelling, is an error
 * naming both lines; later inputs may override earlier ones. */
static void test_duplicates(void)
{
    expect_error("[wing]\nspan_m = 0.3\nstrips = 3\nspan_m = 0.4\n", LF_EINVAL,
                 "bad.ini:4: [wing] span_m is given twice (first on line 2)", NULL, NULL);
    expect_error("[wing]\namplitude_deg = 10\n[body]\nmass_g = 5\n[wing]\namplitude_rad = 0.1\n",
                 LF_EINVAL, "bad.ini:6: [wing] amplitude_rad",
                 "same parameter as amplitude_deg on line 2", NULL);
    expect_error("[wing]\nspan_mm = 300\nspan_cm = 30\n", LF_EINVAL, "bad.ini:3", "span_cm",
                 "span_mm on line 2");
    expect_error("[wing]\nchords_m = 0.1,\n  0.2\nchords_m = 0.3\n", LF_EINVAL,
                 "bad.ini:4: [wing] chords_m is given twice (first on line 2)", NULL, NULL);
    lf_config cfg;
    lf_error err;
    setup(&cfg);
    /* the same key in different sections, and a list over several lines, are not repeats */
    LF_CHECK(lf_config_load_string(&cfg,
                                   "[wing]\nchords_m = 0.1, 0.2,\n  0.3,\n  0.4\n"
                                   "[body]\nmass_kg = 0.1\n[wing]\nspan_m = 0.2\n",
                                   "a.ini", &err) == LF_OK);
    LF_CHECK(g_def.nchords == 4);
    /* a second input overrides the first */
    LF_CHECK(lf_config_load_string(&cfg, "[wing]\nspan_mm = 250\n", "b.ini", &err) == LF_OK);
    LF_CHECK_NEAR(g_def.span_m, 0.25, 1e-15);
    LF_CHECK(lf_config_set(&cfg, "wing.span_m=0.5", &err) == LF_OK);
    LF_CHECK(lf_config_set(&cfg, "wing.span_m=0.6", &err) == LF_OK);
    LF_CHECK_NEAR(g_def.span_m, 0.6, 0);
}

/* Write @p n bytes to a fresh temporary file; its path goes to @p path. */
static int write_temp(char *path, size_t pathlen, const char *bytes, size_t n)
{
    snprintf(path, pathlen, "/tmp/lf_test_config_XXXXXX");
    int fd = mkstemp(path);
    if (fd < 0) {
        return -1;
    }
    FILE *fp = fdopen(fd, "wb");
    if (!fp) {
        return -1;
    }
    size_t w = fwrite(bytes, 1, n, fp);
    return (fclose(fp) == 0 && w == n) ? 0 : -1;
}

static void expect_file_error(const char *bytes, size_t n, const char *line_suffix,
                              const char *frag)
{
    char path[64], where[128];
    LF_CHECK(write_temp(path, sizeof path, bytes, n) == 0);
    snprintf(where, sizeof where, "%s%s", path, line_suffix);
    lf_config cfg;
    lf_error err;
    setup(&cfg);
    lf_error_clear(&err);
    LF_CHECK(lf_config_load_file(&cfg, path, &err) != LF_OK);
    if (!strstr(err.msg, where) || !strstr(err.msg, frag)) {
        fprintf(stderr, "message '%s' lacks '%s' or '%s'\n", err.msg, where, frag);
        LF_CHECK(0);
    }
    remove(path);
}

/* Files: not a directory, no NUL bytes, at most 1 MiB, devices end. */
static void test_files(void)
{
    lf_config cfg;
    lf_error err;
    setup(&cfg);
    LF_CHECK(lf_config_load_file(&cfg, "/tmp", &err) == LF_EIO);
    LF_CHECK(strstr(err.msg, "/tmp: is a directory") != NULL);

    static const char nul_value[] = "[wing]\nspan_m = 0.3\0garbage\n";
    expect_file_error(nul_value, sizeof nul_value - 1, ":2:", "contains a NUL byte");
    static const char nul_late[] = "[wing]\nspan_m = 0.3\nstrips = 4\n\n\0";
    expect_file_error(nul_late, sizeof nul_late - 1, ":5:", "contains a NUL byte");
    char *zeros = calloc(100000, 1);
    LF_CHECK(zeros != NULL);
    if (zeros) {
        expect_file_error(zeros, 100000, ":1:", "contains a NUL byte");
        free(zeros);
    }
    /* an error before the NUL is reported first */
    static const char bad_then_nul[] = "[wing]\nspan_m = -1\n\0";
    expect_file_error(bad_then_nul, sizeof bad_then_nul - 1, ":2:", "out of range");

    /* over 1 MiB: refused before reading */
    size_t big = (1u << 20) + 10;
    char *text = malloc(big);
    LF_CHECK(text != NULL);
    if (text) {
        for (size_t i = 0; i < big; i++) {
            text[i] = (i % 64 == 63) ? '\n' : (i % 64 == 0 ? ';' : 'x');
        }
        expect_file_error(text, big, ": 1048586 bytes", "too large for a configuration file");
        free(text);
    }
    /* a device never ends: the first NUL stops the reading */
    FILE *z = fopen("/dev/zero", "r");
    if (z) {
        fclose(z);
        setup(&cfg);
        LF_CHECK(lf_config_load_file(&cfg, "/dev/zero", &err) == LF_EINVAL);
        LF_CHECK(strstr(err.msg, "/dev/zero:1: contains a NUL byte") != NULL);
    }
    /* an empty file is an empty configuration */
    char path[64];
    LF_CHECK(write_temp(path, sizeof path, "", 0) == 0);
    setup(&cfg);
    LF_CHECK(lf_config_load_file(&cfg, path, &err) == LF_OK);
    LF_CHECK(g_def.span_m == 0.45);
    remove(path);
}

static void test_set(void)
{
    lf_config cfg;
    lf_error err;
    setup(&cfg);
    LF_CHECK(lf_config_set(&cfg, "wing.span_m=0.6", &err) == LF_OK);
    LF_CHECK_NEAR(g_def.span_m, 0.6, 0);
    LF_CHECK(lf_config_set(&cfg, "wing.amplitude_deg=45", &err) == LF_OK);
    LF_CHECK_NEAR(g_def.amp_rad, M_PI / 4, 1e-15);
    LF_CHECK(lf_config_set(&cfg, "wing.span_m", &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "section.key=value") != NULL);
    LF_CHECK(lf_config_set(&cfg, "span_m=3", &err) == LF_EINVAL);
    LF_CHECK(lf_config_set(&cfg, "wing.span_m=20", &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "--set") != NULL);
}

static void test_dump_roundtrip(void)
{
    lf_config cfg;
    lf_error err;
    setup(&cfg);
    LF_CHECK(
        lf_config_load_string(&cfg,
                              "[wing]\nspan_m=0.1234567890123\namplitude_deg=33.3\n"
                              "chords_m=0.1,0.2,0.3,0.4,\n  0.5, 0.6\n  0.7\nplanform=tapered\n",
                              "a.ini", &err) == LF_OK);
    fix_def before = g_def;
    char *buf = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&buf, &len);
    LF_CHECK(lf_config_dump(&cfg, mem) == LF_OK);
    fclose(mem);
    LF_CHECK(strstr(buf, "[wing]") && strstr(buf, "span_m = 0.1234567890123 ; [m] (0, 10]"));
    LF_CHECK(strstr(buf, "; span, tip to tip\n") != NULL);
    lf_config cfg2;
    setup(&cfg2); /* resets g_def to defaults */
    LF_CHECK(g_def.span_m == 0.45);
    LF_CHECK(lf_config_load_string(&cfg2, buf, "dump", &err) == LF_OK);
    LF_CHECK(memcmp(&before.span_m, &g_def.span_m, sizeof(double)) == 0);
    LF_CHECK(g_def.amp_rad == before.amp_rad);
    LF_CHECK(before.nchords == 7 && before.chords_m[6] == 0.7);
    LF_CHECK(g_def.nchords == 7 && g_def.chords_m[1] == before.chords_m[1] &&
             g_def.chords_m[6] == before.chords_m[6]);
    LF_CHECK(strstr(buf, "chords_m = 0.1, 0.2, 0.3, 0.4,\n    0.5, 0.6, 0.7\n") != NULL);
    LF_CHECK(g_def.planform == 2);
    free(buf);
}

/* A list count beyond the array's capacity (or negative) is never trusted:
 * the dump writes at most cap numbers and reports LF_EINVAL; formatting
 * into a NULL or zero-length buffer writes nothing. */
static void test_dump_bad_count(void)
{
    lf_config cfg;
    setup(&cfg);
    for (int i = 0; i < 8; i++) {
        g_def.chords_m[i] = 0.125 * (i + 1);
    }
    g_def.nchords = 9; /* one past chords_m[8]: would read nchords itself */
    char *buf = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&buf, &len);
    LF_CHECK(lf_config_dump(&cfg, mem) == LF_EINVAL);
    fclose(mem);
    LF_CHECK(buf &&
             strstr(buf, "chords_m = 0.125, 0.25, 0.375, 0.5,\n    0.625, 0.75, 0.875, 1\n"));
    free(buf);
    const lf_param *p = lf_config_find(&cfg, "wing", "chords_m", NULL, NULL);
    LF_CHECK(p != NULL);
    char val[256];
    lf_param_format(p, &g_def, val, sizeof val);
    LF_CHECK(strcmp(val, "0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875, 1") == 0);
    g_def.nchords = -5;
    lf_param_format(p, &g_def, val, sizeof val);
    LF_CHECK(val[0] == '\0');
    buf = NULL;
    mem = open_memstream(&buf, &len);
    LF_CHECK(lf_config_dump(&cfg, mem) == LF_EINVAL);
    fclose(mem);
    LF_CHECK(buf && strstr(buf, "chords_m =\n"));
    free(buf);
    /* n == 0 and NULL: nothing written, no crash */
    char one = 'x';
    lf_param_format(p, &g_def, &one, 0);
    LF_CHECK(one == 'x');
    lf_param_format(p, &g_def, NULL, 0);
    const lf_param *span = lf_config_find(&cfg, "wing", "span_m", NULL, NULL);
    lf_param_format(span, &g_def, &one, 0);
    LF_CHECK(one == 'x');
    lf_param_format(span, &g_def, NULL, 0);
    lf_param_format(span, &g_def, &one, 1);
    LF_CHECK(one == '\0');
}

/* Each file in tests/data/config_bad/ starts with "; expect: <fragment>" and
 * must fail to load against the full model with that fragment in the message. */
static void test_bad_corpus(void)
{
    const char *dir = LF_SOURCE_DIR "/tests/data/config_bad";
    DIR *d = opendir(dir);
    LF_CHECK(d != NULL);
    if (!d) {
        return;
    }
    static lf_model model;
    int nfiles = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (!strstr(e->d_name, ".ini")) {
            continue;
        }
        char path[1024], expect[256] = "";
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        FILE *fp = fopen(path, "r");
        if (!fp || !fgets(expect, sizeof expect, fp)) {
            LF_CHECK(0);
            if (fp) {
                fclose(fp);
            }
            continue;
        }
        fclose(fp);
        char *frag = strstr(expect, "expect:");
        LF_CHECK(frag != NULL);
        if (!frag) {
            continue;
        }
        frag += 7;
        while (*frag == ' ') {
            frag++;
        }
        frag[strcspn(frag, "\r\n")] = '\0';
        lf_config cfg;
        lf_error err;
        lf_error_clear(&err);
        LF_CHECK(lf_model_init(&model, &cfg, &err) == LF_OK);
        lf_status s = lf_config_load_file(&cfg, path, &err);
        int ok = s != LF_OK && strstr(err.msg, frag) != NULL;
        if (!ok) {
            fprintf(stderr, "%s: status %d, message '%s', expected '%s'\n", e->d_name, s, err.msg,
                    frag);
        }
        LF_CHECK(ok);
        nfiles++;
    }
    closedir(d);
    LF_CHECK(nfiles >= 8);
}

int main(void)
{
    LF_RUN(test_defaults);
    LF_RUN(test_parse_and_units);
    LF_RUN(test_errors);
    LF_RUN(test_parse_decimal);
    LF_RUN(test_numbers);
    LF_RUN(test_inline_comments);
    LF_RUN(test_duplicates);
    LF_RUN(test_files);
    LF_RUN(test_set);
    LF_RUN(test_dump_roundtrip);
    LF_RUN(test_dump_bad_count);
    LF_RUN(test_bad_corpus);
    LF_TEST_MAIN_END();
}
