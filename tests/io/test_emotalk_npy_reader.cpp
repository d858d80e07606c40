#include "core/io/emotalk_npy_reader.h"
#include "core/io/format.h"
#include "core/model/vocabulary.h"
#include "io_test_support.h"
#include "npy_fixture.h"

#include <QTest>
#include <cmath>
#include <cstring>

using namespace aubs;
using aubs::test::expectFileError;
using aubs::test::npyBytes;
using aubs::test::writeFile;

namespace {

// value(r, c) = r + c / 100, element (r, c) of an N x 52 array in the given order and type.
template <typename T>
QByteArray matrix(int rows, bool fortran, bool bigEndian = false)
{
    QByteArray data;
    for (int i = 0; i < rows * 52; ++i) {
        const int r = fortran ? i % rows : i / 52;
        const int c = fortran ? i / rows : i % 52;
        T v = T(r + c / 100.0);
        char bytes[sizeof(T)];
        std::memcpy(bytes, &v, sizeof(T));
        if (bigEndian)
            std::reverse(bytes, bytes + sizeof(T));
        data.append(bytes, sizeof(T));
    }
    return data;
}

}  // namespace

class TestEmoTalkNpyReader : public QObject {
    Q_OBJECT
private slots:
    void readsAndReordersToCanonical_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::newRow("f4 C") << npyBytes("<f4", false, "(5, 52)", matrix<float>(5, false));
        QTest::newRow("f8 C") << npyBytes("<f8", false, "(5, 52)", matrix<double>(5, false));
        QTest::newRow("f4 Fortran") << npyBytes("<f4", true, "(5, 52)", matrix<float>(5, true));
        QTest::newRow("f4 big-endian") << npyBytes(">f4", false, "(5, 52)", matrix<float>(5, false, true));
        QTest::newRow("batch of one") << npyBytes("<f4", false, "(1, 5, 52)", matrix<float>(5, false));
    }
    void readsAndReordersToCanonical()
    {
        QFETCH(QByteArray, bytes);
        QTemporaryDir dir;
        const QString path = writeFile(dir, QStringLiteral("emotalk.npy"), bytes);
        QCOMPARE(detectFormat(path), Format::EmoTalkNpy);
        const Track t = readTrack(path);
        QCOMPARE(t.sampleCount(), 5);
        QCOMPARE(t.channelCount(), 52);
        QCOMPARE(t.channelNames(), vocab::arkitLiveLinkOrder());
        QCOMPARE(t.nominalRate(), 30.0);
        QCOMPARE(t.timeAt(3), 0.1);
        // Column c of the file is the c-th name in alphabetical order.
        const QStringList &alpha = vocab::arkitAlphabeticalOrder();
        for (int c = 0; c < 52; ++c)
            QCOMPARE(t.value(4, t.channelIndex(alpha[c])), float(4 + c / 100.0));
    }

    void refusesBadArrays()
    {
        QTemporaryDir dir;
        const auto check = [&](const char *name, const QByteArray &bytes, const char *what) {
            const QString path = writeFile(dir, QString::fromLatin1(name), bytes);
            QVERIFY2(expectFileError([&] { readTrack(path, Format::EmoTalkNpy); }, path, 0, 0, QString::fromLatin1(what)), name);
        };
        check("shape.npy", npyBytes("<f4", false, "(5, 51)", matrix<float>(5, false).left(5 * 51 * 4)), "N x 52");
        check("int.npy", npyBytes("<i4", false, "(5, 52)", matrix<float>(5, false)), "float32");
        check("short.npy", npyBytes("<f4", false, "(5, 52)", matrix<float>(4, false)), "truncated");
        check("magic.npy", "\x93NUMPY\x01", "magic");
        check("huge.npy", npyBytes("<f4", false, "(100000000000, 52)", QByteArray()), "truncated");
    }

    void nanIsInvalid()
    {
        QTemporaryDir dir;
        QByteArray data = matrix<float>(3, false);
        const float nan = std::numeric_limits<float>::quiet_NaN();
        std::memcpy(data.data() + (52 + 7) * 4, &nan, 4);
        const Track t = readTrack(writeFile(dir, QStringLiteral("nan.npy"), npyBytes("<f4", false, "(3, 52)", data)));
        QCOMPARE(t.invalidCount(), 1);
        QVERIFY(!t.isValid(1));
    }
};

QTEST_GUILESS_MAIN(TestEmoTalkNpyReader)
#include "test_emotalk_npy_reader.moc"
