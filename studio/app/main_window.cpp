#include "main_window.h"

#include "widgets/annotation/annotation_panel.h"
#include "widgets/dataset/dataset_panel.h"
#include "widgets/infer/model_panel.h"
#include "widgets/metrics/metrics_panel.h"

#include "autosave.h"
#include "demo.h"
#include "export_report_dialog.h"
#include "language.h"
#include "panels.h"

#include "core/io/file_error.h"
#include "core/project/project.h"
#include "widgets/timeline/timeline_widget.h"
#include "widgets/train/training_panel.h"
#include "widgets/video/video_widget.h"

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QDir>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTextStream>
#include <QThread>

namespace aubs::studio {

namespace {
constexpr int kLayoutVersion = 1;
constexpr int kMaxRecent = 10;

QString fileFilter()
{
    return QCoreApplication::translate("aubs::studio::MainWindow",
                                       "Projects and recordings (*.aubs *.csv *.npy *.json *.mp4 *.mkv *.avi *.wmv *.mov);;"
                                       "aubs projects (*.aubs);;All files (*)");
}
}  // namespace

MainWindow::MainWindow() : MainWindow(Options{}) {}

MainWindow::MainWindow(const Options &options) : m_options(options)
{
    setObjectName(QStringLiteral("MainWindow"));
    setAcceptDrops(true);
    setDockNestingEnabled(true);
    setCorner(Qt::BottomLeftCorner, Qt::BottomDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::BottomDockWidgetArea);
    resize(1440, 900);

    m_autosave = std::make_unique<Autosave>(
        m_session, options.recoveryFolder.isEmpty() ? Autosave::defaultFolder() : options.recoveryFolder, this);
    createPanels();
    createActions();
    createStatusBar();
    m_defaultState = saveState(kLayoutVersion);
    if (options.restoreLayout) {
        QSettings settings;
        restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
        restoreState(settings.value(QStringLiteral("window/state")).toByteArray(), kLayoutVersion);
    }
    connect(&m_session, &Session::projectPathChanged, this, &MainWindow::updateTitle);
    connect(m_session.undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
    connect(&m_session, &Session::recordingReplaced, this, &MainWindow::updateStatus);
    connect(&m_session, &Session::tracksChanged, this, &MainWindow::updateStatus);
    connect(m_session.clock(), &Clock::timeChanged, this, &MainWindow::updateStatus);
    connect(&m_session, &Session::selectedTrackChanged, this, &MainWindow::updateStatus);
    updateTitle();
    updateStatus();
}

MainWindow::~MainWindow() = default;

void MainWindow::createPanels()
{
    QHash<QString, QDockWidget *> byId;
    QDockWidget *firstLeft = nullptr;
    for (const PanelSpec &spec : panelSpecs()) {
        auto *dock = new QDockWidget(panelTitle(spec), this);
        dock->setObjectName(QLatin1String(spec.id));
        dock->setWidget(spec.create(m_session, dock));
        addDockWidget(spec.area, dock);
        if (spec.tabifyWith && byId.contains(QLatin1String(spec.tabifyWith)))
            tabifyDockWidget(byId.value(QLatin1String(spec.tabifyWith)), dock);
        byId.insert(QLatin1String(spec.id), dock);
        if (spec.area == Qt::LeftDockWidgetArea && !firstLeft)
            firstLeft = dock;
    }
    // Annotation rows share the timeline's time axis (scrolling and zoom move both).
    if (auto *timeline = findChild<TimelineWidget *>())
        for (auto *annotations : findChildren<AnnotationPanel *>())
            annotations->setTimeline(timeline->view());
    // A recording double-clicked in the dataset panel replaces the one shown, as File > Open does.
    for (auto *dataset : findChildren<DatasetPanel *>())
        connect(dataset, &DatasetPanel::openRequested, this, [this](const Project &project) {
            if (!confirmDiscard())
                return;
            m_session.replaceProject(project, QString());
            m_autosave->discard();
        });
    // A model trained in the Training panel is offered in the model panel, and its test predictions
    // join the dataset panel beside the ground truth they were scored on.
    for (auto *training : findChildren<TrainingPanel *>())
        connect(training, &TrainingPanel::trainingFinished, this, [this, training](const QString &manifest) {
            if (manifest.isEmpty())
                return;
            if (auto *model = findChild<ModelPanel *>())
                model->loadModel(manifest);
            if (auto *dataset = findChild<DatasetPanel *>()) {
                dataset->setGroundTruth(QDir(training->dataFolder()).filePath(QStringLiteral("ground_truth")));
                dataset->addPredictions(train::predictionsDirFor(QFileInfo(manifest).dir().filePath(QFileInfo(manifest).completeBaseName() + QStringLiteral(".pth"))));
            }
        });
    // A panel tabbed with another (lag and avatar with the curves) starts behind it.
    for (const PanelSpec &spec : panelSpecs())
        if (spec.tabifyWith && byId.contains(QLatin1String(spec.tabifyWith)))
            byId.value(QLatin1String(spec.tabifyWith))->raise();
    // Default proportions: a third for the video column, the rest for the curves.
    if (QDockWidget *curves = byId.value(QStringLiteral("curves")); curves && firstLeft)
        resizeDocks({firstLeft, curves}, {480, 960}, Qt::Horizontal);
    if (QDockWidget *video = byId.value(QStringLiteral("video")); video && byId.contains(QStringLiteral("channels")))
        resizeDocks({video, byId.value(QStringLiteral("channels"))}, {360, 340}, Qt::Vertical);
    if (QDockWidget *timeline = byId.value(QStringLiteral("timeline")))
        resizeDocks({timeline}, {150}, Qt::Vertical);
}

QDockWidget *MainWindow::dock(const QString &panelId) const
{
    return findChild<QDockWidget *>(panelId, Qt::FindDirectChildrenOnly);
}

void MainWindow::createActions()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open…"), QKeySequence::Open, this, &MainWindow::openDialog);
    file->addAction(tr("&Add files to the recording…"), QKeySequence(tr("Ctrl+Shift+O")), this, &MainWindow::addFilesDialog);
    m_recentMenu = file->addMenu(tr("Open &recent"));
    rebuildRecentMenu();
    file->addSeparator();
    file->addAction(tr("&Save project"), QKeySequence::Save, this, &MainWindow::save);
    file->addAction(tr("Save project &as…"), QKeySequence::SaveAs, this, &MainWindow::saveAsDialog);
    file->addSeparator();
    file->addAction(tr("&Export report…"), this, [this] {
        auto *dataset = findChild<DatasetPanel *>();
        auto *metrics = findChild<MetricsPanel *>();
        ExportReportDialog dialog(m_session, dataset ? dataset->metricsRequest() : std::nullopt,
                                  metrics ? metrics->restriction() : AnnotationRestriction{}, this);
        dialog.exec();
    });
    file->addSeparator();
    file->addAction(tr("&Close recording"), QKeySequence::Close, this, [this] {
        if (confirmDiscard()) {
            m_session.clear();
            m_autosave->discard();
        }
    });
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    QAction *undo = m_session.undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction *redo = m_session.undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);

    QMenu *playback = menuBar()->addMenu(tr("&Playback"));
    Clock *clock = m_session.clock();
    auto add = [this, playback](const QString &text, const QKeySequence &key, auto slot) {
        QAction *a = playback->addAction(text, this, slot);
        a->setShortcut(key);
        a->setShortcutContext(Qt::WindowShortcut);
        return a;
    };
    add(tr("Play / pause"), QKeySequence(Qt::Key_Space), [clock] { clock->togglePlay(); });
    add(tr("Previous frame"), QKeySequence(Qt::Key_Left), [this] { m_session.stepFrames(-1); });
    add(tr("Next frame"), QKeySequence(Qt::Key_Right), [this] { m_session.stepFrames(1); });
    add(tr("Back one second"), QKeySequence(Qt::SHIFT | Qt::Key_Left), [this] { m_session.stepSeconds(-1.0); });
    add(tr("Forward one second"), QKeySequence(Qt::SHIFT | Qt::Key_Right), [this] { m_session.stepSeconds(1.0); });
    add(tr("Go to start"), QKeySequence(Qt::Key_Home), [clock] { clock->setTime(clock->rangeStart()); });
    add(tr("Go to end"), QKeySequence(Qt::Key_End), [clock] { clock->setTime(clock->rangeEnd()); });
    playback->addSeparator();
    add(tr("Faster"), QKeySequence(Qt::Key_BracketRight), [clock] { clock->setSpeed(clock->speed() * 2.0); });
    add(tr("Slower"), QKeySequence(Qt::Key_BracketLeft), [clock] { clock->setSpeed(clock->speed() / 2.0); });
    add(tr("Normal speed"), QKeySequence(Qt::Key_Backslash), [clock] { clock->setSpeed(1.0); });
    add(tr("Clear loop"), QKeySequence(Qt::Key_Escape), [clock] { clock->clearLoop(); });

    m_viewMenu = menuBar()->addMenu(tr("&View"));
    for (const PanelSpec &spec : panelSpecs())
        m_viewMenu->addAction(dock(QLatin1String(spec.id))->toggleViewAction());
    m_viewMenu->addSeparator();
    m_viewMenu->addAction(tr("&Reset layout"), this, &MainWindow::resetLayout);
    QMenu *language = m_viewMenu->addMenu(tr("&Language"));
    auto *languages = new QActionGroup(language);
    const QString current = languageSetting();
    const std::pair<QString, QString> choices[] = {
        {QString(), tr("Follow the system")}, {QStringLiteral("en"), QStringLiteral("English")},
        {QStringLiteral("ja"), QStringLiteral("日本語")}};
    for (const auto &[code, label] : choices) {
        QAction *a = language->addAction(label);
        a->setCheckable(true);
        a->setChecked(code == current);
        languages->addAction(a);
        connect(a, &QAction::triggered, this, [this, code = code] {
            setLanguageSetting(code);
            if (m_options.interactive)
                QMessageBox::information(this, tr("Language"), tr("The new language applies when the studio starts again."));
        });
    }

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("Open the &demo"), this, &MainWindow::openDemo);
    help->addAction(tr("About this &demo…"), this, [this] {
        QMessageBox::about(this, tr("About this demo"), aboutDemoText());
    });
    help->addAction(tr("&About aubs-studio"), this, [this] {
        QMessageBox::about(this, tr("About aubs-studio"),
                           tr("<p><b>aubs-studio %1</b></p><p>A studio for research on facial action units "
                              "and ARKit blend shapes.</p><p>GPL-3.0-or-later.</p>")
                               .arg(QStringLiteral(AUBS_VERSION)));
    });
}

void MainWindow::createStatusBar()
{
    m_timeLabel = new QLabel(this);
    statusBar()->addPermanentWidget(m_timeLabel);
}

void MainWindow::updateStatus()
{
    m_timeLabel->setText(formatClockTime(m_session, m_session.clock()->time()));
}

void MainWindow::updateTitle()
{
    const QString name = m_session.projectPath().isEmpty() ? tr("untitled") : QFileInfo(m_session.projectPath()).fileName();
    setWindowTitle(tr("%1[*] — aubs-studio").arg(name));
    setWindowModified(m_session.isModified());
}

void MainWindow::resetLayout()
{
    restoreState(m_defaultState, kLayoutVersion);
    for (QDockWidget *d : findChildren<QDockWidget *>())
        d->show();
}

void MainWindow::report(const QString &title, const QStringList &messages)
{
    if (messages.isEmpty())
        return;
    if (!m_options.interactive) {
        for (const QString &m : messages) {
            m_errors << m;
            QTextStream(stderr) << title << ": " << m << '\n';
        }
        return;
    }
    QMessageBox box(QMessageBox::Warning, title, messages.size() == 1 ? messages.front() : tr("%n problem(s):", "", int(messages.size())),
                    QMessageBox::Ok, this);
    if (messages.size() > 1)
        box.setDetailedText(messages.join(QLatin1Char('\n')));
    box.exec();
}

bool MainWindow::openPaths(const QStringList &paths)
{
    QStringList projects, files;
    for (const QString &p : paths)
        (p.endsWith(QLatin1String(kProjectExtension), Qt::CaseInsensitive) ? projects : files) << p;
    if (!projects.isEmpty()) {
        if (projects.size() > 1 || !files.isEmpty()) {
            report(tr("Cannot open"), {tr("Open one project at a time (got %1 projects and %2 other files).")
                                           .arg(projects.size()).arg(files.size())});
            return false;
        }
        return openProject(projects.front());
    }
    QStringList problems;
    std::vector<RecordingTrack> read;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    for (const QString &path : files) {
        try {
            read.push_back(readRecordingTrack(QFileInfo(path).absoluteFilePath()));
        } catch (const FileError &e) {
            problems << e.toString();
        }
    }
    QApplication::restoreOverrideCursor();
    if (!read.empty()) {
        Session::EditGroup group(m_session, tr("Add %n file(s)", "", int(read.size())));
        for (RecordingTrack &t : read) {
            const QString path = trackPath(t);
            QString why;
            if (m_session.addTrack(std::move(t), &why) < 0)
                problems << path + QStringLiteral(": ") + why;
            else
                addRecent(path);
        }
        group.commit();
    }
    report(tr("Some files could not be opened"), problems);
    return problems.isEmpty();
}

bool MainWindow::openProject(const QString &path)
{
    if (!confirmDiscard())
        return false;
    try {
        QApplication::setOverrideCursor(Qt::WaitCursor);
        LoadedProject loaded = loadProject(path);
        QApplication::restoreOverrideCursor();
        m_session.replaceProject(std::move(loaded.project), QFileInfo(path).absoluteFilePath());
        m_autosave->discard();
        addRecent(QFileInfo(path).absoluteFilePath());
        resolveMissing(loaded.missing);
        return loaded.missing.empty();
    } catch (const FileError &e) {
        QApplication::restoreOverrideCursor();
        report(tr("Cannot open the project"), {e.toString()});
        return false;
    }
}

void MainWindow::resolveMissing(const std::vector<MissingFile> &missing)
{
    if (missing.empty())
        return;
    QStringList lines;
    for (const MissingFile &m : missing)
        lines << m.reason;
    if (!m_options.interactive) {
        report(tr("Missing files"), lines);
        return;
    }
    QMessageBox box(QMessageBox::Warning, tr("Missing files"),
                    tr("%n file(s) of this project could not be read. The tracks are kept (marked "
                       "\"missing\" in the timeline) and saving keeps them; locate the files now or later "
                       "with a right-click on the track.", "", int(missing.size())),
                    QMessageBox::NoButton, this);
    box.setDetailedText(lines.join(QLatin1Char('\n')));
    QPushButton *locate = box.addButton(tr("Locate files…"), QMessageBox::AcceptRole);
    box.addButton(tr("Later"), QMessageBox::RejectRole);
    box.exec();
    if (box.clickedButton() != locate)
        return;
    // After one file is located, the others are first looked for in the same folder (a moved
    // recording usually moves whole).
    QString lastFolder;
    for (const MissingFile &m : missing) {
        const QString name = QFileInfo(m.path).fileName();
        QString found = lastFolder.isEmpty() ? QString() : QDir(lastFolder).filePath(name);
        if (found.isEmpty() || !QFileInfo::exists(found))
            found = QFileDialog::getOpenFileName(this, tr("Locate %1").arg(name), lastFolder);
        if (found.isEmpty())
            continue;
        lastFolder = QFileInfo(found).absolutePath();
        try {
            QString why;
            if (!m_session.replaceTrackData(m.trackIndex, readRecordingTrack(found), &why))
                report(tr("Cannot use this file"), {why});
        } catch (const FileError &e) {
            report(tr("Cannot use this file"), {e.toString()});
        }
    }
}

bool MainWindow::saveProjectAs(const QString &path)
{
    QString target = path;
    if (!target.endsWith(QLatin1String(kProjectExtension)))
        target += QLatin1String(kProjectExtension);
    try {
        saveProject(m_session.project(), target);
    } catch (const FileError &e) {
        report(tr("Cannot save the project"), {e.toString()});
        return false;
    }
    m_session.setProjectPath(QFileInfo(target).absoluteFilePath());
    m_session.undoStack()->setClean();
    m_autosave->discard();
    addRecent(m_session.projectPath());
    statusBar()->showMessage(tr("Saved %1").arg(target), 4000);
    return true;
}

bool MainWindow::save()
{
    if (m_session.projectPath().isEmpty())
        return saveAsDialog();
    return saveProjectAs(m_session.projectPath());
}

bool MainWindow::saveAsDialog()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Save project"), m_session.projectPath(),
                                                      tr("aubs projects (*.aubs)"));
    return !path.isEmpty() && saveProjectAs(path);
}

void MainWindow::openDialog()
{
    const QStringList paths = QFileDialog::getOpenFileNames(this, tr("Open"), QString(), fileFilter());
    if (paths.isEmpty())
        return;
    // Opening files (not a project) starts a new recording; "Add files" adds to this one.
    if (!paths.front().endsWith(QLatin1String(kProjectExtension))) {
        if (!confirmDiscard())
            return;
        m_session.clear();
    }
    openPaths(paths);
}

void MainWindow::addFilesDialog()
{
    const QStringList paths = QFileDialog::getOpenFileNames(this, tr("Add files"), QString(), fileFilter());
    if (!paths.isEmpty())
        openPaths(paths);
}

bool MainWindow::openDemo()
{
    const QString path = demoProjectPath();
    if (path.isEmpty()) {
        report(tr("No demo"), {tr("The demo (resources/demo/demo.aubs) was not found; set AUBS_DEMO_DIR to its folder.")});
        return false;
    }
    return openProject(path);
}

bool MainWindow::offerRecovery()
{
    const std::vector<RecoveryEntry> pending = m_autosave->store().pending();
    if (pending.empty())
        return false;
    const RecoveryEntry &newest = pending.front();
    if (m_options.interactive) {
        const QString what = newest.originalProject.isEmpty() ? tr("an unsaved recording")
                                                              : QFileInfo(newest.originalProject).fileName();
        const auto answer = QMessageBox::question(
            this, tr("Recover unsaved work"),
            tr("The studio did not close normally. Recover the unsaved changes to %1 (%n track(s), saved %2)?", "",
               newest.trackCount)
                .arg(what, QLocale().toString(newest.savedAt.toLocalTime(), QLocale::ShortFormat)),
            QMessageBox::Yes | QMessageBox::No | QMessageBox::Discard, QMessageBox::Yes);
        if (answer == QMessageBox::No)
            return false;  // kept for the next start
        if (answer == QMessageBox::Discard) {
            for (const RecoveryEntry &e : pending)
                m_autosave->store().remove(e);
            return false;
        }
    }
    try {
        LoadedProject loaded = m_autosave->store().restore(newest);
        m_session.replaceProject(std::move(loaded.project), newest.originalProject);
        // The restored state differs from the file on disk: mark it unsaved with one undo step.
        m_session.pushEdit(tr("Recovered changes"), [] {}, [] {});
        m_autosave->store().remove(newest);
        m_autosave->saveNow();
        resolveMissing(loaded.missing);
        return true;
    } catch (const FileError &e) {
        report(tr("Cannot recover"), {e.toString()});
        return false;
    }
}

bool MainWindow::confirmDiscard()
{
    if (!m_session.isModified() || !m_options.interactive)
        return true;
    const auto answer = QMessageBox::question(this, tr("Unsaved changes"), tr("Save the changes to this recording first?"),
                                              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                                              QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::rebuildRecentMenu()
{
    m_recentMenu->clear();
    const QStringList recent = QSettings().value(QStringLiteral("recentFiles")).toStringList();
    for (const QString &path : recent)
        m_recentMenu->addAction(QFileInfo(path).fileName(), this, [this, path] {
            if (path.endsWith(QLatin1String(kProjectExtension)))
                openProject(path);
            else
                openPaths({path});
        })->setToolTip(path);
    m_recentMenu->setEnabled(!recent.isEmpty());
}

void MainWindow::addRecent(const QString &path)
{
    QSettings settings;
    QStringList recent = settings.value(QStringLiteral("recentFiles")).toStringList();
    recent.removeAll(path);
    recent.prepend(path);
    settings.setValue(QStringLiteral("recentFiles"), recent.mid(0, kMaxRecent));
    rebuildRecentMenu();
}

bool MainWindow::settle(int timeoutMs)
{
    QElapsedTimer timer;
    timer.start();
    const auto videos = findChildren<VideoWidget *>();
    for (;;) {
        QApplication::processEvents(QEventLoop::AllEvents, 20);
        bool settled = true;
        for (const VideoWidget *v : videos)
            settled = settled && v->isSettled();
        if (settled) {
            QApplication::processEvents();  // deliver queued replots and frames
            return true;
        }
        if (timer.elapsed() > timeoutMs)
            return false;
        QThread::msleep(5);
    }
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (!confirmDiscard()) {
        event->ignore();
        return;
    }
    if (m_options.restoreLayout) {
        QSettings settings;
        settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
        settings.setValue(QStringLiteral("window/state"), saveState(kLayoutVersion));
    }
    m_autosave->discard();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent *event)
{
    if (event->mimeData()->hasUrls())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent *event)
{
    QStringList paths;
    for (const QUrl &url : event->mimeData()->urls())
        if (url.isLocalFile())
            paths << url.toLocalFile();
    if (paths.isEmpty())
        return;
    event->acceptProposedAction();
    // Deferred: a modal dialog inside a drop handler would block the drag source.
    QMetaObject::invokeMethod(this, [this, paths] { openPaths(paths); }, Qt::QueuedConnection);
}

}  // namespace aubs::studio
