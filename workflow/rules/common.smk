# Helpers shared by every stage: output paths, config subtrees, code digests, targets.
from pathlib import Path

import geardyn
from geardyn.schema import canonical, declared_order, subtree
from geardyn.stage import all_stages, module_digest

RUN = config["run"]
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
    """The named config sections in canonical form (a rule's narrow params: keys sorted)."""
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
    """The stage's code digest: its entry module's import closure (geardyn.stage)."""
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


# Scheduling (Snakemake starts the ready jobs of highest priority first, ties going to the
# larger input files): the two-thread friction table while both cores are still free (else
# it waits for the last integration), every product (figure, table) as soon as its inputs
# exist; then the sweep integrations, then the chunk analyses, whose ties start the largest
# chunk file first: chaotic records compress worst and need the longest record extension,
# so the longest jobs start early and the short ones (trajectories, continuation) fill the end.
PRIORITY_FIRST = 20
PRIORITY_PRODUCT = 10
PRIORITY_SWEEP = 2
PRIORITY_ANALYSIS = 1


def log_path(name):
    return f"{OUT}/logs/{name}.log"


def bench_path(name):
    return f"{OUT}/benchmarks/{name}.tsv"


# ---- dynamics ---------------------------------------------------------------------
# in sorted order, as in the canonical params: a product never depends on how the file orders them
SWEEPS = dict(sorted(config["sweeps"].items()))
CASES = dict(sorted(config["cases"].items()))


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
    return {"pdf": f"{stem}.pdf", "png": report_item(f"{stem}.png", fig)}


# ---- report -----------------------------------------------------------------------
# Entries of report.html: name -> (category, paper item, what it shows; the app sorts
# entries as text, hence "Fig. 03"); the caption of
# each is the Jinja template workflow/report/<name>.rst (it reads snakemake.config).
REPORT_ITEMS = {
    "fig03": ("Figures", "Fig. 03", "fractal backlash per fractal dimension D"),
    "fig06": ("Figures", "Fig. 06", "friction coefficient against slide-to-roll ratio"),
    "fig08": ("Figures", "Fig. 08", "time-varying mesh stiffness"),
    "fig09": ("Figures", "Fig. 09", "bifurcation diagrams against the speed"),
    "fig10": ("Figures", "Fig. 10", "response panels at several speeds"),
    "fig11": ("Figures", "Fig. 11", "bifurcation diagrams against the backlash"),
    "fig12": ("Figures", "Fig. 12", "response panels at several backlashes"),
    "fig13": ("Figures", "Fig. 13", "bifurcation diagrams against the friction coefficient"),
    "fig14": ("Figures", "Fig. 14", "response panels at several friction coefficients"),
    "table1": ("Tables", "Table 1", "mean half backlash per fractal dimension D"),
    "regimes": ("Tables", "Figs. 09, 11, 13", "regime intervals per sweep and direction"),
    "regimes_vs_paper": ("Tables", "Figs. 09, 11, 13", "the paper's regime statements beside ours"),
    "indicator_disagreements": ("Tables", "Figs. 09, 11, 13",
                                "values whose regime indicators disagree"),
    "paper_accounting": ("Tables", "Figs. 08-14, Table 1",
                         "every number of the paper: default, fits, reach, verdict"),
    "paper_accounting_figure": ("Figures", "Figs. 08-14, Table 1",
                                "every number of the paper against what the model reaches"),
}


def report_item(path, name):
    """``path`` as the report entry ``name`` of REPORT_ITEMS: caption, category, labels."""
    category, item, content = REPORT_ITEMS[name]
    return report(path, caption=f"../report/{name}.rst", category=category,
                  labels={"paper": item, "content": content})


# ---- archive ----------------------------------------------------------------------
def archive_datasets():
    """The dataset paths of this config that the workflow can produce (stage outputs
    under intermediate/ and datasets/, one per sweep or case where templated; the list
    `geardyn archive` checks a run directory against: geardyn.archive.stage)."""
    from geardyn.archive.stage import archive_datasets as datasets

    paths = [f"{OUT}/{n}" for n in datasets(config)]
    return [p for p in paths
            if any(r.name != "archive" and r.is_producer(p) for r in workflow.rules)]


def archive_files(wildcards):
    return sorted(set(all_targets(wildcards)) | set(archive_datasets()))


