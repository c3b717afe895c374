# Helpers shared by every stage: output paths, config subtrees, code digests, targets.
import hashlib
import json
from pathlib import Path

import geardyn
from geardyn.config import subtree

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


def code_digest(*modules):
    """SHA-256 of the geardyn source files a rule depends on (module or package paths
    relative to src/geardyn), so editing that code, and only that code, reruns the rule."""
    h = hashlib.sha256()
    for m in modules:
        p = PACKAGE_DIR / m
        files = sorted(p.rglob("*.py")) if p.is_dir() else [p]
        for f in files:
            h.update(str(f.relative_to(PACKAGE_DIR)).encode())
            h.update(f.read_bytes())
    return h.hexdigest()[:16]


def log_path(name):
    return f"{OUT}/logs/{name}.log"


def bench_path(name):
    return f"{OUT}/benchmarks/{name}.tsv"


# ---- dynamics ---------------------------------------------------------------------
SWEEPS = config["sweeps"]
CASES = config["cases"]
# the EHL interpolation is part of the integration only with friction.model ehl
DYNAMICS_MODULES = ("dynamics", "geometry.py", "io.py", "backlash.py",
                    *(["friction/table.py"] if config["friction"]["model"] == "ehl" else []))
DYNAMICS_CODE = code_digest(*DYNAMICS_MODULES)
# an analysis continues integrations, plus the modules that compute the indicators (not
# the tables or the paper statements)
ANALYSIS_CODE = code_digest(*DYNAMICS_MODULES,
                            *(f"analysis/{m}.py" for m in ("indicators", "periodicity",
                                                           "regimes", "zero_one")))


def model_params():
    """The config an integration depends on, and nothing else (narrow reruns)."""
    p = section("gear", "material", "operating", "dynamics", "solver")
    b = config["backlash"]
    p["backlash"] = dict(b) if b["model"] != "constant" else {
        "model": b["model"], "half_backlash": b["half_backlash"]}
    f = config["friction"]
    p["friction"] = {"model": f["model"], "coefficient": f["coefficient"]}
    return p


def dynamics_inputs(wildcards):
    """Upstream stage datasets the integration reads (only when the config uses them)."""
    inputs = {}
    if config["dynamics"]["mesh_stiffness"]["source"] != "rectangular" or config["dynamics"][
        "load_sharing"
    ] == "ltca":
        inputs["mesh_stiffness"] = f"{OUT}/intermediate/mesh_stiffness.nc"
    if config["friction"]["model"] == "ehl":
        inputs["friction_table"] = f"{OUT}/intermediate/friction_table.nc"
    return inputs


def chunk_files(name, kind="chunk"):
    """Per-chunk files of a sweep: integrations (``chunk``) or their ``indicators``."""
    return [f"{OUT}/sweeps/{name}/{kind}{k:03d}.nc" for k in range(SWEEPS[name]["chunks"])]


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
}


def report_item(path, name):
    """``path`` as the report entry ``name`` of REPORT_ITEMS: caption, category, labels."""
    category, item, content = REPORT_ITEMS[name]
    return report(path, caption=f"../report/{name}.rst", category=category,
                  labels={"paper": item, "content": content})


# ---- archive ----------------------------------------------------------------------
def archive_datasets():
    """The conventional dataset paths of this config that some rule can produce."""
    names = [f"intermediate/{n}.nc" for n in ("mesh_stiffness", "friction_table", "fractal_backlash")]
    names += [f"datasets/bifurcation_{s}.nc" for s in config.get("sweeps", {})]
    names += [f"datasets/trajectory_{c}.nc" for c in config.get("cases", {})]
    paths = [f"{OUT}/{n}" for n in names]
    return [p for p in paths
            if any(r.name != "archive" and r.is_producer(p) for r in workflow.rules)]


def archive_files(wildcards):
    return sorted(set(all_targets(wildcards)) | set(archive_datasets()))


