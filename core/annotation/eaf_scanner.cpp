// The flat .eaf scanner (see eaf_scanner.h). Every check below either accepts what is certainly
// well formed or gives up (Unsupported): giving up costs a second, exact read, never a result.

#include "core/annotation/eaf_scanner.h"

#include <QXmlStreamReader>
#include <QXmlStreamWriter>
#include <algorithm>
#include <array>
#include <cstring>
#include <iterator>

namespace aubs::annotation {

namespace {

bool isSpace(char c)
{
    return c == ' ' || c == '\n' || c == '\t' || c == '\r';
}

// Byte classes, by table: the scanner looks at every byte of a file of tens of MB.
enum : uchar { kNameStart = 1, kNameChar = 2, kSuspect = 4 };

constexpr std::array<uchar, 256> byteClasses()
{
    std::array<uchar, 256> t{};
    for (int c = 0; c < 256; ++c) {
        const bool start = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
        t[size_t(c)] = (start ? kNameStart | kNameChar : 0) | ((c >= '0' && c <= '9') || c == '-' || c == '.' ? kNameChar : 0) |
                       (c < 0x20 || c == ']' || c == 0xEF ? kSuspect : 0);
    }
    return t;
}

constexpr std::array<uchar, 256> kClasses = byteClasses();

bool is(char c, uchar byteClass)
{
    return kClasses[uchar(c)] & byteClass;
}

// Whether 8 bytes may hold a byte below 0x20, ']' or 0xEF, the first bytes of what
// checkCharacters refuses (the "hasless" and "haszero" tricks of Bit Twiddling Hacks: never a
// false "no"), so that the byte-by-byte check runs on few words.
bool maySuspect(quint64 w)
{
    constexpr quint64 ones = 0x0101010101010101, highs = 0x8080808080808080;
    const auto hasZero = [&](quint64 v) { return (v - ones) & ~v & highs; };
    return ((w - ones * 0x20) & ~w & highs) | hasZero(w ^ (ones * ']')) | hasZero(w ^ (ones * 0xEF));
}

// Whether the bytes at d (size left) start a control character, "]]>", U+FFFE or U+FFFF.
bool refused(const uchar *d, qsizetype left)
{
    const uchar c = d[0];
    if (c < 0x20)
        return c != '\t' && c != '\n' && c != '\r';
    return left >= 3 && ((c == ']' && d[1] == ']' && d[2] == '>') || (c == 0xEF && d[1] == 0xBF && (d[2] == 0xBE || d[2] == 0xBF)));
}

bool isWhitespace(QByteArrayView text)
{
    for (char c : text)
        if (!isSpace(c))
            return false;
    return true;
}

}  // namespace

QString captureXmlElement(QXmlStreamReader &reader)
{
    QString out;
    QXmlStreamWriter w(&out);
    w.writeCurrentToken(reader);
    for (int depth = 1; depth > 0 && !reader.atEnd();) {
        reader.readNext();
        if (reader.isStartElement())
            ++depth;
        else if (reader.isEndElement())
            --depth;
        if (reader.isCharacters() && reader.isWhitespace())
            continue;
        w.writeCurrentToken(reader);
    }
    return out;
}

EafScanner::EafScanner(const QByteArray &xml) : m_xml(xml), m_p(m_xml.constData()), m_end(m_p + m_xml.size())
{
    checkCharacters(m_xml);
    skipProlog();
}

// Characters XML forbids (controls, U+FFFE, U+FFFF), "]]>" outside CDATA, and bytes that are
// not UTF-8 are QXmlStreamReader's to report.
void EafScanner::checkCharacters(QByteArrayView xml)
{
    if (!xml.isValidUtf8())
        unsupported();
    const auto *d = reinterpret_cast<const uchar *>(xml.data());
    const qsizetype n = xml.size();
    for (qsizetype i = 0; i < n;) {
        quint64 word = 0;
        if (i + 8 <= n) {
            std::memcpy(&word, d + i, 8);
            if (!maySuspect(word)) {
                i += 8;
                continue;
            }
        }
        for (const qsizetype stop = std::min(i + 8, n); i < stop; ++i)
            if ((kClasses[d[i]] & kSuspect) && refused(d + i, n - i))
                unsupported();
    }
}

// An XML declaration in one of the forms ELAN and QXmlStreamWriter write (any other could name
// another encoding or version).
void EafScanner::skipProlog()
{
    if (!QByteArrayView(m_p, m_end - m_p).startsWith("<?"))
        return;
    for (const char *declaration : {R"(<?xml version="1.0" encoding="UTF-8"?>)", R"(<?xml version="1.0" encoding="utf-8"?>)",
                                    R"(<?xml version="1.0"?>)"}) {
        const auto size = qsizetype(std::strlen(declaration));
        if (QByteArrayView(m_p, m_end - m_p).startsWith(QByteArrayView(declaration, size))) {
            m_p += size;
            return;
        }
    }
    unsupported();
}

void EafScanner::skipSpace()
{
    while (m_p < m_end && isSpace(*m_p))
        ++m_p;
}

QLatin1StringView EafScanner::scanName()
{
    const char *start = m_p;
    if (m_p == m_end || !is(*m_p, kNameStart))
        unsupported();
    while (m_p < m_end && is(*m_p, kNameChar))
        ++m_p;
    return QLatin1StringView(start, m_p - start);
}

// Text up to the next '<'; a document that ends first is truncated.
QByteArrayView EafScanner::scanText()
{
    const auto *lt = static_cast<const char *>(std::memchr(m_p, '<', size_t(m_end - m_p)));
    if (!lt)
        unsupported();
    const QByteArrayView text(m_p, lt - m_p);
    m_p = lt;
    return text;
}

// The five predefined entities; character references and carriage returns (which XML turns
// into other characters than they read) are left to QXmlStreamReader.
QString EafScanner::decode(QByteArrayView raw)
{
    if (!raw.contains('&') && !raw.contains('\r'))
        return QString::fromUtf8(raw);
    static const std::pair<QByteArrayView, char> entities[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    QByteArray plain;
    plain.reserve(raw.size());
    for (qsizetype i = 0; i < raw.size();) {
        if (raw[i] == '\r')
            unsupported();
        if (raw[i] != '&') {
            plain.append(raw[i++]);
            continue;
        }
        const auto e = std::find_if(std::begin(entities), std::end(entities),
                                    [&](const auto &entity) { return raw.sliced(i).startsWith(entity.first); });
        if (e == std::end(entities))
            unsupported();
        plain.append(e->second);
        i += e->first.size();
    }
    return QString::fromUtf8(plain);
}

bool EafScanner::skipComment()
{
    if (!QByteArrayView(m_p, m_end - m_p).startsWith("<!--"))
        return false;
    const QByteArrayView rest(m_p + 4, m_end - m_p - 4);
    const qsizetype dashes = rest.indexOf("--");
    if (dashes < 0 || dashes + 2 >= rest.size() || rest[dashes + 2] != '>')  // "--" only as "-->"
        unsupported();
    m_p = rest.data() + dashes + 3;
    return true;
}

bool EafScanner::readNextStartElement()
{
    if (m_emptyElement) {  // <X/> is a start and an end, as for QXmlStreamReader
        m_emptyElement = false;
        closeElement();
        return false;
    }
    while (!m_done) {
        const QByteArrayView text = scanText();
        if (m_open.empty() && !isWhitespace(text))  // text before the root
            unsupported();
        if (text.contains('&'))  // skipped text is well formed too
            (void)decode(text);
        if (m_p + 1 < m_end && m_p[1] == '/') {
            readEndTag();
            return false;
        }
        if (!skipComment()) {
            readStartTag();
            return true;
        }
    }
    return false;
}

void EafScanner::readStartTag()
{
    m_elementStart = m_p++;
    m_name = scanName();
    const bool root = m_open.empty();
    m_attributes.clear();
    for (;;) {
        const char *before = m_p;
        skipSpace();
        if (m_p == m_end)
            unsupported();
        if (*m_p == '>' || *m_p == '/') {
            m_emptyElement = *m_p == '/';
            if (m_emptyElement && (++m_p == m_end || *m_p != '>'))
                unsupported();
            ++m_p;
            break;
        }
        if (m_p == before)  // attributes are separated by white space
            unsupported();
        readAttribute(root);
    }
    checkNamespaces(root);
    m_open.push_back(m_name);
}

void EafScanner::readAttribute(bool root)
{
    Attribute a;
    const char *start = m_p;
    const QLatin1StringView first = scanName();
    if (m_p < m_end && *m_p == ':') {
        ++m_p;
        scanName();
        a.prefixed = true;
    }
    a.name = QLatin1StringView(start, m_p - start);
    skipSpace();
    if (m_p == m_end || *m_p != '=')
        unsupported();
    ++m_p;
    skipSpace();
    if (m_p == m_end || (*m_p != '"' && *m_p != '\''))
        unsupported();
    const char quote = *m_p++;
    const char *value = m_p;
    // QXmlStreamReader turns literal tabs and line breaks in attribute values into spaces: its own.
    for (; m_p < m_end && *m_p != quote; ++m_p)
        if (*m_p == '<' || *m_p == '\t' || *m_p == '\n' || *m_p == '\r')
            unsupported();
        else if (*m_p == '&')
            a.hasEntities = true;
    if (m_p == m_end)
        unsupported();
    a.raw = QByteArrayView(value, m_p++ - value);
    if (a.hasEntities)
        a.decoded = decode(a.raw);
    if (find(a.name))
        unsupported();
    if (first == QLatin1StringView("xmlns")) {
        // One prefix declared on the root (ELAN's xmlns:xsi); declarations are not attributes.
        const QLatin1StringView prefix = a.name.sliced(first.size() == a.name.size() ? 0 : first.size() + 1);
        if (!root || prefix.size() == a.name.size() || !m_prefix.isEmpty() || a.raw.isEmpty() || a.hasEntities ||
            prefix.startsWith(QLatin1StringView("xml"), Qt::CaseInsensitive))
            unsupported();
        m_prefix = prefix;
        return;
    }
    m_attributes.push_back(std::move(a));
}

// A prefixed attribute must use the root's declared prefix, and only on the root.
void EafScanner::checkNamespaces(bool root)
{
    for (const Attribute &a : m_attributes)
        if (a.prefixed && (!root || m_prefix.isEmpty() || !a.name.startsWith(m_prefix) || a.name[m_prefix.size()] != ':'))
            unsupported();
}

void EafScanner::readEndTag()
{
    m_p += 2;
    const QLatin1StringView name = scanName();
    skipSpace();
    if (m_p == m_end || *m_p != '>' || m_open.empty() || name != m_open.back())
        unsupported();
    ++m_p;
    closeElement();
}

// After the root only white space may follow (QXmlStreamReader's parse stops at the root's end,
// so anything else is left to it).
void EafScanner::closeElement()
{
    m_open.pop_back();
    if (!m_open.empty())
        return;
    skipSpace();
    if (m_p != m_end)
        unsupported();
    m_done = true;
}

const EafScanner::Attribute *EafScanner::find(QLatin1StringView name) const
{
    for (const Attribute &a : m_attributes)
        if (a.name == name)
            return &a;
    return nullptr;
}

QString EafScanner::attr(QLatin1StringView name) const
{
    const Attribute *a = find(name);
    return a ? value(*a) : QString();
}

QString EafScanner::readElementText()
{
    QString text;
    if (m_emptyElement) {
        m_emptyElement = false;
        closeElement();
        return text;
    }
    for (;;) {
        text += decode(scanText());
        if (m_p + 1 < m_end && m_p[1] == '/') {
            readEndTag();
            return text;
        }
        if (!skipComment())  // an element inside is QXmlStreamReader's error
            unsupported();
    }
}

void EafScanner::skipCurrentElement()
{
    for (int depth = 1; depth > 0;)
        depth += readNextStartElement() ? 1 : -1;
}

QString EafScanner::captureElement()
{
    const char *start = m_elementStart;
    skipCurrentElement();
    QXmlStreamReader reader(QByteArray(start, m_p - start));
    reader.readNextStartElement();
    const QString xml = captureXmlElement(reader);
    if (reader.hasError())
        unsupported();
    return xml;
}

}  // namespace aubs::annotation
