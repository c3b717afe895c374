"""Stage logs of the reference run say what happened: start, progress, end; no chatter."""

from __future__ import annotations

import re

import pytest

pytestmark = pytest.mark.workflow


def test_a_sweep_chunk_logs_start_per_value_progress_and_compilation(reference_run, study):
    sweep = study.subset_sweep
    text = (reference_run / "logs" / "sweeps" / sweep / "chunk000.log").read_text()
    assert re.search(r"rule sweep_chunk .*: started", text), text[:2000]
    assert "compiles the numba kernel" in text and re.search(r"value 1/\d+ done in", text)
    # one progress line per further value, each with elapsed time and ETA
    progress = re.findall(r"value (\d+)/(\d+) done \(.*\), elapsed [\d.]+ s, ETA \d+ s", text)
    total = int(progress[-1][1])
    assert [int(k) for k, _ in progress] == list(range(2, total + 1)), text[-2000:]
    assert re.search(r"finished in [\d.]+ s", text)


def test_trajectory_and_figure_logs_are_not_empty_and_hold_no_font_chatter(reference_run,
                                                                           study):
    logs = reference_run / "logs"
    trajectory = sorted(logs.glob("trajectory*.log"))
    fig06 = sorted(logs.glob("fig06*.log"))
    assert trajectory and fig06, sorted(p.name for p in logs.iterdir())
    for path in trajectory[:1] + fig06:
        assert "finished in" in path.read_text(), path
    for path in sorted(logs.glob("fig*.log")):
        assert "fontTools" not in path.read_text(), path
