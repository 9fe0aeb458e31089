"""The mast design: one immutable object holding every geometric and material parameter.

Field names carry their SI unit as a suffix (``_m``, ``_Pa``, ``_kg``...). Derived quantities of the
paper are properties: bending stiffness A = EI and torsional stiffness C = GJ of Eq. (3), the coiled
helical angle theta_coil = arccos(h1/t) (Section 2.1, Figure 5), and the strain energy released per bay.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

from analytic.errors import DesignError

LONGERONS = 3  # a coilable mast has three longerons (Section 1)


def _spec(doc: str) -> Any:
    """A design field with a one-line description (values and their sources live in the presets)."""
    return field(metadata={"doc": doc})


@dataclass(frozen=True)
class MastDesign:
    """Geometry and materials of a lanyard-deployed coilable mast; every field is required.

    Named parameter sets (e.g. SSS-1, paper Table 1) live in :mod:`analytic.presets`.
    """

    name: str = _spec("design label")
    coil_radius_m: float = _spec("coiling radius R")
    longeron_radius_m: float = _spec("longeron cross-section radius")
    batten_radius_m: float = _spec("batten cross-section radius")
    batten_pitch_m: float = _spec("batten pitch length t (longeron arc length per bay)")
    coiled_hinge_height_m: float = _spec("height h1 between hinges in the coiled zone")
    longeron_youngs_modulus_Pa: float = _spec("longeron Young's modulus")
    longeron_poisson_ratio: float = _spec("longeron Poisson's ratio")
    longeron_density_kg_per_m3: float = _spec("longeron density")
    batten_youngs_modulus_Pa: float = _spec("batten Young's modulus")
    batten_poisson_ratio: float = _spec("batten Poisson's ratio")
    batten_density_kg_per_m3: float = _spec("batten density")
    hinge_youngs_modulus_Pa: float = _spec("hinge Young's modulus")
    hinge_poisson_ratio: float = _spec("hinge Poisson's ratio")
    hinge_density_kg_per_m3: float = _spec("hinge density")
    hinge_width_m: float = _spec("hinge block size across the longeron (height is h1)")
    hinge_depth_m: float = _spec("hinge block size along the batten (height is h1)")
    diagonal_diameter_m: float = _spec("diagonal cable diameter")
    diagonal_youngs_modulus_Pa: float = _spec("diagonal cable Young's modulus")
    diagonal_density_kg_per_m3: float = _spec("diagonal cable density")
    diagonal_pretension_N: float = _spec("diagonal cable tension in the deployed zone")
    top_plate_mass_kg: float = _spec("top plate mass")
    number_of_bays: int = _spec("number of bays")
    transition_segments: int = _spec("number of segments in the transition zone")
    theta_deploy_deg: float = _spec("helical angle in the deployed zone")

    def __post_init__(self) -> None:
        _validate(self)

    # --- derived quantities -------------------------------------------------------------------
    @property
    def longeron_shear_modulus_Pa(self) -> float:
        return self.longeron_youngs_modulus_Pa / (2.0 * (1.0 + self.longeron_poisson_ratio))

    @property
    def bending_stiffness_Nm2(self) -> float:
        """A = E I of the longeron, Eq. (3)."""
        return self.longeron_youngs_modulus_Pa * math.pi * self.longeron_radius_m**4 / 4.0

    @property
    def torsional_stiffness_Nm2(self) -> float:
        """C = G J of the longeron, Eq. (3)."""
        return self.longeron_shear_modulus_Pa * math.pi * self.longeron_radius_m**4 / 2.0

    @property
    def theta_coil_rad(self) -> float:
        """Coiled helical angle theta_coil = arccos(h1/t), Section 2.1 (Figure 5)."""
        return math.acos(self.coiled_hinge_height_m / self.batten_pitch_m)

    @property
    def theta_coil_deg(self) -> float:
        return math.degrees(self.theta_coil_rad)

    @property
    def theta_deploy_rad(self) -> float:
        return math.radians(self.theta_deploy_deg)

    @property
    def coiled_curvature_per_m(self) -> float:
        """Bending curvature of the coiled helix on the cylinder: sin^2(theta_coil)/R."""
        return math.sin(self.theta_coil_rad) ** 2 / self.coil_radius_m

    @property
    def coiled_twist_per_m(self) -> float:
        """Torsional curvature of the coiled helix with dphi/ds = 0, Eq. (3): omega = sin cos / R."""
        th = self.theta_coil_rad
        return math.sin(th) * math.cos(th) / self.coil_radius_m

    @property
    def strain_energy_released_per_bay_J(self) -> float:
        """Bending plus twist energy of the three coiled longerons of one bay (deployed state: straight)."""
        density = (0.5 * self.bending_stiffness_Nm2 * self.coiled_curvature_per_m**2
                   + 0.5 * self.torsional_stiffness_Nm2 * self.coiled_twist_per_m**2)
        return LONGERONS * density * self.batten_pitch_m

    @property
    def travel_per_bay_m(self) -> float:
        """Top-plate travel while one bay deploys: t - h1."""
        return self.batten_pitch_m - self.coiled_hinge_height_m

    @property
    def energy_bound_N(self) -> float:
        """Upper bound on the mean lanyard force of a lossless quasi-static deployment."""
        return self.strain_energy_released_per_bay_J / self.travel_per_bay_m

    @property
    def hinge_mass_kg(self) -> float:
        return self.hinge_density_kg_per_m3 * self.hinge_width_m * self.hinge_depth_m * self.coiled_hinge_height_m

    # --- construction helpers -----------------------------------------------------------------
    def replace(self, **changes: Any) -> "MastDesign":
        """A copy with some fields changed (validated, unknown names rejected)."""
        return from_dict({**to_dict(self), **changes})

    def with_field_text(self, name: str, text: str) -> "MastDesign":
        """A copy with one field set from its text form (``--set FIELD=VALUE``)."""
        return self.replace(**{name: parse_field_value(name, text)})


# --- validation -------------------------------------------------------------------------------
_FIELD_TYPES = {f.name: f.type for f in fields(MastDesign)}
_POISSON = [n for n in _FIELD_TYPES if n.endswith("_poisson_ratio")]
_POSITIVE = [n for n, t in _FIELD_TYPES.items()
             if t == "float" and n not in _POISSON and n not in ("theta_deploy_deg", "diagonal_pretension_N")]


def _fail(name: str, value: Any, allowed: str) -> None:
    raise DesignError(f"{name} = {value!r} is out of range: allowed {allowed}")


def _validate(d: MastDesign) -> None:
    for name in _POSITIVE:
        value = getattr(d, name)
        if not (math.isfinite(value) and value > 0.0):
            _fail(name, value, f"0 < {name} < inf")
    for name in _POISSON:
        value = getattr(d, name)
        if not (0.0 <= value < 0.5):
            _fail(name, value, f"0 <= {name} < 0.5")
    if not d.coiled_hinge_height_m < d.batten_pitch_m:
        _fail("coiled_hinge_height_m", d.coiled_hinge_height_m,
              f"0 < coiled_hinge_height_m < batten_pitch_m = {d.batten_pitch_m}")
    for name in ("longeron_radius_m", "batten_radius_m"):
        if not getattr(d, name) <= 0.05 * d.coil_radius_m:
            _fail(name, getattr(d, name), f"0 < {name} <= 0.05 * coil_radius_m = {0.05 * d.coil_radius_m:g} "
                  "(slender rod on the coiling cylinder)")
    if not d.transition_segments >= 2:
        _fail("transition_segments", d.transition_segments, "integer >= 2")
    if not d.number_of_bays >= 1:
        _fail("number_of_bays", d.number_of_bays, "integer >= 1")
    if not (math.isfinite(d.theta_deploy_deg) and 0.0 <= d.theta_deploy_deg < d.theta_coil_deg):
        _fail("theta_deploy_deg", d.theta_deploy_deg, f"0 <= theta_deploy_deg < theta_coil = {d.theta_coil_deg:.4g}")
    if not (math.isfinite(d.diagonal_pretension_N) and d.diagonal_pretension_N >= 0.0):
        _fail("diagonal_pretension_N", d.diagonal_pretension_N, "0 <= diagonal_pretension_N < inf")


# --- dict / text / TOML conversion ------------------------------------------------------------
def field_names() -> list[str]:
    return list(_FIELD_TYPES)


def field_doc(name: str) -> str:
    """One-line description of a design field."""
    return {f.name: f.metadata for f in fields(MastDesign)}[name]["doc"]


def _check_known(name: str) -> None:
    if name not in _FIELD_TYPES:
        raise DesignError(f"unknown design field {name!r}: allowed fields are {', '.join(_FIELD_TYPES)}")


def _coerce(name: str, value: Any) -> Any:
    kind = _FIELD_TYPES[name]
    if kind == "str":
        if not isinstance(value, str):
            raise DesignError(f"{name} = {value!r} is invalid: allowed a text string")
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise DesignError(f"{name} = {value!r} is invalid: allowed a number")
    if kind == "int":
        if float(value) != int(value):
            raise DesignError(f"{name} = {value!r} is invalid: allowed an integer")
        return int(value)
    return float(value)


def parse_field_value(name: str, text: str) -> Any:
    """Convert the text of ``--set FIELD=VALUE`` to the field's type."""
    _check_known(name)
    if _FIELD_TYPES[name] == "str":
        return text
    try:
        return _coerce(name, float(text))
    except ValueError:
        raise DesignError(f"{name} = {text!r} is invalid: allowed a number") from None


def from_dict(values: dict[str, Any]) -> MastDesign:
    """Build a validated design; unknown names, missing fields and wrong types are rejected."""
    for name in values:
        _check_known(name)
    missing = [name for name in _FIELD_TYPES if name not in values]
    if missing:
        raise DesignError(f"design is missing field(s) {', '.join(missing)} "
                          "(give them, or name a base with preset = \"sss1\")")
    return MastDesign(**{name: _coerce(name, v) for name, v in values.items()})


def to_dict(design: MastDesign) -> dict[str, Any]:
    return dataclasses.asdict(design)


def load_toml(path: str | Path) -> MastDesign:
    """Read a design from a flat TOML file (a ``[design]`` table is also accepted).

    An optional key ``preset = "NAME"`` takes every field the file does not give from that preset.
    """
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise DesignError(f"design file {str(path)!r} does not exist") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise DesignError(f"design file {str(path)!r} cannot be read: {exc}") from None
    except tomllib.TOMLDecodeError as exc:
        raise DesignError(f"design file {str(path)!r} is not valid TOML: {exc}") from None
    if isinstance(data.get("design"), dict) and len(data) == 1:
        data = data["design"]
    base = data.pop("preset", None)
    if base is not None:
        from analytic.presets import load_preset  # presets import this module

        return load_preset(str(base)).replace(**data)
    return from_dict(data)


def _toml_value(value: Any) -> str:
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    return repr(value)


def save_toml(design: MastDesign, path: str | Path) -> Path:
    """Write a design as a flat TOML file, one commented field per line; returns the path."""
    lines = [f"# coilable mast design {design.name!r}; SI units as field-name suffixes"]
    for name, value in to_dict(design).items():
        lines.append(f"{name} = {_toml_value(value)}  # {field_doc(name)}")
    path = Path(path)
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path
