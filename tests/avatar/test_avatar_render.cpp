// Offscreen renders of the bundled head, checked by their pixels. Needs an X display (the suite
// runs under xvfb-run); without one the tests skip, except the one that checks the refusal.

#include "test_support.h"
#include "core/avatar/bundled_avatar.h"
#include "core/avatar/gltf_loader.h"
#include "core/render/avatar_scene.h"
#include "core/render/offscreen_renderer.h"

#include <QTest>
#include <opencv2/imgproc.hpp>

using namespace aubs;
using namespace aubs::avatar;
using namespace aubs::render;

namespace {

FacePose with(const QString &name, float value)
{
    FacePose p;
    setChannel(p, name, value);
    return p;
}

// Mean absolute grey difference of two images inside a square of half-size r around c.
double meanDifference(const cv::Mat &a, const cv::Mat &b, Eigen::Vector2f c, int r)
{
    const cv::Rect box = cv::Rect(int(c.x()) - r, int(c.y()) - r, 2 * r, 2 * r) & cv::Rect(0, 0, a.cols, a.rows);
    cv::Mat ga, gb, d;
    cv::cvtColor(a(box), ga, cv::COLOR_BGR2GRAY);
    cv::cvtColor(b(box), gb, cv::COLOR_BGR2GRAY);
    cv::absdiff(ga, gb, d);
    return cv::mean(d)[0];
}

Eigen::Vector3f nodePosition(const Avatar &a, const QString &name)
{
    for (const Node &n : a.nodes)
        if (n.name == name)
            return n.world.translation();
    return Eigen::Vector3f::Zero();
}

}  // namespace

class TestAvatarRender : public QObject {
    Q_OBJECT

    Avatar m_head;
    QString m_noDisplay;
    // Face landmarks of the bundled head, from its eye nodes.
    Eigen::Vector3f m_leftEye, m_rightEye, m_mouth, m_forehead;

private slots:
    void initTestCase()
    {
        m_head = loadAvatar(bundledAvatarPath());
        m_leftEye = nodePosition(m_head, QStringLiteral("eyeLeft"));
        m_rightEye = nodePosition(m_head, QStringLiteral("eyeRight"));
        const float iod = (m_leftEye - m_rightEye).norm();
        const Eigen::Vector3f between = 0.5f * (m_leftEye + m_rightEye);
        m_mouth = between + Eigen::Vector3f(0, -1.05f * iod, 0.3f * iod);
        m_forehead = between + Eigen::Vector3f(0, 0.9f * iod, 0.1f * iod);
        canRenderOffscreen(&m_noDisplay);
    }

    void init()
    {
        if (!m_noDisplay.isEmpty() && QByteArray(QTest::currentTestFunction()) != "refusesWithoutDisplay")
            AUBS_SKIP_UNLESS_CI(qPrintable(QStringLiteral("no X display for offscreen rendering: %1").arg(m_noDisplay)));
    }

    void jawOpenChangesTheMouthNotTheForehead()
    {
        OffscreenRenderer r(m_head, 1, 400, 400);
        const cv::Mat neutral = r.render({FacePose{}});
        const cv::Mat open = r.render({with(QStringLiteral("jawOpen"), 1.f)});
        QCOMPARE(neutral.cols, 400);
        QCOMPARE(neutral.type(), CV_8UC3);
        const double mouth = meanDifference(neutral, open, r.project(m_mouth), 30);
        const double forehead = meanDifference(neutral, open, r.project(m_forehead), 30);
        QVERIFY2(mouth > 15.0, qPrintable(QString::number(mouth)));
        QVERIFY2(forehead < 1.0, qPrintable(QString::number(forehead)));
        // And the face is there: the middle of the image is not the background.
        const cv::Vec3b centre = neutral.at<cv::Vec3b>(200, 200);
        QVERIFY(std::abs(int(centre[2]) - int(centre[0])) > 20);  // skin is redder than blue
    }

    void eyeBlinkLeftClosesTheCharactersLeftEye()
    {
        OffscreenRenderer r(m_head, 1, 400, 400);
        const Eigen::Vector2f left = r.project(m_leftEye), right = r.project(m_rightEye);
        QVERIFY(left.x() > 200 && right.x() < 200);  // front view: the character's left is image right
        const cv::Mat neutral = r.render({FacePose{}});
        const cv::Mat blink = r.render({with(QStringLiteral("EyeBlinkLeft"), 1.f)});
        const double dl = meanDifference(neutral, blink, left, 14), dr = meanDifference(neutral, blink, right, 14);
        QVERIFY2(dl > 10.0 && dr < 1.0, qPrintable(QStringLiteral("left %1 right %2").arg(dl).arg(dr)));
        // Closed: the dark iris and pupil under the lid are gone from the left eye.
        auto darkPixels = [](const cv::Mat &img, Eigen::Vector2f c) {
            cv::Mat g;
            cv::cvtColor(img(cv::Rect(int(c.x()) - 10, int(c.y()) - 6, 20, 12)), g, cv::COLOR_BGR2GRAY);
            return cv::countNonZero(g < 70);
        };
        QVERIFY(darkPixels(neutral, left) > 10);
        QVERIFY2(darkPixels(blink, left) < darkPixels(neutral, left) / 3, "the left eye is still open");
    }

    void sideBySideViewsShareOneCamera()
    {
        OffscreenRenderer r(m_head, 2, 300, 300);
        r.setCameraPreset(CameraPreset::ThreeQuarter);
        const FacePose smile = with(QStringLiteral("mouthSmileLeft"), 1.f);
        const cv::Mat img = r.render({smile, smile});
        QCOMPARE(img.cols, 600);
        cv::Mat d;
        cv::absdiff(img(cv::Rect(0, 0, 300, 300)), img(cv::Rect(300, 0, 300, 300)), d);
        QCOMPARE(cv::countNonZero(d.reshape(1) > 2), 0);
        const cv::Mat other = r.render({smile, FacePose{}});
        cv::absdiff(other(cv::Rect(0, 0, 300, 300)), other(cv::Rect(300, 0, 300, 300)), d);
        QVERIFY(cv::countNonZero(d.reshape(1) > 2) > 100);
    }

    void errorOverlayColoursTheMouthRed()
    {
        OffscreenRenderer r(m_head, 2, 400, 400, Layout::ErrorOverlay);
        const cv::Mat img = r.render({FacePose{}, with(QStringLiteral("jawOpen"), 1.f)});
        QCOMPARE(img.cols, 400);  // the reference is not drawn
        const Eigen::Vector2f chin = r.project(m_mouth + Eigen::Vector3f(0, -0.035f, 0.01f));
        const Eigen::Vector2f forehead = r.project(m_forehead);
        const cv::Vec3b c = img.at<cv::Vec3b>(int(chin.y()), int(chin.x()));
        const cv::Vec3b f = img.at<cv::Vec3b>(int(forehead.y()), int(forehead.x()));
        QVERIFY2(c[2] > c[0] + 60, "the moved chin is not red");          // BGR
        QVERIFY2(f[0] > f[2] + 60, "the unmoved forehead is not blue");
    }

    void headYawTurnsTheHead()
    {
        OffscreenRenderer r(m_head, 1, 300, 300);
        const cv::Mat front = r.render({FacePose{}});
        const cv::Mat turned = r.render({with(QStringLiteral("HeadYaw"), 0.5f)});
        cv::Mat d;
        cv::absdiff(front, turned, d);
        QVERIFY(cv::mean(d)[0] > 5.0);
    }

    void figureOnePutsTheVideoFrameFirst()
    {
        OffscreenRenderer r(m_head, 2, 200, 200);
        const cv::Mat frame(100, 150, CV_8UC3, cv::Scalar(0, 255, 0));
        const cv::Mat fig = renderFigureOne(r, frame, FacePose{}, with(QStringLiteral("jawOpen"), 1.f));
        QCOMPARE(fig.rows, 200);
        QCOMPARE(fig.cols, 300 + 400);
        QCOMPARE(fig.at<cv::Vec3b>(100, 10), cv::Vec3b(0, 255, 0));
    }

    void refusesWithoutDisplay()
    {
        const QByteArray saved = qgetenv("DISPLAY");
        qunsetenv("DISPLAY");
        QString reason;
        QVERIFY(!canRenderOffscreen(&reason));
        QVERIFY(reason.contains(QLatin1String("xvfb-run")));
        QVERIFY_THROWS_EXCEPTION(RenderUnavailable, OffscreenRenderer(m_head, 1, 100, 100));
        if (!saved.isEmpty())
            qputenv("DISPLAY", saved);
    }
};

QTEST_GUILESS_MAIN(TestAvatarRender)
#include "test_avatar_render.moc"
