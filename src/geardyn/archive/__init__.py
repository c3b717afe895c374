"""Self-checking archives of a run (docs/archive.md): :mod:`.bundle` builds and verifies
them, :mod:`.stage` declares the archive stage, :mod:`.cli` exposes it."""

from .bundle import (MANIFEST, SUMS, ArchiveError, Verification, build_archive,  # noqa: F401
                     cf_compliance_failures, dataset_markdown, read_sums, run_files, sha256,
                     verify_archive)
