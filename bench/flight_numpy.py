#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The flight simulation of leapflap's `--stage flight` sweep case in plain
NumPy, written the way a researcher would: one function for the loads at an
instant (vectorised over the strips of one wing), a fixed-step classical
Runge-Kutta loop over time in Python.

It implements the same model as the C code, independently of it:
  - the wings (planform and smooth step from bench/aero_numpy.py, the NumPy
    reference of the wing alone): DeLaurier's MST with the high-angle-of-attack extension
    (mst.dynamic_stall = on: exact flow angles, the Jones/Scherer C'(k) lag,
    the per-strip separation state dX/dt = (X0 - X) V3 / (tau1 c) with the
    rate-lagged smooth static curve, finite-AR post-stall normal force) on an
    elliptical planform with area-preserving strip chords (src/aero/strip_block.c,
    src/aero/planform.c,
    src/aero/wing.c, docs/aero.md);
  - the body: longitudinal rigid body (x, z, u, w, pitch, q) with gravity,
    body drag, a quasi-steady horizontal tail with downwash, and the wings'
    apparent-mass dependence on the pitch acceleration solved by the same
    two-evaluation secant as src/flight/fl_sim.c (docs/flight.md);
  - the run: constant-frequency drive from t = 0, cycle means of airspeed and
    climb rate at each flap period, the same stall / divergence / steady
    criteria, and a stop at the first touchdown (flight.touchdown = stop),
    its time interpolated linearly inside the step.

It is the reference of bench/bench_sweep.c, which calls it as
    python3 flight_numpy.py PARAMS.json OUT.csv
PARAMS.json: {"params": {...model constants...}, "cases": [{"f":..,"U":..,
"theta_a":..}, ...], "steps_per_cycle": N}. OUT.csv: one line per case with
the final state, the outcome, the steps, and the wall and CPU time of the case.
"""
import json
import math
import sys
import time

import numpy as np

# the planform (area-preserving elliptical strip chords) and the smooth step of
# the NumPy wing reference beside this file
from aero_numpy import elliptical_strips, smoothstep

G0 = 9.81
PI = math.pi


# ---- wing --------------------------------------------------------------------------


class Wing:
    def __init__(self, p):
        self.p = p
        self.y, self.c, self.dy = elliptical_strips(p["span"], p["area"], p["strips"])
        self.area = 2 * np.sum(self.c) * self.dy
        self.ar = p["span"] ** 2 / self.area
        ar = self.ar
        self.arfac = ar / (2 + ar)
        self.c1 = p["c1_num"] * ar / (p["c1_den"] + ar)
        self.c2 = p["c2_const"] + p["c2_coef"] / ar
        if p["finite_ar"]:
            self.cd90 = p["cd_cf"] - p["cd90_drop"] * (1 - math.exp(-p["cd90_scale"] / ar))
        else:
            self.cd90 = p["cd_cf"]
        self.nstate = p["tau1"] > 0

    def loads(self, ua, wa, q, qd, beta, bd, bdd, f, tph, X):
        """Force (body axes FRD), moment about the hinge, lift, dX/dt of both wings."""
        p = self.p
        y, c, dy = self.y, self.c, self.dy
        rho, nu = p["rho"], p["nu"]
        U = math.hypot(ua, wa)
        ab = math.atan2(wa, ua) if U > 0 else 0.0
        om = 2 * PI * f
        inc = p["theta_a"]
        tha = inc + ab
        thb = tha + p["mean_pitch"]
        cb, sb = math.cos(beta), math.sin(beta)
        tw = p["twist"]
        thw = -tw * y * math.sin(om * tph)
        thwd = -tw * y * om * math.cos(om * tph)
        thwdd = tw * y * om * om * math.sin(om * tph)
        th = thb + thw
        thd = thwd + q
        thdd = thwdd + qd
        phd = thwd
        hd = -y * bd
        hdd = -y * bdd
        ph = th - tha
        cd, sd, ct, st = np.cos(ph), np.sin(ph), np.cos(th), np.sin(th)
        # exact relative velocity at 3/4 chord and its rate
        Vt = U * ct - hd * sd
        Vn3 = U * st + hd * cd + 0.75 * c * thd
        Vtd = -U * st * thd - hdd * sd - hd * cd * phd
        Vn3d = U * ct * thd + hdd * cd - hd * sd * phd + 0.75 * c * thdd
        V3s = Vt * Vt + Vn3 * Vn3
        V3 = np.sqrt(V3s)
        ag = np.arctan2(Vn3, Vt)
        agd = np.where(V3s > 0, (Vt * Vn3d - Vn3 * Vtd) / np.where(V3s > 0, V3s, 1.0), 0.0)
        adyn = ag - thb  # wrapped into (-pi, pi] only where outside it
        out = (adyn > PI) | (adyn <= -PI)
        if np.any(out):
            wr = np.mod(adyn + PI, 2 * PI)
            wr = np.where(wr <= 0, wr + 2 * PI, wr) - PI
            adyn = np.where(out, wr, adyn)
        cw, c2u = c * om, 2 * self.c2 * U
        den = cw * cw + c2u * c2u
        Fp = np.where(den > 0, 1 - self.c1 * cw * cw / np.where(den > 0, den, 1.0), 1.0)
        KG = np.where(den > 0, -2 * self.c1 * self.c2 * c * U / np.where(den > 0, den, 1.0), 0.0)
        ae = self.arfac * (Fp * adyn + KG * agd + thb + p["alpha0"])
        a3 = ae - p["alpha0"]
        T3, W3 = V3 * np.cos(a3), V3 * np.sin(a3)
        V = np.sqrt(T3 * T3 + (W3 - 0.5 * c * thd) ** 2)
        qq = 0.5 * rho * V3 * V * c * dy
        dNc = 2 * PI * np.sin(ae) * qq
        v2d = U * ct * thd + hdd * cd - hd * sd * phd + 0.5 * c * thdd
        dNa = rho * PI * c * c / 4 * v2d * dy
        dTs = p["eta_s"] * 2 * PI * np.sin(np.arctan2(W3 - 0.25 * c * thd, T3)) ** 2 * qq
        dDc = -2 * PI * p["alpha0"] * np.sin(a3) * qq
        if p["cdf_coef"] != 0:
            Re = V3 * c / nu
            Re = np.where(Re > p["re_min"], Re, p["re_min"])
            Cdf = p["cdf_coef"] / np.log10(Re) ** p["cdf_exp"]
        else:
            Cdf = 0.0
        dDf = Cdf * 0.5 * rho * Vt * np.abs(Vt) * c * dy
        ale = np.arctan2(W3 - 0.75 * c * thd, T3)
        Vn2 = U * st + hd * cd + 0.5 * c * thd
        Vhat = np.sqrt(Vt * Vt + Vn2 * Vn2)
        if p["finite_ar"]:
            sn = np.where(Vhat > 0, np.abs(Vn2) / np.where(Vhat > 0, Vhat, 1.0), 0.0)
            dNs = self.cd90 * 0.5 * rho * Vhat * Vn2 / (p["deep_a"] + p["deep_b"] * sn) * c * dy
        else:
            dNs = p["cd_cf"] * 0.5 * rho * Vhat * Vn2 * c * dy
        # separation: static curve of the rate-lagged leading-edge angle
        if p["tau2"] > 0:
            lagc = np.where(V3 > 0, p["tau2"] * c / np.where(V3 > 0, V3, 1.0) * agd, 0.0)
            lagc = np.clip(lagc, -PI, PI)
        else:
            lagc = 0.0
        a = ale - lagc
        w = p["stall_width"]
        if w > 0:
            X0 = (1 - smoothstep((a - p["stall_max"]) / w)) * (1 - smoothstep((p["stall_min"] - a) / w))
        else:
            X0 = ((a >= p["stall_min"]) & (a <= p["stall_max"])).astype(float)
        if self.nstate:
            rate = V3 / (p["tau1"] * c)
            Xs = np.clip(X, 0.0, 1.0)
            Xdot = (X0 - X) * rate
        else:
            Xs, Xdot = X0, None
        Y = 1 - Xs
        dNa_s = p["sep_am"] * dNa
        dMac = p["cmac"] * qq * c
        dMa = -(rho * PI * c**3 * thd * U / 16 + rho * PI * c**4 * thdd / 128) * dy
        N = Xs * (dNc + dNa) + Y * (dNs + dNa_s)
        Fc = Xs * (dTs - dDc - dDf)
        n_qc = Xs * dNc
        n_hc = Xs * dNa + Y * (dNs + dNa_s)
        couple = Xs * (dMac + dMa)
        # strip force in the flapping-axis frame and its moment about the hinge
        phi = p["mean_pitch"] + thw
        cp, sp = np.cos(phi), np.sin(phi)
        fxs = -N * sp + Fc * cp
        fzs = -cb * (N * cp + Fc * sp)
        xle = p["axis_chord_frac"] * c
        zle = -y * sb
        nx, nz, tx, tz = -sp, -cp * cb, cp, -sp * cb
        m = np.zeros_like(y)
        for xi, nf in ((0.25 * c, n_qc), (0.5 * c, n_hc)):
            rx, rz = xle - xi * tx, zle - xi * tz
            m += rz * (nf * nx) - rx * (nf * nz)
        m += zle * (Fc * tx) - xle * (Fc * tz) + couple * cb
        FxF, FzF = 2 * np.sum(fxs), 2 * np.sum(fzs)
        fxb = FxF * math.cos(inc) + FzF * math.sin(inc)
        fzb = -FxF * math.sin(inc) + FzF * math.cos(inc)
        lift = fxb * math.sin(ab) - fzb * math.cos(ab)
        return fxb, fzb, 2 * np.sum(m), lift, Xdot


# ---- body ---------------------------------------------------------------------------


class Flight:
    NB = 9  # x, z, u, w, pitch, q, int airspeed, int fz_world, int alpha

    def __init__(self, p):
        self.p = p
        self.wing = Wing(p)
        self.nw = len(self.wing.y) if self.wing.nstate else 0

    def drive(self, t, f):
        """Flapping angle and rates, frequency seen, phase time. The drive runs from
        t = 0 on (the wings are held before); at t = 0 itself the value for t -> 0+
        is used, so that the first Runge-Kutta stage integrates the flapping
        flight (C's CVODE sees the held drive only at the single instant t = 0)."""
        p = self.p
        G, om = p["amplitude"], 2 * PI * f
        if t < 0.0:
            return p["beta0"] + G, 0.0, 0.0, 1e-6, 0.0
        return (p["beta0"] + G * math.cos(om * t), -G * om * math.sin(om * t),
                -G * om * om * math.cos(om * t), f, t)

    def loads_at(self, t, y, qd, f):
        p, wing = self.p, self.wing
        u, w, th, q = y[2], y[3], y[4], y[5]
        U = math.hypot(u, w)
        b, bd, bdd, fs, tph = self.drive(t, f)
        xh, zh = p["hinge_x"], p["hinge_z"]
        uh, wh = u + q * zh, w - q * xh
        dl = 0.0
        if p["theta_a_hold"] and math.hypot(uh, wh) > 1e-9:
            dl -= math.atan2(wh, uh)
        c, s = math.cos(dl), math.sin(dl)
        X = y[self.NB:] if self.nw else None
        ofx, ofz, omy, lift, Xdot = wing.loads(uh * c - wh * s, uh * s + wh * c, q, qd, b, bd,
                                               bdd, fs, tph, X)
        wfx, wfz = c * ofx + s * ofz, -s * ofx + c * ofz
        fx, fz = wfx, wfz
        my = omy + zh * wfx - xh * wfz
        if p["tail"]:
            rx, rz = -p["tail_arm"], -p["tail_height"]
            ut, wt = u + q * rz, w - q * rx
            Vt = math.hypot(ut, wt)
            if Vt > 0:
                at = math.atan2(wt, ut)
                eps = 0.0
                if p["downwash_factor"] > 0:
                    Uf = max(U, 1.0)
                    cl = lift / (0.5 * p["rho"] * Uf * Uf * wing.area)
                    eps = p["downwash_factor"] * 2 * cl / (PI * wing.ar)
                    eps = max(-p["max_downwash"], min(p["max_downwash"], eps))
                ae = at + p["tail_incidence"] - eps
                cla = p["tail_cla"] if p["tail_cla"] > 0 else 2 * PI * p["tail_ar"] / (p["tail_ar"] + 2)
                qS = 0.5 * p["rho"] * Vt * Vt * p["tail_area"]
                lt = qS * cla * math.sin(ae) * math.cos(ae)
                dt = qS * (p["tail_cd0"] + p["tail_cd90"] * math.sin(ae) ** 2)
                tfx = lt * math.sin(at) - dt * math.cos(at)
                tfz = -lt * math.cos(at) - dt * math.sin(at)
                fx += tfx
                fz += tfz
                my += rz * tfx - rx * tfz
        k = 0.5 * p["rho"] * p["body_cda"] * U
        fx -= k * u
        fz -= k * w
        return np.array([fx, fz, my]), Xdot

    def rhs(self, t, y, f):
        p = self.p
        I, m = p["inertia"], p["mass"]
        L0, X0 = self.loads_at(t, y, 0.0, f)
        qd1 = L0[2] / I
        if p["added_mass_coupling"] and abs(qd1) >= 1e-12:
            # apparent mass: I qdot = M(qdot), linear in qdot; two evaluations, secant
            L1, X1 = self.loads_at(t, y, qd1, f)
            den = I - (L1[2] - L0[2]) / qd1
            den = max(den, 0.1 * I)
            r = (L0[2] / den) / qd1
            L = L0 + r * (L1 - L0)
            Xd = X0 + r * (X1 - X0) if X0 is not None else None
        else:
            L, Xd = L0, X0
        fx, fz, my = L
        u, w, th, q = y[2], y[3], y[4], y[5]
        c, s = math.cos(th), math.sin(th)
        U = math.hypot(u, w)
        dy = np.empty_like(y)
        dy[0] = u * c + w * s
        dy[1] = u * s - w * c
        dy[2] = fx / m - G0 * s - q * w
        dy[3] = fz / m + G0 * c + q * u
        dy[4] = q
        dy[5] = my / I
        dy[6] = U
        dy[7] = fx * s - fz * c
        dy[8] = math.atan2(w, u) if U > 1e-9 else 0.0
        if self.nw:
            dy[self.NB:] = Xd
        return dy

    def run(self, f, U0, spc, t_end):
        """Fly from the given state; returns (final base state, outcome, event time, steps)."""
        p = self.p
        y = np.zeros(self.NB + self.nw)
        y[1] = p["z0"]
        th0, gam = p["pitch0"], p["path0"]
        vx, vz = U0 * math.cos(gam), U0 * math.sin(gam)
        y[2] = vx * math.cos(th0) + vz * math.sin(th0)
        y[3] = vx * math.sin(th0) - vz * math.cos(th0)
        y[4] = th0
        y[5] = p["q0"]
        if self.nw:
            y[self.NB:] = 1.0
        dt = 1.0 / (f * spc)
        nsteps = int(round(t_end * f * spc))
        yb = y.copy()
        ring = []
        ncyc = p["steady_cycles"]
        alpha_count = 0
        outcome, t_event = None, t_end
        steady_t = None
        for k in range(nsteps):
            t = k * dt
            k1 = self.rhs(t, y, f)
            k2 = self.rhs(t + dt / 2, y + dt / 2 * k1, f)
            k3 = self.rhs(t + dt / 2, y + dt / 2 * k2, f)
            k4 = self.rhs(t + dt, y + dt * k3, f)
            yn = y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            tn = (k + 1) * dt
            gz0, gz1 = y[1] - p["ground_z"], yn[1] - p["ground_z"]
            if gz1 < 0 <= gz0:  # touchdown: linear interpolation inside the step
                r = gz0 / (gz0 - gz1)
                y = y + r * (yn - y)
                t_event = t + r * dt
                vz = y[2] * math.sin(y[4]) - y[3] * math.cos(y[4])
                outcome = "crash" if -vz >= p["crash_speed"] else "grounded"
                return y, outcome, t_event, k + 1
            y = yn
            if abs(y[4]) > p["pitch_limit"]:
                return y, "diverged", tn, k + 1
            if (k + 1) % spc == 0:  # end of a flap cycle
                T = spc * dt
                Um, Vm, Am = (y[6] - yb[6]) / T, (y[1] - yb[1]) / T, (y[8] - yb[8]) / T
                yb = y.copy()
                ring = (ring + [(Um, Vm)])[-ncyc:]
                if Um < p["stall_speed"]:
                    return y, "stall", tn, k + 1
                if Um > p["speed_limit"]:
                    return y, "diverged", tn, k + 1
                alpha_count = alpha_count + 1 if abs(Am) > p["stall_alpha"] else 0
                if alpha_count >= ncyc:
                    return y, "stall", tn, k + 1
                if len(ring) == ncyc:
                    us, vs = [a for a, _ in ring], [b for _, b in ring]
                    if max(us) - min(us) <= p["steady_tol"] and max(vs) - min(vs) <= p["steady_tol"]:
                        if steady_t is None:
                            steady_t = tn
        return y, ("steady" if steady_t is not None else "time_limit"), \
            (steady_t if steady_t is not None else t_end), nsteps


def main():
    cfg = json.load(open(sys.argv[1]))
    p = cfg["params"]
    spc = int(cfg["steps_per_cycle"])
    with open(sys.argv[2], "w") as out:
        out.write("f_hz,U_m_s,theta_a_rad,x_m,z_m,u_m_s,w_m_s,pitch_rad,q_rad_s,outcome,"
                  "event_time_s,steps,wall_s,cpu_s\n")
        for case in cfg["cases"]:
            q = dict(p)
            q["theta_a"] = case["theta_a"]
            sim = Flight(q)
            t0, c0 = time.perf_counter(), time.process_time()
            y, outcome, te, steps = sim.run(case["f"], case["U"], spc, p["t_end"])
            wall, cpu = time.perf_counter() - t0, time.process_time() - c0
            out.write("%.17g,%.17g,%.17g,%s,%s,%.17g,%d,%.6g,%.6g\n" % (
                case["f"], case["U"], case["theta_a"], ",".join("%.17g" % v for v in y[:6]),
                outcome, te, steps, wall, cpu))
            out.flush()


if __name__ == "__main__":
    main()
