/* SPDX-License-Identifier: MIT */
/* Buffer variants of the library's FILE * writers (config.h, sweep.h): the same bytes,
 * written through open_memstream into memory the caller frees with lf_free. One
 * mechanism for all, so a buffer never differs from the file. */
#include "leapflap/config.h"
#include "leapflap/embed.h"
#include "leapflap/sweep.h"

#include <stdio.h>
#include <stdlib.h>

typedef struct memout {
    FILE *fp;
    char *buf;
    size_t len;
} memout;

static lf_status mem_open(memout *mo, char **text, lf_error *err)
{
    *text = NULL;
    mo->buf = NULL;
    mo->len = 0;
    mo->fp = open_memstream(&mo->buf, &mo->len);
    return mo->fp ? LF_OK : lf_error_set(err, LF_ENOMEM, "buffer writer: out of memory");
}

/* Close the stream; on success hand the text over, otherwise free it. */
static lf_status mem_close(memout *mo, lf_status st, char **text, size_t *len, lf_error *err)
{
    int bad = fclose(mo->fp) != 0;
    if (bad && st == LF_OK) {
        st = lf_error_set(err, LF_ENOMEM, "buffer writer: out of memory");
    }
    if (st != LF_OK || bad) {
        free(mo->buf);
        return st;
    }
    *text = mo->buf;
    if (len) {
        *len = mo->len;
    }
    return LF_OK;
}

lf_status lf_config_dump_buf(const lf_config *cfg, char **text, size_t *len, lf_error *err)
{
    memout mo;
    lf_status st = mem_open(&mo, text, err);
    if (st != LF_OK) {
        return st;
    }
    st = lf_config_dump(cfg, mo.fp);
    if (st != LF_OK) {
        lf_error_set(err, st, "config dump: %s (a list count outside its capacity)",
                     lf_status_name(st));
    }
    return mem_close(&mo, st, text, len, err);
}

lf_status lf_sweep_write_header_buf(const lf_sweep *s, const lf_case_eval *ev, char **text,
                                    size_t *len, lf_error *err)
{
    memout mo;
    lf_status st = mem_open(&mo, text, err);
    if (st != LF_OK) {
        return st;
    }
    st = lf_sweep_write_header(s, ev, mo.fp);
    if (st != LF_OK) {
        lf_error_set(err, st, "sweep CSV header: %s", lf_status_name(st));
    }
    return mem_close(&mo, st, text, len, err);
}

lf_status lf_sweep_write_row_buf(const lf_sweep *s, const lf_case_eval *ev, long i,
                                 const lf_case_result *res, const double *metrics, char **text,
                                 size_t *len, lf_error *err)
{
    memout mo;
    lf_status st = mem_open(&mo, text, err);
    if (st != LF_OK) {
        return st;
    }
    st = lf_sweep_write_row(s, ev, i, res, metrics, mo.fp);
    if (st != LF_OK) {
        lf_error_set(err, st, "sweep CSV row %ld: %s", i, lf_status_name(st));
    }
    return mem_close(&mo, st, text, len, err);
}
