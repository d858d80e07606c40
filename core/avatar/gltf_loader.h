#pragma once
// Loads any glTF 2.0 file (.gltf with external or embedded buffers, or binary .glb) into an
// avatar::Avatar with tinygltf: triangle primitives (strips and fans converted; points and lines
// skipped), morph targets from sparse or dense accessors, target names from mesh.extras.targetNames
// (or the first primitive's extras), the default scene's node hierarchy with TRS or matrix
// transforms, base colours and base-colour textures. Normals are computed where the file has none.
// Target names are mapped to ARKit with names::blendShape, so "JawOpen", "jaw_open",
// "blendShape1.jawOpen" and "browInnerUp_L" style names all drive the same weight.

#include "core/avatar/avatar_model.h"

#include <QByteArray>
#include <QString>

namespace aubs::avatar {

// Throws aubs::FileError naming the file (and the accessor, mesh or node) for anything it cannot read.
Avatar loadAvatar(const QString &path);
// The same from bytes (.glb, or .gltf with only data: URIs; external files are refused); name
// stands for the file in messages. The fuzz target's entry.
Avatar loadAvatarFromBytes(const QByteArray &bytes, const QString &name);

// Area-weighted vertex normals of a triangle list (also used after morphing).
std::vector<Eigen::Vector3f> computeNormals(const std::vector<Eigen::Vector3f> &positions,
                                            const std::vector<uint32_t> &triangles);

}  // namespace aubs::avatar
