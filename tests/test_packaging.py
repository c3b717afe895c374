"""Packaging facts that must agree with one another: licence, citation, extras, pins."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]


def _pins() -> dict[str, str]:
    lines = (REPO / "envs" / "requirements.txt").read_text().splitlines()
    return dict(line.lower().split("==") for line in lines if "==" in line)


def test_license_file_is_the_mit_license_pyproject_declares():
    assert PYPROJECT["license"] == "MIT"
    assert (REPO / "LICENSE").read_text().startswith("MIT License\n")


def test_citation_describes_this_version_and_cites_the_reproduced_article():
    cff = yaml.safe_load((REPO / "CITATION.cff").read_text())
    assert cff["cff-version"] == "1.2.0" and cff["type"] == "software"
    assert cff["version"] == PYPROJECT["version"] and cff["license"] == PYPROJECT["license"]
    assert cff["authors"] and cff["message"] and cff["title"]
    (article,) = cff["references"]
    # the DOI the README and every dataset's `references` attribute give
    assert article["type"] == "article" and article["doi"] == "10.1177/1687814020937500"


def test_workflow_extra_has_the_slurm_plugin_and_the_pins_satisfy_the_extras():
    pins = _pins()
    extra = PYPROJECT["optional-dependencies"]["workflow"]
    names = {re.split(r"[<>=!~ ]", req)[0].lower() for req in extra}
    assert {"snakemake", "snakemake-executor-plugin-slurm"} <= names
    assert names <= set(pins), names - set(pins)


def test_pip_is_the_one_software_route():
    # no conda environment file and no rule pointing at one (docs: README, Development)
    assert not (REPO / "envs" / "environment.yaml").exists()
    for smk in sorted((REPO / "workflow" / "rules").glob("*.smk")):
        assert not re.search(r"^\s*(conda|container):", smk.read_text(), re.M), smk.name
