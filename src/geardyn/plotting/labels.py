"""Text labels of figures and captions, without matplotlib (the workflow builds caption
params from them at parse time)."""

from __future__ import annotations

from typing import Mapping

from ..sweepable import PARAMETERS


def scalars_label(values: Mapping[str, float], skip: str | None = None) -> str:
    """'Ω = 2.40, μ0 = 0.05, b_h = 11 µm' for config ``set`` values (SI), in the display
    units of geardyn.sweepable, leaving out ``skip`` (a sweep's own parameter); in the
    registry's order, whatever the order of ``values`` (a figure's params are canonical)."""
    parts = []
    keys = [k for k in PARAMETERS if k in values] + sorted(k for k in values if k not in PARAMETERS)
    for key in keys:
        value = values[key]
        if key == skip:
            continue
        if key in PARAMETERS:
            parts.append(f"{PARAMETERS[key].symbol} = {PARAMETERS[key].display(value)}")
        else:
            parts.append(f"{key} = {value:g}")
    return ", ".join(parts)
