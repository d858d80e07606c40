// glTF loading: the bundled ICT head, files written here with tinygltf in several naming styles,
// sparse and dense targets, node hierarchies, materials and textures, and bad files.

#include "gltf_fixture.h"

#include "core/avatar/bundled_avatar.h"
#include "core/avatar/gltf_loader.h"
#include "core/avatar/morph_evaluator.h"
#include "core/avatar/target_mapping.h"
#include "core/io/file_error.h"
#include "core/model/vocabulary.h"

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

using namespace aubs;
using namespace aubs::avatar;
using aubs::test::FixtureMesh;
using aubs::test::writeGltf;

class TestGltfLoader : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QString path(const QString &name) const { return m_dir.filePath(name); }

    static int arkit(const QString &name) { return int(vocab::arkitAppleOrder().indexOf(name)); }

private slots:
    void bundledHeadHasTheArkitShapes()
    {
        const QString file = bundledAvatarPath();
        QVERIFY2(!file.isEmpty(), "resources/avatars/ict_arkit_head.glb not found");
        QVERIFY(QFileInfo(file).size() <= 10 * 1000 * 1000);
        const Avatar a = loadAvatar(file);
        QCOMPARE(a.meshes.size(), size_t(3));  // head, eyeLeft, eyeRight
        // ICT has no tongueOut: the other 51 are there, all mapped, nothing unmapped.
        QCOMPARE(a.missingShapes, QStringList{QStringLiteral("tongueOut")});
        QVERIFY2(a.unmappedTargets.isEmpty(), qPrintable(a.unmappedTargets.join(QLatin1Char(','))));
        for (const Mesh &m : a.meshes) {
            QCOMPARE(m.targetNames.size(), qsizetype(51));
            QVERIFY(std::none_of(m.arkitIndex.begin(), m.arkitIndex.end(), [](int i) { return i < 0; }));
        }
        QVERIFY(a.copyright.contains(QLatin1String("MIT License")));
        QVERIFY(a.copyright.contains(QLatin1String("USC Institute for Creative Technologies")));
        QVERIFY(a.vertexCount() > 20000);
        // Sparse: jawOpen moves part of the head, not all of it; the eyes' nodes sit at the eyeballs.
        const Mesh &head = a.meshes[0];
        const int jaw = int(head.targetNames.indexOf(QStringLiteral("jawOpen")));
        QVERIFY(jaw >= 0);
        size_t moved = 0, total = 0;
        for (const Primitive &p : head.primitives) {
            moved += p.targets[size_t(jaw)].indices.size();
            total += p.positions.size();
        }
        QVERIFY(moved > 1000 && moved < total);
        const auto eyeNode = std::find_if(a.nodes.begin(), a.nodes.end(), [](const Node &n) { return n.name == QLatin1String("eyeLeft"); });
        QVERIFY(eyeNode != a.nodes.end());
        QVERIFY(eyeNode->world.translation().x() > 0.01f);  // the character's left is +x
    }

    void namingStylesAllMapToArkit()
    {
        // One mesh per naming style; each also names a shape ARKit does not have.
        const QStringList styles[] = {
            {QStringLiteral("jawOpen"), QStringLiteral("eyeBlinkLeft"), QStringLiteral("customA")},
            {QStringLiteral("JawOpen"), QStringLiteral("EyeBlinkLeft"), QStringLiteral("customB")},
            {QStringLiteral("jawOpen"), QStringLiteral("eyeBlink_L"), QStringLiteral("customC")},
            {QStringLiteral("blendShape1.jawOpen"), QStringLiteral("blendShape1.eyeBlinkLeft"), QStringLiteral("blendShape1.customD")},
        };
        std::vector<FixtureMesh> meshes;
        for (int s = 0; s < 4; ++s) {
            FixtureMesh m = test::gridMesh(QStringLiteral("mesh%1").arg(s), 3);
            for (const QString &name : styles[s])
                m.targets.push_back({name, {{4, Eigen::Vector3f(0, 0, 1)}}});
            m.sparse = s % 2 == 0;
            meshes.push_back(m);
        }
        writeGltf(path(QStringLiteral("styles.glb")), meshes, true);
        const Avatar a = loadAvatar(path(QStringLiteral("styles.glb")));
        QCOMPARE(a.meshes.size(), size_t(4));
        for (const Mesh &m : a.meshes) {
            QCOMPARE(m.arkitIndex[0], arkit(QStringLiteral("jawOpen")));
            QCOMPARE(m.arkitIndex[1], arkit(QStringLiteral("eyeBlinkLeft")));
            QCOMPARE(m.arkitIndex[2], -1);
        }
        QCOMPARE(a.unmappedTargets, (QStringList{QStringLiteral("customA"), QStringLiteral("customB"),
                                                 QStringLiteral("customC"), QStringLiteral("blendShape1.customD")}));
        QCOMPARE(a.missingShapes.size(), qsizetype(50));
        QVERIFY(!a.missingShapes.contains(QStringLiteral("jawOpen")));
    }

    void halvesOfOneArkitShapeFollowIt()
    {
        QCOMPARE(arkitIndexOf(QStringLiteral("browInnerUp_L")), arkit(QStringLiteral("browInnerUp")));
        QCOMPARE(arkitIndexOf(QStringLiteral("cheekPuff_R")), arkit(QStringLiteral("cheekPuff")));
        QCOMPARE(arkitIndexOf(QStringLiteral("mouthSmile_L")), arkit(QStringLiteral("mouthSmileLeft")));
        QCOMPARE(arkitIndexOf(QStringLiteral("TongueOut")), arkit(QStringLiteral("tongueOut")));
        QCOMPARE(arkitIndexOf(QStringLiteral("cheekRaiser_L")), -1);
    }

    void sparseAndDenseTargetsReadTheSame()
    {
        FixtureMesh sparse = test::gridMesh(QStringLiteral("s"), 4);
        sparse.targets.push_back({QStringLiteral("jawOpen"), {{1, Eigen::Vector3f(0.5f, 0, 0)}, {9, Eigen::Vector3f(0, -2, 0.25f)}}});
        FixtureMesh dense = sparse;
        dense.sparse = false;
        writeGltf(path(QStringLiteral("sparse.gltf")), {sparse}, false);
        writeGltf(path(QStringLiteral("dense.gltf")), {dense}, false);
        const Avatar a = loadAvatar(path(QStringLiteral("sparse.gltf")));
        const Avatar b = loadAvatar(path(QStringLiteral("dense.gltf")));
        const MorphTarget &ta = a.meshes[0].primitives[0].targets[0];
        const MorphTarget &tb = b.meshes[0].primitives[0].targets[0];
        QCOMPARE(ta.indices, (std::vector<uint32_t>{1, 9}));
        QCOMPARE(tb.indices, ta.indices);
        for (size_t k = 0; k < ta.deltas.size(); ++k)
            QVERIFY(ta.deltas[k] == tb.deltas[k]);
        QCOMPARE(ta.deltas[1], Eigen::Vector3f(0, -2, 0.25f));
    }

    void namesFromPrimitiveExtrasAndGenerated()
    {
        FixtureMesh onPrim = test::gridMesh(QStringLiteral("p"), 2);
        onPrim.targets.push_back({QStringLiteral("MouthClose"), {{0, Eigen::Vector3f(1, 0, 0)}}});
        onPrim.namesOnPrimitive = true;
        writeGltf(path(QStringLiteral("prim.glb")), {onPrim}, true);
        const Avatar a = loadAvatar(path(QStringLiteral("prim.glb")));
        QCOMPARE(a.meshes[0].targetNames, QStringList{QStringLiteral("MouthClose")});
        QCOMPARE(a.meshes[0].arkitIndex[0], arkit(QStringLiteral("mouthClose")));
    }

    void nodeHierarchyComposesTransforms()
    {
        FixtureMesh parent = test::gridMesh(QStringLiteral("root"), 2);
        parent.translation = Eigen::Vector3f(10, 0, 0);
        parent.scale = 2.0;
        FixtureMesh child = test::gridMesh(QStringLiteral("child"), 2);
        child.parent = 0;
        child.translation = Eigen::Vector3f(0, 1, 0);
        writeGltf(path(QStringLiteral("tree.glb")), {parent, child}, true);
        const Avatar a = loadAvatar(path(QStringLiteral("tree.glb")));
        QCOMPARE(a.nodes.size(), size_t(2));
        QCOMPARE(a.nodes[1].parent, 0);
        // child's world: parent T(10,0,0) S(2) then T(0,1,0): its vertex (1,1,0) lands at (12,4,0).
        const Eigen::Vector3f p = a.nodes[1].world * Eigen::Vector3f(1, 1, 0);
        QVERIFY((p - Eigen::Vector3f(12, 4, 0)).norm() < 1e-5f);
        QVERIFY((a.bounds().max() - Eigen::Vector3f(12, 4, 0)).norm() < 1e-5f);
    }

    void baseColourTextureAndNormals()
    {
        FixtureMesh m = test::gridMesh(QStringLiteral("tex"), 2);
        m.colour = {0.25, 0.5, 0.75, 1.0};
        m.texcoords = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
        m.withNormals = true;
        writeGltf(path(QStringLiteral("tex.glb")), {m}, true);
        const Avatar a = loadAvatar(path(QStringLiteral("tex.glb")));
        QCOMPARE(a.materials.size(), size_t(1));
        QCOMPARE(a.materials[0].baseColor, Eigen::Vector4f(0.25f, 0.5f, 0.75f, 1.f));
        QCOMPARE(a.materials[0].baseColorTexture, 0);
        const cv::Mat &t = a.textures[0];
        QCOMPARE(t.cols, 4);
        QCOMPARE(t.type(), CV_8UC4);
        QCOMPARE(t.at<cv::Vec4b>(0, 0), cv::Vec4b(255, 0, 0, 255));  // RGBA red at the top left
        QCOMPARE(a.meshes[0].primitives[0].texcoords.size(), size_t(4));
        QCOMPARE(a.meshes[0].primitives[0].normals[0], Eigen::Vector3f::UnitZ());
    }

    void computedNormalsWhenAbsent()
    {
        writeGltf(path(QStringLiteral("plain.glb")), {test::gridMesh(QStringLiteral("g"), 3)}, true);
        const Avatar a = loadAvatar(path(QStringLiteral("plain.glb")));
        for (const Eigen::Vector3f &n : a.meshes[0].primitives[0].normals)
            QVERIFY((n - Eigen::Vector3f::UnitZ()).norm() < 1e-6f);  // counter-clockwise grid faces +z
    }

    void badFilesThrowFileError()
    {
        QVERIFY_THROWS_EXCEPTION(FileError, loadAvatar(path(QStringLiteral("absent.glb"))));
        QFile junk(path(QStringLiteral("junk.glb")));
        QVERIFY(junk.open(QIODevice::WriteOnly));
        junk.write("glTF this is not a binary glTF");
        junk.close();
        try {
            loadAvatar(junk.fileName());
            QFAIL("no exception");
        } catch (const FileError &e) {
            QCOMPARE(e.path(), junk.fileName());
        }
        // targetNames that do not match the number of targets.
        FixtureMesh m = test::gridMesh(QStringLiteral("m"), 2);
        m.targets.push_back({QStringLiteral("jawOpen"), {{0, Eigen::Vector3f(1, 0, 0)}}});
        writeGltf(path(QStringLiteral("ok.gltf")), {m}, false);
        QFile f(path(QStringLiteral("ok.gltf")));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QByteArray text = f.readAll();
        f.close();
        text.replace("\"jawOpen\"", "\"jawOpen\", \"extra\"");
        QFile bad(path(QStringLiteral("names.gltf")));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write(text);
        bad.close();
        try {
            loadAvatar(bad.fileName());
            QFAIL("no exception");
        } catch (const FileError &e) {
            QVERIFY2(e.message().contains(QLatin1String("targetNames")), e.what());
        }
    }

    void severalMeshesFollowTheSameWeights()
    {
        // Head, teeth and eyes as Ready Player Me avatars have them: each carries jawOpen.
        std::vector<FixtureMesh> meshes;
        for (const char *name : {"Wolf3D_Head", "Wolf3D_Teeth", "EyeLeft"}) {
            FixtureMesh m = test::gridMesh(QString::fromLatin1(name), 3);
            m.targets.push_back({QStringLiteral("mouthSmile"), {{0, Eigen::Vector3f(9, 9, 9)}}});  // not ARKit
            m.targets.push_back({QStringLiteral("jawOpen"), {{4, Eigen::Vector3f(0, -1, 0)}}});
            meshes.push_back(m);
        }
        writeGltf(path(QStringLiteral("rpm.glb")), meshes, true);
        const Avatar a = loadAvatar(path(QStringLiteral("rpm.glb")));
        MorphEvaluator e(a);
        std::array<float, 52> w{};
        w[size_t(arkit(QStringLiteral("jawOpen")))] = 0.5f;
        e.apply(w);
        for (int m = 0; m < 3; ++m) {
            QCOMPARE(e.positions(m, 0)[4], Eigen::Vector3f(1, 0.5f, 0));
            QCOMPARE(e.positions(m, 0)[0], Eigen::Vector3f(0, 0, 0));  // unmapped target keeps weight 0
        }
        QCOMPARE(a.unmappedTargets, QStringList{QStringLiteral("mouthSmile")});
    }

    // A figure's face bounds are its head mesh (the one with ARKit targets), not the figure; a
    // figure that is one mesh gets the region its targets move, grown to a head.
    void faceBoundsFindTheHead()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("figure.glb");
        aubs::test::writeGltf(path, aubs::test::fullBodyFigure(), true);
        const Avatar a = loadAvatar(path);
        QVERIFY(a.isFigure());
        const Eigen::AlignedBox3f face = a.faceBounds();
        QVERIFY((face.min() - Eigen::Vector3f(0.8f, 1.85f, 0.05f)).norm() < 1e-5f);
        QVERIFY((face.max() - Eigen::Vector3f(1.0f, 2.05f, 0.05f)).norm() < 1e-5f);

        aubs::test::FixtureMesh one = aubs::test::gridMesh("Everything", 20);
        one.targets.push_back({"jawOpen", {{18 * 20 + 9, {0, -0.5f, 0}}, {17 * 20 + 10, {0, -0.5f, 0}}}});
        const QString single = dir.filePath("single.glb");
        aubs::test::writeGltf(single, {one}, true);
        const Avatar b = loadAvatar(single);
        const Eigen::AlignedBox3f moved = b.faceBounds();
        QVERIFY(moved.sizes().y() < 0.3f * b.bounds().sizes().y());
        QVERIFY(moved.contains(Eigen::Vector3f(9, 18, 0)) && moved.contains(Eigen::Vector3f(10, 17, 0)));
        QVERIFY(b.isFigure());

        const Avatar head = loadAvatar(bundledAvatarPath());
        QVERIFY(!head.isFigure());  // the bundled head turns and is framed as a whole
    }
};

QTEST_GUILESS_MAIN(TestGltfLoader)
#include "test_gltf_loader.moc"
