"""The archive stage: every product of a run, its resolved config and environment, with
checksums (``snakemake archive``, ``geardyn archive``; :mod:`.bundle`, docs/archive.md)."""

from __future__ import annotations

from ..stage import Output, Stage


def whole_config(config) -> dict:
    """An archive holds the resolved config of the whole run."""
    return dict(config)


STAGE = Stage(
    "archive", sections=(), entry="geardyn.archive.bundle:run_archive",
    select=lambda config, **_: whole_config(config),
    outputs={"archive": Output("archive")},
    help="archive a run directory (datasets, figures, config, environment)")

STAGES = (STAGE,)
