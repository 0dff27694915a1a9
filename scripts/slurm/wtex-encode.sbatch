#!/bin/bash
# An example Slurm job: one wavelet-texture encode over 4 machines, one
# process per machine, each using all of its cores (docs/scale.md).
#   sbatch scripts/slurm/wtex-encode.sbatch SESSION OUTPUT.wtex [wtex-encode options]
# The session folder and the output's folder must be on a file system every
# node sees; each process reads every image and samples only its share of the
# faces. Adjust the partition, time and memory to your cluster.
#SBATCH --job-name=wtex-encode
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --mem=16G
#SBATCH --time=02:00:00
#SBATCH --output=wtex-encode-%j.log
set -euo pipefail
session=$1
output=$2
shift 2
# srun starts the processes with PMIx (or PMI-2): wtex-encode sees the launch
# and runs as its ranks; rank 0 prints the progress and writes OUTPUT.
srun --mpi=pmix wtex-encode "$session" -o "$output" --threads "$SLURM_CPUS_PER_TASK" "$@"
