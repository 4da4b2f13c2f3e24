/* SPDX-License-Identifier: MIT */
#include "leapflap/common.h"

#include <stdarg.h>
#include <stdio.h>

lf_status lf_error_set(lf_error *err, lf_status code, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->msg, sizeof err->msg, fmt, ap);
        va_end(ap);
        err->code = code;
    }
    return code;
}

void lf_error_clear(lf_error *err)
{
    if (err) {
        err->code = LF_OK;
        err->msg[0] = '\0';
    }
}

const char *lf_status_name(lf_status code)
{
    switch (code) {
#define NAME_(name, value, text, token, input)                                                     \
    case name: return text;
        LF_STATUS_LIST(NAME_)
#undef NAME_
    }
    return "unknown status";
}

const char *lf_version(void)
{
    return LF_VERSION_STRING;
}
