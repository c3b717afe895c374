"""Figures and the Snakemake report of config/test.yaml.

All checks use the session's reference run (``reference_run`` in conftest.py: ``snakemake
all archive`` of config/test.yaml in a temporary repository copy); beyond it, this module
costs one forced rerun of the nine figure rules (30-55 s on two shared cores), one
``snakemake --report`` (~3 s) and one headless-Chromium session (~3 s).

* every paper figure exists as PDF and PNG; the PNG says 300 dpi in its pHYs chunk; PDF
  and PNG have the same size;
* no PNG is blank (grey-level variance bound), every bifurcation panel shows the down
  sweep in its own colour and every response-panel row shows red Poincaré points;
* a forced rerun of the figure rules writes identical bytes (fixed metadata);
* ``snakemake --report`` builds, embeds each PNG byte for byte with a caption citing the
  paper and, opened in headless Chromium and navigated like a
  reader (menu "Figures", the eye button of each row), decodes every figure image at
  the PNG's pixel size, with its caption.
"""

from __future__ import annotations

import base64
import hashlib
import json
import re
import struct
from pathlib import Path

import numpy as np
import pytest
from support.browser import HeadlessChromium, chromium

pytestmark = pytest.mark.workflow

REPO = Path(__file__).resolve().parents[2]

# Paper figure -> file stem under results/{run}/figures/ (workflow/rules/*.smk); the rule
# and the target have the figure's name.
FIGURES = {
    "fig03": "fig03_fractal_backlash",
    "fig06": "fig06_friction",
    "fig08": "fig08_mesh_stiffness",
    "fig09": "fig09_speed",
    "fig10": "fig10_speed_panels",
    "fig11": "fig11_backlash",
    "fig12": "fig12_backlash_panels",
    "fig13": "fig13_friction",
    "fig14": "fig14_friction_panels",
}
BIFURCATION = ("fig09", "fig11", "fig13")  # three stacked panels (a)-(c)
PANELS = ("fig10", "fig12", "fig14")        # one row per case

DPI = 300  # figures.dpi default (src/geardyn/schemas/figures.schema.yaml), config/test.yaml keeps it
# Grey levels in [0, 1]: a blank (uniform) page has variance 0; one line of 8 pt text on a
# 7 x 7.5 in page at 300 dpi measures 1.1e-3.  The figures of the test run measure
# 0.015-0.047 (an empty 3-axes frame with labels 0.012), so 5e-3 is well below any real
# figure and well above a blank or nearly blank one.  Empty *data* is caught by the colour
# checks below (down-sweep points, Poincaré points), not by the variance.
MIN_VARIANCE = 5.0e-3
# matplotlib's tab:orange (down sweep, plotting/bifurcation.py) and pure red (Poincaré
# points, figures.poincare_color); a pixel "has" the colour within 40/255 per channel.
ORANGE, RED, COLOR_TOL = (255, 127, 14), (255, 0, 0), 40
MIN_COLORED_PIXELS = 20  # a few markers of 2-3 px diameter at 300 dpi


def _png_chunks(path: Path) -> dict[bytes, bytes]:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path.name}: not a PNG"
    chunks, pos = {}, 8
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        chunks.setdefault(kind, data[pos + 8:pos + 8 + length])
        pos += 12 + length
    return chunks


def _rgb(path: Path) -> np.ndarray:
    from PIL import Image  # pillow comes with matplotlib

    with Image.open(path) as im:
        return np.asarray(im.convert("RGB"), dtype=np.int16)


def _count_color(rgb: np.ndarray, color: tuple[int, int, int]) -> int:
    return int((np.abs(rgb - np.array(color)).max(axis=-1) <= COLOR_TOL).sum())


def _figure_paths(run_dir: Path) -> list[Path]:
    return [run_dir / "figures" / f"{stem}.{ext}" for stem in FIGURES.values() for ext in ("pdf", "png")]


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


# --------------------------------------------------------------------------- figure files


def test_every_figure_exists_as_pdf_and_png_at_300_dpi(reference_run):
    missing = [str(p.relative_to(reference_run)) for p in _figure_paths(reference_run) if not p.is_file()]
    assert not missing, f"figures missing after `snakemake all`: {missing}"
    for fig, stem in FIGURES.items():
        pdf, png = reference_run / "figures" / f"{stem}.pdf", reference_run / "figures" / f"{stem}.png"
        raw = pdf.read_bytes()
        assert raw.startswith(b"%PDF-") and raw.rstrip().endswith(b"%%EOF"), f"{pdf.name}: not a complete PDF"
        # pHYs: pixels per metre, unit 1 = metre; 300 dpi = 300 / 0.0254 m = 11811 px/m
        # (PNG spec §11.3.5.3; matplotlib writes round(dpi / 0.0254)).
        chunks = _png_chunks(png)
        assert b"pHYs" in chunks, f"{png.name}: no pHYs chunk (resolution unknown)"
        ppm_x, ppm_y, unit = struct.unpack(">IIB", chunks[b"pHYs"])
        assert unit == 1 and ppm_x == ppm_y == round(DPI / 0.0254), (
            f"{png.name}: pHYs {ppm_x} x {ppm_y} px/unit (unit {unit}), expected "
            f"{round(DPI / 0.0254)} px/m = {DPI} dpi")
        # Same figure in both formats: PDF MediaBox (pt) = PNG pixels / dpi * 72 within 1 %
        # (the tight bounding box is measured by each backend's own text metrics).
        width_px, height_px = struct.unpack(">II", chunks[b"IHDR"][:8])
        box = re.search(rb"/MediaBox\s*\[\s*0\s+0\s+([\d.]+)\s+([\d.]+)\s*\]", raw)
        assert box, f"{pdf.name}: no MediaBox"
        w_pt, h_pt = float(box.group(1)), float(box.group(2))
        assert w_pt == pytest.approx(width_px / DPI * 72, rel=0.01), f"{fig}: PDF width {w_pt} pt"
        assert h_pt == pytest.approx(height_px / DPI * 72, rel=0.01), f"{fig}: PDF height {h_pt} pt"


def test_no_figure_is_blank(reference_run):
    for fig, stem in FIGURES.items():
        grey = _rgb(reference_run / "figures" / f"{stem}.png").mean(axis=-1) / 255.0
        assert grey.var() > MIN_VARIANCE, (
            f"{fig}: grey-level variance {grey.var():.2e} <= {MIN_VARIANCE:.0e}: blank figure")


@pytest.mark.parametrize("fig", BIFURCATION)
def test_bifurcation_panels_show_both_sweep_directions(reference_run, fig):
    """Each of the three stacked panels holds down-sweep points in orange inside its axes
    (the left 80 % of the width; the legend with its orange marker is to the right)."""
    rgb = _rgb(reference_run / "figures" / f"{FIGURES[fig]}.png")
    h, w = rgb.shape[:2]
    for k, letter in enumerate("abc"):
        strip = rgb[k * h // 3:(k + 1) * h // 3, : int(0.8 * w)]
        n = _count_color(strip, ORANGE)
        assert n >= MIN_COLORED_PIXELS, f"{fig}({letter}): {n} orange (down-sweep) pixels in the axes"
        dark = int((strip.max(axis=-1) < 60).sum())
        assert dark >= MIN_COLORED_PIXELS, f"{fig}({letter}): {dark} dark pixels (axes, up-sweep points)"


@pytest.mark.parametrize("fig", PANELS)
def test_response_panels_show_red_poincare_points_in_every_row(reference_run, study, fig):
    rows = sum(1 for c in study.config["cases"].values() if c["figure"] == fig)
    rgb = _rgb(reference_run / "figures" / f"{FIGURES[fig]}.png")
    h = rgb.shape[0]
    for k in range(rows):
        n = _count_color(rgb[k * h // rows:(k + 1) * h // rows], RED)
        assert n >= MIN_COLORED_PIXELS, f"{fig} row {k + 1}/{rows}: {n} red (Poincaré) pixels"


def test_forced_rerun_of_the_figure_rules_gives_identical_bytes(workflow_repo, reference_run, snakemake_run):
    paths = _figure_paths(reference_run)
    before = {p.name: (_sha256(p), p.stat().st_mtime_ns) for p in paths}
    snakemake_run(workflow_repo, *FIGURES, "--forcerun", *FIGURES, run=reference_run.name)
    after = {p.name: (_sha256(p), p.stat().st_mtime_ns) for p in paths}
    not_rewritten = [n for n in before if after[n][1] == before[n][1]]
    assert not not_rewritten, f"--forcerun did not rewrite {not_rewritten}"
    changed = [n for n in before if after[n][0] != before[n][0]]
    assert not changed, f"a rerun of the figure rules changed the bytes of {changed}"


# --------------------------------------------------------------------------- the report


@pytest.fixture(scope="module")
def report_html(workflow_repo, reference_run, snakemake_run) -> Path:
    """results/<run>/report.html of the reference run (`snakemake --report`)."""
    path = reference_run / "report.html"
    snakemake_run(workflow_repo, "--report", str(path.relative_to(workflow_repo)), run=reference_run.name)
    return path


def test_report_builds_with_every_figure_and_caption(report_html, reference_run):
    text = report_html.read_text(encoding="utf-8")
    results = json.loads(re.search(r"var results = (\{.*?\});\s*</script>", text, re.S).group(1))
    for fig, stem in FIGURES.items():
        key = f"results/{reference_run.name}/figures/{stem}.png"
        assert key in results, f"{fig}: {key} is not in the report"
        entry = results[key]
        head, _, payload = entry["data_uri"].partition(";base64,")
        assert head.startswith("data:image/png") and payload, f"{fig}: not embedded as a PNG data URI"
        # The embedded image is the figure file, byte for byte.
        assert base64.b64decode(payload) == (reference_run / "figures" / f"{stem}.png").read_bytes(), (
            f"{fig}: the report embeds other bytes than figures/{stem}.png")
        # Every caption (workflow/report/figNN.rst) cites the paper's figure or statement.
        assert "paper" in entry["caption"].lower(), f"{fig}: caption does not cite the paper"


# Navigate the report like a reader: wait for the React app, click "Figures" in the menu,
# then the eye button of each figure's row; the app then shows an <img> whose src is the
# figure's data URI.  Record whether that image decoded, its pixel and on-screen size.
SHOW_EVERY_FIGURE_JS = r"""
(async () => {
  const sleep = ms => new Promise(r => setTimeout(r, ms));
  const until = async (f, ms = 20000) => {
    const t0 = Date.now();
    for (;;) { const v = f(); if (v) return v; if (Date.now() - t0 > ms) return null; await sleep(25); }
  };
  const ready = await until(() => document.readyState === "complete" && typeof results !== "undefined"
                                   && document.querySelector("#app li a"));
  if (!ready) return {error: "the report app did not render its menu"};
  const link = [...document.querySelectorAll("#app li a")].find(a => a.textContent.trim() === "Figures");
  if (!link) return {error: "no 'Figures' entry in the report menu"};
  link.click();
  const paths = Object.values(categories["Figures"]).flat();
  const shown = {};
  for (const path of paths) {
    const row = await until(() => [...document.querySelectorAll("#app tr")].find(
        tr => tr.querySelector("td") && tr.querySelector("td").textContent.trim() === path));
    if (!row) { shown[path] = {error: "no row in the Figures table"}; continue; }
    row.querySelector("td:last-child a").click();
    const img = await until(() => [...document.images].find(i => i.getAttribute("src") === results[path].data_uri));
    if (!img) { shown[path] = {error: "no <img> with the figure after clicking its eye button"}; continue; }
    let decoded = true;
    try { await img.decode(); } catch (e) { decoded = false; }
    const box = img.getBoundingClientRect();
    shown[path] = {decoded, complete: img.complete, naturalWidth: img.naturalWidth,
                   naturalHeight: img.naturalHeight, shownWidth: box.width, shownHeight: box.height,
                   caption: results[path].caption || ""};
  }
  return {shown};
})()
"""


def test_report_shows_every_figure_in_headless_chromium(report_html, reference_run):
    browser = HeadlessChromium(chromium(REPO))
    try:
        session = browser.open(report_html.resolve().as_uri())
        page = browser.evaluate(session, SHOW_EVERY_FIGURE_JS)
    finally:
        browser.close()
    assert "error" not in page, page.get("error")
    shown = page["shown"]
    for fig, stem in FIGURES.items():
        key = f"results/{reference_run.name}/figures/{stem}.png"
        assert key in shown, f"{fig}: not listed under 'Figures' in the rendered report"
        s = shown[key]
        assert "error" not in s, f"{fig}: {s['error']}"
        assert s["decoded"] and s["complete"], f"{fig}: the browser did not decode the image"
        # The decoded image is the PNG file itself: same pixel size as its IHDR chunk.
        width_px, height_px = struct.unpack(">II", _png_chunks(reference_run / "figures" / f"{stem}.png")[b"IHDR"][:8])
        assert (s["naturalWidth"], s["naturalHeight"]) == (width_px, height_px), f"{fig}: {s}"
        assert s["shownWidth"] > 100 and s["shownHeight"] > 50, f"{fig}: image laid out at {s}"
        assert s["caption"].strip(), f"{fig}: no caption in the report"


def test_bifurcation_axes_and_panel_titles_come_from_the_datasets(reference_run, study):
    """What plotting/bifurcation.py writes on each panel, from the real sweep datasets: the
    swept parameter's axis (b_h shown in µm) and the sweep's fixed values (config ``set``)."""
    from geardyn.io import read_dataset
    from geardyn.plotting.bifurcation import fixed_parameters_label, parameter_axis

    for name, sweep in study.config["sweeps"].items():
        ds = read_dataset(reference_run / "datasets" / f"bifurcation_{name}.nc")
        label, factor = parameter_axis(ds)
        expected = {"omega": ("Omega", 1.0), "half_backlash": ("µm", 1.0e6),
                    "friction_coefficient": ("mu_0", 1.0)}[sweep["parameter"]]
        assert expected[0] in label and factor == expected[1], (name, label, factor)
        title = fixed_parameters_label(ds)
        fixed = {k: v for k, v in sweep["set"].items() if k != sweep["parameter"]}
        assert title.count("=") == len(fixed), (name, title, fixed)
        if "friction_coefficient" in fixed:  # e.g. config 0.05 -> "μ0 = 0.05"
            assert f"μ0 = {fixed['friction_coefficient']:.2f}" in title, (name, title)
