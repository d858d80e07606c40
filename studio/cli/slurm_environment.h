#pragma once
// What a command learns from Slurm when it runs inside a job (docs/slurm.md): its shard of an
// array job and the CPUs it was given. Read from the environment so that one sbatch template
// serves every batch command.

#include "cli_support.h"

#include <QProcessEnvironment>
#include <optional>

namespace aubs::cli {

// The shard of `--shard slurm` or `--shard slurm/N`:
// - "slurm": shard SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1 of SLURM_ARRAY_TASK_COUNT, for an
//   array of consecutive ids (`--array=0-(N-1)`, any start, step 1);
// - "slurm/N": shard SLURM_ARRAY_TASK_ID + 1 of N, the array ids being 0-based shard numbers, so a
//   resubmission of the failed ones alone (`--array=2,5`) still knows the whole count.
// Throws UsageError naming the variable when it is missing, not a whole number or out of range.
Shard slurmShard(const QString &spec, const QProcessEnvironment &env = QProcessEnvironment::systemEnvironment());

// SLURM_CPUS_PER_TASK inside a job that set --cpus-per-task; nothing outside one. Throws
// UsageError when the variable is set but is not a whole number of at least 1.
std::optional<int> slurmCpusPerTask(const QProcessEnvironment &env = QProcessEnvironment::systemEnvironment());

}  // namespace aubs::cli
