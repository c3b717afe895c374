"""What the calibration's entry points share: the validated config of a job and its
JSON inputs and outputs (an evaluation, the refinement)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Mapping

from ..config import validate_config
from ..io import write_text


def validated(config: Mapping) -> dict:
    """A rule's config slice validated again (defaults filled: an evaluation's key hashes
    the whole config)."""
    return validate_config(json.loads(json.dumps(dict(config))))


def read_json(value):
    """An evaluation or the refinement: a path, or the mapping itself (the CLI chains
    stages in memory)."""
    if isinstance(value, Mapping):
        return value
    return json.loads(Path(value).read_text(encoding="utf-8"))


def write_json(payload, path: str | Path) -> None:
    """Write JSON atomically (sorted keys: same content, same bytes), by the output rule
    of every writer (:func:`geardyn.io.write_text`)."""
    write_text(path, json.dumps(payload, indent=1, sort_keys=True, allow_nan=False) + "\n")
