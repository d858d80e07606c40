// bench_avatar_view: frames per second of the studio's avatar view (VTK in a Qt 6 QOpenGLWidget)
// at 800x800 with one head whose 52 weights all change every frame. Needs an X display (xvfb-run).
//   1. painted: morph update + VTK render + blit, each frame painted synchronously with repaint();
//   2. presented: as the studio drives it (a new pose, update(), the event loop), the next pose
//      only once the last frame was swapped to the window (QOpenGLWidget::frameSwapped): frames
//      that reach the screen per second, and how many pose changes did not;
//   3. then the window's pixels as the X server holds them (QScreen::grabWindow) against the
//      widget's framebuffer: what was swapped is what is on the screen.
//
// With --window, the view sits inside a top-level window of that size, as in the studio's main
// window, where every frame of the view makes Qt compose the whole window again.
//
//   bench_avatar_view [--frames N] [--size WxH] [--window WxH]

#include "core/avatar/face_pose.h"
#include "core/render/offscreen_renderer.h"
#include "widgets/avatar/avatar_view.h"

#include <QApplication>
#include <QEventLoop>
#include <QScreen>
#include <QSurfaceFormat>
#include <QTest>
#include <QTimer>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

int main(int argc, char **argv)
{
    if (!aubs::render::canRenderOffscreen()) {
        std::printf("bench_avatar_view: skipped, no X display (run under xvfb-run)\n");
        return 0;
    }
    qputenv("QT_QPA_PLATFORM", "xcb");
    QSurfaceFormat::setDefaultFormat(aubs::VtkGlWidget::vtkSurfaceFormat());
    QApplication app(argc, argv);
    int frames = 200;
    QSize size(800, 800), window;
    const QStringList args = app.arguments();
    const auto parseSize = [](const QString &text) {
        return QSize(text.section(QLatin1Char('x'), 0, 0).toInt(), text.section(QLatin1Char('x'), 1, 1).toInt());
    };
    for (int i = 1; i + 1 < args.size(); i += 2) {
        if (args[i] == QLatin1String("--frames")) frames = args[i + 1].toInt();
        else if (args[i] == QLatin1String("--size")) size = parseSize(args[i + 1]);
        else if (args[i] == QLatin1String("--window")) window = parseSize(args[i + 1]);
    }
    const int width = size.width(), height = size.height();
    QWidget top;
    aubs::AvatarView view(window.isValid() ? &top : nullptr);
    view.resize(size);
    QWidget *shown = &view;
    if (window.isValid()) {
        top.resize(window);
        shown = &top;
    }
    shown->show();
    if (!QTest::qWaitForWindowExposed(shown) || !view.unavailableReason().isEmpty()) {
        std::printf("bench_avatar_view: the view cannot render here: %s\n", qPrintable(view.unavailableReason()));
        return 1;
    }
    auto pose = [](int f) {
        aubs::avatar::FacePose p;
        for (size_t i = 0; i < p.weights.size(); ++i)
            p.weights[i] = 0.05f + 0.3f * float(0.5 + 0.5 * std::sin(0.07 * f + 0.9 * double(i)));
        return p;
    };
    view.setPoses({pose(0)});
    view.repaint();  // shaders and buffers
    const auto cpuNowMs = [] {
        timespec t{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
        return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
    };
    const double cpu0 = cpuNowMs();
    const auto t0 = std::chrono::steady_clock::now();
    for (int f = 1; f <= frames; ++f) {
        view.setPoses({pose(f)});
        view.repaint();
    }
    const double wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const double cpuMs = cpuNowMs() - cpu0;
    if (window.isValid())
        std::printf("in a %dx%d window\n", window.width(), window.height());
    std::printf("avatar view %dx%d, one head, 52 weights changing every frame: %.1f ms wall per frame = %.1f fps; "
                "%.1f ms CPU per frame (all threads)\n", width, height, wallMs / frames, 1000.0 * frames / wallMs,
                cpuMs / frames);

    // Waits in the event loop (not spinning, which would take a core from llvmpipe's threads).
    int swapped = 0;
    QEventLoop loop;
    QObject::connect(&view, &QOpenGLWidget::frameSwapped, [&] {
        ++swapped;
        loop.quit();
    });
    QTimer giveUp;  // for a frame that never comes
    giveUp.setSingleShot(true);
    giveUp.setInterval(1000);
    QObject::connect(&giveUp, &QTimer::timeout, &loop, &QEventLoop::quit);
    int missed = 0;
    const double cpu1 = cpuNowMs();
    const auto t1 = std::chrono::steady_clock::now();
    for (int f = frames + 1; f <= 2 * frames; ++f) {
        const int wanted = swapped + 1;
        view.setPoses({pose(f)});  // calls update(), as the session's clock does
        giveUp.start();
        if (swapped < wanted)
            loop.exec();
        missed += swapped < wanted;
    }
    const double presentedMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
    const double presentedCpuMs = cpuNowMs() - cpu1;
    std::printf("presented (update(), event loop, frameSwapped): %.1f ms per frame = %.1f fps, %.1f ms CPU per frame; "
                "%d of %d pose changes not swapped to the window within 1 s\n",
                presentedMs / frames, 1000.0 * frames / presentedMs, presentedCpuMs / frames, missed, frames);

    // The X server's copy of the window against the widget's own last frame.
    const QImage screen =
        view.screen()->grabWindow(shown->winId(), 0, 0, width, height).toImage().convertToFormat(QImage::Format_RGB32);
    const QImage mine = view.grabFramebuffer().convertToFormat(QImage::Format_RGB32).scaled(screen.size());
    // Two blank images would match too: the share of skin-coloured pixels (red well above blue;
    // the background's grey gradient has them equal) says the face is in the grab.
    double diff = 0;
    qint64 face = 0;
    for (int y = 0; y < screen.height(); ++y)
        for (int x = 0; x < screen.width(); ++x) {
            const QRgb a = screen.pixel(x, y), b = mine.pixel(x, y);
            diff += std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) + std::abs(qBlue(a) - qBlue(b));
            face += qRed(a) > qBlue(a) + 30;
        }
    diff /= 3.0 * screen.width() * screen.height();
    std::printf("screen grab %dx%d against the widget's framebuffer: mean |difference| %.2f of 255; face (skin-coloured) "
                "on %.1f%% of it\n", screen.width(), screen.height(), diff, 100.0 * double(face) / (screen.width() * screen.height()));
    return missed == 0 ? 0 : 1;
}
