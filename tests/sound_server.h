#pragma once
// A private PulseAudio sound server for tests: started by the test itself, stopped with it.
//
// The server runs with its own temporary runtime folder (XDG_RUNTIME_DIR, PULSE_RUNTIME_PATH and
// HOME point into a QTemporaryDir), loads no default script (-n) and only the modules a test
// needs: the native protocol on a socket in that folder (anonymous auth: no cookie to share), a
// null sink whose monitor a test records, and a null source a capture test reads as its
// microphone. --exit-idle-time=-1 keeps it up between streams. Nothing system-wide is started or
// touched; this works as root too (PulseAudio warns that it is not meant to run as root, and
// runs).
//
// start() also sets PULSE_SERVER in this process, so every PulseAudio client the test creates
// (Qt Multimedia's QAudioSink and QAudioSource included) talks to this server and not to a user's
// session; the destructor restores it. When PulseAudio's tools are missing, start() returns false
// and error() says why: the test calls AUBS_SKIP_UNLESS_CI(error()).
//
//     aubs::test::SoundServer server;
//     if (!server.start())
//         AUBS_SKIP_UNLESS_CI(server.error());
//     QProcess rec;  server.recordMonitor(rec, path);  ...  server.stopRecording(rec);

#include <QByteArray>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QProcessEnvironment>
#include <QStandardPaths>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>
#include <QThread>

namespace aubs::test {

class SoundServer {
public:
    static constexpr const char *kSinkName = "aubs_test_sink";
    static constexpr const char *kSourceName = "aubs_test_source";

    SoundServer() = default;
    SoundServer(const SoundServer &) = delete;
    SoundServer &operator=(const SoundServer &) = delete;
    ~SoundServer() { stop(); }

    // Starts the server and waits until it answers (pactl info), at most timeoutMs.
    bool start(int timeoutMs = 15000)
    {
        const QString pulseaudio = QStandardPaths::findExecutable(QStringLiteral("pulseaudio"));
        m_pactl = QStandardPaths::findExecutable(QStringLiteral("pactl"));
        m_parec = QStandardPaths::findExecutable(QStringLiteral("parec"));
        if (pulseaudio.isEmpty() || m_pactl.isEmpty() || m_parec.isEmpty())
            return fail(QStringLiteral("PulseAudio is not installed (pulseaudio, pulseaudio-utils)"));
        if (!m_dir.isValid())
            return fail(QStringLiteral("cannot create a temporary folder for the sound server"));
        QDir(m_dir.path()).mkpath(QStringLiteral("pulse"));
        m_socket = m_dir.filePath(QStringLiteral("native"));

        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("XDG_RUNTIME_DIR"), m_dir.path());
        env.insert(QStringLiteral("PULSE_RUNTIME_PATH"), m_dir.filePath(QStringLiteral("pulse")));
        env.insert(QStringLiteral("HOME"), m_dir.path());
        env.remove(QStringLiteral("PULSE_SERVER"));
        env.remove(QStringLiteral("DBUS_SESSION_BUS_ADDRESS"));
        m_server.setProcessEnvironment(env);
        m_server.setProcessChannelMode(QProcess::MergedChannels);
        m_server.setStandardOutputFile(m_dir.filePath(QStringLiteral("server.log")));
        m_server.start(pulseaudio,
                       {QStringLiteral("-n"), QStringLiteral("--daemonize=no"), QStringLiteral("--system=no"),
                        QStringLiteral("--exit-idle-time=-1"), QStringLiteral("--use-pid-file=no"),
                        QStringLiteral("--disable-shm=yes"), QStringLiteral("--log-target=stderr"),
                        QStringLiteral("-L"),
                        QStringLiteral("module-native-protocol-unix auth-anonymous=1 socket=%1").arg(m_socket),
                        QStringLiteral("-L"),
                        QStringLiteral("module-null-sink sink_name=%1 rate=48000 channels=2").arg(QLatin1String(kSinkName)),
                        QStringLiteral("-L"),
                        QStringLiteral("module-null-source source_name=%1 rate=48000 channels=1")
                            .arg(QLatin1String(kSourceName))});
        if (!m_server.waitForStarted(5000))
            return fail(QStringLiteral("pulseaudio did not start: %1").arg(m_server.errorString()));

        m_previousServer = qgetenv("PULSE_SERVER");
        m_hadPreviousServer = qEnvironmentVariableIsSet("PULSE_SERVER");
        qputenv("PULSE_SERVER", serverString().toUtf8());
        m_envSet = true;

        QElapsedTimer waited;
        waited.start();
        while (waited.elapsed() < timeoutMs) {
            if (m_server.state() != QProcess::Running)
                return fail(QStringLiteral("pulseaudio exited: %1").arg(serverLog()));
            if (pactl({QStringLiteral("info")}) == 0) {
                pactl({QStringLiteral("set-default-sink"), QLatin1String(kSinkName)});
                pactl({QStringLiteral("set-default-source"), QLatin1String(kSourceName)});
                return true;
            }
            QThread::msleep(100);
        }
        return fail(QStringLiteral("pulseaudio did not answer within %1 ms: %2").arg(timeoutMs).arg(serverLog()));
    }

    void stop()
    {
        if (m_server.state() != QProcess::NotRunning) {
            m_server.terminate();
            if (!m_server.waitForFinished(5000)) {
                m_server.kill();
                m_server.waitForFinished(2000);
            }
        }
        if (m_envSet) {
            if (m_hadPreviousServer)
                qputenv("PULSE_SERVER", m_previousServer);
            else
                qunsetenv("PULSE_SERVER");
            m_envSet = false;
        }
    }

    const QString &error() const { return m_error; }
    QString serverString() const { return QStringLiteral("unix:") + m_socket; }
    QString sinkName() const { return QLatin1String(kSinkName); }
    QString sinkMonitor() const { return QLatin1String(kSinkName) + QStringLiteral(".monitor"); }
    QString sourceName() const { return QLatin1String(kSourceName); }
    QString serverLog() const
    {
        QFile f(m_dir.filePath(QStringLiteral("server.log")));
        return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll().right(2000)) : QString();
    }

    // Starts recording the null sink's monitor to `rawPath` as raw float32 little-endian mono at
    // `rate` Hz (parec), with a small latency so the recording follows the sink closely.
    bool recordMonitor(QProcess &recorder, const QString &rawPath, int rate = 48000)
    {
        recorder.setStandardOutputFile(rawPath);
        recorder.start(m_parec, {QStringLiteral("--device=") + sinkMonitor(), QStringLiteral("--format=float32le"),
                                 QStringLiteral("--rate=%1").arg(rate), QStringLiteral("--channels=1"),
                                 QStringLiteral("--latency-msec=5"), QStringLiteral("--raw")});
        return recorder.waitForStarted(5000);
    }
    static void stopRecording(QProcess &recorder)
    {
        recorder.terminate();
        if (!recorder.waitForFinished(5000))
            recorder.kill();
        recorder.waitForFinished(2000);
    }

    // Runs pactl against this server; returns its exit code (-1 when it could not run).
    int pactl(const QStringList &arguments) const
    {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("PULSE_SERVER"), serverString());
        p.setProcessEnvironment(env);
        p.start(m_pactl, arguments);
        if (!p.waitForFinished(5000)) {
            p.kill();
            p.waitForFinished(1000);
            return -1;
        }
        return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    }

private:
    bool fail(QString why)
    {
        m_error = std::move(why);
        stop();
        return false;
    }

    QTemporaryDir m_dir;
    QProcess m_server;
    QString m_socket;
    QString m_pactl;
    QString m_parec;
    QString m_error;
    QByteArray m_previousServer;
    bool m_hadPreviousServer = false;
    bool m_envSet = false;
};

}  // namespace aubs::test
