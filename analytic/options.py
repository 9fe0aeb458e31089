"""Solver options: every reading of Section 2 that the paper leaves open or states inconsistently.

Each option is derived and argued in ``docs/analytic.md`` next to the paper's equation number. The
defaults are the physically argued combination (see the docs, "Default combination"):

=========================  ================================  =====================================
option                     values                            paper equation
=========================  ================================  =====================================
``twist_rule``             ``per_rod`` | ``common`` | ``zero``  (4)-(5): the constant m of each rod
``torque_rule``            ``balance`` | ``propagate``        (8b) or (9a): the constant l0 of each rod
``slope_rule``             ``continuous`` | ``eq7``           (7): dtheta/ds at the hinges
``exit_slope``             ``eq6`` | ``zero``                 (6): dtheta_4/ds at the coil
``diagonal``               ``none`` | ``elastic`` | ``inextensible``  (10): diagonal force of segments 1-2
``diagonal_stiffness_N_per_m``  positive number, or None (from the design: E A / l)  (10), elastic only
=========================  ================================  =====================================
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any

from analytic.errors import DesignError

#: option name -> allowed values (the first is not necessarily the default; see SolverOptions)
CHOICES: dict[str, tuple[str, ...]] = {
    "twist_rule": ("per_rod", "common", "zero"),
    "torque_rule": ("balance", "propagate"),
    "slope_rule": ("eq7", "continuous"),
    "exit_slope": ("eq6", "zero"),
    "diagonal": ("none", "elastic", "inextensible"),
}
STIFFNESS = "diagonal_stiffness_N_per_m"


@dataclass(frozen=True)
class SolverOptions:
    """One reading of the paper's method (Figure 10); see docs/analytic.md for each derivation."""

    twist_rule: str = "per_rod"
    torque_rule: str = "balance"
    slope_rule: str = "continuous"
    exit_slope: str = "eq6"
    diagonal: str = "none"
    diagonal_stiffness_N_per_m: float | None = None  # None: E A / l of the design's diagonal cable

    def __post_init__(self) -> None:
        for name, allowed in CHOICES.items():
            value = getattr(self, name)
            if value not in allowed:
                raise DesignError(f"option {name} = {value!r} is invalid: allowed {' | '.join(allowed)}")
        k = self.diagonal_stiffness_N_per_m
        if k is not None:
            if isinstance(k, bool) or not isinstance(k, (int, float)) or not (math.isfinite(k) and k > 0.0):
                raise DesignError(f"option {STIFFNESS} = {k!r} is invalid: allowed 0 < {STIFFNESS} < inf, "
                                  "or 'design' (E A / l of the design's diagonal)")
            object.__setattr__(self, STIFFNESS, float(k))

    # --- conversion ---------------------------------------------------------------------------
    @classmethod
    def from_strings(cls, values: dict[str, str], base: "SolverOptions | None" = None) -> "SolverOptions":
        """Options from text (``--option NAME=VALUE``); unknown names or values give a one-line DesignError."""
        changes: dict[str, Any] = {}
        for name, text in values.items():
            if name in CHOICES:
                changes[name] = str(text).strip()
            elif name == STIFFNESS:
                changes[name] = _parse_stiffness(str(text).strip())
            else:
                raise DesignError(f"unknown option {name!r}: allowed {', '.join(option_names())}")
        return dataclasses.replace(base or cls(), **changes)

    def replace(self, **changes: Any) -> "SolverOptions":
        unknown = [n for n in changes if n not in option_names()]
        if unknown:
            raise DesignError(f"unknown option {unknown[0]!r}: allowed {', '.join(option_names())}")
        return dataclasses.replace(self, **changes)

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    def label(self) -> str:
        """Short text, e.g. ``twist_rule=per_rod torque_rule=balance ...`` (for messages and tables)."""
        return " ".join(f"{k}={v}" for k, v in self.to_dict().items()
                        if not (k == STIFFNESS and self.diagonal != "elastic"))


def option_names() -> list[str]:
    return [*CHOICES, STIFFNESS]


def _parse_stiffness(text: str) -> float | None:
    if text.lower() in ("design", "none", ""):
        return None
    try:
        return float(text)
    except ValueError:
        raise DesignError(f"option {STIFFNESS} = {text!r} is invalid: allowed 0 < {STIFFNESS} < inf, "
                          "or 'design' (E A / l of the design's diagonal)") from None


def all_combinations(stiffness_values: tuple[float | None, ...] = (None,)) -> list[SolverOptions]:
    """Every supported combination (elastic diagonals once per stiffness value)."""
    import itertools

    combos = []
    for tw, tq, sl, ex, dg in itertools.product(*CHOICES.values()):
        for k in (stiffness_values if dg == "elastic" else (None,)):
            combos.append(SolverOptions(tw, tq, sl, ex, dg, k))
    return combos
