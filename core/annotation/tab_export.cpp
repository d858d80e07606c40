#include "core/annotation/tab_export.h"

#include "core/io/csv_table.h"

#include <cmath>
#include <stdexcept>

namespace aubs::annotation {

namespace {

QString field(const QString &text, QChar separator)
{
    // Tabs and line breaks inside a TSV cell would break the row: ELAN replaces them by spaces.
    if (separator == QLatin1Char('\t')) {
        QString s = text;
        s.replace(QLatin1Char('\t'), QLatin1Char(' ')).replace(QLatin1Char('\n'), QLatin1Char(' '));
        return s.remove(QLatin1Char('\r'));
    }
    return csvField(text, separator);
}

QString seconds(double t)
{
    return QString::number(t, 'f', 3);
}

}  // namespace

QByteArray exportDelimited(const AnnotationSet &set, const TabExportOptions &options)
{
    QStringList names = options.tiers;
    if (names.isEmpty())
        for (const Tier &t : set.tiers)
            names.append(t.name);
    const bool frames = options.frameRate > 0;
    const auto frameOf = [&](double t) { return QString::number(qint64(std::llround(t * options.frameRate))); };
    const QString sep(options.separator);
    QStringList rows;
    if (options.header) {
        QStringList h = {QStringLiteral("Tier"), QStringLiteral("Begin Time - ss.msec")};
        if (frames)
            h << QStringLiteral("Begin Time - frames");
        h << QStringLiteral("End Time - ss.msec");
        if (frames)
            h << QStringLiteral("End Time - frames");
        h << QStringLiteral("Duration - ss.msec");
        if (frames)
            h << QStringLiteral("Duration - frames");
        h << QStringLiteral("Annotation");
        rows.append(h.join(sep));
    }
    for (const QString &name : names) {
        const Tier *t = set.tier(name);
        if (!t)
            throw std::invalid_argument("no tier named '" + name.toStdString() + "'");
        for (const Annotation &a : t->annotations()) {
            QStringList r = {field(t->name, options.separator), seconds(a.start)};
            if (frames)
                r << frameOf(a.start);
            r << seconds(a.end);
            if (frames)
                r << frameOf(a.end);
            r << seconds(a.duration());
            if (frames)
                r << QString::number(frameOf(a.end).toLongLong() - frameOf(a.start).toLongLong());
            r << field(a.label, options.separator);
            rows.append(r.join(sep));
        }
    }
    return (rows.join(QLatin1Char('\n')) + QLatin1Char('\n')).toUtf8();
}

}  // namespace aubs::annotation
