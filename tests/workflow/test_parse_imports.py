"""The Snakefile's parse loads no kernel or dataset library: every stage declaration and
every module a rule file imports at parse time stays free of numba, xarray and scipy
(together ~1 CPU-s of each `snakemake` start; benchmarks/RESULTS.md, "Job path")."""
import os
import subprocess
import sys
from pathlib import Path

import geardyn

# what the Snakefile and workflow/rules/*.smk import, and what their parse-time checks call
PARSE = """
import sys
from geardyn.config import workflow_config
from geardyn.schema import canonical, subtree
from geardyn.stage import all_stages, module_digest
from geardyn.calibration.space import check_space
from geardyn.calibration.stage import point_name
from geardyn.plotting.labels import scalars_label
from geardyn.maps.grid import sweeps_in_plane, tiles
import geardyn.model_variants.study  # model_variants.smk validates every variant
from geardyn.accounting.friction_gain import gain_name, gain_slice  # accounting.smk checks a gain
from pathlib import Path
import geardyn
from geardyn.config import load_config
gain_slice(load_config(Path(geardyn.__file__).parents[2] / "config" / "test.yaml"), 1.0)
for stage in all_stages():
    stage.code_digest()
print(" ".join(m for m in ("numba", "xarray", "scipy", "matplotlib") if m in sys.modules))
"""


def _printed(script: str) -> str:
    """What ``script`` prints in a fresh interpreter importing the geardyn under test."""
    src = str(Path(geardyn.__file__).resolve().parents[1])
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(
        filter(None, [src, os.environ.get("PYTHONPATH")]))}
    return subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          check=True, env=env).stdout.strip()


def test_the_parse_imports_no_kernel_or_dataset_library():
    out = _printed(PARSE)
    assert out == "", f"imported at parse time: {out}"


# what the jobs that integrate nothing import: assembly of sweeps and maps, tables,
# figures, the archive (their entry modules, and the helpers they call)
NON_INTEGRATING_JOBS = """
import sys
from geardyn.analysis.labelled import run_assemble_sweep, labelled
from geardyn.analysis.tables import run_regimes
from geardyn.continuation.tables import run_bifurcation_points
from geardyn.maps.assemble import run_assemble_map
from geardyn.archive.bundle import run_archive
from geardyn.model_variants.table import run_model_variants_table
from geardyn.calibration.report import run_report
from geardyn.accounting.table import run_paper_accounting
from geardyn.accounting.gain_table import run_friction_gain_table
from geardyn.dynamics.slices import LABELS, solver_settings
from geardyn.dynamics.sweep import assemble, by_parameter
from geardyn.analysis.record_extension import with_indicators
import geardyn.plotting.bifurcation, geardyn.plotting.panels, geardyn.plotting.maps
import geardyn.plotting.model_variants, geardyn.plotting.calibration, geardyn.plotting.accounting
solver_settings({"solver": {"steps_per_period": 256}})
print("numba" if "numba" in sys.modules else "")
"""


def test_jobs_that_integrate_nothing_load_no_numba():
    """Assembling, tabulating, plotting and archiving never load the compiler (~1 CPU-s of
    each such job's start-up; benchmarks/RESULTS.md, "Job path")."""
    assert _printed(NON_INTEGRATING_JOBS) == "", "a job that integrates nothing imports numba"
