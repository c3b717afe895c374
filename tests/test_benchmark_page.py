"""benchmarks/RESULTS.md stays a reference page: at most 150 lines (the history lives in
benchmarks/results/history/), and every section the tree cites by name exists."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PAGE = ROOT / "benchmarks" / "RESULTS.md"


def test_the_page_is_short():
    assert len(PAGE.read_text(encoding="utf-8").splitlines()) <= 150


def test_every_cited_section_exists():
    headings = [line.lstrip("#").strip() for line in PAGE.read_text(encoding="utf-8").splitlines()
                if line.startswith("#")]
    cited = set()
    for path in [*ROOT.glob("src/**/*.py"), *ROOT.glob("tests/**/*.py"), *ROOT.glob("docs/*.md"),
                 ROOT / "README.md", *ROOT.glob("workflow/**/*.smk"), *ROOT.glob("scripts/*")]:
        if path.is_file():
            text = path.read_text(encoding="utf-8", errors="replace")
            cited |= set(re.findall(r'RESULTS\.md,\s+"([^"]+)"', text))
    assert cited, "no citation found: the pattern is out of date"
    missing = sorted(c for c in cited if not any(h.startswith(c) for h in headings))
    assert not missing, f"cited sections without a heading: {missing}"
