/* SPDX-License-Identifier: MIT */
/* The embedding API (include/leapflap/embed.h): lf_init, lf_free and the session, an
 * lf_model with its bound lf_config on the heap (the config points into the model, so
 * the pair never moves). */
#include "leapflap/embed.h"

#include "api_internal.h"
#include "leapflap/config.h"
#include "leapflap/model.h"

#include <gsl/gsl_errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct lf_session {
    lf_model m;
    lf_config cfg;
};

void lf_init(void)
{
    gsl_set_error_handler_off();
}

void lf_free(void *p)
{
    free(p);
}

lf_status lf_session_create(const char *config_path, lf_session **out, lf_error *err)
{
    *out = NULL;
    lf_session *s = calloc(1, sizeof *s);
    if (!s) {
        return lf_error_set(err, LF_ENOMEM, "session: out of memory for the model (%zu bytes)",
                            sizeof *s);
    }
    lf_status st = lf_model_init(&s->m, &s->cfg, err);
    if (st == LF_OK && config_path) {
        st = lf_config_load_file(&s->cfg, config_path, err);
    }
    if (st != LF_OK) {
        free(s);
        return st;
    }
    *out = s;
    return LF_OK;
}

void lf_session_free(lf_session *s)
{
    free(s);
}

lf_status lf_session_clone(const lf_session *s, lf_session **out, lf_error *err)
{
    *out = NULL;
    lf_session *c = malloc(sizeof *c);
    if (!c) {
        return lf_error_set(err, LF_ENOMEM, "session: out of memory for the model (%zu bytes)",
                            sizeof *c);
    }
    c->m = s->m;
    lf_status st = lf_model_bind(&c->m, &c->cfg, err);
    if (st != LF_OK) {
        free(c);
        return st;
    }
    *out = c;
    return LF_OK;
}

lf_status lf_session_set(lf_session *s, const char *assignment, lf_error *err)
{
    return lf_config_set(&s->cfg, assignment, err);
}

lf_status lf_session_load_string(lf_session *s, const char *text, const char *name, lf_error *err)
{
    return lf_config_load_string(&s->cfg, text, name, err);
}

lf_status lf_session_config_dump(const lf_session *s, char **text, lf_error *err)
{
    return lf_config_dump_buf(&s->cfg, text, NULL, err);
}

lf_status lf_session_get(const lf_session *s, const char *key, double *value, lf_error *err)
{
    const char *dot = key ? strchr(key, '.') : NULL;
    char section[128];
    if (!dot || (size_t)(dot - key) >= sizeof section) {
        return lf_error_set(err, LF_EINVAL, "key '%s': expected section.key", key ? key : "");
    }
    memcpy(section, key, (size_t)(dot - key));
    section[dot - key] = '\0';
    return lf_config_get(&s->cfg, section, dot + 1, value, err);
}

const lf_model *lfi_api_session_model(const lf_session *s)
{
    return &s->m;
}
