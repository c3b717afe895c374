# SLURM profile for the geardyn study (docs/slurm.md):
#
#   export GEARDYN_SLURM_ACCOUNT=<your account>      # optional, see below
#   export GEARDYN_SLURM_PARTITION=<your partition>  # optional, see below
#   snakemake --profile workflow/profiles/slurm                         # paper study
#   snakemake --profile workflow/profiles/slurm --configfile config/test.yaml
#
# Every job (or group of short jobs, below) becomes one `sbatch` submission through
# snakemake-executor-plugin-slurm (tested with 2.8.0). Values here are CLI options of
# `snakemake` (without the leading dashes); an option on the command line wins.

executor: slurm
# SLURM jobs queued or running at once (with the groups below the paper config needs
# 34 in all, so everything can queue at once).
jobs: 100
# Submissions per second: gentle on slurmctld.
max-jobs-per-timespan: "10/1s"
# Output files written on a compute node may appear late on the head node's network FS.
latency-wait: 60
# A failed job does not stop independent ones (the chunks of other sweeps keep running);
# the run ends with the failed jobs and their SLURM log paths listed. Rerunning the same
# command resubmits only the jobs whose outputs are missing or incomplete.
keep-going: true
rerun-incomplete: true
printshellcmds: false

# --- plugin settings -------------------------------------------------------------------
# Job status: the plugin defaults to `sacct` (needs the accounting database, the normal
# case on production clusters). On a cluster without accounting (or the test cluster of
# scripts/slurm-cluster.sh) add `--slurm-status-command squeue` (needs MinJobAge >= 120 s).
# Seconds before the first status query after a submission (plugin default 40).
slurm-init-seconds-before-status-checks: 20
# SLURM logs of successful jobs are deleted, those of failed jobs kept under
# .snakemake/slurm_logs/rule_<rule>/<wildcards>/<jobid>.log (the path is printed).

# --- resources -------------------------------------------------------------------------
# Account and partition: taken from the environment so nobody edits the profile. Empty
# (unset) means: the plugin guesses the account (sshare/sacctmgr) and uses the cluster's
# default partition. `runtime` is in minutes, `mem_mb` in MB (SLURM --mem per node).
default-resources:
  slurm_account: "shutil.os.environ.get('GEARDYN_SLURM_ACCOUNT', '')"
  slurm_partition: "shutil.os.environ.get('GEARDYN_SLURM_PARTITION', '')"
  runtime: 15
  mem_mb: 1000

# --- job sizing --------------------------------------------------------------------------
# Measured (docs/slurm.md, "Sizing"): one paper-config chunk (2 directions x 8 chains of
# 125 values + 10 warm-up, 16 SIMD lanes, x 700 mesh periods x 256 steps) takes 10-17 s on
# one core, its analysis 9 s (Fig. 9b) to 71-84 s (Fig. 13b); a
# trajectory case of the test config 2-4 s. Submitted one by one these would be 9 + 12
# jobs of seconds, dominated by queue wait and start-up. Grouping bundles them: 6
# chunks (or all 12 cases, or all 9 assemblies) form one SLURM job, run one after another
# on one CPU (`cores: 1` is the width of a group job; it does not limit how many jobs are
# queued at once: that is `jobs`). The paper config then submits 34 SLURM jobs: 2 chunk
# groups of ~1-2 min of integration each, 5 groups of 2 chunk analyses (seconds
# for periodic chunks, minutes for chunks whose records are extended, docs/analysis.md,
# "Record extension"), 1 trajectory group, 1 assembly group and 25 single jobs (stages,
# the 9 continuations, figures, tables).
# Grouping changes where jobs run, never what they compute: the chunk decomposition is the
# config's (`sweeps.<name>.chunks`, `chains`), so results are identical with or without
# groups.
cores: 1
groups:
  sweep_chunk: sweep_chunks
  analyse_chunk: chunk_analyses
  trajectory: trajectories
  assemble_sweep: assemblies
  map_tile: map_tiles
  calibration_point: calibration_points
group-components:
  sweep_chunks: 6
  chunk_analyses: 2
  trajectories: 12
  assemblies: 9
  # target maps only (docs/slurm.md, "Maps"): a paper-config tile (10 rows x 100 values x
  # 2 directions, integrated and labelled) takes 8-80 s CPU, so 10 tiles make a job of minutes
  map_tiles: 10
  # target calibration only (docs/calibration.md): a paper-config design point takes
  # 3-12 s CPU, so 8 points make a job of about a minute
  calibration_points: 8

# Per rule: cpus_per_task equals the rule's `threads`; runtime (min) is per job and adds up
# inside a group (8 chunks -> -t 8 x runtime); mem_mb (MB) is the per-job peak (a group
# asks for the largest). Values are measured upper bounds with a margin of >= 10x for
# slower or busier nodes (docs/slurm.md, "Sizing").
set-threads:
  sweep_chunk: 1
  map_tile: 1
  analyse_chunk: 1
  trajectory: 1
  friction_table: 2
set-resources:
  sweep_chunk: {runtime: 5, mem_mb: 1000, cpus_per_task: 1}
  analyse_chunk: {runtime: 120, mem_mb: 2000, cpus_per_task: 1}
  assemble_sweep: {runtime: 2, mem_mb: 1000, cpus_per_task: 1}
  map_tile: {runtime: 15, mem_mb: 1500, cpus_per_task: 1}
  assemble_map: {runtime: 5, mem_mb: 2000, cpus_per_task: 1}
  trajectory: {runtime: 2, mem_mb: 1000, cpus_per_task: 1}
  mesh_stiffness: {runtime: 10, mem_mb: 1000, cpus_per_task: 1}
  friction_table: {runtime: 15, mem_mb: 2000, cpus_per_task: 2}
  fractal_backlash: {runtime: 5, mem_mb: 1000, cpus_per_task: 1}
  table1: {runtime: 5, mem_mb: 500, cpus_per_task: 1}
  fig03: {runtime: 5, mem_mb: 1000, cpus_per_task: 1}
  fig06: {runtime: 5, mem_mb: 1000, cpus_per_task: 1}
  fig08: {runtime: 5, mem_mb: 1000, cpus_per_task: 1}
  archive: {runtime: 30, mem_mb: 1000, cpus_per_task: 1}
  calibration_point: {runtime: 10, mem_mb: 1500, cpus_per_task: 1}
  calibration_refine: {runtime: 120, mem_mb: 2000, cpus_per_task: 1}
  calibration_report: {runtime: 10, mem_mb: 1000, cpus_per_task: 1}
