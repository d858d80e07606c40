#include "core/io/csv_table.h"

#include "core/io/csv_reader.h"

#include <QCoreApplication>
#include <charconv>
#include <cmath>

namespace aubs {

QString csvField(const QString &text, QChar separator)
{
    // Spaces at either end are quoted too: the reader trims unquoted fields.
    const bool padded = !text.isEmpty() && (text.front().isSpace() || text.back().isSpace());
    if (!padded && !text.contains(separator) && !text.contains(QLatin1Char('"')) && !text.contains(QLatin1Char('\n'))
        && !text.contains(QLatin1Char('\r')))
        return text;
    QString quoted = text;
    quoted.replace(QLatin1Char('"'), QStringLiteral("\"\""));
    return QLatin1Char('"') + quoted + QLatin1Char('"');
}

QString csvNumber(double value)
{
    if (std::isnan(value))
        return QString();
    if (std::isinf(value))
        return value > 0 ? QStringLiteral("inf") : QStringLiteral("-inf");
    char buffer[32];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, value);  // shortest exact
    return QString::fromLatin1(buffer, int(r.ptr - buffer));
}

QString csvRecord(const QStringList &fields)
{
    QString out;
    for (qsizetype i = 0; i < fields.size(); ++i) {
        if (i > 0)
            out += QLatin1Char(',');
        out += csvField(fields[i]);
    }
    return out + QLatin1Char('\n');
}

void CsvTable::fail(size_t r, int c, const QString &message) const
{
    throw FileError(path, message, r < lines.size() ? lines[r] : 0, c + 1);
}

CsvTable parseCsvTable(QByteArray data, const QString &path)
{
    CsvReader csv(std::move(data), path);
    csv.setDelimiter(',');
    CsvTable table;
    table.path = path;
    if (!csv.readRecord(table.header))
        throw FileError(path, QCoreApplication::translate("aubs", "empty file: expected a header row"), 1);
    QStringList row;
    while (csv.readRecord(row)) {
        table.lines.push_back(csv.recordLine());
        table.rows.push_back(row);
    }
    return table;
}

CsvTable readCsvTable(const QString &path)
{
    return parseCsvTable(CsvReader::open(path).data(), path);
}

}  // namespace aubs
