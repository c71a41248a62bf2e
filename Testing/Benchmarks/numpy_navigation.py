# SPDX-License-Identifier: BSD-3-Clause
"""A straightforward NumPy implementation of the open-loop navigation model, for the benchmark:
the same straight vessel, plug flow against the travel, Schiller-Naumann drag, constant gradient
reached through slew-limited ramps, semi-implicit Euler at 1e-4 s, the lumen as a constraint."""
import math
import time

import numpy as np


def simulate(steps, dt=1e-4):
    R, rho_s, M = 0.3e-3, 8120.0, 1.9496e6
    rho, mu = 1025.0, 3.5e-3
    volume = 4.0 / 3.0 * math.pi * R ** 3
    inertia = (rho_s + 0.5 * rho) * volume
    lumen = 5e-3
    u = np.array([-1e-6 / (math.pi * lumen ** 2), 0.0, 0.0])
    command = np.array([0.002, 0.0, 0.0])
    x, v, g = np.zeros(3), np.zeros(3), np.zeros(3)
    ramp = 200.0 * dt
    for _ in range(steps):
        g = g + np.clip(command - g, -ramp, ramp)
        w = u - v
        slip = np.linalg.norm(w)
        re = rho * slip * 2 * R / mu
        drag = 6 * math.pi * mu * R * (1 + 0.15 * re ** 0.687) * w
        v = v + (drag + volume * M * g) / inertia * dt
        x = x + v * dt
        radial = np.array([0.0, x[1], x[2]])
        offset = np.linalg.norm(radial)
        if offset > lumen - R:
            normal = radial / offset
            x = x - (offset - lumen + R) * normal
            v = v - max(0.0, v @ normal) * normal
    return v


def steps_per_second(steps=20000):
    start = time.perf_counter()
    velocity = simulate(steps)
    return steps / (time.perf_counter() - start), velocity
