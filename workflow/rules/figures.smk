# Bifurcation figures (Figs. 9, 11, 13) and panel figures (Figs. 10, 12, 14).
# Helpers (FIGURE_NAMES, figure_members, figure_files): common.smk.
from geardyn.plotting.labels import scalars_label

for _fig in ("fig09", "fig11", "fig13"):
    _names = figure_members(SWEEPS, _fig)
    if not _names:
        continue

    rule:
        name:
            _fig
        message:
            f"{_fig.capitalize()}: bifurcation diagrams"
        input:
            sweeps=[f"{OUT}/datasets/bifurcation_{n}.nc" for n in _names],
            # the continued orbits and bifurcation points drawn on top (docs/continuation.md)
            continuations=[stage_output("continuation_sweep", "continuation").format(sweep=n)
                           for n in _names],
        output:
            **figure_files(_fig),
        params:
            panels=[SWEEPS[n]["panel"] for n in _names],
            # for the caption (workflow/report/<fig>.rst): each panel's fixed values
            titles=[scalars_label(SWEEPS[n]["set"], skip=SWEEPS[n]["parameter"]) for n in _names],
            figures=section("figures")["figures"],
            code=code_digest("geardyn.plotting.bifurcation"),
        log:
            log_path(_fig),
        benchmark:
            bench_path(_fig),
        priority: PRIORITY_PRODUCT
        threads: 1
        resources:
            mem_mb=1500,
            runtime=10,
        script:
            "../scripts/fig_bifurcation.py"

    register_target(_fig, [f"{OUT}/figures/{_fig}_{FIGURE_NAMES[_fig]}.{e}" for e in ("pdf", "png")])


for _fig in ("fig10", "fig12", "fig14"):
    _names = figure_members(CASES, _fig)
    if not _names:
        continue

    rule:
        name:
            _fig
        message:
            f"{_fig.capitalize()}: phase portraits, Poincaré maps, time histories, spectra"
        input:
            [f"{OUT}/datasets/trajectory_{n}.nc" for n in _names],
        output:
            **figure_files(_fig),
        params:
            panels=[CASES[n]["panel"] for n in _names],
            titles=[scalars_label(CASES[n]["set"]) for n in _names],
            figures=section("figures")["figures"],
            code=code_digest("geardyn.plotting.panels"),
        log:
            log_path(_fig),
        benchmark:
            bench_path(_fig),
        priority: PRIORITY_PRODUCT
        threads: 1
        resources:
            mem_mb=1500,
            runtime=10,
        script:
            "../scripts/fig_panels.py"

    register_target(_fig, [f"{OUT}/figures/{_fig}_{FIGURE_NAMES[_fig]}.{e}" for e in ("pdf", "png")])
