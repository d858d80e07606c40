// Every input a fuzz campaign found crashing, leaking or hanging a reader (tests/data/hardening,
// docs/hardening.md), read again through the same entry as its fuzz target: each must now give a
// clear FileError naming the file and what was wrong (or load, where the input was valid). And the
// in-memory glTF entry the fuzzer uses behaves like the file entry.

#include "core/avatar/gltf_loader.h"
#include "core/infer/state_dict_pickle.h"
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
        // fuzz_gltf, ASan: heap-buffer-overflow reading sparse indices of signed bytes as 4-byte ints.
        QTest::newRow("signed sparse indices") << "gltf_signed_sparse_indices.gltf" << "sparse indices of component type 5120";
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

    // fuzz_pth, LeakSanitizer: a list or dict that holds itself (memo, then APPEND/SETITEMS of
    // itself) was a shared_ptr cycle nobody freed. Refused as before, and now freed: the sanitizer
    // step of .ci/run fails this test if the cycle leaks again.
    void pthFindings_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("expected");
        QTest::newRow("list holding itself") << "pth_list_holds_itself.pkl" << "holds a list, not a state_dict";
        QTest::newRow("dict holding itself") << "pth_dict_holds_itself.pkl" << "k is a dict, not a tensor";
    }
    void pthFindings()
    {
        QFETCH(QString, file);
        QFETCH(QString, expected);
        const QString path = test::dataPath(QStringLiteral("hardening/") + file);
        try {
            (void)infer::unpickleStateDict(bytesOf(path), path, QStringLiteral("archive/data.pkl"));
            QFAIL("a recursive structure was accepted as a state_dict");
        } catch (const FileError &e) {
            QCOMPARE(e.path(), path);
            QVERIFY2(e.toString().contains(expected), qPrintable(e.toString()));
        }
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
