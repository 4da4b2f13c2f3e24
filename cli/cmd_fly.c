/* SPDX-License-Identifier: MIT */
/* leapflap fly: the flight stage from the leap's lift-off ([flight] start =
 * leap: design -> leap -> flight), from a given state (start = given) or from
 * rest on the ground (start = ground). Writes fly.csv and the flight figures;
 * JSON: the outcome in words, the steady state, the leap and the hand-over. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "flight_out.h"
#include "json.h"
#include "leapflap/model.h"

static void usage(FILE *out)
{
    fprintf(out,
            "usage: leapflap fly [--config FILE] [--set SECTION.KEY=VAL ...] [--dt S] [--json]\n"
            "                    [--out DIR] [--no-figures] [--quiet]\n\n"
            "Longitudinal flight of body, flapping wings (DeLaurier MST) and tail: from the\n"
            "leap's lift-off ([flight] start = leap, the wings may already flap in the stance:\n"
            "[drive] start = stance), from a given state (start = given: x0_m, z0_m (m),\n"
            "speed0_m_s (m/s), path0_rad, pitch0_rad (rad), q0_rad_s (rad/s)) or at rest on the\n"
            "ground (start = ground). Ground contact: sit, slide, bounce. It stops at\n"
            "[flight] t_end_s (s), at a crash, stall or divergence, and says why.\n\n"
            "Options:\n"
            "  --dt S        spacing of the time-series samples in s (default [flight]\n"
            "                output_dt_s = 0.005 s)\n\n"
            "Parameters: [flight] (start, mass, ground, tolerances, steady-state criterion),\n"
            "[tail], [drive] (schedule off|constant|ramp, start liftoff|stance, theta_a_mode\n"
            "body|hold), [wing] frequency_hz (Hz), theta_a_rad (rad), [air], [mst], and for\n"
            "start = leap [leg], [body], [spring], [leap]; `leapflap config keys` lists them.\n\n"
            "Files in DIR: fly.csv (t_s, phase, x_m, z_m, u_m_s, w_m_s, pitch_rad, q_rad_s,\n"
            "vx_m_s, vz_m_s, airspeed_m_s, alpha_rad, lift_N, thrust_N, aero_fx_N, aero_fz_N,\n"
            "tail_lift_N, leg_fx_N, leg_fz_N, frequency_hz, beta_rad, theta_a_rad, power_W),\n"
            "fly_displacement.svg (height, distance, lift: paper Figs. 13/14), fly_speed.svg\n"
            "(airspeed, climb rate), fly_handover.svg (leg and aerodynamic force, start = leap).\n"
            "JSON keys: outcome, reason, event_time_s (s), steady {reached, speed_m_s,\n"
            "climb_rate_m_s, horizontal_speed_m_s, path_angle_deg, time_s}, leap {...},\n"
            "handover {wings_carry_weight, carry_time_s, max_carry_fraction}, max_height_m,\n"
            "range_m, energy {...}, files.\n"
            "[control] enabled = on (docs/control.md): the elevator and the flapping frequency\n"
            "are flown by a controller designed about the [trim] orbit; fly.csv gains\n"
            "elevator_rad, elevator_cmd_rad, elevator_rate_rad_s, frequency_cmd_hz,\n"
            "frequency_rate_hz_s, elec_power_W, control_mode, the JSON a control {...} object\n"
            "(engage_time_s, actuator ranges and largest rates, time_at_limit_s {...}).\n"
            "Exit status 0 whenever the flight was simulated, whatever its outcome.\n\n%s",
            cli_common_help);
}

int cli_cmd_fly(int argc, char **argv)
{
    cli_opts o;
    cli_opts_init(&o, "fly");
    double dt = 0.0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            usage(stdout);
            return CLI_EXIT_OK;
        }
        const char *v = NULL;
        int r = cli_common_opt(argc, argv, &i, &o);
        if (r < 0) {
            return CLI_EXIT_USAGE;
        }
        if (r > 0) {
            continue;
        }
        r = cli_opt_value(argc, argv, &i, "--dt", &v);
        if (r < 0) {
            return CLI_EXIT_USAGE;
        }
        if (r > 0) {
            if (cli_parse_double("fly", "--dt", v, &dt) != 0) {
                return CLI_EXIT_USAGE;
            }
            if (!(dt > 0)) {
                cli_error("fly", "--dt %s: the sample spacing must be > 0 s", v);
                return CLI_EXIT_USAGE;
            }
            continue;
        }
        cli_error("fly", "unknown option '%s' (see leapflap fly --help)", argv[i]);
        return CLI_EXIT_USAGE;
    }
    static lf_model m;
    lf_config cfg;
    lf_error err;
    lf_error_clear(&err);
    int rc = cli_fo_load_model(&o, &m, &cfg);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    /* the time series is held in memory: refuse one that would not fit in 1 GiB */
    const double dts = dt > 0 ? dt : m.flight.output_dt_s, max_bytes = 1073741824.0;
    const double nwant = m.flight.t_end_s / dts;
    if (!(nwant * (double)sizeof(lf_flight_sample) <= max_bytes)) {
        cli_error("fly",
                  "%s = %g s over [flight] t_end_s = %g s gives %.3g samples (%.3g GB; the "
                  "limit is 1 GiB of samples): raise the sample spacing",
                  dt > 0 ? "--dt" : "[flight] output_dt_s", dts, m.flight.t_end_s, nwant,
                  nwant * (double)sizeof(lf_flight_sample) / 1e9);
        return CLI_EXIT_USAGE;
    }
    size_t cap = cli_fo_samples_capacity(&m, dt);
    lf_flight_sample *smp = calloc(cap, sizeof *smp);
    if (!smp) {
        cli_error("fly", "out of memory for %zu samples", cap);
        return CLI_EXIT_FAIL;
    }
    static const char *const starts[] = {"leap", "given", "ground"};
    cli_info(&o, "flight from %s, %g s, %g Hz, theta_a %.3g deg", starts[m.flight.start],
             m.flight.t_end_s, m.drive.schedule ? m.wing.frequency_hz : 0.0,
             m.wing.theta_a_rad * 57.29577951308232);
    lf_pipeline_opts po;
    lf_pipeline_opts_default(&po);
    po.samples = smp;
    po.samples_cap = cap;
    po.sample_dt_s = dt;
    lf_pipeline_result r;
    lf_status st = lf_pipeline_run(&m, &po, &r, &err);
    if (st != LF_OK) {
        free(smp);
        return cli_fail_json(&o, &err);
    }
    cli_info(&o, "%s", r.flight.reason);
    if (cli_make_outdir(&o) != 0) {
        free(smp);
        return CLI_EXIT_USAGE;
    }
    if (cli_fo_write_csv_control(&o, "fly.csv", smp, r.nsamples, m.control.enabled) != 0) {
        free(smp);
        return CLI_EXIT_FAIL;
    }
    int figs = 0, handover = cli_fo_has_handover(smp, r.nsamples);
    if (!o.no_figures && r.nsamples >= 2) {
        char perr[512] = "";
        double W = r.flight.mass_kg * LF_G0;
        if (cli_fo_figures(&o, "fly", "flight", smp, r.nsamples, W, perr, sizeof perr) != 0) {
            cli_error("fly", "figure: %s", perr);
            free(smp);
            return CLI_EXIT_FAIL;
        }
        figs = 1;
    }
    free(smp);
    if (o.json) {
        cli_json *j = cli_json_object();
        cli_json_str(j, "command", "fly");
        cli_json_str(j, "start", starts[m.flight.start]);
        cli_fo_json_flight(j, &r);
        cli_json_int(j, "samples", (long)r.nsamples);
        cli_json *fl = cli_json_array(j, "files");
        cli_json_push_str(fl, "fly.csv");
        if (figs) {
            cli_json_push_str(fl, "fly_displacement.svg");
            cli_json_push_str(fl, "fly_speed.svg");
            if (handover) {
                cli_json_push_str(fl, "fly_handover.svg");
            }
        }
        cli_json_print(j, stdout);
        cli_json_free(j);
    }
    /* the leap never left the ground: nothing flew (as `leapflap leap` exits 1) */
    return r.leap_run && !r.lifted_off ? CLI_EXIT_FAIL : CLI_EXIT_OK;
}
