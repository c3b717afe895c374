"""The paper's numbers outside its regime statements (docs/accounting.md#numbers), as data;
the regime statements of Figs. 9–14 are :mod:`geardyn.analysis.paper_regimes`.

Of Figs. 3, 6 and 8 and Table 1 the paper states one number and one trend:

* Fig. 8(b): friction changes the mesh stiffness by "about 8 %", higher in approach and
  lower in recess (docs/stiffness-checks.md);
* Table 1: its values are lost; the text says "the larger the fractal dimension D, the
  smoother the tooth surface and the smaller the backlash" (docs/backlash.md).

Fig. 3 (the W–M curves) and Fig. 6 (μ against the slide-to-roll ratio: EHL below
Coulomb, falling with the entrainment speed) are described without a number.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class PaperNumber:
    """One number of the paper outside the regime statements.

    ``parameter`` names the sweepable parameter whose tolerance applies
    (``accounting.tolerances``), or is '' when the statement carries its own
    ``tolerance`` (in ``unit``, with ``tolerance_source``).  ``relation`` ``below``: the
    paper says "smaller", so ours must lie at least the tolerance below ``paper``
    (:func:`geardyn.accounting.verdicts.within`)."""

    figure: str
    panel: str
    number: str
    unit: str
    paper: float
    relation: str
    parameter: str
    tolerance: float | None
    tolerance_source: str
    text: str
    where: str


FIG08_STIFFNESS = PaperNumber(
    "fig08", "b", "fig08b stiffness change with friction 8 %", "%", 8.0, "equal", "", 0.5,
    "the statement's precision: 'about 8 %', one significant digit",
    "friction changes the mesh stiffness by about 8 %, higher in approach, lower in recess",
    "text on Fig. 8(b)")
"""Ours: the largest |K(μ)/K(0) − 1| over the single-contact phases at the largest μ of the
stiffness stage (``stiffness.friction_coefficients``)."""

TABLE1_TREND = PaperNumber(
    "table1", "", "table1 mean backlash change from the smallest to the largest D 0", "um",
    0.0, "below", "half_backlash", None, "",
    "the larger the fractal dimension D, the smaller the backlash (Table 1; its values are lost)",
    "text on Table 1")
"""Ours: mean half backlash at the largest D of Table 1 minus that at the smallest (µm)."""

PAPER_NUMBERS = (FIG08_STIFFNESS, TABLE1_TREND)
