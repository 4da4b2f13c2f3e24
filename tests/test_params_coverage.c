/* SPDX-License-Identifier: MIT */
/* Every byte of every definition struct is described by exactly one parameter-table row
 * or is padding, and every member of lf_model has a section (src/model/model.c); the
 * default functions zero what no row describes. Padding is what the compiler says it is
 * (GCC's __builtin_clear_padding), not what the table implies. */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "config/config_internal.h"
#include "leapflap/model.h"
#include "lf_test.h"
#include "model/model_internal.h"

#if defined(__has_builtin)
#if __has_builtin(__builtin_clear_padding)
#define HAVE_CLEAR_PADDING 1
#endif
#endif

/* pad[i] = 1 where byte i of lf_model is padding. */
static void model_padding(unsigned char *pad)
{
#ifdef HAVE_CLEAR_PADDING
    static lf_model m; /* large: not on the stack */
    memset(&m, 0xff, sizeof m);
    __builtin_clear_padding(&m);
    const unsigned char *b = (const unsigned char *)&m;
    for (size_t i = 0; i < sizeof m; i++) {
        pad[i] = b[i] == 0;
    }
#else
    (void)pad; /* filled by the gap rule in test_coverage */
#endif
}

/* Marks the bytes of row @p p in @p cov (per byte: the number of rows covering it). */
static void mark(const char *where, const lf_param *p, size_t size, unsigned char *cov)
{
    size_t off[2] = {p->offset, p->count_offset}, len[2] = {0, 0};
    switch (p->type) {
    case LF_PT_DOUBLE: len[0] = sizeof(double); break;
    case LF_PT_INT:
    case LF_PT_BOOL:
    case LF_PT_ENUM: len[0] = sizeof(int); break;
    case LF_PT_DLIST:
        len[0] = (size_t)p->cap * sizeof(double);
        len[1] = sizeof(int);
        break;
    }
    LF_CHECK(len[0] > 0);
    for (int k = 0; k < 2; k++) {
        if (len[k] == 0) {
            continue;
        }
        LF_CHECK(off[k] + len[k] <= size);
        if (off[k] + len[k] > size) {
            fprintf(stderr, "  %s %s: bytes %zu..%zu past the struct (%zu bytes)\n", where, p->key,
                    off[k], off[k] + len[k], size);
            continue;
        }
        for (size_t i = off[k]; i < off[k] + len[k]; i++) {
            cov[i]++;
        }
    }
}

static void test_coverage(void)
{
    static unsigned char pad[sizeof(lf_model)], cov[sizeof(lf_model)];
    memset(pad, 0, sizeof pad);
    memset(cov, 0, sizeof cov);
    model_padding(pad);
    size_t n;
    const lfi_model_section *sec = lfi_model_sections(&n);
    LF_CHECK(n >= 14);
    size_t rows = 0;
    for (size_t j = 0; j < n; j++) {
        LF_CHECK(sec[j].offset + sec[j].size <= sizeof(lf_model));
        for (size_t i = 0; i < sec[j].table->nrows; i++) {
            mark(sec[j].member, &sec[j].table->rows[i], sec[j].size, cov + sec[j].offset);
            rows++;
        }
    }
    LF_CHECK(rows > 150);
    /* the fields no table describes, each with its reason: lf_model's placeholder, and
     * slot 0 of the leg's per-link arrays (links are numbered LF_GROUND = 1 .. LF_ROCKER) */
    const struct {
        size_t offset, size;
    } unused[] = {
        {offsetof(lf_model, reserved_), sizeof(int)},
        {offsetof(lf_model, leg) + offsetof(lf_leg_def, od_m[0]), sizeof(double)},
        {offsetof(lf_model, leg) + offsetof(lf_leg_def, id_m[0]), sizeof(double)},
        {offsetof(lf_model, leg) + offsetof(lf_leg_def, point_mass_kg[0]), sizeof(double)},
        {offsetof(lf_model, leg) + offsetof(lf_leg_def, point_frac[0]), sizeof(double)},
    };
    for (size_t k = 0; k < sizeof unused / sizeof unused[0]; k++) {
        for (size_t i = 0; i < unused[k].size; i++) {
            cov[unused[k].offset + i]++;
        }
    }
    int bad = 0;
    for (size_t i = 0; i < sizeof(lf_model); i++) {
        int padding = pad[i];
#ifndef HAVE_CLEAR_PADDING
        /* without the compiler's word: an uncovered gap shorter than 8 bytes that ends on
         * an 8-byte boundary (the alignment of double, the widest field) is padding */
        if (!cov[i]) {
            size_t a = i, b = i;
            while (a > 0 && !cov[a - 1]) {
                a--;
            }
            while (b < sizeof(lf_model) && !cov[b]) {
                b++;
            }
            padding = b - a < 8 && b % 8 == 0;
        }
#endif
        const char *what = NULL;
        if (cov[i] > 1) {
            what = "described by more than one row";
        } else if (cov[i] == 1 && padding) {
            what = "padding, but described by a row";
        } else if (cov[i] == 0 && !padding) {
            what = "neither padding nor described by any row";
        }
        if (what && bad < 10) {
            const char *member = "(no section)";
            size_t rel = i;
            for (size_t j = 0; j < n; j++) {
                if (i >= sec[j].offset && i < sec[j].offset + sec[j].size) {
                    member = sec[j].member;
                    rel = i - sec[j].offset;
                }
            }
            fprintf(stderr, "  lf_model byte %zu (%s + %zu): %s\n", i, member, rel, what);
        }
        bad += what != NULL;
    }
    LF_CHECK(bad == 0);
}

/* The default function of every section, called on a struct full of 0xff: each byte a row
 * describes holds the row's default (as lf_param_defaults writes it), each other byte is 0. */
#define DEFAULT_FN(member_, fn_)                                                                   \
    static void d_##member_(void *p)                                                               \
    {                                                                                              \
        fn_(p);                                                                                    \
    }
DEFAULT_FN(air, lf_air_default)
DEFAULT_FN(wing, lf_wing_default)
DEFAULT_FN(mst, lf_mst_default)
DEFAULT_FN(aerocase, lf_aero_case_default)
DEFAULT_FN(size, lf_size_default)
DEFAULT_FN(leg, lf_leg_default)
DEFAULT_FN(body, lf_body_default)
DEFAULT_FN(spring, lf_spring_default)
DEFAULT_FN(leap, lf_leap_default)
DEFAULT_FN(flight, lf_flight_default)
DEFAULT_FN(tail, lf_tail_default)
DEFAULT_FN(drive, lf_drive_default)
DEFAULT_FN(trim, lf_trim_default)
DEFAULT_FN(run, lf_run_default)
DEFAULT_FN(control, lf_control_default)
#undef DEFAULT_FN
static const struct {
    const char *member;
    void (*fn)(void *);
} k_defaults[] = {
    {"air", d_air},   {"wing", d_wing},     {"mst", d_mst},         {"aerocase", d_aerocase},
    {"size", d_size}, {"leg", d_leg},       {"body", d_body},       {"spring", d_spring},
    {"leap", d_leap}, {"flight", d_flight}, {"tail", d_tail},       {"drive", d_drive},
    {"trim", d_trim}, {"run", d_run},       {"control", d_control},
};

static void test_defaults_zero_the_rest(void)
{
    size_t n;
    const lfi_model_section *sec = lfi_model_sections(&n);
    static _Alignas(max_align_t) unsigned char got[sizeof(lf_model)], want[sizeof(lf_model)];
    for (size_t j = 0; j < n; j++) {
        void (*fn)(void *) = NULL;
        for (size_t k = 0; k < sizeof k_defaults / sizeof k_defaults[0]; k++) {
            if (strcmp(k_defaults[k].member, sec[j].member) == 0) {
                fn = k_defaults[k].fn;
            }
        }
        LF_CHECK(fn != NULL); /* a new section adds its default function above */
        if (!fn) {
            fprintf(stderr, "  section %s: no default function in this test\n", sec[j].member);
            continue;
        }
        memset(got, 0xff, sec[j].size);
        fn(got);
        memset(want, 0, sec[j].size);
        lf_param_defaults(sec[j].table, want);
        int same = memcmp(got, want, sec[j].size) == 0;
        LF_CHECK(same);
        if (!same) {
            fprintf(stderr, "  section %s: the default function leaves other bytes\n",
                    sec[j].member);
        }
    }
}

int main(void)
{
    LF_RUN(test_coverage);
    LF_RUN(test_defaults_zero_the_rest);
    LF_TEST_MAIN_END();
}
