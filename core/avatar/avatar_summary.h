#pragma once
// What an avatar file holds, for `aubs inspect F.glb|F.gltf`: its meshes with their vertices,
// triangles and morph targets, which ARKit blend shape each target drives, which targets drive
// none, and which of the 52 shapes no mesh carries.

#include "core/avatar/avatar_model.h"

#include <QJsonObject>
#include <QString>

namespace aubs::avatar {

// True when the file is glTF: a .glb's magic "glTF", or a .gltf (JSON) by its extension. Reads at
// most the first 4 bytes.
bool isGltfFile(const QString &path);

// { path, format: "gltf", meshes: [{name, primitives, vertices, triangles, morph_targets,
//   arkit_targets}], vertices, triangles, morph_targets, arkit_shapes (driven, of 52),
//   mapping: {target: arkitName} (every mapped target), unmapped_targets, missing_shapes,
//   size: [x, y, z], face_size: [x, y, z] (model units), figure: bool }
QJsonObject describeAvatar(const Avatar &avatar);

}  // namespace aubs::avatar
