"""Per-step bookkeeping during the deployment: lanyard work, damper dissipation, tension series.

A post-step user function sees the converged state (Lagrange multipliers included) at the end of
every accepted step; the lanyard power F v and the damper power are integrated by the trapezoidal rule
over these states. Exudyn also calls it once at the start of every chunk (``SolveDynamic`` call),
before the multipliers are solved (the tension reads 0 there); that time was recorded at the end of
the previous chunk, so a time already recorded is skipped. (A pre-step function would label states
wrongly: Exudyn calls it with the *end* time of the step to come but the state at its start.)
The state is read as whole coordinate vectors (fast), positions = reference + displacement of the
node coordinates.
"""

from __future__ import annotations

import numpy as np

from exudyn_mast.assembly import MastModel


class StepMonitor:
    def __init__(self, model: MastModel):
        import exudyn as exu

        self.model = model
        mbs = model.mbs
        self.hinges = [n for row in model.hinge_nodes for n in row]
        index = {n: i for i, n in enumerate(self.hinges)}
        ltg = [list(mbs.systemData.GetNodeLTGODE2(n))[:3] for n in self.hinges]
        self.ltg = np.array(ltg, dtype=int)
        self.ref = np.array([mbs.GetNodeOutput(n, exu.OutputVariableType.Position,
                                               configuration=exu.ConfigurationType.Reference) for n in self.hinges])
        self.cab = (np.array([index[a] for a, _ in model.cable_pairs]), np.array([index[b] for _, b in model.cable_pairs]))
        self.con = (np.array([index[a] for a, _ in model.contact_pairs]), np.array([index[b] for _, b in model.contact_pairs]))
        self.plate_z = int(list(mbs.systemData.GetNodeLTGODE2(model.plate_node))[2])
        self.plate_z0 = float(mbs.GetNodeOutput(model.plate_node, exu.OutputVariableType.Position,
                                               configuration=exu.ConfigurationType.Reference)[2])
        self.active = False
        self.t_last: float | None = None
        self.p_last = 0.0
        self.lanyard_power_last = 0.0
        self.dissipated_J = 0.0
        self.lanyard_work_J = 0.0
        self.times: list[float] = []
        self.tension: list[float] = []
        self.plate: list[float] = []

    def damper_power(self, q: np.ndarray, v: np.ndarray) -> float:
        m = self.model
        P = self.ref + q[self.ltg]
        V = v[self.ltg]
        a, b = self.cab
        d = P[b] - P[a]
        L = np.linalg.norm(d, axis=1)
        rate = np.sum(d * (V[b] - V[a]), axis=1) / L
        stretch = L - m.cable_rest_length
        taut = (stretch > 0) & (m.cable_stiffness * stretch + m.cable_damping * rate > 0)
        power = m.cable_damping * float(np.sum(rate[taut] ** 2))
        a, b = self.con
        u = P[b, 2] - P[a, 2] - m.contact_gap_m
        w = V[b, 2] - V[a, 2]
        closed = (u < 0) & (m.config.contact_stiffness_N_per_m * u + m.contact_damping * w < 0)
        return power + m.contact_damping * float(np.sum(w[closed] ** 2))

    def __call__(self, mbs, t: float) -> bool:
        if not self.active or (self.t_last is not None and t <= self.t_last + 1e-10):
            return True  # inactive, or a time already recorded (the start of a chunk)
        import exudyn as exu

        q = mbs.systemData.GetODE2Coordinates()
        v = mbs.systemData.GetODE2Coordinates_t()
        tension = float(mbs.GetObjectOutput(self.model.slider, exu.OutputVariableType.ForceLocal)[2])
        p_now = self.damper_power(q, v)
        lp_now = tension * float(v[self.plate_z])
        if self.t_last is not None:
            dt = t - self.t_last
            self.dissipated_J += 0.5 * (self.p_last + p_now) * dt
            self.lanyard_work_J += 0.5 * (self.lanyard_power_last + lp_now) * dt
        self.times.append(t)
        self.tension.append(tension)
        self.plate.append(self.plate_z0 + float(q[self.plate_z]))
        self.t_last, self.p_last, self.lanyard_power_last = t, p_now, lp_now
        return True
