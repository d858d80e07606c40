// Issue 18: the command line fuzzed as a whole. Random command lines (a command, random options
// of it, random numbers, paths among the inputs, outputs, devices and nothing) from a fixed seed
// run the built `aubs` under a 2 GB address-space limit (prlimit --as). Every run must end with
// exit code 0, 1 or 2 (never a signal, never a hang) and every input must be byte for byte as it
// was. AUBS_TEST_SEED=N repeats a run, AUBS_FUZZ_RUNS=N sets the count (docs/hardening.md, "The
// command line": a longer campaign). `render` is left out: it needs OpenGL, and its options are
// covered by test_cli_limits.

#include "test_support.h"

#include <QCryptographicHash>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QProcess>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>

namespace {

using aubs::test::dataPath;

QMap<QString, QByteArray> digests(const QString &root)
{
    QMap<QString, QByteArray> out;
    QDirIterator it(root, QDir::Files | QDir::Hidden, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        QFile f(path);
        if (f.open(QIODevice::ReadOnly))
            out.insert(QDir(root).relativeFilePath(path), QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256));
    }
    return out;
}

struct CommandSpec {
    QStringList prefix;   // the command and its action
    QStringList options;  // options taking a value
    QStringList flags;    // options without one
    int positionals = 0;  // how many positional arguments it usually takes
};

const std::vector<CommandSpec> &specs()
{
    static const std::vector<CommandSpec> list{
        {{QStringLiteral("convert")}, {QStringLiteral("format"), QStringLiteral("input-format"), QStringLiteral("rate")}, {}, 2},
        {{QStringLiteral("inspect")}, {QStringLiteral("format"), QStringLiteral("rate")}, {QStringLiteral("json")}, 2},
        {{QStringLiteral("lag")},
         {QStringLiteral("openface"), QStringLiteral("arkit"), QStringLiteral("openface-dir"), QStringLiteral("arkit-dir"), QStringLiteral("out"),
          QStringLiteral("method"), QStringLiteral("max-lag-s"), QStringLiteral("min-overlap"), QStringLiteral("resample-hz"),
          QStringLiteral("export-aligned"), QStringLiteral("jobs"), QStringLiteral("shard")},
         {QStringLiteral("subframe"), QStringLiteral("confidence"), QStringLiteral("json")}, 0},
        {{QStringLiteral("metrics")},
         {QStringLiteral("gt"), QStringLiteral("pred"), QStringLiteral("mode"), QStringLiteral("threshold"), QStringLiteral("time-range"),
          QStringLiteral("interval"), QStringLiteral("offset"), QStringLiteral("bootstrap"), QStringLiteral("seed"), QStringLiteral("out"),
          QStringLiteral("annotations"), QStringLiteral("jobs"), QStringLiteral("shard")},
         {QStringLiteral("json"), QStringLiteral("per-shape"), QStringLiteral("keep-invalid")}, 0},
        {{QStringLiteral("report")},
         {QStringLiteral("gt"), QStringLiteral("pred"), QStringLiteral("out"), QStringLiteral("shapes"), QStringLiteral("bootstrap"),
          QStringLiteral("threshold"), QStringLiteral("time-range"), QStringLiteral("lag"), QStringLiteral("recording")},
         {QStringLiteral("no-pdf")}, 0},
        {{QStringLiteral("agree")},
         {QStringLiteral("eaf"), QStringLiteral("tier"), QStringLiteral("tier2"), QStringLiteral("openface"), QStringLiteral("threshold"),
          QStringLiteral("rate")},
         {QStringLiteral("json")}, 0},
        {{QStringLiteral("annotate"), QStringLiteral("auto")},
         {QStringLiteral("out"), QStringLiteral("openface"), QStringLiteral("min-duration"), QStringLiteral("tracking"),
          QStringLiteral("prediction"), QStringLiteral("ground-truth"), QStringLiteral("threshold")},
         {}, 0},
        {{QStringLiteral("annotate"), QStringLiteral("export")}, {QStringLiteral("eaf"), QStringLiteral("out"), QStringLiteral("rate"), QStringLiteral("tiers")}, {}, 0},
        {{QStringLiteral("annotate"), QStringLiteral("info")}, {QStringLiteral("eaf")}, {QStringLiteral("json")}, 0},
        {{QStringLiteral("merge")}, {QStringLiteral("out")}, {QStringLiteral("json"), QStringLiteral("per-shape")}, 2},
        {{QStringLiteral("compare-video")}, {QStringLiteral("out"), QStringLiteral("max-frames"), QStringLiteral("ssim-window"), QStringLiteral("diff-video")},
         {QStringLiteral("json")}, 2},
        {{QStringLiteral("infer")}, {QStringLiteral("model"), QStringLiteral("openface"), QStringLiteral("out"), QStringLiteral("jobs"), QStringLiteral("shard")},
         {QStringLiteral("raw")}, 0},
    };
    return list;
}

}  // namespace

class CliFuzz : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_inputs, m_outputs;
    QStringList m_inputFiles;
    QRandomGenerator m_rng;

    QString pick(const QStringList &list) { return list.at(int(m_rng.bounded(quint32(list.size())))); }

    QString randomNumber()
    {
        static const QStringList special{QStringLiteral("nan"), QStringLiteral("inf"), QStringLiteral("-inf"), QStringLiteral("1e308"),
                                         QStringLiteral("-1e308"), QStringLiteral("1e39"), QStringLiteral("0"), QStringLiteral("-0"),
                                         QStringLiteral("-1"), QStringLiteral("1e-300"), QStringLiteral("999999999999"),
                                         QStringLiteral("2147483648"), QStringLiteral("-2147483649"), QStringLiteral("0x10"),
                                         QStringLiteral("1/2"), QStringLiteral("2/1"), QStringLiteral("0:1"), QStringLiteral("nan:inf"),
                                         QStringLiteral("5:1"), QStringLiteral("1e7"), QStringLiteral("30"), QStringLiteral("")};
        switch (m_rng.bounded(3)) {
        case 0:
            return pick(special);
        case 1:
            return QString::number(qint64(m_rng.bounded(200000)) - 100000);
        default:
            return QString::number(std::ldexp(m_rng.generateDouble() - 0.5, int(m_rng.bounded(200)) - 100), 'g', 6);
        }
    }

    QString randomPath()
    {
        switch (m_rng.bounded(6)) {
        case 0:
        case 1:
            return pick(m_inputFiles);  // an input, also as an output: it must survive
        case 2:
            return m_inputs;
        case 3:
            return QDir(m_outputs).filePath(pick({QStringLiteral("o.csv"), QStringLiteral("o.json"), QStringLiteral("o.eaf"),
                                                  QStringLiteral("o.html"), QStringLiteral("o.tsv"), QStringLiteral("dir"),
                                                  QStringLiteral("o.mp4")}));
        case 4:
            return pick({QStringLiteral("/dev/null"), QStringLiteral("/dev/full"), QStringLiteral("/nonexistent/x.csv"), QStringLiteral("")});
        default:
            return pick({QStringLiteral("baseline"), QStringLiteral("paper"), QStringLiteral("ncc-time"), QStringLiteral("FACS"),
                         QStringLiteral("jawOpen,fooBar"), QStringLiteral("GRU="), QStringLiteral("livelinkface"), QStringLiteral("plain"),
                         QStringLiteral("time"), QStringLiteral("gaussian11")});
        }
    }

    QStringList randomCommandLine()
    {
        const CommandSpec &spec = specs()[size_t(m_rng.bounded(quint32(specs().size())))];
        QStringList args = spec.prefix;
        const int positionals = int(m_rng.bounded(spec.positionals + 2));
        for (int i = 0; i < positionals; ++i)
            args << randomPath();
        const int options = int(m_rng.bounded(6));
        for (int i = 0; i < options; ++i) {
            if (!spec.flags.isEmpty() && m_rng.bounded(4) == 0) {
                args << QStringLiteral("--") + pick(spec.flags);
                continue;
            }
            args << QStringLiteral("--") + pick(spec.options);
            args << (m_rng.bounded(2) ? randomNumber() : randomPath());
        }
        return args;
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_inputs = m_dir.filePath(QStringLiteral("inputs"));
        m_outputs = m_dir.filePath(QStringLiteral("outputs"));
        QVERIFY(QDir().mkpath(m_inputs) && QDir().mkpath(m_outputs));
        const QList<QPair<QString, QString>> files{
            {QStringLiteral("real/livelinkface/MySlate_3_Jason_Millers_iPhone.csv"), QStringLiteral("take.csv")},
            {QStringLiteral("real/livelinkface/MySlate_3_Jason_Millers_iPhone.csv"), QStringLiteral("_pred_take.csv")},
            {QStringLiteral("real/openface/OpenFace_Test.csv"), QStringLiteral("openface.csv")},
            {QStringLiteral("real/video/single_face.mp4"), QStringLiteral("face.mp4")},
            {QStringLiteral("annotation/elan_session.eaf"), QStringLiteral("session.eaf")},
        };
        for (const auto &[from, to] : files) {
            QVERIFY(QFile::copy(dataPath(from), QDir(m_inputs).filePath(to)));
            m_inputFiles << QDir(m_inputs).filePath(to);
        }
        const quint32 seed = qEnvironmentVariableIsSet("AUBS_TEST_SEED") ? quint32(qEnvironmentVariableIntValue("AUBS_TEST_SEED")) : 18u;
        m_rng.seed(seed);
        qInfo("seed %u (AUBS_TEST_SEED=%u repeats this run)", seed, seed);
    }

    void randomCommandLines()
    {
        // By default 150 runs or 200 s, whichever first (QtTest stops a test function at 300 s);
        // a campaign sets AUBS_FUZZ_RUNS and QTEST_FUNCTION_TIMEOUT and has no time budget.
        const bool campaign = qEnvironmentVariableIsSet("AUBS_FUZZ_RUNS");
        const int runs = campaign ? qEnvironmentVariableIntValue("AUBS_FUZZ_RUNS") : 150;
        const auto before = digests(m_inputs);
        QElapsedTimer clock;
        clock.start();
        QMap<int, int> codes;
        int done = 0;
        for (; done < runs && (campaign || clock.elapsed() < 200000); ++done) {
            const QStringList args = randomCommandLine();
            QProcess p;
            p.setWorkingDirectory(m_outputs);
#ifdef AUBS_SANITIZE
            // ASan reserves terabytes of address space: no RLIMIT_AS under the sanitizers.
            p.start(QStringLiteral(AUBS_CLI), args);
#else
            p.start(QStringLiteral("prlimit"), QStringList{QStringLiteral("--as=2147483648"), QStringLiteral("--"), QStringLiteral(AUBS_CLI)} + args);
#endif
            const QString line = QStringLiteral("aubs ") + args.join(QLatin1Char(' '));
            if (!p.waitForFinished(120000)) {
                p.kill();
                p.waitForFinished();
                QFAIL(qPrintable(line + QStringLiteral(": did not finish in 120 s")));
            }
            const QByteArray err = p.readAllStandardError();
            QVERIFY2(p.exitStatus() == QProcess::NormalExit, qPrintable(line + QStringLiteral(": killed by a signal\n") + err));
            QVERIFY2(p.exitCode() >= 0 && p.exitCode() <= 2, qPrintable(line + QStringLiteral(": exit %1\n").arg(p.exitCode()) + err));
            QVERIFY2(!err.contains("bad_alloc") && !err.contains("max_size"), qPrintable(line + QStringLiteral(": out of memory\n") + err));
            // Outputs may be added beside the inputs (a new file replaces nothing); every input stays.
            const auto after = digests(m_inputs);
            for (auto it = before.begin(); it != before.end(); ++it)
                QVERIFY2(after.value(it.key()) == it.value(), qPrintable(line + QStringLiteral(": changed or removed ") + it.key()));
            ++codes[p.exitCode()];
        }
        qInfo("%d command lines in %.1f s: exit 0 x%d, 1 x%d, 2 x%d", done, clock.elapsed() / 1000.0, codes.value(0), codes.value(1),
              codes.value(2));
        QVERIFY(done >= 20);  // a run that did next to nothing proves nothing
    }
};

QTEST_GUILESS_MAIN(CliFuzz)
#include "test_cli_fuzz.moc"
