// Reading ELAN .eaf files (see eaf.h for what is read, kept and reported).

#include "core/annotation/eaf.h"
#include "core/annotation/eaf_conventions.h"
#include "core/annotation/eaf_scanner.h"
#include "core/io/file_bytes.h"
#include "core/io/file_error.h"

#include <QCoreApplication>
#include <QHash>
#include <QXmlStreamReader>
#include <algorithm>
#include <optional>

namespace aubs::annotation {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::annotation::Eaf)
};

struct Span {
    double start = 0, end = 0;
};

struct RawAnnotation {
    QString id;
    bool alignable = true;
    QString slot1, slot2;    // alignable
    QString ref, previous;   // symbolic
    QString value;
    qint64 line = 0, column = 0;
    Span span;  // resolved from the slots or the parent
};

struct RawTier {
    QString id, type, participant, annotator, parent;
    QMap<QString, QString> extra;
    std::vector<RawAnnotation> annotations;
    qint64 line = 0, column = 0;
};

// QXmlStreamReader with EafScanner's interface: any XML, and errors with their line and column.
class StreamReader {
public:
    explicit StreamReader(const QByteArray &xml) : m_reader(xml) {}
    bool readNextStartElement() { return m_reader.readNextStartElement(); }
    QStringView name() const { return m_reader.name(); }
    bool hasAttr(QLatin1StringView name) const { return m_reader.attributes().hasAttribute(name); }
    QString attr(QLatin1StringView name) const { return m_reader.attributes().value(name).toString(); }
    template <class F>
    void forEachAttribute(F &&f) const
    {
        for (const QXmlStreamAttribute &a : m_reader.attributes())
            f(a.qualifiedName().toString(), a.value().toString());
    }
    QString readElementText() { return m_reader.readElementText(); }
    void skipCurrentElement() { m_reader.skipCurrentElement(); }
    QString captureElement() { return captureXmlElement(m_reader); }
    qint64 lineNumber() const { return m_reader.lineNumber(); }
    qint64 columnNumber() const { return m_reader.columnNumber(); }
    bool hasError() const { return m_reader.hasError(); }
    QString errorString() const { return m_reader.errorString(); }

private:
    QXmlStreamReader m_reader;
};

// Reads through Reader: EafScanner (fast, gives up on what it does not read) or StreamReader.
template <class Reader>
class EafParser {
public:
    EafParser(const QByteArray &xml, QString path, QStringList *notes)
        : m_reader(xml), m_path(std::move(path)), m_notes(notes)
    {
    }

    AnnotationSet parse()
    {
        if (!m_reader.readNextStartElement())
            fail(m_reader.hasError() ? m_reader.errorString() : Text::tr("expected an XML document"));
        if (m_reader.name() != QLatin1String("ANNOTATION_DOCUMENT"))
            fail(Text::tr("expected ANNOTATION_DOCUMENT as the root element, found %1").arg(m_reader.name()));
        m_set.eaf.author = attr("AUTHOR");
        m_set.eaf.date = attr("DATE");
        while (m_reader.readNextStartElement()) {
            const auto name = m_reader.name();
            if (name == QLatin1String("HEADER"))
                readHeader();
            else if (name == QLatin1String("TIME_ORDER"))
                readTimeOrder();
            else if (name == QLatin1String("TIER"))
                readTier();
            else if (name == QLatin1String("LINGUISTIC_TYPE"))
                readLinguisticType();
            else if (name == QLatin1String("CONSTRAINT"))
                m_reader.skipCurrentElement();  // the four stereotypes are fixed; the writer adds them
            else if (name == QLatin1String("CONTROLLED_VOCABULARY"))
                readVocabulary();
            else
                keepFragment();
        }
        checkError();
        return resolve();
    }

private:
    [[noreturn]] void fail(const QString &message, qint64 line = -1, qint64 column = -1) const
    {
        throw FileError(m_path, message, line < 0 ? m_reader.lineNumber() : line,
                        column < 0 ? m_reader.columnNumber() : column);
    }

    void checkError() const
    {
        if (m_reader.hasError())
            fail(m_reader.errorString());
    }

    void note(const QString &text)
    {
        if (m_notes && !m_notes->contains(text))
            m_notes->append(text);
    }

    QString attr(const char *name) const { return m_reader.attr(QLatin1StringView(name)); }
    bool hasAttr(const char *name) const { return m_reader.hasAttr(QLatin1StringView(name)); }

    QString required(const char *name)
    {
        if (!hasAttr(name))
            fail(Text::tr("%1 needs the attribute %2").arg(m_reader.name(), QLatin1String(name)));
        return attr(name);
    }

    void keepFragment()
    {
        static const QStringList known = {QStringLiteral("LICENSE"),     QStringLiteral("LINKED_FILE_DESCRIPTOR"),
                                          QStringLiteral("LOCALE"),      QStringLiteral("LANGUAGE"),
                                          QStringLiteral("LEXICON_REF"), QStringLiteral("REF_LINK_SET"),
                                          QStringLiteral("EXTERNAL_REF")};
        const QString name = m_reader.name().toString();
        if (!known.contains(name))
            note(Text::tr("Element %1 is not part of EAF 3.0; it was kept as it is.").arg(name));
        m_set.eaf.fragments[name].append(m_reader.captureElement());
        checkError();
    }

    void readHeader()
    {
        const QString units = attr("TIME_UNITS");
        if (units.isEmpty() || units == QLatin1String("milliseconds"))
            m_unit = 0.001;
        else if (units == QLatin1String("PAL-frames"))
            m_unit = 0.04;
        else if (units == QLatin1String("NTSC-frames"))
            m_unit = 1001.0 / 30000.0;
        else
            fail(Text::tr("TIME_UNITS must be milliseconds, PAL-frames or NTSC-frames, not '%1'").arg(units));
        if (m_unit != 0.001)
            note(Text::tr("Times were given in %1; the studio writes milliseconds.").arg(units));
        while (m_reader.readNextStartElement()) {
            const auto name = m_reader.name();
            if (name == QLatin1String("MEDIA_DESCRIPTOR")) {
                MediaDescriptor m;
                m.url = required("MEDIA_URL");
                m.relativeUrl = attr("RELATIVE_MEDIA_URL");
                m.mimeType = attr("MIME_TYPE");
                m.extractedFrom = attr("EXTRACTED_FROM");
                if (hasAttr("TIME_ORIGIN"))
                    m.timeOrigin = integer(attr("TIME_ORIGIN"), "TIME_ORIGIN") / 1000.0;
                m_set.media.append(m);
                m_reader.skipCurrentElement();
            } else if (name == QLatin1String("PROPERTY")) {
                const QString key = attr("NAME");
                m_properties.append({key, m_reader.readElementText()});
            } else {
                keepFragment();
            }
        }
        checkError();
    }

    qint64 integer(const QString &text, const char *what)
    {
        bool ok = false;
        const qint64 v = text.trimmed().toLongLong(&ok);
        if (!ok)
            fail(Text::tr("%1 must be a whole number, not '%2'").arg(QLatin1String(what), text));
        return v;
    }

    void readTimeOrder()
    {
        while (m_reader.readNextStartElement()) {
            if (m_reader.name() != QLatin1String("TIME_SLOT")) {
                fail(Text::tr("TIME_ORDER holds TIME_SLOT elements only, not %1").arg(m_reader.name()));
            }
            const QString id = required("TIME_SLOT_ID");
            if (m_slotIndex.contains(id))
                fail(Text::tr("time slot %1 is defined twice").arg(id));
            std::optional<qint64> value;
            if (hasAttr("TIME_VALUE")) {
                value = integer(attr("TIME_VALUE"), "TIME_VALUE");
                // Times size the frame grids of agreement and windows: bounded here, 7 days.
                constexpr double kMaxSeconds = 7 * 24 * 3600;
                if (*value < 0 || double(*value) * m_unit > kMaxSeconds)
                    fail(Text::tr("TIME_VALUE %1 is outside 0 to %2 time units (7 days)")
                             .arg(*value)
                             .arg(qint64(kMaxSeconds / m_unit)));
            }
            m_slotIndex.insert(id, int(m_slots.size()));
            m_slots.push_back(value);
            m_reader.skipCurrentElement();
        }
        checkError();
    }

    void readTier()
    {
        RawTier t;
        t.line = m_reader.lineNumber();
        t.column = m_reader.columnNumber();
        t.id = required("TIER_ID");
        t.type = required("LINGUISTIC_TYPE_REF");
        m_reader.forEachAttribute([&](const QString &n, const QString &value) {
            if (n == QLatin1String("PARTICIPANT"))
                t.participant = value;
            else if (n == QLatin1String("ANNOTATOR"))
                t.annotator = value;
            else if (n == QLatin1String("PARENT_REF"))
                t.parent = value;
            else if (n != QLatin1String("TIER_ID") && n != QLatin1String("LINGUISTIC_TYPE_REF"))
                t.extra.insert(n, value);
        });
        while (m_reader.readNextStartElement()) {
            if (m_reader.name() != QLatin1String("ANNOTATION"))
                fail(Text::tr("TIER holds ANNOTATION elements only, not %1").arg(m_reader.name()));
            while (m_reader.readNextStartElement())
                t.annotations.push_back(readAnnotation());
        }
        checkError();
        m_tiers.push_back(std::move(t));
    }

    RawAnnotation readAnnotation()
    {
        RawAnnotation a;
        a.line = m_reader.lineNumber();
        a.column = m_reader.columnNumber();
        const auto name = m_reader.name();
        a.id = required("ANNOTATION_ID");
        if (name == QLatin1String("ALIGNABLE_ANNOTATION")) {
            a.slot1 = required("TIME_SLOT_REF1");
            a.slot2 = required("TIME_SLOT_REF2");
        } else if (name == QLatin1String("REF_ANNOTATION")) {
            a.alignable = false;
            a.ref = required("ANNOTATION_REF");
            a.previous = attr("PREVIOUS_ANNOTATION");
        } else {
            fail(Text::tr("expected ALIGNABLE_ANNOTATION or REF_ANNOTATION, found %1").arg(name));
        }
        for (const char *dropped : {"EXT_REF", "LANG_REF", "SVG_REF"})
            if (hasAttr(dropped))
                note(Text::tr("The %1 attribute of single annotations is not kept.").arg(QLatin1String(dropped)));
        while (m_reader.readNextStartElement()) {
            if (m_reader.name() == QLatin1String("ANNOTATION_VALUE"))
                a.value = m_reader.readElementText();
            else
                m_reader.skipCurrentElement();
        }
        checkError();
        return a;
    }

    void readLinguisticType()
    {
        LinguisticType lt;
        lt.id = required("LINGUISTIC_TYPE_ID");
        m_reader.forEachAttribute([&](const QString &n, const QString &value) {
            if (n == QLatin1String("TIME_ALIGNABLE"))
                lt.timeAlignable = value != QLatin1String("false");
            else if (n == QLatin1String("CONSTRAINTS"))
                lt.constraint = value;
            else if (n == QLatin1String("CONTROLLED_VOCABULARY_REF"))
                lt.vocabulary = value;
            else if (n != QLatin1String("LINGUISTIC_TYPE_ID"))
                lt.extraAttributes.insert(n, value);
        });
        m_reader.skipCurrentElement();
        checkError();
        m_types.append(lt);
    }

    // Keeps the values in the vocabulary's first language (ELAN's CVE_VALUE, EAF 2.8+) and
    // reports the others; reads the older CV_ENTRY too.
    void readVocabulary()
    {
        ControlledVocabulary cv;
        cv.id = required("CV_ID");
        cv.description = attr("DESCRIPTION");
        if (hasAttr("EXT_REF"))
            note(Text::tr("The EXT_REF of controlled vocabularies is not kept."));
        bool languageSet = false;
        auto sameLanguage = [&](const QString &lang) {
            if (!languageSet) {
                if (!lang.isEmpty())
                    cv.language = lang;
                languageSet = true;
                return true;
            }
            if (lang.isEmpty() || lang == cv.language)
                return true;
            note(Text::tr("Vocabulary %1 has values in several languages; only %2 is kept.").arg(cv.id, cv.language));
            return false;
        };
        while (m_reader.readNextStartElement()) {
            const auto name = m_reader.name();
            if (name == QLatin1String("DESCRIPTION")) {
                const QString lang = attr("LANG_REF");
                const QString text = m_reader.readElementText();
                if (sameLanguage(lang))
                    cv.description = text;
            } else if (name == QLatin1String("CV_ENTRY_ML")) {
                VocabularyEntry e;
                e.id = required("CVE_ID");
                while (m_reader.readNextStartElement()) {
                    if (m_reader.name() != QLatin1String("CVE_VALUE")) {
                        m_reader.skipCurrentElement();
                        continue;
                    }
                    const QString lang = attr("LANG_REF");
                    const QString description = attr("DESCRIPTION");
                    const QString text = m_reader.readElementText();
                    if (sameLanguage(lang) && e.label.isEmpty()) {
                        e.label = text;
                        e.description = description;
                    }
                }
                cv.entries.append(e);
            } else if (name == QLatin1String("CV_ENTRY")) {
                VocabularyEntry e;
                e.description = attr("DESCRIPTION");
                e.id = attr("CVE_ID");
                e.label = m_reader.readElementText();
                if (e.id.isEmpty())
                    e.id = e.label;
                cv.entries.append(e);
            } else {
                m_reader.skipCurrentElement();
            }
        }
        checkError();
        m_set.vocabularies.append(cv);
    }

    // Times of the time slots in seconds; unvalued slots spread evenly between the valued
    // slots before and after them in TIME_ORDER.
    std::vector<double> slotTimes()
    {
        const int n = int(m_slots.size());
        std::vector<double> t(size_t(n), 0.0);
        int unvalued = 0;
        for (int i = 0; i < n; ++i) {
            if (m_slots[size_t(i)]) {
                t[size_t(i)] = double(*m_slots[size_t(i)]) * m_unit;
                continue;
            }
            ++unvalued;
            int p = i - 1, q = i + 1;
            while (p >= 0 && !m_slots[size_t(p)])
                --p;
            while (q < n && !m_slots[size_t(q)])
                ++q;
            const double tp = p >= 0 ? double(*m_slots[size_t(p)]) * m_unit : 0.0;
            if (q >= n)
                t[size_t(i)] = tp;
            else {
                const double tq = double(*m_slots[size_t(q)]) * m_unit;
                t[size_t(i)] = p < 0 ? tq : tp + (tq - tp) * double(i - p) / double(q - p);
            }
        }
        if (unvalued > 0)
            note(Text::tr("%1 time slots had no time value; they were placed evenly between their aligned "
                    "neighbours and are written back aligned.").arg(unvalued));
        return t;
    }

    // An annotation found by its ANNOTATION_ID.
    struct Where {
        RawAnnotation *a = nullptr;
        int position = 0, count = 1;  // place among the symbolic siblings of one parent
        enum { Open, InProgress, Done } state = Open;
    };
    using WhereById = QHash<QString, Where>;

    // The span of every annotation, symbolic ones from their parents.
    void annotationSpans(const std::vector<double> &slotTime)
    {
        WhereById where;
        for (RawTier &t : m_tiers) {
            QHash<QString, std::vector<const RawAnnotation *>> children;  // by ANNOTATION_REF
            for (RawAnnotation &a : t.annotations) {
                const qsizetype before = where.size();
                Where &w = where[a.id];  // one lookup finds repeats and inserts
                if (where.size() == before)
                    fail(Text::tr("annotation id %1 is used twice").arg(a.id), a.line, a.column);
                w.a = &a;
                if (!a.alignable)
                    children[a.ref].push_back(&a);
            }
            // Order each parent's children by their PREVIOUS_ANNOTATION chain.
            for (auto &list : children) {
                std::vector<const RawAnnotation *> ordered;
                QString previous;
                while (ordered.size() < list.size()) {
                    const auto next = std::find_if(list.begin(), list.end(), [&](const RawAnnotation *c) {
                        return c->previous == previous ||
                               (previous.isEmpty() && std::none_of(list.begin(), list.end(), [&](const RawAnnotation *o) {
                                    return o->id == c->previous;
                                }));
                    });
                    if (next == list.end() || std::find(ordered.begin(), ordered.end(), *next) != ordered.end())
                        fail(Text::tr("the PREVIOUS_ANNOTATION chain of annotation %1 is broken").arg(list.front()->id),
                             list.front()->line, list.front()->column);
                    ordered.push_back(*next);
                    previous = (*next)->id;
                }
                for (size_t k = 0; k < ordered.size(); ++k) {
                    Where &w = where[ordered[k]->id];
                    w.position = int(k);
                    w.count = int(ordered.size());
                }
            }
        }
        for (Where &w : where)
            spanOf(w, where, slotTime);
    }

    Span spanOf(Where &w, WhereById &where, const std::vector<double> &slotTime)
    {
        RawAnnotation &a = *w.a;
        if (w.state == Where::Done)
            return a.span;
        if (a.alignable) {
            a.span = {slotTime[slot(a, a.slot1)], slotTime[slot(a, a.slot2)]};
            if (a.span.end < a.span.start)
                fail(Text::tr("annotation %1 ends before it starts").arg(a.id), a.line, a.column);
        } else {
            const auto parent = where.find(a.ref);
            if (parent == where.end())
                fail(Text::tr("annotation %1 refers to an unknown annotation %2").arg(a.id, a.ref), a.line, a.column);
            if (w.state == Where::InProgress)
                fail(Text::tr("annotation %1 refers to itself through its parents").arg(a.id), a.line, a.column);
            w.state = Where::InProgress;
            const Span p = spanOf(*parent, where, slotTime);
            const double step = (p.end - p.start) / w.count;
            a.span = {p.start + step * w.position, p.start + step * (w.position + 1)};
        }
        w.state = Where::Done;
        return a.span;
    }

    // The index in TIME_ORDER of a time slot annotation a refers to.
    size_t slot(const RawAnnotation &a, const QString &id) const
    {
        const auto it = m_slotIndex.constFind(id);
        if (it == m_slotIndex.constEnd())
            fail(Text::tr("annotation %1 refers to an unknown time slot %2").arg(a.id, id), a.line, a.column);
        return size_t(*it);
    }

    const LinguisticType *type(const QString &id) const
    {
        for (const LinguisticType &lt : m_types)
            if (lt.id == id)
                return &lt;
        return nullptr;
    }

    std::optional<eaf::Field> fieldOf(const RawTier &t) const
    {
        if (t.parent.isEmpty())
            return std::nullopt;
        for (eaf::Field f : eaf::kFields)
            if (t.type == eaf::fieldType(f))
                return f;
        return std::nullopt;
    }

    // The studio's HEADER properties applied; the others kept for the next export.
    void applyProperties(QHash<QString, TierKind> &kinds)
    {
        for (const auto &[name, value] : m_properties) {
            if (name == eaf::kLastIdProperty)
                continue;
            if (name.startsWith(eaf::kTierKindProperty)) {
                if (const auto k = tierKindFromId(value))
                    kinds.insert(name.mid(eaf::kTierKindProperty.size()), *k);
                continue;
            }
            bool used = false;
            for (ControlledVocabulary &cv : m_set.vocabularies)
                for (VocabularyEntry &e : cv.entries) {
                    const QString key = cv.id + QLatin1Char(':') + e.id;
                    if (name == eaf::kColourProperty + key) {
                        e.colour = value;
                        used = true;
                    } else if (name == eaf::kShortcutProperty + key && value.size() == 1) {
                        e.shortcut = value.at(0);
                        used = true;
                    }
                }
            if (!used)
                m_set.eaf.properties.append({name, value});
        }
    }

    AnnotationSet resolve()
    {
        const std::vector<double> slotTime = slotTimes();
        annotationSpans(slotTime);
        QHash<QString, TierKind> kinds;
        applyProperties(kinds);

        // The studio's own child tiers fold into their parents' annotations.
        QHash<QString, Annotation> fields;  // by the parent annotation's id
        for (const RawTier &t : m_tiers) {
            const auto f = fieldOf(t);
            if (!f)
                continue;
            for (const RawAnnotation &a : t.annotations) {
                Annotation &target = fields[a.alignable ? a.id : a.ref];
                switch (*f) {
                case eaf::Field::Text: target.text = a.value; break;
                case eaf::Field::Intensity: target.intensity = a.value.isEmpty() ? QChar() : a.value.at(0); break;
                case eaf::Field::Value:
                case eaf::Field::Apex: {
                    bool ok = false;
                    const double v = a.value.trimmed().toDouble(&ok);
                    if (!ok)
                        fail(Text::tr("annotation %1 on tier %2 must hold a number, not '%3'").arg(a.id, t.id, a.value),
                             a.line, a.column);
                    (*f == eaf::Field::Value ? target.value : target.apex) = v;
                    break;
                }
                }
            }
        }

        for (const LinguisticType &lt : m_types)
            if (!lt.id.startsWith(QLatin1String("aubs-")))
                m_set.eaf.linguisticTypes.append(lt);
        for (const RawTier &raw : m_tiers) {
            if (fieldOf(raw))
                continue;
            const LinguisticType *lt = type(raw.type);
            if (!lt)
                fail(Text::tr("tier %1 refers to an unknown linguistic type %2").arg(raw.id, raw.type), raw.line, raw.column);
            if (!lt->vocabulary.isEmpty() && !m_set.vocabulary(lt->vocabulary))
                fail(Text::tr("linguistic type %1 refers to an unknown vocabulary %2").arg(lt->id, lt->vocabulary));
            Tier t(raw.id, kinds.value(raw.id, TierKind::Interval));
            t.vocabulary = lt->vocabulary;
            t.participant = raw.participant;
            t.annotator = raw.annotator;
            t.parent = raw.parent;
            t.linguisticType = raw.type;
            t.extraAttributes = raw.extra;
            std::vector<Annotation> list;
            list.reserve(raw.annotations.size());
            for (const RawAnnotation &ra : raw.annotations) {
                Annotation a = fields.value(ra.id);
                const Span &s = ra.span;
                a.start = s.start;
                a.end = t.kind == TierKind::Point ? s.start : s.end;
                a.label = ra.value;
                list.push_back(std::move(a));
            }
            t.assign(std::move(list));
            if (m_set.tier(t.name))
                fail(Text::tr("tier id %1 is used twice").arg(t.name), raw.line, raw.column);
            m_set.addTier(std::move(t));
        }
        return m_set;
    }

    Reader m_reader;
    QString m_path;
    QStringList *m_notes;
    double m_unit = 0.001;  // seconds per time unit
    AnnotationSet m_set;
    std::vector<std::optional<qint64>> m_slots;  // in TIME_ORDER order
    QHash<QString, int> m_slotIndex;
    std::vector<RawTier> m_tiers;
    QList<LinguisticType> m_types;
    QList<std::pair<QString, QString>> m_properties;
};

}  // namespace

AnnotationSet parseEaf(const QByteArray &xml, const QString &pathForErrors, QStringList *notes)
{
    // QXmlStreamReader's per-character tokeniser was 80% of a read (20 MB/s); EafScanner reads
    // the flat XML ELAN and the studio write and gives up on anything else, including every
    // error. The document is then read again by QXmlStreamReader, whose errors name their line
    // and column; the notes of the abandoned read are dropped.
    const qsizetype noted = notes ? notes->size() : 0;
    try {
        return EafParser<EafScanner>(xml, pathForErrors, notes).parse();
    } catch (const EafScanner::Unsupported &) {
    } catch (const FileError &) {
    }
    if (notes)
        notes->erase(notes->begin() + noted, notes->end());
    return EafParser<StreamReader>(xml, pathForErrors, notes).parse();
}

AnnotationSet readEaf(const QString &path, QStringList *notes)
{
    // An ELAN file of a long corpus is tens of MB; refusing beyond 1 GiB (and beyond the memory
    // available) before reading keeps a damaged or hostile file from exhausting memory.
    return parseEaf(readFileBytes(path, qint64(1) << 30), path, notes);
}

}  // namespace aubs::annotation
