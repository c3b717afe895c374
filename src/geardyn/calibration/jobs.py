"""What the calibration's entry points share: the validated config of a job and its
JSON inputs and outputs (an evaluation, the refinement)."""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Mapping

from ..config import validate_config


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
    """Write JSON atomically (sorted keys: same content, same bytes)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".part", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(json.dumps(payload, indent=1, sort_keys=True, allow_nan=False) + "\n")
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
