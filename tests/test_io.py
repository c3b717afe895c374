"""geardyn.io.write_dataset: CF-1.11 compliance (checked by the IOOS compliance-checker,
offline), provenance, lossless round trip, atomic replacement, permissions."""

from __future__ import annotations

import json
import os
import stat
from pathlib import Path

import netCDF4
import numpy as np
import pytest
import xarray as xr

from geardyn import __version__
from geardyn.archive import cf_compliance_failures
from geardyn.errors import DatasetError
from geardyn.io import config_of, read_dataset, solver_of, write_dataset


def sample_dataset() -> xr.Dataset:
    """A small dataset shaped like a bifurcation sweep: a string dimension coordinate,
    NaN for a diverged point, booleans, integers and a scalar."""
    rng = np.random.default_rng(7)
    omega = np.linspace(0.5, 3.5, 6)
    x = rng.normal(size=(2, 6, 4))
    x[1, 3, :] = np.nan
    return xr.Dataset(
        {
            "poincare_x": (("direction", "omega", "period"), x,
                           {"units": "1", "long_name": "dimensionless mesh displacement at the Poincaré section"}),
            "diverged": (("direction", "omega"), np.isnan(x[..., 0]),
                         {"units": "1", "long_name": "integration diverged"}),
            "n_points": (("direction", "omega"), np.full((2, 6), 4, dtype=np.int32),
                         {"units": "1", "long_name": "distinct Poincaré points"}),
            "mesh_stiffness_mean": ((), 6.0e8, {"units": "N m-1", "long_name": "mean mesh stiffness"}),
        },
        coords={
            "direction": ("direction", ["up", "down"], {"long_name": "continuation direction"}),
            "omega": ("omega", omega, {"units": "1", "long_name": "dimensionless mesh frequency"}),
            "period": ("period", np.arange(4, dtype=np.int32), {"units": "1", "long_name": "recorded mesh period index"}),
        },
    )


CONFIG = {"gear": {"module": 0.003, "teeth_pinion": 30}, "solver": {"steps_per_period": np.int64(256)}}


def test_cf_checker_passes_offline(tmp_path, offline):
    path = write_dataset(sample_dataset(), tmp_path / "sweep.nc", title="test sweep",
                         config=CONFIG, solver={"steps_per_period": 256}, command="pytest")
    # Expected: no failed check at any priority (criteria 'strict' = HIGH, MEDIUM, LOW).
    assert cf_compliance_failures(path, criteria="strict") == []
    assert offline == []  # no download attempted: the packaged standard-name table is used


def test_offline_guard_sees_a_download_attempt(tmp_path, offline, monkeypatch):
    """Control for the guard above: a file that asks for another standard-name table
    version makes the checker try to download it, and the guard records that."""
    monkeypatch.setenv("HOME", str(tmp_path))  # no cached table from an earlier download
    ds = sample_dataset()
    ds.attrs["standard_name_vocabulary"] = "CF Standard Name Table v80"
    path = write_dataset(ds, tmp_path / "v80.nc", title="asks for table v80")
    with pytest.warns(UserWarning):
        cf_compliance_failures(path)
    assert offline, "the download attempt was not observed"


def test_cf_checker_detects_a_bad_unit(tmp_path, offline):
    """Negative control: the checker really runs (a unit UDUNITS cannot parse fails)."""
    ds = sample_dataset()
    ds["mesh_stiffness_mean"].attrs["units"] = "bananas m-1"
    path = write_dataset(ds, tmp_path / "bad.nc", title="bad units")
    failures = cf_compliance_failures(path)
    # Expected: the checker's §3.1 message naming the variable (compliance-checker 6.1.0).
    assert any(f.startswith("§3.1 Units") and "mesh_stiffness_mean" in f for f in failures), failures


def test_global_and_provenance_attributes(tmp_path):
    path = write_dataset(sample_dataset(), tmp_path / "a.nc", title="T", config=CONFIG,
                         solver={"steps_per_period": 256}, command="geardyn test", comment="c")
    with netCDF4.Dataset(path) as nc:
        attrs = {k: nc.getncattr(k) for k in nc.ncattrs()}
        for name, var in nc.variables.items():
            # CF-1.11 §3.1/§3.2: every variable carries long_name, every number units.
            assert var.getncattr("long_name"), name
            assert var.dtype is str or var.getncattr("units"), name
            if var.ndim > 0 and var.dtype is not str and var.dtype.kind in "biuf":
                filt = var.filters()
                assert filt["zlib"] and filt["shuffle"] and filt["fletcher32"], (name, filt)
    assert attrs["Conventions"] == "CF-1.11"
    assert attrs["title"] == "T" and attrs["comment"] == "c"
    assert attrs["history"].endswith("geardyn test")
    assert attrs["geardyn_version"] == __version__
    commit = attrs["git_commit"]
    assert commit == "unknown" or len(commit.split("-")[0]) == 40
    assert json.loads(attrs["config_json"]) == {"gear": {"module": 0.003, "teeth_pinion": 30},
                                                "solver": {"steps_per_period": 256}}
    versions = json.loads(attrs["package_versions_json"])
    assert versions["numpy"] == np.__version__ and versions["geardyn"] == __version__
    # numpy's SIMD paths shape the last bits (docs/archive.md): baseline + active targets
    baseline, plus, *active = versions["numpy_cpu_dispatch"].split()
    assert plus == "+" and baseline.isupper() and all(t.isupper() for t in active)
    assert attrs["command"] == "geardyn test"


def test_round_trip_is_lossless(tmp_path):
    ds = sample_dataset()
    back = read_dataset(write_dataset(ds, tmp_path / "r.nc", title="r", config=CONFIG))
    # zlib + shuffle are lossless: bit-identical values, NaN in the same places.
    xr.testing.assert_identical(back.drop_attrs(), ds.drop_attrs())
    for name in ds.variables:
        assert back[name].attrs == ds[name].attrs, name
    assert list(back["direction"].values) == ["up", "down"]
    assert back["diverged"].dtype == bool
    assert config_of(back)["gear"]["module"] == 0.003
    assert solver_of(back) == {}


def test_string_dimension_is_stored_as_a_cf_label(tmp_path):
    path = write_dataset(sample_dataset(), tmp_path / "f.nc", title="f")
    with netCDF4.Dataset(path) as nc:
        d = nc["direction"]
        # CF-1.11 §1.3: a coordinate variable is numeric, so the labels are a string
        # auxiliary coordinate (§6.1) on a dimension of another name, named by the data.
        assert d.dtype is str and d.dimensions == ("direction_index",)
        assert list(d[:]) == ["up", "down"]
        assert "direction" in nc["poincare_x"].coordinates.split()
    # Plain xarray shows the labels (no geardyn needed to read them).
    with xr.open_dataset(path) as plain:
        assert list(plain["direction"].values) == ["up", "down"]


def test_reads_the_integer_flags_of_older_files(tmp_path):
    """Older geardyn files stored labels as the integer index with CF flags."""
    ds = sample_dataset()
    ds["direction"] = ("direction", np.arange(2, dtype=np.int32),
                       {"units": "1", "long_name": "continuation direction",
                        "flag_values": np.arange(2, dtype=np.int32), "flag_meanings": "up down",
                        "geardyn_labels": 1})
    ds.to_netcdf(tmp_path / "old.nc")
    back = read_dataset(tmp_path / "old.nc")
    assert list(back["direction"].values) == ["up", "down"]
    assert "flag_values" not in back["direction"].attrs


def test_rewriting_a_read_dataset_appends_history(tmp_path):
    first = write_dataset(sample_dataset(), tmp_path / "1.nc", title="1", command="step one")
    ds = read_dataset(first)
    second = read_dataset(write_dataset(ds, tmp_path / "2.nc", title="2", command="step two"))
    assert second.attrs["history"].splitlines()[-2:] == [f"geardyn {__version__}: step one",
                                                          f"geardyn {__version__}: step two"]
    xr.testing.assert_identical(second.drop_attrs(), ds.drop_attrs())


def test_source_date_epoch_sets_date_created(tmp_path, monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1700000000")
    ds = read_dataset(write_dataset(sample_dataset(), tmp_path / "e.nc", title="e", command="c"))
    # 1700000000 s after the Unix epoch is 2023-11-14T22:13:20Z (date -u -d @1700000000).
    assert ds.attrs["date_created"] == "2023-11-14T22:13:20Z"
    assert ds.attrs["history"].startswith("2023-11-14T22:13:20Z: ")


def test_no_timestamp_without_source_date_epoch(tmp_path, monkeypatch):
    monkeypatch.delenv("SOURCE_DATE_EPOCH", raising=False)
    a = read_dataset(write_dataset(sample_dataset(), tmp_path / "a.nc", title="x", command="c"))
    b = read_dataset(write_dataset(sample_dataset(), tmp_path / "b.nc", title="x", command="c"))
    assert "date_created" not in a.attrs
    assert a.attrs == b.attrs  # same inputs, same attributes: nothing time-dependent


@pytest.mark.parametrize("attr", ["units", "long_name"])
def test_missing_cf_attribute_is_refused_and_names_the_variable(tmp_path, attr):
    ds = sample_dataset()
    del ds["n_points"].attrs[attr]
    with pytest.raises(ValueError, match=f"n_points: no {attr}"):
        write_dataset(ds, tmp_path / "x.nc", title="x")
    assert not any(tmp_path.iterdir())


def test_empty_unit_and_unstorable_attribute_are_refused(tmp_path):
    ds = sample_dataset()
    ds["omega"].attrs["units"] = ""
    with pytest.raises(ValueError, match="omega: units = ''"):
        write_dataset(ds, tmp_path / "x.nc", title="x")
    ds = sample_dataset()
    ds.attrs["converged"] = True
    with pytest.raises(ValueError, match="attribute 'converged'"):
        write_dataset(ds, tmp_path / "x.nc", title="x")


def test_failed_write_keeps_the_old_file_and_leaves_no_partial(tmp_path, monkeypatch):
    path = write_dataset(sample_dataset(), tmp_path / "keep.nc", title="old")
    before = path.read_bytes()

    def crash(self, *args, **kwargs):
        Path(args[0]).write_bytes(b"partial")  # half-written temporary file
        raise KeyboardInterrupt("simulated crash during the write")

    monkeypatch.setattr(xr.Dataset, "to_netcdf", crash)
    with pytest.raises(KeyboardInterrupt):
        write_dataset(sample_dataset(), path, title="new")
    assert path.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["keep.nc"]


def test_file_permissions_follow_the_umask(tmp_path):
    old = os.umask(0o022)
    try:
        path = write_dataset(sample_dataset(), tmp_path / "p.nc", title="p")
    finally:
        os.umask(old)
    # mkstemp creates 0600; a dataset must be readable like any other output (0644).
    assert stat.S_IMODE(path.stat().st_mode) == 0o644


def test_input_dataset_is_not_modified(tmp_path):
    ds = sample_dataset()
    ds["omega"].encoding = {"zlib": False, "dtype": "float32"}
    write_dataset(ds, tmp_path / "m.nc", title="m")
    assert ds["direction"].dtype.kind == "U" and ds.attrs == {}
    assert ds["omega"].encoding == {"zlib": False, "dtype": "float32"}
    # A stale float32 encoding from a source file must not make the stored data lossy.
    np.testing.assert_array_equal(read_dataset(tmp_path / "m.nc")["omega"].values,
                                  ds["omega"].values)


def test_stale_temporary_of_a_killed_writer_is_removed(tmp_path):
    """A temporary whose writer is gone (its pid no longer runs on this host) is removed
    by the next write of the same target; another target's is not (the live-writer
    cases: tests/test_outputs.py)."""
    import subprocess
    import sys

    from geardyn.io import temporary_path

    ended = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                           capture_output=True, text=True, check=True)
    pid = int(ended.stdout)   # a process that has exited: what a SIGKILLed writer leaves
    mine = temporary_path(tmp_path / "s.nc").name
    stale = tmp_path / mine.replace(f".{os.getpid()}.", f".{pid}.")
    stale.write_bytes(b"half a file")
    other = tmp_path / stale.name.replace(".s.nc.", ".other.nc.")
    other.write_bytes(b"another target's temporary")
    write_dataset(sample_dataset(), tmp_path / "s.nc", title="s")
    assert not stale.exists() and other.exists()


def test_default_command_names_the_snakemake_rule(tmp_path, monkeypatch):
    """In a Snakemake script the argv is a random temporary file: record the rule."""
    import sys
    import types

    wildcards = {"sweep": "fig09a", "chunk": "001"}  # Namedlist has the same .items()
    fake = types.SimpleNamespace(rule="sweep_chunk", wildcards=wildcards,
                                 output=["results/t/sweeps/fig09a/chunk001.nc"])
    main = types.ModuleType("__main__")
    main.snakemake = fake
    monkeypatch.setitem(sys.modules, "__main__", main)
    ds = read_dataset(write_dataset(sample_dataset(), tmp_path / "c.nc", title="c"))
    assert ds.attrs["command"] == ("snakemake rule sweep_chunk (sweep=fig09a, chunk=001) -> "
                                   "results/t/sweeps/fig09a/chunk001.nc")


# ---- corrupt inputs: the data checksum in the provenance ------------------------------

def test_data_checksum_is_stored_and_the_write_stays_byte_reproducible(tmp_path):
    a = write_dataset(sample_dataset(), tmp_path / "a.nc", title="T", command="pytest")
    b = write_dataset(sample_dataset(), tmp_path / "b.nc", title="T", command="pytest")
    assert a.read_bytes() == b.read_bytes()
    with netCDF4.Dataset(a) as nc:
        digest = nc.getncattr("geardyn_data_sha256")
    assert len(digest) == 64
    read_dataset(a)  # verifies without complaint


def test_truncated_dataset_names_the_file_and_what_to_do(tmp_path):
    path = write_dataset(sample_dataset(), tmp_path / "mesh_stiffness.nc", title="T")
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])  # a copy or a write cut short
    with pytest.raises(DatasetError) as info:
        read_dataset(path)
    message = str(info.value)
    assert str(path) in message and "delete it and run the same command again" in message
    assert "\n" not in message


def test_changed_value_fails_the_checksum(tmp_path):
    path = write_dataset(sample_dataset(), tmp_path / "a.nc", title="T")
    # an uncompressed scalar (no HDF5 Fletcher-32 on it): only the data digest sees this
    with netCDF4.Dataset(path, "a") as nc:
        nc["mesh_stiffness_mean"][...] = 6.5e8
    with pytest.raises(DatasetError, match=r"a\.nc does not match the data checksum"):
        read_dataset(path)
