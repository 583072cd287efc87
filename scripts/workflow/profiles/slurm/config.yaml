# Snakemake profile: every shard a SLURM job (Snakemake 7's built-in SLURM executor: sbatch to
# submit, sacct, or scontrol, for the job's state; srun inside the job). The merge, tables and
# plots run where the workflow runs (localrules in the Snakefile).
#
#   snakemake -s scripts/workflow/Snakefile --profile scripts/workflow/profiles/slurm \
#       --config experiment=experiments/density.json
#
# Each shard asks for --cpus-per-task = its thread count (from `cullbench sweep EXP --plan`),
# --mem = mem_mb and -t = runtime (config keys of the Snakefile). Without slurm_partition the
# cluster's default partition is used, without slurm_account the one sacct shows for the user;
# set them here or with --default-resources slurm_partition=... slurm_account=...
slurm: true
jobs: 100                          # shards queued at once
cores: 2                           # for the local rules
latency-wait: 60                   # a shared file system may show a job's output late
max-status-checks-per-second: 1    # one sacct per second; lower it on a busy cluster
rerun-incomplete: true             # re-run shards whose jobs were cut off (see docs/cluster.md: resume)
