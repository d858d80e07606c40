#include "avatar_panel.h"

#include "widgets/avatar/avatar_view.h"
#include "widgets/session/session.h"

#include <QActionGroup>
#include <QFileDialog>
#include <QLabel>
#include <QMessageBox>
#include <QToolBar>
#include <QVBoxLayout>

namespace aubs {

AvatarPanel::AvatarPanel(Session &session, QWidget *parent) : QWidget(parent), m_session(session)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    QString reason;
    if (!VtkGlWidget::openGLAvailable(&reason)) {
        auto *message = new QLabel(reason, this);
        message->setAlignment(Qt::AlignCenter);
        message->setWordWrap(true);
        layout->addWidget(message);
        return;
    }
    auto *bar = new QToolBar(this);
    m_view = new AvatarView(this);

    auto *cameras = new QActionGroup(this);
    const std::pair<QString, render::CameraPreset> presets[] = {
        {tr("Front"), render::CameraPreset::Front},
        {tr("Three-quarter"), render::CameraPreset::ThreeQuarter},
        {tr("Profile"), render::CameraPreset::Profile},
    };
    for (const auto &[text, preset] : presets) {
        QAction *a = bar->addAction(text);
        a->setCheckable(true);
        a->setChecked(preset == render::CameraPreset::Front);
        a->setActionGroup(cameras);
        const render::CameraPreset p = preset;
        connect(a, &QAction::triggered, m_view, [this, p] { m_view->setCameraPreset(p); });
    }
    QAction *open = bar->addAction(tr("Avatar…"));
    open->setToolTip(tr("Show another glTF avatar (.glb, .gltf): a head or a full-body figure, framed on its face"));
    connect(open, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open an avatar"), QString(), tr("glTF avatars (*.glb *.gltf)"));
        QString error;
        if (!path.isEmpty() && !m_view->loadAvatar(path, &error))
            QMessageBox::warning(this, tr("Open an avatar"), error);
    });
    QAction *whole = bar->addAction(tr("Whole figure"));
    whole->setCheckable(true);
    whole->setToolTip(tr("Frame the whole avatar instead of its face"));
    connect(whole, &QAction::toggled, m_view,
            [this](bool on) { m_view->setFraming(on ? render::Framing::Full : render::Framing::Face); });
    bar->addSeparator();
    auto *modes = new QActionGroup(this);
    QAction *sideBySide = bar->addAction(tr("Side by side"));
    QAction *overlay = bar->addAction(tr("Error overlay"));
    overlay->setToolTip(tr("Each prediction coloured by its per-vertex distance from the ground truth (blue 0, red the largest)"));
    for (QAction *a : {sideBySide, overlay}) {
        a->setCheckable(true);
        a->setActionGroup(modes);
    }
    sideBySide->setChecked(true);
    connect(sideBySide, &QAction::triggered, m_view, [this] { m_view->setMode(AvatarView::Mode::SideBySide); });
    connect(overlay, &QAction::triggered, m_view, [this] { m_view->setMode(AvatarView::Mode::ErrorOverlay); });
    layout->addWidget(bar);
    layout->addWidget(m_view, 1);

    connect(m_view, &AvatarView::avatarLoaded, this, [this](const QStringList &missing, const QStringList &) {
        m_view->setToolTip(missing.isEmpty() ? QString() : tr("This avatar has no %1").arg(missing.join(QStringLiteral(", "))));
    });
    connect(&session, &Session::tracksChanged, this, &AvatarPanel::followTracks);
    connect(&session, &Session::recordingReplaced, this, &AvatarPanel::followTracks);
    connect(&session, &Session::trackChanged, this, &AvatarPanel::followTracks);
    connect(&session, &Session::trackOffsetChanged, this, &AvatarPanel::followTracks);
    connect(session.clock(), &Clock::timeChanged, m_view, &AvatarView::setTime);
    followTracks();
}

void AvatarPanel::followTracks()
{
    std::vector<AvatarView::Source> sources;
    for (TrackRole role : {TrackRole::GroundTruth, TrackRole::Prediction})
        for (int i = 0; i < m_session.trackCount(); ++i) {
            const RecordingTrack &t = m_session.track(i);
            if (t.role == role && t.track && t.track->kind() == TrackKind::BlendShapes)
                sources.push_back({t.track, t.name, t.offsetSeconds});
        }
    m_view->setSources(std::move(sources));
    m_view->setTime(m_session.clock()->time());
}

}  // namespace aubs
