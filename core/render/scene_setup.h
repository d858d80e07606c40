#pragma once
// What every avatar view shares, offscreen or in a window: three-point lighting, the camera
// presets and a neutral background.

#include "core/avatar/avatar_model.h"

#include <Eigen/Geometry>
#include <QString>
#include <optional>

class vtkCamera;
class vtkRenderer;

namespace aubs::render {

enum class CameraPreset { Front, ThreeQuarter, Profile };

// What the camera frames: the face (Avatar::faceBounds: a full-body figure's head, not the figure
// with a face a few dozen pixels wide) or the whole avatar.
enum class Framing { Face, Full };
// "face", "full"; nullopt otherwise.
std::optional<Framing> framingFromName(const QString &name);

// "front", "three-quarter" (or "34"), "profile"; nullopt otherwise.
std::optional<CameraPreset> cameraPresetFromName(const QString &name);
QString cameraPresetName(CameraPreset preset);

// Three-point lighting (key, fill, back) that follows the camera, and a light grey gradient
// background.
void setUpRenderer(vtkRenderer *renderer);

// Frames the face (the upper part of bounds, where an avatar head has its face) from the front,
// from 35 degrees toward the character's right, or from the character's right side, for a
// viewport of the given aspect (width / height).
// With wholeBox, the whole of bounds is framed instead (a full figure).
void placeCamera(vtkCamera *camera, const Eigen::AlignedBox3f &bounds, CameraPreset preset, double aspect, bool wholeBox = false);
// placeCamera around the avatar's face bounds, or around all of it for Framing::Full.
void frameAvatar(vtkCamera *camera, const avatar::Avatar &avatar, CameraPreset preset, Framing framing, double aspect);

}  // namespace aubs::render
