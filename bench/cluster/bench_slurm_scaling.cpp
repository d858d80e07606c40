// bench_slurm_scaling: `aubs metrics` and `aubs lag` over a generated corpus ten times the paper's
// (37,800 recordings) as Slurm array jobs of 1, 2 and 4 tasks on a real single-node Slurm started
// for the run (tests/cluster/slurm_cluster.h), through the templates of scripts/slurm. Prints, per
// command and task count, the wall time from submission until the last task (and, for metrics,
// the dependent merge) finished, and each task's peak memory (GNU time's maximum resident set).
//
//   bench_slurm_scaling --aubs build/release/studio/cli/aubs [--recordings 37800] [--frames 120]
//                       [--tasks 1,2,4] [--data DIR]
//
// Recordings are --frames long (120 at 60 Hz: 2 s) rather than the paper's 300-1,200 frames so
// that ten times the paper's count fits a developer's disk (about 6 GB instead of 55 GB); the
// per-recording cost is smaller by the same factor, the per-task memory bound is what is shown.
// --data DIR keeps the corpus for the next run.

#include "../io/generated_files.h"
#include "cluster/slurm_cluster.h"

#include "core/model/vocabulary.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <cstdio>
#include <random>

using aubs::test::SlurmCluster;

namespace {

QString option(const QStringList &args, const QString &name, const QString &fallback)
{
    const qsizetype i = args.indexOf(name);
    return i >= 0 && i + 1 < args.size() ? args[i + 1] : fallback;
}

bool writeFile(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

// The paper's naming: metrics pairs gt/<key>.csv with pred/_pred_<key>.csv; the lag table pairs
// openface/<key>!HH-MM-SS-FF.csv with the Live Link Face capture under arkit/<participant>/.
bool generate(const QString &root, int recordings, int frames)
{
    std::mt19937 rng(42);
    const char *volumes[] = {"high", "low", "normal", "muffled"};
    for (const char *d : {"gt", "pred", "openface"})
        QDir(root).mkpath(QString::fromLatin1(d));
    for (int i = 0; i < recordings; ++i) {
        const QString participant = QStringLiteral("p%1").arg(i / 420, 3, 10, QLatin1Char('0'));
        const QString volume = QString::fromLatin1(volumes[(i / 105) % 4]);
        const QString script = QStringLiteral("EMOTION100_%1").arg(i % 105 + 1, 3, 10, QLatin1Char('0'));
        const QString key = participant + QLatin1Char('!') + volume + QLatin1Char('!') + script;
        const QString arkit = QStringLiteral("%1/arkit/%2/csv_whole/individual").arg(root, participant);
        QDir().mkpath(arkit);
        if (!writeFile(QStringLiteral("%1/gt/%2.csv").arg(root, key), aubs::bench::paperCsv(frames, rng, false)) ||
            !writeFile(QStringLiteral("%1/pred/_pred_%2.csv").arg(root, key), aubs::bench::paperCsv(frames, rng, false)) ||
            !writeFile(QStringLiteral("%1/openface/%2!10-00-00-00.csv").arg(root, key),
                       aubs::bench::openFaceCsv(frames * 58 / 60, rng)) ||
            !writeFile(QStringLiteral("%1/%2_ita_%3_%4_whole.csv").arg(arkit, participant, volume, script),
                       aubs::bench::liveLinkFaceCsv(frames, rng)))
            return false;
    }
    return writeFile(root + QStringLiteral("/.complete"), QByteArray::number(recordings) + ' ' + QByteArray::number(frames));
}

// Peak resident set (MB) of each task, from the files GNU time wrote beside the parts.
QString peaks(const QString &dir, int tasks, double *worst)
{
    QStringList out;
    *worst = 0;
    for (int k = 0; k < tasks; ++k) {
        QFile f(QStringLiteral("%1/time-%2.txt").arg(dir).arg(k));
        const double mb = f.open(QIODevice::ReadOnly) ? f.readAll().trimmed().split(' ').value(0).toDouble() / 1024 : -1;
        *worst = std::max(*worst, mb);
        out << QString::number(mb, 'f', 0);
    }
    return out.join(QLatin1Char('/'));
}

}  // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments();
    const QString aubs = QFileInfo(option(args, QStringLiteral("--aubs"), QString())).absoluteFilePath();
    const int recordings = option(args, QStringLiteral("--recordings"), QStringLiteral("37800")).toInt();
    const int frames = option(args, QStringLiteral("--frames"), QStringLiteral("120")).toInt();
    if (!QFileInfo(aubs).isExecutable() || recordings < 1 || frames < 30) {
        std::fprintf(stderr, "usage: bench_slurm_scaling --aubs PATH [--recordings N] [--frames F>=30] [--tasks 1,2,4] [--data DIR]\n");
        return 2;
    }
    if (const QString missing = SlurmCluster::missingProgram(); !missing.isEmpty()) {
        std::fprintf(stderr, "Slurm is not installed (no %s; Debian: slurm-wlm, munge)\n", qPrintable(missing));
        return 2;
    }
    QTemporaryDir scratch;
    const QString data = option(args, QStringLiteral("--data"), scratch.filePath(QStringLiteral("corpus")));
    QFile stamp(data + QStringLiteral("/.complete"));
    const QByteArray want = QByteArray::number(recordings) + ' ' + QByteArray::number(frames);
    if (!(stamp.open(QIODevice::ReadOnly) && stamp.readAll() == want)) {
        QElapsedTimer t;
        t.start();
        if (!generate(data, recordings, frames)) {
            std::fprintf(stderr, "cannot write the corpus into %s\n", qPrintable(data));
            return 1;
        }
        std::printf("generated %d recordings of %d frames in %.0f s\n", recordings, frames, t.elapsed() / 1e3);
    }
    SlurmCluster cluster;
    if (!cluster.ready()) {
        std::fprintf(stderr, "Slurm did not start: %s\n", qPrintable(cluster.error()));
        return 1;
    }
    // GNU time around each task: its peak resident set goes beside the parts.
    const QString wrapper = cluster.path(QStringLiteral("timed-aubs"));
    writeFile(wrapper, QStringLiteral("#!/bin/bash\nexec /usr/bin/time -f '%M %e' -o \"$AUBS_TIME_DIR/time-$SLURM_ARRAY_TASK_ID.txt\" "
                                      "'%1' \"$@\"\n").arg(aubs).toUtf8());
    QFile::setPermissions(wrapper, QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    const QString templates = QStringLiteral(AUBS_SOURCE_DIR "/scripts/slurm/");
    QProcessEnvironment mergeEnv;
    mergeEnv.insert(QStringLiteral("AUBS"), aubs);
    const int cpus = std::max(1, QThread::idealThreadCount());
    std::printf("%-8s %5s %9s %12s %s\n", "command", "tasks", "wall s", "peak MB max", "peak MB per task");
    for (const QString &t : option(args, QStringLiteral("--tasks"), QStringLiteral("1,2,4")).split(QLatin1Char(','))) {
        const int tasks = t.toInt();
        for (const QString command : {QStringLiteral("metrics"), QStringLiteral("lag")}) {
            const QString out = cluster.path(QStringLiteral("%1-%2").arg(command).arg(tasks));
            QDir().mkpath(out);
            QProcessEnvironment env;
            env.insert(QStringLiteral("AUBS"), wrapper);
            env.insert(QStringLiteral("AUBS_TIME_DIR"), out);
            // Each task gets its share of the node's CPUs (at least one): four tasks run two at a time.
            const QString perTask = QString::number(std::max(1, cpus / tasks));
            QStringList options = command == QLatin1String("metrics")
                                      ? QStringList{QStringLiteral("--gt"), data + QStringLiteral("/gt"), QStringLiteral("--pred"),
                                                    QStringLiteral("GRU=") + data + QStringLiteral("/pred")}
                                      : QStringList{QStringLiteral("--openface-dir"), data + QStringLiteral("/openface"),
                                                    QStringLiteral("--arkit-dir"), data + QStringLiteral("/arkit")};
            QElapsedTimer wall;
            wall.start();
            QString why;
            const QString array = cluster.submit(QStringList{QStringLiteral("--array=0-%1").arg(tasks - 1),
                                                             QStringLiteral("--cpus-per-task=") + perTask,
                                                             QStringLiteral("--output=") + out + QStringLiteral("/task-%a.log"),
                                                             templates + QStringLiteral("array.sbatch"), command, out} +
                                                     options,
                                                 env, &why);
            QString last = array;
            if (!array.isEmpty() && command == QLatin1String("metrics"))
                last = cluster.submit({QStringLiteral("--dependency=afterok:") + array,
                                       QStringLiteral("--output=") + out + QStringLiteral("/merge.log"),
                                       templates + QStringLiteral("merge.sbatch"), command, out, QString::number(tasks),
                                       out + QStringLiteral("/all.json")},
                                      mergeEnv, &why);
            const QString state = last.isEmpty() ? QStringLiteral("NOT SUBMITTED: ") + why : cluster.waitFor(last, 3600 * 1000);
            double worst = 0;
            const QString perTaskPeaks = peaks(out, tasks, &worst);
            std::printf("%-8s %5d %9.1f %12.0f %s%s\n", qPrintable(command), tasks, wall.elapsed() / 1e3, worst,
                        qPrintable(perTaskPeaks),
                        state == QLatin1String("COMPLETED") ? "" : qPrintable(QStringLiteral("  (") + state + QLatin1Char(')')));
            if (state != QLatin1String("COMPLETED"))
                for (const QString &log : QDir(out).entryList({QStringLiteral("*.log")})) {
                    QFile f(out + QLatin1Char('/') + log);
                    if (f.open(QIODevice::ReadOnly))
                        std::fprintf(stderr, "%s: %s\n", qPrintable(log), f.readAll().right(600).constData());
                }
            std::fflush(stdout);
        }
    }
    return 0;
}
