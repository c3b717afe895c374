"""Route a stage's messages to its Snakemake ``log:`` file (used by workflow scripts).

Every stage log says when the stage started and how long it took; a deliberate error
(:class:`~geardyn.errors.GeardynError`: bad input, a corrupt upstream dataset) ends the
job with its one-line message instead of a traceback.  Third-party INFO chatter
(fontTools subsetting fonts for the PDFs) is left out.
"""

from __future__ import annotations

import contextlib
import logging
import sys
import time
from pathlib import Path

from .errors import GeardynError
from .io import default_command

# Levels of loggers whose records say nothing about the study: fontTools notes every
# font it subsets for a PDF (INFO) and the reproducible zero font timestamps (WARNING).
_QUIET = {"fontTools": logging.ERROR, "matplotlib": logging.WARNING}


@contextlib.contextmanager
def log_to(path: str | Path | None):
    """Send ``logging`` records, stdout and stderr to ``path`` for the duration."""
    if path is None:
        yield logging.getLogger("geardyn")
        return
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    log = logging.getLogger("geardyn")
    with open(path, "w", encoding="utf-8") as fh:
        handler = logging.StreamHandler(fh)
        handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(name)s: %(message)s"))
        root = logging.getLogger()
        root.addHandler(handler)
        root.setLevel(logging.INFO)
        for name, level in _QUIET.items():
            logging.getLogger(name).setLevel(level)
        name, started = default_command(), time.monotonic()
        log.info("%s: started", name)
        try:
            with contextlib.redirect_stdout(fh), contextlib.redirect_stderr(fh):
                yield log
            log.info("%s: finished in %.1f s", name, time.monotonic() - started)
        except GeardynError as exc:
            log.error("%s: %s", name, exc)
            # one line on the console (the interpreter prints it to stderr, exit status 1)
            raise SystemExit(f"{name}: error: {exc}") from None
        except BaseException:
            log.exception("stage failed")
            raise
        finally:
            root.removeHandler(handler)
            sys.stdout.flush()
