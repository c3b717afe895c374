"""Every number of the paper accounted for (rule paper_accounting_table)."""
from geardyn.accounting.stage import PAPER_ACCOUNTING
from geardyn.jobs import run_rule

run_rule(PAPER_ACCOUNTING, snakemake)  # noqa: F821 - injected by Snakemake
