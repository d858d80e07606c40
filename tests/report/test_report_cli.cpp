// `aubs report` on the paper's files (skips without ../shared): HTML, PDF and data folder written,
// headless (the test environment sets QT_QPA_PLATFORM=offscreen; the command would choose it too).

#include "cli_support.h"
#include "test_support.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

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
        QVERIFY(h.contains("0.0340 ["));  // the six recordings' mean RMSE, as SOURCES.md gives it
        QVERIFY(h.contains("0.5192 ["));
        QVERIFY(pdf.open(QIODevice::ReadOnly));
        QVERIFY(pdf.read(5) == "%PDF-");
        QVERIFY(pdf.size() > 50000);
        QVERIFY(QFile::exists(dir.filePath("r-data/shapes.csv")));
    }
};

QTEST_GUILESS_MAIN(TestReportCli)
#include "test_report_cli.moc"
