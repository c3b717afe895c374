"""The mesh-stiffness stage: ``intermediate/mesh_stiffness.nc`` by LTCA, Ishikawa and
ISO 6336-1 (:mod:`.mesh`; docs/model.md#mesh-stiffness)."""

from __future__ import annotations

from ..stage import Output, Stage

STAGE = Stage(
    "mesh_stiffness", sections=("gear", "material", "operating", "stiffness"),
    entry="geardyn.stiffness.mesh:run_mesh_stiffness",
    outputs={"mesh_stiffness": Output("intermediate/mesh_stiffness.nc",
                                      "Mesh stiffness of the spur pair (LTCA, Ishikawa, "
                                      "ISO 6336-1)")},
    help="mesh stiffness by LTCA, Ishikawa and ISO 6336-1")

STAGES = (STAGE,)
