// `aubs inspect` and `aubs render` on a generated full-body figure (a big body, a small morphing
// head, as a Ready Player Me avatar is laid out): the description of its meshes and ARKit
// mapping, the neutral pose rendered without --set or --weights, framed on the face by default
// and on the whole figure with --framing full. Rendering needs an X display (xvfb-run).

#include "gltf_fixture.h"
#include "cli_support.h"
#include "test_support.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <opencv2/imgcodecs.hpp>

namespace {

// Shares of the image that are the head's red and the body's blue.
std::pair<double, double> redAndBlue(const QString &png)
{
    const cv::Mat image = cv::imread(png.toStdString(), cv::IMREAD_COLOR);  // BGR
    int red = 0, blue = 0;
    for (int y = 0; y < image.rows; ++y)
        for (int x = 0; x < image.cols; ++x) {
            const cv::Vec3b c = image.at<cv::Vec3b>(y, x);
            if (c[2] > 120 && c[1] < 80 && c[0] < 80)
                ++red;
            else if (c[0] > 120 && c[2] < 90 && c[1] < 130)
                ++blue;
        }
    const double n = std::max(1.0, double(image.cols) * image.rows);
    return {red / n, blue / n};
}

}  // namespace

class TestAvatarCli : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_figure;

private slots:
    void initTestCase()
    {
        m_figure = m_dir.filePath("figure.glb");
        aubs::test::writeGltf(m_figure, aubs::test::fullBodyFigure(), true);
    }

    void inspectDescribesTheAvatar()
    {
        const aubs::test::CliRun r = aubs::test::runAubs({"inspect", "--json", m_figure});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).array().first().toObject();
        QCOMPARE(o["format"].toString(), QString("gltf"));
        QCOMPARE(o["meshes"].toArray().size(), 2);
        QCOMPARE(o["vertices"].toInt(), 100 + 25);
        QCOMPARE(o["morph_targets"].toInt(), 2);
        QCOMPARE(o["arkit_shapes"].toInt(), 2);
        QCOMPARE(o["mapping"].toObject()["EyeBlink_L"].toString(), QString("eyeBlinkLeft"));
        QCOMPARE(o["missing_shapes"].toArray().size(), 50);
        QVERIFY(o["missing_shapes"].toArray().contains(QJsonValue("tongueOut")));
        QVERIFY(o["figure"].toBool());
        QVERIFY(qAbs(o["face_size"].toArray()[1].toDouble() - 0.2) < 1e-5);

        const aubs::test::CliRun text = aubs::test::runAubs({"inspect", m_figure});
        QVERIFY2(text.exitCode == 0, text.err.constData());
        QVERIFY2(text.out.contains("2 of 52 shapes driven") && text.out.contains("EyeBlink_L -> eyeBlinkLeft") &&
                     text.out.contains("Head: 25 vertices, 2 morph targets (2 ARKit)"),
                 text.out.constData());
    }

    void rendersTheNeutralPoseFramedOnTheFace()
    {
        if (qEnvironmentVariableIsEmpty("DISPLAY"))
            AUBS_SKIP_UNLESS_CI("no X display for offscreen rendering (run under xvfb-run)");
        const QString face = m_dir.filePath("face.png"), full = m_dir.filePath("full.png");
        aubs::test::CliRun r = aubs::test::runAubs({"render", "--avatar", m_figure, "--size", "200x200", "--out", face});
        QVERIFY2(r.exitCode == 0, r.err.constData());  // neither --set nor --weights: the neutral pose
        r = aubs::test::runAubs({"render", "--avatar", m_figure, "--size", "200x200", "--framing", "full", "--out", full});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const auto [faceRed, faceBlue] = redAndBlue(face);
        const auto [fullRed, fullBlue] = redAndBlue(full);
        // Framed on the face, the head fills much of the view; the whole figure makes it a dot
        // above a large body.
        QVERIFY2(faceRed > 0.2, qPrintable(QString::number(faceRed)));
        QVERIFY2(fullRed < 0.03 && fullBlue > 0.3, qPrintable(QString("%1 %2").arg(fullRed).arg(fullBlue)));
        // The presets turn about the head: seen at 35 degrees, the (flat) head is still in the middle.
        const QString threeQuarter = m_dir.filePath("three-quarter.png");
        r = aubs::test::runAubs({"render", "--avatar", m_figure, "--size", "200x200", "--camera", "three-quarter", "--out", threeQuarter});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(redAndBlue(threeQuarter).first > 0.1);
        r = aubs::test::runAubs({"render", "--avatar", m_figure, "--framing", "waist", "--out", face});
        QCOMPARE(r.exitCode, 2);
    }
};

QTEST_GUILESS_MAIN(TestAvatarCli)
#include "test_avatar_cli.moc"
