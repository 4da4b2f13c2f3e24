#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The unsteady vortex-lattice wing in plain NumPy, written the way a researcher
would: arrays of segments and points, the Biot-Savart kernel broadcast over
(points x segments), a Python loop over time. It implements the same equations
as src/aero/uvlm.c (docs/aero.md "Vortex-lattice wing"): ring vortices on the
half-wing and its mirror image, the 1/4-3/4 rule, the trailing-edge back leg
f_w |V_rel| dt behind the trailing edge, a prescribed wake shed every step,
Joukowski forces on the unique bound segments and rho A dGamma/dt n, for a rigid
elliptical wing flapping beta = beta0 + Gamma cos(2 pi f t) about a hinge line
pitched theta_a nose-up in a stream U.

It is the reference of bench/bench_uvlm.c, which calls it as
    python3 uvlm_numpy.py PARAMS.json OUT.csv
and compares the force, moment and power histories (to 1e-9 relative) and the
speed. The geometry is computed here independently of the C code.
"""
import json
import sys
import time

import numpy as np

PI4 = 1.0 / (4.0 * np.pi)


class Wing:
    def __init__(self, p):
        self.s = p["span"] / 2
        self.cr = 4 * p["area"] / (np.pi * p["span"])
        self.G, self.b0, self.f = p["amplitude"], p["beta0"], p["f"]
        self.cth, self.sth = np.cos(p["theta_a"]), np.sin(p["theta_a"])

    def surface(self, t, xi, eta):
        """Points and velocities (..., 3) of the surface at chord fraction xi, span fraction eta."""
        xi, eta = np.broadcast_arrays(np.asarray(xi, float), np.asarray(eta, float))
        om = 2 * np.pi * self.f
        b = self.b0 + self.G * np.cos(om * t)
        bd = -self.G * om * np.sin(om * t)
        y = eta * self.s
        c = self.cr * np.sqrt(np.clip(1 - eta * eta, 0, None))
        xf = xi * c
        y1, z1 = y * np.cos(b), y * np.sin(b)
        y1d, z1d = -y * np.sin(b) * bd, y * np.cos(b) * bd
        P = np.stack([xf * self.cth + z1 * self.sth, y1, -xf * self.sth + z1 * self.cth], -1)
        V = np.stack([z1d * self.sth, y1d, z1d * self.cth], -1)
        return P, V


def mirrored(A, B, g, rc):
    """Segments and their mirror images (y -> -y, strength negated), interleaved as in C.
    rc: one core radius or one per segment."""
    m = np.array([1.0, -1.0, 1.0])
    n = len(g)
    rc = np.broadcast_to(np.asarray(rc, float), (n,))
    AA = np.empty((2 * n, 3))
    BB = np.empty((2 * n, 3))
    gg = np.empty(2 * n)
    AA[0::2], AA[1::2] = A, A * m
    BB[0::2], BB[1::2] = B, B * m
    g = np.where((A[:, 1] == 0) & (B[:, 1] == 0), 0.0, g)  # in the symmetry plane: cancels
    gg[0::2], gg[1::2] = g, -g
    rcs = np.empty(2 * n)
    rcs[0::2], rcs[1::2] = rc, rc
    return AA, BB, gg, rcs


def kernel(P, A, B, g, rc):
    """Velocity (np, ns, 3) of each segment at each point."""
    r1 = P[:, None, :] - A[None, :, :]
    r2 = P[:, None, :] - B[None, :, :]
    r0sq = np.sum((B - A) ** 2, -1)
    cr = np.cross(r1, r2)
    n1 = np.sqrt(np.sum(r1 * r1, -1))
    n2 = np.sqrt(np.sum(r2 * r2, -1))
    d = n1 * n2 * (n1 * n2 + np.sum(r1 * r2, -1)) + (rc * rc * r0sq)[None, :]
    f = g[None, :] * PI4 * (n1 + n2) / (d + 1e-300)
    return f[..., None] * cr


def induce(P, segs):
    A, B, g, rc = segs
    if len(g) == 0:
        return np.zeros_like(P)
    return kernel(P, A, B, g, rc).sum(1)


class UVLM:
    def __init__(self, p, wing):
        self.w = wing
        self.nc, self.ns = p["nc"], p["ns"]
        self.fw, self.rho = p["fw"], p["rho"]
        self.rcb, self.rcw = p["bound_core"], p["wake_core"]
        j = np.arange(self.ns + 1)
        self.eta = np.sin(np.pi * j / (2.0 * self.ns))
        self.eta[-1] = 1.0
        N = self.nc * self.ns
        self.G = np.zeros(N)
        self.wv = np.zeros((0, self.ns + 1, 3))  # wake vertex rows 1..R (row 0 is the TE row)
        self.gw = np.zeros((0, self.ns))

    def geometry(self, t, dt, vinf):
        nc, ns, eta = self.nc, self.ns, self.eta
        xi = (np.arange(nc) + 0.25) / nc
        rv, rvv = self.w.surface(t, xi[:, None], eta[None, :])
        te, tev = self.w.surface(t, 1.0, eta)
        back = te + self.fw * (vinf - tev) * dt
        self.rv = np.concatenate([rv, back[None]], 0)
        self.rvv = np.concatenate([rvv, tev[None]], 0)
        self.te = te
        x0 = np.arange(nc) / nc
        x1 = (np.arange(nc) + 1) / nc
        fl, vfl = self.w.surface(t, x0[:, None], eta[None, :-1])
        fr, vfr = self.w.surface(t, x0[:, None], eta[None, 1:])
        br, vbr = self.w.surface(t, x1[:, None], eta[None, 1:])
        bl, vbl = self.w.surface(t, x1[:, None], eta[None, :-1])
        n = np.cross(br - fl, fr - bl).reshape(-1, 3)
        nn = np.linalg.norm(n, axis=1)
        self.area = 0.5 * nn
        self.nrm = n / nn[:, None]
        # 3/4 chord, mid-span of the panel's bilinear surface
        cp = 0.5 * ((0.25 * fl + 0.75 * bl) + (0.25 * fr + 0.75 * br))
        cv = 0.5 * ((0.25 * vfl + 0.75 * vbl) + (0.25 * vfr + 0.75 * vbr))
        self.cp, self.cv = cp.reshape(-1, 3), cv.reshape(-1, 3)

    def aic(self):
        nc, ns = self.nc, self.ns
        rv = self.rv
        c0 = rv[:-1, :-1].reshape(-1, 3)
        c1 = rv[:-1, 1:].reshape(-1, 3)
        c2 = rv[1:, 1:].reshape(-1, 3)
        c3 = rv[1:, :-1].reshape(-1, 3)
        N = nc * ns
        A = np.zeros((N, N))
        for a, b in ((c0, c1), (c1, c2), (c2, c3), (c3, c0)):
            sa, sb, sg, src = mirrored(a, b, np.ones(N), self.rcb)
            v = kernel(self.cp, sa, sb, sg, src)  # (N, 2N, 3)
            v = v[:, 0::2] + v[:, 1::2]
            A += np.einsum("klc,kc->kl", v, self.nrm)
        return A

    def wake_rows(self):
        """All wake vertex rows 0..R and the ring strengths."""
        return np.concatenate([self.rv[-1][None], self.wv], 0), self.gw

    def wake_segs(self, te_minus):
        W, gw = self.wake_rows()
        R = gw.shape[0]
        ns = self.ns
        A, B, g, rc = [], [], [], []
        if R == 0:
            return None
        # the newest ring keeps the bound core (its front legs lie on the shed legs)
        for r in range(1 if te_minus else 0, R + 1):
            gf = gw[r] if r < R else np.zeros(ns)
            gb = gw[r - 1] if r > 0 else np.zeros(ns)
            A.append(W[r, :-1])
            B.append(W[r, 1:])
            g.append(gf - gb)
            rc.append(np.full(ns, self.rcb if r <= 1 else self.rcw))
        for r in range(R):
            gl = np.concatenate([[0.0], gw[r]])
            gr = np.concatenate([gw[r], [0.0]])
            A.append(W[r])
            B.append(W[r + 1])
            g.append(gl - gr)
            rc.append(np.full(ns + 1, self.rcb if r == 0 else self.rcw))
        return np.concatenate(A), np.concatenate(B), np.concatenate(g), np.concatenate(rc)

    def bound_segs(self, gte):
        nc, ns = self.nc, self.ns
        G = self.G.reshape(nc, ns)
        rv = self.rv
        A, B, g = [], [], []
        for i in range(nc + 1):
            gf = G[i] if i < nc else gte
            gb = G[i - 1] if i > 0 else np.zeros(ns)
            A.append(rv[i, :-1])
            B.append(rv[i, 1:])
            g.append(gf - gb)
        for i in range(nc):
            gl = np.concatenate([[0.0], G[i]])
            gr = np.concatenate([G[i], [0.0]])
            A.append(rv[i])
            B.append(rv[i + 1])
            g.append(gl - gr)
        return np.concatenate(A), np.concatenate(B), np.concatenate(g)

    def step(self, t, dt, vinf):
        nc, ns = self.nc, self.ns
        self.geometry(t, dt, vinf)
        A = self.aic()
        ws = self.wake_segs(False)
        vw = np.zeros_like(self.cp)
        if ws is not None:
            vw = induce(self.cp, mirrored(ws[0], ws[1], ws[2], ws[3]))
        rhs = -np.sum((vinf - self.cv + vw) * self.nrm, 1)
        Gold = self.G.copy()
        self.G = np.linalg.solve(A, rhs)
        # loads
        R = self.gw.shape[0]
        gte = self.gw[0] if R > 0 else np.zeros(ns)
        ba, bb, bg = self.bound_segs(gte)
        segs = mirrored(ba, bb, bg, self.rcb)
        ws = self.wake_segs(True)
        if ws is not None and len(ws[2]) > 0:
            w = mirrored(ws[0], ws[1], ws[2], ws[3])
            segs = tuple(np.concatenate([x, y]) for x, y in zip(segs, w))
        bg = segs[2][0::2][: len(bg)]  # the strengths as stored (0 in the symmetry plane)
        mid = 0.5 * (ba + bb)
        v = kernel(mid, *segs)
        nb = len(bg)
        v[np.arange(nb), 2 * np.arange(nb)] = 0.0  # no self-induction
        v = v.sum(1)
        # body velocities and application points (shed legs on the trailing edge)
        rvv = self.rvv
        va = np.concatenate([rvv[i, :-1] for i in range(nc + 1)] + [rvv[i] for i in range(nc)])
        vb = np.concatenate([rvv[i, 1:] for i in range(nc + 1)] + [rvv[i + 1] for i in range(nc)])
        vbm = 0.5 * (va + vb)
        ea = ba.copy()
        eb = bb.copy()
        nsp = (nc + 1) * ns
        ea[nc * ns : nsp] = self.te[:-1]
        eb[nc * ns : nsp] = self.te[1:]
        k0 = nsp + (nc - 1) * (ns + 1)
        eb[k0 : k0 + ns + 1] = self.te
        arm = 0.5 * (ea + eb)
        V = vinf + v - vbm
        F = self.rho * bg[:, None] * np.cross(V, bb - ba)
        Ftot = F.sum(0)
        M = np.cross(arm, F).sum(0)
        P = -np.sum(F * vbm)
        Fu = (self.rho * self.area * (self.G - Gold) / dt)[:, None] * self.nrm
        Ftot = Ftot + Fu.sum(0)
        M = M + np.cross(self.cp, Fu).sum(0)
        P = P - np.sum(Fu * self.cv)
        # wake: convect rows 0..R, shift, shed
        W, gw = self.wake_rows()
        W = W + vinf * dt
        self.wv = W
        self.gw = np.concatenate([self.G.reshape(nc, ns)[-1][None], gw], 0)
        return Ftot, M, P


def main():
    p = json.load(open(sys.argv[1]))
    wing = Wing(p)
    u = UVLM(p, wing)
    vinf = np.array([p["U"], 0.0, 0.0])
    dt = 1.0 / (p["f"] * p["steps_per_cycle"])
    rows = []
    t0 = time.perf_counter()
    for j in range(p["steps"]):
        F, M, P = u.step(j * dt, dt, vinf)
        rows.append((j * dt, *F, *M, P))
    el = time.perf_counter() - t0
    with open(sys.argv[2], "w") as f:
        f.write("# steps_per_s %.6g\n" % (p["steps"] / el))
        f.write("t_s,Fx,Fy,Fz,Mx,My,Mz,P\n")
        for r in rows:
            f.write(",".join("%.17g" % x for x in r) + "\n")


if __name__ == "__main__":
    main()
