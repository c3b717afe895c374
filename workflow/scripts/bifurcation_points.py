"""Write tables/bifurcation_points.csv (rule bifurcation_points)."""
from geardyn.analysis import write_csv
from geardyn.continuation.tables import COLUMNS, bifurcation_points_rows
from geardyn.io import read_dataset
from geardyn.logs import log_to

with log_to(snakemake.log[0]) as log:
    rows = []
    for c, s in zip(snakemake.input.continuation, snakemake.input.sweeps):
        rows += bifurcation_points_rows(read_dataset(c), read_dataset(s))
    write_csv(rows, snakemake.output[0], columns=COLUMNS)
    log.info("%d rows, %d inside their brute-force cell", len(rows),
             sum(r.get("inside", 0) for r in rows))
