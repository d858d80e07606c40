#include "core/io/blendshape_columns.h"

#include "core/io/file_error.h"
#include "core/model/name_normaliser.h"
#include "core/model/vocabulary.h"

#include <QCoreApplication>
#include <QHash>

namespace aubs {

const QStringList &canonicalBlendShapeOrder()
{
    static const QStringList order = vocab::arkitLiveLinkOrder() + vocab::rotationChannels();
    return order;
}

namespace {

BlendShapeColumns mapColumns(const QStringList &names, const QString &path, qint64 line)
{
    BlendShapeColumns out;
    QHash<QString, int> inputOfCanonical;
    out.outputOfInput.assign(size_t(names.size()), -1);
    std::vector<QString> canonicalOfInput(size_t(names.size()));
    for (int i = 0; i < names.size(); ++i) {
        const QString &n = names[i];
        if (n.isEmpty())
            continue;
        if (names::isIgnorable(n)) {
            out.ignored << n;
            continue;
        }
        const auto c = names::blendShape(n);
        if (!c) {
            out.unmapped << n;
            continue;
        }
        if (const auto it = inputOfCanonical.constFind(*c); it != inputOfCanonical.constEnd())
            throw FileError(path, QCoreApplication::translate("aubs", "'%1' (column %2) and '%3' (column %4) are the same blend shape %5")
                                      .arg(names[it.value()]).arg(it.value() + 1).arg(n).arg(i + 1).arg(*c),
                            line, line > 0 ? i + 1 : 0);
        inputOfCanonical.insert(*c, i);
        canonicalOfInput[size_t(i)] = *c;
    }
    for (const QString &c : canonicalBlendShapeOrder()) {
        const auto it = inputOfCanonical.constFind(c);
        if (it == inputOfCanonical.constEnd()) {
            if (vocab::isArkitBlendShape(c))
                out.missingBlendShapes << c;
            continue;
        }
        out.outputOfInput[size_t(it.value())] = int(out.channels.size());
        out.channels << c;
        out.rotationCount += vocab::isRotation(c) ? 1 : 0;
    }
    if (out.blendShapeCount() == 0)
        throw FileError(path, QCoreApplication::translate("aubs", "no ARKit blend-shape name among %1 names (first: '%2')")
                                  .arg(names.size())
                                  .arg(names.value(0)),
                        line);
    return out;
}

}  // namespace

BlendShapeColumns mapBlendShapeColumns(const QStringList &names, const QString &path, qint64 line)
{
    // A data set's files share one header: remember the last few mappings per thread so that a
    // batch of 1,500 files normalises 52 names once, not 1,500 times. Only successful mappings
    // are kept (errors name their file and line).
    thread_local QHash<QStringList, BlendShapeColumns> cache;
    if (const auto it = cache.constFind(names); it != cache.constEnd())
        return it.value();
    BlendShapeColumns out = mapColumns(names, path, line);
    if (cache.size() > 16)
        cache.clear();
    cache.insert(names, out);
    return out;
}

BlendShapeColumns keepOnly(BlendShapeColumns columns, const QStringList &keep)
{
    if (keep.isEmpty())
        return columns;
    std::vector<int> newIndex(size_t(columns.channels.size()), -1);
    QStringList kept;
    int rotations = 0;
    for (qsizetype i = 0; i < columns.channels.size(); ++i) {
        if (!keep.contains(columns.channels[i]))
            continue;
        newIndex[size_t(i)] = int(kept.size());
        kept << columns.channels[i];
        rotations += i >= columns.channels.size() - columns.rotationCount ? 1 : 0;
    }
    for (int &o : columns.outputOfInput)
        o = o >= 0 ? newIndex[size_t(o)] : -1;
    columns.projected = kept.size() < columns.channels.size();
    columns.channels = kept;
    columns.rotationCount = rotations;
    return columns;
}

QStringList mappingNotes(const BlendShapeColumns &columns)
{
    QStringList notes;
    notes << QCoreApplication::translate("aubs", "%1 blend shapes and %2 rotations mapped to canonical names")
                 .arg(columns.blendShapeCount())
                 .arg(columns.rotationCount);
    if (columns.projected)
        notes << QCoreApplication::translate("aubs", "only the channels asked for were read: %1").arg(columns.channels.join(QLatin1String(", ")));
    if (!columns.unmapped.isEmpty())
        notes << QCoreApplication::translate("aubs", "unmapped names left out: %1").arg(columns.unmapped.join(QLatin1String(", ")));
    if (!columns.ignored.isEmpty())
        notes << QCoreApplication::translate("aubs", "ignored: %1").arg(columns.ignored.join(QLatin1String(", ")));
    if (!columns.missingBlendShapes.isEmpty())
        notes << QCoreApplication::translate("aubs", "blend shapes absent from the file: %1")
                     .arg(columns.missingBlendShapes.join(QLatin1String(", ")));
    return notes;
}

}  // namespace aubs
