#include "avatar_model.h"

#include <algorithm>

namespace aubs::avatar {

Eigen::AlignedBox3f Avatar::bounds() const
{
    Eigen::AlignedBox3f box;
    for (const Node &node : nodes) {
        if (node.mesh < 0)
            continue;
        for (const Primitive &p : meshes[size_t(node.mesh)].primitives)
            for (const Eigen::Vector3f &v : p.positions)
                box.extend(node.world * v);
    }
    return box;
}

bool Avatar::meshHasArkitTargets(int m) const
{
    const std::vector<int> &index = meshes[size_t(m)].arkitIndex;
    return std::any_of(index.begin(), index.end(), [](int i) { return i >= 0; });
}

Eigen::AlignedBox3f Avatar::faceBounds() const
{
    const Eigen::AlignedBox3f all = bounds();
    Eigen::AlignedBox3f carriers, moved;
    for (const Node &node : nodes) {
        if (node.mesh < 0 || !meshHasArkitTargets(node.mesh))
            continue;
        const Mesh &mesh = meshes[size_t(node.mesh)];
        for (const Primitive &p : mesh.primitives) {
            for (const Eigen::Vector3f &v : p.positions)
                carriers.extend(node.world * v);
            for (size_t t = 0; t < p.targets.size() && t < mesh.arkitIndex.size(); ++t)
                if (mesh.arkitIndex[t] >= 0)
                    for (uint32_t i : p.targets[t].indices)
                        moved.extend(node.world * p.positions[i]);
        }
    }
    if (carriers.isEmpty())
        return all;
    if (carriers.sizes().y() < 0.5f * all.sizes().y() || moved.isEmpty())
        return carriers;
    // One mesh for the whole figure: the moving face (brows to chin), grown to a head (forehead
    // and crown above, a little neck below, ears at the sides).
    const Eigen::Vector3f size = moved.sizes();
    const float h = size.y();
    Eigen::AlignedBox3f head(moved.min() - Eigen::Vector3f(0.15f * size.x(), 0.25f * h, 0.15f * size.z()),
                             moved.max() + Eigen::Vector3f(0.15f * size.x(), 0.6f * h, 0.15f * size.z()));
    return head.intersection(all);
}

bool Avatar::isFigure() const
{
    const Eigen::AlignedBox3f all = bounds(), face = faceBounds();
    return !all.isEmpty() && !face.isEmpty() && face.sizes().y() < 0.5f * all.sizes().y();
}

int Avatar::vertexCount() const
{
    int n = 0;
    for (const Mesh &m : meshes)
        for (const Primitive &p : m.primitives)
            n += int(p.positions.size());
    return n;
}

}  // namespace aubs::avatar
