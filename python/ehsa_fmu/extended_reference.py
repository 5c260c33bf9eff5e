"""Independent reference of the extended BS-EHSA (friction with sticking, end stops, diode
bridge and battery, coil inductance, power-flow efficiency): scipy's solve_ivp at rtol 1e-12 with event functions
for the regime switches, restarted in the new regime at each event.

Restated from docs/model-notes.md, Sect. 9; nothing here comes from the Rust sources. The
energies are integrated as extra states of the ODE (quadratures of the powers), so that the
reference checks the FMU's exact integrals too. Internal sine excitation only.

`python -m ehsa_fmu.extended_reference` prints the table that
physics/tests/data/extended_reference.txt holds (the Rust tests compare against it; the
pytest tests regenerate it and check that it has not drifted).
"""

import math
import sys

import numpy as np
from scipy.integrate import solve_ivp

from .reference import PAPER, R_LOAD

OFF = {
    "efficiency_model": 0,
    "eta_b_back": 0.9,
    "eta_g_back": 0.7,
    "F_c": 0.0,
    "F_s": 0.0,
    "c_v": 0.0,
    "stroke_max": 0.0,
    "k_stop": 0.0,
    "c_stop": 0.0,
    "L_coil": 0.0,
    "load_type": 0,
    "V_d": 0.7,
    "V_bat": 12.0,
    "R_bat": 0.05,
}

# The cases the issue names: friction with sticking, an end stop, a battery, an inductance;
# and the power-flow efficiency, alone, behind the bridge into the battery (where only the
# rotor's inertia is transmitted while the bridge blocks) and with sticking, a coil and the bridge.
CASES = {
    "sticky": {**OFF, "F_c": 300.0, "F_s": 400.0},
    "stops": {**OFF, "stroke_max": 0.05, "k_stop": 1e6, "c_stop": 500.0},
    "battery": {**OFF, "load_type": 2},
    "coil_battery": {**OFF, "L_coil": 0.1, "load_type": 2},
    "power": {**OFF, "efficiency_model": 1},
    "power_battery": {**OFF, "efficiency_model": 1, "load_type": 2},
    # Sticking with the coil's current, decaying through the bridge, holding a torque at rest
    # (where no power flows).
    "power_sticky_coil_battery": {
        **OFF,
        "efficiency_model": 1,
        "F_c": 300.0,
        "F_s": 400.0,
        "L_coil": 0.1,
        "load_type": 2,
    },
}
TIMES = (0.5, 1.0, 1.5, 2.0)
COLUMNS = ("z", "v", "E_in", "E_load", "E_int", "E_friction", "E_stop", "E_diode", "E_bat")


class Model:
    def __init__(self, ext, p=PAPER, r_load=R_LOAD):
        self.e = ext
        d = p["lead"] / (2.0 * math.pi)
        shaft = 1.0 / (d * p["eta_b"])
        gain = p["k_g"] * p["eta_g"] * shaft
        self.b = (p["J_m"] * p["k_g"] ** 2 * p["eta_g"] ** 2 + p["J_g"] + p["J_b"]) / (d * d * p["eta_b"] ** 2)
        self.m, self.k = p["m"], p["k"]
        self.m_eq = self.m + self.b
        self.emf = p["k_e"] * gain
        self.kt = p["k_t"] * gain
        self.r_int, self.r_load = p["R_int"], r_load
        lt = ext["load_type"]
        self.r = p["R_int"] + (ext["R_bat"] if lt == 2 else r_load)
        self.d = [0.0, 2.0 * ext["V_d"], 2.0 * ext["V_d"] + ext["V_bat"]][lt]
        self.w = 2.0 * math.pi * p["f"]
        self.a = p["A"]
        self.sticks = 0
        self.power_flow = ext["efficiency_model"] == 1
        self.power_switches = 0
        # The state at an event is the solver's dense output, whose error grows with its step. In
        # the case with sticking, coil and bridge the steps grew long enough for an error of 1e-7
        # of E_in in E_friction at 0.5 s (the same events at the same times, but 1e-12 when
        # restarted every 10 ms): with the power-flow model the steps are held to 1 ms, a 147th
        # of the period (all its cases then agree with the exact stepper to 4e-10 of the scales).
        self.max_step = 1e-3 if self.power_flow else math.inf
        if self.power_flow:
            # Lossless kinematics: w_s = z' / d, w_m = k_g w_s, V = k_e w_m. The motor's torque
            # T_m = k_t I + J_m w_m', the gearhead's T_g = k_g T_m / eta_g forward and
            # k_g T_m eta_g_back back, the screw's T_s = T_g + (J_g + J_b) w_s', the rod's
            # F_t = T_s / (d eta_b) forward and T_s eta_b_back / d back.
            self.d_screw = d
            self.jm, self.jgb = p["J_m"], p["J_g"] + p["J_b"]
            self.kg, self.kt0 = p["k_g"], p["k_t"]
            self.b = (self.jm * self.kg**2 + self.jgb) / d**2  # the rotating parts' kinetic energy
            self.emf = p["k_e"] * self.kg / d
            self.gear_factor = {1: 1.0 / p["eta_g"], -1: ext["eta_g_back"], 0: 1.0}
            self.screw_factor = {1: 1.0 / p["eta_b"], -1: ext["eta_b_back"], 0: 1.0}

    def transmission(self, mode):
        """(m + inertance, force per current) of the rod's equation in `mode`."""
        if not self.power_flow:
            return self.m_eq, self.kt
        d = self.d_screw
        eg, eb = self.gear_factor[mode["gear"]], self.screw_factor[mode["screw"]]
        # F_t = eb / d (eg k_g (k_t I + J_m k_g z'' / d) + (J_g + J_b) z'' / d).
        inertance = eb / d * (eg * self.kg * self.jm * self.kg / d + self.jgb / d)
        return self.m + inertance, eb / d * eg * self.kg * self.kt0

    def torques(self, t, y, mode):
        """Motor and screw torques T_m, T_s (model 1) with the mode's acceleration."""
        d = self.d_screw
        zdd = self.rhs(t, y, mode)[1]
        i = self.current(y[1], y[2], mode)
        t_m = self.kt0 * i + self.jm * self.kg * zdd / d
        t_s = self.gear_factor[mode["gear"]] * self.kg * t_m + self.jgb * zdd / d
        return t_m, t_s

    def resolve_power(self, t, y, mode):
        """The power directions consistent at (t, y) just after a switch: each combination
        judged on the state an Euler step of 1e-9 s ahead in it (at a switch the torque that
        changed sign is 0 to rounding)."""
        if not self.power_flow:
            return mode
        if mode["slide"] == 0:
            return {**mode, "gear": 0, "screw": 0}
        best, chosen = -math.inf, None
        for gear, screw in ((1, 1), (-1, -1), (-1, 1), (1, -1)):
            m = {**mode, "gear": gear, "screw": screw}
            ahead = np.asarray(y) + 1e-9 * np.asarray(self.rhs(t, y, m))
            t_m, t_s = self.torques(t + 1e-9, ahead, m)
            margin = min(mode["slide"] * gear * t_m, mode["slide"] * screw * t_s)
            if margin > best:
                best, chosen = margin, m
        return chosen

    def base(self, t):
        """Base velocity and acceleration of the internal sine."""
        return self.a * self.w * math.cos(self.w * t), -self.a * self.w**2 * math.sin(self.w * t)

    def current(self, v, i_state, mode):
        if self.e["L_coil"] > 0.0:
            return i_state
        if mode["conduct"] == 0:
            return 0.0
        return (self.emf * v - self.d * mode["conduct"]) / self.r

    def stop_force(self, z, v, mode):
        if mode["stop"] == 0 or mode["clipped"]:
            return 0.0
        e = self.e
        return e["k_stop"] * (z - mode["stop"] * e["stroke_max"]) + e["c_stop"] * v

    def drive(self, t, z, i_state, mode):
        """The force at rest that would move the rod."""
        _, ya = self.base(t)
        # At rest no power flows: the lossless force per current in model 1.
        kt = self.kt0 * self.kg / self.d_screw if self.power_flow else self.kt
        coil = kt * i_state if self.e["L_coil"] > 0.0 else 0.0
        return -self.k * z - self.stop_force(z, 0.0, mode) - self.m * ya - coil

    def rhs(self, t, y, mode):
        z, v, i_state = y[0], y[1], y[2]
        e = self.e
        yv, ya = self.base(t)
        i = self.current(v, i_state, mode)
        m_eq, kt = self.transmission(mode)
        if mode["slide"] == 0:
            zd, zdd = 0.0, 0.0
        else:
            force = (
                -self.k * z
                - e["c_v"] * v
                - e["F_c"] * mode["slide"]
                - kt * i
                - self.stop_force(z, v, mode)
                - self.m * ya
            )
            zd, zdd = v, force / m_eq
        di = 0.0
        if e["L_coil"] > 0.0 and mode["conduct"] != 0:
            di = (self.emf * v - self.d * mode["conduct"] - self.r * i_state) / e["L_coil"]
        conducting = mode["conduct"] != 0
        p_fric = (e["F_c"] * abs(v) + e["c_v"] * v * v) if mode["slide"] != 0 else 0.0
        if self.power_flow and mode["slide"] != 0:
            # The transmission's loss: F_t z' less the generator's k_t I w_m and the
            # rotating parts' power d/dt (J_m w_m^2 + (J_g + J_b) w_s^2) / 2 = b z' z''.
            f_t = (m_eq - self.m) * zdd + kt * i
            p_fric += f_t * v - self.kt0 * i * self.kg * v / self.d_screw - self.b * v * zdd
        if mode["stop"] != 0 and not mode["clipped"]:
            p_stop = e["c_stop"] * v * v
        elif mode["stop"] != 0:
            p_stop = -e["k_stop"] * (z - mode["stop"] * e["stroke_max"]) * v
        else:
            p_stop = 0.0
        lt = e["load_type"]
        i2 = i * i if conducting else 0.0
        i_abs = abs(i) if conducting else 0.0
        return [
            zd,
            zdd,
            di,
            self.m * (zdd + ya) * yv,
            self.r_load * i2 if lt < 2 else 0.0,
            self.r_int * i2,
            p_fric,
            p_stop,
            2.0 * e["V_d"] * i_abs if lt > 0 else 0.0,
            (e["V_bat"] * i_abs + e["R_bat"] * i2) if lt == 2 else 0.0,
        ]

    def exits(self, mode):
        """(name, g(t, y)) pairs: the regime is left when g crosses 0 upwards."""
        e, out = self.e, []
        if e["F_s"] > 0.0:
            if mode["slide"] == 0:
                out.append(("up", lambda t, y: self.drive(t, y[0], y[2], mode) - e["F_s"]))
                out.append(("down", lambda t, y: -self.drive(t, y[0], y[2], mode) - e["F_s"]))
            else:
                out.append(("halt", lambda t, y: -mode["slide"] * y[1]))
        elif self.power_flow:
            out.append(("halt", lambda t, y: -mode["slide"] * y[1]))
        if self.power_flow and mode["slide"] != 0:
            sv = mode["slide"]
            out.append(("gear", lambda t, y: -sv * mode["gear"] * self.torques(t, y, mode)[0]))
            out.append(("screw", lambda t, y: -sv * mode["screw"] * self.torques(t, y, mode)[1]))
        s = e["stroke_max"]
        if s > 0.0:
            if mode["stop"] == 0:
                out.append(("hit+", lambda t, y: y[0] - s))
                out.append(("hit-", lambda t, y: -y[0] - s))
            else:
                side = mode["stop"]
                out.append(("leave", lambda t, y: -(side * y[0] - s)))
                if e["c_stop"] > 0.0:

                    def push(t, y):
                        z, v = y[0], y[1]
                        return side * (e["k_stop"] * (z - side * s) + e["c_stop"] * v)

                    if mode["clipped"]:
                        out.append(("unclip", push))
                    else:
                        out.append(("clip", lambda t, y: -push(t, y)))
        if e["load_type"] != 0:
            if mode["conduct"] == 0:
                out.append(("open+", lambda t, y: self.emf * y[1] - self.d))
                out.append(("open-", lambda t, y: -self.emf * y[1] - self.d))
            else:
                chi = mode["conduct"]
                out.append(("close", lambda t, y: -chi * self.current(y[1], y[2], mode)))
        return out

    def switch(self, name, t, y, mode):
        mode = dict(mode)
        if name == "halt" and self.e["F_s"] == 0.0:
            mode["slide"] = -mode["slide"]
        elif name in ("gear", "screw"):
            self.power_switches += 1
        elif name == "halt":
            stuck = {**mode, "slide": 0}
            f = self.drive(t, y[0], y[2], stuck)
            mode["slide"] = 0 if abs(f) <= self.e["F_s"] else int(np.sign(f))
            if mode["slide"] == 0:
                y[1] = 0.0
                self.sticks += 1
        elif name in ("up", "down"):
            mode["slide"] = 1 if name == "up" else -1
        elif name.startswith("hit"):
            mode["stop"], mode["clipped"] = (1 if name == "hit+" else -1), False
        elif name == "leave":
            mode["stop"], mode["clipped"] = 0, False
        elif name == "clip":
            mode["clipped"] = True
        elif name == "unclip":
            mode["clipped"] = False
        elif name.startswith("open"):
            mode["conduct"] = 1 if name == "open+" else -1
        elif name == "close":
            mode["conduct"] = 0
            y[2] = 0.0
        return self.resolve_power(t, y, mode)

    def run(self, times):
        """The state and energies at `times`, from rest at t = 0."""
        y = np.zeros(10)
        mode = {"slide": 1, "stop": 0, "clipped": False, "conduct": 1, "gear": 0, "screw": 0}
        if self.e["load_type"] != 0:
            mode["conduct"] = 0
        if self.e["F_s"] > 0.0:
            f = self.drive(0.0, 0.0, 0.0, {**mode, "slide": 0})
            mode["slide"] = 0 if abs(f) <= self.e["F_s"] else int(np.sign(f))
        mode = self.resolve_power(0.0, y, mode)
        t, out = 0.0, []
        for t_out in times:
            while t < t_out:
                exits = self.exits(mode)
                events = []
                for _, g in exits:

                    def ev(tt, yy, _mode, g=g):
                        return g(tt, yy)

                    ev.terminal, ev.direction = True, 1.0
                    events.append(ev)
                sol = solve_ivp(
                    self.rhs,
                    (t, t_out),
                    y,
                    method="DOP853",
                    rtol=1e-12,
                    atol=1e-14,
                    events=events or None,
                    args=(mode,),
                    max_step=self.max_step,
                )
                if sol.status == 1:
                    k = next(j for j, te in enumerate(sol.t_events) if len(te))
                    t, y = sol.t_events[k][0], sol.y_events[k][0].copy()
                    mode = self.switch(exits[k][0], t, y, mode)
                else:
                    t, y = t_out, sol.y[:, -1].copy()
            out.append([y[0], y[1], *y[3:]])
        self.final_current = y[2]
        return out


def table():
    """The reference table: one line per case and time."""
    lines = ["# case t " + " ".join(COLUMNS)]
    for name, ext in CASES.items():
        for t, row in zip(TIMES, Model(ext).run(TIMES), strict=True):
            lines.append(f"{name} {t} " + " ".join(f"{x:.17e}" for x in row))
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    sys.stdout.write(table())
