"""Energy bookkeeping of the mast: strain, kinetic, and the power of every physical damper.

Strain energy: Exudyn's ``PotentialEnergy`` of each beam element (bending, twist, shear, axial, measured
against the straight reference) plus the elastic energy of taut cables and compressed contacts. The
lanyard work and the dissipated energy are integrated in time by :mod:`exudyn_mast.run`; what the
integrator itself dissipates (generalized-alpha numerical damping) is what is left: the residual.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from exudyn_mast.assembly import MastModel


@dataclass
class EnergyState:
    strain_J: float
    kinetic_J: float
    damper_power_W: float


def _node_arrays(model: MastModel, nodes: list[int]):
    import exudyn as exu

    mbs = model.mbs
    P = np.array([mbs.GetNodeOutput(n, exu.OutputVariableType.Position) for n in nodes])
    V = np.array([mbs.GetNodeOutput(n, exu.OutputVariableType.Velocity) for n in nodes])
    return P, V


def energy_state(model: MastModel, drag_active: bool = False) -> EnergyState:
    import exudyn as exu

    mbs, ov = model.mbs, exu.OutputVariableType
    strain = sum(mbs.GetObjectOutputBody(e, ov.PotentialEnergy, [0.0, 0.0, 0.0]) for e in model.beam_elements)
    kinetic = sum(mbs.GetObjectOutputBody(e, ov.KineticEnergy, [0.0, 0.0, 0.0]) for e in model.beam_elements)
    hinge = [n for row in model.hinge_nodes for n in row]
    index = {n: i for i, n in enumerate(hinge)}
    P, V = _node_arrays(model, hinge)
    m_h = model.design.hinge_mass_kg
    inner = [index[n] for row in model.hinge_nodes for n in row[1:-1]]  # hinge masses sit on levels 1..N-1
    kinetic += 0.5 * m_h * float(np.sum(V[inner] ** 2))
    kinetic += plate_kinetic_energy(model)
    power = 0.0
    # cables: taut when longer than the rest length
    a = np.array([index[p] for p, _ in model.cable_pairs])
    b = np.array([index[q] for _, q in model.cable_pairs])
    d = P[b] - P[a]
    L = np.linalg.norm(d, axis=1)
    rate = np.sum(d * (V[b] - V[a]), axis=1) / L
    stretch = L - model.cable_rest_length
    f = model.cable_stiffness * stretch + model.cable_damping * rate
    taut = (stretch > 0) & (f > 0)
    strain += 0.5 * model.cable_stiffness * float(np.sum(stretch[taut] ** 2))
    power += model.cable_damping * float(np.sum(rate[taut] ** 2))
    # contacts: compressed when the axial gap is below h1
    a = np.array([index[p] for p, _ in model.contact_pairs])
    b = np.array([index[q] for _, q in model.contact_pairs])
    u = P[b, 2] - P[a, 2] - model.contact_gap_m
    v = V[b, 2] - V[a, 2]
    fc = model.config.contact_stiffness_N_per_m * u + model.contact_damping * v
    closed = (u < 0) & (fc < 0)
    strain += 0.5 * model.config.contact_stiffness_N_per_m * float(np.sum(u[closed] ** 2))
    power += model.contact_damping * float(np.sum(v[closed] ** 2))
    if drag_active:
        power += model.drag_coefficient * float(np.sum(V[[index[n] for row in model.hinge_nodes for n in row[1:]]] ** 2))
    return EnergyState(float(strain), float(kinetic), float(power))


def plate_kinetic_energy(model: MastModel) -> float:
    import exudyn as exu

    mbs, ov = model.mbs, exu.OutputVariableType
    v = np.asarray(mbs.GetNodeOutput(model.plate_node, ov.Velocity))
    w = np.asarray(mbs.GetNodeOutput(model.plate_node, ov.AngularVelocityLocal))
    body = mbs.GetObject(model.plate_body)
    J = np.asarray(body["inertia"])
    return 0.5 * body["mass"] * float(v @ v) + 0.5 * float(J[0] * w[0] ** 2 + J[1] * w[1] ** 2 + J[2] * w[2] ** 2)
