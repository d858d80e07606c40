#include "core/io/json_blendshape_readers.h"

#include "core/io/blendshape_columns.h"
#include "core/io/blendshape_table_reader.h"
#include "core/io/file_bytes.h"
#include "core/io/file_error.h"
#include "core/io/track_builder.h"

#include <QCoreApplication>
#include <QHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>

namespace aubs {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs)
};

QJsonDocument parseJson(const QByteArray &bytes, const QString &path)
{
    QJsonParseError err;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &err);
    if (err.error != QJsonParseError::NoError) {
        // Report the line and column of the byte offset Qt gives.
        const QByteArray before = bytes.left(err.offset);
        const qint64 line = before.count('\n') + 1;
        const qint64 column = err.offset - (before.lastIndexOf('\n') + 1) + 1;
        throw FileError(path, Text::tr("invalid JSON: %1").arg(err.errorString()), line, column);
    }
    return doc;
}

QJsonValue firstOf(const QJsonObject &o, std::initializer_list<const char *> keys)
{
    for (const char *k : keys) {
        const QJsonValue v = o.value(QLatin1String(k));
        if (!v.isUndefined())
            return v;
    }
    return QJsonValue(QJsonValue::Undefined);
}

// The categories of a frame's first face, in any of the layouts described in the header.
QJsonArray frameCategories(const QJsonObject &frame)
{
    QJsonValue v = firstOf(frame, {"blendshapes", "face_blendshapes", "faceBlendshapes", "categories"});
    QJsonArray list = v.toArray();
    if (list.isEmpty())
        return {};
    const QJsonValue first = list.first();
    if (first.isArray())
        return first.toArray();  // a list per face (Python: face_blendshapes[0])
    if (first.isObject() && first.toObject().contains(QLatin1String("categories")))
        return first.toObject().value(QLatin1String("categories")).toArray();  // JavaScript
    return list;
}

QString categoryName(const QJsonObject &c)
{
    return firstOf(c, {"categoryName", "category_name", "name", "displayName", "display_name"}).toString();
}

}  // namespace

Track parseMediaPipeJson(const QByteArray &bytes, const QString &path, const ReadOptions &options)
{
    const QJsonDocument doc = parseJson(bytes, path);
    const QJsonArray frames = doc.isArray() ? doc.array() : doc.object().value(QLatin1String("frames")).toArray();
    if (frames.isEmpty())
        throw FileError(path, Text::tr("expected a list of frames (or {\"frames\": [...]}) of MediaPipe blend-shape results"));

    // Channels from the names of the first frame that has a face.
    QStringList names;
    for (const QJsonValue &f : frames) {
        const QJsonArray cats = frameCategories(f.toObject());
        if (cats.isEmpty())
            continue;
        for (const QJsonValue &c : cats)
            names << categoryName(c.toObject());
        break;
    }
    if (names.isEmpty())
        throw FileError(path, Text::tr("no frame holds blend-shape categories ({\"categoryName\": ..., \"score\": ...})"));
    const BlendShapeColumns columns = mapBlendShapeColumns(names, path);
    QHash<QString, int> outputOfName;
    for (int i = 0; i < names.size(); ++i)
        if (columns.outputOfInput[size_t(i)] >= 0)
            outputOfName.insert(names[i], columns.outputOfInput[size_t(i)]);

    checkAllocationFits(path, frames.size(), columns.channels.size());
    TrackBuilder builder(int(columns.channels.size()), frames.size());
    int noFace = 0, partial = 0, timed = 0;
    double lastTime = -INFINITY;
    for (qsizetype i = 0; i < frames.size(); ++i) {
        if (!frames[i].isObject())
            throw FileError(path, Text::tr("frame %1 is not a JSON object").arg(i));
        const QJsonObject frame = frames[i].toObject();
        float *out = builder.appendRow(0.0, true);
        std::fill(out, out + columns.channels.size(), std::numeric_limits<float>::quiet_NaN());
        const QJsonValue ms = firstOf(frame, {"timestamp_ms", "timestampMs"});
        const QJsonValue s = firstOf(frame, {"timestamp", "time"});
        if (ms.isDouble() || s.isDouble()) {
            const double t = ms.isDouble() ? ms.toDouble() * 1e-3 : s.toDouble();
            if (t < lastTime)
                throw FileError(path, Text::tr("frame %1: timestamp %2 s is earlier than the previous frame's %3 s").arg(i).arg(t).arg(lastTime));
            lastTime = t;
            builder.timestamps().back() = t;
            ++timed;
        }
        const QJsonArray cats = frameCategories(frame);
        if (cats.isEmpty()) {
            builder.setLastValid(false);
            ++noFace;
            continue;
        }
        int filled = 0;
        for (const QJsonValue &c : cats) {
            const QJsonObject o = c.toObject();
            const auto it = outputOfName.constFind(categoryName(o));
            if (it == outputOfName.constEnd())
                continue;
            const QJsonValue score = o.value(QLatin1String("score"));
            if (!score.isDouble())
                throw FileError(path, Text::tr("frame %1: category '%2' has no numeric score").arg(i).arg(categoryName(o)));
            out[it.value()] = float(score.toDouble());
            ++filled;
        }
        if (filled < columns.channels.size()) {
            builder.setLastValid(false);
            ++partial;
        }
    }
    if (timed != 0 && timed != frames.size())
        throw FileError(path, Text::tr("%1 of %2 frames have a timestamp: expected all or none").arg(timed).arg(frames.size()));

    builder.notes << Text::tr("MediaPipe blend-shape JSON, %1 frames").arg(frames.size());
    builder.notes << mappingNotes(columns);
    if (noFace)
        builder.notes << Text::tr("%1 frames without a face marked invalid (NaN)").arg(noFace);
    if (partial)
        builder.notes << Text::tr("%1 frames lacking some categories marked invalid (missing ones NaN)").arg(partial);
    double rate;
    std::vector<double> &ts = builder.timestamps();
    if (timed) {
        const double span = ts.back() - ts.front();
        const double measured = ts.size() > 1 && span > 0 ? double(ts.size() - 1) / span : 0.0;
        rate = options.rateOverrideHz > 0 ? options.rateOverrideHz : measured;
        builder.notes << Text::tr("timestamps from the frames; measured rate %1 Hz").arg(measured, 0, 'f', 3);
    } else {
        rate = options.rateOverrideHz > 0 ? options.rateOverrideHz : kMediaPipeDefaultRateHz;
        ts = regularTimestamps(builder.rows(), rate);
        builder.notes << Text::tr("frames carry no timestamps: %1 Hz assumed").arg(rate);
    }
    return builder.build(columns.channels, rate, TrackKind::BlendShapes, path, QStringLiteral("mediapipe-json"));
}

Track parseAudio2FaceJson(const QByteArray &bytes, const QString &path, const ReadOptions &options)
{
    const QJsonDocument doc = parseJson(bytes, path);
    const QJsonObject o = doc.object();
    const QJsonArray facs = o.value(QLatin1String("facsNames")).toArray();
    const QJsonValue weightValue = o.value(QLatin1String("weightMat"));
    if (!doc.isObject() || facs.isEmpty() || !weightValue.isArray())
        throw FileError(path, Text::tr("expected an Audio2Face export object with 'facsNames' and 'weightMat'"));
    const QJsonArray weights = weightValue.toArray();
    QStringList names;
    for (const QJsonValue &n : facs)
        names << n.toString();
    const int poses = o.value(QLatin1String("numPoses")).toInt(int(names.size()));
    const int framesDeclared = o.value(QLatin1String("numFrames")).toInt(int(weights.size()));
    if (poses != names.size())
        throw FileError(path, Text::tr("numPoses is %1 but facsNames lists %2 names").arg(poses).arg(names.size()));
    if (framesDeclared != weights.size())
        throw FileError(path, Text::tr("numFrames is %1 but weightMat has %2 rows").arg(framesDeclared).arg(weights.size()));
    const double fps = o.value(QLatin1String("exportFps")).toDouble(0.0);
    if (!(fps > 0) && !(options.rateOverrideHz > 0))
        throw FileError(path, Text::tr("expected a positive 'exportFps'"));

    const BlendShapeColumns columns = mapBlendShapeColumns(names, path);
    checkAllocationFits(path, weights.size(), columns.channels.size());
    TrackBuilder builder(int(columns.channels.size()), weights.size());
    for (qsizetype r = 0; r < weights.size(); ++r) {
        const QJsonArray rowValues = weights[r].toArray();
        if (rowValues.size() != poses)
            throw FileError(path, Text::tr("weightMat row %1 has %2 values, expected numPoses = %3").arg(r).arg(rowValues.size()).arg(poses));
        float *out = builder.appendRow(0.0, true);
        for (int c = 0; c < poses; ++c) {
            const int target = columns.outputOfInput[size_t(c)];
            if (target < 0)
                continue;
            const QJsonValue v = rowValues[c];
            if (!v.isDouble())
                throw FileError(path, Text::tr("weightMat row %1, pose %2 ('%3'): expected a number").arg(r).arg(c).arg(names[c]));
            out[target] = float(v.toDouble());
        }
    }
    const double rate = options.rateOverrideHz > 0 ? options.rateOverrideHz : fps;
    builder.timestamps() = regularTimestamps(builder.rows(), rate);
    builder.notes << Text::tr("Audio2Face JSON export, %1 frames x %2 poses at exportFps %3").arg(weights.size()).arg(poses).arg(fps);
    builder.notes << mappingNotes(columns);
    return builder.build(columns.channels, rate, TrackKind::BlendShapes, path, QStringLiteral("audio2face-json"));
}

}  // namespace aubs
