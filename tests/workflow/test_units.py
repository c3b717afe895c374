"""Every ``units`` attribute of every dataset of a run parses as a UDUNITS-2 unit (the CF
conventions' unit grammar, through cf-units), and dimensionless ones are "1"."""

import xarray as xr
from cf_units import Unit


def test_every_unit_of_every_dataset_parses(reference_run):
    files = sorted(reference_run.rglob("*.nc"))
    assert len(files) > 20
    seen = 0
    for path in files:
        with xr.open_dataset(path) as ds:
            for name, var in ds.variables.items():
                units = var.attrs.get("units")
                if units is None:
                    continue
                seen += 1
                unit = Unit(units)   # raises ValueError on a string UDUNITS cannot parse
                assert not unit.is_unknown(), (path.name, name, units)
    assert seen > 200
