// Annotations as evaluation windows of a metrics run: two generated recordings whose prediction
// error is 0.01 in the first second and 0.05 in the second, an .eaf per recording with a
// "speech" tier (label calm for [0, 1) s, loud for [1, 2) s) and a "lost" tier ([0.5, 0.75) s).
// Excluding "lost" leaves 105 of 120 frames; scored by label, calm has the small error on 45
// frames and loud the large one on 60. A restriction without an .eaf, and a tier the file lacks,
// are reported per recording, naming the file.

#include "annotation_test_support.h"
#include "core/annotation/eaf.h"
#include "core/annotation/recording_windows.h"
#include "core/io/file_error.h"
#include "core/metrics/metrics_run.h"
#include "core/model/vocabulary.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

using namespace aubs;
using namespace aubs::annotation;
using aubs::annotation::test::span;

namespace {

constexpr int kFrames = 120;  // 2 s at the plain format's 60 Hz

void writeCsv(const QString &path, bool prediction)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    QStringList header;
    for (const QString &n : vocab::arkitLiveLinkOrder())
        header << vocab::liveLinkName(n);
    f.write(header.join(',').toUtf8() + '\n');
    for (int i = 0; i < kFrames; ++i) {
        const double error = prediction ? (i < 60 ? 0.01 : 0.05) : 0.0;
        QStringList row;
        for (int c = 0; c < 52; ++c)
            row << QString::number(0.25 + 0.001 * c + error, 'g', 10);
        f.write(row.join(',').toUtf8() + '\n');
    }
}

void writeAnnotations(const QString &path)
{
    AnnotationSet set;
    Tier speech(QStringLiteral("speech"));
    speech.insert(span(0.0, 1.0, QStringLiteral("calm")));
    speech.insert(span(1.0, 2.0, QStringLiteral("loud")));
    set.addTier(speech);
    Tier lost(QStringLiteral("lost"));
    lost.insert(span(0.5, 0.75, QStringLiteral("tracking lost")));
    set.addTier(lost);
    writeEaf(set, path);
}

metrics::MetricsRequest request(const QTemporaryDir &dir, const WindowRequest &windows)
{
    metrics::MetricsRequest r;
    r.pairing.groundTruthPath = dir.filePath(QStringLiteral("gt"));
    r.pairing.predictions.push_back({QStringLiteral("model"), dir.filePath(QStringLiteral("pred")), {}});
    r.bootstrap.resamples = 0;
    r.attachWindows = annotationWindows(windows);
    return r;
}

double paperRmse(double error) { return std::sqrt(error * error + metrics::kPaperRmseEpsilon); }

}  // namespace

class TestRecordingWindows : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        for (const char *sub : {"gt", "pred", "eaf"})
            QVERIFY(QDir(m_dir.path()).mkpath(QLatin1String(sub)));
        for (const QString &key : {QStringLiteral("p1!high!s1"), QStringLiteral("p2!low!s2")}) {
            writeCsv(m_dir.filePath(QStringLiteral("gt/%1.csv").arg(key)), false);
            writeCsv(m_dir.filePath(QStringLiteral("pred/_pred_%1.csv").arg(key)), true);
        }
        writeAnnotations(m_dir.filePath(QStringLiteral("eaf/p1!high!s1.eaf")));
        writeAnnotations(m_dir.filePath(QStringLiteral("eaf/p2!low!s2.eaf")));
    }

    void excludesAndScoresByLabel()
    {
        WindowRequest w;
        w.annotationsPath = m_dir.filePath(QStringLiteral("eaf"));
        w.exclude = {parseSelection(QStringLiteral("lost"))};
        w.byLabelTier = QStringLiteral("speech");
        const metrics::MetricsRun run = runMetrics(request(m_dir, w), {});
        QVERIFY(run.result.failures.empty());
        QCOMPARE(run.result.recordings.size(), size_t(2));
        for (const metrics::RecordingMetrics &m : run.result.recordings) {
            QCOMPARE(m.frames, kFrames - 15);  // frames 30..44 lie in [0.5, 0.75) s
            QCOMPARE(m.labels.size(), size_t(2));
            QCOMPARE(m.labels[0].label, QStringLiteral("calm"));
            QCOMPARE(m.labels[0].frames, 45);
            QVERIFY(std::abs(m.labels[0].scores.rmse - paperRmse(0.01)) < 1e-6);
            QCOMPARE(m.labels[1].label, QStringLiteral("loud"));
            QCOMPARE(m.labels[1].frames, 60);
            QVERIFY(std::abs(m.labels[1].scores.rmse - paperRmse(0.05)) < 1e-6);
        }
        QCOMPARE(run.labels.size(), size_t(2));
        QCOMPARE(run.labels[1].label, QStringLiteral("loud"));
        QCOMPARE(run.labels[1].recordings, 2);
        QCOMPARE(run.labels[1].frames, qint64(120));
        QVERIFY(std::abs(run.labels[1].mean.mae - 0.05) < 1e-6);
    }

    void includeKeepsOnlyThoseFrames()
    {
        WindowRequest w;
        w.annotationsPath = m_dir.filePath(QStringLiteral("eaf"));
        w.include = {parseSelection(QStringLiteral("speech:loud"))};
        const metrics::MetricsRun run = runMetrics(request(m_dir, w), {});
        QCOMPARE(run.result.recordings.size(), size_t(2));
        QCOMPARE(run.result.recordings[0].frames, 60);
        QVERIFY(std::abs(run.result.recordings[0].overall.mae - 0.05) < 1e-6);
        QVERIFY(run.labels.empty());
    }

    void problemsArePerRecordingAndNameTheFile()
    {
        QTemporaryDir one;
        const QString eaf = one.filePath(QStringLiteral("p1!high!s1.eaf"));
        QVERIFY(QFile::copy(m_dir.filePath(QStringLiteral("eaf/p1!high!s1.eaf")), eaf));
        WindowRequest w;
        w.annotationsPath = one.path();
        w.include = {parseSelection(QStringLiteral("speech"))};
        metrics::MetricsRun run = runMetrics(request(m_dir, w), {});
        QCOMPARE(run.result.recordings.size(), size_t(1));  // p2 has no .eaf: left out, said why
        QCOMPARE(run.result.failures.size(), size_t(1));
        QVERIFY(run.result.failures[0].message.contains(QStringLiteral("p2!low!s2")));

        w.include.clear();
        w.byLabelTier = QStringLiteral("coder 2");
        run = runMetrics(request(m_dir, w), {});
        QCOMPARE(run.result.recordings.size(), size_t(1));  // p2: no .eaf, scored whole, no labels
        QVERIFY(run.result.recordings[0].labels.empty());
        QCOMPARE(run.result.failures.size(), size_t(1));
        QCOMPARE(run.result.failures[0].path, eaf);
        QVERIFY(run.result.failures[0].message.contains(QStringLiteral("speech, lost")));

        w.annotationsPath = one.filePath(QStringLiteral("missing"));
        QVERIFY_THROWS_EXCEPTION(FileError, annotationWindows(w));
    }

private:
    QTemporaryDir m_dir;
};

QTEST_GUILESS_MAIN(TestRecordingWindows)
#include "test_recording_windows.moc"
