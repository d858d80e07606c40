#pragma once
// Fast delimited-text scanning shared by every CSV reader. The file is read into memory once;
// lines and fields are string_views into it (no copies); numbers are parsed with
// std::from_chars, which is exact (correctly rounded) and several times faster than streams.
//
// Handles what real files contain: a UTF-8 BOM, CRLF or LF, "," or ", " (OpenFace), ";" or tab
// separators, spaces around fields, quoted header cells, and blank lines (skipped).

#include "core/io/file_error.h"

#include <QByteArray>
#include <QString>
#include <QStringList>
#include <string_view>
#include <vector>

namespace aubs {

// Files above this size are refused before reading (the studio would not hold them anyway);
// smaller files are also refused when they exceed the available memory (see file_bytes.h).
constexpr qint64 kMaxTextFileBytes = qint64(4) << 30;

// How the fields of a data row are used, one entry per header field: the output value column a
// field fills (>= 0), or kSkipField, or kTextField (handed back as text: timecodes, counts).
struct RowPlan {
    static constexpr int kSkipField = -1;
    static constexpr int kTextField = -2;
    std::vector<int> target;
    QStringList names;  // the header, for error messages
    int outputs = 0;    // number of value columns
    // > 0: fields from this index on are neither parsed nor checked (a projected read, see
    // ReadOptions::channels). Set by stopAfterLastUsed().
    size_t fieldsUsed = 0;
    // Set with fieldsUsed: per field, how many kSkipField fields start there (0 for used ones),
    // so that a run of unused columns is skipped in one scan.
    std::vector<size_t> skipRun;
    // Rows are read up to the last field that is not kSkipField; what follows is not checked.
    void stopAfterLastUsed();
};

struct ParsedRow {
    int fields = 0;   // fields the row had (fewer than the plan: a short row)
    int missing = 0;  // value cells that were empty, "nan", or absent in a short row: set to NaN
    std::vector<std::string_view> text;  // the kTextField fields, in order (absent ones empty)
};

enum class CellStatus { Number, Missing, Invalid };

// Parses one numeric cell. Empty cells and nan/NaN are Missing; infinities and anything that is
// not entirely a number are Invalid.
CellStatus parseCell(std::string_view cell, float &out);
CellStatus parseCell(std::string_view cell, double &out);

class CsvReader {
public:
    // Reads the whole file; throws FileError when it cannot be opened, is too large, or holds
    // NUL bytes in its first 64 KiB (binary, not text).
    static CsvReader open(const QString &path);
    CsvReader(QByteArray data, QString path);

    const QString &path() const { return m_path; }
    const QByteArray &data() const { return m_data; }

    // Reads the next non-blank line and splits it into fields; false at the end of the file.
    // The first call also detects the delimiter from that line unless one was set.
    bool readRow(std::vector<std::string_view> &fields);
    // Reads the next non-blank line without splitting it.
    bool readLine(std::string_view &line);
    // Splits a line read with readLine.
    void split(std::string_view line, std::vector<std::string_view> &fields) const;

    // Reads the next non-blank record with RFC 4180 quoting, as table CSVs need (csv_table.h):
    // a quoted field may hold the delimiter, doubled quotes and line breaks; unquoted fields are
    // trimmed. False at the end of the file; FileError for a quote left open or text after a
    // closing quote. The delimiter is ',' unless one was set.
    bool readRecord(QStringList &fields);
    // 1-based line on which the record most recently read began.
    qint64 recordLine() const { return m_recordLine; }

    // The header row as trimmed, unquoted names; throws FileError for an empty file.
    QStringList readHeader();

    char delimiter() const { return m_delimiter; }
    void setDelimiter(char d) { m_delimiter = d; }
    // 1-based line number of the line most recently read.
    qint64 lineNumber() const { return m_line; }
    // Number of newline characters in the file: an upper bound on the rows, for reserving.
    qint64 countLines() const;

    // Parses a data line (from readLine) into out[0 .. plan.outputs) following plan. Numbers
    // take a fast path (one from_chars per field, no splitting); empty and nan cells become NaN
    // and are counted as missing; a cell that is not a finite number, or a row with more
    // non-empty fields than the plan, throws FileError naming line, column and header name.
    void parseRow(std::string_view line, const RowPlan &plan, float *out, ParsedRow &row) const;
    // parseRow for formats whose rows are never short: a row with fewer fields than the plan
    // throws FileError ("truncated row") at its first absent column.
    void parseCompleteRow(std::string_view line, const RowPlan &plan, float *out, ParsedRow &row) const;
    // A time or other double cell of the current line; throws FileError naming column (1-based)
    // and header name when it is not a finite number.
    double parseDoubleField(std::string_view cell, const QString &name, qint64 column) const;

    [[noreturn]] void fail(const QString &message, qint64 column = 0) const;

private:
    static char detectDelimiter(std::string_view line);

    QByteArray m_data;
    QString m_path;
    const char *m_pos = nullptr;
    const char *m_end = nullptr;
    qint64 m_line = 0;
    qint64 m_recordLine = 0;
    char m_delimiter = 0;
};

QString fieldText(std::string_view field);  // a field as QString, trimmed and unquoted

// The first name that appears twice in header as (first index, second index), or {-1, -1}.
std::pair<int, int> firstDuplicate(const QStringList &header);

}  // namespace aubs
