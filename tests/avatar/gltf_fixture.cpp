#include "gltf_fixture.h"

#include <QTest>
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <tiny_gltf.h>

namespace aubs::test {
namespace {

int addView(tinygltf::Model &m, const void *data, size_t bytes)
{
    auto &buf = m.buffers[0].data;
    while (buf.size() % 4)
        buf.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = buf.size();
    v.byteLength = bytes;
    buf.resize(buf.size() + bytes);
    std::memcpy(buf.data() + v.byteOffset, data, bytes);
    m.bufferViews.push_back(v);
    return int(m.bufferViews.size()) - 1;
}

int addAccessor(tinygltf::Model &m, int view, int componentType, int type, size_t count)
{
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = componentType;
    a.type = type;
    a.count = count;
    m.accessors.push_back(a);
    return int(m.accessors.size()) - 1;
}

tinygltf::Value names(const std::vector<FixtureTarget> &targets)
{
    tinygltf::Value::Array a;
    for (const FixtureTarget &t : targets)
        a.emplace_back(t.name.toStdString());
    return tinygltf::Value(tinygltf::Value::Object{{"targetNames", tinygltf::Value(a)}});
}

}  // namespace

FixtureMesh gridMesh(const QString &name, int n)
{
    FixtureMesh m;
    m.name = name;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            m.positions.emplace_back(float(x), float(y), 0.f);
    for (int y = 0; y + 1 < n; ++y)
        for (int x = 0; x + 1 < n; ++x) {
            const uint32_t a = uint32_t(y * n + x), b = a + 1, c = a + uint32_t(n), d = c + 1;
            m.triangles.insert(m.triangles.end(), {a, b, d, a, d, c});
        }
    return m;
}

std::vector<FixtureMesh> fullBodyFigure()
{
    FixtureMesh body = gridMesh(QStringLiteral("Body"), 10);
    body.scale = 0.2;  // 1.8 x 1.8
    body.colour = {0.1, 0.2, 0.9, 1.0};
    FixtureMesh head = gridMesh(QStringLiteral("Head"), 5);
    head.scale = 0.05;  // 0.2 x 0.2, centred over the body
    head.translation = Eigen::Vector3f(0.8f, 1.85f, 0.05f);
    head.colour = {0.9, 0.05, 0.05, 1.0};
    head.targets.push_back({QStringLiteral("jawOpen"), {{0, {0, -0.5f, 0}}, {1, {0, -0.5f, 0}}, {2, {0, -0.5f, 0}}}});
    head.targets.push_back({QStringLiteral("EyeBlink_L"), {{18, {0, -0.2f, 0}}}});
    return {body, head};
}

void writeGltf(const QString &path, const std::vector<FixtureMesh> &meshes, bool binary)
{
    tinygltf::Model m;
    m.asset.version = "2.0";
    m.buffers.emplace_back();
    std::vector<std::vector<int>> children(meshes.size());
    for (size_t i = 0; i < meshes.size(); ++i) {
        const FixtureMesh &f = meshes[i];
        tinygltf::Primitive p;
        p.mode = TINYGLTF_MODE_TRIANGLES;
        const int pos = addAccessor(m, addView(m, f.positions.data(), f.positions.size() * 12),
                                    TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, f.positions.size());
        m.accessors[size_t(pos)].minValues = {0, 0, 0};
        m.accessors[size_t(pos)].maxValues = {100, 100, 100};
        p.attributes["POSITION"] = pos;
        if (f.withNormals) {
            const std::vector<Eigen::Vector3f> normals(f.positions.size(), Eigen::Vector3f::UnitZ());
            p.attributes["NORMAL"] = addAccessor(m, addView(m, normals.data(), normals.size() * 12),
                                                 TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, normals.size());
        }
        // Indices as unsigned shorts, to exercise another component type than the ICT GLB's.
        std::vector<uint16_t> idx(f.triangles.begin(), f.triangles.end());
        p.indices = addAccessor(m, addView(m, idx.data(), idx.size() * 2), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                TINYGLTF_TYPE_SCALAR, idx.size());
        for (const FixtureTarget &t : f.targets) {
            int acc;
            if (f.sparse) {
                std::vector<uint32_t> vi;
                std::vector<Eigen::Vector3f> vd;
                for (const auto &[v, d] : t.moves) {
                    vi.push_back(v);
                    vd.push_back(d);
                }
                acc = addAccessor(m, -1, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, f.positions.size());
                auto &a = m.accessors[size_t(acc)];
                a.sparse.isSparse = true;
                a.sparse.count = int(vi.size());
                a.sparse.indices.bufferView = addView(m, vi.data(), vi.size() * 4);
                a.sparse.indices.byteOffset = 0;
                a.sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
                a.sparse.values.bufferView = addView(m, vd.data(), vd.size() * 12);
                a.sparse.values.byteOffset = 0;
            } else {
                std::vector<Eigen::Vector3f> dense(f.positions.size(), Eigen::Vector3f::Zero());
                for (const auto &[v, d] : t.moves)
                    dense[v] = d;
                acc = addAccessor(m, addView(m, dense.data(), dense.size() * 12), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                  TINYGLTF_TYPE_VEC3, dense.size());
            }
            m.accessors[size_t(acc)].minValues = {-100, -100, -100};
            m.accessors[size_t(acc)].maxValues = {100, 100, 100};
            p.targets.push_back({{"POSITION", acc}});
        }
        tinygltf::Material mat;
        mat.name = f.name.toStdString() + "_material";
        mat.pbrMetallicRoughness.baseColorFactor = {f.colour[0], f.colour[1], f.colour[2], f.colour[3]};
        if (!f.texcoords.empty()) {
            p.attributes["TEXCOORD_0"] = addAccessor(m, addView(m, f.texcoords.data(), f.texcoords.size() * 8),
                                                     TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, f.texcoords.size());
            cv::Mat img(4, 4, CV_8UC3, cv::Scalar(255, 255, 255));
            img.at<cv::Vec3b>(0, 0) = cv::Vec3b(0, 0, 255);  // BGR: red at the top left
            std::vector<uchar> png;
            cv::imencode(".png", img, png);
            tinygltf::Image image;
            image.bufferView = addView(m, png.data(), png.size());
            image.mimeType = "image/png";
            m.images.push_back(image);
            tinygltf::Texture tex;
            tex.source = int(m.images.size()) - 1;
            m.textures.push_back(tex);
            mat.pbrMetallicRoughness.baseColorTexture.index = int(m.textures.size()) - 1;
        }
        m.materials.push_back(mat);
        p.material = int(m.materials.size()) - 1;
        if (f.namesOnPrimitive)
            p.extras = names(f.targets);
        tinygltf::Mesh mesh;
        mesh.name = f.name.toStdString();
        if (!f.namesOnPrimitive)
            mesh.extras = names(f.targets);
        mesh.primitives.push_back(p);
        m.meshes.push_back(mesh);
        tinygltf::Node node;
        node.name = f.name.toStdString();
        node.mesh = int(i);
        if (!f.translation.isZero())
            node.translation = {f.translation.x(), f.translation.y(), f.translation.z()};
        if (f.scale != 1.0)
            node.scale = {f.scale, f.scale, f.scale};
        m.nodes.push_back(node);
        if (f.parent >= 0)
            children[size_t(f.parent)].push_back(int(i));
    }
    tinygltf::Scene scene;
    for (size_t i = 0; i < meshes.size(); ++i) {
        m.nodes[i].children = children[i];
        if (meshes[i].parent < 0)
            scene.nodes.push_back(int(i));
    }
    m.scenes.push_back(scene);
    m.defaultScene = 0;
    tinygltf::TinyGLTF writer;
    QVERIFY2(writer.WriteGltfSceneToFile(&m, path.toStdString(), true, true, true, binary), qPrintable(path));
}

}  // namespace aubs::test
