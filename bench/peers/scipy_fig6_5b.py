#!/usr/bin/env python3
"""Figure 6.5b in the continuous form with SciPy's solve_ivp (LSODA), the
end-to-end peer of bench/peers/fig6_5b_continuous.yaml for
bench/compare_peers.sh. The same equations as aquasim's continuous
controller (docs/model.md, "Continuous controller"), written out here on
their own: the motor shaft (θ_m, ω_m) behind a 200:1 gear (the load
reflected, viscous friction by 1/n as the thesis's listing), the analog
driver V_s = clip(u + G_i·I_a(V_s), ±75 V) solved by Newton at every
evaluation, the brush drop, Coulomb friction with its modes (moving, or
stuck until the torque overcomes it), and the move list
(+1/4, +1/2, −1, −1/2, +1, +3 rev) entered as 15 rev/s ramps, a move
complete when |ordered − θ_L| < 0.05 rad and |ω_m| < 10 rad/s.

Each piece between events (a stick or break-away of the friction, a ramp
reaching its target, a completion) is one solve_ivp call with terminal
events, restarted at the event, as any user of SciPy would write a hybrid
model; samples every 10 ms (t_eval), 60 s. Prints each move's completion
time ("move K completion_time T") and "wall S", the seconds of the solves.

    scipy_fig6_5b.py [--rtol 1e-6] [--atol 1e-9]
"""
import argparse
import math
import time

import numpy as np
from scipy.integrate import solve_ivp

# Figure 6.5b's parameters (experiments/thesis/base/joint_bench.yaml), SI.
J_M, FC_M, FV_M, KT, KB, RA = 5e-4, 0.0075, 4e-5, 0.005, 0.255, 1.0
BD_MAX, BD_HALF = 2.0, 3.0
N, J_L, FC_L, FV_L = 200.0, 5.0, 0.1, 0.02
GE, GV, GI, V_MAX, K_FV = 150.0, 5.0, 0.5, 75.0, 0.003 * 30 / math.pi
J = J_M + J_L / N ** 2
FC = FC_M + FC_L / N
FV = FV_M + FV_L / N  # the listing's reflection (1/n, not 1/n²)
MOVES_REV, RATE = [0.25, 0.5, -1.0, -0.5, 1.0, 3.0], 15 * 2 * math.pi  # rad/s of the joint
COMPLETION_ERROR, COMPLETION_SPEED, STOP = 0.05, 10.0, 60.0


def applied(v):
    """V_a from V_s through the brush drop (eq 4.27)."""
    return v - math.copysign(BD_MAX * (1 - 0.5 ** (abs(v) / BD_HALF)), v) if v else 0.0


def driver(u, w):
    """V_s solving V = clip(u + G_i (V_a(V) − K_b ω)/R_a): Newton, then the clip."""
    g = GI / RA
    residual = lambda v: v - u - g * (applied(v) - KB * w)  # noqa: E731
    if residual(V_MAX) <= 0:
        return V_MAX
    if residual(-V_MAX) >= 0:
        return -V_MAX
    v = (u - g * KB * w) / (1 - g)
    for _ in range(50):
        slope = 1 - g * (1 - BD_MAX * math.log(2) / BD_HALF * 0.5 ** (abs(v) / BD_HALF))
        step = residual(v) / slope
        v -= step
        if abs(step) < 1e-13 * max(1.0, abs(v)):
            break
    return v


class Actuator:
    """The hybrid state: friction mode and the current move's ramp."""

    def __init__(self):
        self.direction, self.move, self.origin, self.start = 0, 0, 0.0, 0.0
        self.settling = False

    def ordered(self, t):
        delta = MOVES_REV[self.move] * 2 * math.pi if self.move < len(MOVES_REV) else 0.0
        if self.settling or self.move >= len(MOVES_REV):
            return self.origin + delta
        return self.origin + math.copysign(min(RATE * (t - self.start), abs(delta)), delta)

    def torque(self, t, x):
        u = GE * (self.ordered(t) - x[0] / N) - GV * K_FV * x[1]
        return KT * (applied(driver(u, x[1])) - KB * x[1]) / RA

    def rhs(self, t, x):
        tau = self.torque(t, x)
        if self.direction == 0:
            return [0.0, 0.0]
        return [x[1], (tau - FV * x[1] - FC * self.direction) / J]

    def events(self):
        def stick(t, x):  # moving: the speed falls to 0; at rest: break-away
            return self.direction * x[1] if self.direction else FC - abs(self.torque(t, x))
        stick.terminal, stick.direction = True, -1

        def entry_end(t, x):
            if self.settling or self.move >= len(MOVES_REV):
                return 1.0
            return self.start + abs(MOVES_REV[self.move]) * 2 * math.pi / RATE - t
        entry_end.terminal, entry_end.direction = True, -1

        def completion(t, x):
            if not self.settling or self.move >= len(MOVES_REV):
                return -1.0
            return min(COMPLETION_ERROR - abs(self.ordered(t) - x[0] / N),
                       COMPLETION_SPEED - abs(x[1]))
        completion.terminal, completion.direction = True, 1
        return [stick, entry_end, completion]


def simulate(rtol, atol):
    a, x, t = Actuator(), np.array([0.0, 0.0]), 0.0
    completions, samples = [], [np.array([0.0, 0.0])]
    a.direction = 1 if abs(a.torque(0.0, x)) > FC else 0
    grid = np.arange(1, round(STOP / 0.01) + 1) * 0.01
    while t < STOP:
        t_eval = grid[(grid > t) & (grid <= STOP)]
        sol = solve_ivp(a.rhs, (t, STOP), x, method="LSODA", rtol=rtol, atol=atol,
                        events=a.events(), t_eval=t_eval)
        if sol.status < 0:
            raise RuntimeError(f"solve_ivp failed at t = {t}: {sol.message}")
        if len(sol.t):
            samples.extend(np.asarray(sol.y).T)
        if sol.status != 1:  # reached the stop time
            break
        fired = [k for k, times in enumerate(sol.t_events) if len(times)]
        t, x = sol.t_events[fired[0]][0], sol.y_events[fired[0]][0].copy()
        if fired[0] == 0:  # friction mode change
            tau = a.torque(t, x)
            if a.direction:  # stopped: stays unless the torque overcomes friction
                x[1] = 0.0
                a.direction = (1 if tau > 0 else -1) if abs(tau) > FC else 0
            else:  # broke away (located where |τ| = Fc, to the root's tolerance)
                a.direction = 1 if tau > 0 else -1
        elif fired[0] == 1:  # the ramp reached the target
            a.settling = True
        else:  # a move completed: the next ramp starts here
            completions.append(t - a.start)
            a.origin += MOVES_REV[a.move] * 2 * math.pi
            a.move, a.start, a.settling = a.move + 1, t, False
    return completions, np.array(samples)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rtol", type=float, default=1e-6)
    parser.add_argument("--atol", type=float, default=1e-9)
    args = parser.parse_args()
    start = time.perf_counter()
    completions, samples = simulate(args.rtol, args.atol)
    wall = time.perf_counter() - start
    for k, duration in enumerate(completions):
        print(f"move {k} completion_time {duration:.9f}")
    print(f"samples {len(samples)}")
    print(f"wall {wall:.6f}")


if __name__ == "__main__":
    main()
