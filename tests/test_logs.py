"""geardyn.logs.log_to: what a stage log holds, and how a deliberate error ends a job."""

from __future__ import annotations

import logging

import pytest

from geardyn.errors import DatasetError
from geardyn.logs import log_to


def test_a_stage_log_says_when_it_started_and_how_long_it_took(tmp_path):
    path = tmp_path / "logs" / "stage.log"
    with log_to(path) as log:
        log.info("working")
    text = path.read_text()
    assert text.index(": started") < text.index("working") < text.index("finished in")


def test_a_geardyn_error_ends_the_stage_with_one_line_and_no_traceback(tmp_path):
    path = tmp_path / "stage.log"
    message = ("dataset up.nc is not a readable NetCDF dataset (HDF error); it is truncated or "
               "corrupt: delete it and run the same command again")
    with pytest.raises(SystemExit) as info:
        with log_to(path):
            raise DatasetError(message)
    # SystemExit(str): the interpreter prints it on stderr and exits with status 1
    assert isinstance(info.value.code, str) and "\n" not in info.value.code
    assert info.value.code.endswith(f"error: {message}")
    text = path.read_text()
    assert message in text and "Traceback" not in text


def test_an_unexpected_error_keeps_its_traceback(tmp_path):
    path = tmp_path / "stage.log"
    with pytest.raises(ZeroDivisionError):
        with log_to(path):
            1 / 0  # noqa: B018
    assert "Traceback" in path.read_text()


def test_font_subsetting_chatter_stays_out_of_the_log(tmp_path):
    path = tmp_path / "fig.log"
    with log_to(path):
        logging.getLogger("fontTools.subset").info("Glyph names: ['A', 'B']")
        logging.getLogger("fontTools.ttLib").warning("'created' timestamp seems very low")
        logging.getLogger("geardyn.plotting").info("panel a drawn")
    text = path.read_text()
    assert "fontTools" not in text and "panel a drawn" in text
