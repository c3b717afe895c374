#!/usr/bin/env python3
"""Compare two result trees dataset by dataset, variable by variable, to the bit.

    python scripts/compare_datasets.py results/test /path/to/other/results/test
                                       [--decoded | --regimes]

Every NetCDF file (``*.nc``) present in either tree is opened raw (no CF decoding) and
each variable and coordinate is compared for dtype, dimensions, shape, bytes and
attributes; global attributes are compared too, except the provenance that names the
run itself (commit, command, creation, versions).  CSV tables are compared byte for
byte.  Prints one line per file that differs and a summary that separates the data
(variables, coordinates and their attributes, CSV bytes) from global attributes; exit
status 0 only if every file's data match.

With ``--decoded`` the comparison is of the *values* across dataset layouts: both files
are read with :func:`geardyn.io.read_dataset` (string labels as dimension coordinates,
older integer-flag labels decoded), a sweep in the chunk layout (integer ``value`` index)
is brought into the published one (:func:`geardyn.dynamics.sweep.by_parameter`) when the
other file has it, and every variable and coordinate present in both is compared to the
bit (variables only one side has are listed; attributes are not compared).  Use it to
compare results made before and after a change of layout.

With ``--regimes`` it compares the science instead of the bits: for every bifurcation
dataset (``datasets/bifurcation_*.nc``) both trees hold, how many sweep values carry a
different regime label, how many of those are values where both runs' indicators agree,
and the changes by kind (periodic, quasi-periodic, chaotic, undetermined, diverged); exit
status 0 only if no label differs.  Use it when bits cannot match (another CPU, numpy's
SIMD paths, a change of arithmetic): docs/archive.md, "Rerunning elsewhere".
"""

from __future__ import annotations

import argparse
import sys
from collections import Counter
from pathlib import Path

import numpy as np
import xarray as xr

# Global attributes that describe where and when a file was made, not its data.
RUN_ATTRS = {"history", "date_created", "git_commit", "geardyn_version", "command",
             "package_versions_json", "source", "geardyn_commit", "created"}


def _same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    if a.dtype != b.dtype or a.shape != b.shape:
        return False
    if a.dtype.kind in "OUS":
        return bool(np.array_equal(a, b))
    return np.ascontiguousarray(a).tobytes() == np.ascontiguousarray(b).tobytes()


def _attrs_equal(a: dict, b: dict) -> bool:
    if a.keys() != b.keys():
        return False
    return all(_same_bits(np.asarray(a[k]), np.asarray(b[k])) for k in a)


def compare_netcdf(pa: Path, pb: Path) -> list[str]:
    """Differences between two NetCDF files (empty: identical data and attributes)."""
    out = []
    with xr.open_dataset(pa, decode_cf=False, mask_and_scale=False) as a, \
            xr.open_dataset(pb, decode_cf=False, mask_and_scale=False) as b:
        names = sorted(set(a.variables) | set(b.variables))
        for n in names:
            if n not in a.variables or n not in b.variables:
                out.append(f"{n}: only in {'A' if n in a.variables else 'B'}")
                continue
            va, vb = a.variables[n], b.variables[n]
            if va.dims != vb.dims:
                out.append(f"{n}: dims {va.dims} vs {vb.dims}")
                continue
            xa, xb = va.values, vb.values
            if not _same_bits(xa, xb):
                detail = ""
                if xa.shape == xb.shape and xa.dtype.kind in "fiu" and xb.dtype.kind in "fiu":
                    with np.errstate(invalid="ignore"):
                        d = np.abs(xa.astype(float) - xb.astype(float))
                    detail = f", max |A-B| = {np.nanmax(d) if np.isfinite(d).any() else 'nan'}"
                out.append(f"{n}: values differ ({xa.dtype}{list(xa.shape)} vs "
                           f"{xb.dtype}{list(xb.shape)}{detail})")
            if not _attrs_equal(dict(va.attrs), dict(vb.attrs)):
                keys = sorted(k for k in set(va.attrs) | set(vb.attrs)
                              if k not in va.attrs or k not in vb.attrs
                              or not _same_bits(np.asarray(va.attrs[k]), np.asarray(vb.attrs[k])))
                out.append(f"{n}: attributes differ ({', '.join(keys)})")
        ga = {k: v for k, v in a.attrs.items() if k not in RUN_ATTRS}
        gb = {k: v for k, v in b.attrs.items() if k not in RUN_ATTRS}
        keys = sorted(k for k in set(ga) | set(gb)
                      if k not in ga or k not in gb
                      or not _same_bits(np.asarray(ga[k]), np.asarray(gb[k])))
        if keys:
            out.append(GLOBAL + ", ".join(keys))
    return out


GLOBAL = "global attributes differ: "


def compare_decoded(pa: Path, pb: Path) -> list[str]:
    """Differences of values between two datasets in possibly different layouts."""
    from geardyn.dynamics.sweep import by_parameter
    from geardyn.io import read_dataset

    def published(x: xr.Dataset, other: xr.Dataset) -> xr.Dataset:
        param = x.attrs.get("parameter")
        if param and "value" in x.dims and param in other.dims and "parameter_value" in x:
            return by_parameter(x)
        return x

    a, b = read_dataset(pa), read_dataset(pb)
    a = published(a, b)
    b = published(b, a)
    out = []
    for n in sorted(set(a.variables) | set(b.variables)):
        if n not in a.variables or n not in b.variables:
            out.append(f"{n}: only in {'A' if n in a.variables else 'B'} (not compared)")
            continue
        va, vb = a[n].transpose(*sorted(a[n].dims)), b[n].transpose(*sorted(b[n].dims))
        if va.dims != vb.dims or not _same_bits(va.values, vb.values):
            out.append(f"{n}: values differ ({va.dims} vs {vb.dims})")
    return out


def compare_trees(a: Path, b: Path, decoded: bool = False
                  ) -> tuple[int, list[tuple[str, list[str]]]]:
    """(files compared, [(relative path, differences)] for every file that differs)."""
    rel = lambda root: {p.relative_to(root).as_posix() for p in root.rglob("*")  # noqa: E731
                        if p.suffix in (".nc", ".csv") and p.is_file()
                        and "archive" not in p.relative_to(root).parts}
    files = sorted(rel(a) | rel(b))
    bad = []
    for name in files:
        pa, pb = a / name, b / name
        if not pa.exists() or not pb.exists():
            bad.append((name, [f"only in {'A' if pa.exists() else 'B'}"]))
            continue
        if name.endswith(".csv"):
            if pa.read_bytes() != pb.read_bytes():
                la, lb = pa.read_text().splitlines(), pb.read_text().splitlines()
                diff = [f"line {i + 1}: {x!r} vs {y!r}" for i, (x, y) in enumerate(zip(la, lb))
                        if x != y][:3]
                bad.append((name, diff or [f"{len(la)} vs {len(lb)} lines"]))
            continue
        d = compare_decoded(pa, pb) if decoded else compare_netcdf(pa, pb)
        if d:
            bad.append((name, d))
    return len(files), bad


def _family(label: str) -> str:
    """periodic (every ``period_n``), quasi_periodic, chaotic, undetermined, diverged."""
    return "periodic" if label.startswith("period_") else label


def regime_changes(a: Path, b: Path) -> list[dict]:
    """Per bifurcation dataset both trees hold: its values, the values whose regime label
    differs, those of them where both runs' indicators agree, and the changes by kind
    (unordered pairs of label families, counted)."""
    rows = []
    for pa in sorted((a / "datasets").glob("bifurcation_*.nc")):
        pb = b / "datasets" / pa.name
        if not pb.exists():
            continue
        with xr.open_dataset(pa) as x, xr.open_dataset(pb) as y:
            if x.regime.shape != y.regime.shape:
                raise ValueError(f"{pa.name}: regime grids differ, {x.regime.shape} vs "
                                 f"{y.regime.shape} (compare runs of the same config)")
            names = dict(zip(np.atleast_1d(x.regime.attrs["flag_values"]).tolist(),
                             x.regime.attrs["flag_meanings"].split()))
            ra, rb = x.regime.values.ravel(), y.regime.values.ravel()
            agree = (x.indicators_agree.values.astype(bool)
                     & y.indicators_agree.values.astype(bool)).ravel()
        diff = ra != rb
        kinds = Counter(" <-> ".join(sorted([_family(names[u]), _family(names[v])]))
                        for u, v in zip(ra[diff].tolist(), rb[diff].tolist()))
        rows.append({"sweep": pa.stem[len("bifurcation_"):], "values": ra.size,
                     "differ": int(diff.sum()), "differ_agreeing": int((diff & agree).sum()),
                     "changes": kinds})
    return rows


def _print_regimes(a: Path, b: Path) -> int:
    try:
        rows = regime_changes(a, b)
    except ValueError as err:
        print(f"compare_datasets: error: {err}", file=sys.stderr)
        return 2
    if not rows:
        print(f"compare_datasets: error: no datasets/bifurcation_*.nc in both {a} and {b}",
              file=sys.stderr)
        return 2
    total = Counter()
    for r in rows:
        print(f"REGIMES  {r['sweep']}: {r['differ']} of {r['values']} values change label "
              f"({r['differ_agreeing']} where both runs' indicators agree)")
        total.update(r["changes"])
    n, d = sum(r["values"] for r in rows), sum(r["differ"] for r in rows)
    print(f"{'SAME LABELS' if not d else 'LABELS DIFFER'}: {d} of {n} values "
          f"({100 * d / n:.2f} %) in {len(rows)} sweeps change label, "
          f"{sum(r['differ_agreeing'] for r in rows)} of them where both runs' indicators "
          f"agree" + (": " + ", ".join(f"{k} {v}" for k, v in total.most_common())
              if d else ""))
    return 0 if not d else 1


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a", type=Path, help="result tree A, e.g. results/test")
    ap.add_argument("b", type=Path, help="result tree B")
    ap.add_argument("--decoded", action="store_true",
                    help="compare values across dataset layouts (see the module docstring)")
    ap.add_argument("--regimes", action="store_true",
                    help="compare the bifurcation datasets' regime labels instead of bits")
    args = ap.parse_args(argv)
    for p in (args.a, args.b):
        if not p.is_dir():
            print(f"compare_datasets: error: {p}: no such directory", file=sys.stderr)
            return 2
    if args.regimes:
        return _print_regimes(args.a, args.b)
    n, bad = compare_trees(args.a, args.b, args.decoded)
    data_bad, attrs_only = 0, {}
    for name, diffs in bad:
        data = [d for d in diffs if not d.startswith(GLOBAL) and not d.endswith("(not compared)")]
        for d in diffs:
            if d.endswith("(not compared)"):
                print(f"ONE SIDE ONLY {name}: {d}")
        if data:
            data_bad += 1
            print(f"DATA DIFFERS  {name}")
            for d in data:
                print(f"              {d}")
        for d in diffs:
            if d.startswith(GLOBAL):
                key = d[len(GLOBAL):]
                attrs_only.setdefault(key, []).append(name)
    for key, names in sorted(attrs_only.items()):
        print(f"global attributes {key}: differ in {len(names)} file(s), e.g. {names[0]}")
    only = sum(1 for _, d in bad if d and d[0].startswith("only in"))
    verdict = "SAME DATA" if not data_bad else "DATA DIFFER"
    if args.decoded:
        print(f"{verdict}: {n - data_bad} of {n} files (.nc and .csv) have identical values in "
              f"every variable and coordinate both hold (attributes not compared); "
              f"{only} file(s) exist in one tree only")
    else:
        print(f"{verdict}: {n - data_bad} of {n} files (.nc and .csv) have identical bits in "
              f"every variable, coordinate and their attributes; {n - len(bad)} are identical "
              f"in every global attribute too (run provenance: "
              f"{', '.join(sorted(RUN_ATTRS & {'git_commit', 'command', 'package_versions_json', 'geardyn_version'}))} "
              f"excluded); {only} file(s) exist in one tree only")
    return 0 if not data_bad else 1


if __name__ == "__main__":
    sys.exit(main())
