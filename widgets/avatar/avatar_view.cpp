#include "avatar_view.h"

#include "core/avatar/bundled_avatar.h"
#include "core/avatar/gltf_loader.h"
#include "core/io/file_error.h"
#include "core/render/avatar_scene.h"

#include <QMouseEvent>
#include <QWheelEvent>
#include <cmath>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

namespace aubs {

AvatarView::AvatarView(QWidget *parent) : VtkGlWidget(parent), m_camera(vtkSmartPointer<vtkCamera>::New())
{
    setMinimumSize(200, 200);
    setFocusPolicy(Qt::StrongFocus);
    loadAvatar(avatar::bundledAvatarPath());
}

AvatarView::~AvatarView()
{
    // Actors go before the GL context does (VtkGlWidget's destructor finalises the window).
    if (renderWindow())
        for (auto &r : m_renderers)
            renderWindow()->RemoveRenderer(r);
}

bool AvatarView::loadAvatar(const QString &path, QString *error)
{
    try {
        auto loaded = std::make_unique<avatar::Avatar>(avatar::loadAvatar(path));
        m_scenes.clear();
        m_avatar = std::move(loaded);
    } catch (const FileError &e) {
        if (error)
            *error = e.toString();
        return false;
    }
    rebuild();
    setCameraPreset(m_preset);
    if (!m_sources.empty())
        setTime(m_time);  // the new avatar takes the pose of the current time, not the neutral one
    emit avatarLoaded(m_avatar->missingShapes, m_avatar->unmappedTargets);
    return true;
}

void AvatarView::setSources(std::vector<Source> sources)
{
    m_sources = std::move(sources);
    rebuild();
    setTime(m_time);
}

void AvatarView::setPoses(const std::vector<avatar::FacePose> &poses)
{
    const bool resized = poses.size() != m_poses.size();
    m_poses = poses;
    if (resized)
        rebuild();
    showPoses();
}

void AvatarView::setTime(double seconds)
{
    m_time = seconds;
    if (m_sources.empty())
        return;
    std::vector<avatar::FacePose> poses;
    for (const Source &s : m_sources)
        poses.push_back(s.track ? avatar::poseAt(*s.track, seconds - s.offsetSeconds) : avatar::FacePose{});
    setPoses(poses);
}

void AvatarView::setMode(Mode mode)
{
    if (mode == m_mode)
        return;
    m_mode = mode;
    rebuild();
    showPoses();
}

int AvatarView::sceneCount() const
{
    return std::max<int>(1, int(m_sources.empty() ? m_poses.size() : m_sources.size()));
}

int AvatarView::shownViews() const
{
    return int(m_renderers.size());
}

void AvatarView::setCameraPreset(render::CameraPreset preset)
{
    m_preset = preset;
    if (!m_avatar)
        return;
    const int views = std::max(1, shownViews());
    const double aspect = height() > 0 ? double(width()) / views / height() : 1.0;
    render::frameAvatar(m_camera, *m_avatar, preset, m_framing, aspect);
    update();
}

void AvatarView::setFraming(render::Framing framing)
{
    m_framing = framing;
    setCameraPreset(m_preset);
}

void AvatarView::setUpScene()
{
    rebuild();
    setCameraPreset(m_preset);
}

void AvatarView::rebuild()
{
    vtkGenericOpenGLRenderWindow *window = renderWindow();
    if (!m_avatar || !window)
        return;
    for (auto &r : m_renderers)
        window->RemoveRenderer(r);
    m_renderers.clear();
    m_labels.clear();
    m_scenes.clear();
    const int scenes = sceneCount();
    for (int i = 0; i < scenes; ++i)
        m_scenes.push_back(std::make_unique<render::AvatarScene>(*m_avatar));
    const bool overlay = m_mode == Mode::ErrorOverlay && scenes >= 2;
    const int first = overlay ? 1 : 0;
    const int shown = scenes - first;
    for (int i = first; i < scenes; ++i) {
        auto r = vtkSmartPointer<vtkRenderer>::New();
        const int k = i - first;
        r->SetViewport(double(k) / shown, 0.0, double(k + 1) / shown, 1.0);
        render::setUpRenderer(r);
        r->SetActiveCamera(m_camera);  // one camera: orbiting one view orbits all
        m_scenes[size_t(i)]->addTo(r);
        if (overlay)
            m_scenes[size_t(i)]->showErrorAgainst(m_scenes[0].get(), 0.f);
        QString label = size_t(i) < m_sources.size() ? m_sources[size_t(i)].label : QString();
        if (overlay && !label.isEmpty())
            label = tr("%1: error vs %2").arg(label, m_sources[0].label);
        auto text = vtkSmartPointer<vtkTextActor>::New();
        text->SetInput(label.toUtf8().constData());
        text->GetTextProperty()->SetFontSize(16);
        text->GetTextProperty()->SetColor(0.15, 0.15, 0.18);
        text->SetPosition(8, 8);
        text->SetVisibility(!label.isEmpty() && shown > 1);
        r->AddActor2D(text);
        m_labels.push_back(text);
        window->AddRenderer(r);
        m_renderers.push_back(r);
    }
}

void AvatarView::showPoses()
{
    for (size_t i = 0; i < m_scenes.size(); ++i)
        m_scenes[i]->setPose(i < m_poses.size() ? m_poses[i] : avatar::FacePose{});
    if (m_mode == Mode::ErrorOverlay && m_scenes.size() >= 2)
        for (size_t i = 1; i < m_scenes.size(); ++i)
            m_scenes[i]->showErrorAgainst(m_scenes[0].get(), std::max(m_scenes[i]->maxErrorAgainst(*m_scenes[0]), 1e-6f));
    update();
}

void AvatarView::mousePressEvent(QMouseEvent *event)
{
    m_lastMouse = event->position().toPoint();
}

void AvatarView::mouseMoveEvent(QMouseEvent *event)
{
    if (!(event->buttons() & Qt::LeftButton))
        return;
    const QPoint d = event->position().toPoint() - m_lastMouse;
    m_lastMouse = event->position().toPoint();
    m_camera->Azimuth(-0.4 * d.x());
    m_camera->Elevation(0.4 * d.y());
    m_camera->OrthogonalizeViewUp();
    for (auto &r : m_renderers)
        r->ResetCameraClippingRange();
    update();
}

void AvatarView::mouseDoubleClickEvent(QMouseEvent *)
{
    setCameraPreset(m_preset);
}

void AvatarView::wheelEvent(QWheelEvent *event)
{
    m_camera->Dolly(std::pow(1.1, event->angleDelta().y() / 120.0));
    for (auto &r : m_renderers)
        r->ResetCameraClippingRange();
    update();
}

}  // namespace aubs
