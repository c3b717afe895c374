"""The archive stage: every product of a run, its resolved config and environment, with
checksums (``snakemake archive``, ``geardyn archive``; :mod:`.bundle`, docs/archive.md)."""

from __future__ import annotations

from ..stage import Output, Stage


def whole_config(config) -> dict:
    """An archive holds the resolved config of the whole run."""
    return dict(config)


def archive_datasets(config) -> dict[str, tuple[str, dict]]:
    """The datasets an archive of ``config``'s run holds, each with the stage that writes
    it and its wildcards: every stage output under ``intermediate/`` and ``datasets/``,
    one per sweep or case where templated (maps and basins are not archived).  The
    workflow's archive rule takes these as inputs (``workflow/rules/common.smk``) and
    ``geardyn archive`` refuses a run directory that lacks one, so both archive the same."""
    from ..stage import all_stages

    found = {}
    for stage in all_stages():
        for output in stage.outputs.values():
            path = output.path
            if not path.startswith(("intermediate/", "datasets/")) or "{map}" in path \
                    or "{basin}" in path:   # not in `all`: docs/maps.md, docs/basins.md
                continue
            if "{sweep}" in path:
                found.update({path.format(sweep=s): (stage.name, {"sweep": s})
                              for s in config.get("sweeps", {})})
            elif "{case}" in path:
                found.update({path.format(case=c): (stage.name, {"case": c})
                              for c in config.get("cases", {})})
            else:
                found[path] = (stage.name, {})
    return dict(sorted(found.items()))


STAGE = Stage(
    "archive", sections=(), entry="geardyn.archive.bundle:run_archive",
    select=lambda config, **_: whole_config(config),
    outputs={"archive": Output("archive")},
    help="archive a run directory (datasets, figures, config, environment)")

STAGES = (STAGE,)
