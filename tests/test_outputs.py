"""The output rule every writer shares (geardyn.io.atomic_output, check_output): an
output is a regular file (new or existing) in a directory that takes a file.  A device
node, a FIFO or a directory under the output's name is refused and left untouched; a full
disk, a read-only file system, the file-size limit, a permission or a virtual file system
is one line naming the path and the cause; nothing partial is left, an existing output
keeps its bytes.  Real cases throughout: /dev/full, os.mkfifo, a 64 KiB tmpfs filled up
(ENOSPC), a read-only bind mount (EROFS), RLIMIT_FSIZE in a subprocess (EFBIG), /sys and
/proc.  The mounts need root with CAP_SYS_ADMIN (the suite runs so); elsewhere those tests
skip and say why.

And temporaries: unique to their writer, and a writer removes another's only when that
writer provably no longer runs.
"""

from __future__ import annotations

import errno
import os
import stat
import subprocess
import sys
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from geardyn.errors import OutputError
from geardyn.io import (read_dataset, remove_stale_temporaries, temporary_path, write_dataset,
                        write_text)
from geardyn.jobs import StageOutputs, write_csv, write_output

from support.refusals import one_line_error

ROOT = Path(__file__).resolve().parents[1]
TEST_CONFIG = str(ROOT / "config" / "test.yaml")
ENV = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT / "src"),
                                                    os.environ.get("PYTHONPATH", "")])}
# the cheapest stage commands that write a dataset (≈ 1 s each, no numba)
BACKLASH = ["backlash", "--config", TEST_CONFIG, "--out"]
STIFFNESS = ["stiffness", "--config", TEST_CONFIG, "--output"]


def geardyn(*args, preexec_fn=None):
    return subprocess.run([sys.executable, "-m", "geardyn.cli", *map(str, args)],
                          capture_output=True, text=True, env=ENV, cwd=ROOT, timeout=300,
                          preexec_fn=preexec_fn)


def dataset(n: int = 8) -> xr.Dataset:
    return xr.Dataset({"v": ("x", np.random.default_rng(1).standard_normal(n),
                             {"units": "m", "long_name": "values"})},
                      coords={"x": ("x", np.arange(n, dtype=float),
                                    {"units": "1", "long_name": "index"})})


# the writers of the package, each on one path
WRITERS = {
    "write_dataset": lambda p: write_dataset(dataset(), p, title="t"),
    "write_csv": lambda p: write_csv([{"a": 1.5, "b": "x"}] * 3, p),
    "write_text": lambda p: write_text(p, "text\n"),
    "write_output (text)": lambda p: write_output("o", "text\n", StageOutputs({"o": str(p)}),
                                                  config={}),
}


def identity(path: Path) -> tuple:
    st = os.stat(path)
    return st.st_ino, st.st_mode, st.st_rdev, st.st_size


def special(tmp_path: Path, kind: str) -> tuple[Path, str]:
    """A path of ``kind`` and the words its refusal says."""
    if kind == "device":
        if not Path("/dev/full").is_char_device():
            pytest.skip("/dev/full is not a character device here")
        return Path("/dev/full"), "is a character device"
    if kind == "fifo":
        path = tmp_path / "pipe.nc"
        os.mkfifo(path)
        return path, "is a FIFO"
    path = tmp_path / "folder.nc"
    path.mkdir()
    (path / "inside.txt").write_text("kept")
    return path, "is a directory"


@pytest.mark.parametrize("kind", ["device", "fifo", "directory"])
@pytest.mark.parametrize("writer", WRITERS)
def test_a_writer_refuses_a_non_regular_file_and_leaves_it_untouched(tmp_path, writer, kind):
    path, words = special(tmp_path, kind)
    before = identity(path)
    with pytest.raises(OutputError) as info:
        WRITERS[writer](path)
    message = str(info.value)
    assert str(path) in message and words in message and "allowed: a regular file" in message
    assert "\n" not in message
    assert identity(path) == before   # not replaced (os.replace would make it a file)
    assert not list(path.parent.glob(f".{path.name}.*.part"))
    if kind == "directory":
        assert [p.name for p in path.iterdir()] == ["inside.txt"]


@pytest.mark.parametrize("kind", ["device", "fifo", "directory"])
def test_the_command_refuses_a_non_regular_out_with_one_line(tmp_path, kind):
    # before the fix `--out /dev/full` exited 0 and replaced the device node by a file
    path, words = special(tmp_path, kind)
    before = identity(path)
    one_line_error(geardyn(*BACKLASH, path), str(path), words)
    assert identity(path) == before
    one_line_error(geardyn(*STIFFNESS, path), str(path), words)
    assert identity(path) == before


def test_a_file_in_place_of_the_directory_is_named(tmp_path):
    (tmp_path / "file.txt").write_text("a file")
    target = tmp_path / "file.txt" / "b.nc"
    one_line_error(geardyn(*BACKLASH, target), str(target), "is not a directory")
    assert (tmp_path / "file.txt").read_text() == "a file"


# ---- real failures of the file system --------------------------------------------------

@contextmanager
def mount(*args: str, target: Path):
    proc = subprocess.run(["mount", *args, str(target)], capture_output=True, text=True)
    if proc.returncode != 0:
        pytest.skip(f"cannot mount here ({proc.stderr.strip() or 'mount failed'}): the case "
                    "needs root with CAP_SYS_ADMIN")
    try:
        yield target
    finally:
        subprocess.run(["umount", str(target)], check=True)


def fill(folder: Path) -> None:
    """Write until the file system is full (a real ENOSPC)."""
    fd = os.open(folder / "filler", os.O_WRONLY | os.O_CREAT)
    try:
        while True:
            os.write(fd, bytes(4096))
    except OSError as exc:
        assert exc.errno == errno.ENOSPC, exc
    finally:
        os.close(fd)


@pytest.fixture
def full_disk(tmp_path):
    folder = tmp_path / "full"
    folder.mkdir()
    with mount("-t", "tmpfs", "-o", "size=64k", "tmpfs", target=folder):
        (folder / "old.nc").write_bytes(b"the previous output")
        fill(folder)
        yield folder


@pytest.mark.parametrize("writer", WRITERS)
def test_a_full_disk_is_one_line_and_leaves_nothing(full_disk, writer):
    target = full_disk / "old.nc"   # an existing output keeps its bytes
    with pytest.raises(OutputError) as info:
        WRITERS[writer](target)
    message = str(info.value)
    assert f"no space left on {full_disk} (ENOSPC)" in message and str(target) in message
    assert "\n" not in message
    assert sorted(p.name for p in full_disk.iterdir()) == ["filler", "old.nc"]
    assert target.read_bytes() == b"the previous output"


def test_the_command_on_a_full_disk_is_one_line(full_disk):
    # netCDF-C reports the failed write as "NetCDF: HDF error": the cause is found by a
    # plain write into the temporary (geardyn.io._errno_of_failed_write)
    one_line_error(geardyn(*BACKLASH, full_disk / "b.nc"), str(full_disk / "b.nc"),
                   "no space left on")
    assert sorted(p.name for p in full_disk.iterdir()) == ["filler", "old.nc"]


def test_a_read_only_file_system_is_one_line(tmp_path):
    folder = tmp_path / "ro"
    folder.mkdir()
    (folder / "old.csv").write_text("a\n1\n")
    with mount("--bind", "-o", "ro", str(folder), target=folder):
        for writer in WRITERS.values():
            with pytest.raises(OutputError, match=r"read-only file system \(EROFS\)"):
                writer(folder / "old.csv")
        one_line_error(geardyn(*BACKLASH, folder / "b.nc"), str(folder / "b.nc"),
                       "read-only file system")
        assert sorted(p.name for p in folder.iterdir()) == ["old.csv"]
        assert (folder / "old.csv").read_text() == "a\n1\n"


def _limit_file_size():
    import resource

    resource.setrlimit(resource.RLIMIT_FSIZE, (50_000, 50_000))


def test_the_file_size_limit_is_one_line(tmp_path):
    # the backlash dataset of config/test.yaml is ~180 kB, over the 50 kB limit: EFBIG
    # (Python ignores SIGXFSZ, so the write fails instead of killing the process)
    target = tmp_path / "b.nc"
    one_line_error(geardyn(*BACKLASH, target, preexec_fn=_limit_file_size), str(target),
                   "file too large (EFBIG)", "ulimit -f: 50000 bytes")
    script = ("from geardyn.jobs import write_csv\n"
              f"write_csv([{{'a': 'x' * 1000}}] * 100, {str(tmp_path / 't.csv')!r})\n")
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          env=ENV, preexec_fn=_limit_file_size, timeout=120)
    assert proc.returncode != 0 and "OutputError" in proc.stderr, proc.stderr
    assert f"{tmp_path / 't.csv'}: cannot be written: file too large (EFBIG)" in proc.stderr
    assert list(tmp_path.iterdir()) == []


@pytest.mark.skipif(os.geteuid() == 0, reason="root ignores directory permissions (a "
                    "0500 directory takes its files); /sys gives the root case below")
def test_a_directory_without_write_permission_is_one_line(tmp_path):
    folder = tmp_path / "locked"
    folder.mkdir(mode=0o500)
    one_line_error(geardyn(*BACKLASH, folder / "b.nc"), "permission denied in")
    assert list(folder.iterdir()) == []


@pytest.mark.parametrize("where, words", [
    ("/proc/geardyn-test.nc", "takes no new files"),
    ("/sys/geardyn-test.nc", None),   # EACCES (or EROFS where /sys is mounted read-only)
])
def test_a_virtual_file_system_is_one_line(where, words):
    if not Path(where).parent.is_dir():
        pytest.skip(f"no {Path(where).parent} here")
    line = one_line_error(geardyn(*BACKLASH, where), where)
    assert (words in line) if words else ("permission denied" in line
                                          or "read-only file system" in line), line
    assert not Path(where).exists()


# ---- temporaries -------------------------------------------------------------------------

def test_temporaries_are_unique_to_their_writer_and_a_live_writers_is_kept(tmp_path):
    target = tmp_path / "s.nc"
    names = {temporary_path(target).name for _ in range(200)}
    assert len(names) == 200
    assert all(f".{os.getpid()}." in n and n.startswith(".s.nc.") for n in names)
    mine = temporary_path(target).name
    live = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(120)"])
    ended_pid = int(subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                                   capture_output=True, text=True, check=True).stdout)
    try:
        host = mine[len(".s.nc."):].rsplit(".", 3)[0]
        kept = {
            "live writer": tmp_path / mine.replace(f".{os.getpid()}.", f".{live.pid}."),
            "another host": tmp_path / mine.replace(f".{host}.", ".elsewhere.1."),
            "an older geardyn's random name": tmp_path / ".s.nc.k2j4h5g6.part",
        }
        gone = tmp_path / mine.replace(f".{os.getpid()}.", f".{ended_pid}.")
        for p in (*kept.values(), gone):
            p.write_bytes(b"half a file")
        write_dataset(dataset(), target, title="t")
        for why, p in kept.items():
            assert p.exists(), why
        assert not gone.exists()
        assert read_dataset(target)["v"].size == 8
        live.kill()
        live.wait()
        assert remove_stale_temporaries(target) == [kept["live writer"]]   # now it is gone
    finally:
        live.kill()
        live.wait()


def test_a_stat_error_on_the_output_is_one_line(tmp_path):
    # a name too long for the file system: ENAMETOOLONG from stat, before any write
    target = tmp_path / ("n" * 300 + ".nc")
    with pytest.raises(OutputError, match="ENAMETOOLONG"):
        write_csv([{"a": 1}], target)
    assert stat.S_ISDIR(os.stat(tmp_path).st_mode) and list(tmp_path.iterdir()) == []
