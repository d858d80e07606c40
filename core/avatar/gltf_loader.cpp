#include "gltf_loader.h"

#include "core/avatar/gltf_accessor.h"
#include "core/avatar/target_mapping.h"
#include "core/io/file_bytes.h"
#include "core/io/file_error.h"

#include <QFile>
#include <QFileInfo>
#include <numeric>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <tiny_gltf.h>

namespace aubs::avatar {
namespace {

// tinygltf's own image decoding depends on how the distribution built it; OpenCV decodes PNG
// and JPEG here for certain. Images are kept as 8-bit RGBA.
bool decodeImage(tinygltf::Image *image, const int, std::string *err, std::string *, int, int,
                 const unsigned char *bytes, int size, void *)
{
    const cv::Mat encoded(1, size, CV_8U, const_cast<unsigned char *>(bytes));
    cv::Mat decoded = cv::imdecode(encoded, cv::IMREAD_UNCHANGED);
    if (decoded.empty()) {
        if (err)
            *err += "image '" + image->name + image->uri + "' could not be decoded\n";
        return false;
    }
    if (decoded.depth() != CV_8U)
        decoded.convertTo(decoded, CV_8U, decoded.depth() == CV_16U ? 1.0 / 257.0 : 255.0);
    cv::Mat rgba;
    switch (decoded.channels()) {
    case 1: cv::cvtColor(decoded, rgba, cv::COLOR_GRAY2RGBA); break;
    case 3: cv::cvtColor(decoded, rgba, cv::COLOR_BGR2RGBA); break;
    default: cv::cvtColor(decoded, rgba, cv::COLOR_BGRA2RGBA); break;
    }
    image->width = rgba.cols;
    image->height = rgba.rows;
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image.assign(rgba.data, rgba.data + rgba.total() * 4);
    return true;
}

Eigen::Affine3f localTransform(const tinygltf::Node &n)
{
    Eigen::Affine3f t = Eigen::Affine3f::Identity();
    if (n.matrix.size() == 16) {
        Eigen::Matrix4d m;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                m(r, c) = n.matrix[size_t(c * 4 + r)];  // glTF matrices are column-major
        t.matrix() = m.cast<float>();
        return t;
    }
    if (n.translation.size() == 3)
        t.translate(Eigen::Vector3f(float(n.translation[0]), float(n.translation[1]), float(n.translation[2])));
    if (n.rotation.size() == 4)  // glTF quaternions are x, y, z, w
        t.rotate(Eigen::Quaternionf(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]),
                                    float(n.rotation[2])).normalized());
    if (n.scale.size() == 3)
        t.scale(Eigen::Vector3f(float(n.scale[0]), float(n.scale[1]), float(n.scale[2])));
    return t;
}

QStringList namesFromExtras(const tinygltf::Value &extras)
{
    QStringList names;
    if (!extras.IsObject() || !extras.Has("targetNames"))
        return names;
    const tinygltf::Value &list = extras.Get("targetNames");
    for (size_t i = 0; list.IsArray() && i < list.ArrayLen(); ++i)
        names << (list.Get(int(i)).IsString() ? QString::fromStdString(list.Get(int(i)).Get<std::string>()) : QString());
    return names;
}

std::vector<Eigen::Vector3f> toVec3(const std::vector<float> &f)
{
    std::vector<Eigen::Vector3f> v(f.size() / 3);
    if (!v.empty())  // an empty accessor has no data pointer, and memcpy may not take null
        std::memcpy(static_cast<void *>(v.data()), f.data(), v.size() * sizeof(Eigen::Vector3f));
    return v;
}

// Triangles of a primitive in any triangle mode; empty for points and lines.
std::vector<uint32_t> triangleList(const std::vector<uint32_t> &idx, int mode)
{
    std::vector<uint32_t> tris;
    if (mode == TINYGLTF_MODE_TRIANGLES || mode == -1) {
        tris.assign(idx.begin(), idx.begin() + ptrdiff_t(idx.size() / 3 * 3));
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (size_t i = 2; i < idx.size(); ++i) {
            const bool even = i % 2 == 0;  // keep the winding consistent
            tris.insert(tris.end(), {idx[i - 2], even ? idx[i - 1] : idx[i], even ? idx[i] : idx[i - 1]});
        }
    } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
        for (size_t i = 2; i < idx.size(); ++i)
            tris.insert(tris.end(), {idx[0], idx[i - 1], idx[i]});
    }
    return tris;
}

MorphTarget readTarget(const AccessorReader &reader, int accessor, size_t vertexCount, const QString &path,
                       const QString &where)
{
    if (reader.accessor(accessor).count != vertexCount)
        throw FileError(path, QStringLiteral("%1: morph target accessor %2 has %3 elements, the primitive %4 vertices")
                                  .arg(where).arg(accessor).arg(reader.accessor(accessor).count).arg(vertexCount));
    MorphTarget t;
    std::vector<uint32_t> idx;
    std::vector<float> values;
    if (reader.sparseOnly(accessor, idx, values, 3)) {
        // Stored pairs, sorted (glTF requires strictly increasing sparse indices; be lenient).
        std::vector<size_t> order(idx.size());
        std::iota(order.begin(), order.end(), size_t(0));
        std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return idx[a] < idx[b]; });
        for (size_t k : order) {
            t.indices.push_back(idx[k]);
            t.deltas.emplace_back(values[3 * k], values[3 * k + 1], values[3 * k + 2]);
        }
        return t;
    }
    const std::vector<float> dense = reader.floats(accessor, 3);  // keep only the vertices that move
    for (size_t v = 0; v < vertexCount; ++v) {
        const Eigen::Vector3f d(dense[3 * v], dense[3 * v + 1], dense[3 * v + 2]);
        if (d.x() != 0.f || d.y() != 0.f || d.z() != 0.f) {
            t.indices.push_back(uint32_t(v));
            t.deltas.push_back(d);
        }
    }
    return t;
}

Primitive readPrimitive(const tinygltf::Model &model, const AccessorReader &reader, const tinygltf::Primitive &p,
                        const QString &path, const QString &where)
{
    Primitive out;
    const auto pos = p.attributes.find("POSITION");
    if (pos == p.attributes.end())
        throw FileError(path, QStringLiteral("%1 has no POSITION attribute").arg(where));
    out.positions = toVec3(reader.floats(pos->second, 3));
    const size_t n = out.positions.size();
    std::vector<uint32_t> idx;
    if (p.indices >= 0) {
        idx = reader.indices(p.indices);
        for (uint32_t i : idx)
            if (i >= n)
                throw FileError(path, QStringLiteral("%1: index %2 is out of range (%3 vertices)").arg(where).arg(i).arg(n));
    } else {
        idx.resize(n);
        std::iota(idx.begin(), idx.end(), 0u);
    }
    out.triangles = triangleList(idx, p.mode);
    if (const auto nrm = p.attributes.find("NORMAL"); nrm != p.attributes.end()) {
        out.normals = toVec3(reader.floats(nrm->second, 3));
        if (out.normals.size() != n)
            throw FileError(path, QStringLiteral("%1: NORMAL has %2 elements, POSITION %3").arg(where).arg(out.normals.size()).arg(n));
    } else {
        out.normals = computeNormals(out.positions, out.triangles);
    }
    if (const auto uv = p.attributes.find("TEXCOORD_0"); uv != p.attributes.end()) {
        const std::vector<float> f = reader.floats(uv->second, 2);
        if (f.size() != 2 * n)
            throw FileError(path, QStringLiteral("%1: TEXCOORD_0 has %2 elements, POSITION %3").arg(where).arg(f.size() / 2).arg(n));
        out.texcoords.resize(n);
        for (size_t i = 0; i < n; ++i)
            out.texcoords[i] = Eigen::Vector2f(f[2 * i], f[2 * i + 1]);
    }
    out.material = p.material >= 0 && size_t(p.material) < model.materials.size() ? p.material : -1;
    for (size_t t = 0; t < p.targets.size(); ++t) {
        const auto tp = p.targets[t].find("POSITION");
        // A target without POSITION (normals or colours only) moves nothing here.
        out.targets.push_back(tp == p.targets[t].end()
                                  ? MorphTarget{}
                                  : readTarget(reader, tp->second, n, path, where + QStringLiteral(" target %1").arg(t)));
    }
    return out;
}

Mesh readMesh(const tinygltf::Model &model, const AccessorReader &reader, int index, const QString &path)
{
    const tinygltf::Mesh &m = model.meshes[size_t(index)];
    Mesh out;
    out.name = QString::fromStdString(m.name);
    size_t targetCount = 0;
    for (size_t i = 0; i < m.primitives.size(); ++i) {
        const QString where = QStringLiteral("mesh %1 ('%2') primitive %3").arg(index).arg(out.name).arg(i);
        if (m.primitives[i].mode != TINYGLTF_MODE_TRIANGLES && m.primitives[i].mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
            m.primitives[i].mode != TINYGLTF_MODE_TRIANGLE_FAN && m.primitives[i].mode != -1)
            continue;  // points and lines are not part of a face
        Primitive prim = readPrimitive(model, reader, m.primitives[i], path, where);
        if (!out.primitives.empty() && prim.targets.size() != targetCount)
            throw FileError(path, QStringLiteral("%1 has %2 morph targets, the mesh's first primitive %3 (glTF requires the same number)")
                                      .arg(where).arg(prim.targets.size()).arg(targetCount));
        targetCount = prim.targets.size();
        out.primitives.push_back(std::move(prim));
    }
    out.targetNames = namesFromExtras(m.extras);
    if (out.targetNames.isEmpty() && !m.primitives.empty())
        out.targetNames = namesFromExtras(m.primitives[0].extras);
    if (out.targetNames.size() != qsizetype(targetCount)) {
        if (!out.targetNames.isEmpty())
            throw FileError(path, QStringLiteral("mesh %1 ('%2') names %3 morph targets in extras.targetNames but has %4")
                                      .arg(index).arg(out.name).arg(out.targetNames.size()).arg(targetCount));
        for (size_t t = 0; t < targetCount; ++t)
            out.targetNames << QStringLiteral("target%1").arg(t);
    }
    out.weights.assign(targetCount, 0.f);
    for (size_t t = 0; t < targetCount && t < m.weights.size(); ++t)
        out.weights[t] = float(m.weights[t]);
    return out;
}

void readNodes(const tinygltf::Model &model, Avatar &avatar, const QString &path)
{
    std::vector<int> roots;
    if (!model.scenes.empty()) {
        const int scene = model.defaultScene >= 0 && size_t(model.defaultScene) < model.scenes.size() ? model.defaultScene : 0;
        roots = model.scenes[size_t(scene)].nodes;
    } else {  // no scene: every node that is nobody's child
        std::vector<bool> isChild(model.nodes.size(), false);
        for (const tinygltf::Node &n : model.nodes)
            for (int c : n.children)
                if (c >= 0 && size_t(c) < isChild.size())
                    isChild[size_t(c)] = true;
        for (size_t i = 0; i < model.nodes.size(); ++i)
            if (!isChild[i])
                roots.push_back(int(i));
    }
    // Breadth-first so that parents come before children; depth bounded against cycles.
    std::vector<std::pair<int, int>> queue;  // (gltf node, parent index in avatar.nodes)
    for (int r : roots)
        queue.emplace_back(r, -1);
    for (size_t q = 0; q < queue.size(); ++q) {
        const auto [index, parent] = queue[q];
        if (index < 0 || size_t(index) >= model.nodes.size())
            throw FileError(path, QStringLiteral("node %1 does not exist").arg(index));
        if (avatar.nodes.size() > model.nodes.size() * 4 + 16)
            throw FileError(path, QStringLiteral("the node hierarchy has a cycle (node %1)").arg(index));
        const tinygltf::Node &n = model.nodes[size_t(index)];
        Node node;
        node.name = QString::fromStdString(n.name);
        node.parent = parent;
        node.mesh = n.mesh >= 0 && size_t(n.mesh) < model.meshes.size() ? n.mesh : -1;
        node.local = localTransform(n);
        node.world = parent < 0 ? node.local : avatar.nodes[size_t(parent)].world * node.local;
        avatar.nodes.push_back(node);
        for (int c : n.children)
            queue.emplace_back(c, int(avatar.nodes.size()) - 1);
    }
}

}  // namespace

std::vector<Eigen::Vector3f> computeNormals(const std::vector<Eigen::Vector3f> &positions,
                                            const std::vector<uint32_t> &triangles)
{
    std::vector<Eigen::Vector3f> n(positions.size(), Eigen::Vector3f::Zero());
    for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
        const Eigen::Vector3f &a = positions[triangles[t]];
        const Eigen::Vector3f fn = (positions[triangles[t + 1]] - a).cross(positions[triangles[t + 2]] - a);
        for (int k = 0; k < 3; ++k)
            n[triangles[t + size_t(k)]] += fn;
    }
    for (Eigen::Vector3f &v : n)
        v = v.squaredNorm() > 0.f ? v.normalized() : Eigen::Vector3f::UnitZ();
    return n;
}

namespace {

// What follows tinygltf's parse: our own validation (accessors, buffer bounds, morph targets,
// nodes) and the conversion to an Avatar. Shared by the file and the in-memory entry.
Avatar avatarFromModel(const tinygltf::Model &model, const QString &path)
{
    Avatar avatar;
    avatar.path = path;
    avatar.copyright = QString::fromStdString(model.asset.copyright);
    const AccessorReader reader(model, path);
    for (const tinygltf::Image &img : model.images) {
        cv::Mat m;
        if (img.width > 0 && img.height > 0 && img.component == 4 && img.image.size() >= size_t(img.width * img.height * 4))
            m = cv::Mat(img.height, img.width, CV_8UC4, const_cast<unsigned char *>(img.image.data())).clone();
        avatar.textures.push_back(m);
    }
    for (const tinygltf::Material &m : model.materials) {
        Material mat;
        mat.name = QString::fromStdString(m.name);
        const auto &pbr = m.pbrMetallicRoughness;
        if (pbr.baseColorFactor.size() == 4)
            mat.baseColor = Eigen::Vector4f(float(pbr.baseColorFactor[0]), float(pbr.baseColorFactor[1]),
                                            float(pbr.baseColorFactor[2]), float(pbr.baseColorFactor[3]));
        mat.metallic = float(pbr.metallicFactor);
        mat.roughness = float(pbr.roughnessFactor);
        const int tex = pbr.baseColorTexture.index;
        if (tex >= 0 && size_t(tex) < model.textures.size()) {
            const int source = model.textures[size_t(tex)].source;
            if (source >= 0 && size_t(source) < avatar.textures.size() && !avatar.textures[size_t(source)].empty())
                mat.baseColorTexture = source;
        }
        mat.doubleSided = m.doubleSided;
        mat.blend = m.alphaMode == "BLEND";
        avatar.materials.push_back(mat);
    }
    for (size_t i = 0; i < model.meshes.size(); ++i)
        avatar.meshes.push_back(readMesh(model, reader, int(i), path));
    readNodes(model, avatar, path);
    bindToArkit(avatar);
    return avatar;
}

void throwUnreadable(const QString &path, const std::string &err, const std::string &warn)
{
    throw FileError(path, QStringLiteral("not a readable glTF 2.0 file: %1")
                              .arg(QString::fromStdString(err.empty() ? warn : err).trimmed()));
}

// In-memory input may name no files: external buffer and image URIs are refused (a fuzzer's
// bytes must not make the loader open arbitrary paths). Every file "exists", so that tinygltf
// goes on to the read below, which refuses it with a message saying why.
bool anyFileExists(const std::string &, void *) { return true; }
std::string sameFilePath(const std::string &p, void *) { return p; }
bool refuseFileRead(std::vector<unsigned char> *, std::string *err, const std::string &p, void *)
{
    if (err)
        *err += "external file '" + p + "' referenced from in-memory glTF\n";
    return false;
}
bool refuseFileWrite(std::string *, const std::string &, const std::vector<unsigned char> &, void *) { return false; }

// tinygltf passes sizes as unsigned int (and a GLB's length field is 32 bits): 2 GiB keeps every
// size it computes in range, far beyond any avatar. A larger or memory-exceeding file is refused
// before tinygltf reads it whole.
constexpr qint64 kMaxAvatarBytes = qint64(2) << 30;

// tinygltf's reader for the file and its external buffers and images, with that limit.
bool readBoundedFile(std::vector<unsigned char> *out, std::string *err, const std::string &p, void *)
{
    try {
        const QByteArray bytes = readFileBytes(QFile::decodeName(p.c_str()), kMaxAvatarBytes);
        out->assign(bytes.begin(), bytes.end());
        return true;
    } catch (const FileError &e) {
        if (err)
            *err += e.toString().toStdString() + "\n";
        return false;
    }
}

}  // namespace

Avatar loadAvatar(const QString &path)
{
    if (!QFileInfo::exists(path))
        throw FileError(path, QStringLiteral("the avatar file does not exist"));
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw FileError(path, QStringLiteral("cannot open the avatar file: %1").arg(file.errorString()));
    const bool binary = file.peek(4) == QByteArrayLiteral("glTF");
    checkFileSize(path, file.size(), kMaxAvatarBytes);
    file.close();

    tinygltf::TinyGLTF gltf;
    gltf.SetImageLoader(&decodeImage, nullptr);
    gltf.SetFsCallbacks({&tinygltf::FileExists, &tinygltf::ExpandFilePath, &readBoundedFile, &tinygltf::WriteWholeFile, nullptr});
    tinygltf::Model model;
    std::string err, warn;
    const std::string p = QFile::encodeName(path).toStdString();
    const bool ok = binary ? gltf.LoadBinaryFromFile(&model, &err, &warn, p) : gltf.LoadASCIIFromFile(&model, &err, &warn, p);
    if (!ok)
        throwUnreadable(path, err, warn);
    return avatarFromModel(model, path);
}

Avatar loadAvatarFromBytes(const QByteArray &bytes, const QString &name)
{
    tinygltf::TinyGLTF gltf;
    gltf.SetImageLoader(&decodeImage, nullptr);
    gltf.SetFsCallbacks({&anyFileExists, &sameFilePath, &refuseFileRead, &refuseFileWrite, nullptr});
    tinygltf::Model model;
    std::string err, warn;
    const auto *data = reinterpret_cast<const unsigned char *>(bytes.constData());
    const bool ok = bytes.startsWith("glTF")
                        ? gltf.LoadBinaryFromMemory(&model, &err, &warn, data, unsigned(bytes.size()))
                        : gltf.LoadASCIIFromString(&model, &err, &warn, bytes.constData(), unsigned(bytes.size()), "");
    if (!ok)
        throwUnreadable(name, err, warn);
    return avatarFromModel(model, name);
}

}  // namespace aubs::avatar
