"""What every job does around a stage's science: read its input datasets, write its
outputs with their titles and provenance, log to the rule's log file, and end quickly.

The workflow script of a stage is one call, :func:`run_rule`; a figure's script runs its
body in :func:`workflow_job`.
"""

from __future__ import annotations

import csv
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

from .errors import DatasetError, GeardynError


def open_input(path: str | Path, what: str):
    """Read one input dataset; a missing or unreadable file is a one-line error."""
    from .io import read_dataset

    if not isinstance(path, (str, Path)):   # already a dataset (the CLI chains stages)
        return path
    p = Path(path)
    if not p.is_file():
        raise GeardynError(f"{what} {p}: no such file; allowed: a NetCDF dataset written by "
                           "geardyn")
    try:
        return read_dataset(p)
    except DatasetError as exc:   # names the file and what to do already
        raise DatasetError(f"{what}: {exc}") from None
    except (OSError, ValueError) as exc:
        raise GeardynError(f"{what} {p}: not a readable NetCDF dataset ({exc}); rebuild it or "
                           "remove it") from None


def open_inputs(inputs: Mapping[str, Any], *names: str) -> tuple:
    """The named input datasets (None where absent; a list for a list of files)."""
    def one(name):
        value = inputs.get(name)
        if value is None:
            return None
        if isinstance(value, (list, tuple)):
            return [open_input(v, name) for v in value]
        return open_input(value, name)

    return tuple(one(n) for n in names)


def write_csv(rows: Sequence[dict], path: str | Path,
              columns: Iterable[str] | None = None) -> Path:
    """Write dict rows as CSV atomically (columns: given, else the union in first-seen
    order); floats with 6 significant digits so reruns give identical bytes.  The path
    follows the output rule of every writer (:func:`geardyn.io.atomic_output`)."""
    from .io import atomic_output

    path = Path(path)
    if columns is None:
        columns = list(dict.fromkeys(k for r in rows for k in r))
    columns = list(columns)

    import numpy as np

    def fmt(v):
        if isinstance(v, (float, np.floating)):
            return "" if not np.isfinite(v) else f"{float(v):.6g}"
        if isinstance(v, (bool, np.bool_)):
            return str(int(v))
        return v

    with atomic_output(path) as tmp:
        with open(tmp, "w", newline="", encoding="utf-8") as fh:
            w = csv.DictWriter(fh, fieldnames=columns, lineterminator="\n")
            w.writeheader()
            for r in rows:
                w.writerow({k: fmt(r.get(k, "")) for k in columns})
    return path


class StageOutputs(dict):
    """Output name -> path of one job (an output left out is not written), with the
    stage's dataset titles (:meth:`geardyn.stage.Stage.run` builds it)."""

    def __init__(self, paths: Mapping[str, Any], titles: Mapping[str, str] | None = None):
        super().__init__(paths)
        self.titles = dict(getattr(paths, "titles", {}), **(titles or {}))

    def title(self, output: str, **fields) -> str:
        return self.titles.get(output, "").format(**fields)


def write_output(output: str, value, outputs: Mapping[str, str], *, config: Mapping,
                 solver: Mapping | None = None, **fields) -> None:
    """Write one result to ``outputs[output]`` if a path is given: a dataset with the
    stage's title for it and its config as provenance, or text as it is (both atomic,
    by the output rule of :func:`geardyn.io.atomic_output`)."""
    path = outputs.get(output)
    if not path:
        return
    from .io import write_dataset, write_text

    if isinstance(value, str):
        write_text(path, value)
        return

    title = outputs.title(output, **fields) if isinstance(outputs, StageOutputs) else ""
    write_dataset(value, path, title=title, config=config, solver=solver)


def run_rule(stage, smk) -> Any:
    """The body of every stage's workflow script: the rule's config slice, inputs and
    outputs into the stage's entry point, in :func:`workflow_job`."""
    with workflow_job(smk.log[0]) as log:
        inputs = {k: (list(v) if not isinstance(v, str) else v) for k, v in smk.input.items()}
        return stage.run(smk.params.config, inputs, dict(smk.output.items()), log=log,
                         threads=smk.threads, **dict(smk.wildcards.items()))


@contextmanager
def workflow_job(log_path: str):
    """The body of a workflow script (a stage's, through :func:`run_rule`, or a
    figure's): logging to the rule's log file; once the body succeeded, the job's process
    ends without shutdown collections (:func:`skip_exit_collection`)."""
    from .logs import log_to

    with log_to(log_path) as log:
        yield log
    skip_exit_collection()


def skip_exit_collection() -> None:
    """Spare a process that is about to end the garbage collections of interpreter
    shutdown, which traverse the whole heap of numba, xarray and pandas (0.5–0.9 s of
    every job: benchmarks/RESULTS.md, "Job path"): :func:`gc.freeze` moves every object to
    the permanent generation, which collections skip.  Objects are still freed by
    reference counting and atexit handlers still run; only cyclic garbage is left to the
    operating system.  For a process's last act only, never in a long-lived process."""
    import gc

    gc.freeze()
