# Cluster runs with snakemake-executor-plugin-slurm (in the test extra of pyproject.toml):
#   snakemake --workflow-profile profiles/slurm
# One Slurm job per rule instance; each rule's own `threads` and `resources` (mem_mb, runtime in
# minutes) become its sbatch request (--cpus-per-task, --mem, -t). The default-resources below only
# apply to a rule that declares none. See docs/cluster.md.
# Tested on a real one-node Slurm by tests/test_slurm_e2e.py (scripts/slurm-single-node.sh), which adds
# `--slurm-status-command squeue` on the command line because that cluster has no slurmdbd.
executor: slurm
jobs: 100
# the shared file system may show a job's outputs on the submit host only after a while
latency-wait: 60
rerun-incomplete: true
printshellcmds: true
default-resources:
  # Your site's account and partition. Left unset, the plugin guesses the account from your last job
  # (sacct) and submits to the cluster's default partition (the one `sinfo` marks with *).
  # slurm_account: "my_account"
  # slurm_partition: "my_partition"
  mem_mb: 2000
  runtime: 30
