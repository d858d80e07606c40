#include "core/io/emotalk_npy_reader.h"

#include "core/io/blendshape_columns.h"
#include "core/io/file_bytes.h"
#include "core/io/file_error.h"
#include "core/io/track_builder.h"
#include "core/model/vocabulary.h"

#include <QCoreApplication>
#include <QRegularExpression>
#include <QtEndian>
#include <cstring>

namespace aubs {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs)
};

// The .npy header is a Python dict literal: {'descr': '<f4', 'fortran_order': False, 'shape': (N, 52), }
// (NumPy's format.rst). Its three keys are read with regular expressions rather than a Python
// literal parser: NumPy always writes this one flat form.
struct NpyHeader {
    QString descr;
    bool fortran = false;
    std::vector<qint64> shape;
    qsizetype dataOffset = 0;
};

NpyHeader readHeader(const QByteArray &bytes, const QString &path)
{
    if (bytes.size() < 10 || !bytes.startsWith("\x93NUMPY"))
        throw FileError(path, Text::tr("not a NumPy .npy file (no \\x93NUMPY magic)"));
    const int major = uchar(bytes[6]);
    qsizetype headerLen, start;
    if (major == 1) {
        headerLen = qFromLittleEndian<quint16>(bytes.constData() + 8);
        start = 10;
    } else if (major == 2 || major == 3) {
        if (bytes.size() < 12)
            throw FileError(path, Text::tr("truncated .npy header"));
        headerLen = qsizetype(qFromLittleEndian<quint32>(bytes.constData() + 8));
        start = 12;
    } else {
        throw FileError(path, Text::tr(".npy format version %1 is not supported (1 to 3 are)").arg(major));
    }
    if (start + headerLen > bytes.size())
        throw FileError(path, Text::tr("truncated .npy header: %1 bytes announced, %2 present").arg(headerLen).arg(bytes.size() - start));
    const QString dict = QString::fromLatin1(bytes.constData() + start, headerLen);
    NpyHeader h;
    h.dataOffset = start + headerLen;
    static const QRegularExpression descrRe(QStringLiteral("'descr'\\s*:\\s*'([^']*)'"));
    static const QRegularExpression fortranRe(QStringLiteral("'fortran_order'\\s*:\\s*(True|False)"));
    static const QRegularExpression shapeRe(QStringLiteral("'shape'\\s*:\\s*\\(([^)]*)\\)"));
    const auto d = descrRe.match(dict), f = fortranRe.match(dict), s = shapeRe.match(dict);
    if (!d.hasMatch() || !f.hasMatch() || !s.hasMatch())
        throw FileError(path, Text::tr(".npy header lacks descr, fortran_order or shape: %1").arg(dict.trimmed()));
    h.descr = d.captured(1);
    h.fortran = f.captured(1) == QLatin1String("True");
    for (const QString &part : s.captured(1).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        bool ok = false;
        const qint64 n = part.trimmed().toLongLong(&ok);
        if (!ok || n < 0)
            throw FileError(path, Text::tr(".npy shape '(%1)' is not a tuple of sizes").arg(s.captured(1)));
        h.shape.push_back(n);
    }
    return h;
}

}  // namespace

Track parseEmoTalkNpy(const QByteArray &bytes, const QString &path, const ReadOptions &options)
{
    const NpyHeader h = readHeader(bytes, path);
    // Leading singleton axes (a batch of one: 1 x N x 52) carry nothing.
    std::vector<qint64> shape = h.shape;
    while (shape.size() > 2 && shape.front() == 1)
        shape.erase(shape.begin());
    if (shape.size() != 2 || shape[1] != 52)
        throw FileError(path, Text::tr("expected an array of N x 52 blend shapes, found shape (%1)").arg([&] {
                            QStringList p;
                            for (qint64 n : h.shape)
                                p << QString::number(n);
                            return p.join(QLatin1String(", "));
                        }()));
    const qint64 rows = shape[0], cols = shape[1];
    const QChar order = h.descr.isEmpty() ? QLatin1Char('?') : h.descr.front();
    const QString type = h.descr.mid(1);
    int width;
    if (type == QLatin1String("f4"))
        width = 4;
    else if (type == QLatin1String("f8"))
        width = 8;
    else
        throw FileError(path, Text::tr("expected float32 or float64 values ('<f4', '<f8'), found dtype '%1'").arg(h.descr));
    const bool bigEndian = order == QLatin1Char('>');
    if (!bigEndian && order != QLatin1Char('<') && order != QLatin1Char('='))
        throw FileError(path, Text::tr("unknown byte order in dtype '%1'").arg(h.descr));
    const long double need = (long double)rows * cols * width;
    if (need > (long double)(bytes.size() - h.dataOffset))
        throw FileError(path, Text::tr("truncated: shape (%1, %2) of %3 needs %4 bytes of data, the file has %5")
                                  .arg(rows)
                                  .arg(cols)
                                  .arg(h.descr)
                                  .arg(double(need), 0, 'g', 4)
                                  .arg(bytes.size() - h.dataOffset));
    checkAllocationFits(path, rows, cols);

    // EmoTalk's columns are the 52 names in alphabetical order; map them like any header.
    const BlendShapeColumns columns = mapBlendShapeColumns(vocab::arkitAlphabeticalOrder(), path);
    TrackBuilder builder(int(columns.channels.size()), rows);
    const char *data = bytes.constData() + h.dataOffset;
    int nonFinite = 0;
    for (qint64 r = 0; r < rows; ++r) {
        float *out = builder.appendRow(0.0, true);
        bool valid = true;
        for (qint64 c = 0; c < cols; ++c) {
            const qint64 element = h.fortran ? c * rows + r : r * cols + c;
            const char *p = data + element * width;
            double v;
            if (width == 4) {
                quint32 u = bigEndian ? qFromBigEndian<quint32>(p) : qFromLittleEndian<quint32>(p);
                float f;
                std::memcpy(&f, &u, 4);
                v = f;
            } else {
                quint64 u = bigEndian ? qFromBigEndian<quint64>(p) : qFromLittleEndian<quint64>(p);
                std::memcpy(&v, &u, 8);
            }
            if (!std::isfinite(v)) {
                // NaN is a missing value; an infinity is not a weight either: both invalidate the sample.
                valid = false;
                v = std::numeric_limits<double>::quiet_NaN();
            }
            out[columns.outputOfInput[size_t(c)]] = float(v);
        }
        if (!valid) {
            builder.setLastValid(false);
            ++nonFinite;
        }
    }
    const double rate = options.rateOverrideHz > 0 ? options.rateOverrideHz : kEmoTalkRateHz;
    builder.timestamps() = regularTimestamps(int(rows), rate);
    builder.notes << Text::tr("EmoTalk .npy, %1 x %2 %3%4, alphabetical ARKit order reordered to canonical")
                         .arg(rows)
                         .arg(cols)
                         .arg(h.descr)
                         .arg(h.fortran ? Text::tr(" (Fortran order)") : QString());
    builder.notes << (options.rateOverrideHz > 0 ? Text::tr("rate %1 Hz given by the caller").arg(rate)
                                                 : Text::tr("rate %1 Hz (EmoTalk's output rate; the file has no time)").arg(rate));
    if (nonFinite)
        builder.notes << Text::tr("%1 samples with NaN or infinite values marked invalid (NaN)").arg(nonFinite);
    return builder.build(columns.channels, rate, TrackKind::BlendShapes, path, QStringLiteral("emotalk-npy"));
}

}  // namespace aubs
