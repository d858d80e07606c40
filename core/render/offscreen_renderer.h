#pragma once
// Renders avatars to images without a window: a vtkRenderWindow with offscreen rendering and
// vtkWindowToImageFilter. Several views sit side by side and share one camera (ground truth and
// predictions seen from the same place), or the predictions are drawn alone, coloured by their
// per-vertex displacement from the ground truth.
//
// Debian 12's VTK renders through GLX only (built without EGL and OSMesa), so this needs an X
// display: Xvfb on a headless machine (`xvfb-run -a aubs render ...`). Without one the
// constructor throws RenderUnavailable instead of letting VTK abort the process.

#include "core/avatar/avatar_model.h"
#include "core/avatar/face_pose.h"
#include "core/render/scene_setup.h"

#include <QStringList>
#include <memory>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <vector>

namespace aubs::render {

class AvatarScene;

class RenderUnavailable : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Whether an X display can be opened (what VTK's GLX window needs); reason says why not.
bool canRenderOffscreen(QString *reason = nullptr);

enum class Layout {
    SideBySide,    // one view per pose, left to right
    ErrorOverlay,  // poses[0] is the reference; one view per further pose, coloured by error
};

class OffscreenRenderer {
public:
    // viewCount: the number of poses render() takes. Each view is viewWidth x viewHeight.
    OffscreenRenderer(const avatar::Avatar &avatar, int viewCount, int viewWidth, int viewHeight,
                      Layout layout = Layout::SideBySide);
    ~OffscreenRenderer();

    void setCameraPreset(CameraPreset preset);
    // Face (the default) or the whole avatar; keeps the preset.
    void setFraming(Framing framing);
    // Text drawn at the top left of each shown view (empty: none).
    void setLabels(const QStringList &labels);
    // ErrorOverlay: displacement (model units) shown as full red; <= 0 picks the largest error
    // of each frame.
    void setMaxError(float maxError) { m_maxError = maxError; }

    // BGR 8-bit image of all shown views side by side; poses.size() must equal viewCount.
    cv::Mat render(const std::vector<avatar::FacePose> &poses);

    // Pixel (x right, y down from the top left of the whole image) where a world point appears
    // in shown view `view`, with the current camera.
    Eigen::Vector2f project(const Eigen::Vector3f &world, int view = 0) const;

    int imageWidth() const;
    int imageHeight() const { return m_viewHeight; }
    AvatarScene &scene(int index);

private:
    struct Vtk;
    std::unique_ptr<Vtk> m_vtk;
    std::vector<std::unique_ptr<AvatarScene>> m_scenes;
    Layout m_layout;
    int m_viewWidth, m_viewHeight;
    float m_maxError = 0.f;
    CameraPreset m_preset = CameraPreset::Front;
    Framing m_framing = Framing::Face;
};

// The paper's Figure 1: the video frame (scaled to the avatars' height), then the ground-truth
// and predicted avatars from one camera, each labelled. videoFrame may be empty (avatars only).
cv::Mat renderFigureOne(OffscreenRenderer &renderer, const cv::Mat &videoFrame, const avatar::FacePose &groundTruth,
                        const avatar::FacePose &prediction);

}  // namespace aubs::render
