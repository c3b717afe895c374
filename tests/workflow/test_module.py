"""The workflow as a Snakemake module: a host workflow that `use rule * from geardyn`
passes the study as the module's `config:` (its own keys beside it are ignored) and gets
the same products as a standalone run of that study."""

import subprocess
import sys
from pathlib import Path

import yaml

BIN = Path(sys.executable).parent


def test_a_host_workflow_runs_geardyn_as_a_module(reference_run, workflow_repo, repo_env,
                                                  tmp_path):
    study = yaml.safe_load((workflow_repo / "config" / "test.yaml").read_text())
    host_config = {"host_threshold": 3,   # the host's own key, not geardyn's
                   "geardyn": {**study, "run": "hosted", "host_only_key": "ignored"}}
    (tmp_path / "host.yaml").write_text(yaml.safe_dump(host_config))
    (tmp_path / "Snakefile").write_text(f'''configfile: "host.yaml"

module geardyn:
    snakefile: "{workflow_repo / "Snakefile"}"
    config: config["geardyn"]

use rule * from geardyn as geardyn_*

rule host_all:
    input:
        rules.geardyn_table1.output,
        rules.geardyn_friction_table.output,
    default_target: True
''')
    proc = subprocess.run([str(BIN / "snakemake"), "--cores", "2"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=900,
                          env=repo_env(workflow_repo))
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    hosted = tmp_path / "results" / "hosted"
    for name in ("tables/table1_mean_backlash.csv",):
        assert (hosted / name).read_bytes() == (reference_run / name).read_bytes(), name
    from geardyn.io import read_dataset

    a = read_dataset(hosted / "intermediate" / "friction_table.nc")
    b = read_dataset(reference_run / "intermediate" / "friction_table.nc")
    assert a.equals(b)


def test_a_bad_module_config_is_one_line_naming_the_key(workflow_repo, repo_env, tmp_path):
    (tmp_path / "Snakefile").write_text(f'''module geardyn:
    snakefile: "{workflow_repo / "Snakefile"}"
    config: {{"run": "hosted", "solver": {{"steps_per_period": -1}}}}

use rule * from geardyn as geardyn_*
''')
    proc = subprocess.run([str(BIN / "snakemake"), "-n", "--cores", "1"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=300,
                          env=repo_env(workflow_repo))
    assert proc.returncode != 0 and "solver.steps_per_period" in proc.stderr
    assert "Traceback" not in proc.stderr
