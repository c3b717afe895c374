import socket
import subprocess
import tarfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]

# pytest-xdist (scripts/test.sh: -n 2 --dist loadscope --no-loadscope-reorder). Its work
# units are modules, except that tests/workflow/ is one unit: its tests share one session
# copy of the repository and the Snakemake runs in it (tests/workflow/conftest.py), which a
# second worker would make and run again.  Its modules that use none of those shared runs
# (only runs of their own, under their own run names) are units of their own, so the
# other worker can take them: a second worker only makes a second copy (a tar) for them.
WORKFLOW_DIR = "tests/workflow/"
OWN_RUNS = tuple(WORKFLOW_DIR + name for name in
                 ("test_slurm.py", "test_model_variants.py", "test_maps_workflow.py",
                  "test_basins_workflow.py"))


def _work_unit(nodeid: str) -> str:
    path = nodeid.split("::")[0]
    return WORKFLOW_DIR if path.startswith(WORKFLOW_DIR) and path not in OWN_RUNS else path


@pytest.hookimpl(optionalhook=True)  # an xdist hook: without xdist, never called
def pytest_xdist_make_scheduler(config, log):
    if config.getoption("dist") != "loadscope":
        return None
    from xdist.scheduler import LoadScopeScheduling

    class WorkflowAsOneUnit(LoadScopeScheduling):
        def _split_scope(self, nodeid: str) -> str:
            return _work_unit(nodeid)

    return WorkflowAsOneUnit(config, log)


def pytest_collection_modifyitems(config, items):
    """In an xdist worker, send the longest units first (units are queued in collection
    order): tests/workflow/, then the other modules that run Snakemake, then the rest.
    Refuse an ``OWN_RUNS`` module that uses the shared runs (all built on
    ``reference_run``): a second worker would run them again."""
    shared = sorted({item.nodeid.split("::")[0] for item in items
                     if item.nodeid.split("::")[0] in OWN_RUNS
                     and "reference_run" in item.fixturenames})
    if shared:
        raise pytest.UsageError(f"{', '.join(shared)} use reference_run: remove them from "
                                "OWN_RUNS in tests/conftest.py")
    if not hasattr(config, "workerinput"):
        return
    snakemake = {_work_unit(item.nodeid) for item in items if item.get_closest_marker("workflow")}
    items.sort(key=lambda item: (_work_unit(item.nodeid) != WORKFLOW_DIR,
                                 _work_unit(item.nodeid) not in snakemake))


@pytest.fixture(scope="session")
def repo() -> Path:
    return REPO


@pytest.fixture
def offline(monkeypatch):
    """Refuse (and record) every attempt to open a network connection.  The CF checker
    swallows download errors and falls back to its packaged table, so the tests assert
    on the record: the CF checks must not even *try* to reach the network."""
    attempts: list[str] = []

    def refuse(*args, **kwargs):
        attempts.append(repr(args[:2]))
        raise OSError("network disabled in this test")

    monkeypatch.setattr(socket.socket, "connect", refuse)
    monkeypatch.setattr(socket, "create_connection", refuse)
    monkeypatch.setattr(socket, "getaddrinfo", refuse)
    return attempts


def copy_repo(dest: Path) -> Path:
    """Copy the working tree's tracked + untracked-not-ignored files (no results/) to
    ``dest``: workflow tests run in such a copy, never in the working tree."""
    names = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=REPO,
                           capture_output=True, check=True).stdout.decode().split("\0")
    dest.parent.mkdir(parents=True, exist_ok=True)
    tar_path = dest.parent / f"{dest.name}.tar"
    with tarfile.open(tar_path, "w") as tar:
        for name in filter(None, names):
            path = REPO / name
            if (path.is_file() or path.is_symlink()) and not name.startswith("results/"):
                tar.add(path, arcname=name, recursive=False)
    with tarfile.open(tar_path) as tar:
        tar.extractall(dest, filter="tar")
    tar_path.unlink()
    return dest


@pytest.fixture(scope="session")
def repo_copier():
    """:func:`copy_repo`, for fixtures that need a repository copy."""
    return copy_repo
