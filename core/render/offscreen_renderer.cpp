#include "offscreen_renderer.h"

#include "core/render/avatar_scene.h"

#include <QCoreApplication>
#include <QThread>
#include <X11/Xlib.h>
#include <opencv2/imgproc.hpp>
#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

namespace aubs::render {

namespace {

// XOpenDisplay fails now and then on a loaded machine (seen: 4 in 200 attempts with Xvfb under
// load 12): retry a few times before giving up.
Display *openDisplay(const QByteArray &name)
{
    for (int attempt = 0; attempt < 8; ++attempt) {
        if (Display *d = XOpenDisplay(name.constData()))
            return d;
        QThread::msleep(100);
    }
    return nullptr;
}

}  // namespace

struct OffscreenRenderer::Vtk {
    // The display is opened here and handed to VTK, which would abort the process when its own
    // XOpenDisplay failed; it is closed after the window (declared first, destroyed last).
    struct DisplayCloser {
        Display *display = nullptr;
        ~DisplayCloser()
        {
            if (display)
                XCloseDisplay(display);
        }
    } display;
    vtkNew<vtkRenderWindow> window;
    vtkNew<vtkCamera> camera;
    std::vector<vtkSmartPointer<vtkRenderer>> renderers;
    std::vector<vtkSmartPointer<vtkTextActor>> labels;
    vtkNew<vtkWindowToImageFilter> grab;
};

bool canRenderOffscreen(QString *reason)
{
    const QByteArray display = qgetenv("DISPLAY");
    if (display.isEmpty()) {
        if (reason)
            *reason = QCoreApplication::translate("aubs", "no X display (DISPLAY is not set): VTK on this system renders "
                                                          "through GLX only; run under xvfb-run");
        return false;
    }
    Display *d = openDisplay(display);
    if (!d) {
        if (reason)
            *reason = QCoreApplication::translate("aubs", "the X display %1 cannot be opened").arg(QString::fromLocal8Bit(display));
        return false;
    }
    XCloseDisplay(d);
    return true;
}

OffscreenRenderer::OffscreenRenderer(const avatar::Avatar &avatar, int viewCount, int viewWidth, int viewHeight,
                                     Layout layout)
    : m_layout(layout), m_viewWidth(std::max(viewWidth, 16)), m_viewHeight(std::max(viewHeight, 16))
{
    if (qEnvironmentVariableIsEmpty("DISPLAY")) {
        QString reason;
        canRenderOffscreen(&reason);
        throw RenderUnavailable(reason.toStdString());
    }
    if (viewCount < 1 || (layout == Layout::ErrorOverlay && viewCount < 2))
        throw std::invalid_argument("OffscreenRenderer: too few views for the layout");
    m_vtk = std::make_unique<Vtk>();
    m_vtk->display.display = openDisplay(qgetenv("DISPLAY"));
    if (!m_vtk->display.display)
        throw RenderUnavailable(QCoreApplication::translate("aubs", "the X display %1 cannot be opened")
                                    .arg(QString::fromLocal8Bit(qgetenv("DISPLAY"))).toStdString());
    m_vtk->window->SetDisplayId(m_vtk->display.display);
    for (int i = 0; i < viewCount; ++i)
        m_scenes.push_back(std::make_unique<AvatarScene>(avatar));
    const int first = layout == Layout::ErrorOverlay ? 1 : 0;  // the reference is not drawn
    const int shown = viewCount - first;
    m_vtk->window->SetOffScreenRendering(1);
    m_vtk->window->SetSize(m_viewWidth * shown, m_viewHeight);
    // No multisampling and no FXAA: with software OpenGL either costs as much as the scene.
    m_vtk->window->SetMultiSamples(0);
    for (int i = first; i < viewCount; ++i) {
        auto r = vtkSmartPointer<vtkRenderer>::New();
        const int k = i - first;
        r->SetViewport(double(k) / shown, 0.0, double(k + 1) / shown, 1.0);
        setUpRenderer(r);
        r->SetActiveCamera(m_vtk->camera);
        m_scenes[size_t(i)]->addTo(r);
        if (layout == Layout::ErrorOverlay)
            m_scenes[size_t(i)]->showErrorAgainst(m_scenes[0].get(), 0.f);
        auto label = vtkSmartPointer<vtkTextActor>::New();
        label->GetTextProperty()->SetFontSize(std::max(12, m_viewHeight / 30));
        label->GetTextProperty()->SetColor(0.15, 0.15, 0.18);
        label->SetPosition(10, m_viewHeight - 10 - std::max(12, m_viewHeight / 30));  // in its viewport
        label->SetVisibility(false);
        r->AddActor2D(label);
        m_vtk->labels.push_back(label);
        m_vtk->window->AddRenderer(r);
        m_vtk->renderers.push_back(r);
    }
    setCameraPreset(CameraPreset::Front);
    m_vtk->grab->SetInput(m_vtk->window);
    m_vtk->grab->SetInputBufferTypeToRGB();
    m_vtk->grab->ReadFrontBufferOff();
    m_vtk->grab->ShouldRerenderOff();  // render() has just rendered: do not render twice
}

OffscreenRenderer::~OffscreenRenderer() = default;

int OffscreenRenderer::imageWidth() const
{
    return m_viewWidth * int(m_vtk->renderers.size());
}

Eigen::Vector2f OffscreenRenderer::project(const Eigen::Vector3f &world, int view) const
{
    vtkRenderer *r = m_vtk->renderers.at(size_t(view));
    r->SetWorldPoint(double(world.x()), double(world.y()), double(world.z()), 1.0);
    r->WorldToDisplay();
    double d[3];
    r->GetDisplayPoint(d);
    return {float(d[0]), float(m_viewHeight - 1 - d[1])};  // display y runs up from the bottom
}

AvatarScene &OffscreenRenderer::scene(int index)
{
    return *m_scenes.at(size_t(index));
}

void OffscreenRenderer::setCameraPreset(CameraPreset preset)
{
    m_preset = preset;
    frameAvatar(m_vtk->camera, m_scenes.front()->avatar(), preset, m_framing, double(m_viewWidth) / m_viewHeight);
}

void OffscreenRenderer::setFraming(Framing framing)
{
    m_framing = framing;
    setCameraPreset(m_preset);
}

void OffscreenRenderer::setLabels(const QStringList &labels)
{
    for (size_t i = 0; i < m_vtk->labels.size(); ++i) {
        const QString text = qsizetype(i) < labels.size() ? labels[qsizetype(i)] : QString();
        m_vtk->labels[i]->SetInput(text.toUtf8().constData());
        m_vtk->labels[i]->SetVisibility(!text.isEmpty());
    }
}

cv::Mat OffscreenRenderer::render(const std::vector<avatar::FacePose> &poses)
{
    if (poses.size() != m_scenes.size())
        throw std::invalid_argument("OffscreenRenderer::render: one pose per view expected");
    for (size_t i = 0; i < poses.size(); ++i)
        m_scenes[i]->setPose(poses[i]);
    if (m_layout == Layout::ErrorOverlay)
        for (size_t i = 1; i < m_scenes.size(); ++i) {
            const float range = m_maxError > 0.f ? m_maxError : std::max(m_scenes[i]->maxErrorAgainst(*m_scenes[0]), 1e-6f);
            m_scenes[i]->showErrorAgainst(m_scenes[0].get(), range);
        }
    m_vtk->window->Render();
    m_vtk->grab->Modified();
    m_vtk->grab->Update();
    vtkImageData *img = m_vtk->grab->GetOutput();
    int dims[3];
    img->GetDimensions(dims);
    const cv::Mat rgb(dims[1], dims[0], CV_8UC3, img->GetScalarPointer());
    cv::Mat bgr;
    cv::flip(rgb, bgr, 0);  // VTK's rows start at the bottom
    cv::cvtColor(bgr, bgr, cv::COLOR_RGB2BGR);
    return bgr;
}

cv::Mat renderFigureOne(OffscreenRenderer &renderer, const cv::Mat &videoFrame, const avatar::FacePose &groundTruth,
                        const avatar::FacePose &prediction)
{
    renderer.setLabels({QCoreApplication::translate("aubs", "Ground truth"), QCoreApplication::translate("aubs", "Prediction")});
    const cv::Mat avatars = renderer.render({groundTruth, prediction});
    if (videoFrame.empty())
        return avatars;
    cv::Mat frame;
    const double scale = double(avatars.rows) / videoFrame.rows;
    cv::resize(videoFrame, frame, cv::Size(std::max(1, int(videoFrame.cols * scale + 0.5)), avatars.rows), 0, 0,
               scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
    if (frame.channels() == 1)
        cv::cvtColor(frame, frame, cv::COLOR_GRAY2BGR);
    else if (frame.channels() == 4)
        cv::cvtColor(frame, frame, cv::COLOR_BGRA2BGR);
    cv::Mat figure;
    cv::hconcat(frame, avatars, figure);
    return figure;
}

}  // namespace aubs::render
