// `aubs report` end to end: on the paper's files (skips without ../shared) and on a long generated
// pair; HTML, PDF and data folder written, headless (the test environment sets QT_QPA_PLATFORM=offscreen).

#include "cli_support.h"
#include "test_support.h"

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <cmath>

namespace {

// A plain three-shape CSV of `frames` rows: jawOpen between 0.2 and 0.4 except one spike to 1.0
// and one dip to 0.0 (ground truth only), the other shapes slow waves.
QByteArray longTrack(int frames, bool groundTruth)
{
    QByteArray csv = "JawOpen,MouthFunnel,EyeBlinkLeft\n";
    csv.reserve(frames * 24);
    for (int i = 0; i < frames; ++i) {
        double jaw = 0.3 + 0.1 * std::sin(i * 0.003) + (groundTruth ? 0.0 : 0.02);
        if (groundTruth && i == frames / 3)
            jaw = 1.0;
        if (groundTruth && i == 2 * frames / 3)
            jaw = 0.0;
        csv += QByteArray::number(jaw, 'f', 4) + ',' + QByteArray::number(0.5 + 0.4 * std::sin(i * 0.0011), 'f', 4) + ',' +
               QByteArray::number(0.1 * (i % 600 < 20), 'f', 4) + '\n';
    }
    return csv;
}

// The y coordinates of the first polyline (the ground truth) of the chart titled `title`.
std::vector<double> groundTruthYs(const QByteArray &html, const QByteArray &title)
{
    const qsizetype chart = html.indexOf(">" + title + "</text>");
    const qsizetype points = html.indexOf("points=\"", chart);
    if (chart < 0 || points < 0)
        return {};
    const qsizetype end = html.indexOf('"', points + 8);
    std::vector<double> ys;
    for (const QByteArray &xy : html.mid(points + 8, end - points - 8).split(' '))
        ys.push_back(xy.split(',').value(1).toDouble());
    return ys;
}

}  // namespace

class TestReportCli : public QObject {
    Q_OBJECT
private slots:
    void reportOnThePapersFiles()
    {
        AUBS_REQUIRE_SHARED(gt, "data/paper/whole_test_dataset");
        AUBS_REQUIRE_SHARED(pred, "data/paper/GRUNetPack_RMSELoss_whole");
        QTemporaryDir dir;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove("QT_QPA_PLATFORM");  // the command must pick the offscreen platform itself
        env.remove("DISPLAY");
        const aubs::test::CliRun r = aubs::test::runAubs({"report", "--gt", gt, "--pred", "GRUNetPack=" + pred, "--out", dir.filePath("r.html"),
                                                          "--shapes", "jawOpen,mouthFunnel", "--bootstrap", "100"},
                                                         120000, env);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QFile html(dir.filePath("r.html")), pdf(dir.filePath("r.pdf"));
        QVERIFY(html.open(QIODevice::ReadOnly));
        const QByteArray h = html.readAll();
        QVERIFY(h.contains(">0.0340</td>"));  // the six recordings' mean RMSE, as SOURCES.md gives it
        QVERIFY(h.contains(">0.5192</td>"));
        QVERIFY(pdf.open(QIODevice::ReadOnly));
        QVERIFY(pdf.read(5) == "%PDF-");
        QVERIFY(pdf.size() > 50000);
        QVERIFY(QFile::exists(dir.filePath("r-data/shapes.csv")));
    }

    // A recording of 300,000 frames (83 minutes at 60 Hz): the plots are decimated to their pixel
    // columns, so the HTML stays at a few hundred kB (before, 100,000 frames of 52 shapes made
    // 861 MB), and the jawOpen curve still reaches the one-frame spike and dip.
    void longRecordingGivesABoundedReport()
    {
        QTemporaryDir dir;
        const int frames = 300'000;
        for (const auto &[name, gt] : {std::pair{"gt.csv", true}, std::pair{"pred.csv", false}}) {
            QFile f(dir.filePath(name));
            QVERIFY(f.open(QIODevice::WriteOnly));
            QVERIFY(f.write(longTrack(frames, gt)) > 0);
        }
        const aubs::test::CliRun r =
            aubs::test::runAubs({"report", "--gt", dir.filePath("gt.csv"), "--pred", "GRU=" + dir.filePath("pred.csv"), "--out",
                                 dir.filePath("not/yet/there/r.html"), "--shapes", "jawOpen", "--bootstrap", "10"},
                                600000);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QFile html(dir.filePath("not/yet/there/r.html"));  // --out's missing folders were made
        QVERIFY(html.open(QIODevice::ReadOnly));
        QVERIFY2(html.size() < 2'000'000, qPrintable(QString::number(html.size())));
        QVERIFY(QFileInfo(dir.filePath("not/yet/there/r.pdf")).size() < 8'000'000);
        const std::vector<double> ys = groundTruthYs(html.readAll(), "jawOpen");
        QVERIFY(ys.size() > 500 && ys.size() < 5000);
        // The chart's plot spans y 34 (its top, 1.0) to 180 (its bottom, 0.0): see lineChartSvg.
        QCOMPARE(*std::min_element(ys.begin(), ys.end()), 34.0);
        QCOMPARE(*std::max_element(ys.begin(), ys.end()), 180.0);
    }

    void outOntoAFolderIsRefusedFirst()
    {
        QTemporaryDir dir;
        const aubs::test::CliRun r = aubs::test::runAubs({"report", "--gt", dir.filePath("missing.csv"), "--pred",
                                                          "GRU=" + dir.filePath("missing2.csv"), "--out", dir.path()});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("is a folder"), r.err.constData());
    }
};


QTEST_GUILESS_MAIN(TestReportCli)
#include "test_report_cli.moc"
