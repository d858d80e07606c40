#pragma once
// A reader for the flat XML that ELAN and the studio write, at several times QXmlStreamReader's
// speed (which tokenises character by character and spent 80% of an .eaf read).
//
// It reads a strict subset of XML 1.0 in UTF-8 (no DOCTYPE, CDATA, processing instructions or
// character references; namespace declarations only on the root element; ASCII names) and
// throws EafScanner::Unsupported on anything outside it or anything not well formed. The
// caller then reads the document again with QXmlStreamReader, so that every error keeps
// QXmlStreamReader's message, line and column and every construct XML allows still reads.
// Everything the scanner accepts is therefore well formed, and reads as QXmlStreamReader
// would read it.

#include <QByteArray>
#include <QLatin1StringView>
#include <QString>
#include <vector>

class QXmlStreamReader;

namespace aubs::annotation {

// The current element of reader, whole, as XML text (white space between elements dropped: the
// .eaf writer indents again). Leaves reader on the element's end.
QString captureXmlElement(QXmlStreamReader &reader);

class EafScanner {
public:
    struct Unsupported {};

    explicit EafScanner(const QByteArray &xml);

    // The interface of QXmlStreamReader that the .eaf parser uses.
    bool readNextStartElement();
    QLatin1StringView name() const { return m_name; }
    bool hasAttr(QLatin1StringView name) const { return find(name) != nullptr; }
    QString attr(QLatin1StringView name) const;
    template <class F>
    void forEachAttribute(F &&f) const
    {
        for (const Attribute &a : m_attributes)
            f(QString(a.name), value(a));
    }
    QString readElementText();
    void skipCurrentElement();
    // The current element as QXmlStreamWriter writes it (QXmlStreamReader over its bytes).
    QString captureElement();
    qint64 lineNumber() const { return 0; }  // errors are reported by the QXmlStreamReader pass
    qint64 columnNumber() const { return 0; }
    bool hasError() const { return false; }
    QString errorString() const { return {}; }

private:
    struct Attribute {
        QLatin1StringView name;
        QByteArrayView raw;
        QString decoded;  // when raw holds entity references
        bool hasEntities = false;
        bool prefixed = false;  // prefix:name
    };

    [[noreturn]] static void unsupported() { throw Unsupported{}; }
    static void checkCharacters(QByteArrayView xml);
    static QString decode(QByteArrayView raw);
    void skipProlog();
    void skipSpace();
    QLatin1StringView scanName();
    void readStartTag();
    void readAttribute(bool root);
    void checkNamespaces(bool root);
    void readEndTag();
    void closeElement();
    QByteArrayView scanText();
    bool skipComment();
    const Attribute *find(QLatin1StringView name) const;
    static QString value(const Attribute &a) { return a.hasEntities ? a.decoded : QString::fromUtf8(a.raw); }

    QByteArray m_xml;
    const char *m_p, *m_end;
    const char *m_elementStart = nullptr;  // the '<' of the current start tag
    QLatin1StringView m_name;
    std::vector<Attribute> m_attributes;
    std::vector<QLatin1StringView> m_open;  // elements not yet closed, outermost first
    QLatin1StringView m_prefix;              // the root's namespace prefix (xmlns:xsi)
    bool m_emptyElement = false;             // the current start tag ended with "/>"
    bool m_done = false;                     // the root element is closed
};

}  // namespace aubs::annotation
