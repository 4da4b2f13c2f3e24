/* SPDX-License-Identifier: MIT */
/* The only file of the CLI that includes cJSON (the library's JSON producers are in src/api).
 * cli_json is a cJSON node. */
#include "json.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static cJSON *C(cli_json *j)
{
    return (cJSON *)j;
}

static cJSON *number_or_null(double v)
{
    return isfinite(v) ? cJSON_CreateNumber(v) : cJSON_CreateNull();
}

cli_json *cli_json_object(void)
{
    return (cli_json *)cJSON_CreateObject();
}

void cli_json_free(cli_json *j)
{
    cJSON_Delete(C(j));
}

void cli_json_num(cli_json *obj, const char *key, double v)
{
    cJSON_AddItemToObject(C(obj), key, number_or_null(v));
}

void cli_json_int(cli_json *obj, const char *key, long v)
{
    cJSON_AddItemToObject(C(obj), key, cJSON_CreateNumber((double)v));
}

void cli_json_bool(cli_json *obj, const char *key, int v)
{
    cJSON_AddItemToObject(C(obj), key, cJSON_CreateBool(v ? 1 : 0));
}

void cli_json_str(cli_json *obj, const char *key, const char *s)
{
    cJSON_AddItemToObject(C(obj), key, s ? cJSON_CreateString(s) : cJSON_CreateNull());
}

void cli_json_null(cli_json *obj, const char *key)
{
    cJSON_AddItemToObject(C(obj), key, cJSON_CreateNull());
}

cli_json *cli_json_child(cli_json *obj, const char *key)
{
    cJSON *c = cJSON_CreateObject();
    cJSON_AddItemToObject(C(obj), key, c);
    return (cli_json *)c;
}

cli_json *cli_json_array(cli_json *obj, const char *key)
{
    cJSON *c = cJSON_CreateArray();
    cJSON_AddItemToObject(C(obj), key, c);
    return (cli_json *)c;
}

void cli_json_num_array(cli_json *obj, const char *key, const double *v, int n)
{
    cli_json *a = cli_json_array(obj, key);
    for (int i = 0; i < n; i++) {
        cli_json_push_num(a, v[i]);
    }
}

void cli_json_push_num(cli_json *arr, double v)
{
    cJSON_AddItemToArray(C(arr), number_or_null(v));
}

void cli_json_push_str(cli_json *arr, const char *s)
{
    cJSON_AddItemToArray(C(arr), cJSON_CreateString(s ? s : ""));
}

cli_json *cli_json_push_object(cli_json *arr)
{
    cJSON *c = cJSON_CreateObject();
    cJSON_AddItemToArray(C(arr), c);
    return (cli_json *)c;
}

cli_json *cli_json_push_array(cli_json *arr)
{
    cJSON *c = cJSON_CreateArray();
    cJSON_AddItemToArray(C(arr), c);
    return (cli_json *)c;
}

int cli_json_print(const cli_json *j, FILE *out)
{
    char *s = cJSON_Print((const cJSON *)j);
    if (!s) {
        return -1;
    }
    int rc = (fputs(s, out) < 0 || fputc('\n', out) == EOF) ? -1 : 0;
    free(s);
    return rc;
}

char *cli_json_to_string(const cli_json *j)
{
    return cJSON_PrintUnformatted((const cJSON *)j);
}

cli_json *cli_json_parse(const char *text)
{
    return (cli_json *)cJSON_Parse(text);
}

static cli_json_kind kind_of(const cJSON *c, double *v)
{
    if (!c) {
        return LF_JSON_ABSENT;
    }
    if (cJSON_IsNull(c)) {
        return LF_JSON_NULL;
    }
    if (cJSON_IsNumber(c)) {
        if (v) {
            *v = c->valuedouble;
        }
        return LF_JSON_NUMBER;
    }
    if (cJSON_IsBool(c)) {
        if (v) {
            *v = cJSON_IsTrue(c) ? 1.0 : 0.0;
        }
        return LF_JSON_BOOL;
    }
    return LF_JSON_OTHER;
}

cli_json_kind cli_json_lookup(const cli_json *j, const char *path, double *v)
{
    const cJSON *c = (const cJSON *)j;
    char key[256];
    const char *p = path;
    while (c && *p) {
        const char *dot = strchr(p, '.');
        size_t n = dot ? (size_t)(dot - p) : strlen(p);
        if (n == 0 || n >= sizeof key || !cJSON_IsObject(c)) {
            return LF_JSON_ABSENT;
        }
        memcpy(key, p, n);
        key[n] = '\0';
        c = cJSON_GetObjectItemCaseSensitive(c, key);
        p = dot ? dot + 1 : p + n;
        if (dot && *p == '\0') {
            return LF_JSON_ABSENT;
        }
    }
    return c == (const cJSON *)j ? LF_JSON_ABSENT : kind_of(c, v);
}

int cli_json_get_nums(const cli_json *j, const char *key, double *v, int cap)
{
    const cJSON *a = cJSON_GetObjectItemCaseSensitive((const cJSON *)j, key);
    if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) > cap) {
        return -1;
    }
    int n = 0;
    const cJSON *e = NULL;
    cJSON_ArrayForEach(e, a)
    {
        if (!cJSON_IsNumber(e)) {
            return -1;
        }
        v[n++] = e->valuedouble;
    }
    return n;
}

const char *cli_json_get_str(const cli_json *j, const char *key)
{
    const cJSON *s = cJSON_GetObjectItemCaseSensitive((const cJSON *)j, key);
    return cJSON_IsString(s) ? s->valuestring : NULL;
}

static void leaves(const cJSON *o, char *path, size_t len, size_t cap,
                   void (*fn)(const char *, cli_json_kind, void *), void *user)
{
    const cJSON *c = NULL;
    cJSON_ArrayForEach(c, o)
    {
        if (!c->string) {
            continue;
        }
        int w = snprintf(path + len, cap - len, "%s%s", len ? "." : "", c->string);
        if (w < 0 || (size_t)w >= cap - len) {
            continue;
        }
        if (cJSON_IsObject(c)) {
            leaves(c, path, len + (size_t)w, cap, fn, user);
        } else {
            cli_json_kind k = kind_of(c, NULL);
            if (k == LF_JSON_NULL || k == LF_JSON_NUMBER || k == LF_JSON_BOOL) {
                fn(path, k, user);
            }
        }
        path[len] = '\0';
    }
}

void cli_json_leaves(const cli_json *j,
                     void (*fn)(const char *path, cli_json_kind kind, void *user), void *user)
{
    char path[512] = "";
    if (cJSON_IsObject((const cJSON *)j)) {
        leaves((const cJSON *)j, path, 0, sizeof path, fn, user);
    }
}

int cli_json_merge_text(cli_json *obj, const char *text)
{
    cJSON *src = text ? cJSON_Parse(text) : NULL;
    if (!cJSON_IsObject(src)) {
        cJSON_Delete(src);
        return -1;
    }
    while (src->child) {
        cJSON *item = cJSON_DetachItemViaPointer(src, src->child);
        char *key = item->string;
        item->string = NULL;
        cJSON_AddItemToObject(C(obj), key, item);
        cJSON_free(key);
    }
    cJSON_Delete(src);
    return 0;
}
