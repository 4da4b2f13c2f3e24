/* SPDX-License-Identifier: MIT */
/* leapflap synth function | motion: precision-point synthesis of a four-bar.
 *   function: Freudenstein function generation, exact for three pairs,
 *             least squares for more;
 *   motion:   three-position motion generation by circle points (the paper's
 *             graphical method, analytically), inversion (given fixed pivots)
 *             or standard-form dyads (free choices beta2, beta3, gamma2, gamma3). */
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
#include "plot.h"

#define PI_ 3.14159265358979323846
#define DEG (PI_ / 180.0)

#define MAXPTS 64

static void usage(FILE *out)
{
    fprintf(out,
            "usage: leapflap synth function --input-deg A,B,C[,...] --output-deg D,E,F[,...]\n"
            "                               [--ground G] [--form norton|uicker] [common "
            "options]\n"
            "       leapflap synth motion --poses \"x,y,deg;x,y,deg;x,y,deg\"\n"
            "                             (--moving-pivots \"x,y;x,y\" | --fixed-pivots "
            "\"x,y;x,y\"\n"
            "                              | --free-deg b2,b3,g2,g3) [common options]\n\n"
            "function  Freudenstein function generation (Norton form: K1 = d/a, K2 = d/c,\n"
            "          K3 = (a^2 - b^2 + c^2 + d^2)/(2ac)): crank angles A,B,C [deg] to\n"
            "          rocker angles D,E,F [deg], both counter-clockwise from the ground line\n"
            "          O2->O4; exact for three pairs, least squares for more (up to %d).\n"
            "  --ground G            ground length d (any length unit, in [1e-100, 1e100];\n"
            "                        default 1)\n"
            "  --form F              output angles measured O4->B (norton, default) or\n"
            "                        B->O4 (uicker, = norton + 180 deg)\n"
            "          A negative crank or rocker (K1 or K2 < 0) is a real link whose angle\n"
            "          datum is turned by 180 deg: reported as crank_flipped/rocker_flipped.\n\n"
            "motion    three coupler poses: point P (x, y, any length unit) and the angle\n"
            "          [deg] of a line fixed to the coupler, in the fixed frame. One of:\n"
            "  --moving-pivots A;B   circle points A1, B1 at pose 1 (crank side first); the\n"
            "                        fixed pivots are the centres of their three positions\n"
            "  --fixed-pivots O2;O4  centre points; the moving pivots follow by inversion\n"
            "  --free-deg b2,b3,g2,g3  standard-form dyads: crank rotations beta2, beta3 and\n"
            "                        rocker rotations gamma2, gamma3 from pose 1 [deg]\n"
            "          The result is checked for circuit, branch and order defects (crank\n"
            "          driven, positions in the given order).\n\n"
            "JSON keys: ground, crank, coupler, rocker, grashof, grashof_margin, barker_type,\n"
            "barker_code (and barker_class, barker_name, rotates); function adds K1, K2, K3\n"
            "(Norton), K1U, K2U, K3U (Uicker), crank_signed, rocker_signed, crank_flipped,\n"
            "rocker_flipped, branch, least_squares, residual_rms, max_error_deg, defects,\n"
            "points; motion adds method, fixed_pivots and moving_pivots ([x, y] at pose 1),\n"
            "ground_angle_deg, coupler_point, poses, pose_error, defects.\n"
            "Figure: DIR/synth-function.svg or DIR/synth-motion.svg (the linkage at its\n"
            "precision positions with the coupler curve).\n\n%s",
            MAXPTS, cli_common_help);
}

/* Parse "x,y;x,y;..." into @p out rows of @p width numbers; returns rows or -1. */
static int parse_rows(const char *cmd, const char *opt, const char *s, int width, double *out,
                      int maxrows)
{
    char buf[2048];
    if (strlen(s) >= sizeof buf) {
        cli_error(cmd, "%s: value too long", opt);
        return -1;
    }
    snprintf(buf, sizeof buf, "%s", s);
    int n = 0;
    for (char *tok = buf, *next; tok; tok = next) {
        next = strchr(tok, ';');
        if (next) {
            *next++ = '\0';
        }
        if (*tok == '\0') {
            continue; /* empty entry (e.g. a trailing ';') */
        }
        if (n >= maxrows) {
            cli_error(cmd, "%s '%s': at most %d entries separated by ';'", opt, s, maxrows);
            return -1;
        }
        double v[8];
        int k = cli_parse_list(cmd, opt, tok, v, 8);
        if (k < 0) {
            return -1;
        }
        if (k != width) {
            cli_error(cmd, "%s: entry %d '%s' has %d numbers, expected %d", opt, n + 1, tok, k,
                      width);
            return -1;
        }
        memcpy(out + (size_t)n * width, v, sizeof(double) * width);
        n++;
    }
    return n;
}

/* Two pivots "x,y;x,y" into piv[4]; 0 or -1 (message printed). */
static int parse_pivots(const char *cmd, const char *opt, const char *v, double *piv)
{
    int n = parse_rows(cmd, opt, v, 2, piv, 2);
    if (n < 0) {
        return -1;
    }
    if (n != 2) {
        cli_error(cmd, "%s '%s': expected two pivots \"x,y;x,y\"", opt, v);
        return -1;
    }
    return 0;
}

static void json_defects(cli_json *j, const lf_defects *d)
{
    cli_json *o = cli_json_child(j, "defects");
    cli_json_bool(o, "circuit", d->circuit);
    cli_json_bool(o, "branch", d->branch);
    cli_json_bool(o, "order", d->order);
    cli_json_int(o, "direction", d->direction);
}

static void warn_defects(const cli_opts *o, const lf_defects *d)
{
    if (d->circuit) {
        fprintf(
            stderr,
            "leapflap %s: warning: circuit defect: the positions lie on different circuits; the "
            "linkage cannot move through them without being taken apart\n",
            o->cmd);
    }
    if (d->branch) {
        fprintf(
            stderr,
            "leapflap %s: warning: branch defect: a toggle lies between the positions; the crank "
            "cannot drive the linkage through them\n",
            o->cmd);
    }
    if (d->order) {
        fprintf(stderr,
                "leapflap %s: warning: order defect: a crank turning one way does not reach the "
                "positions in the given order\n",
                o->cmd);
    }
}

/* Common part of both subcommands: config for the Grashof tolerance. */
static int load_rtol(const cli_opts *o, double *rtol)
{
    static lf_model model;
    lf_config cfg;
    lf_error err;
    lf_error_clear(&err);
    if (lf_model_init(&model, &cfg, &err) != LF_OK) {
        return cli_fail_json(o, &err);
    }
    int rc = cli_load_config(&cfg, o);
    if (rc == CLI_EXIT_OK) {
        *rtol = model.leg.grashof_rtol;
    }
    return rc;
}

static int finish_figure(cli_opts *o, cli_json *j, const char *name, const char *title,
                         const lf_fourbar *fb, const double origin[2], double phi, int n,
                         const double *t2, const lf_branch *br, double p, double delta,
                         const double (*marks)[2], int nmarks)
{
    if (o->no_figures) {
        return CLI_EXIT_OK;
    }
    if (cli_make_outdir(o) != 0) {
        return CLI_EXIT_USAGE;
    }
    char path[1024], lab[MAXPTS][32];
    const char *labels[MAXPTS];
    for (int i = 0; i < n && i < MAXPTS; i++) {
        snprintf(lab[i], sizeof lab[i], "position %d", i + 1);
        labels[i] = lab[i];
    }
    if (cli_link_figure(o, name, title, fb, origin, phi, n, t2, br, labels, p, delta, marks, nmarks,
                        path, sizeof path) != 0) {
        return CLI_EXIT_FAIL;
    }
    cli_json_str(j, "figure", path);
    cli_info(o, "wrote %s", path);
    return CLI_EXIT_OK;
}

static int synth_function(int argc, char **argv)
{
    cli_opts o;
    cli_opts_init(&o, "synth function");
    double in[MAXPTS], out[MAXPTS], ground = 1.0;
    int nin = -1, nout = -1;
    lf_fgen_form form = LF_FGEN_NORTON;
    for (int i = 2; i < argc; i++) {
        const char *v;
        int r;
        if ((r = cli_opt_value(argc, argv, &i, "--input-deg", &v)) != 0) {
            if (r < 0 || (nin = cli_parse_list(o.cmd, "--input-deg", v, in, MAXPTS)) < 0) {
                return CLI_EXIT_USAGE;
            }
        } else if ((r = cli_opt_value(argc, argv, &i, "--output-deg", &v)) != 0) {
            if (r < 0 || (nout = cli_parse_list(o.cmd, "--output-deg", v, out, MAXPTS)) < 0) {
                return CLI_EXIT_USAGE;
            }
        } else if ((r = cli_opt_value(argc, argv, &i, "--ground", &v)) != 0) {
            if (r < 0 || cli_parse_double(o.cmd, "--ground", v, &ground) != 0) {
                return CLI_EXIT_USAGE;
            }
        } else if ((r = cli_opt_value(argc, argv, &i, "--form", &v)) != 0) {
            if (r < 0) {
                return CLI_EXIT_USAGE;
            }
            if (strcmp(v, "norton") == 0) {
                form = LF_FGEN_NORTON;
            } else if (strcmp(v, "uicker") == 0) {
                form = LF_FGEN_UICKER;
            } else {
                cli_error(o.cmd, "--form '%s': must be norton or uicker", v);
                return CLI_EXIT_USAGE;
            }
        } else if ((r = cli_link_other_opt(argc, argv, &i, &o, usage, "synth")) >= 0) {
            return r;
        }
    }
    if (nin < 0 || nout < 0) {
        cli_error(o.cmd, "--input-deg and --output-deg are both required");
        return CLI_EXIT_USAGE;
    }
    if (nin != nout) {
        cli_error(o.cmd, "%d input angles but %d output angles: give one output per input", nin,
                  nout);
        return CLI_EXIT_USAGE;
    }
    if (nin < 3) {
        cli_error(o.cmd, "%d precision pairs: at least 3 are needed", nin);
        return CLI_EXIT_USAGE;
    }
    if (cli_link_check_length(o.cmd, "--ground", "ground", ground) != 0) {
        return CLI_EXIT_USAGE;
    }
    double rtol = 0;
    int rc = load_rtol(&o, &rtol);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    double t2[MAXPTS], t4[MAXPTS];
    for (int i = 0; i < nin; i++) {
        t2[i] = in[i] * DEG;
        t4[i] = out[i] * DEG;
    }
    lf_fgen g;
    lf_error err;
    lf_error_clear(&err);
    if (lf_fgen_synth(t2, t4, nin, ground, form, &g, &err) != LF_OK) {
        return cli_fail_json(&o, &err);
    }
    cli_json *j = cli_json_object();
    rc = cli_link_json_class(j, o.cmd, &g.fb, rtol);
    if (rc != CLI_EXIT_OK) {
        cli_json_free(j);
        return rc;
    }
    cli_json_num(j, "K1", g.K1);
    cli_json_num(j, "K2", g.K2);
    cli_json_num(j, "K3", g.K3);
    cli_json_num(j, "K1U", g.K1U);
    cli_json_num(j, "K2U", g.K2U);
    cli_json_num(j, "K3U", g.K3U);
    cli_json_num(j, "crank_signed", g.crank_signed_m);
    cli_json_num(j, "rocker_signed", g.rocker_signed_m);
    cli_json_bool(j, "crank_flipped", g.crank_flipped);
    cli_json_bool(j, "rocker_flipped", g.rocker_flipped);
    cli_json_str(j, "form", form == LF_FGEN_UICKER ? "uicker" : "norton");
    cli_json_bool(j, "least_squares", g.least_squares);
    cli_json_num(j, "residual_rms", g.residual_rms);
    if (g.branch >= 0) {
        cli_json_str(j, "branch", cli_link_branch_name(g.branch));
        cli_json_num(j, "max_error_deg", g.max_error_rad / DEG);
    } else {
        cli_json_null(j, "branch");
    }
    json_defects(j, &g.defects);
    /* the physical angles of each position (datum flips applied) and the output generated */
    double off2 = g.crank_flipped ? PI_ : 0.0, off4 = g.rocker_flipped ? PI_ : 0.0;
    if (form == LF_FGEN_UICKER) {
        off4 -= PI_;
    }
    double pt2[MAXPTS];
    lf_branch pbr[MAXPTS];
    cli_json *pts = cli_json_array(j, "points");
    for (int i = 0; i < nin; i++) {
        cli_json *q = cli_json_push_object(pts);
        cli_json_num(q, "input_deg", in[i]);
        cli_json_num(q, "output_deg", out[i]);
        pt2[i] = t2[i] + off2;
        pbr[i] = g.branch >= 0 ? (lf_branch)g.branch : LF_BRANCH_OPEN;
        lf_fourbar_kin k;
        if (g.branch >= 0 && lf_fourbar_position(&g.fb, pbr[i], pt2[i], &k, NULL) == LF_OK) {
            double gen = t4[i] + remainder(k.theta_rad[LF_ROCKER] - off4 - t4[i], 2 * PI_);
            cli_json_num(q, "generated_deg", gen / DEG);
        }
    }
    if (!o.json) {
        printf("Freudenstein (Norton): K1 = %.6g, K2 = %.6g, K3 = %.6g; Uicker: K1U = %.6g, "
               "K2U = %.6g, K3U = %.6g\n",
               g.K1, g.K2, g.K3, g.K1U, g.K2U, g.K3U);
        printf("signed crank a = d/K1 = %.6g, signed rocker c = d/K2 = %.6g, b^2 = %.6g\n",
               g.crank_signed_m, g.rocker_signed_m, g.coupler_sq_m2);
        lf_fourbar_class c;
        lf_fourbar_classify(&g.fb, rtol, &c, NULL);
        printf("linkage: ground %.6g, crank %.6g, coupler %.6g, rocker %.6g; Grashof margin "
               "%+.6g; Barker %s (type %d)\n",
               g.fb.ground_m, g.fb.crank_m, g.fb.coupler_m, g.fb.rocker_m, c.grashof_margin_m,
               c.barker_code, c.barker_type);
        if (g.least_squares) {
            printf("least squares over %d pairs: rms residual %.3g\n", nin, g.residual_rms);
        }
        if (g.branch >= 0) {
            printf("precision pairs generated on the %s branch, largest output error %.3g deg\n",
                   cli_link_branch_name(g.branch), g.max_error_rad / DEG);
        }
    }
    if (g.crank_flipped) {
        cli_info(&o,
                 "note: K1 < 0: the crank is a real link of length %.6g whose angle datum "
                 "is turned by 180 deg (physical crank angle = input + 180 deg)",
                 g.fb.crank_m);
    }
    if (g.rocker_flipped) {
        cli_info(&o,
                 "note: K2 < 0: the rocker is a real link of length %.6g whose angle datum "
                 "is turned by 180 deg (physical rocker angle = output + 180 deg)",
                 g.fb.rocker_m);
    }
    if (g.branch < 0) {
        fprintf(stderr,
                "leapflap %s: warning: the precision pairs are not all generated on one assembly "
                "branch\n",
                o.cmd);
    }
    warn_defects(&o, &g.defects);
    const double origin[2] = {0, 0};
    rc = finish_figure(&o, j, "synth-function.svg", "Function generator at its precision positions",
                       &g.fb, origin, 0.0, nin < 8 ? nin : 8, pt2, pbr, 0.5 * g.fb.coupler_m, 0.0,
                       NULL, 0);
    if (o.json) {
        cli_json_print(j, stdout);
    }
    cli_json_free(j);
    return rc;
}

static int synth_motion(int argc, char **argv)
{
    cli_opts o;
    cli_opts_init(&o, "synth motion");
    double poses[3 * 3], piv[2 * 2], fr[4];
    int nposes = -1, have_mov = 0, have_fix = 0, have_free = 0;
    for (int i = 2; i < argc; i++) {
        const char *v;
        int r;
        if ((r = cli_opt_value(argc, argv, &i, "--poses", &v)) != 0) {
            if (r < 0 || (nposes = parse_rows(o.cmd, "--poses", v, 3, poses, 3)) < 0) {
                return CLI_EXIT_USAGE;
            }
        } else if ((r = cli_opt_value(argc, argv, &i, "--moving-pivots", &v)) != 0) {
            if (r < 0 || parse_pivots(o.cmd, "--moving-pivots", v, piv) != 0) {
                return CLI_EXIT_USAGE;
            }
            have_mov = 1;
        } else if ((r = cli_opt_value(argc, argv, &i, "--fixed-pivots", &v)) != 0) {
            if (r < 0 || parse_pivots(o.cmd, "--fixed-pivots", v, piv) != 0) {
                return CLI_EXIT_USAGE;
            }
            have_fix = 1;
        } else if ((r = cli_opt_value(argc, argv, &i, "--free-deg", &v)) != 0) {
            if (r < 0 || cli_link_parse_fixed(o.cmd, "--free-deg", v, fr, 4,
                                              "four angles b2,b3,g2,g3 [deg]")) {
                return CLI_EXIT_USAGE;
            }
            have_free = 1;
        } else if ((r = cli_link_other_opt(argc, argv, &i, &o, usage, "synth")) >= 0) {
            return r;
        }
    }
    if (nposes != 3) {
        cli_error(o.cmd, nposes < 0 ? "--poses is required: three poses \"x,y,deg;x,y,deg;x,y,"
                                      "deg\""
                                    : "--poses: exactly three poses are needed");
        return CLI_EXIT_USAGE;
    }
    if (have_mov + have_fix + have_free != 1) {
        cli_error(o.cmd, "give exactly one of --moving-pivots, --fixed-pivots, --free-deg");
        return CLI_EXIT_USAGE;
    }
    for (int i = 0; i < 3 * 3; i++) {
        /* x, y of each pose (its angle is checked for being finite by the parser) */
        if (i % 3 != 2 && cli_link_check_coord(o.cmd, "--poses", poses[i]) != 0) {
            return CLI_EXIT_USAGE;
        }
    }
    const char *pivopt = have_mov ? "--moving-pivots" : "--fixed-pivots";
    for (int i = 0; i < 4 && !have_free; i++) {
        if (cli_link_check_coord(o.cmd, pivopt, piv[i]) != 0) {
            return CLI_EXIT_USAGE;
        }
    }
    double rtol = 0;
    int rc = load_rtol(&o, &rtol);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    lf_pose P[3];
    for (int i = 0; i < 3; i++) {
        P[i] = (lf_pose){poses[3 * i], poses[3 * i + 1], poses[3 * i + 2] * DEG};
    }
    const double pv[2][2] = {{piv[0], piv[1]}, {piv[2], piv[3]}};
    lf_mgen m;
    lf_error err;
    lf_error_clear(&err);
    lf_status s;
    const char *method;
    if (have_mov) {
        method = "circle_points";
        s = lf_mgen_circle_points(P, pv, &m, &err);
    } else if (have_fix) {
        method = "inversion";
        s = lf_mgen_inversion(P, pv, &m, &err);
    } else {
        method = "dyads";
        double f[4] = {fr[0] * DEG, fr[1] * DEG, fr[2] * DEG, fr[3] * DEG};
        s = lf_mgen_dyads(P, f, &m, &err);
    }
    if (s != LF_OK) {
        return cli_fail_json(&o, &err);
    }
    cli_json *j = cli_json_object();
    rc = cli_link_json_class(j, o.cmd, &m.fb, rtol);
    if (rc != CLI_EXIT_OK) {
        cli_json_free(j);
        return rc;
    }
    cli_json_str(j, "method", method);
    cli_json *fp = cli_json_array(j, "fixed_pivots");
    cli_json *a = cli_json_push_array(fp);
    cli_json_push_num(a, m.o2_m[0]);
    cli_json_push_num(a, m.o2_m[1]);
    a = cli_json_push_array(fp);
    cli_json_push_num(a, m.o4_m[0]);
    cli_json_push_num(a, m.o4_m[1]);
    cli_json *mp = cli_json_array(j, "moving_pivots");
    a = cli_json_push_array(mp);
    cli_json_push_num(a, m.a_m[0][0]);
    cli_json_push_num(a, m.a_m[0][1]);
    a = cli_json_push_array(mp);
    cli_json_push_num(a, m.b_m[0][0]);
    cli_json_push_num(a, m.b_m[0][1]);
    cli_json_num(j, "ground_angle_deg", m.ground_angle_rad / DEG);
    cli_json *cp = cli_json_child(j, "coupler_point");
    cli_json_num(cp, "p", m.coupler_p_m);
    cli_json_num(cp, "delta_deg", m.coupler_delta_rad / DEG);
    cli_json *ps = cli_json_array(j, "poses");
    for (int i = 0; i < 3; i++) {
        cli_json *q = cli_json_push_object(ps);
        cli_json_num(q, "crank_deg", m.theta2_rad[i] / DEG);
        cli_json_num(q, "coupler_deg", m.theta3_rad[i] / DEG);
        cli_json_num(q, "rocker_deg", m.theta4_rad[i] / DEG);
        cli_json_num(q, "crank_fixed_frame_deg",
                     remainder(m.theta2_rad[i] + m.ground_angle_rad, 2 * PI_) / DEG);
        cli_json_num(q, "rocker_fixed_frame_deg",
                     remainder(m.theta4_rad[i] + m.ground_angle_rad, 2 * PI_) / DEG);
        cli_json_str(q, "branch", cli_link_branch_name(m.branch[i]));
        cli_json_num_array(q, "A", m.a_m[i], 2);
        cli_json_num_array(q, "B", m.b_m[i], 2);
    }
    cli_json *pe = cli_json_child(j, "pose_error");
    cli_json_num(pe, "position", m.pose_error_m);
    cli_json_num(pe, "angle_deg", m.pose_error_rad / DEG);
    json_defects(j, &m.defects);
    if (!o.json) {
        lf_fourbar_class c;
        lf_fourbar_classify(&m.fb, rtol, &c, NULL);
        printf("method: %s\n", method);
        printf("fixed pivots: O2 = (%.6g, %.6g), O4 = (%.6g, %.6g); ground angle %.6g deg\n",
               m.o2_m[0], m.o2_m[1], m.o4_m[0], m.o4_m[1], m.ground_angle_rad / DEG);
        printf("moving pivots at pose 1: A1 = (%.6g, %.6g), B1 = (%.6g, %.6g)\n", m.a_m[0][0],
               m.a_m[0][1], m.b_m[0][0], m.b_m[0][1]);
        printf("links: ground %.6g, crank %.6g, coupler %.6g, rocker %.6g; Grashof margin "
               "%+.6g; Barker %s (type %d)\n",
               m.fb.ground_m, m.fb.crank_m, m.fb.coupler_m, m.fb.rocker_m, c.grashof_margin_m,
               c.barker_code, c.barker_type);
        for (int i = 0; i < 3; i++) {
            printf("pose %d: crank %.6g deg, rocker %.6g deg (from O2->O4), %s branch\n", i + 1,
                   m.theta2_rad[i] / DEG, m.theta4_rad[i] / DEG, cli_link_branch_name(m.branch[i]));
        }
        printf("re-analysis reproduces the poses to %.3g (position), %.3g deg\n", m.pose_error_m,
               m.pose_error_rad / DEG);
    }
    warn_defects(&o, &m.defects);
    double marks[3][2];
    for (int i = 0; i < 3; i++) {
        marks[i][0] = P[i].x_m;
        marks[i][1] = P[i].y_m;
    }
    rc = finish_figure(&o, j, "synth-motion.svg", "Three-position motion generation", &m.fb, m.o2_m,
                       m.ground_angle_rad, 3, m.theta2_rad, m.branch, m.coupler_p_m,
                       m.coupler_delta_rad, (const double(*)[2])marks, 3);
    if (o.json) {
        cli_json_print(j, stdout);
    }
    cli_json_free(j);
    return rc;
}

int cli_cmd_synth(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return CLI_EXIT_USAGE;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
        usage(stdout);
        return CLI_EXIT_OK;
    }
    if (strcmp(argv[1], "function") == 0) {
        return synth_function(argc, argv);
    }
    if (strcmp(argv[1], "motion") == 0) {
        return synth_motion(argc, argv);
    }
    cli_error("synth", "unknown subcommand '%s' (expected function or motion)", argv[1]);
    return CLI_EXIT_USAGE;
}
