#include "scene_setup.h"

#include <cmath>
#include <vtkCamera.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

namespace aubs::render {

std::optional<CameraPreset> cameraPresetFromName(const QString &name)
{
    const QString n = name.trimmed().toLower();
    if (n == QLatin1String("front"))
        return CameraPreset::Front;
    if (n == QLatin1String("three-quarter") || n == QLatin1String("threequarter") || n == QLatin1String("34"))
        return CameraPreset::ThreeQuarter;
    if (n == QLatin1String("profile") || n == QLatin1String("side"))
        return CameraPreset::Profile;
    return std::nullopt;
}

QString cameraPresetName(CameraPreset preset)
{
    switch (preset) {
    case CameraPreset::Front: return QStringLiteral("front");
    case CameraPreset::ThreeQuarter: return QStringLiteral("three-quarter");
    case CameraPreset::Profile: return QStringLiteral("profile");
    }
    return {};
}

void setUpRenderer(vtkRenderer *renderer)
{
    // Three camera lights (they follow the camera when the view orbits), as a portrait
    // photographer sets them: angles are (elevation, azimuth) in degrees from the view direction.
    // Three rather than vtkLightKit's five: with software OpenGL every light costs per pixel.
    struct LightSpec {
        double elevation, azimuth, intensity, r, g, b;
    };
    const LightSpec specs[] = {
        {40.0, 30.0, 0.85, 1.00, 0.97, 0.92},   // key: high, from the viewer's right, warm
        {-10.0, -45.0, 0.38, 0.90, 0.94, 1.00}, // fill: low, from the other side, cool
        {30.0, 160.0, 0.45, 1.00, 1.00, 1.00},  // back: behind, rims the head against the background
    };
    renderer->RemoveAllLights();
    for (const LightSpec &s : specs) {
        vtkNew<vtkLight> light;
        light->SetLightTypeToCameraLight();
        light->SetFocalPoint(0.0, 0.0, 0.0);
        light->SetPosition(0.0, 0.0, 1.0);
        light->SetDirectionAngle(s.elevation, s.azimuth);
        light->SetIntensity(s.intensity);
        light->SetColor(s.r, s.g, s.b);
        renderer->AddLight(light);
    }
    renderer->SetAutomaticLightCreation(false);
    renderer->SetAmbient(0.25, 0.25, 0.25);
    renderer->GradientBackgroundOn();
    renderer->SetBackground(0.80, 0.82, 0.85);   // bottom
    renderer->SetBackground2(0.95, 0.96, 0.97);  // top
}

std::optional<Framing> framingFromName(const QString &name)
{
    if (name == QLatin1String("face"))
        return Framing::Face;
    if (name == QLatin1String("full"))
        return Framing::Full;
    return std::nullopt;
}

void frameAvatar(vtkCamera *camera, const avatar::Avatar &avatar, CameraPreset preset, Framing framing, double aspect)
{
    if (framing == Framing::Full)
        placeCamera(camera, avatar.bounds(), preset, aspect, true);
    else
        placeCamera(camera, avatar.faceBounds(), preset, aspect);
}

void placeCamera(vtkCamera *camera, const Eigen::AlignedBox3f &bounds, CameraPreset preset, double aspect, bool wholeBox)
{
    if (bounds.isEmpty())
        return;
    const Eigen::Vector3f size = bounds.sizes();
    // A head model runs from the neck to the crown: the face is its upper 70 %, frame that.
    const float frameHeight = (wholeBox ? 1.04f : 0.72f) * size.y();
    const Eigen::Vector3f focus(bounds.center().x(), bounds.max().y() - 0.5f * frameHeight, bounds.center().z());
    const double angleDeg = preset == CameraPreset::Front ? 0.0 : preset == CameraPreset::ThreeQuarter ? 35.0 : 90.0;
    // Toward the character's right (-x) for the three-quarter and profile views.
    const double a = angleDeg * M_PI / 180.0;
    const Eigen::Vector3d dir(-std::sin(a), 0.0, std::cos(a));
    const double viewAngle = 25.0;
    camera->SetViewAngle(viewAngle);
    const double halfHeight = 0.5 * std::max<double>(frameHeight, std::max(size.x(), size.z()) / std::max(aspect, 0.1));
    const double distance = halfHeight / std::tan(0.5 * viewAngle * M_PI / 180.0) + 0.5 * double(size.z());
    camera->SetFocalPoint(focus.x(), focus.y(), focus.z());
    camera->SetPosition(focus.x() + dir.x() * distance, focus.y() + dir.y() * distance, focus.z() + dir.z() * distance);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetClippingRange(distance * 0.05, distance * 4.0);
}

}  // namespace aubs::render
