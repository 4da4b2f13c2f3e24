/* SPDX-License-Identifier: MIT */
/* The only file that includes cJSON. cli_json is a cJSON node. */
#include "json.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdlib.h>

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
