"""Flexible battens: beams between the three hinges of one bay level (paper Sections 2.1, 4.2).

A batten is a straight chord of length R sqrt(3) in both the coiled and the deployed state; in the
transition zone it bends and may buckle under the longerons' radial load. Its ends are joined to the
hinges by revolute pairs about the hinge's radial axis (``batten_joint = "revolute"``), which lets the
longeron-batten angle go from about 60 deg (coiled) to 90 deg (deployed) without prestress.
"""

from __future__ import annotations

import numpy as np

from analytic.design import MastDesign
from exudyn_mast.beams import BeamChain, RodSection, add_beam_chain
from exudyn_mast.hinges import joint_to_node


def batten_section(design: MastDesign) -> RodSection:
    return RodSection(design.batten_radius_m, design.batten_youngs_modulus_Pa, design.batten_poisson_ratio,
                      design.batten_density_kg_per_m3)


def batten_frame(direction: np.ndarray) -> np.ndarray:
    """Beam frame of a horizontal batten: x along the chord, y the mast axis, z = x cross y."""
    x = direction / np.linalg.norm(direction)
    y = np.array([0.0, 0.0, 1.0])
    return np.column_stack([x, y, np.cross(x, y)])


def add_batten(mbs, p0: np.ndarray, p1: np.ndarray, hinge0: tuple[int, np.ndarray],
               hinge1: tuple[int, np.ndarray], design: MastDesign, elements: int, node_type: str,
               revolute: bool) -> tuple[BeamChain, list[int]]:
    """One batten from hinge0 to hinge1; ``hinge = (longeron node, its initial frame)``."""
    import exudyn.itemInterface as ii

    frame = batten_frame(p1 - p0)
    length = float(np.linalg.norm(p1 - p0))
    pts = [p0 + (p1 - p0) * i / elements for i in range(elements + 1)]
    chain = add_beam_chain(mbs, pts, [frame] * len(pts), [length / elements] * elements, batten_section(design),
                           node_type, straight_reference=False)
    joints = []
    for end, (node, node_frame) in ((chain.nodes[0], hinge0), (chain.nodes[-1], hinge1)):
        m0 = mbs.AddMarker(ii.MarkerNodeRigid(nodeNumber=end))
        joints.append(joint_to_node(mbs, m0, frame, node, node_frame, free_rotation_z=revolute))
    return chain, joints
