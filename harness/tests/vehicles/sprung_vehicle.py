"""A third-party vehicle FMU written in Python (built with pythonfmu by the tests):
one moving sprung mass on one wheel, to interface.md.

It deliberately differs from SftTrainCar where the contract allows: its carbody output
and placement parameters have its own names (mapped in the harness configuration), it
cannot evaluate the track irregularity (so the harness routes it to the tunnel), and it
integrates with its own scheme. Physics (z up, from the static equilibrium):

    M zs'' = k (zw - zs) + c (vw - vs),   zw(s) = z_k + vz_k (s - t_k),  vw = vz_k
    Fz = M g + k (zw - zs) + c (vw - vs)  (force on the rail, + down)

`fail_at` >= 0 makes fmi2DoStep fail from that time on (pythonfmu turns the False into
fmi2Discard), for the bad-input tests.

`length_unit`, `force_unit` and `speed_unit` (SI per unit of the FMU, default 1) make it
exchange its wheel signals and take its placement parameters in other units (mm, kN,
km/h), as some exporters do; the tests declare those units in its modelDescription.
"""

import math

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real

_IN = ("z", "vz", "y", "vy")
_OUT = ("x", "vx", "Fz", "Fy")


class SprungVehicle(Fmi2Slave):
    author = "SFT harness tests"
    description = "Moving sprung mass, one wheel, written in Python (pythonfmu)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.M, self.k, self.c, self.g = 5750.0, 1.595e6, 0.0, 9.81
        self.v0, self.x0, self.fail_at, self.max_substep = 27.7778, 0.0, -1.0, 2.5e-4
        self.length_unit = self.force_unit = self.speed_unit = 1.0
        self.u = {s: 0.0 for s in _IN}
        self.zs = self.vs = 0.0
        self.t = 0.0
        par = dict(causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed)
        for name, attr in (("mass", "M"), ("stiffness", "k"), ("damping", "c"), ("gravity", "g"),
                           ("v0", "v0"), ("x0", "x0"), ("fail_at", "fail_at"), ("max_substep", "max_substep"),
                           ("length_unit", "length_unit"), ("force_unit", "force_unit"),
                           ("speed_unit", "speed_unit")):
            self.register_variable(Real(name, **par, getter=self._getter(attr), setter=self._setter(attr)),
                                   nested=False)
        for s in _IN:
            self.register_variable(Real(f"wheel[1].{s}", causality=Fmi2Causality.input,
                                        getter=self._in_getter(s), setter=self._in_setter(s)), nested=False)
        outputs = {"x": lambda: self._x() / self.length_unit, "vx": lambda: self._speed() / self.length_unit,
                   "Fz": lambda: self._fz() / self.force_unit, "Fy": lambda: 0.0}
        for s in _OUT:
            self.register_variable(Real(f"wheel[1].{s}", causality=Fmi2Causality.output, getter=outputs[s]),
                                   nested=False)
        for name in ("carbody.acc_z", "carbody.acc_z_front", "carbody.acc_z_rear"):
            self.register_variable(Real(name, causality=Fmi2Causality.output, getter=self._acc), nested=False)
        self.register_variable(Real("carbody.acc_y", causality=Fmi2Causality.output, getter=lambda: 0.0),
                               nested=False)

    def _getter(self, attr):
        return lambda: getattr(self, attr)

    def _setter(self, attr):
        return lambda v: setattr(self, attr, v)

    def _in_getter(self, s):
        return lambda: self.u[s] / self.length_unit

    def _in_setter(self, s):
        def set_(v):
            self.u[s] = v * self.length_unit   # held in SI
        return set_

    def _speed(self):
        return self.v0 * self.speed_unit

    def _x(self):
        return self.x0 * self.length_unit + self._speed() * self.t

    def _spring(self, zw, vw, zs, vs):
        return self.k * (zw - zs) + self.c * (vw - vs)

    def _fz(self):
        return self.M * self.g + self._spring(self.u["z"], self.u["vz"], self.zs, self.vs)

    def _acc(self):
        return self._spring(self.u["z"], self.u["vz"], self.zs, self.vs) / self.M

    def exit_initialization_mode(self):
        self.zs, self.vs = self.u["z"], self.u["vz"]

    def setup_experiment(self, start_time, stop_time=None, tolerance=None):
        self.t = start_time

    def do_step(self, current_time, step_size):
        if self.fail_at >= 0.0 and current_time >= self.fail_at:
            return False
        z0, vz = self.u["z"], self.u["vz"]
        n = max(1, math.ceil(step_size / self.max_substep - 1e-9))
        dt = step_size / n
        zs, vs = self.zs, self.vs

        def f(s, zs_, vs_):
            return vs_, self._spring(z0 + vz * s, vz, zs_, vs_) / self.M

        s = 0.0
        for _ in range(n):  # RK4 on the held rail
            k1 = f(s, zs, vs)
            k2 = f(s + dt / 2, zs + dt / 2 * k1[0], vs + dt / 2 * k1[1])
            k3 = f(s + dt / 2, zs + dt / 2 * k2[0], vs + dt / 2 * k2[1])
            k4 = f(s + dt, zs + dt * k3[0], vs + dt * k3[1])
            zs += dt / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
            vs += dt / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
            s += dt
        self.zs, self.vs = zs, vs
        self.t = current_time + step_size
        return True
