# Helpers shared by every stage: output paths, config subtrees, code digests, targets.
from pathlib import Path

import geardyn
from geardyn.config import subtree
from geardyn.stage import all_stages, module_digest

RUN = config["run"]
# The conda environment of every rule (used with --software-deployment-method conda).
CONDA_ENV = "../../envs/environment.yaml"
OUT = f"results/{RUN}"
_LOCAL = Path(workflow.basedir) / "src" / "geardyn"
# Digest the package source that ships with this workflow (else the installed one).
PACKAGE_DIR = _LOCAL if _LOCAL.is_dir() else Path(geardyn.__file__).resolve().parent

# Target name -> list of files; each stage registers its products here, `all` collects them.
TARGETS = {}


def register_target(name, files):
    TARGETS.setdefault(name, []).extend(files)


def all_targets(wildcards):
    return sorted({f for files in TARGETS.values() for f in files})


def section(*keys):
    """Plain-builtin copy of the named config sections (a rule's narrow params)."""
    return subtree(config, *keys)


# ---- stages: params, code digests and inputs from their declarations (geardyn.stage) ----
STAGES = {s.name: s for s in all_stages()}
# output name -> path template under OUT, for inputs named after another stage's output
STAGE_OUTPUTS = {k: o.path for s in STAGES.values() for k, o in s.outputs.items()}


def stage_config(name):
    """A rule's ``params.config``: the stage's config slice (per wildcards if it selects)."""
    stage = STAGES[name]
    if stage.select is None:
        return stage.config(config)
    return lambda wildcards: stage.config(config, **dict(wildcards.items()))


def stage_code(name):
    """Digest of the source in the import closure of the stage's modules."""
    return STAGES[name].code_digest(PACKAGE_DIR)


def stage_output(name, output):
    return f"{OUT}/{STAGES[name].outputs[output].path}"


def stage_inputs(name):
    """Input function: the upstream datasets the stage declares for this config."""
    def inputs(wildcards):
        fields = dict(wildcards.items())
        return {n: f"{OUT}/{STAGE_OUTPUTS[n].format(**fields)}"
                for n in STAGES[name].inputs(config) if n in STAGE_OUTPUTS}

    return inputs


def code_digest(*modules):
    """Digest of the import closure of geardyn modules, for the figure rules (not stages)."""
    return module_digest(*modules, package_dir=PACKAGE_DIR)


def log_path(name):
    return f"{OUT}/logs/{name}.log"


def bench_path(name):
    return f"{OUT}/benchmarks/{name}.tsv"


# ---- dynamics ---------------------------------------------------------------------
SWEEPS = config["sweeps"]
CASES = config["cases"]


def chunk_files(name, kind="chunk"):
    """Per-chunk files of a sweep: integrations (``chunk``) or their ``indicators``."""
    return [f"{OUT}/{STAGE_OUTPUTS[kind].format(sweep=name, chunk=f'{k:03d}')}"
            for k in range(SWEEPS[name]["chunks"])]


# ---- figures ----------------------------------------------------------------------
FIGURE_NAMES = {"fig09": "speed", "fig11": "backlash", "fig13": "friction",
                "fig10": "speed_panels", "fig12": "backlash_panels", "fig14": "friction_panels"}


def figure_members(items, figure):
    """Names of sweeps/cases of one figure, ordered by panel letter."""
    return sorted((n for n, s in items.items() if s["figure"] == figure),
                  key=lambda n: items[n]["panel"])


def figure_files(fig):
    stem = f"{OUT}/figures/{fig}_{FIGURE_NAMES[fig]}"
    return {"pdf": f"{stem}.pdf",
            "png": report(f"{stem}.png", caption=f"../report/{fig}.rst", category="Figures")}


# ---- archive ----------------------------------------------------------------------
def archive_datasets():
    """The dataset paths of this config that the workflow can produce (stage outputs
    under intermediate/ and datasets/, one per sweep or case where templated)."""
    names = []
    for path in STAGE_OUTPUTS.values():
        if not path.startswith(("intermediate/", "datasets/")):
            continue
        if "{sweep}" in path:
            names += [path.format(sweep=s) for s in SWEEPS]
        elif "{case}" in path:
            names += [path.format(case=c) for c in CASES]
        else:
            names.append(path)
    paths = [f"{OUT}/{n}" for n in names]
    return [p for p in paths
            if any(r.name != "archive" and r.is_producer(p) for r in workflow.rules)]


def archive_files(wildcards):
    return sorted(set(all_targets(wildcards)) | set(archive_datasets()))


