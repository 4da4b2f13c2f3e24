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
/* Print formatted JSON plus a newline. 0 on success. */
int cli_json_print(const cli_json *j, FILE *out);
/* Malloc'd compact text (caller frees with free()). */
char *cli_json_to_string(const cli_json *j);

#endif
