/* SPDX-License-Identifier: MIT */
/* Figures, behind one interface (implemented with PLplot in plot.c; the only
 * file that includes plplot.h). Output format from the file extension: ".svg"
 * (PLplot's svg driver) or ".png" (pngcairo). PLplot keeps global state, so
 * figures are made from the CLI's main thread only, never inside the library.
 * Every function returns 0 on success, or -1 and writes a sentence to err that
 * names the figure's path ("figure PATH: why"; print it as it is, without
 * another prefix naming the file).
 *
 * A figure is drawn in memory and written to a temporary file beside PATH,
 * every write, the flush and the close checked, then renamed over PATH; on
 * any failure (bad input, PLplot error, full disk, ...) nothing is left under
 * PATH or the temporary name, and an earlier file at PATH is untouched. */
#ifndef LF_PLOT_H
#define LF_PLOT_H

#include <stddef.h>
#include <stdio.h>

/* One line (or marker set) of a line plot. */
typedef struct cli_series {
    const double *x;
    const double *y;
    int n;
    const char *label; /* legend text, or NULL for no legend entry */
    int style;         /* 0 solid line, 1 dashed, 2 dotted, 3 markers only, 4 line + markers */
} cli_series;

/* Axes options of a plot. Zero-initialise and fill what you need. */
typedef struct cli_axes {
    const char *title;
    const char *xlabel; /* with unit, e.g. "time t [s]" */
    const char *ylabel;
    int equal_aspect; /* 1: same scale on x and y (drawings of linkages) */
    int have_xrange, have_yrange;
    double xmin, xmax, ymin, ymax;
    int width_px, height_px; /* 0: 800 x 560 */
} cli_axes;

/* Line plot of @p ns series. */
int cli_plot_lines(const char *path, const cli_axes *ax, const cli_series *s, int ns, char *err,
                   size_t errlen);

/* Several stacked panels sharing the x axis (e.g. x(t), z(t) and lift(t)).
 * Panel p shows series[first[p] .. first[p]+count[p]-1] with ylabel[p]. */
int cli_plot_panels(const char *path, const char *title, const char *xlabel, int npanels,
                    const char *const *ylabels, const cli_series *series, const int *first,
                    const int *count, char *err, size_t errlen);

/* Filled contour / heat map of z over a regular grid x[nx] by y[ny];
 * z is row-major z[iy*nx + ix]; NaN cells are left blank. */
int cli_plot_map(const char *path, const cli_axes *ax, const char *zlabel, const double *x, int nx,
                 const double *y, int ny, const double *z, char *err, size_t errlen);

/* The last step of every figure, public for the tests: write @p n bytes of
 * @p data to @p fp, flush and close it (@p fp is closed in every case).
 * 0 on success; -1 with errno set by the first step that failed (e.g. ENOSPC
 * on a full disk, EFBIG over the file size limit, EIO for a stream error). */
int cli_plot_save(FILE *fp, const void *data, size_t n);

#endif
