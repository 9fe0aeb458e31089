"""SimulationConfig: every modelling and solver choice of the Exudyn model, one documented field each.

The choices and their justification are in ``docs/simulation.md`` (section named after each field group).
Bad values raise :class:`analytic.errors.DesignError` with the field name and its allowed range.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any

from analytic.errors import DesignError


def _p(default: Any, doc: str) -> Any:
    return field(default=default, metadata={"doc": doc})


@dataclass(frozen=True)
class SimulationConfig:
    """Parameters of one deployment simulation (SI units as suffixes)."""

    # --- drive (paper Section 3.1: slider at constant speed) ------------------------------------
    speed_m_per_s: float = _p(0.030, "slider (top plate) speed, paper Section 3.1: 30 mm/s")
    ramp_time_s: float = _p(0.2, "slider speed ramps up smoothly over this time")
    duration_s: float | None = _p(None, "simulated time after the slider starts; None: 99 % of the full travel N (t - h1)")
    phase_c_duration_s: float = _p(0.2, "run on this long after phase C starts (<= 1 coiled bay); the end of phase C crawls")
    # --- mesh -------------------------------------------------------------------------------------
    elements_per_bay: int = _p(4, "geometrically exact beam elements per longeron bay")
    batten_elements: int = _p(2, "beam elements per batten")
    # --- joints -----------------------------------------------------------------------------------
    batten_imperfection: float = _p(1.0 / 500.0, "batten bow (mid-span offset / length) of its stress-free straight shape")
    batten_joint: str = _p("revolute", "batten-to-hinge joints: 'revolute' (both about the radial axis), 'pinned' (one ball joint), 'fixed'")
    # --- contact between consecutive coiled bays (compression only) --------------------------------
    contact_stiffness_N_per_m: float = _p(1.0e5, "axial penalty stiffness of one hinge-on-hinge contact")
    contact_restitution: float = _p(0.7, "coefficient of restitution of an aluminium hinge impact")
    # --- diagonals (tension-only cables) ----------------------------------------------------------
    diagonal_slack: float = _p(0.0, "extra rest length of the diagonals as a fraction (sensitivity study; 0: taut when deployed)")
    cable_damping_ratio: float = _p(0.01, "diagonal cable damping ratio (fibre loss factor / 2)")
    # --- stowed start: damped relaxation, left out of the series ----------------------------------
    relax_time_s: float = _p(0.6, "duration of the damped hold before the slider moves")
    relax_free_time_s: float = _p(0.1, "undamped hold after the damping is removed")
    relax_damping_ratio: float = _p(1.0, "nodal drag during the hold, as a fraction of critical for the coil swing")
    relax_spectral_radius: float = _p(0.3, "generalized-alpha spectral radius during the stowed hold only")
    contact_preload: float = _p(0.01, "coil contacts start compressed by this fraction of h1 (no switching at t=0)")
    # --- integrator ---------------------------------------------------------------------------------
    step_s: float = _p(2.0e-3, "maximum (and initial) time step h of the implicit integrator")
    min_step_s: float = _p(1.0e-7, "smallest step before the run is declared failed")
    spectral_radius: float = _p(0.8, "generalized-alpha spectral radius rho_infinity (numerical damping)")
    newton_relative_tolerance: float = _p(1.0e-6, "Newton relative tolerance")
    carry_accelerations: bool = _p(True, "a chunk starts from the accelerations the previous one ended with (else: recomputed)")
    reuse_pattern: bool = _p(True, "reuse the sparse LU symbolic analysis between factorizations")
    full_newton: bool = _p(False, "full Newton (Jacobian every iteration); default modified Newton, Jacobian every step")
    node_type: str = _p("EP", "beam node type: 'EP' (Euler parameters) or 'RotVecLG' (Lie group, failed at 1.6 s in the smoke run)")
    # --- output -------------------------------------------------------------------------------------
    output_period_s: float = _p(0.01, "sampling period of the time series (and solver chunk length)")
    profile_samples: int = _p(5, "transition-zone profiles averaged in phase B")
    progress: bool = _p(False, "show a progress bar")

    def __post_init__(self) -> None:
        _validate(self)

    def replace(self, **changes: Any) -> "SimulationConfig":
        return dataclasses.replace(self, **changes)

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


def _fail(name: str, value: Any, allowed: str) -> None:
    raise DesignError(f"{name} = {value!r} is out of range: allowed {allowed}")


_POSITIVE = ("speed_m_per_s", "ramp_time_s", "contact_stiffness_N_per_m", "step_s", "min_step_s",
             "output_period_s", "newton_relative_tolerance")
_NONNEG = ("diagonal_slack", "batten_imperfection", "cable_damping_ratio", "relax_time_s", "relax_free_time_s", "relax_damping_ratio")


def _validate(c: SimulationConfig) -> None:
    for name in _POSITIVE:
        v = getattr(c, name)
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
            _fail(name, v, f"0 < {name} < inf")
    for name in _NONNEG:
        v = getattr(c, name)
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v >= 0):
            _fail(name, v, f"0 <= {name} < inf")
    if not (math.isfinite(c.phase_c_duration_s) and c.phase_c_duration_s >= 0):
        _fail("phase_c_duration_s", c.phase_c_duration_s, "0 <= phase_c_duration_s < inf")
    if c.duration_s is not None and not (math.isfinite(c.duration_s) and c.duration_s > 0):
        _fail("duration_s", c.duration_s, "0 < duration_s < inf (or none: until deployed)")
    for name, low in (("elements_per_bay", 1), ("batten_elements", 1), ("profile_samples", 1)):
        v = getattr(c, name)
        if not (isinstance(v, int) and v >= low):
            _fail(name, v, f"integer >= {low}")
    if not 0.0 < c.contact_restitution <= 1.0:
        _fail("contact_restitution", c.contact_restitution, "0 < contact_restitution <= 1")
    if not 0.0 <= c.relax_spectral_radius <= 1.0:
        _fail("relax_spectral_radius", c.relax_spectral_radius, "0 <= relax_spectral_radius <= 1")
    if not 0.0 <= c.contact_preload < 0.5:
        _fail("contact_preload", c.contact_preload, "0 <= contact_preload < 0.5")
    if not 0.0 <= c.spectral_radius <= 1.0:
        _fail("spectral_radius", c.spectral_radius, "0 <= spectral_radius <= 1")
    if c.min_step_s >= c.step_s:
        _fail("min_step_s", c.min_step_s, f"0 < min_step_s < step_s = {c.step_s}")
    if c.output_period_s < c.step_s:
        _fail("output_period_s", c.output_period_s, f"output_period_s >= step_s = {c.step_s}")
    if c.batten_joint not in ("revolute", "pinned", "fixed"):
        _fail("batten_joint", c.batten_joint, "'revolute', 'pinned' or 'fixed'")
    if c.node_type not in ("RotVecLG", "EP"):
        _fail("node_type", c.node_type, "'RotVecLG' or 'EP'")


def field_doc(name: str) -> str:
    return {f.name: f.metadata["doc"] for f in dataclasses.fields(SimulationConfig)}[name]


def parse_config_value(name: str, text: str) -> Any:
    """Convert ``--sim-set FIELD=VALUE`` text to the field's type (one-line DesignError otherwise)."""
    kinds = {f.name: f.default for f in dataclasses.fields(SimulationConfig)}
    if name not in kinds:
        raise DesignError(f"unknown simulation option {name!r}: allowed {', '.join(kinds)}")
    default = kinds[name]
    try:
        if isinstance(default, bool):
            if text.lower() not in ("true", "false", "1", "0"):
                raise ValueError
            return text.lower() in ("true", "1")
        if isinstance(default, int):
            return int(text)
        if isinstance(default, float) or default is None:
            return None if text.lower() == "none" else float(text)
        return text
    except ValueError:
        raise DesignError(f"{name} = {text!r} is invalid: allowed a {type(default).__name__ if default is not None else 'number'}") from None
