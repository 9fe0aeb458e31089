"""``smoke``: the SSS-1 mast (paper Table 1, see :mod:`analytic.presets.sss1`) cut to 6 bays.

Enough for a transition zone of about 4 bays to form between the top plate and a coiled zone, and for at
least one bay period of phase B: the CI-sized simulation. The analytic method does not depend on the
number of bays, so ``solve --preset smoke`` gives the SSS-1 result.
"""

from analytic.design import MastDesign
from analytic.presets import sss1

SMOKE_BAYS = 6

#: value and source of every field: those of SSS-1, but the name and the number of bays
PARAMETERS: dict[str, tuple[object, str]] = {
    **sss1.PARAMETERS,
    "name": ("SSS-1 smoke (6 bays)", "this project: CI-sized simulation"),
    "number_of_bays": (SMOKE_BAYS, "this project: CI-sized simulation (SSS-1 has 21)"),
}


def design() -> MastDesign:
    """SSS-1 with 6 bays."""
    return MastDesign(**{name: value for name, (value, _) in PARAMETERS.items()})
