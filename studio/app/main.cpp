// aubs-studio: the application. Command line:
//   aubs-studio [--demo] [--open PROJECT_OR_FILE...] [--seek SECONDS] [--size WxH]
//               [--screenshot FILE.png] [--lang en|ja] [--dataset FOLDER] [--raise PANEL...] [FILES...]
// --screenshot renders the window as it would appear (after the video frames are decoded) and exits.
#include "autosave.h"
#include "core/io/atomic_write.h"
#include "core/io/file_error.h"
#include "core/project/project_sources.h"
#include "language.h"
#include "core/i18n/translators.h"
#include "main_window.h"
#include "widgets/avatar/vtk_gl_widget.h"
#include "widgets/dataset/dataset_panel.h"

#include <QSurfaceFormat>

#include <QApplication>
#include <QBuffer>
#include <QFileInfo>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QEventLoop>
#include <QRegularExpression>
#include <QTextStream>
#include <QTimer>

namespace {

int fail(const QString &message)
{
    QTextStream(stderr) << "aubs-studio: " << message << '\n';
    return 2;
}

// Test hook for tests/hardening (crash-safe work), never set in normal use:
// AUBS_TEST_EDIT_LOOP=save|edit edits the first track's offset in a loop (offset k ms at step k)
// through the session's undoable edit path. "save": saves the open project after every edit (the
// real save path, as File > Save does) and prints "saved k". "edit": waits for each autosave,
// prints "autosaved k", then edits again. The test SIGKILLs the studio at random moments.
void startTestEditLoop(aubs::studio::MainWindow &window, const QString &mode)
{
    auto step = std::make_shared<int>(0);
    auto edit = [&window, step, mode] {
        ++*step;
        window.session().setTrackOffset(0, *step / 1000.0);
        QTextStream out(stdout);
        out << "edited " << *step << Qt::endl;
        if (mode == QLatin1String("save") && window.saveProjectAs(window.session().projectPath()))
            out << "saved " << *step << Qt::endl;
    };
    if (mode == QLatin1String("edit"))
        QObject::connect(&window.autosave(), &aubs::studio::Autosave::saved, &window, [step, edit] {
            QTextStream(stdout) << "autosaved " << *step << Qt::endl;
            QTimer::singleShot(0, edit);
        });
    auto *timer = new QTimer(&window);
    timer->setSingleShot(mode == QLatin1String("edit"));
    QObject::connect(timer, &QTimer::timeout, &window, edit);
    timer->start(0);
}

}  // namespace

int main(int argc, char **argv)
{
    // VTK's OpenGL 3.2 core context must be the default before any GL widget exists.
    QSurfaceFormat::setDefaultFormat(aubs::VtkGlWidget::vtkSurfaceFormat());
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("aubs-studio"));
    QApplication::setOrganizationName(QStringLiteral("aubs-studio"));
    QApplication::setApplicationVersion(QStringLiteral(AUBS_VERSION));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("A studio for research on facial action units and ARKit blend shapes."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption demo(QStringLiteral("demo"), QStringLiteral("Open the bundled demo."));
    const QCommandLineOption open(QStringLiteral("open"), QStringLiteral("Open a project or add a file (repeatable)."),
                                  QStringLiteral("path"));
    const QCommandLineOption seek(QStringLiteral("seek"), QStringLiteral("Put the time cursor at this clock time."),
                                  QStringLiteral("seconds"));
    const QCommandLineOption size(QStringLiteral("size"), QStringLiteral("Window size, e.g. 1600x1000."), QStringLiteral("WxH"));
    const QCommandLineOption shot(QStringLiteral("screenshot"), QStringLiteral("Save the window as PNG and exit."),
                                  QStringLiteral("file.png"));
    const QCommandLineOption lang(QStringLiteral("lang"), QStringLiteral("Interface language (en, ja)."), QStringLiteral("code"));
    const QCommandLineOption channels(QStringLiteral("channels"),
                                      QStringLiteral("Comma-separated channels to plot, or \"all\" for the 52 blend shapes."),
                                      QStringLiteral("list"));
    const QCommandLineOption dataset(QStringLiteral("dataset"),
                                     QStringLiteral("Open a data set folder in the dataset panel (ground truth beside prediction folders)."),
                                     QStringLiteral("folder"));
    const QCommandLineOption raise(QStringLiteral("raise"), QStringLiteral("Bring a panel to the front of its tab group (repeatable)."),
                                   QStringLiteral("panel"));
    parser.addOptions({demo, open, seek, size, shot, lang, channels, dataset, raise});
    parser.addPositionalArgument(QStringLiteral("files"), QStringLiteral("Projects or files to open."), QStringLiteral("[files...]"));
    parser.process(app);

    if (parser.isSet(lang) && !aubs::availableLanguages().contains(parser.value(lang)))
        return fail(QStringLiteral("--lang: expected one of %1").arg(aubs::availableLanguages().join(", ")));
    aubs::studio::installTranslations(app, parser.value(lang));

    const bool screenshot = parser.isSet(shot);
    aubs::studio::MainWindow::Options options;
    options.interactive = !screenshot;
    options.restoreLayout = !screenshot;  // figures look the same on every machine
    aubs::studio::MainWindow window(options);

    if (parser.isSet(size)) {
        const auto m = QRegularExpression(QStringLiteral("^(\\d+)x(\\d+)$")).match(parser.value(size));
        if (!m.hasMatch())
            return fail(QStringLiteral("--size: expected WxH, e.g. 1600x1000 (got \"%1\")").arg(parser.value(size)));
        window.resize(m.captured(1).toInt(), m.captured(2).toInt());
    }
    window.show();

    bool opened = true;
    if (parser.isSet(demo))
        opened = window.openDemo() && opened;
    const QStringList paths = parser.values(open) + parser.positionalArguments();
    if (!paths.isEmpty())
        opened = window.openPaths(paths) && opened;
    if (!parser.isSet(demo) && paths.isEmpty() && !screenshot)
        window.offerRecovery();
    if (parser.isSet(channels)) {
        const QString list = parser.value(channels);
        QStringList names;
        if (list == QLatin1String("all")) {
            for (const auto &t : window.session().recording().tracks)
                if (t.track)
                    for (const QString &c : t.track->channelNames())
                        if (!names.contains(c) && t.role == aubs::TrackRole::GroundTruth)
                            names << c;
        } else {
            names = list.split(QLatin1Char(','), Qt::SkipEmptyParts);
        }
        window.session().setShownChannels(names);
    }
    if (parser.isSet(seek)) {
        bool ok = false;
        const double t = parser.value(seek).toDouble(&ok);
        if (!ok)
            return fail(QStringLiteral("--seek: expected seconds (got \"%1\")").arg(parser.value(seek)));
        window.session().clock()->setTime(t);
    }

    for (const QString &id : parser.values(raise)) {
        QDockWidget *dock = window.dock(id);
        if (!dock)
            return fail(QStringLiteral("--raise: no panel \"%1\"").arg(id));
        dock->raise();
    }
    if (parser.isSet(dataset)) {
        auto *panel = window.findChild<aubs::DatasetPanel *>();
        window.dock(QStringLiteral("dataset"))->raise();
        panel->openFolder(parser.value(dataset));
        if (screenshot && panel->isRunning()) {  // the figure shows the whole table
            QEventLoop loop;
            QObject::connect(panel, &aubs::DatasetPanel::finished, &loop, &QEventLoop::quit);
            loop.exec();
        }
    }

    if (screenshot) {
        if (!window.settle())
            QTextStream(stderr) << "aubs-studio: the video did not settle in 10 s; the screenshot may be stale\n";
        const QString file = parser.value(shot);
        // Encoded in memory (the format from the suffix), then written by the one atomic writer.
        const QByteArray format = QFileInfo(file).suffix().isEmpty() ? QByteArray("PNG") : QFileInfo(file).suffix().toLatin1();
        QBuffer png;
        png.open(QIODevice::WriteOnly);
        if (!window.grab().save(&png, format.constData()))
            return fail(QStringLiteral("cannot encode %1").arg(file));
        try {
            aubs::refuseOutputOntoInputs(file, aubs::projectSourceFiles(window.session().project()));
            aubs::writeFileAtomically(file, png.data());
        } catch (const aubs::FileError &e) {
            return fail(e.toString());
        }
        return opened ? 0 : 2;
    }
    if (const QString mode = qEnvironmentVariable("AUBS_TEST_EDIT_LOOP"); !mode.isEmpty())
        startTestEditLoop(window, mode);
    return app.exec();
}
