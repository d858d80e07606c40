// The avatar panel in a window: it follows the session's tracks and clock, switches modes and
// presets, and where OpenGL is unavailable (QT_QPA_PLATFORM=offscreen without GLX) it shows a
// message instead of crashing.

#include "test_support.h"
#include "core/render/offscreen_renderer.h"
#include "widgets/avatar/avatar_panel.h"
#include "widgets/avatar/avatar_view.h"
#include "widgets/session/session.h"

#include <QApplication>
#include <QLabel>
#include <QSurfaceFormat>
#include <QTest>

using namespace aubs;

namespace {

std::shared_ptr<const Track> jawTrack(float amplitude)
{
    const int n = 30;
    ChannelMatrix values(n, 2);
    for (int i = 0; i < n; ++i) {
        values(i, 0) = amplitude * float(i) / n;  // jawOpen ramps up
        values(i, 1) = 0.f;
    }
    return std::make_shared<Track>(QStringList{QStringLiteral("jawOpen"), QStringLiteral("eyeBlinkLeft")}, values,
                                   regularTimestamps(n, 30.0), 30.0, TrackKind::BlendShapes);
}

}  // namespace

class TestAvatarView : public QObject {
    Q_OBJECT

private slots:
    void panelFollowsTheSession()
    {
        Session session;
        RecordingTrack gt;
        gt.name = QStringLiteral("ground truth");
        gt.role = TrackRole::GroundTruth;
        gt.track = jawTrack(1.f);
        QVERIFY(session.addTrack(gt) >= 0);
        RecordingTrack pred = gt;
        pred.name = QStringLiteral("prediction");
        pred.role = TrackRole::Prediction;
        pred.track = jawTrack(0.5f);
        QVERIFY(session.addTrack(pred) >= 0);

        AvatarPanel panel(session);
        panel.resize(600, 400);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        if (!panel.view()) {
            const QLabel *message = panel.findChild<QLabel *>();
            QVERIFY(message && !message->text().isEmpty());
            AUBS_SKIP_UNLESS_CI(qPrintable(QStringLiteral("no OpenGL here; the panel says: %1").arg(message->text())));
        }
        AvatarView *view = panel.view();
        QVERIFY(view->avatar());
        QCOMPARE(view->shownViews(), 2);  // ground truth and prediction side by side
        session.clock()->setTime(0.9);
        QTest::qWait(50);
        if (qEnvironmentVariableIsSet("AUBS_AVATAR_SCREENSHOT_PAUSE_MS"))  // for a screenshot of the panel
            QTest::qWait(qEnvironmentVariableIntValue("AUBS_AVATAR_SCREENSHOT_PAUSE_MS"));
        view->setMode(AvatarView::Mode::ErrorOverlay);
        QCOMPARE(view->shownViews(), 1);  // only the prediction, coloured by its error
        view->setCameraPreset(render::CameraPreset::Profile);
        QTest::mouseMove(view, QPoint(100, 100));
        QTest::qWait(50);
        // Removing the prediction leaves one avatar.
        QVERIFY(session.removeTrack(1));
        view->setMode(AvatarView::Mode::SideBySide);
        QCOMPARE(view->shownViews(), 1);
    }

    void viewTakesPosesDirectly()
    {
        if (!VtkGlWidget::openGLAvailable())
            AUBS_SKIP_UNLESS_CI("no OpenGL here");
        AvatarView view;
        avatar::FacePose a, b, c;
        avatar::setChannel(b, QStringLiteral("jawOpen"), 1.f);
        view.setPoses({a, b, c});
        view.resize(600, 300);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        QCOMPARE(view.shownViews(), 3);
        QString error;
        QVERIFY(!view.loadAvatar(QStringLiteral("/nonexistent/head.glb"), &error));
        QVERIFY(error.contains(QLatin1String("head.glb")));
        QVERIFY(view.avatar());  // the previous avatar stays
    }
};

int main(int argc, char **argv)
{
    // The suite runs with QT_QPA_PLATFORM=offscreen, which cannot show a QOpenGLWidget; where an X
    // display is reachable (xvfb-run) use it, so that the real view is exercised.
    if (qgetenv("QT_QPA_PLATFORM") == "offscreen" && render::canRenderOffscreen())
        qputenv("QT_QPA_PLATFORM", "xcb");
    QSurfaceFormat::setDefaultFormat(VtkGlWidget::vtkSurfaceFormat());  // before the application
    QApplication app(argc, argv);
    TestAvatarView test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_avatar_view.moc"
