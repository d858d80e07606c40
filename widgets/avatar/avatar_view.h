#pragma once
// The avatar in a Qt 6 window: ground truth and predictions side by side with one shared
// camera, or the predictions alone coloured by their per-vertex displacement from the ground
// truth. Orbit with the left mouse button, zoom with the wheel, double-click for the preset.
// Driven either by tracks and a time (setSources + setTime, what the studio's clock does) or
// directly by poses (setPoses).

#include "core/avatar/avatar_model.h"
#include "core/avatar/face_pose.h"
#include "core/model/track.h"
#include "core/render/scene_setup.h"
#include "widgets/avatar/vtk_gl_widget.h"

#include <QPoint>
#include <memory>
#include <vector>

#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

namespace aubs {

namespace render {
class AvatarScene;
}

class AvatarView : public VtkGlWidget {
    Q_OBJECT
public:
    enum class Mode { SideBySide, ErrorOverlay };
    struct Source {
        std::shared_ptr<const Track> track;
        QString label;
        double offsetSeconds = 0.0;  // the track's time is clock time minus this
    };

    // Shows the bundled head until loadAvatar() picks another.
    explicit AvatarView(QWidget *parent = nullptr);
    ~AvatarView() override;

    // Throws nothing: false with *error (the FileError text) when the file cannot be read.
    bool loadAvatar(const QString &path, QString *error = nullptr);
    const avatar::Avatar *avatar() const { return m_avatar.get(); }

    // The first source is the ground truth (or the only avatar), the others predictions.
    void setSources(std::vector<Source> sources);
    // One pose per source (or per view when no sources are set); shown at once.
    void setPoses(const std::vector<avatar::FacePose> &poses);
    void setMode(Mode mode);
    Mode mode() const { return m_mode; }
    void setCameraPreset(render::CameraPreset preset);
    render::CameraPreset cameraPreset() const { return m_preset; }
    // The face (default: a full-body avatar's head fills the view) or the whole avatar.
    void setFraming(render::Framing framing);
    render::Framing framing() const { return m_framing; }
    // Avatars drawn now (overlay mode does not draw the ground truth).
    int shownViews() const;

    QSize sizeHint() const override { return {520, 520}; }

public slots:
    // Clock time in seconds: every source shows its sample at or before (time - offset).
    void setTime(double seconds);

signals:
    // After a successful loadAvatar(): which ARKit shapes the avatar lacks, which it does not map.
    void avatarLoaded(const QStringList &missingShapes, const QStringList &unmappedTargets);

protected:
    void setUpScene() override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;

private:
    void rebuild();     // scenes and renderers for the sources and mode
    void showPoses();   // poses into the scenes, then repaint
    int sceneCount() const;

    std::unique_ptr<avatar::Avatar> m_avatar;
    std::vector<Source> m_sources;
    std::vector<avatar::FacePose> m_poses;
    std::vector<std::unique_ptr<render::AvatarScene>> m_scenes;
    std::vector<vtkSmartPointer<vtkRenderer>> m_renderers;
    std::vector<vtkSmartPointer<vtkTextActor>> m_labels;
    vtkSmartPointer<vtkCamera> m_camera;
    Mode m_mode = Mode::SideBySide;
    render::CameraPreset m_preset = render::CameraPreset::Front;
    render::Framing m_framing = render::Framing::Face;
    QPoint m_lastMouse;
    double m_time = 0.0;
};

}  // namespace aubs
