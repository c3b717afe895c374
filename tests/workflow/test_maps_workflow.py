"""The `maps` target on config/test.yaml in the session's repository copy (run `maps`,
independent of the reference run): the map dataset and figure, `maps` not in `all`, and
the map in the HTML report with its caption (~30 s on two shared cores)."""

from __future__ import annotations

import base64
import json
import re

import pytest

from geardyn.io import read_dataset

pytestmark = pytest.mark.workflow
RUN = "maps"


@pytest.fixture(scope="module")
def maps_run(workflow_repo, snakemake_run, study):
    snakemake_run(workflow_repo, "maps", run=RUN, cores=2)
    return workflow_repo / "results" / RUN


def test_maps_target_writes_every_map_and_figure(maps_run, study):
    for name, spec in study.config["maps"].items():
        ds = read_dataset(maps_run / "datasets" / f"map_{name}.nc")
        inner, outer = spec["inner"]["parameter"], spec["outer"]["parameter"]
        assert ds["regime"].dims == ("direction", outer, inner)
        assert ds.sizes[outer] == spec["outer"]["points"] and ds.sizes[inner] == spec["inner"]["points"]
        assert json.loads(ds.attrs["config_json"])["maps"][name] == spec
        for ext in ("pdf", "png"):
            assert (maps_run / "figures" / f"map_{name}.{ext}").stat().st_size > 0


def test_maps_are_not_part_of_all(workflow_repo, snakemake_run, study):
    out = snakemake_run(workflow_repo, "all", "-n", run="maps_dry", cores=1).stdout
    assert "map_tile" not in out and "assemble_map" not in out


def test_the_first_map_is_in_the_report_with_its_caption(workflow_repo, snakemake_run, maps_run, study):
    path = maps_run / "report.html"
    snakemake_run(workflow_repo, "maps", "--report", str(path.relative_to(workflow_repo)), run=RUN)
    text = path.read_text(encoding="utf-8")
    results = json.loads(re.search(r"var results = (\{.*?\});\s*</script>", text, re.S).group(1))
    name = next(iter(study.config["maps"]))
    key = f"results/{RUN}/figures/map_{name}.png"
    assert key in results, sorted(results)
    entry = results[key]
    head, _, payload = entry["data_uri"].partition(";base64,")
    assert base64.b64decode(payload) == (maps_run / "figures" / f"map_{name}.png").read_bytes()
    caption = entry["caption"]
    assert name in caption and "up and down" in caption and "fig09b" in caption
