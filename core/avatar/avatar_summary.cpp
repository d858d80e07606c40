#include "core/avatar/avatar_summary.h"

#include "core/model/vocabulary.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QSet>

namespace aubs::avatar {

bool isGltfFile(const QString &path)
{
    if (QFileInfo(path).suffix().compare(QLatin1String("gltf"), Qt::CaseInsensitive) == 0)
        return true;
    QFile f(path);
    return f.open(QIODevice::ReadOnly) && f.read(4) == "glTF";
}

namespace {

QJsonArray sizeOf(const Eigen::AlignedBox3f &box)
{
    if (box.isEmpty())
        return {0, 0, 0};
    const Eigen::Vector3f s = box.sizes();
    return {double(s.x()), double(s.y()), double(s.z())};
}

}  // namespace

QJsonObject describeAvatar(const Avatar &avatar)
{
    const QStringList &arkit = vocab::arkitAppleOrder();
    QJsonArray meshes;
    QJsonObject mapping;
    QSet<int> driven;
    int vertices = 0, triangles = 0, targets = 0;
    for (const Mesh &m : avatar.meshes) {
        int v = 0, t = 0, mapped = 0;
        for (const Primitive &p : m.primitives) {
            v += int(p.positions.size());
            t += int(p.triangles.size() / 3);
        }
        for (int i = 0; i < m.targetNames.size(); ++i) {
            const int a = size_t(i) < m.arkitIndex.size() ? m.arkitIndex[size_t(i)] : -1;
            if (a < 0)
                continue;
            ++mapped;
            driven.insert(a);
            mapping.insert(m.targetNames[i], arkit[a]);
        }
        meshes.append(QJsonObject{{QStringLiteral("name"), m.name},
                                  {QStringLiteral("primitives"), int(m.primitives.size())},
                                  {QStringLiteral("vertices"), v},
                                  {QStringLiteral("triangles"), t},
                                  {QStringLiteral("morph_targets"), int(m.targetNames.size())},
                                  {QStringLiteral("arkit_targets"), mapped}});
        vertices += v;
        triangles += t;
        targets += int(m.targetNames.size());
    }
    return {{QStringLiteral("path"), avatar.path},
            {QStringLiteral("format"), QStringLiteral("gltf")},
            {QStringLiteral("meshes"), meshes},
            {QStringLiteral("vertices"), vertices},
            {QStringLiteral("triangles"), triangles},
            {QStringLiteral("morph_targets"), targets},
            {QStringLiteral("arkit_shapes"), int(driven.size())},
            {QStringLiteral("mapping"), mapping},
            {QStringLiteral("unmapped_targets"), QJsonArray::fromStringList(avatar.unmappedTargets)},
            {QStringLiteral("missing_shapes"), QJsonArray::fromStringList(avatar.missingShapes)},
            {QStringLiteral("size"), sizeOf(avatar.bounds())},
            {QStringLiteral("face_size"), sizeOf(avatar.faceBounds())},
            {QStringLiteral("figure"), avatar.isFigure()}};
}

}  // namespace aubs::avatar
