"""An independent implementation of docs/model.md in Python, written from the specification and
sharing no code with the Rust crate: the results of the FMU are checked against it.

Deliberately different choices where the specification leaves room, so that agreement means
the physics, not a shared implementation:
- the plate spline is scipy's CubicSpline with its default not-a-knot end conditions (the Rust
  code uses natural end conditions);
- the ball-centre radius R(alpha) comes from the inward offset curve of the plate by the ball
  radius (valid for the default plate, which has no notch narrower than the ball), not from a
  minimum over contacts;
- the generalized mass, its derivative and the gravity torque come from a symbolic Lagrangian
  (sympy), not from forward-mode differentiation;
- the integration is scipy's solve_ivp (DOP853, rtol 1e-10) with terminal events.

A constant base acceleration (ax, ay) enters the symbolic potential as gravity minus the base's
acceleration, V = sum m_i (ax x_i + (g + ay) y_i); the end stops stand `end_stop_margin` inside
the plate's travel, which is the plate's ends less three ball radii (docs/model.md section 4).
"""

from __future__ import annotations

import csv
import math
import pathlib
import tomllib
from dataclasses import dataclass, field

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp
from scipy.interpolate import CubicSpline

DEG = math.pi / 180.0
DATA = pathlib.Path(__file__).resolve().parents[2] / "resources"


@dataclass
class Robot:
    """Table 1 of the paper (docs/model.md section 1)."""

    rho1: float = 0.2784325
    l1: float = 0.367
    m1: float = 1.321
    rho2: float = 0.059091
    l2: float = 0.2105
    m2: float = 0.63
    rho3: float = 0.067897
    m3: float = 0.252
    H: float = 0.6779
    g: float = 9.81


@dataclass
class Detent:
    k: float
    x0: float
    R0: float
    r: float
    delta: float
    mu: float
    e: float
    e_end: float = 0.3
    end_margin: float = 0.5 * DEG

    @staticmethod
    def from_toml(path: pathlib.Path = DATA / "shifter.toml") -> "Detent":
        """A shifter file (ShiftRobot's parameter names, SI units)."""
        d = tomllib.loads(path.read_text())
        return Detent(
            k=d["detent_k"], x0=d["detent_x0"], R0=d["detent_R0"], r=d["detent_ball_radius"],
            delta=d["detent_offset"], mu=d["mu"], e=d["restitution"],
            e_end=d["end_stop_restitution"], end_margin=d["end_stop_margin"],
        )


class Plate:
    """The plate profile and R(alpha) from its inward offset curve (docs/model.md section 4)."""

    def __init__(self, path: pathlib.Path, ball_radius: float, samples: int = 40000):
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
        pts = np.array([[float(r["x_mm"]), float(r["y_mm"])] for r in rows]) * 1e-3
        if np.arctan2(pts[-1, 1], pts[-1, 0]) < np.arctan2(pts[0, 1], pts[0, 0]):
            pts = pts[::-1]
        # the travel: the plate's ends, less three ball radii of arc at each
        ends = [pts[0], pts[-1]]
        self.travel = (math.atan2(ends[0][1], ends[0][0]) + 3 * ball_radius / np.linalg.norm(ends[0]),
                       math.atan2(ends[1][1], ends[1][0]) - 3 * ball_radius / np.linalg.norm(ends[1]))
        chord = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
        spline = CubicSpline(chord, pts)  # not-a-knot ends, chord-length parameter
        s = np.linspace(chord[0], chord[-1], samples)
        p = spline(s)
        dp = spline(s, 1)
        t = dp / np.linalg.norm(dp, axis=1)[:, None]
        n = np.stack([-t[:, 1], t[:, 0]], axis=1)  # left normal of a counter-clockwise curve
        if np.mean(np.sum(n * p, axis=1)) > 0:
            n = -n  # point it toward the pivot
        c = p + ball_radius * n  # ball centre when touching at p
        theta = np.arctan2(c[:, 1], c[:, 0])
        radius = np.linalg.norm(c, axis=1)
        # keep the part of the offset curve well inside the plate's ends
        margin = 3 * ball_radius / np.linalg.norm(p[0])
        keep = (theta > theta[0] + margin) & (theta < theta[-1] - margin)
        theta, radius = theta[keep], radius[keep]
        assert np.all(np.diff(theta) > 0), "offset curve not monotone: a notch narrower than the ball"
        self.R = CubicSpline(theta, radius)
        self.dR = self.R.derivative()
        self.alpha_range = (theta[0], theta[-1])

    def extrema(self):
        """(alpha, is_max) of R, from the roots of R'."""
        roots = self.dR.roots(extrapolate=False)
        return [(a, float(self.R(a, 2)) < 0) for a in roots]


class Kinematics:
    """phi2, theta_J, M(q), M'(q)/2, V(q), V'(q) from the symbolic Lagrangian (docs/model.md sections 2-3)."""

    def __init__(self, robot: Robot):
        q, xl, ax, ay = sp.symbols("q x_lock a_x a_y", real=True)
        R = robot
        B = sp.Matrix([R.l1 * sp.cos(q), R.l1 * sp.sin(q)])
        D = sp.Matrix([xl, R.H])
        v = D - B
        L = sp.sqrt(v.dot(v))
        e = v / L
        G = [sp.Matrix([R.rho1 * sp.cos(q), R.rho1 * sp.sin(q)]), B + (R.l2 - R.rho2) * e, D - R.rho3 * e]
        m = [R.m1, R.m2, R.m3]
        M = sum(mi * Gi.diff(q).dot(Gi.diff(q)) for mi, Gi in zip(m, G))
        V = sum(mi * (ax * Gi[0] + (R.g + ay) * Gi[1]) for mi, Gi in zip(m, G))
        phi2 = sp.atan2(v[1], v[0])
        f = lambda expr: sp.lambdify((q, xl, ax, ay), expr, "math")  # noqa: E731
        self.M, self.halfdM, self.V, self.dV = f(M), f(sp.diff(M, q) / 2), f(V), f(sp.diff(V, q))
        self.theta_j = sp.lambdify((q, xl), phi2 - q + sp.pi, "math")
        # the lever alone (Eq. 11)
        self.M1 = R.m1 * R.rho1**2
        self.robot = robot

    def lever(self, q, base=(0.0, 0.0)):
        R = self.robot
        ax, ay = base
        gx, gy = R.rho1 * math.cos(q), R.rho1 * math.sin(q)
        return self.M1, 0.0, R.m1 * (ax * gx + (R.g + ay) * gy), R.m1 * (-ax * gy + (R.g + ay) * gx)

    def mech(self, q, x_lock, attached, base=(0.0, 0.0)):
        if not attached:
            return self.lever(q, base)
        args = (q, x_lock, *base)
        return self.M(*args), self.halfdM(*args), self.V(*args), self.dV(*args)


@dataclass
class Result:
    t: np.ndarray
    q: np.ndarray
    final_angle: float
    settle_time: float | None
    gear: int
    target: int
    lock_hits: int
    limit_hits: int
    rest: str
    end_hits: int = 0
    energy_error: float = 0.0
    events: list = field(default_factory=list)

    @property
    def gear_skip(self):
        return self.settle_time is not None and self.gear != self.target


class Model:
    def __init__(self, profile=DATA / "detent_profile.csv", robot: Robot | None = None, detent: Detent | None = None):
        self.robot = robot or Robot()
        self.detent = detent or Detent.from_toml()
        self.plate = Plate(profile, self.detent.r)
        self.kin = Kinematics(self.robot)
        delta = self.detent.delta
        ext = self.plate.extrema()
        self.notches = sorted((a + delta for a, mx in ext if mx), reverse=True)
        self.crests = []
        for hi, lo in zip(self.notches, self.notches[1:]):
            mins = [a + delta for a, mx in ext if not mx and lo < a + delta < hi]
            self.crests.append(min(mins, key=lambda a: float(self.plate.R(a - delta))))
        lo, hi = self.plate.alpha_range
        self.q_range = (lo + delta, hi + delta)
        t_lo, t_hi = self.plate.travel
        m = self.detent.end_margin
        self.end_stops = (t_lo + delta + m, t_hi + delta - m)

    # --- detent (docs/model.md section 4)
    def detent_terms(self, q):
        d = self.detent
        a = q - d.delta
        R, dR = float(self.plate.R(a)), float(self.plate.dR(a))
        comp = d.x0 + d.R0 - R
        F = max(d.k * comp, 0.0)
        lam = math.atan(dR / R)
        tau_e = F * dR
        tau_fmax = d.mu * F / math.cos(lam) * (d.r + R * math.cos(lam))
        U = 0.5 * d.k * max(comp, 0.0) ** 2
        return tau_e, tau_fmax, U

    def gear_of(self, q):
        return sum(1 for c in self.crests if q < c)

    def target_of(self, phi0):
        """The first gear at or below phi0 (released in a notch, the lever is in its gear)."""
        return next((i for i, n in enumerate(self.notches) if n <= phi0), len(self.notches) - 1)

    def energy(self, q, qd, x_lock, attached, base=(0.0, 0.0)):
        M, _, V, _ = self.kin.mech(q, x_lock, attached, base)
        return 0.5 * M * qd * qd + V + self.detent_terms(q)[2]

    def q_limit(self, phi0, theta_lim):
        """Lever angle at which the joint reaches theta_lim (bisection)."""
        x_lock = self.robot.H / math.tan(phi0)
        lo, hi = self.q_range[0], phi0
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            if self.kin.theta_j(mid, x_lock) < theta_lim:
                hi = mid
            else:
                lo = mid
        return 0.5 * (lo + hi)

    # --- the passive process (docs/model.md sections 3-5, 7)
    def run(self, phi0, attached=True, limit_joint_angle=None, t_end=1.5, dt=1e-3, rest_speed=1e-4,
            rtol=1e-10, atol=1e-12, base=(0.0, 0.0)) -> Result:
        x_lock = self.robot.H / math.tan(phi0)
        q_lim = self.q_limit(phi0, limit_joint_angle) if (attached and limit_joint_angle is not None) else None
        e = self.detent.e
        grid = np.arange(0.0, t_end + dt / 2, dt)
        qs = np.full(grid.shape, np.nan)
        t, q, qd, w_fric, w_imp = 0.0, phi0, 0.0, 0.0, 0.0
        e0 = self.energy(q, 0.0, x_lock, attached, base)
        lock_hits = limit_hits = end_hits = 0
        s_stop, p_stop = self.end_stops
        settle, rest = None, "moving"
        events = []

        def static(q):
            tau_e, fmax, _ = self.detent_terms(q)
            return tau_e - self.kin.mech(q, x_lock, attached, base)[3], fmax

        def decide(q, stop):
            ts, fmax = static(q)
            if abs(ts) <= fmax:
                return "stuck"
            if stop in ("lock", "end P") and ts > 0:
                return f"held by {stop} stop"
            if stop in ("limit", "end S") and ts < 0:
                return f"held by {stop} stop"
            return 1.0 if ts > 0 else -1.0

        mode = decide(q, "lock" if attached else None)
        departed = None  # the stop the lever rebounded from last
        if not isinstance(mode, float):
            settle, rest = 0.0, mode  # held from the start
        worst = 0.0
        while t < t_end and isinstance(mode, float):
            s = mode

            def rhs(_t, y, s=s):
                q, qd, _w = y
                tau_e, fmax, _ = self.detent_terms(q)
                M, hdM, _, dV = self.kin.mech(q, x_lock, attached, base)
                return [qd, (tau_e - s * fmax - hdM * qd * qd - dV) / M, s * fmax * qd]

            def ev_rev(_t, y, s=s):
                return s * y[1]

            ev_rev.terminal, ev_rev.direction = True, -1
            t_start = t

            def stop_event(name, gap):
                """The event of meeting a stop, gap(q) > 0 before it. For the stop the lever has
                just rebounded from (gap 0 at t_start, moving away), gap / (t - t_start) instead,
                which starts at the rebound speed: the same roots after t_start and no root at it."""
                def ev(t, y):
                    g = gap(y[0])
                    if name != departed:
                        return g
                    return g / (t - t_start) if t > t_start else abs(y[1])
                ev.terminal, ev.direction = True, -1
                return ev

            names = ["reversal", "end P", "end S"]
            evs = [ev_rev, stop_event("end P", lambda q: p_stop - q), stop_event("end S", lambda q: q - s_stop)]
            if attached:
                names.append("lock")
                evs.append(stop_event("lock", lambda q: phi0 - q))
            if q_lim is not None:
                names.append("limit")
                evs.append(stop_event("limit", lambda q: q - q_lim))
            sol = solve_ivp(rhs, (t, t_end), [q, qd, w_fric], method="DOP853", rtol=rtol, atol=atol,
                            events=evs, dense_output=True)
            t1 = sol.t[-1]
            sel = (grid >= t) & (grid <= t1)
            if sel.any():
                qs[sel] = sol.sol(grid[sel])[0]
            for tk, yk in zip(sol.t, sol.y.T):
                en = self.energy(yk[0], yk[1], x_lock, attached, base) + yk[2] + w_imp
                worst = max(worst, abs(en - e0) / abs(e0))
            q, qd, w_fric = sol.y[:, -1]
            t = t1
            if sol.status != 1:
                break
            which = next(i for i, te in enumerate(sol.t_events) if len(te))
            name = names[which]  # the order of `evs`
            events.append((t, name))
            departed = None
            if name == "reversal":
                qd = 0.0
                mode = decide(q, None)
            else:
                stop_q = {"lock": phi0, "limit": q_lim, "end P": p_stop, "end S": s_stop}[name]
                M = self.kin.mech(stop_q, x_lock, attached, base)[0]
                if name == "lock":
                    lock_hits += 1
                elif name == "limit":
                    limit_hits += 1
                else:
                    end_hits += 1
                restitution = e if name in ("lock", "limit") else self.detent.e_end
                q, qd_plus = stop_q, -restitution * qd
                if abs(qd_plus) < rest_speed:
                    w_imp += 0.5 * M * qd * qd
                    qd = 0.0
                    mode = decide(q, name)
                else:
                    w_imp += 0.5 * M * (qd * qd - qd_plus * qd_plus)
                    qd = qd_plus
                    mode = 1.0 if qd > 0 else -1.0
                    departed = name
            if not isinstance(mode, float):
                settle, rest = t, mode
        # constant after settling
        qs[np.isnan(qs) & (grid >= t)] = q
        return Result(t=grid, q=qs, final_angle=q, settle_time=settle, gear=self.gear_of(q),
                      target=self.target_of(phi0), lock_hits=lock_hits, limit_hits=limit_hits, end_hits=end_hits,
                      rest=rest,
                      energy_error=worst, events=events)
