#include "core/annotation/recording_windows.h"

#include "core/annotation/eaf.h"
#include "core/annotation/metrics_windows.h"
#include "core/io/file_error.h"

#include <QCoreApplication>
#include <QDirIterator>
#include <QFileInfo>
#include <QHash>
#include <limits>
#include <memory>
#include <stdexcept>

namespace aubs::annotation {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs)
};

// Key text -> .eaf path, for a file (the empty key: every recording's) or a folder.
QHash<QString, QString> filesOf(const WindowRequest &request)
{
    const QFileInfo info(request.annotationsPath);
    if (!info.exists())
        throw FileError(request.annotationsPath, Text::tr("no such file or folder (expected an .eaf file or a folder of them)"));
    if (info.isFile())
        return {{QString(), request.annotationsPath}};
    return eafFilesByKey(request.annotationsPath, request.pattern);
}

}  // namespace

QHash<QString, QString> eafFilesByKey(const QString &folder, const KeyPattern &pattern)
{
    QHash<QString, QString> byKey;
    QDirIterator it(folder, {QStringLiteral("*.eaf")}, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        if (const auto key = pattern.match(path))
            byKey.insert(key->text, path);
    }
    return byKey;
}

void setWindows(metrics::PairedRecording &recording, const AnnotationSet &set, const WindowRequest &request)
{
    constexpr double kAll = std::numeric_limits<double>::infinity();
    const IntervalList windows = evaluationWindows(set, request.include, request.exclude, -kAll, kAll);
    recording.restrictToWindows = request.restricts();
    recording.windows = request.restricts() ? toMetricsIntervals(windows) : std::vector<metrics::Interval>{};
    recording.labelWindows.clear();
    if (request.byLabelTier.isEmpty())
        return;
    const Tier *tier = set.tier(request.byLabelTier);
    if (!tier)
        throw std::invalid_argument(Text::tr("no tier '%1'").arg(request.byLabelTier).toStdString());
    QStringList labels;
    for (const Annotation &a : tier->annotations())
        if (!labels.contains(a.label) && a.end > a.start)
            labels << a.label;
    labels.sort();
    for (const QString &label : labels) {
        const IntervalList mine = intersect(windows, intervalsOf(set, {request.byLabelTier, {label}}));
        recording.labelWindows.emplace_back(label, toMetricsIntervals(mine));
    }
}

std::function<void(metrics::PairedRecording &)> annotationWindows(const WindowRequest &request)
{
    const auto files = std::make_shared<const QHash<QString, QString>>(filesOf(request));
    return [files, request](metrics::PairedRecording &recording) {
        QString path = files->value(files->contains(QString()) ? QString() : recording.key.text);
        if (path.isEmpty()) {
            if (request.restricts())
                throw FileError(request.annotationsPath,
                                Text::tr("no annotations for recording %1 (expected %1.eaf)").arg(recording.key.text));
            return;
        }
        const AnnotationSet set = readEaf(path);
        try {
            setWindows(recording, set, request);
        } catch (const std::invalid_argument &e) {
            QStringList names;
            for (const Tier &t : set.tiers)
                names << t.name;
            throw FileError(path, Text::tr("%1; the file has the tiers: %2").arg(QString::fromUtf8(e.what()), names.join(QLatin1String(", "))));
        }
    };
}

}  // namespace aubs::annotation
