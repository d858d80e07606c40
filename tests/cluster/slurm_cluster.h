#pragma once
// A real single-node Slurm cluster for the tests of scripts/slurm (docs/slurm.md): Debian's
// munged, slurmctld and slurmd started in a temporary folder with their own slurm.conf (one node
// with this machine's CPUs, no cgroups: proctrack/linuxproc, task/none), free ports on the
// loopback address, and a private munge key and socket, so nothing of the machine's own Slurm
// or munge (if any) is used or touched. The destructor cancels every job and stops the daemons.

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QRandomGenerator>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QThread>

#include <algorithm>
#include <memory>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace aubs::test {

class SlurmCluster {
public:
    // The programs a cluster needs, or the first one missing.
    static QString missingProgram()
    {
        for (const char *p : {"munged", "slurmctld", "slurmd", "sbatch", "scontrol", "sinfo"})
            if (QStandardPaths::findExecutable(QString::fromLatin1(p)).isEmpty() &&
                !QFileInfo::exists(QStringLiteral("/usr/sbin/") + QString::fromLatin1(p)))
                return QString::fromLatin1(p);
        return {};
    }

    // Starts the daemons; error() says why when it fails (a daemon's log is quoted).
    SlurmCluster()
    {
        if (!m_dir.isValid()) {
            m_error = QStringLiteral("no temporary folder");
            return;
        }
        // munged and slurmd check that the folders above their files are not writable by others.
        QFile::setPermissions(m_dir.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner |
                                                QFile::ReadGroup | QFile::ExeGroup | QFile::ReadOther |
                                                QFile::ExeOther);
        for (const char *d : {"munge", "state", "spool", "log", "jobs"})
            QDir(m_dir.path()).mkdir(QString::fromLatin1(d));
        if (!startMunge() || !writeConfig() || !startSlurm())
            return;
        m_ready = true;
    }

    ~SlurmCluster()
    {
        if (m_ready)
            run(QStringLiteral("scancel"), {QStringLiteral("--user=root")});
        for (auto it = m_daemons.rbegin(); it != m_daemons.rend(); ++it) {
            (*it)->terminate();
            if (!(*it)->waitForFinished(10000)) {
                (*it)->kill();
                (*it)->waitForFinished(5000);
            }
        }
    }

    SlurmCluster(const SlurmCluster &) = delete;
    SlurmCluster &operator=(const SlurmCluster &) = delete;

    bool ready() const { return m_ready; }
    const QString &error() const { return m_error; }
    QString path(const QString &relative) const { return m_dir.filePath(relative); }
    // The environment for Slurm's client commands and jobs: this cluster's slurm.conf.
    QProcessEnvironment environment() const
    {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("SLURM_CONF"), m_conf);
        return env;
    }

    struct Result {
        int exitCode = -1;
        QByteArray out, err;
    };
    // Runs a client command (sbatch, scontrol, ...) against this cluster.
    Result run(const QString &program, const QStringList &args, const QProcessEnvironment &extra = {}) const
    {
        QProcess p;
        QProcessEnvironment env = environment();
        for (const QString &k : extra.keys())
            env.insert(k, extra.value(k));
        p.setProcessEnvironment(env);
        p.start(program, args);
        if (!p.waitForFinished(60000)) {
            p.kill();
            p.waitForFinished();
            return {-1, p.readAllStandardOutput(), "timed out"};
        }
        return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
                p.readAllStandardError()};
    }

    // sbatch --parsable ARGS: the job id, or an empty string with the reason in why.
    QString submit(const QStringList &args, const QProcessEnvironment &extra, QString *why) const
    {
        const Result r = run(QStringLiteral("sbatch"), QStringList{QStringLiteral("--parsable")} + args, extra);
        const QString id = QString::fromUtf8(r.out).trimmed().section(QLatin1Char(';'), 0, 0);
        if (r.exitCode != 0 || id.isEmpty()) {
            *why = QString::fromUtf8(r.err);
            return {};
        }
        return id;
    }

    // The state Slurm gives a job (COMPLETED, FAILED, ...), polled until no task of it is pending
    // or running, or timeoutMs passes ("TIMEOUT" then). An array job's state is its worst task's.
    QString waitFor(const QString &jobId, int timeoutMs) const
    {
        QElapsedTimer clock;
        clock.start();
        while (clock.elapsed() < timeoutMs) {
            const Result r = run(QStringLiteral("scontrol"), {QStringLiteral("show"), QStringLiteral("job"), jobId});
            QStringList states;
            for (const QString &word : QString::fromUtf8(r.out).split(QRegularExpression(QStringLiteral("\\s+"))))
                if (word.startsWith(QLatin1String("JobState=")))
                    states << word.mid(9);
            if (r.exitCode == 0 && !states.isEmpty()) {
                const bool active = std::any_of(states.begin(), states.end(), [](const QString &s) {
                    return s == QLatin1String("PENDING") || s == QLatin1String("RUNNING") ||
                           s == QLatin1String("CONFIGURING") || s == QLatin1String("COMPLETING") ||
                           s == QLatin1String("REQUEUED");
                });
                if (!active) {
                    for (const QString &s : states)
                        if (s != QLatin1String("COMPLETED"))
                            return s;
                    return QStringLiteral("COMPLETED");
                }
            }
            QThread::msleep(250);
        }
        return QStringLiteral("TIMEOUT");
    }

    QString log(const QString &name) const
    {
        QFile f(m_dir.filePath(QStringLiteral("log/") + name));
        return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll().right(2000)) : QString();
    }

private:
    static int freePort()
    {
        const int s = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        a.sin_port = 0;
        socklen_t len = sizeof a;
        int port = 0;
        if (s >= 0 && ::bind(s, reinterpret_cast<sockaddr *>(&a), sizeof a) == 0 &&
            ::getsockname(s, reinterpret_cast<sockaddr *>(&a), &len) == 0)
            port = ntohs(a.sin_port);
        if (s >= 0)
            ::close(s);
        return port;
    }

    static QString program(const char *name)
    {
        const QString found = QStandardPaths::findExecutable(QString::fromLatin1(name));
        return found.isEmpty() ? QStringLiteral("/usr/sbin/") + QString::fromLatin1(name) : found;
    }

    QProcess *startDaemon(const char *name, const QStringList &args)
    {
        auto p = std::make_unique<QProcess>();
        p->setProcessEnvironment(environment());
        p->setStandardOutputFile(m_dir.filePath(QStringLiteral("log/%1.out").arg(QString::fromLatin1(name))));
        p->setStandardErrorFile(m_dir.filePath(QStringLiteral("log/%1.out").arg(QString::fromLatin1(name))));
        p->start(program(name), args);
        if (!p->waitForStarted(10000)) {
            m_error = QStringLiteral("%1 did not start: %2").arg(QString::fromLatin1(name), p->errorString());
            return nullptr;
        }
        m_daemons.push_back(std::move(p));
        return m_daemons.back().get();
    }

    bool startMunge()
    {
        QFile key(m_dir.filePath(QStringLiteral("munge/munge.key")));
        QByteArray bytes(1024, Qt::Uninitialized);
        QRandomGenerator::system()->fillRange(reinterpret_cast<quint32 *>(bytes.data()), bytes.size() / 4);
        if (!key.open(QIODevice::WriteOnly) || key.write(bytes) != bytes.size()) {
            m_error = QStringLiteral("cannot write the munge key");
            return false;
        }
        key.close();
        key.setPermissions(QFile::ReadOwner);
        m_socket = m_dir.filePath(QStringLiteral("munge/munge.socket"));
        // -f: munged as root, and a socket folder only root can enter, are refused without it.
        if (!startDaemon("munged", {QStringLiteral("-F"), QStringLiteral("-f"),
                                    QStringLiteral("--socket=") + m_socket,
                                    QStringLiteral("--key-file=") + key.fileName(),
                                    QStringLiteral("--pid-file=") + m_dir.filePath(QStringLiteral("munge/munged.pid")),
                                    QStringLiteral("--seed-file=") + m_dir.filePath(QStringLiteral("munge/seed")),
                                    QStringLiteral("--log-file=") + m_dir.filePath(QStringLiteral("log/munged.log"))}))
            return false;
        return waitUntil([&] { return QFileInfo::exists(m_socket); }, 10000, "munged", "munged.out");
    }

    bool writeConfig()
    {
        const int ctld = freePort(), slurmd = freePort();
        m_conf = m_dir.filePath(QStringLiteral("slurm.conf"));
        const QString d = m_dir.path();
        const int cpus = std::max(1, QThread::idealThreadCount());
        // The templates ask for memory per task: the node offers what this machine has.
        const qint64 memoryMb = qint64(::sysconf(_SC_PHYS_PAGES)) * ::sysconf(_SC_PAGE_SIZE) / (1024 * 1024);
        const QString text = QStringLiteral(
                                 "ClusterName=aubstest\n"
                                 "SlurmctldHost=localhost(127.0.0.1)\n"
                                 "SlurmctldPort=%1\nSlurmdPort=%2\n"
                                 "SlurmUser=root\nSlurmdUser=root\n"
                                 "AuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket=%3\n"
                                 "StateSaveLocation=%4/state\nSlurmdSpoolDir=%4/spool/%n\n"
                                 "SlurmctldPidFile=%4/slurmctld.pid\nSlurmdPidFile=%4/slurmd.pid\n"
                                 "SlurmctldLogFile=%4/log/slurmctld.log\nSlurmdLogFile=%4/log/slurmd.log\n"
                                 "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
                                 "JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n"
                                 "SelectType=select/cons_tres\nSelectTypeParameters=CR_CPU\n"
                                 "SchedulerType=sched/builtin\nReturnToService=2\nMpiDefault=none\n"
                                 "SlurmctldTimeout=30\nSlurmdTimeout=30\nInactiveLimit=0\nMinJobAge=300\n"
                                 "NodeName=aubsnode NodeAddr=127.0.0.1 NodeHostname=localhost CPUs=%5 RealMemory=%6 State=UNKNOWN\n"
                                 "PartitionName=test Nodes=aubsnode Default=YES MaxTime=INFINITE State=UP\n")
                                 .arg(ctld)
                                 .arg(slurmd)
                                 .arg(m_socket, d)
                                 .arg(cpus)
                                 .arg(memoryMb);
        QFile f(m_conf);
        if (ctld == 0 || slurmd == 0 || !f.open(QIODevice::WriteOnly) || f.write(text.toUtf8()) != text.toUtf8().size()) {
            m_error = QStringLiteral("cannot write slurm.conf or find free ports");
            return false;
        }
        return true;
    }

    bool startSlurm()
    {
        if (!startDaemon("slurmctld", {QStringLiteral("-D"), QStringLiteral("-i"), QStringLiteral("-f"), m_conf}))
            return false;
        if (!waitUntil([&] { return run(QStringLiteral("sinfo"), {QStringLiteral("-h")}).exitCode == 0; }, 20000,
                       "slurmctld", "slurmctld.log"))
            return false;
        if (!startDaemon("slurmd", {QStringLiteral("-D"), QStringLiteral("-f"), m_conf, QStringLiteral("-N"),
                                    QStringLiteral("aubsnode")}))
            return false;
        return waitUntil(
            [&] {
                const Result r = run(QStringLiteral("sinfo"), {QStringLiteral("-h"), QStringLiteral("-o"), QStringLiteral("%t")});
                return r.exitCode == 0 && QString::fromUtf8(r.out).trimmed() == QLatin1String("idle");
            },
            30000, "slurmd", "slurmd.log");
    }

    template <typename Condition>
    bool waitUntil(Condition ready, int timeoutMs, const char *daemon, const char *logName)
    {
        QElapsedTimer clock;
        clock.start();
        while (clock.elapsed() < timeoutMs) {
            if (ready())
                return true;
            for (const auto &p : m_daemons)
                if (p->state() == QProcess::NotRunning) {
                    m_error = QStringLiteral("%1 stopped: %2").arg(QString::fromLatin1(daemon), log(QString::fromLatin1(logName)));
                    return false;
                }
            QThread::msleep(100);
        }
        m_error = QStringLiteral("%1 not ready in %2 s: %3")
                      .arg(QString::fromLatin1(daemon))
                      .arg(timeoutMs / 1000)
                      .arg(log(QString::fromLatin1(logName)));
        return false;
    }

    QTemporaryDir m_dir{QDir::tempPath() + QStringLiteral("/aubs-slurm-XXXXXX")};
    QString m_conf, m_socket, m_error;
    std::vector<std::unique_ptr<QProcess>> m_daemons;
    bool m_ready = false;
};

}  // namespace aubs::test
