/* SPDX-License-Identifier: MIT */
/* leapflap linkage: classify and analyse a four-bar given by its link
 * lengths (any unit): Grashof/Barker, assemblable range, toggles, limits,
 * the pose on both branches at one input angle, or a CSV over the range;
 * a figure of the linkage with its coupler curve.
 *
 * Also holds the helpers shared with cmd_synth.c (linkage_cli.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "json.h"
#include "leapflap/linkage.h"
#include "leapflap/model.h"
#include "linkage_cli.h"
#include "outfile.h"
#include "plot.h"

#define PI_ 3.14159265358979323846
#define DEG (PI_ / 180.0)

static const char *const k_link_names[5] = {"", "ground", "crank", "coupler", "rocker"};

const char *cli_link_branch_name(int br)
{
    return br == LF_BRANCH_OPEN ? "open" : br == LF_BRANCH_CROSSED ? "crossed" : "none";
}

/* An option the caller did not handle: --help prints @p usage, a common option is
 * consumed, anything else is an error. Returns -1 to go on parsing, else the exit code. */
int cli_link_other_opt(int argc, char **argv, int *i, cli_opts *o, void (*usage)(FILE *),
                       const char *help)
{
    if (strcmp(argv[*i], "--help") == 0 || strcmp(argv[*i], "-h") == 0) {
        usage(stdout);
        return CLI_EXIT_OK;
    }
    int r = cli_common_opt(argc, argv, i, o);
    if (r < 0) {
        return CLI_EXIT_USAGE;
    }
    if (r == 0) {
        cli_error(o->cmd, "unknown option '%s' (see leapflap help %s)", argv[*i], help);
        return CLI_EXIT_USAGE;
    }
    return -1;
}

/* Exactly @p n comma-separated numbers; 0, or -1 with a message naming @p what. */
int cli_link_parse_fixed(const char *cmd, const char *opt, const char *v, double *out, int n,
                         const char *what)
{
    int k = cli_parse_list(cmd, opt, v, out, n);
    if (k == n) {
        return 0;
    }
    if (k >= 0) {
        cli_error(cmd, "%s '%s': expected %s", opt, v, what);
    }
    return -1;
}

int cli_link_check_length(const char *cmd, const char *opt, const char *what, double v)
{
    if (!isfinite(v) || !(v > 0.0)) {
        cli_error(cmd, "%s: %s length = %g: must be finite and > 0", opt, what, v);
        return -1;
    }
    if (!(v >= LF_LENGTH_MIN && v <= LF_LENGTH_MAX)) {
        cli_error(cmd,
                  "%s: %s length = %g: must lie in [%g, %g] (lengths are in any one unit: "
                  "choose one that brings them into this range)",
                  opt, what, v, LF_LENGTH_MIN, LF_LENGTH_MAX);
        return -1;
    }
    return 0;
}

int cli_link_check_coord(const char *cmd, const char *opt, double v)
{
    if (!isfinite(v) || !(fabs(v) <= LF_LENGTH_MAX)) {
        cli_error(cmd,
                  "%s: coordinate %g: must be finite with magnitude at most %g (lengths are "
                  "in any one unit: choose one that brings them into this range)",
                  opt, v, LF_LENGTH_MAX);
        return -1;
    }
    return 0;
}

/* Lengths, Grashof and Barker into @p j; prints and returns an exit code on failure. */
int cli_link_json_class(cli_json *j, const char *cmd, const lf_fourbar *fb, double rtol)
{
    lf_fourbar_class c;
    lf_error err;
    lf_error_clear(&err);
    if (lf_fourbar_classify(fb, rtol, &c, &err) != LF_OK) {
        return cli_fail(cmd, &err);
    }
    cli_json_num(j, "ground", fb->ground_m);
    cli_json_num(j, "crank", fb->crank_m);
    cli_json_num(j, "coupler", fb->coupler_m);
    cli_json_num(j, "rocker", fb->rocker_m);
    cli_json_bool(j, "grashof", c.grashof);
    cli_json_num(j, "grashof_margin", c.grashof_margin_m);
    cli_json_int(j, "barker_type", c.barker_type);
    cli_json_str(j, "barker_code", c.barker_code);
    cli_json_int(j, "barker_class", c.barker_class);
    cli_json_str(j, "barker_name", c.name);
    cli_json_num(j, "grashof_rtol", rtol);
    cli_json_str(j, "shortest", k_link_names[c.shortest]);
    cli_json_str(j, "longest", k_link_names[c.longest]);
    cli_json *rot = cli_json_child(j, "rotates");
    for (int k = LF_CRANK; k <= LF_ROCKER; k++) {
        cli_json_bool(rot, k_link_names[k], c.rotates[k]);
    }
    return CLI_EXIT_OK;
}

static void print_class(const lf_fourbar *fb, double rtol)
{
    lf_fourbar_class c;
    if (lf_fourbar_classify(fb, rtol, &c, NULL) != LF_OK) {
        return;
    }
    printf("links: ground %.6g, crank %.6g, coupler %.6g, rocker %.6g\n", fb->ground_m, fb->crank_m,
           fb->coupler_m, fb->rocker_m);
    printf("Grashof margin s+l-(p+q) = %+.6g (%s); Barker type %d, %s: %s\n", c.grashof_margin_m,
           c.barker_class == 3 ? "change point"
           : c.grashof         ? "Grashof"
                               : "non-Grashof",
           c.barker_type, c.barker_code, c.name);
    printf("full turns relative to the ground: crank %s, coupler %s, rocker %s\n",
           c.rotates[LF_CRANK] ? "yes" : "no", c.rotates[LF_COUPLER] ? "yes" : "no",
           c.rotates[LF_ROCKER] ? "yes" : "no");
}

/* Up to @p cap points of the coupler curve on branch @p br over the range
 * intervals marked in @p use (NaN between intervals). */
#define NC 721
static int curve(const lf_fourbar *fb, const lf_fourbar_range *r, const int *use, lf_branch br,
                 double p, double delta, double *x, double *y, int cap)
{
    int n = 0;
    for (int q = 0; q < r->nintervals; q++) {
        if (!use[q]) {
            continue;
        }
        int m = (cap - 2) / r->nintervals;
        if (n > 0 && n < cap) {
            x[n] = NAN;
            y[n] = NAN;
            n++;
        }
        n +=
            lf_fourbar_coupler_curve(fb, br, p, delta, r->lo_rad[q], r->hi_rad[q], m, x + n, y + n);
    }
    return n;
}

/* Index of the range interval holding @p t (any turn), or -1. */
static int interval_of(const lf_fourbar_range *r, double t)
{
    for (int q = 0; q < r->nintervals; q++) {
        double u = r->lo_rad[q] + fmod(fmod(t - r->lo_rad[q], 2 * PI_) + 2 * PI_, 2 * PI_);
        if (r->full_rotation || u <= r->hi_rad[q] + 1e-9) {
            return q;
        }
    }
    return -1;
}

int cli_link_figure(const cli_opts *o, const char *name, const char *title, const lf_fourbar *fb,
                    const double origin[2], double phi, int npose, const double *theta2,
                    const lf_branch *br, const char *const *labels, double p, double delta,
                    const double (*marks)[2], int nmarks, char *path, size_t pathlen)
{
    enum { MAXP = 8 };
    if (npose > MAXP) {
        npose = MAXP;
    }
    double c = cos(phi), s = sin(phi);
#define WX(X, Y) (origin[0] + c * (X)-s * (Y))
#define WY(X, Y) (origin[1] + s * (X) + c * (Y))
    double lx[MAXP][7], ly[MAXP][7];
    cli_series ser[MAXP + 5];
    int ns = 0;
    for (int i = 0; i < npose; i++) {
        lf_fourbar_kin k;
        lf_point_kin pt;
        if (lf_fourbar_position(fb, br[i], theta2[i], &k, NULL) != LF_OK) {
            continue;
        }
        lf_fourbar_link_point(fb, &k, LF_COUPLER, p, delta, &pt, NULL);
        /* O2 -> A -> P -> B -> A (coupler triangle), B -> O4 -> O2 */
        double px[7] = {0, k.ax_m, pt.x_m, k.bx_m, k.ax_m, k.bx_m, fb->ground_m};
        double py[7] = {0, k.ay_m, pt.y_m, k.by_m, k.ay_m, k.by_m, 0};
        for (int q = 0; q < 7; q++) {
            lx[i][q] = WX(px[q], py[q]);
            ly[i][q] = WY(px[q], py[q]);
        }
        ser[ns++] = (cli_series){lx[i], ly[i], 7, labels ? labels[i] : NULL, 4};
    }
    /* the coupler curve over the circuit(s) of the poses: a full-turn crank has one
     * circuit per branch; a limited range is one circuit through both branches */
    static double cx[2][NC], cy[2][NC];
    int used[2] = {0, 0}, use_iv[2] = {0, 0};
    lf_fourbar_range r;
    if (lf_fourbar_range_of(fb, &r, NULL) != LF_OK) {
        r.nintervals = 0;
    }
    for (int i = 0; i < npose; i++) {
        int q = interval_of(&r, theta2[i]);
        if (q >= 0) {
            use_iv[q] = 1;
            used[br[i] == LF_BRANCH_CROSSED] = 1;
            if (!r.full_rotation) {
                used[0] = used[1] = 1;
            }
        }
    }
    static const char *const clab[2] = {"coupler curve (open)", "coupler curve (crossed)"};
    for (int b = 0; b < 2; b++) {
        if (!used[b]) {
            continue;
        }
        int n = curve(fb, &r, use_iv, (lf_branch)b, p, delta, cx[b], cy[b], NC);
        for (int q = 0; q < n; q++) {
            double X = cx[b][q], Y = cy[b][q];
            cx[b][q] = WX(X, Y);
            cy[b][q] = WY(X, Y);
        }
        if (n > 1) {
            ser[ns++] = (cli_series){cx[b], cy[b], n, clab[b], b ? 2 : 1};
        }
    }
    double gx[2] = {WX(0, 0), WX(fb->ground_m, 0)}, gy[2] = {WY(0, 0), WY(fb->ground_m, 0)};
    ser[ns++] = (cli_series){gx, gy, 2, "fixed pivots O2, O4", 3};
    static double mx[16], my[16];
    if (marks && nmarks > 0) {
        if (nmarks > 16) {
            nmarks = 16;
        }
        for (int i = 0; i < nmarks; i++) {
            mx[i] = marks[i][0];
            my[i] = marks[i][1];
        }
        ser[ns++] = (cli_series){mx, my, nmarks, "precision points", 3};
    }
#undef WX
#undef WY
    cli_axes ax = {0};
    ax.title = title;
    ax.xlabel = "x [length unit of the input]";
    ax.ylabel = "y [length unit of the input]";
    ax.equal_aspect = 1;
    char err[512];
    cli_path(o, name, path, pathlen);
    if (cli_plot_lines(path, &ax, ser, ns, err, sizeof err) != 0) {
        cli_error(o->cmd, "figure not written: %s", err);
        return -1;
    }
    return 0;
}

/* ---- leapflap linkage ------------------------------------------------------------------------ */

static void usage(FILE *out)
{
    fprintf(out,
            "usage: leapflap linkage [--ground G --crank A --coupler B --rocker C]\n"
            "                        [--input-deg T] [--branch open|crossed]\n"
            "                        [--coupler-point P,DEG] [--rtol R] [--steps N] [common "
            "options]\n\n"
            "Classifies and analyses a four-bar (Norton's convention: ground O2->O4 along +x,\n"
            "crank O2->A, coupler A->B, rocker O4->B, angles counter-clockwise from O2->O4):\n"
            "Grashof margin s+l-(p+q), Barker type and code, which links turn fully, the\n"
            "assemblable range of the crank angle, its toggles and the rocker's limit "
            "positions.\n\n"
            "  --ground G, --crank A, --coupler B, --rocker C\n"
            "                         link lengths, any one length unit (mm, m, ...), all four\n"
            "                         or none (then [leg] ground_m.. of the configuration, m);\n"
            "                         each in [1e-100, 1e100], longest <= 1e12 x shortest\n"
            "  --input-deg T          crank angle [deg]: the pose on both branches (theta3,\n"
            "                         theta4 [rad and deg], transmission angle [deg], h3, h4\n"
            "                         [1] and h3', h4' [1/rad]); without it a CSV over the\n"
            "                         whole range is written to DIR/linkage.csv\n"
            "  --branch B             branch of the CSV and figure (default [leg] branch)\n"
            "  --coupler-point P,DEG  coupler point at distance P [length unit] from A and\n"
            "                         angle DEG [deg] from A->B (default: P = coupler/2, 0)\n"
            "  --rtol R               change-point tolerance [1]: s+l = p+q when\n"
            "                         |s+l-(p+q)| <= R * longest (default [leg] grashof_rtol)\n"
            "  --steps N              CSV rows per interval and branch (default 361, 3..100000)\n\n"
            "CSV columns: branch, theta2_deg, theta3_deg, theta4_deg, h3, h4 (angular\n"
            "velocity per unit crank rate, 1), dh3_per_rad, dh4_per_rad (angular acceleration\n"
            "per unit crank rate squared at zero crank acceleration, 1/rad), mu_deg\n"
            "(transmission angle), coupler_x, coupler_y (length unit). Rows at a toggle,\n"
            "where the rates are unbounded, are left out and counted in a message.\n"
            "Figure: DIR/linkage.svg (linkage at its poses with the coupler curve).\n"
            "JSON keys: ground, crank, coupler, rocker, grashof, grashof_margin, barker_type,\n"
            "barker_code, barker_class, barker_name, rotates, range, limits; masses (only\n"
            "when the lengths come from [leg]: kg, m, kg m^2); with --input-deg also\n"
            "input_deg, open and crossed (theta3_rad, theta4_rad, ...).\n\n%s",
            cli_common_help);
}

static void json_pose(cli_json *obj, const lf_fourbar *fb, const lf_fourbar_kin *k, double p,
                      double delta)
{
    cli_json_num(obj, "theta3_rad", k->theta_rad[LF_COUPLER]);
    cli_json_num(obj, "theta4_rad", k->theta_rad[LF_ROCKER]);
    cli_json_num(obj, "theta3_deg", k->theta_rad[LF_COUPLER] / DEG);
    cli_json_num(obj, "theta4_deg", k->theta_rad[LF_ROCKER] / DEG);
    cli_json_num(obj, "mu_deg", k->mu_rad / DEG);
    cli_json_bool(obj, "at_toggle", k->toggle_margin < 1e-12);
    if (k->toggle_margin >= 1e-12) {
        cli_json_num(obj, "h3", k->h[LF_COUPLER]);
        cli_json_num(obj, "h4", k->h[LF_ROCKER]);
        cli_json_num(obj, "dh3_per_rad", k->dh_per_rad[LF_COUPLER]);
        cli_json_num(obj, "dh4_per_rad", k->dh_per_rad[LF_ROCKER]);
    }
    double A[2] = {k->ax_m, k->ay_m}, B[2] = {k->bx_m, k->by_m};
    cli_json_num_array(obj, "A", A, 2);
    cli_json_num_array(obj, "B", B, 2);
    lf_point_kin pt;
    lf_fourbar_link_point(fb, k, LF_COUPLER, p, delta, &pt, NULL);
    double P[2] = {pt.x_m, pt.y_m};
    cli_json_num_array(obj, "coupler_point", P, 2);
}

static int write_csv(const cli_opts *o, const lf_fourbar *fb, int steps, double p, double delta,
                     char *path, size_t pathlen, int *nrows, int *nskip)
{
    lf_fourbar_range r;
    lf_error err;
    if (lf_fourbar_range_of(fb, &r, &err) != LF_OK) {
        return cli_fail_json(o, &err);
    }
    cli_outfile *f = cli_out_open(o->outdir, "linkage.csv");
    if (!f) {
        return CLI_EXIT_FAIL;
    }
    snprintf(path, pathlen, "%s", cli_out_path(f));
    FILE *fp = cli_out_fp(f);
    fprintf(fp, "branch,theta2_deg,theta3_deg,theta4_deg,h3,h4,dh3_per_rad,dh4_per_rad,mu_deg,"
                "coupler_x,coupler_y\n");
    *nrows = *nskip = 0;
    for (int b = 0; b < 2; b++) {
        for (int q = 0; q < r.nintervals; q++) {
            for (int i = 0; i < steps; i++) {
                double t = r.lo_rad[q] + (r.hi_rad[q] - r.lo_rad[q]) * i / (steps - 1);
                lf_fourbar_kin k;
                if (lf_fourbar_kinematics(fb, (lf_branch)b, t, 1.0, 0.0, &k, NULL) != LF_OK) {
                    (*nskip)++;
                    continue;
                }
                lf_point_kin pt;
                lf_fourbar_link_point(fb, &k, LF_COUPLER, p, delta, &pt, NULL);
                fprintf(fp, "%s,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n",
                        cli_link_branch_name(b), t / DEG, k.theta_rad[LF_COUPLER] / DEG,
                        k.theta_rad[LF_ROCKER] / DEG, k.h[LF_COUPLER], k.h[LF_ROCKER],
                        k.dh_per_rad[LF_COUPLER], k.dh_per_rad[LF_ROCKER], k.mu_rad / DEG, pt.x_m,
                        pt.y_m);
                (*nrows)++;
            }
        }
    }
    if (*nrows == 0) {
        /* every row was a toggle (a chain that barely moves): no file with a header only */
        cli_out_abort(f);
        cli_error(o->cmd,
                  "linkage.csv not written: all %d crank angles of the range are toggles, "
                  "where the rates are unbounded (the chain is flat or nearly so and cannot "
                  "move); give --input-deg for a pose",
                  *nskip);
        return CLI_EXIT_USAGE;
    }
    return cli_out_commit(f) == 0 ? CLI_EXIT_OK : CLI_EXIT_FAIL;
}

/* The longest link of @p fb (1..4) and the sum of the other three. */
static int longest_link(const lf_fourbar *fb, double *others)
{
    int il = LF_GROUND;
    double sum = 0.0;
    for (int k = LF_GROUND; k <= LF_ROCKER; k++) {
        sum += lf_fourbar_length(fb, k);
        if (lf_fourbar_length(fb, k) > lf_fourbar_length(fb, il)) {
            il = k;
        }
    }
    *others = sum - lf_fourbar_length(fb, il);
    return il;
}

/* A chain that cannot be assembled at any crank angle is an input error (exit 2), before
 * anything is printed or written; so is, without --input-deg, a flat chain (longest link =
 * the sum of the others) that assembles at a single crank angle only, locked at a toggle:
 * there is no range to tabulate. */
static int check_movable(const cli_opts *o, const lf_fourbar *fb, const lf_fourbar_range *r,
                         int have_input)
{
    double others;
    int il = longest_link(fb, &others);
    if (r->nintervals == 0) {
        cli_error(o->cmd,
                  "the four-bar (ground %.6g, crank %.6g, coupler %.6g, rocker %.6g) cannot "
                  "be assembled at any crank angle: its longest link, the %s (%.6g), is "
                  "longer than the other three together (%.6g); nothing written%s",
                  fb->ground_m, fb->crank_m, fb->coupler_m, fb->rocker_m, k_link_names[il],
                  lf_fourbar_length(fb, il), others,
                  have_input ? "" : " (no linkage.csv, no linkage.svg)");
        return CLI_EXIT_USAGE;
    }
    int moves = 0;
    for (int q = 0; q < r->nintervals; q++) {
        moves |= r->full_rotation || r->hi_rad[q] > r->lo_rad[q];
    }
    if (!moves && !have_input) {
        double at = r->lo_rad[0] / DEG + 0.0; /* + 0.0: 0, not -0 */
        cli_error(o->cmd,
                  "the four-bar (ground %.6g, crank %.6g, coupler %.6g, rocker %.6g) is flat: "
                  "its longest link, the %s (%.6g), equals the other three together, so it "
                  "assembles only at crank angle %.6g deg, locked at a toggle, and cannot "
                  "move; no linkage.csv or linkage.svg written (--input-deg %.6g gives that "
                  "pose)",
                  fb->ground_m, fb->crank_m, fb->coupler_m, fb->rocker_m, k_link_names[il],
                  lf_fourbar_length(fb, il), at, at);
        return CLI_EXIT_USAGE;
    }
    return CLI_EXIT_OK;
}

/* ---- the command, in its parts ------------------------------------------------------ */

/* What the options asked for. */
typedef struct linkage_args {
    double len[4];
    int nlen; /* 0 (lengths from [leg]) or 4 */
    int have_input, steps, have_rtol, branch, have_cp;
    double input_deg, rtol, cp[2];
    const char *rtol_text;
} linkage_args;

static const char *const k_len_opt[4] = {"--ground", "--crank", "--coupler", "--rocker"};

/* Options and their own checks. -1 to go on, else the exit code. */
static int linkage_parse(int argc, char **argv, cli_opts *o, linkage_args *a)
{
    cli_opts_init(o, "linkage");
    memset(a, 0, sizeof *a);
    a->steps = 361;
    a->branch = -1;
    a->rtol_text = "";
    int have_len[4] = {0};
    for (int i = 1; i < argc; i++) {
        const char *v;
        int r;
        int matched = 0;
        for (int k = 0; k < 4 && !matched; k++) {
            if ((r = cli_opt_value(argc, argv, &i, k_len_opt[k], &v)) != 0) {
                if (r < 0 || cli_parse_double(o->cmd, k_len_opt[k], v, &a->len[k]) != 0) {
                    return CLI_EXIT_USAGE;
                }
                have_len[k] = 1;
                matched = 1;
            }
        }
        if (matched) {
            continue;
        }
        if ((r = cli_opt_value(argc, argv, &i, "--input-deg", &v)) != 0) {
            if (r < 0 || cli_parse_double(o->cmd, "--input-deg", v, &a->input_deg) != 0) {
                return CLI_EXIT_USAGE;
            }
            a->have_input = 1;
        } else if ((r = cli_opt_value(argc, argv, &i, "--steps", &v)) != 0) {
            if (r < 0 || cli_parse_int(o->cmd, "--steps", v, &a->steps) != 0) {
                return CLI_EXIT_USAGE;
            }
            if (a->steps < 3 || a->steps > 100000) {
                cli_error(o->cmd, "--steps %d: must be in [3, 100000]", a->steps);
                return CLI_EXIT_USAGE;
            }
        } else if ((r = cli_opt_value(argc, argv, &i, "--rtol", &v)) != 0) {
            if (r < 0 || cli_parse_double(o->cmd, "--rtol", v, &a->rtol) != 0) {
                return CLI_EXIT_USAGE;
            }
            a->have_rtol = 1;
            a->rtol_text = v;
        } else if ((r = cli_opt_value(argc, argv, &i, "--branch", &v)) != 0) {
            if (r < 0) {
                return CLI_EXIT_USAGE;
            }
            if (strcmp(v, "open") == 0) {
                a->branch = LF_BRANCH_OPEN;
            } else if (strcmp(v, "crossed") == 0) {
                a->branch = LF_BRANCH_CROSSED;
            } else {
                cli_error(o->cmd, "--branch '%s': must be open or crossed", v);
                return CLI_EXIT_USAGE;
            }
        } else if ((r = cli_opt_value(argc, argv, &i, "--coupler-point", &v)) != 0) {
            if (r < 0) {
                return CLI_EXIT_USAGE;
            }
            if (cli_link_parse_fixed(o->cmd, "--coupler-point", v, a->cp, 2, "P,DEG") != 0) {
                return CLI_EXIT_USAGE;
            }
            a->have_cp = 1;
        } else if ((r = cli_link_other_opt(argc, argv, &i, o, usage, "linkage")) >= 0) {
            return r;
        }
    }
    a->nlen = have_len[0] + have_len[1] + have_len[2] + have_len[3];
    if (a->nlen != 0 && a->nlen != 4) {
        for (int k = 0; k < 4; k++) {
            if (!have_len[k]) {
                cli_error(o->cmd, "%s is missing: give all four lengths or none", k_len_opt[k]);
                return CLI_EXIT_USAGE;
            }
        }
    }
    for (int k = 0; k < 4 && a->nlen == 4; k++) {
        if (cli_link_check_length(o->cmd, k_len_opt[k], k_link_names[k + 1], a->len[k]) != 0) {
            return CLI_EXIT_USAGE;
        }
    }
    return -1;
}

/* The four-bar to analyse and its settings: the configuration, --rtol as [leg]
 * grashof_rtol, the lengths given or [leg]'s, the branch and the coupler point
 * (@p p, @p delta). -1 to go on, else the exit code. */
static int linkage_setup(const cli_opts *o, linkage_args *a, lf_model *model, lf_fourbar *fb,
                         double *p, double *delta)
{
    lf_config cfg;
    lf_error err;
    lf_error_clear(&err);
    if (lf_model_init(model, &cfg, &err) != LF_OK) {
        return cli_fail_json(o, &err);
    }
    int rc = cli_load_config(&cfg, o);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    /* --rtol stands for [leg] grashof_rtol: the key's range and message */
    if (a->have_rtol &&
        lf_config_apply(&cfg, "leg", "grashof_rtol", a->rtol_text, "--rtol", &err) != LF_OK) {
        cli_error(o->cmd, "%s", err.msg);
        return CLI_EXIT_USAGE;
    }
    if (a->nlen == 4) {
        *fb = (lf_fourbar){a->len[0], a->len[1], a->len[2], a->len[3]};
    } else {
        if (lf_leg_validate(&model->leg, &err) != LF_OK) {
            return cli_fail_json(o, &err);
        }
        lf_leg_fourbar(&model->leg, fb);
    }
    if (!a->have_rtol) {
        a->rtol = model->leg.grashof_rtol;
    }
    if (a->branch < 0) {
        a->branch = model->leg.branch;
    }
    if (lf_fourbar_check(fb, &err) != LF_OK) {
        return cli_fail_json(o, &err);
    }
    *p = a->have_cp ? a->cp[0] : 0.5 * fb->coupler_m;
    *delta = a->have_cp ? a->cp[1] * DEG : 0.0;
    if (!isfinite(*p) || !isfinite(*delta)) {
        cli_error(o->cmd, "--coupler-point: values must be finite");
        return CLI_EXIT_USAGE;
    }
    return -1;
}

static void json_masses(cli_json *j, const lf_leg_mass *lm)
{
    cli_json *jm = cli_json_child(j, "masses");
    cli_json_num(jm, "total_kg", lm->total_kg);
    for (int k = LF_GROUND; k <= LF_ROCKER; k++) {
        cli_json *l = cli_json_child(jm, k_link_names[k]);
        cli_json_num(l, "mass_kg", lm->link[k].mass_kg);
        cli_json_num(l, "tube_kg", lm->link[k].tube_kg);
        cli_json_num(l, "com_m", lm->link[k].com_x_m);
        cli_json_num(l, "inertia_kg_m2", lm->link[k].inertia_kg_m2);
    }
}

static void json_range(cli_json *j, const lf_fourbar_range *r)
{
    cli_json *jr = cli_json_child(j, "range");
    cli_json_bool(jr, "full_rotation", r->full_rotation);
    cli_json *iv = cli_json_array(jr, "intervals_deg");
    for (int q = 0; q < r->nintervals; q++) {
        cli_json *a = cli_json_push_array(iv);
        cli_json_push_num(a, r->lo_rad[q] / DEG + 0.0); /* + 0.0: 0, not -0 */
        cli_json_push_num(a, r->hi_rad[q] / DEG + 0.0);
    }
    double tog[4];
    for (int q = 0; q < r->ntoggles; q++) {
        tog[q] = r->toggle_rad[q] / DEG + 0.0;
    }
    cli_json_num_array(jr, "toggles_deg", tog, r->ntoggles);
    cli_json *jl = cli_json_array(j, "limits");
    for (int q = 0; q < r->nlimits; q++) {
        cli_json *l = cli_json_push_object(jl);
        cli_json_num(l, "theta2_deg", r->limit_theta2_rad[q] / DEG);
        cli_json_num(l, "theta4_deg", r->limit_theta4_rad[q] / DEG);
        cli_json_str(l, "branch", cli_link_branch_name(r->limit_branch[q]));
        cli_json_str(l, "kind", r->limit_extended[q] ? "extended" : "folded");
    }
}

/* The class, the link masses (@p lm when the lengths are [leg]'s, else NULL) and the
 * range, as text on stdout. */
static void text_class_range(const lf_fourbar *fb, double rtol, const lf_leg_mass *lm,
                             const lf_fourbar_range *r)
{
    print_class(fb, rtol);
    for (int k = LF_GROUND; k <= LF_ROCKER && lm; k++) {
        printf("%-7s mass %.4g g (tube %.4g g), CoM %.4g mm from its base joint, pitch "
               "inertia %.4g kg m^2\n",
               k_link_names[k], 1e3 * lm->link[k].mass_kg, 1e3 * lm->link[k].tube_kg,
               1e3 * lm->link[k].com_x_m, lm->link[k].inertia_kg_m2);
    }
    if (lm) {
        printf("leg mass %.4g g (the paper's Table 1: 11 g)\n", 1e3 * lm->total_kg);
    }
    if (r->full_rotation) {
        printf("range: the crank turns fully\n");
    }
    for (int q = 0; q < r->nintervals && !r->full_rotation; q++) {
        printf("range: crank angle %.6g .. %.6g deg (toggles at the ends)\n", r->lo_rad[q] / DEG,
               r->hi_rad[q] / DEG);
    }
    for (int q = 0; q < r->nlimits; q++) {
        printf("rocker limit (%s): crank %.6g deg, rocker %.6g deg, %s branch\n",
               r->limit_extended[q] ? "crank and coupler extended" : "folded",
               r->limit_theta2_rad[q] / DEG, r->limit_theta4_rad[q] / DEG,
               cli_link_branch_name(r->limit_branch[q]));
    }
}

/* The poses drawn in linkage.svg. */
typedef struct fig_poses {
    double t2[8];
    lf_branch br[8];
    const char *lab[8];
    char labbuf[8][48];
    int n;
} fig_poses;

/* --input-deg: the pose on both branches (JSON, text, figure poses). */
static int linkage_pose(const cli_opts *o, const linkage_args *a, const lf_fourbar *fb, double p,
                        double delta, cli_json *j, fig_poses *fp)
{
    lf_error err;
    lf_error_clear(&err);
    double t2 = a->input_deg * DEG;
    cli_json_num(j, "input_deg", a->input_deg);
    for (int b = 0; b < 2; b++) {
        lf_fourbar_kin k;
        if (lf_fourbar_position(fb, (lf_branch)b, t2, &k, &err) != LF_OK) {
            return cli_fail_json(o, &err);
        }
        json_pose(cli_json_child(j, cli_link_branch_name(b)), fb, &k, p, delta);
        if (!o->json) {
            printf("%-7s at crank %.6g deg: theta3 = %.6g deg, theta4 = %.6g deg, mu = %.6g "
                   "deg",
                   cli_link_branch_name(b), a->input_deg, k.theta_rad[LF_COUPLER] / DEG,
                   k.theta_rad[LF_ROCKER] / DEG, k.mu_rad / DEG);
            if (k.toggle_margin >= 1e-12) {
                printf(", h3 = %.6g, h4 = %.6g", k.h[LF_COUPLER], k.h[LF_ROCKER]);
            } else {
                printf(" (toggle)");
            }
            printf("\n");
        }
        fp->t2[fp->n] = t2;
        fp->br[fp->n] = (lf_branch)b;
        snprintf(fp->labbuf[fp->n], sizeof fp->labbuf[fp->n], "%s, crank %.4g deg",
                 cli_link_branch_name(b), a->input_deg);
        fp->lab[fp->n] = fp->labbuf[fp->n];
        fp->n++;
    }
    return CLI_EXIT_OK;
}

/* Without --input-deg: linkage.csv over the range, and four poses spread over it on the
 * chosen branch for the figure. */
static int linkage_table(const cli_opts *o, const linkage_args *a, const lf_fourbar *fb,
                         const lf_fourbar_range *r, double p, double delta, cli_json *j,
                         fig_poses *fp)
{
    char path[1024];
    int nrows = 0, nskip = 0;
    if (cli_make_outdir(o) != 0) {
        return CLI_EXIT_USAGE;
    }
    int rc = write_csv(o, fb, a->steps, p, delta, path, sizeof path, &nrows, &nskip);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    cli_json_str(j, "csv", path);
    cli_json_int(j, "csv_rows", nrows);
    cli_info(o, "wrote %s (%d rows)", path, nrows);
    if (nskip > 0) {
        cli_info(o, "%d rows at toggles left out of the CSV (rates unbounded there)", nskip);
    }
    for (int q = 0; q < r->nintervals; q++) {
        for (int i = 0; i < 4 / r->nintervals; i++) {
            double f = (i + 0.5) / (4 / r->nintervals);
            fp->t2[fp->n] = r->lo_rad[q] + f * (r->hi_rad[q] - r->lo_rad[q]);
            fp->br[fp->n] = (lf_branch)a->branch;
            snprintf(fp->labbuf[fp->n], sizeof fp->labbuf[fp->n], "crank %.4g deg",
                     fp->t2[fp->n] / DEG);
            fp->lab[fp->n] = fp->labbuf[fp->n];
            fp->n++;
        }
    }
    return CLI_EXIT_OK;
}

/* linkage.svg: the poses with the coupler curve. */
static int linkage_figure(const cli_opts *o, const lf_fourbar *fb, const fig_poses *fp, double p,
                          double delta, cli_json *j)
{
    char path[1024];
    const double origin[2] = {0, 0};
    if (cli_make_outdir(o) != 0) {
        return CLI_EXIT_USAGE;
    }
    if (cli_link_figure(o, "linkage.svg", "Four-bar at its poses with the coupler curve", fb,
                        origin, 0.0, fp->n, fp->t2, fp->br, fp->lab, p, delta, NULL, 0, path,
                        sizeof path) != 0) {
        return CLI_EXIT_FAIL;
    }
    cli_json_str(j, "figure", path);
    cli_info(o, "wrote %s", path);
    return CLI_EXIT_OK;
}

/* Everything after the setup; the JSON object @p j is filled and printed by the caller
 * when *complete (everything but the figure succeeded: a failed figure is exit 1 with the
 * JSON of what was computed). */
static int linkage_body(const cli_opts *o, const linkage_args *a, const lf_model *model,
                        const lf_fourbar *fb, double p, double delta, cli_json *j, int *complete)
{
    *complete = 0;
    lf_error err;
    lf_error_clear(&err);
    int rc = cli_link_json_class(j, o->cmd, fb, a->rtol);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    lf_leg_mass lm;
    if (a->nlen == 0) {
        /* lengths from [leg] (SI): the link masses of its tubes and point masses */
        if (lf_leg_masses(&model->leg, &lm, &err) != LF_OK) {
            return cli_fail_json(o, &err);
        }
        json_masses(j, &lm);
    }
    lf_fourbar_range r;
    if (lf_fourbar_range_of(fb, &r, &err) != LF_OK) {
        return cli_fail_json(o, &err);
    }
    rc = check_movable(o, fb, &r, a->have_input);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    json_range(j, &r);
    if (!o->json) {
        text_class_range(fb, a->rtol, a->nlen == 0 ? &lm : NULL, &r);
    }
    fig_poses fp;
    memset(&fp, 0, sizeof fp);
    if (a->have_input) {
        rc = linkage_pose(o, a, fb, p, delta, j, &fp);
    } else if (r.nintervals > 0) {
        rc = linkage_table(o, a, fb, &r, p, delta, j, &fp);
    }
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    if (!o->no_figures && fp.n > 0) {
        rc = linkage_figure(o, fb, &fp, p, delta, j);
        if (rc == CLI_EXIT_USAGE) {
            return rc;
        }
    }
    *complete = 1;
    return rc;
}

int cli_cmd_linkage(int argc, char **argv)
{
    cli_opts o;
    linkage_args a;
    int rc = linkage_parse(argc, argv, &o, &a);
    if (rc >= 0) {
        return rc;
    }
    static lf_model model;
    lf_fourbar fb;
    double p = 0.0, delta = 0.0;
    rc = linkage_setup(&o, &a, &model, &fb, &p, &delta);
    if (rc >= 0) {
        return rc;
    }
    cli_json *j = cli_json_object();
    int complete = 0;
    rc = linkage_body(&o, &a, &model, &fb, p, delta, j, &complete);
    if (o.json && complete) {
        cli_json_print(j, stdout);
    }
    cli_json_free(j);
    return rc;
}
