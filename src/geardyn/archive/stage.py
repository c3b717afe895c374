"""The archive stage: every product of a run, its resolved config and environment, with
checksums (``snakemake archive``, ``geardyn archive``; docs/archive.md)."""

from __future__ import annotations

from pathlib import Path

from ..stage import Output, Stage


def whole_config(config) -> dict:
    """An archive holds the resolved config of the whole run."""
    from ..config import subtree

    return subtree(config, *config.keys())


def run(config, inputs, outputs, *, run_dir=None, log=None, command=None, **_):
    """Archive ``inputs['files']`` (paths under ``run_dir``, default the parent of
    ``outputs['archive']``) with ``config`` and ``inputs['requirements']`` if given."""
    from .bundle import build_archive

    dest = Path(outputs["archive"])
    run_dir = Path(run_dir) if run_dir is not None else dest.parent
    files = {}
    for f in inputs["files"]:
        p = Path(f)
        name = p.relative_to(run_dir) if p.is_relative_to(run_dir) else Path("other") / p.name
        files[name.as_posix()] = f
    requirements = list(inputs.get("requirements") or [])
    out = build_archive(dest, files, config=config,
                        requirements=requirements[0] if requirements else None,
                        command=command or "snakemake archive")
    if log:
        log.info("archived %d products to %s", len(files), out)
    return out


STAGE = Stage(
    "archive", sections=(), modules=("geardyn.archive.bundle",),
    select=lambda config, **_: whole_config(config),
    outputs={"archive": Output("archive")}, run=run,
    help="archive a run directory (datasets, figures, config, environment)")

STAGES = (STAGE,)
