// The report end to end on generated files: every section present, the HTML self-contained, the
// data folder holding every number, hashes that match the inputs, and the lag table reader.

#include "core/io/file_error.h"
#include "core/metrics/metrics_run.h"
#include "core/model/vocabulary.h"
#include "core/report/metrics_report.h"

#include <QCryptographicHash>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace aubs;
using namespace aubs::report;

namespace {

void writeCsv(const QString &path, int frames, double phase)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    QStringList header;
    for (const QString &n : vocab::arkitLiveLinkOrder())
        header << vocab::liveLinkName(n);
    f.write(header.join(',').toUtf8() + "\n");
    for (int i = 0; i < frames; ++i) {
        QStringList row;
        for (int c = 0; c < 52; ++c)
            row << QString::number(c % 5 == 0 ? 0.0 : 0.5 + 0.4 * std::sin(0.05 * i * (1 + c % 3) + phase), 'g', 8);
        f.write(row.join(',').toUtf8() + "\n");
    }
}

QByteArray read(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace

class TestMetricsReport : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    metrics::MetricsRequest m_request;
    metrics::MetricsRun m_run;

private slots:
    void initTestCase()
    {
        QDir(m_dir.path()).mkdir("gt");
        QDir(m_dir.path()).mkdir("pred");
        const char *keys[] = {"P1!high!EMOTION100_001", "P1!low!vowel_4", "P2!high!vowel_0"};
        for (int k = 0; k < 3; ++k) {
            writeCsv(m_dir.filePath(QStringLiteral("gt/%1.csv").arg(keys[k])), 200 + 40 * k, 0);
            writeCsv(m_dir.filePath(QStringLiteral("pred/_pred_%1.csv").arg(keys[k])), 200 + 40 * k, 0.1 * (k + 1));
        }
        m_request.pairing.groundTruthPath = m_dir.filePath("gt");
        m_request.pairing.predictions = {{"GRU", m_dir.filePath("pred"), {}}};
        m_request.bootstrap.resamples = 200;
        m_run = metrics::runMetrics(m_request, {});
        QCOMPARE(int(m_run.result.recordings.size()), 3);
    }

    void everySectionAndSelfContained()
    {
        ReportOptions o;
        align::LagRow lag;
        lag.participantId = "P1";
        lag.blendshapeScriptId = "P1_ita_high_EMOTION100_001";
        lag.estimate.referenceRateHz = 57.9;
        lag.estimate.targetRateHz = 60.0;
        lag.estimate.referenceSamples = 304;
        lag.estimate.targetSamples = 321;
        lag.estimate.maxLag = -19;
        lag.estimate.delaySeconds = 0.316658275;
        lag.estimate.maxCorr = 0.928;
        o.lag = {lag};
        o.lagSource = m_dir.filePath("gt/P1!high!EMOTION100_001.csv");  // any existing file: provenance hashes it
        const ReportContent c = buildMetricsReport(m_request, m_run, o);
        const QString html = toHtml(c.document);
        for (const char *section : {"Summary", "Per blend shape", "Recordings", "By volume", "By participant",
                                    "Lag between OpenFace and ARKit", "Provenance"})
            QVERIFY2(html.contains(QStringLiteral("<h2>%1</h2>").arg(section)) || html.contains(QStringLiteral("<h3>%1</h3>").arg(section)),
                     section);
        // Median RMSE of the three: the recording with phase 0.2, i.e. P1!low!vowel_4.
        QCOMPARE(c.shownRecording, QStringLiteral("P1!low!vowel_4"));
        QVERIFY(html.contains("Recording P1!low!vowel_4"));
        QVERIFY(html.count("<svg") >= 6);  // curves, heatmap, three bar charts, lag histogram
        // No external resources: every src/href is inline data.
        QVERIFY(!html.contains("src=\"http") && !html.contains("href=\"http") && !html.contains("<script"));
        QVERIFY(!html.contains("<link"));
    }

    void provenanceHashesTheInputs()
    {
        const ReportContent c = buildMetricsReport(m_request, m_run, {});
        QCOMPARE(int(c.provenance.files.size()), 6);
        const InputFile &f = c.provenance.files.front();
        QCOMPARE(f.sha256, QString::fromLatin1(QCryptographicHash::hash(read(f.path), QCryptographicHash::Sha256).toHex()));
        QCOMPARE(f.bytes, qint64(read(f.path).size()));
        QCOMPARE(c.provenance.toolVersion, QStringLiteral(AUBS_VERSION));
        QVERIFY(toHtml(c.document).contains(f.sha256));
    }

    void dataFolderHoldsEveryNumber()
    {
        ReportOptions o;
        const ReportContent c = buildMetricsReport(m_request, m_run, o);
        const QString data = m_dir.filePath("report-data");
        writeReportData(data, m_run, o, c.provenance);
        const QStringList shapes = QString::fromUtf8(read(data + "/shapes.csv")).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(shapes.size(), 1 + 3 * 52);
        QCOMPARE(QString::fromUtf8(read(data + "/recordings.csv")).count('\n'), 4);
        const QJsonObject metrics = QJsonDocument::fromJson(read(data + "/metrics.json")).object();
        QCOMPARE(metrics.value("mean").toObject().value("rmse").toDouble(), m_run.summaries[0].all.mean.rmse);
        QVERIFY(QString::fromUtf8(read(data + "/summary.csv")).contains("GRU,volume,high,paper_mean,2,"));
        QVERIFY(QJsonDocument::fromJson(read(data + "/provenance.json")).object().contains("files"));
    }

    void askedRecordingAndShapes()
    {
        ReportOptions o;
        o.recordingKey = "P2!high!vowel_0";
        o.shapes = {"jawOpen", "mouthSmileLeft"};
        const QString html = toHtml(buildMetricsReport(m_request, m_run, o).document);
        QVERIFY(html.contains("Recording P2!high!vowel_0"));
        QVERIFY(html.contains("jawOpen, mouthSmileLeft (as asked)"));
        o.recordingKey = "nope";
        QVERIFY_THROWS_EXCEPTION(FileError, buildMetricsReport(m_request, m_run, o));
    }

    void lagTableWithThePapersColumns()
    {
        const QString path = m_dir.filePath("lag.csv");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("participant_id,blendshape_scriptID,average_frame_rate_OF,average_frame_rate_ARKIT,n_frames_OF,n_frame_ARKIT,"
                "max_lag,delay_ms,max_corr\n"
                "082b6e2e-1998-5c3c-892f-5cef247522d6,082b6e2e-1998-5c3c-892f-5cef247522d6_ita_high_EMOTION100_001,"
                "57.93499043977055,60.001590042136115,304,321,-19,0.316658275,0.9284598869587031\n");
        f.close();
        const auto rows = align::readLagTable(path);
        QCOMPARE(int(rows.size()), 1);
        QCOMPARE(rows[0].estimate.maxLag, -19);
        QCOMPARE(rows[0].estimate.targetSamples, 321);
        QCOMPARE(rows[0].estimate.delaySeconds, 0.316658275);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("max_lag,delay_ms,max_corr\n-19,x,0.9\n");
        f.close();
        try {
            align::readLagTable(path);
            QFAIL("no error");
        } catch (const FileError &e) {
            QCOMPARE(e.line(), 2);
            QVERIFY(e.message().contains("delay_ms"));
        }
    }
};

QTEST_GUILESS_MAIN(TestMetricsReport)
#include "test_metrics_report.moc"
