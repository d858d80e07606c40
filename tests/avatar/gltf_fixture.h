#pragma once
// Writes small glTF 2.0 files with tinygltf for the avatar tests: a few meshes, each a grid of
// triangles with named morph targets stored sparse or dense, in a node hierarchy.

#include <Eigen/Core>
#include <QString>
#include <QStringList>
#include <array>
#include <vector>

namespace aubs::test {

struct FixtureTarget {
    QString name;
    std::vector<std::pair<uint32_t, Eigen::Vector3f>> moves;  // vertex, delta
};

struct FixtureMesh {
    QString name;
    std::vector<Eigen::Vector3f> positions;
    std::vector<uint32_t> triangles;
    std::vector<FixtureTarget> targets;
    bool sparse = true;
    bool namesOnPrimitive = false;   // targetNames in primitive.extras instead of mesh.extras
    bool withNormals = false;
    std::array<double, 4> colour = {0.8, 0.6, 0.5, 1.0};
    std::vector<Eigen::Vector2f> texcoords;  // with a texture when not empty
    // Node: parent index among the fixture's meshes (-1 root), translation, uniform scale.
    int parent = -1;
    Eigen::Vector3f translation = Eigen::Vector3f::Zero();
    double scale = 1.0;
};

// An n x n vertex grid in the z = 0 plane, spacing 1, two triangles per cell.
FixtureMesh gridMesh(const QString &name, int n);

// A full-body figure as a Ready Player Me avatar is laid out: a blue body 1.8 units tall without
// morph targets, and above it a small red head, 0.2 wide, that carries jawOpen and eyeBlinkLeft.
std::vector<FixtureMesh> fullBodyFigure();

// Writes the meshes as .gltf (embedded buffers) or .glb. A mesh with texcoords gets a 4x4 PNG
// texture whose top-left pixel is pure red.
void writeGltf(const QString &path, const std::vector<FixtureMesh> &meshes, bool binary);

}  // namespace aubs::test
