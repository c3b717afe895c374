"""The API reference (docs/api, Sphinx autodoc of geardyn.api) builds with no warning and
documents every public function."""

import subprocess
import sys
from pathlib import Path

import geardyn
from geardyn import api

REPO = Path(__file__).resolve().parents[2]


def test_the_api_reference_builds_without_warnings(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b",
                           "html", str(REPO / "docs" / "api"), str(tmp_path)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    page = (tmp_path / "index.html").read_text(encoding="utf-8")
    for name in api.__all__:
        assert f'id="geardyn.api.{name}"' in page, name


def test_the_package_exports_exactly_the_api():
    assert sorted(geardyn._API) == sorted(api.__all__)
