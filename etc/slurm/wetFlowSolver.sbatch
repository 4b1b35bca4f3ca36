#!/usr/bin/env bash
# wetFlowSolver on several machines under SLURM (docs/user/parallel.md): one MPI process per
# subdomain, each running OpenMP threads on its own cores.
#   source etc/bashrc                      # in the clone: DEM_PROJECT_DIR, bin/ on PATH
#   cd CASE && sbatch "$DEM_PROJECT_DIR/etc/slurm/wetFlowSolver.sbatch"
# The case's system/decomposeParDict cuts it into as many subdomains as the job has tasks:
# --nodes x --ntasks-per-node, here 2 x 4 = 8 (numberOfSubdomains 8; method simple; n (4 2 1);).
# Without processor folders the job runs decomposeCase first; with them (a job sent again after
# its time limit, or after a raised endTime) it resumes from their latest time. Last,
# reconstructCase writes the new times into the case for the post-processing applications.
# Outputs: log.decomposeCase, log.wetFlowSolver (appended to by each job), log.reconstructCase.
#SBATCH --job-name=wetFlowSolver
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=4
#SBATCH --cpus-per-task=8
#SBATCH --time=24:00:00
#SBATCH --output=log.slurm.%j
set -euo pipefail

: "${DEM_PROJECT_DIR:?not set: source etc/bashrc of the toolkit before sbatch (sbatch passes the environment on)}"
. "$DEM_PROJECT_DIR/etc/RunFunctions"
cd "${SLURM_SUBMIT_DIR:-.}"

# The threads of each process: the cores SLURM gives each task.
export OMP_NUM_THREADS="${SLURM_CPUS_PER_TASK:-1}"

# The processes: one per task.
nProcs="${SLURM_NTASKS:-$(( SLURM_JOB_NUM_NODES * SLURM_NTASKS_PER_NODE ))}"
if [ ! -f system/decomposeParDict ]; then
    echo "wetFlowSolver.sbatch: no system/decomposeParDict in $PWD (numberOfSubdomains $nProcs)" >&2
    exit 1
fi
n=$(foamDictionaryValue system/decomposeParDict numberOfSubdomains)
if [ "$n" != "$nProcs" ]; then
    echo "wetFlowSolver.sbatch: system/decomposeParDict has numberOfSubdomains $n, the job $nProcs tasks: make them equal" >&2
    exit 1
fi

if [ ! -d processor0 ]; then
    decomposeCase > log.decomposeCase 2>&1 || { echo "decomposeCase failed: see log.decomposeCase" >&2; exit 1; }
fi

# Open MPI's mpirun takes the nodes and the tasks from SLURM; --bind-to none leaves each
# process's threads free to spread over the cores (mpirun would bind it to one).
mpirun -np "$nProcs" --bind-to none -x OMP_NUM_THREADS -x PATH \
    "$DEM_PROJECT_DIR/bin/wetFlowSolver" -parallel >> log.wetFlowSolver 2>&1 \
    || { status=$?; echo "wetFlowSolver -parallel failed (exit status $status): see log.wetFlowSolver" >&2; exit $status; }
# With an MPI that SLURM starts itself (`srun --mpi=list` lists pmix), srun instead of mpirun:
# srun --cpus-per-task="$SLURM_CPUS_PER_TASK" --mpi=pmix \
#     "$DEM_PROJECT_DIR/bin/wetFlowSolver" -parallel >> log.wetFlowSolver 2>&1

reconstructCase > log.reconstructCase 2>&1 || { echo "reconstructCase failed: see log.reconstructCase" >&2; exit 1; }
