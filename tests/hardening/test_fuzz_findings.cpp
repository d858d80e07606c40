// Every input a fuzz campaign found crashing, leaking or hanging a reader (tests/data/hardening,
// docs/hardening.md), read again through the same entry as its fuzz target: each must now give a
// clear FileError naming the file and what was wrong (or load, where the input was valid). And the
// in-memory glTF entry the fuzzer uses behaves like the file entry.

#include "core/avatar/gltf_loader.h"
#include "core/io/file_error.h"
#include "test_support.h"

#include <QFile>
#include <QTest>

using namespace aubs;

namespace {

QByteArray bytesOf(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot read %s", qPrintable(path));
    return f.readAll();
}

QString corpusFile(const char *relative)
{
    return QStringLiteral(AUBS_SOURCE_DIR "/fuzz/corpus/") + QLatin1String(relative);
}

}  // namespace

class TestFuzzFindings : public QObject {
    Q_OBJECT

private slots:
    void gltfFindings_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("expected");  // in the FileError's message; empty: loads
        // fuzz_gltf, UBSan: memcpy from the null data of an empty accessor (toVec3, an empty NORMAL).
        QTest::newRow("empty NORMAL accessor") << "gltf_empty_accessor.gltf" << "NORMAL has 0 elements, POSITION 9";
    }
    void gltfFindings()
    {
        QFETCH(QString, file);
        QFETCH(QString, expected);
        const QString path = test::dataPath(QStringLiteral("hardening/") + file);
        QString message;
        try {
            (void)avatar::loadAvatarFromBytes(bytesOf(path), path);
        } catch (const FileError &e) {
            message = e.toString();
            QCOMPARE(e.path(), path);
        }
        QVERIFY2(expected.isEmpty() ? message.isEmpty() : message.contains(expected), qPrintable(message));
        // The file entry gives the same answer.
        QString fromFile;
        try {
            (void)avatar::loadAvatar(path);
        } catch (const FileError &e) {
            fromFile = e.toString();
        }
        QCOMPARE(fromFile, message);
    }

    void gltfSeedsLoadFromBytes_data()
    {
        QTest::addColumn<QString>("file");
        QTest::newRow("GLB") << corpusFile("fuzz_gltf/grid_two_targets.glb");
        QTest::newRow("glTF with a data: URI") << corpusFile("fuzz_gltf/grid_two_targets.gltf");
    }
    void gltfSeedsLoadFromBytes()
    {
        QFETCH(QString, file);
        const avatar::Avatar a = avatar::loadAvatarFromBytes(bytesOf(file), file);
        QCOMPARE(a.meshes.size(), size_t(1));
        QCOMPARE(a.meshes[0].targetNames, QStringList({"jawOpen", "mouthSmile_L"}));
        QCOMPARE(a.meshes[0].primitives.at(0).positions.size(), size_t(9));
    }

    void inMemoryGltfOpensNoFiles()
    {
        QByteArray gltf = bytesOf(corpusFile("fuzz_gltf/grid_two_targets.gltf"));
        const qsizetype at = gltf.indexOf("data:application/octet-stream;base64,");
        QVERIFY(at > 0);
        gltf = gltf.left(at) + AUBS_SOURCE_DIR "/fuzz/corpus/fuzz_gltf/grid_two_targets.glb" + gltf.mid(gltf.indexOf('"', at));
        try {
            (void)avatar::loadAvatarFromBytes(gltf, QStringLiteral("memory.gltf"));
            QFAIL("an external buffer was read");
        } catch (const FileError &e) {
            QVERIFY2(e.toString().contains(QLatin1String("external file")), qPrintable(e.toString()));
        }
    }
};

QTEST_GUILESS_MAIN(TestFuzzFindings)
#include "test_fuzz_findings.moc"
