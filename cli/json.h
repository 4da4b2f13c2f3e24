/* SPDX-License-Identifier: MIT */
/* The CLI's JSON output, behind one small interface (implemented with cJSON).
 * Non-finite numbers are written as null, never as invalid JSON. */
#ifndef LF_JSON_H
#define LF_JSON_H

#include <stdio.h>

typedef struct cli_json cli_json; /* a JSON object or array node */

cli_json *cli_json_object(void); /* new root object */
void cli_json_free(cli_json *j); /* free a root and all children */
void cli_json_num(cli_json *obj, const char *key, double v);
void cli_json_int(cli_json *obj, const char *key, long v);
void cli_json_bool(cli_json *obj, const char *key, int v);
void cli_json_str(cli_json *obj, const char *key, const char *s);
void cli_json_null(cli_json *obj, const char *key);
cli_json *cli_json_child(cli_json *obj, const char *key); /* new child object */
cli_json *cli_json_array(cli_json *obj, const char *key); /* new child array */
void cli_json_num_array(cli_json *obj, const char *key, const double *v, int n);
void cli_json_push_num(cli_json *arr, double v); /* append to an array */
void cli_json_push_str(cli_json *arr, const char *s);
cli_json *cli_json_push_object(cli_json *arr); /* append a new object */
cli_json *cli_json_push_array(cli_json *arr);  /* append a new array */
/* Append every member of the JSON object @p text (a library builder's output, e.g.
 * lf_leap_result_json) to @p obj, in order. 0 on success, -1 if @p text is not an object. */
int cli_json_merge_text(cli_json *obj, const char *text);
/* Print formatted JSON plus a newline. 0 on success. */
int cli_json_print(const cli_json *j, FILE *out);
/* Malloc'd compact text (caller frees with free()). */
char *cli_json_to_string(const cli_json *j);

/* Reading (leapflap optimize: metrics of a run, its journal). */
typedef enum cli_json_kind {
    LF_JSON_ABSENT = 0, /* no such item */
    LF_JSON_NULL,       /* null (e.g. a steady-state speed when none was reached) */
    LF_JSON_NUMBER,
    LF_JSON_BOOL,
    LF_JSON_OTHER /* string, object or array */
} cli_json_kind;
cli_json *cli_json_parse(const char *text); /* a new root, or NULL if the text is not JSON */
/* The item at a dotted path of objects ("steady.climb_rate_m_s"): its kind and, for a
 * number or a boolean (1/0), its value in *v. */
cli_json_kind cli_json_lookup(const cli_json *j, const char *path, double *v);
/* The numbers of the array under @p key into v[0..cap-1]: their count, or -1 when the
 * item is absent, not an array, longer than cap or holds anything but numbers. */
int cli_json_get_nums(const cli_json *j, const char *key, double *v, int cap);
/* The string under @p key, or NULL. */
const char *cli_json_get_str(const cli_json *j, const char *key);
/* Call fn for every number, boolean or null inside nested objects, with its dotted
 * path, in document order (arrays are not entered). */
void cli_json_leaves(const cli_json *j,
                     void (*fn)(const char *path, cli_json_kind kind, void *user), void *user);

#endif
