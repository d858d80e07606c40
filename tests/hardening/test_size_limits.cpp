// Files larger than memory are refused with a message before anything is allocated, by every
// reader. Each file here starts like a real file of its format (so detection hands it to the right
// reader) and is then extended, sparsely, to 64 GiB: far beyond both the per-format limits and
// this machine's memory, while using no disk. Under ASan an attempt to allocate it would abort the
// test ("allocation-size-too-big"), so passing also proves nothing tried.

#include "core/annotation/eaf.h"
#include "core/avatar/gltf_loader.h"
#include "core/infer/torch_checkpoint.h"
#include "core/io/file_bytes.h"
#include "core/io/file_error.h"
#include "core/io/format.h"
#include "core/io/livelinkface_reader.h"
#include "core/io/timecode_table.h"
#include "core/project/project.h"
#include "test_support.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <functional>

using namespace aubs;

namespace {

constexpr qint64 kHuge = qint64(64) << 30;

QString corpusFile(const char *relative)
{
    return QStringLiteral(AUBS_SOURCE_DIR "/fuzz/corpus/") + QLatin1String(relative);
}

// `seed` extended to kHuge bytes (a hole: no disk used). A CSV seed first gets its rows repeated
// past the 64 kB that format detection reads, as a real large file has them (NUL bytes there
// would make it no CSV at all).
QString hugeCopy(const QTemporaryDir &dir, const QString &seed, const QString &name)
{
    QFile in(seed);
    if (!in.open(QIODevice::ReadOnly))
        qFatal("cannot read %s", qPrintable(seed));
    QByteArray bytes = in.readAll();
    if (seed.endsWith(QLatin1String(".csv"))) {
        if (!bytes.endsWith('\n'))
            bytes += '\n';
        const QByteArray rows = bytes.mid(bytes.indexOf('\n') + 1);
        while (bytes.size() < 128 * 1024)
            bytes += rows;
    }
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) || f.write(bytes) != bytes.size() || !f.resize(kHuge))
        qFatal("cannot write %s", qPrintable(path));
    return path;
}

}  // namespace

class TestSizeLimits : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        QVERIFY(availableMemoryBytes() < kHuge);
    }

    void everyReaderRefusesAFileLargerThanMemory_data()
    {
        QTest::addColumn<QString>("seed");
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("reader");
        enum { Track, Eaf, Project, Avatar, Checkpoint, TimecodeTable, LiveLinkTake };
        QTest::newRow("OpenFace CSV") << corpusFile("fuzz_openface/openface_current.csv") << "of.csv" << int(Track);
        QTest::newRow("Live Link Face CSV") << corpusFile("fuzz_livelinkface/llf_60.csv") << "llf.csv" << int(Track);
        QTest::newRow("plain blend-shape CSV") << corpusFile("fuzz_plain_csv/plain_time.csv") << "plain.csv" << int(Track);
        QTest::newRow("EmoTalk npy") << corpusFile("fuzz_npy/emotalk.npy") << "e.npy" << int(Track);
        QTest::newRow("MediaPipe CSV") << corpusFile("fuzz_mediapipe_csv/wide.csv") << "mp.csv" << int(Track);
        QTest::newRow("MediaPipe JSON") << corpusFile("fuzz_mediapipe_json/frames.json") << "mp.json" << int(Track);
        QTest::newRow("Audio2Face JSON") << corpusFile("fuzz_audio2face_json/a2f.json") << "a2f.json" << int(Track);
        QTest::newRow("timecode table") << corpusFile("fuzz_format_detect/tc.csv") << "tc.csv" << int(TimecodeTable);
        // take.json beside a Live Link Face CSV: read for the take's frame rate and timecode.
        QTest::newRow("Live Link Face take.json") << corpusFile("fuzz_project/demo.aubs") << "take.json" << int(LiveLinkTake);
        QTest::newRow("ELAN eaf") << corpusFile("fuzz_eaf/elan_session.eaf") << "a.eaf" << int(Eaf);
        QTest::newRow("project") << corpusFile("fuzz_project/demo.aubs") << "p.aubs" << int(Project);
        QTest::newRow("GLB avatar") << corpusFile("fuzz_gltf/grid_two_targets.glb") << "a.glb" << int(Avatar);
        QTest::newRow("glTF avatar") << corpusFile("fuzz_gltf/grid_two_targets.gltf") << "a.gltf" << int(Avatar);
        QTest::newRow("PyTorch checkpoint") << corpusFile("fuzz_pth/tiny_valid.pth") << "c.pth" << int(Checkpoint);
    }
    void everyReaderRefusesAFileLargerThanMemory()
    {
        QFETCH(QString, seed);
        QFETCH(QString, name);
        QFETCH(int, reader);
        const QString path = hugeCopy(m_dir, seed, name);
        const std::function<void()> read[] = {
            [&] { (void)readTrack(path); },
            [&] { (void)annotation::readEaf(path); },
            [&] { (void)loadProject(path); },
            [&] { (void)avatar::loadAvatar(path); },
            [&] { (void)infer::readTorchCheckpoint(path); },
            [&] { (void)readTimecodeTable(path); },
            [&] { (void)readLiveLinkTake(m_dir.filePath(QStringLiteral("take.csv"))); },
        };
        QString message;
        try {
            read[reader]();
        } catch (const FileError &e) {
            message = e.toString();
            QCOMPARE(e.path(), path);
        }
        QFile::remove(path);
        QVERIFY2(!message.isEmpty(), "the huge file was accepted");
        qInfo("%s", qPrintable(message));
        if (reader == 4) {
            // A zip is read from its central directory at the end, never whole: the 64 GiB hole has
            // none, and the archive is refused as such. Entries are bounded on their own
            // (tests/infer: the zip bomb).
            QVERIFY2(message.contains(QLatin1String("zip")), qPrintable(message));
        } else {
            QVERIFY2(message.contains(QLatin1String("larger than")) || message.contains(QLatin1String("does not fit")),
                     qPrintable(message));
        }
    }
};

QTEST_GUILESS_MAIN(TestSizeLimits)
#include "test_size_limits.moc"
