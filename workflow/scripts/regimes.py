"""Write tables/regimes.csv, regimes_vs_paper.csv and indicator_disagreements.csv (rule regimes)."""
from geardyn.analysis import (DISAGREEMENT_COLUMNS, disagreement_rows, paper_rows, regimes_rows,
                              write_csv)
from geardyn.io import read_dataset
from geardyn.logs import log_to

with log_to(snakemake.log[0]) as log:
    sweeps = [read_dataset(p) for p in snakemake.input]
    write_csv([r for ds in sweeps for r in regimes_rows(ds)], snakemake.output.regimes)
    rows = [r for ds in sweeps for r in paper_rows(ds, "up")]
    write_csv(rows, snakemake.output.paper)
    bad = [r for ds in sweeps for r in disagreement_rows(ds)]
    write_csv(bad, snakemake.output.disagreements, columns=DISAGREEMENT_COLUMNS)
    log.info("%d sweeps, %d comparison rows, %d values whose indicators disagree",
             len(sweeps), len(rows), len(bad))
