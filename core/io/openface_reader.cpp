#include "core/io/openface_reader.h"

#include "core/io/csv_reader.h"
#include "core/io/file_bytes.h"
#include "core/io/track_builder.h"
#include "core/model/name_normaliser.h"

#include <QCoreApplication>
#include <QHash>
#include <cmath>

namespace aubs {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs)
};

bool isDataColumn(const QString &name)
{
    return names::actionUnit(name).has_value() || name.startsWith(QLatin1String("pose_")) ||
           name.startsWith(QLatin1String("gaze_"));
}

}  // namespace

bool looksLikeOpenFaceHeader(const QStringList &header)
{
    const bool frames = header.contains(QLatin1String("timestamp")) || header.contains(QLatin1String("face"));
    if (!frames || !header.contains(QLatin1String("confidence")))
        return false;
    for (const QString &h : header)
        if (isDataColumn(h))
            return true;
    return false;
}

Track parseOpenFace(const QByteArray &bytes, const QString &path, const ReadOptions &options)
{
    CsvReader csv(bytes, path);
    const QStringList header = csv.readHeader();
    const qint64 headerLine = csv.lineNumber();
    if (const auto [a, b] = firstDuplicate(header); a >= 0)
        throw FileError(path, Text::tr("column '%1' appears twice (columns %2 and %3)").arg(header[a]).arg(a + 1).arg(b + 1),
                        headerLine, b + 1);

    const int timestampCol = int(header.indexOf(QLatin1String("timestamp")));
    const int faceCol = int(header.indexOf(QLatin1String("face")));  // single-image output
    const int faceIdCol = int(header.indexOf(QLatin1String("face_id")));
    const int confidenceCol = int(header.indexOf(QLatin1String("confidence")));
    const int successCol = int(header.indexOf(QLatin1String("success")));
    if (timestampCol < 0 && faceCol < 0)
        throw FileError(path, Text::tr("no 'timestamp' column (nor 'face' of single-image output): not an OpenFace CSV"), headerLine);

    // Every numeric column is a channel except the frame bookkeeping; AU columns get canonical
    // names, the others keep OpenFace's (gaze_0_x, pose_Rx, x_0, p_scale ...).
    RowPlan plan;
    plan.names = header;
    plan.target.assign(size_t(header.size()), RowPlan::kSkipField);
    QStringList channels;
    QHash<QString, int> auColumnOf;  // canonical AU -> its header column, to name duplicates
    int auColumns = 0, skippedChannels = 0;
    for (int i = 0; i < header.size(); ++i) {
        const QString &h = header[i];
        if (i == timestampCol || i == faceIdCol || i == faceCol) {
            plan.target[size_t(i)] = RowPlan::kTextField;
            continue;
        }
        if (h == QLatin1String("frame") || h.isEmpty())
            continue;
        const auto au = names::actionUnit(h);
        if (au) {
            if (const auto first = auColumnOf.constFind(*au); first != auColumnOf.constEnd())
                throw FileError(path, Text::tr("columns '%1' and '%2' are the same action unit").arg(header[*first], h),
                                headerLine, i + 1);
            auColumnOf.insert(*au, i);
            ++auColumns;
        }
        const QString channel = au ? *au : h;
        const bool decidesValidity = i == confidenceCol || i == successCol;
        if (!options.channels.isEmpty() && !decidesValidity && !options.channels.contains(channel)) {
            ++skippedChannels;
            continue;
        }
        plan.target[size_t(i)] = plan.outputs++;
        channels << channel;
    }
    if (skippedChannels > 0)
        plan.stopAfterLastUsed();
    const int confidenceOut = confidenceCol >= 0 ? plan.target[size_t(confidenceCol)] : -1;
    const int successOut = successCol >= 0 ? plan.target[size_t(successCol)] : -1;

    const qint64 rowsBound = csv.countLines();
    checkAllocationFits(path, rowsBound, plan.outputs);
    TrackBuilder builder(plan.outputs, rowsBound);
    const bool singleImage = timestampCol < 0;
    if (singleImage)
        builder.notes << Text::tr("single-image output: one row per detected face, no timestamps");
    // The text fields come back in header order: timestamp / face_id / face, whichever exist.
    std::vector<int> textCols;
    for (int i = 0; i < header.size(); ++i)
        if (plan.target[size_t(i)] == RowPlan::kTextField)
            textCols.push_back(i);
    const auto textIndexOf = [&](int col) { return int(std::find(textCols.begin(), textCols.end(), col) - textCols.begin()); };
    const int tsText = timestampCol >= 0 ? textIndexOf(timestampCol) : -1;
    const int faceIdText = faceIdCol >= 0 ? textIndexOf(faceIdCol) : -1;

    std::string_view line;
    ParsedRow row;
    int lowConfidence = 0, failed = 0, missingRows = 0, otherFaces = 0;
    std::string_view firstFaceId;
    double lastTime = -INFINITY;
    while (csv.readLine(line)) {
        float *out = builder.appendRow(0.0, true);
        csv.parseCompleteRow(line, plan, out, row);
        if (faceIdText >= 0) {
            // Multi-face output repeats each frame per face: keep the first face's rows.
            const std::string_view id = row.text[size_t(faceIdText)];
            if (firstFaceId.empty())
                firstFaceId = id;
            if (id != firstFaceId) {
                builder.dropLastRow();
                ++otherFaces;
                continue;
            }
        }
        if (!singleImage) {
            const double t = csv.parseDoubleField(row.text[size_t(tsText)], header[timestampCol], timestampCol + 1);
            if (t < lastTime)
                csv.fail(Text::tr("timestamp %1 s is earlier than the previous row's %2 s").arg(t).arg(lastTime), timestampCol + 1);
            lastTime = t;
            builder.timestamps().back() = t;
        }
        bool valid = row.missing == 0;
        missingRows += row.missing ? 1 : 0;
        if (successOut >= 0 && !(out[successOut] > 0.5f)) {
            valid = false;
            ++failed;
        } else if (confidenceOut >= 0 && !(out[confidenceOut] >= options.minConfidence)) {
            valid = false;
            ++lowConfidence;
        }
        builder.setLastValid(valid);
    }
    if (builder.rows() == 0)
        throw FileError(path, Text::tr("no data rows after the header"), headerLine + 1);

    QStringList variant;
    variant << (csv.data().contains(", ") ? Text::tr("', ' separator") : Text::tr("',' separator"));
    if (!singleImage) {
        const bool hasGazeAngle = header.contains(QLatin1String("gaze_angle_x"));
        variant << (faceIdCol < 0 && !hasGazeAngle ? Text::tr("2018 header (no face_id, no gaze_angle)") : Text::tr("current header"));
    }
    builder.notes << Text::tr("OpenFace CSV, %1; %2 AU columns, %3 channels").arg(variant.join(QLatin1String(", "))).arg(auColumns).arg(plan.outputs);
    if (skippedChannels)
        builder.notes << Text::tr("only the channels asked for were read: %1 columns skipped").arg(skippedChannels);
    if (failed)
        builder.notes << Text::tr("%1 samples with success = 0 marked invalid (values kept)").arg(failed);
    if (lowConfidence)
        builder.notes << Text::tr("%1 samples with confidence below %2 marked invalid (values kept)").arg(lowConfidence).arg(options.minConfidence);
    if (missingRows)
        builder.notes << Text::tr("%1 samples with empty or nan cells marked invalid (NaN)").arg(missingRows);
    if (otherFaces)
        builder.notes << Text::tr("%1 rows of other faces than face_id %2 skipped").arg(otherFaces).arg(QString::fromUtf8(firstFaceId.data(), qsizetype(firstFaceId.size())));

    double rate = 0.0;
    const auto &ts = builder.timestamps();
    if (options.rateOverrideHz > 0) {
        rate = options.rateOverrideHz;
        builder.notes << Text::tr("nominal rate %1 Hz given by the caller").arg(rate);
    } else if (ts.size() >= 2 && ts.back() > ts.front()) {
        // OpenFace writes no rate; the paper's "average frame rate" is (N - 1) / span.
        rate = double(ts.size() - 1) / (ts.back() - ts.front());
        builder.notes << Text::tr("nominal rate %1 Hz measured from the timestamps as (N - 1) / span").arg(rate, 0, 'f', 3);
        if (rate > 240)
            builder.notes << Text::tr("a rate above any face camera's: the timestamps may count frames of an image sequence, not seconds");
    }
    return builder.build(channels, rate, TrackKind::ActionUnits, path, QStringLiteral("openface"));
}

}  // namespace aubs
