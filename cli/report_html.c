/* SPDX-License-Identifier: MIT */
/* The report's HTML machinery: text buffer, escaping, numbers, sections,
 * notices, and figures drawn through cli/plot.h and inlined as SVG. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "report.h"

/* ---- buffer ------------------------------------------------------------------- */

static int grow(cli_rep_buf *b, size_t need)
{
    if (b->failed) {
        return -1;
    }
    if (b->len + need + 1 <= b->cap) {
        return 0;
    }
    size_t cap = b->cap ? b->cap : 4096;
    while (cap < b->len + need + 1) {
        cap *= 2;
    }
    char *s = realloc(b->s, cap);
    if (!s) {
        b->failed = 1;
        return -1;
    }
    b->s = s;
    b->cap = cap;
    return 0;
}

void cli_rep_buf_free(cli_rep_buf *b)
{
    free(b->s);
    memset(b, 0, sizeof *b);
}

void cli_rep_putn(cli_rep_buf *b, const char *s, size_t n)
{
    if (grow(b, n) != 0) {
        return;
    }
    memcpy(b->s + b->len, s, n);
    b->len += n;
    b->s[b->len] = '\0';
}

void cli_rep_puts(cli_rep_buf *b, const char *s)
{
    cli_rep_putn(b, s, strlen(s));
}

void cli_rep_printf(cli_rep_buf *b, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    va_list aq;
    va_copy(aq, ap);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (n > 0 && grow(b, (size_t)n) == 0) {
        vsnprintf(b->s + b->len, (size_t)n + 1, fmt, aq);
        b->len += (size_t)n;
    }
    va_end(aq);
}

void cli_rep_esc(cli_rep_buf *b, const char *s)
{
    for (const char *p = s; p && *p; p++) {
        switch (*p) {
        case '&': cli_rep_puts(b, "&amp;"); break;
        case '<': cli_rep_puts(b, "&lt;"); break;
        case '>': cli_rep_puts(b, "&gt;"); break;
        case '"': cli_rep_puts(b, "&quot;"); break;
        default: cli_rep_putn(b, p, 1); break;
        }
    }
}

/* ---- sections ------------------------------------------------------------------ */

void cli_rep_section_begin(cli_report *r, const char *anchor, const char *title, const char *intro)
{
    r->nsection++;
    snprintf(r->anchor, sizeof r->anchor, "%s", anchor);
    r->ngroups = 0;
    cli_rep_printf(&r->toc, "<li><a href=\"#%s\">%d. ", anchor, r->nsection);
    cli_rep_esc(&r->toc, title);
    cli_rep_puts(&r->toc, "</a></li>\n");
    cli_rep_printf(&r->body, "<section id=\"%s\">\n<h2>%d. ", anchor, r->nsection);
    cli_rep_esc(&r->body, title);
    cli_rep_puts(&r->body, "</h2>\n");
    if (intro && *intro) {
        cli_rep_puts(&r->body, "<p class=\"intro\">");
        cli_rep_puts(&r->body, intro); /* trusted HTML written by the report itself */
        cli_rep_puts(&r->body, "</p>\n");
    }
}

void cli_rep_section_end(cli_report *r)
{
    cli_rep_puts(&r->body, "</section>\n");
}

void cli_rep_notice(cli_report *r, const char *kind, const char *fmt, ...)
{
    char msg[2048];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    cli_rep_printf(&r->body, "<p class=\"notice %s\">", kind);
    cli_rep_esc(&r->body, msg);
    cli_rep_puts(&r->body, "</p>\n");
}

void cli_rep_figs_begin(cli_report *r)
{
    cli_rep_printf(&r->body, "<div class=\"figs\" id=\"figs-%s-%d\">\n", r->anchor, ++r->ngroups);
}

void cli_rep_figs_end(cli_report *r)
{
    cli_rep_puts(&r->body, "</div>\n");
}

/* ---- inline SVG ---------------------------------------------------------------- */

static char *slurp(const char *path, size_t *len, char *err, size_t errlen)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "cannot read %s: %s", path, strerror(errno));
        return NULL;
    }
    cli_rep_buf b = {0};
    char chunk[65536];
    size_t n;
    while ((n = fread(chunk, 1, sizeof chunk, f)) > 0) {
        cli_rep_putn(&b, chunk, n);
    }
    int bad = ferror(f);
    fclose(f);
    if (bad || b.failed || !b.s) {
        snprintf(err, errlen, "cannot read %s: %s", path,
                 b.failed ? "out of memory" : (bad ? "read error" : "empty file"));
        cli_rep_buf_free(&b);
        return NULL;
    }
    *len = b.len;
    return b.s;
}

/* Copy the attribute list of the root <svg ...> tag without width/height,
 * then add our own class and a responsive size. */
static void put_root_tag(cli_rep_buf *b, const char *tag, size_t n)
{
    /* tag points at "<svg", n bytes up to and including '>' */
    size_t i = 4;
    cli_rep_puts(b, "<svg class=\"plot\" preserveAspectRatio=\"xMidYMid meet\"");
    while (i < n) {
        /* skip white space */
        while (i < n && (tag[i] == ' ' || tag[i] == '\n' || tag[i] == '\t' || tag[i] == '\r')) {
            i++;
        }
        if (i >= n || tag[i] == '>' || tag[i] == '/') {
            break;
        }
        size_t name0 = i;
        while (i < n && tag[i] != '=' && tag[i] != ' ' && tag[i] != '>') {
            i++;
        }
        size_t name1 = i;
        size_t val0 = i, val1 = i;
        if (i < n && tag[i] == '=') {
            i++;
            char q = tag[i];
            if (q == '"' || q == '\'') {
                val0 = ++i;
                while (i < n && tag[i] != q) {
                    i++;
                }
                val1 = i;
                i++;
            }
        }
        size_t nl = name1 - name0;
        if ((nl == 5 && strncmp(tag + name0, "width", 5) == 0) ||
            (nl == 6 && strncmp(tag + name0, "height", 6) == 0) ||
            (nl == 5 && strncmp(tag + name0, "class", 5) == 0)) {
            continue;
        }
        cli_rep_puts(b, " ");
        cli_rep_putn(b, tag + name0, nl);
        cli_rep_puts(b, "=\"");
        cli_rep_putn(b, tag + val0, val1 - val0);
        cli_rep_puts(b, "\"");
    }
    cli_rep_puts(b, ">");
}

/* Append @p s[0..n) with runs of white space between tags collapsed, and
 * id="x" / url(#x) / href="#x" references prefixed so several inline SVGs
 * in one page never share an id. */
static void put_body(cli_rep_buf *b, const char *s, size_t n, const char *idprefix)
{
    size_t i = 0;
    while (i < n) {
        char c = s[i];
        if (c == '\n' || c == '\r' || c == '\t') {
            /* collapse the indentation PLplot writes into one space */
            while (i < n && (s[i] == '\n' || s[i] == '\r' || s[i] == '\t' || s[i] == ' ')) {
                i++;
            }
            cli_rep_putn(b, " ", 1);
            continue;
        }
        if (c == 'i' && i + 4 <= n && strncmp(s + i, "id=\"", 4) == 0 &&
            (i == 0 || s[i - 1] == ' ' || s[i - 1] == '\n')) {
            cli_rep_puts(b, "id=\"");
            cli_rep_puts(b, idprefix);
            i += 4;
            continue;
        }
        if (c == 'u' && i + 5 <= n && strncmp(s + i, "url(#", 5) == 0) {
            cli_rep_puts(b, "url(#");
            cli_rep_puts(b, idprefix);
            i += 5;
            continue;
        }
        if (c == 'h' && i + 7 <= n && strncmp(s + i, "href=\"#", 7) == 0) {
            cli_rep_puts(b, "href=\"#");
            cli_rep_puts(b, idprefix);
            i += 7;
            continue;
        }
        cli_rep_putn(b, s + i, 1);
        i++;
    }
}

int cli_rep_inline_svg(cli_rep_buf *b, const char *path, const char *idprefix, char *err,
                       size_t errlen)
{
    size_t len = 0;
    char *s = slurp(path, &len, err, errlen);
    if (!s) {
        return -1;
    }
    char *root = strstr(s, "<svg");
    char *end = root ? strchr(root, '>') : NULL;
    char *close = NULL;
    for (char *p = s; (p = strstr(p, "</svg>")) != NULL; p += 6) {
        close = p;
    }
    if (!root || !end || !close || close < end) {
        snprintf(err, errlen, "%s is not an SVG document (no <svg> ... </svg>)", path);
        free(s);
        return -1;
    }
    put_root_tag(b, root, (size_t)(end - root) + 1);
    put_body(b, end + 1, (size_t)(close - end - 1), idprefix);
    cli_rep_puts(b, "</svg>");
    free(s);
    return b->failed ? -1 : 0;
}

/* ---- figures ------------------------------------------------------------------- */

static cli_rep_fig *fig_new(cli_report *r, const char *id, char *path, size_t n)
{
    if (r->nfigs >= CLI_REP_MAX_FIGS) {
        return NULL;
    }
    cli_rep_fig *f = &r->figs[r->nfigs++];
    snprintf(f->id, sizeof f->id, "%s", id);
    f->ok = 0;
    snprintf(path, n, "%s/fig-%s.svg", r->tmpdir, id);
    return f;
}

/* Wrap the drawn file (or the failure) into a <figure>. */
static int fig_finish(cli_report *r, cli_rep_fig *f, const char *path, const char *caption, int rc,
                      const char *plot_err)
{
    cli_rep_buf *b = &r->body;
    cli_rep_printf(b, "<figure class=\"fig\" id=\"fig-%s\" data-fig=\"%s\">\n", f->id, f->id);
    char err[600] = "";
    if (rc == 0) {
        char prefix[48];
        snprintf(prefix, sizeof prefix, "%s-", f->id);
        size_t mark = b->len;
        if (cli_rep_inline_svg(b, path, prefix, err, sizeof err) == 0) {
            f->ok = 1;
            r->nfig_ok++;
        } else if (b->len > mark) {
            b->len = mark; /* drop a partial inline */
            b->s[mark] = '\0';
        }
    } else {
        snprintf(err, sizeof err, "%s", plot_err && *plot_err ? plot_err : "plotting failed");
    }
    if (!f->ok) {
        cli_rep_puts(b, "<p class=\"notice fail\">This figure could not be drawn: ");
        cli_rep_esc(b, err);
        cli_rep_puts(b, "</p>\n");
    }
    cli_rep_puts(b, "\n<figcaption>");
    cli_rep_esc(b, caption);
    cli_rep_puts(b, "</figcaption>\n</figure>\n");
    unlink(path);
    return f->ok ? 0 : -1;
}

int cli_rep_fig_lines(cli_report *r, const char *id, const char *caption, const cli_axes *ax,
                      const cli_series *s, int ns)
{
    char path[4200], perr[512] = "";
    cli_rep_fig *f = fig_new(r, id, path, sizeof path);
    if (!f) {
        return -1;
    }
    int rc = cli_plot_lines(path, ax, s, ns, perr, sizeof perr);
    return fig_finish(r, f, path, caption, rc, perr);
}

int cli_rep_fig_panels(cli_report *r, const char *id, const char *caption, const char *title,
                       const char *xlabel, int npanels, const char *const *ylabels,
                       const cli_series *series, const int *first, const int *count)
{
    char path[4200], perr[512] = "";
    cli_rep_fig *f = fig_new(r, id, path, sizeof path);
    if (!f) {
        return -1;
    }
    int rc = cli_plot_panels(path, title, xlabel, npanels, ylabels, series, first, count, perr,
                             sizeof perr);
    return fig_finish(r, f, path, caption, rc, perr);
}

int cli_rep_fig_map(cli_report *r, const char *id, const char *caption, const cli_axes *ax,
                    const char *zlabel, const double *x, int nx, const double *y, int ny,
                    const double *z)
{
    char path[4200], perr[512] = "";
    cli_rep_fig *f = fig_new(r, id, path, sizeof path);
    if (!f) {
        return -1;
    }
    int rc = cli_plot_map(path, ax, zlabel, x, nx, y, ny, z, perr, sizeof perr);
    return fig_finish(r, f, path, caption, rc, perr);
}

/* ---- key figures --------------------------------------------------------------- */

void cli_rep_kv_begin(cli_report *r)
{
    cli_rep_puts(&r->body, "<div class=\"kv\">\n");
}

void cli_rep_kv(cli_report *r, const char *label, const char *fmt, ...)
{
    char val[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(val, sizeof val, fmt, ap);
    va_end(ap);
    cli_rep_puts(&r->body, "<div><b>");
    cli_rep_esc(&r->body, val);
    cli_rep_puts(&r->body, "</b>");
    cli_rep_esc(&r->body, label);
    cli_rep_puts(&r->body, "</div>\n");
}

void cli_rep_kv_end(cli_report *r)
{
    cli_rep_puts(&r->body, "</div>\n");
}
