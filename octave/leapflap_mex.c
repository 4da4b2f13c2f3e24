/* SPDX-License-Identifier: MIT */
/* The MEX gateway of libleapflap for Octave and MATLAB (docs/octave.md): one entry point,
 * leapflap_mex(command, ...), behind the .m wrappers in this directory. Built with
 * `mkoctfile --mex` (Octave) or `mex` (MATLAB) from this one file.
 *
 *   leapflap_mex('version')                                -> char
 *   leapflap_mex('leap',   config, sets)                   -> [result struct, series matrix, names]
 *   leapflap_mex('config', config, sets)                   -> char (the `config dump` text)
 *   leapflap_mex('sweep',  config, sets, stage, vary, nthreads) -> char (sweep.csv text)
 *   leapflap_mex('json',   text)                           -> struct (JSON text decoded as below)
 *
 * config is a file name or '' (defaults); sets and vary are cell arrays of
 * 'section.key=value' strings. Every call makes its own session and frees it before
 * returning or raising an error, so an error leaves nothing behind. JSON objects
 * become structs, numbers doubles (parsed by strtod: the exact double the text names),
 * booleans logicals, null [] and strings char arrays. */
#include <cjson/cJSON.h>
#include <stdlib.h>
#include <string.h>

#include "leapflap/embed.h"
#include "mex.h"

#define TEXT_MAX 4096

/* Raise the library's message as an Octave/MATLAB error (after everything is freed). */
static void fail(lf_status st, const lf_error *err)
{
    char id[64], msg[LF_ERROR_MSG_SIZE + 64];
    snprintf(id, sizeof id, "leapflap:%s",
             st == LF_EINVAL || st == LF_EIO || st == LF_ENOTFOUND ? "input" : "failure");
    snprintf(msg, sizeof msg, "%s", err->msg);
    mexErrMsgIdAndTxt(id, "%s", msg);
}

static void get_text(const mxArray *a, char *buf, size_t n, const char *what)
{
    if (!mxIsChar(a) || mxGetString(a, buf, (mwSize)n) != 0) {
        mexErrMsgIdAndTxt("leapflap:input",
                          "leapflap: %s must be a string of at most %zu characters", what, n - 1);
    }
}

/* A new session from config (a file name or '') and the cell array of assignments sets.
 * On error: nothing is left allocated and the error is raised. */
static lf_session *open_session(const mxArray *config, const mxArray *sets)
{
    char path[TEXT_MAX], set[TEXT_MAX];
    get_text(config, path, sizeof path, "the configuration file");
    if (sets && !mxIsCell(sets) && !mxIsEmpty(sets)) {
        mexErrMsgIdAndTxt("leapflap:input",
                          "leapflap: the overrides must be a cell array of 'section.key=value'");
    }
    size_t nsets = sets && mxIsCell(sets) ? mxGetNumberOfElements(sets) : 0;
    for (size_t k = 0; k < nsets; k++) { /* check the types before anything is allocated */
        get_text(mxGetCell(sets, (mwIndex)k), set, sizeof set, "an override");
    }
    lf_error err;
    lf_error_clear(&err);
    lf_session *s = NULL;
    lf_status st = lf_session_create(path[0] ? path : NULL, &s, &err);
    for (size_t k = 0; k < nsets && st == LF_OK; k++) {
        mxGetString(mxGetCell(sets, (mwIndex)k), set, sizeof set);
        st = lf_session_set(s, set, &err);
    }
    if (st != LF_OK) {
        lf_session_free(s);
        fail(st, &err);
    }
    return s;
}

static mxArray *from_json(const cJSON *j)
{
    if (cJSON_IsObject(j)) {
        int n = cJSON_GetArraySize(j);
        const char **names = mxCalloc((size_t)n + 1, sizeof *names);
        int k = 0;
        for (const cJSON *c = j->child; c; c = c->next) {
            names[k++] = c->string;
        }
        mxArray *st = mxCreateStructMatrix(1, 1, n, names);
        k = 0;
        for (const cJSON *c = j->child; c; c = c->next) {
            mxSetFieldByNumber(st, 0, k++, from_json(c));
        }
        mxFree(names);
        return st;
    }
    if (cJSON_IsArray(j)) {
        int n = cJSON_GetArraySize(j), allnum = 1;
        for (const cJSON *c = j->child; c; c = c->next) {
            allnum &= cJSON_IsNumber(c) ? 1 : 0;
        }
        if (allnum) {
            mxArray *a = mxCreateDoubleMatrix(1, (mwSize)n, mxREAL);
            double *v = mxGetPr(a);
            for (const cJSON *c = j->child; c; c = c->next) {
                *v++ = c->valuedouble;
            }
            return a;
        }
        mxArray *cell = mxCreateCellMatrix(1, (mwSize)n);
        int k = 0;
        for (const cJSON *c = j->child; c; c = c->next) {
            mxSetCell(cell, (mwIndex)k++, from_json(c));
        }
        return cell;
    }
    if (cJSON_IsNumber(j)) {
        return mxCreateDoubleScalar(j->valuedouble);
    }
    if (cJSON_IsBool(j)) {
        return mxCreateLogicalScalar(cJSON_IsTrue(j) ? 1 : 0);
    }
    if (cJSON_IsString(j)) {
        return mxCreateString(j->valuestring);
    }
    return mxCreateDoubleMatrix(0, 0, mxREAL); /* null */
}

/* Decode @p text (freed here with lf_free when owned) into an mxArray. */
static mxArray *decode(char *text, int owned)
{
    cJSON *j = cJSON_Parse(text);
    if (owned) {
        lf_free(text);
    }
    if (!j) {
        mexErrMsgIdAndTxt("leapflap:input", "leapflap: the text is not JSON");
    }
    mxArray *a = from_json(j);
    cJSON_Delete(j);
    return a;
}

static void cmd_leap(int nlhs, mxArray *plhs[], const mxArray *s_cfg, const mxArray *s_sets)
{
    lf_session *s = open_session(s_cfg, s_sets);
    char *json = NULL;
    double *tab = NULL;
    size_t n = 0;
    lf_error err;
    lf_error_clear(&err);
    lf_status st = lf_session_leap(s, &json, &tab, &n, &err);
    lf_session_free(s);
    if (st != LF_OK) {
        fail(st, &err);
    }
    int nc = lf_leap_series_ncols();
    mxArray *m = mxCreateDoubleMatrix((mwSize)n, (mwSize)nc, mxREAL);
    double *v = mxGetPr(m);
    for (size_t i = 0; i < n; i++) { /* row-major to column-major */
        for (int c = 0; c < nc; c++) {
            v[(size_t)c * n + i] = tab[i * (size_t)nc + (size_t)c];
        }
    }
    lf_free(tab);
    plhs[0] = decode(json, 1);
    if (nlhs > 1) {
        plhs[1] = m;
    } else {
        mxDestroyArray(m);
    }
    if (nlhs > 2) {
        plhs[2] = mxCreateCellMatrix(1, (mwSize)nc);
        for (int c = 0; c < nc; c++) {
            mxSetCell(plhs[2], (mwIndex)c, mxCreateString(lf_leap_series_name(c)));
        }
    }
}

static void cmd_config(mxArray *plhs[], const mxArray *s_cfg, const mxArray *s_sets)
{
    lf_session *s = open_session(s_cfg, s_sets);
    char *text = NULL;
    lf_error err;
    lf_error_clear(&err);
    lf_status st = lf_session_config_dump(s, &text, &err);
    lf_session_free(s);
    if (st != LF_OK) {
        fail(st, &err);
    }
    plhs[0] = mxCreateString(text);
    lf_free(text);
}

static void cmd_sweep(mxArray *plhs[], const mxArray *const *a)
{
    char stage[64];
    get_text(a[2], stage, sizeof stage, "the stage");
    if (!mxIsCell(a[3])) {
        mexErrMsgIdAndTxt("leapflap:input",
                          "leapflap: the axes must be a cell array of 'section.key=a:b:n'");
    }
    size_t nv = mxGetNumberOfElements(a[3]);
    if (nv < 1 || nv > 8) {
        mexErrMsgIdAndTxt("leapflap:input", "leapflap: %zu axes; allowed 1 to 8", nv);
    }
    char specs[8][TEXT_MAX];
    const char *vary[8];
    for (size_t k = 0; k < nv; k++) {
        get_text(mxGetCell(a[3], (mwIndex)k), specs[k], sizeof specs[k], "an axis");
        vary[k] = specs[k];
    }
    if (!mxIsNumeric(a[4]) || mxGetNumberOfElements(a[4]) != 1) {
        mexErrMsgIdAndTxt("leapflap:input", "leapflap: the thread count must be a number");
    }
    int threads = (int)mxGetScalar(a[4]);
    lf_session *s = open_session(a[0], a[1]);
    char *csv = NULL;
    lf_error err;
    lf_error_clear(&err);
    lf_status st = lf_session_sweep(s, stage, vary, (int)nv, threads, &csv, &err);
    lf_session_free(s);
    if (st != LF_OK) {
        fail(st, &err);
    }
    plhs[0] = mxCreateString(csv);
    lf_free(csv);
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    lf_init();
    char cmd[32];
    if (nrhs < 1) {
        mexErrMsgIdAndTxt("leapflap:input", "leapflap: usage leapflap_mex(command, ...)");
    }
    get_text(prhs[0], cmd, sizeof cmd, "the command");
    if (strcmp(cmd, "version") == 0) {
        plhs[0] = mxCreateString(lf_version());
    } else if (strcmp(cmd, "leap") == 0 && nrhs == 3) {
        cmd_leap(nlhs, plhs, prhs[1], prhs[2]);
    } else if (strcmp(cmd, "config") == 0 && nrhs == 3) {
        cmd_config(plhs, prhs[1], prhs[2]);
    } else if (strcmp(cmd, "sweep") == 0 && nrhs == 6) {
        cmd_sweep(plhs, prhs + 1);
    } else if (strcmp(cmd, "json") == 0 && nrhs == 2) {
        size_t n = mxGetNumberOfElements(prhs[1]) + 1;
        char *text = mxMalloc(n);
        get_text(prhs[1], text, n, "the JSON text");
        mxArray *r = decode(text, 0);
        mxFree(text);
        plhs[0] = r;
    } else {
        mexErrMsgIdAndTxt("leapflap:input",
                          "leapflap: unknown command '%s' or wrong number of arguments (%d); "
                          "commands: version, leap, config, sweep, json",
                          cmd, nrhs);
    }
}
