#pragma once
// An avatar as loaded from glTF 2.0: the node hierarchy with world transforms, meshes of
// triangle primitives with their morph targets (sparse: only the vertices a target moves),
// materials with a base colour and an optional base-colour texture, and for every mesh the
// ARKit blend shape each morph target stands for.
//
// Plain data, no rendering: core/render and widgets/avatar draw it, MorphEvaluator deforms it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <QString>
#include <QStringList>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace aubs::avatar {

// A morph target of one primitive: the vertices it moves and by how much (model units).
struct MorphTarget {
    std::vector<uint32_t> indices;       // ascending vertex indices
    std::vector<Eigen::Vector3f> deltas; // one per index
};

struct Primitive {
    std::vector<Eigen::Vector3f> positions;  // rest positions
    std::vector<Eigen::Vector3f> normals;    // rest normals (computed when the file has none)
    std::vector<Eigen::Vector2f> texcoords;  // TEXCOORD_0, empty when absent
    std::vector<uint32_t> triangles;         // 3 indices per triangle
    int material = -1;                       // index into Avatar::materials, -1 for the default
    std::vector<MorphTarget> targets;        // one per Mesh::targetNames entry
};

struct Mesh {
    QString name;
    std::vector<Primitive> primitives;
    QStringList targetNames;        // as in the file (generated "target<N>" when it names none)
    std::vector<float> weights;     // the file's default weights, one per target
    std::vector<int> arkitIndex;    // per target: index in vocab::arkitAppleOrder(), or -1
};

struct Node {
    QString name;
    int parent = -1;
    int mesh = -1;
    Eigen::Affine3f local = Eigen::Affine3f::Identity();
    Eigen::Affine3f world = Eigen::Affine3f::Identity();
};

struct Material {
    QString name;
    Eigen::Vector4f baseColor = Eigen::Vector4f::Ones();  // linear RGBA
    float metallic = 0.f;
    float roughness = 1.f;
    int baseColorTexture = -1;  // index into Avatar::textures
    bool doubleSided = false;
    bool blend = false;         // alphaMode BLEND
};

struct Avatar {
    QString path;
    QString copyright;
    std::vector<Node> nodes;        // parents before children
    std::vector<Mesh> meshes;
    std::vector<Material> materials;
    std::vector<cv::Mat> textures;  // 8-bit RGBA, row 0 at the top as in the image file

    // How the morph targets map to the 52 ARKit shapes (vocab::arkitAppleOrder()).
    QStringList unmappedTargets;  // target names no ARKit shape matched (once each)
    QStringList missingShapes;    // ARKit shapes that no mesh carries

    // Axis-aligned bounds of all rest positions in world space.
    Eigen::AlignedBox3f bounds() const;
    // The head, where the camera looks by default: the world bounds of the meshes that carry ARKit
    // morph targets (a Ready Player Me figure's head, teeth and eyes; the bundled head whole).
    // When those meshes are the whole figure (one mesh for everything), the vertices the ARKit
    // targets move, grown up to the crown. All of bounds() when no target maps to ARKit.
    Eigen::AlignedBox3f faceBounds() const;
    // True for a figure rather than a head: its face bounds are under half its height. Only the
    // meshes with ARKit targets then turn with the head (not the body below the neck).
    bool isFigure() const;
    // Whether mesh m carries at least one morph target mapped to ARKit.
    bool meshHasArkitTargets(int m) const;
    int vertexCount() const;
};

}  // namespace aubs::avatar
