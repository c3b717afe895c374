"""Archives that prove what they hold (geardyn.archive.bundle, `geardyn archive`,
`geardyn verify-archive`).

`geardyn archive` opens every dataset it packs and refuses, by name and in one line, a
dataset that is emptied, truncated, altered, missing, without provenance or computed from
another config, leaving no archive (an older one stays as it was).  `verify-archive`
checks every file against both SHA256SUMS and MANIFEST.json and names a file rewritten
with its SHA256SUMS line, a symlink, a line pointing outside the archive (never opened:
a FIFO there would hang the check), a duplicated line, a deleted manifest, an unlisted
file; `--cf` on an unreadable dataset is a failure line, not a traceback.  A signature
(`--sign`, `--signature`, OpenSSH's ssh-keygen -Y) catches what no checksum can: both
lists rewritten consistently.

The run is real: the three intermediate datasets of config/test.yaml without sweeps or
cases, made by their stage commands (≈ 5 s), plus a figure and a table.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import netCDF4
import numpy as np
import pytest

from geardyn.archive.bundle import MANIFEST, SIGNATURE, SUMS, verify_archive
from geardyn.cli import main as geardyn_main
from support.refusals import one_line_error

ROOT = Path(__file__).resolve().parents[2]
CONFIG = ["--config", str(ROOT / "config" / "test.yaml"), "--set", "sweeps={}",
          "--set", "cases={}", "--set", "run=unit"]
ENV = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT / "src"),
                                                    os.environ.get("PYTHONPATH", "")])}
DATASETS = ("intermediate/fractal_backlash.nc", "intermediate/friction_table.nc",
            "intermediate/mesh_stiffness.nc")


def geardyn(*args, timeout=300):
    return subprocess.run([sys.executable, "-m", "geardyn.cli", *map(str, args)],
                          capture_output=True, text=True, env=ENV, cwd=ROOT, timeout=timeout)


@pytest.fixture(scope="module")
def made_run(tmp_path_factory) -> Path:
    run = tmp_path_factory.mktemp("made") / "results" / "unit"
    for command, option, name in (("backlash", "--out", "fractal_backlash"),
                                  ("stiffness", "--output", "mesh_stiffness"),
                                  ("friction-table", "--out", "friction_table")):
        assert geardyn_main([command, *CONFIG, option,
                             str(run / "intermediate" / f"{name}.nc")]) == 0
    (run / "figures").mkdir()
    (run / "figures" / "fig06_friction.png").write_bytes(b"\x89PNG a figure's bytes")
    (run / "tables").mkdir()
    (run / "tables" / "table1_mean_backlash.csv").write_text("D,mean\n1.5,4.0e-05\n")
    return run


@pytest.fixture
def run(made_run, tmp_path) -> Path:
    """A fresh copy of the run (each test may damage it)."""
    return Path(shutil.copytree(made_run, tmp_path / "results" / "unit"))


def archive(run: Path, *extra):
    return geardyn("archive", run, *CONFIG, "--requirements", ROOT / "envs" / "requirements.txt",
                   *extra)


@pytest.fixture
def built(run) -> Path:
    res = archive(run)
    assert res.returncode == 0, res.stderr
    return run / "archive"


def test_archive_records_each_datasets_provenance_and_verifies(built):
    result = verify_archive(built)
    assert result.ok, result.lines()
    manifest = json.loads((built / MANIFEST).read_text())
    assert sorted(manifest["datasets"]) == list(DATASETS)
    with netCDF4.Dataset(built / DATASETS[1]) as nc:
        assert manifest["datasets"][DATASETS[1]]["data_sha256"] == nc.geardyn_data_sha256
    res = geardyn("verify-archive", built)
    assert res.returncode == 0 and res.stdout.startswith("OK: "), res.stdout + res.stderr


# ---- geardyn archive refuses what it cannot vouch for ----------------------------------

def _truncate(p: Path):
    p.write_bytes(p.read_bytes()[: p.stat().st_size // 2])


def _alter_a_value(p: Path):
    with netCDF4.Dataset(p, "a") as nc:
        name = next(n for n, v in nc.variables.items() if v.dtype.kind == "f" and v.size)
        v = nc[name]
        data = np.array(v[...])
        data.flat[0] += 1.0
        v[...] = data


def _strip_provenance(p: Path):
    import xarray as xr

    with xr.open_dataset(p) as ds:
        plain = ds.load()
    plain.attrs = {"title": "rewritten without geardyn"}
    p.unlink()
    plain.to_netcdf(p)


def _from_another_config(p: Path):
    assert geardyn_main(["friction-table", *CONFIG, "--set", "lubricant.viscosity=0.03",
                         "--out", str(p)]) == 0


FAULTS = {   # fault of intermediate/friction_table.nc -> words of the one-line refusal
    "emptied": (lambda p: p.write_bytes(b""), "is empty (0 bytes)"),
    "truncated": (_truncate, "is not a readable NetCDF dataset"),
    "value altered": (_alter_a_value, "does not match the data checksum"),
    "missing": (lambda p: p.unlink(), "missing: intermediate/friction_table.nc"),
    "no provenance": (_strip_provenance, "no geardyn provenance"),
    "another config": (_from_another_config,
                       "computed from another config than this run's (lubricant.viscosity: "
                       "0.03 in the dataset, 0.027 in the config)"),
}


@pytest.mark.parametrize("fault", FAULTS)
def test_archive_refuses_a_bad_dataset_by_name_and_leaves_no_archive(run, fault):
    damage, words = FAULTS[fault]
    damage(run / "intermediate" / "friction_table.nc")
    one_line_error(archive(run), "intermediate/friction_table.nc", words)
    assert not (run / "archive").exists()
    assert not [p.name for p in run.iterdir() if p.name.startswith(".archive")]


def test_a_refused_archive_leaves_the_previous_one_as_it_was(built, run):
    before = {p: p.read_bytes() for p in built.rglob("*") if p.is_file()}
    (run / "intermediate" / "mesh_stiffness.nc").write_bytes(b"")
    one_line_error(archive(run), "intermediate/mesh_stiffness.nc", "is empty")
    assert {p: p.read_bytes() for p in built.rglob("*") if p.is_file()} == before
    assert verify_archive(built).ok


@pytest.mark.parametrize("out, words", [("/dev/full", "is a character device"),
                                        ("file", "is a file")])
def test_archive_into_a_non_directory_is_refused_untouched(run, tmp_path, out, words):
    if out == "file":
        out = tmp_path / "file"
        out.write_text("kept")
    before = os.stat(out)
    one_line_error(archive(run, "--out", out), str(out), words)
    after = os.stat(out)
    assert (after.st_ino, after.st_mode, after.st_size) == (before.st_ino, before.st_mode,
                                                            before.st_size)


# ---- verify-archive trusts neither list alone ------------------------------------------

def _sha(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _set_line(arch: Path, name: str, digest: str) -> None:
    lines = [ln for ln in (arch / SUMS).read_text().splitlines()
             if not ln.endswith(f"  {name}")]
    (arch / SUMS).write_text("\n".join(sorted(lines + [f"{digest}  {name}"])) + "\n")


def _edit_with_its_line(arch):
    p = arch / "tables" / "table1_mean_backlash.csv"
    p.write_text("D,mean\n1.5,9.9e-05\n")
    _set_line(arch, "tables/table1_mean_backlash.csv", _sha(p.read_bytes()))


def _symlink(arch):
    p = arch / "tables" / "table1_mean_backlash.csv"
    outside = arch.parent / "outside.csv"
    outside.write_bytes(p.read_bytes())   # same bytes: only the link is wrong
    p.unlink()
    p.symlink_to(outside)


def _line_outside(arch):
    # a FIFO at the outside path: were it opened, the check would hang (the timeout fails)
    secret = arch.parent.parent / "secret"
    os.mkfifo(secret)
    with open(arch / SUMS, "a") as fh:
        fh.write(f"{'0' * 64}  ../../secret\n")


def _duplicate_line(arch):
    lines = (arch / SUMS).read_text().splitlines()
    (arch / SUMS).write_text("\n".join(lines + [lines[0]]) + "\n")


def _delete_manifest_and_its_line(arch):
    (arch / MANIFEST).unlink()
    lines = [ln for ln in (arch / SUMS).read_text().splitlines() if not ln.endswith(MANIFEST)]
    (arch / SUMS).write_text("\n".join(lines) + "\n")


def _drop_a_line(arch):
    lines = [ln for ln in (arch / SUMS).read_text().splitlines()
             if not ln.endswith("figures/fig06_friction.png")]
    (arch / SUMS).write_text("\n".join(lines) + "\n")


def _extra_file_with_a_line(arch):
    (arch / "notes.txt").write_text("added later")
    _set_line(arch, "notes.txt", _sha(b"added later"))


def _extra_symlink(arch):
    (arch / "link").symlink_to("/etc")


TAMPERING = {   # -> a line verify-archive must print
    "file rewritten with its SHA256SUMS line":
        (_edit_with_its_line, "CHANGED  tables/table1_mean_backlash.csv (matches its "
                              "SHA256SUMS line but not the SHA-256 in MANIFEST.json"),
    "listed file replaced by a symlink":
        (_symlink, "SYMLINK  tables/table1_mean_backlash.csv"),
    "a ../../ line": (_line_outside, "OUTSIDE  SHA256SUMS line for '../../secret'"),
    "a duplicated line": (_duplicate_line, "DUPLICATE SHA256SUMS lines for "),
    "manifest and its line deleted":
        (_delete_manifest_and_its_line, "MANIFEST MANIFEST.json is missing"),
    "a line deleted": (_drop_a_line, "UNLISTED figures/fig06_friction.png (in MANIFEST.json, "
                                     "not in SHA256SUMS)"),
    "an extra file with a line": (_extra_file_with_a_line,
                                  "UNLISTED notes.txt (in SHA256SUMS, not in MANIFEST.json)"),
    "an extra symlink": (_extra_symlink, "SYMLINK  link"),
}


@pytest.mark.parametrize("case", TAMPERING)
def test_verify_archive_names_the_tampering(built, case):
    tamper, line = TAMPERING[case]
    tamper(built)
    res = geardyn("verify-archive", built, timeout=120)
    assert res.returncode == 1, res.stdout + res.stderr
    assert "Traceback" not in res.stderr and res.stderr == "", res.stderr
    assert line in res.stdout, res.stdout
    assert res.stdout.splitlines()[-1].startswith("FAILED: "), res.stdout
    assert not verify_archive(built).ok


def _forge(arch: Path, name: str, data: bytes) -> None:
    """Rewrite ``name`` and both lists consistently, as a forger would (the manifest's
    self-digest is no secret): no checksum can tell."""
    from geardyn.archive.bundle import _SELF, _manifest_text

    (arch / name).write_bytes(data)
    manifest = json.loads((arch / MANIFEST).read_text())
    manifest["sha256"][name] = _sha(data)
    manifest["files"][name] = len(data)
    manifest.pop(_SELF)
    manifest[_SELF] = hashlib.sha256(_manifest_text(manifest).encode()).hexdigest()
    text = _manifest_text(manifest)
    (arch / MANIFEST).write_text(text)
    _set_line(arch, name, _sha(data))
    _set_line(arch, MANIFEST, _sha(text.encode()))


def test_verify_archive_cf_names_an_unreadable_dataset_without_a_traceback(built):
    _forge(built, DATASETS[0], b"not a NetCDF file at all")
    assert verify_archive(built).ok   # both lists agree: only opening it tells
    res = geardyn("verify-archive", built, "--cf")
    assert res.returncode == 1 and "Traceback" not in res.stderr, res.stderr
    assert f"CF       {DATASETS[0]}: cannot be read: " in res.stdout, res.stdout
    assert res.stdout.splitlines()[-1].startswith("FAILED"), res.stdout


# ---- signatures ------------------------------------------------------------------------

needs_ssh_keygen = pytest.mark.skipif(shutil.which("ssh-keygen") is None,
                                      reason="ssh-keygen (OpenSSH, package openssh-client) "
                                             "is not installed: no signature to make")


def _key(tmp_path: Path, name: str) -> tuple[Path, Path]:
    key = tmp_path / name
    subprocess.run(["ssh-keygen", "-q", "-t", "ed25519", "-N", "", "-C", name, "-f", str(key)],
                   check=True, capture_output=True)
    signers = tmp_path / f"{name}.allowed_signers"
    kind, blob, _ = (tmp_path / f"{name}.pub").read_text().split(maxsplit=2)
    signers.write_text(f"{name}@geardyn {kind} {blob}\n")
    return key, signers


@needs_ssh_keygen
def test_a_signed_archive_verifies_and_a_consistent_forgery_does_not(run, tmp_path):
    key, signers = _key(tmp_path, "maker")
    res = archive(run, "--sign", key)
    assert res.returncode == 0 and "(signed)" in res.stdout, res.stderr
    arch = run / "archive"
    assert (arch / SIGNATURE).is_file()
    good = geardyn("verify-archive", arch, "--signature", signers)
    assert good.returncode == 0, good.stdout + good.stderr
    assert "SIGNATURE good: MANIFEST.json signed by maker@geardyn" in good.stdout

    _, others = _key(tmp_path, "stranger")
    res = geardyn("verify-archive", arch, "--signature", others)
    assert res.returncode == 1 and "not made by a key of" in res.stdout, res.stdout

    _forge(arch, "tables/table1_mean_backlash.csv", b"D,mean\n1.5,1.0\n")
    assert verify_archive(arch).ok            # the checksums cannot tell ...
    res = geardyn("verify-archive", arch, "--signature", signers)
    assert res.returncode == 1, res.stdout    # ... the signature can
    assert "SIGNATURE MANIFEST.json.sig: does not match MANIFEST.json" in res.stdout


@needs_ssh_keygen
def test_an_unsigned_archive_fails_a_signature_check(built, tmp_path):
    _, signers = _key(tmp_path, "maker")
    res = geardyn("verify-archive", built, "--signature", signers)
    assert res.returncode == 1 and "SIGNATURE MANIFEST.json.sig is missing" in res.stdout


def test_a_missing_key_or_signers_file_is_one_line(run, built, tmp_path):
    one_line_error(archive(run, "--sign", tmp_path / "nokey"), "--sign", "no such key file")
    one_line_error(geardyn("verify-archive", built, "--signature", tmp_path / "none"),
                   "--signature", "no such file")


def test_an_archive_on_a_full_disk_is_one_line_and_leaves_nothing(run, tmp_path):
    folder = tmp_path / "full"
    folder.mkdir()
    mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(folder)],
                             capture_output=True, text=True)
    if mounted.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here ({mounted.stderr.strip()}): needs root with "
                    "CAP_SYS_ADMIN")
    try:   # the run's datasets are ~0.5 MB: they do not fit in 64 KiB (a real ENOSPC)
        one_line_error(archive(run, "--out", folder / "archive"), str(folder / "archive"),
                       "no space left on")
        assert list(folder.iterdir()) == []
    finally:
        subprocess.run(["umount", str(folder)], check=True)
