#include "slurm_environment.h"

namespace aubs::cli {

namespace {

// A whole number from variable name, or UsageError: Slurm's variables are read, never guessed.
qint64 slurmNumber(const QProcessEnvironment &env, const QString &name, const QString &spec, qint64 minimum)
{
    if (!env.contains(name))
        throw UsageError(QStringLiteral("--shard %1: %2 is not set (not inside a Slurm array job? "
                                        "submit with sbatch --array=0-(N-1))")
                             .arg(spec, name));
    bool ok = false;
    const QString text = env.value(name).trimmed();
    const qint64 v = text.toLongLong(&ok);
    if (!ok || v < minimum || v > (qint64(1) << 31))
        throw UsageError(QStringLiteral("--shard %1: %2 must be a whole number of at least %3, got '%4'")
                             .arg(spec, name)
                             .arg(minimum)
                             .arg(text));
    return v;
}

}  // namespace

Shard slurmShard(const QString &spec, const QProcessEnvironment &env)
{
    const qint64 id = slurmNumber(env, QStringLiteral("SLURM_ARRAY_TASK_ID"), spec, 0);
    Shard s;
    if (spec.startsWith(QLatin1String("slurm/"))) {
        bool ok = false;
        const int n = spec.mid(6).toInt(&ok);
        if (!ok || n < 1)
            throw UsageError(QStringLiteral("--shard %1: expected slurm/N with N a whole number of at least 1").arg(spec));
        if (id >= n)
            throw UsageError(QStringLiteral("--shard %1: SLURM_ARRAY_TASK_ID %2 is not a shard number 0..%3")
                                 .arg(spec)
                                 .arg(id)
                                 .arg(n - 1));
        s.index = int(id) + 1;
        s.count = n;
        return s;
    }
    const qint64 count = slurmNumber(env, QStringLiteral("SLURM_ARRAY_TASK_COUNT"), spec, 1);
    const qint64 first = slurmNumber(env, QStringLiteral("SLURM_ARRAY_TASK_MIN"), spec, 0);
    if (env.contains(QStringLiteral("SLURM_ARRAY_TASK_STEP")) &&
        slurmNumber(env, QStringLiteral("SLURM_ARRAY_TASK_STEP"), spec, 1) != 1)
        throw UsageError(QStringLiteral("--shard slurm: the array has a step (SLURM_ARRAY_TASK_STEP=%1); "
                                        "use consecutive ids, or --shard slurm/N with ids 0..N-1")
                             .arg(env.value(QStringLiteral("SLURM_ARRAY_TASK_STEP"))));
    if (id < first || id - first >= count)
        throw UsageError(QStringLiteral("--shard slurm: SLURM_ARRAY_TASK_ID %1 is outside %2..%3 "
                                        "(the array's ids are not consecutive: use --shard slurm/N)")
                             .arg(id)
                             .arg(first)
                             .arg(first + count - 1));
    s.index = int(id - first) + 1;
    s.count = int(count);
    return s;
}

std::optional<int> slurmCpusPerTask(const QProcessEnvironment &env)
{
    const QString name = QStringLiteral("SLURM_CPUS_PER_TASK");
    if (!env.contains(name))
        return std::nullopt;
    bool ok = false;
    const QString text = env.value(name).trimmed();
    const int n = text.toInt(&ok);
    if (!ok || n < 1)
        throw UsageError(QStringLiteral("%1 must be a whole number of at least 1, got '%2'").arg(name, text));
    return n;
}

}  // namespace aubs::cli
