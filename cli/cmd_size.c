/* SPDX-License-Identifier: MIT */
/* leapflap size: the paper's weight determination (section 5, eq. 11),
 * W = 1/2 C_L rho V^2 S: the weight the wing carries at a speed, or the speed
 * needed to carry a weight. */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "json.h"
#include "leapflap/model.h"

static void usage(FILE *out)
{
    fprintf(
        out,
        "usage: leapflap size [--config FILE] [--set SECTION.KEY=VAL ...] [--cl C_L]\n"
        "                     [--density KG_M3] [--area M2] [--speed M_S] [--weight N]\n"
        "                     [--mass KG] [--json] [--quiet]\n\n"
        "Weight determination of the paper (eq. 11): W = 1/2 C_L rho V^2 S.\n"
        "Without a weight it computes the weight carried at the speed; with a weight\n"
        "(or a mass) it computes the speed needed.\n"
        "  --cl C_L          cruise lift coefficient [1]        ([size] lift_coefficient)\n"
        "  --density KG_M3   air density rho [kg/m^3]            ([air] density_kg_m3)\n"
        "  --area M2         wing area S of both wings [m^2]     (default: the [wing] planform)\n"
        "  --speed M_S       flight speed V [m/s]                ([flight] speed_m_s)\n"
        "  --weight N        weight to carry [N]                 ([size] weight_N; 0: compute it)\n"
        "  --mass KG         mass to carry [kg], weight = mass * %.2f m/s^2\n"
        "The paper: C_L 0.873, rho 1.25 kg/m^3, V 10 m/s, S 0.0121 m^2 -> 0.660 N.\n"
        "JSON keys: lift_coefficient, density_kg_m3, area_m2, speed_m_s, weight_N, mass_kg,\n"
        "solved_for (\"weight\" or \"speed\").\n\n%s",
        LF_G0, cli_common_help);
}

int cli_cmd_size(int argc, char **argv)
{
    cli_opts o;
    cli_opts_init(&o, "size");
    double cl = -1, rho = -1, area = -1, speed = -1, weight = -1, mass = -1;
    /* key: the parameter an option sets, so that it is range-checked like the key */
    struct {
        const char *name, *section, *key;
        double *v;
        const char *text;
    } opts[] = {{"--cl", "size", "lift_coefficient", &cl, NULL},
                {"--density", "air", "density_kg_m3", &rho, NULL},
                {"--area", NULL, NULL, &area, NULL},
                {"--speed", "flight", "speed_m_s", &speed, NULL},
                {"--weight", "size", "weight_N", &weight, NULL},
                {"--mass", NULL, NULL, &mass, NULL}};
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            usage(stdout);
            return CLI_EXIT_OK;
        }
        int r = cli_common_opt(argc, argv, &i, &o);
        if (r < 0) {
            return CLI_EXIT_USAGE;
        }
        if (r > 0) {
            continue;
        }
        int done = 0;
        for (size_t k = 0; k < sizeof opts / sizeof opts[0] && !done; k++) {
            const char *v;
            int q = cli_opt_value(argc, argv, &i, opts[k].name, &v);
            if (q < 0) {
                return CLI_EXIT_USAGE;
            }
            if (q > 0) {
                if (cli_parse_double("size", opts[k].name, v, opts[k].v) != 0) {
                    return CLI_EXIT_USAGE;
                }
                if (!(*opts[k].v > 0) && !(opts[k].v == &speed && *opts[k].v == 0)) {
                    cli_error("size", "%s = %s must be > 0", opts[k].name, v);
                    return CLI_EXIT_USAGE;
                }
                opts[k].text = v;
                done = 1;
            }
        }
        if (!done) {
            cli_error("size", "unknown option '%s' (see leapflap size --help)", argv[i]);
            return CLI_EXIT_USAGE;
        }
    }
    if (weight > 0 && mass > 0) {
        cli_error("size", "give --weight or --mass, not both");
        return CLI_EXIT_USAGE;
    }
    if (speed >= 0 && (weight > 0 || mass > 0)) {
        cli_error("size",
                  "give --speed (the weight carried is computed) or --%s (the speed "
                  "needed is computed), not both",
                  weight > 0 ? "weight" : "mass");
        return CLI_EXIT_USAGE;
    }
    /* the same limits as the wing area a planform can have and the weight a key can hold */
    const double area_max = 1000, mass_max = 1e6 / LF_G0;
    if (area > area_max) {
        cli_error("size", "--area = %g m^2: out of range (allowed: (0, %g] m^2)", area, area_max);
        return CLI_EXIT_USAGE;
    }
    if (mass > mass_max) {
        cli_error("size", "--mass = %g kg: out of range (allowed: (0, %.6g] kg)", mass, mass_max);
        return CLI_EXIT_USAGE;
    }
    static lf_model m;
    lf_config cfg;
    lf_error err;
    lf_error_clear(&err);
    if (lf_model_init(&m, &cfg, &err) != LF_OK) {
        return cli_fail_json(&o, &err);
    }
    int rc = cli_load_config(&cfg, &o);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    for (size_t k = 0; k < sizeof opts / sizeof opts[0]; k++) {
        if (opts[k].section && opts[k].text &&
            lf_config_apply(&cfg, opts[k].section, opts[k].key, opts[k].text, opts[k].name, &err) !=
                LF_OK) {
            cli_error("size", "%s", err.msg);
            return CLI_EXIT_USAGE;
        }
    }
    if (speed < 0 && weight < 0 && mass < 0 && m.size.weight_N > 0) {
        weight = m.size.weight_N; /* the file asks for the speed needed */
    }
    if (cl < 0) {
        cl = m.size.lift_coefficient;
    }
    if (rho < 0) {
        rho = m.air.density_kg_m3;
    }
    if (speed < 0) {
        speed = m.aerocase.speed_m_s;
    }
    if (mass > 0) {
        weight = mass * LF_G0;
    } else if (weight < 0) {
        weight = 0; /* compute it */
    }
    if (area < 0) {
        lf_wing *w = NULL;
        if (lf_wing_create(&m.wing, &m.air, &m.mst, &w, &err) != LF_OK) {
            return cli_fail_json(&o, &err);
        }
        lf_wing_info info;
        lf_wing_get_info(w, &info);
        lf_wing_free(w);
        area = info.area_m2;
        cli_info(&o, "wing area %.6g m^2 from the [wing] planform (span %.4g m, AR %.4f)", area,
                 info.span_m, info.aspect_ratio);
    }
    const int solve_speed = weight > 0;
    lf_status st = solve_speed ? lf_size_speed(cl, rho, weight, area, &speed, &err)
                               : lf_size_weight(cl, rho, speed, area, &weight, &err);
    if (st != LF_OK) {
        return cli_fail_json(&o, &err);
    }
    if (o.json) {
        cli_json *j = cli_json_object();
        cli_json_str(j, "command", "size");
        cli_json_num(j, "lift_coefficient", cl);
        cli_json_num(j, "density_kg_m3", rho);
        cli_json_num(j, "area_m2", area);
        cli_json_num(j, "speed_m_s", speed);
        cli_json_num(j, "weight_N", weight);
        cli_json_num(j, "mass_kg", weight / LF_G0);
        cli_json_str(j, "solved_for", solve_speed ? "speed" : "weight");
        cli_json_print(j, stdout);
        cli_json_free(j);
    } else if (solve_speed) {
        printf("speed needed %.6g m/s to carry %.6g N (%.4g g) with C_L %.4g, rho %.4g kg/m^3, "
               "S %.6g m^2\n",
               speed, weight, 1000 * weight / LF_G0, cl, rho, area);
    } else {
        printf("weight carried %.6g N (%.4g g) at %.6g m/s with C_L %.4g, rho %.4g kg/m^3, "
               "S %.6g m^2\n",
               weight, 1000 * weight / LF_G0, speed, cl, rho, area);
    }
    return CLI_EXIT_OK;
}
