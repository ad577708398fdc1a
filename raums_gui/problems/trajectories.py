"""Joint trajectories q(t) with exact velocities and accelerations.

- ``quintic``: q0 + Δ·s(u), s = 10u³ − 15u⁴ + 6u⁵, u = t/T (zero velocity and acceleration at
  both ends).
- ``trapezoidal``: linear segment with parabolic blends (LSPB), all joints synchronised: blend
  time T/3, cruise velocity 1.5·Δ/T (acceleration jumps at the blend ends).
- ``via-points``: a C² cubic spline through the points with zero velocity at both ends.
- ``table``: a not-a-knot cubic spline through the rows (velocities and accelerations are the
  spline's; with two rows, a straight line).

Times in s, joint values in rad or m. Sampling includes both ends; the last step is shorter when
the duration is not a whole number of steps.
"""
from __future__ import annotations

import numpy as np

from ..model.components import Motion


def sample_times(t0: float, t1: float, dt: float) -> np.ndarray:
    """t0, t0 + dt, … up to t1, with t1 itself always the last sample."""
    count = int(np.floor((t1 - t0) / dt + 1e-9))
    t = t0 + dt * np.arange(count + 1)
    if t1 - t[-1] > 1e-9 * max(dt, 1.0):
        t = np.append(t, t1)
    else:
        t[-1] = t1
    return t


class Trajectory:
    """q(t), q̇(t), q̈(t) of a :class:`Motion`, evaluable at any times, plus its sample grid."""

    def __init__(self, motion: Motion):
        self.motion = motion
        kind = motion.type
        if kind in ("quintic", "trapezoidal"):
            self.q0 = np.asarray(motion.start, dtype=float)
            self.delta = np.asarray(motion.goal, dtype=float) - self.q0
            self.t_end = float(motion.duration)
            self.times = sample_times(0.0, self.t_end, float(motion.dt))
        elif kind == "via-points":
            from scipy.interpolate import CubicSpline

            t = np.array([p[0] for p in motion.points], dtype=float)
            q = np.array([p[1] for p in motion.points], dtype=float)
            self._spline = CubicSpline(t, q, axis=0, bc_type="clamped")
            self.t_end = float(t[-1])
            self.times = sample_times(float(t[0]), self.t_end, float(motion.dt))
        elif kind == "table":
            from scipy.interpolate import CubicSpline

            t = np.asarray(motion.t, dtype=float)
            q = np.asarray(motion.q, dtype=float)
            self._spline = CubicSpline(t, q, axis=0, bc_type="not-a-knot" if len(t) > 3 else "natural")
            self.t_end = float(t[-1])
            self.times = t
        else:
            raise ValueError(f"unknown motion type {kind!r}")
        self.kind = kind

    def evaluate(self, t) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(q, q̇, q̈) at times ``t`` (S,), each (S, n); held constant outside the motion."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        if self.kind == "quintic":
            return self._quintic(t)
        if self.kind == "trapezoidal":
            return self._trapezoidal(t)
        tc = np.clip(t, self._spline.x[0], self._spline.x[-1])
        q = self._spline(tc)
        inside = ((t >= self._spline.x[0]) & (t <= self._spline.x[-1]))[:, None]
        qd = np.where(inside, self._spline(tc, 1), 0.0)
        qdd = np.where(inside, self._spline(tc, 2), 0.0)
        return q, qd, qdd

    def _quintic(self, t):
        T = self.t_end
        u = np.clip(t / T, 0.0, 1.0)[:, None]
        s = u**3 * (10 - 15 * u + 6 * u**2)
        sd = 30 * u**2 * (1 - u) ** 2 / T
        sdd = 60 * u * (1 - u) * (1 - 2 * u) / T**2
        return self.q0 + self.delta * s, self.delta * sd, self.delta * sdd

    def _trapezoidal(self, t):
        T = self.t_end
        tb = T / 3.0
        V = 1.5 * self.delta / T  # cruise velocity
        a = V / tb
        tc = np.clip(t, 0.0, T)[:, None]
        first = tc < tb
        last = tc > T - tb
        te = T - tc
        q = np.where(first, self.q0 + 0.5 * a * tc**2, np.where(
            last, self.q0 + self.delta - 0.5 * a * te**2, self.q0 + 0.5 * a * tb**2 + V * (tc - tb)))
        qd = np.where(first, a * tc, np.where(last, a * te, V))
        qdd = np.where(first, a, np.where(last, -a, 0.0 * a))
        outside = ((t < 0) | (t > T))[:, None]
        qd = np.where(outside, 0.0, qd)
        qdd = np.where(outside, 0.0, qdd)
        return q, qd, qdd
