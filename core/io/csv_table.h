#pragma once
// The one writer and reader of the table CSVs aubs writes and reads: a header row, then rows of
// text or number cells (metrics results, lag tables, the report's data folder, comparison
// tables). RFC 4180: a field holding a comma, a quote or a line break is quoted with its quotes
// doubled, and reads back exactly, line breaks included. Reading goes through CsvReader's
// readRecord (csv_reader.h), the one tokenizer of delimited text. Track files (numbers only)
// keep CsvReader's fast row parser.

#include "core/io/file_error.h"

#include <QByteArray>
#include <QString>
#include <QStringList>
#include <vector>

namespace aubs {

// A field as written: quoted when it holds the separator, a quote, CR or LF, or starts or ends
// with white space.
QString csvField(const QString &text, QChar separator = QLatin1Char(','));
// A number as written: the shortest text that reads back to the same double (as pandas writes);
// NaN is an empty cell, infinities "inf" and "-inf".
QString csvNumber(double value);
// One record: the fields quoted as needed, joined by ',', ending in '\n'.
QString csvRecord(const QStringList &fields);

struct CsvTable {
    QString path;
    QStringList header;
    std::vector<QStringList> rows;  // as many fields as the record had
    std::vector<qint64> lines;      // 1-based line each row begins on, for errors

    int column(const QString &name) const { return int(header.indexOf(name)); }
    // The field of row r in column c, empty when the row is shorter.
    QString at(size_t r, int c) const { return c >= 0 && c < rows[r].size() ? rows[r][c] : QString(); }
    // Throws FileError naming the file, row r's line and column c (0-based).
    [[noreturn]] void fail(size_t r, int c, const QString &message) const;
};

// Throws FileError for a file that cannot be read, has no header, or leaves a quote open.
CsvTable parseCsvTable(QByteArray data, const QString &path);
CsvTable readCsvTable(const QString &path);

}  // namespace aubs
