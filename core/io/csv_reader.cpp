#include "core/io/csv_reader.h"

#include "core/io/decimal.h"
#include "core/io/file_bytes.h"

#include <QCoreApplication>
#include <QHash>
#include <QFile>
#include <charconv>
#include <cmath>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace aubs {

namespace {

// The k-th (k >= 1) occurrence of d in [p, e), or e when there are fewer; found counts the
// occurrences passed. Sixteen bytes per step with SSE2 (every x86-64 has it): skipping a run of
// unused columns this way costs a few cycles per field instead of a loop or a memchr call each.
const char *nthDelimiter(const char *p, const char *e, char d, size_t k, size_t &found)
{
    found = 0;
#if defined(__SSE2__)
    const __m128i wanted = _mm_set1_epi8(d);
    for (; e - p >= 16; p += 16) {
        // One step per delimiter in the block (a field is ~13 bytes, so about one): cheaper
        // than a popcount, which baseline x86-64 has no instruction for (a libgcc call).
        for (unsigned mask = unsigned(_mm_movemask_epi8(_mm_cmpeq_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i *>(p)), wanted)));
             mask != 0; mask &= mask - 1)
            if (++found == k)
                return p + __builtin_ctz(mask);
    }
#endif
    for (; p < e; ++p)
        if (*p == d && ++found == k)
            return p;
    return e;
}

std::string_view trim(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

bool isNanWord(std::string_view s)
{
    if (s.size() == 3 || s.size() == 4) {
        if (s.size() == 4 && (s[0] == '-' || s[0] == '+'))
            s.remove_prefix(1);
        return s.size() == 3 && (s[0] | 0x20) == 'n' && (s[1] | 0x20) == 'a' && (s[2] | 0x20) == 'n';
    }
    return false;
}

template <typename T>
CellStatus parseCellImpl(std::string_view cell, T &out)
{
    cell = trim(cell);
    if (cell.empty() || isNanWord(cell)) {
        out = std::numeric_limits<T>::quiet_NaN();
        return CellStatus::Missing;
    }
    if (cell.front() == '+')
        cell.remove_prefix(1);
    const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), out);
    if (ec != std::errc() || end != cell.data() + cell.size() || !std::isfinite(out))
        return CellStatus::Invalid;
    return CellStatus::Number;
}

}  // namespace

CellStatus parseCell(std::string_view cell, float &out) { return parseCellImpl(cell, out); }
CellStatus parseCell(std::string_view cell, double &out) { return parseCellImpl(cell, out); }

QString fieldText(std::string_view field)
{
    field = trim(field);
    if (field.size() >= 2 && field.front() == '"' && field.back() == '"')
        field = trim(field.substr(1, field.size() - 2));
    return QString::fromUtf8(field.data(), qsizetype(field.size()));
}

CsvReader CsvReader::open(const QString &path)
{
    return CsvReader(readFileBytes(path, kMaxTextFileBytes), path);
}

CsvReader::CsvReader(QByteArray data, QString path) : m_data(std::move(data)), m_path(std::move(path))
{
    m_pos = m_data.constData();
    m_end = m_pos + m_data.size();
    // NUL bytes in the head mean a binary file; one further on fails as a non-numeric cell
    // (with its line and column), so the whole file need not be scanned twice.
    if (std::memchr(m_pos, '\0', size_t(std::min<qsizetype>(m_data.size(), 64 * 1024))) != nullptr)
        throw FileError(m_path, QCoreApplication::translate("aubs", "holds NUL bytes: a binary file, not delimited text"));
    if (m_data.startsWith("\xEF\xBB\xBF"))
        m_pos += 3;
}

bool CsvReader::readLine(std::string_view &line)
{
    while (m_pos < m_end) {
        const char *nl = static_cast<const char *>(std::memchr(m_pos, '\n', size_t(m_end - m_pos)));
        const char *stop = nl ? nl : m_end;
        std::string_view text(m_pos, size_t(stop - m_pos));
        m_pos = nl ? nl + 1 : m_end;
        ++m_line;
        if (!text.empty() && text.back() == '\r')
            text.remove_suffix(1);
        if (trim(text).empty())
            continue;
        line = text;
        return true;
    }
    return false;
}

char CsvReader::detectDelimiter(std::string_view line)
{
    size_t comma = 0, semicolon = 0, tab = 0;
    for (char c : line) {
        comma += c == ',';
        semicolon += c == ';';
        tab += c == '\t';
    }
    if (tab > comma && tab >= semicolon)
        return '\t';
    if (semicolon > comma)
        return ';';
    return ',';
}

void CsvReader::split(std::string_view line, std::vector<std::string_view> &fields) const
{
    fields.clear();
    const char d = m_delimiter ? m_delimiter : ',';
    size_t i = 0;
    const size_t n = line.size();
    while (true) {
        size_t start = i;
        // Skip leading spaces so that ", " separated files and quoted cells both work.
        while (start < n && line[start] == ' ')
            ++start;
        size_t stop;
        if (start < n && line[start] == '"') {
            const size_t close = line.find('"', start + 1);
            const size_t after = close == std::string_view::npos ? n : close + 1;
            stop = line.find(d, after);
        } else {
            stop = line.find(d, start);
        }
        if (stop == std::string_view::npos) {
            fields.push_back(line.substr(start));
            return;
        }
        fields.push_back(line.substr(start, stop - start));
        i = stop + 1;
    }
}

bool CsvReader::readRow(std::vector<std::string_view> &fields)
{
    std::string_view line;
    if (!readLine(line))
        return false;
    if (!m_delimiter)
        m_delimiter = detectDelimiter(line);
    split(line, fields);
    return true;
}

QStringList CsvReader::readHeader()
{
    std::vector<std::string_view> fields;
    if (!readRow(fields))
        throw FileError(m_path, QCoreApplication::translate("aubs", "empty file: expected a header row"));
    QStringList names;
    names.reserve(qsizetype(fields.size()));
    for (auto f : fields)
        names << fieldText(f);
    return names;
}

qint64 CsvReader::countLines() const
{
    // memchr is vectorised in glibc; QByteArray::count(char) compares byte by byte and was a
    // third of the lag table's time over 2.8 GB of captures.
    qint64 lines = 1;
    const char *p = m_data.constData(), *const e = p + m_data.size();
    while ((p = static_cast<const char *>(std::memchr(p, '\n', size_t(e - p)))) != nullptr) {
        ++lines;
        ++p;
    }
    return lines;
}

void RowPlan::stopAfterLastUsed()
{
    fieldsUsed = 0;
    for (size_t f = 0; f < target.size(); ++f)
        if (target[f] != kSkipField)
            fieldsUsed = f + 1;
    skipRun.assign(target.size(), 0);
    for (size_t f = target.size(); f-- > 0;)
        if (target[f] == kSkipField)
            skipRun[f] = f + 1 < target.size() ? skipRun[f + 1] + 1 : 1;
}

void CsvReader::parseRow(std::string_view line, const RowPlan &plan, float *out, ParsedRow &row) const
{
    const char d = m_delimiter ? m_delimiter : ',';
    const char *p = line.data();
    const char *const e = p + line.size();
    const size_t planned = plan.target.size();
    const size_t limit = plan.fieldsUsed > 0 ? std::min(plan.fieldsUsed, planned) : planned;
    row.missing = 0;
    row.text.clear();
    size_t f = 0;
    bool reachedEnd = false;
    for (; f < limit; ++f) {
        while (p < e && *p == ' ')
            ++p;
        const int target = plan.target[f];
        if (target == RowPlan::kSkipField && !plan.skipRun.empty()) {
            // The run of unused fields from f on, in one scan: p ends on the delimiter after
            // the run's last field, or at the end of a row that ends inside the run.
            const size_t run = plan.skipRun[f];
            size_t found = 0;
            p = nthDelimiter(p, e, d, run, found);
            f += found < run ? found : run - 1;
        } else if (target >= 0) {
            float v;
            const char *q = parseDecimalFast(p, e, v);
            std::errc ec{};
            if (!q) {
                const auto r = std::from_chars(p, e, v);
                q = r.ptr;
                ec = r.ec;
            }
            if (ec == std::errc() && (q == e || *q == d) && std::isfinite(v)) {
                out[target] = v;
                p = q;
            } else {
                // Slow path: spaces before the delimiter, "+1", empty, nan, or an error.
                const char *stop = static_cast<const char *>(std::memchr(p, d, size_t(e - p)));
                if (!stop)
                    stop = e;
                const std::string_view cell(p, size_t(stop - p));
                const CellStatus status = parseCell(cell, v);
                if (status == CellStatus::Invalid) {
                    const QString name = qsizetype(f) < plan.names.size() ? plan.names[qsizetype(f)] : QString();
                    // A number too large for float32 (1e39, 1e308) is a number: say what is wrong with it.
                    double wide = 0;
                    const std::string trimmed = QByteArray(cell.data(), qsizetype(cell.size())).trimmed().toStdString();
                    const auto [wideEnd, wideEc] = std::from_chars(trimmed.data(), trimmed.data() + trimmed.size(), wide);
                    if (wideEc == std::errc() && wideEnd == trimmed.data() + trimmed.size() && std::isfinite(wide))
                        fail(QCoreApplication::translate("aubs", "'%1' in column '%2' is outside float32 range (magnitude at most 3.4e38)")
                                 .arg(fieldText(cell), name),
                             qint64(f) + 1);
                    fail(QCoreApplication::translate("aubs", "expected a finite number in column '%1', found '%2'")
                             .arg(name, fieldText(cell)),
                         qint64(f) + 1);
                }
                if (status == CellStatus::Missing)
                    ++row.missing;
                out[target] = v;
                p = stop;
            }
        } else {
            // Skipped and text fields are short (a value, a timecode): a plain loop beats a
            // memchr call per field, which was a tenth of a projected read's time.
            const char *stop = p;
            while (stop < e && *stop != d)
                ++stop;
            if (target == RowPlan::kTextField)
                row.text.push_back(trim(std::string_view(p, size_t(stop - p))));
            p = stop;
        }
        if (p == e) {
            ++f;
            reachedEnd = true;
            break;
        }
        ++p;  // the delimiter
    }
    row.fields = int(f);
    if (f < planned && !reachedEnd) {
        row.fields = int(planned);  // a projected read: the rest of the row is not looked at
        return;
    }
    if (f < planned) {
        // A short row: the absent value cells are missing, the absent text fields empty.
        for (size_t g = f; g < planned; ++g) {
            if (plan.target[g] >= 0) {
                out[plan.target[g]] = std::numeric_limits<float>::quiet_NaN();
                ++row.missing;
            } else if (plan.target[g] == RowPlan::kTextField) {
                row.text.emplace_back();
            }
        }
        return;
    }
    // More fields than the header: allowed only when they are empty (a trailing delimiter).
    if (!reachedEnd) {
        for (const char *q = p; q < e; ++q) {
            if (*q != d && *q != ' ' && *q != '\t' && *q != '\r')
                fail(QCoreApplication::translate("aubs", "expected %1 fields as in the header, found more").arg(planned),
                     qint64(planned) + 1);
        }
    }
}

void CsvReader::parseCompleteRow(std::string_view line, const RowPlan &plan, float *out, ParsedRow &row) const
{
    parseRow(line, plan, out, row);
    if (size_t(row.fields) < plan.target.size())
        fail(QCoreApplication::translate("aubs", "expected %1 fields as in the header, found %2: truncated row")
                 .arg(plan.target.size())
                 .arg(row.fields),
             row.fields + 1);
}

double CsvReader::parseDoubleField(std::string_view cell, const QString &name, qint64 column) const
{
    double v = 0;
    if (parseCell(cell, v) != CellStatus::Number)
        fail(QCoreApplication::translate("aubs", "expected a number in column '%1', found '%2'").arg(name, fieldText(cell)), column);
    return v;
}

std::pair<int, int> firstDuplicate(const QStringList &header)
{
    QHash<QString, int> seen;
    for (int i = 0; i < header.size(); ++i) {
        if (header[i].isEmpty())
            continue;
        const auto it = seen.constFind(header[i]);
        if (it != seen.constEnd())
            return {it.value(), i};
        seen.insert(header[i], i);
    }
    return {-1, -1};
}

void CsvReader::fail(const QString &message, qint64 column) const
{
    throw FileError(m_path, message, m_line, column);
}

}  // namespace aubs
