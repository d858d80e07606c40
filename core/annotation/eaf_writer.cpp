// Writing ELAN .eaf files, EAF 3.0 (see eaf.h for how the studio's fields are carried).

#include "core/annotation/eaf.h"
#include "core/annotation/eaf_conventions.h"
#include "core/io/atomic_write.h"
#include "core/io/file_error.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QHash>
#include <QLocale>
#include <QXmlStreamReader>
#include <QXmlStreamWriter>
#include <algorithm>
#include <cmath>

namespace aubs::annotation {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::annotation::Eaf)
};

QString shortest(double v)
{
    return QString::number(v, 'g', QLocale::FloatingPointShortest);
}

// One annotation as it will be written.
struct OutAnnotation {
    QString id;
    qint64 startMs = 0, endMs = 0;  // alignable
    QString ref, previous;          // symbolic
    QString value;
    QString cveRef;
};

struct OutTier {
    QString name, type, participant, annotator, parent;
    QMap<QString, QString> extra;
    bool symbolic = false;
    std::vector<OutAnnotation> annotations;
};

class EafWriter {
public:
    EafWriter(const AnnotationSet &set, QStringList *notes) : m_set(set), m_notes(notes) {}

    QByteArray write()
    {
        planTiers();
        QByteArray out;
        QXmlStreamWriter w(&out);
        w.setAutoFormatting(true);
        w.setAutoFormattingIndent(4);
        w.writeStartDocument();
        w.writeStartElement(QStringLiteral("ANNOTATION_DOCUMENT"));
        w.writeAttribute(QStringLiteral("AUTHOR"), m_set.eaf.author);
        w.writeAttribute(QStringLiteral("DATE"), m_set.eaf.date.isEmpty()
                                                      ? QDateTime::currentDateTime().toOffsetFromUtc(
                                                            QDateTime::currentDateTime().offsetFromUtc()).toString(Qt::ISODate)
                                                      : m_set.eaf.date);
        w.writeAttribute(QStringLiteral("FORMAT"), QStringLiteral("3.0"));
        w.writeAttribute(QStringLiteral("VERSION"), QStringLiteral("3.0"));
        w.writeNamespace(QStringLiteral("http://www.w3.org/2001/XMLSchema-instance"), QStringLiteral("xsi"));
        w.writeAttribute(QStringLiteral("xsi:noNamespaceSchemaLocation"),
                         QStringLiteral("http://www.mpi.nl/tools/elan/EAFv3.0.xsd"));
        writeFragments(w, "LICENSE");
        writeHeader(w);
        writeTimeOrder(w);
        for (const OutTier &t : m_tiers)
            writeTier(w, t);
        writeLinguisticTypes(w);
        writeFragments(w, "LOCALE");
        writeLanguages(w);
        writeConstraints(w);
        for (const ControlledVocabulary &cv : m_set.vocabularies)
            writeVocabulary(w, cv);
        for (const char *name : {"LEXICON_REF", "REF_LINK_SET", "EXTERNAL_REF"})
            writeFragments(w, name);
        for (auto it = m_set.eaf.fragments.begin(); it != m_set.eaf.fragments.end(); ++it)
            if (!kPlaced.contains(it.key()))
                for (const QString &xml : it.value())
                    writeFragment(w, xml);
        w.writeEndElement();
        w.writeEndDocument();
        return out;
    }

private:
    inline static const QStringList kPlaced = {
        QStringLiteral("LICENSE"),  QStringLiteral("LINKED_FILE_DESCRIPTOR"), QStringLiteral("LOCALE"),
        QStringLiteral("LANGUAGE"), QStringLiteral("LEXICON_REF"),            QStringLiteral("REF_LINK_SET"),
        QStringLiteral("EXTERNAL_REF")};

    void note(const QString &text)
    {
        if (m_notes && !m_notes->contains(text))
            m_notes->append(text);
    }

    qint64 ms(double seconds)
    {
        const double exact = seconds * 1000.0;
        const qint64 rounded = std::llround(exact);
        if (std::fabs(exact - double(rounded)) > 1e-6)
            note(Text::tr("EAF stores whole milliseconds: finer times were rounded."));
        return rounded;
    }

    QString nextId() { return QStringLiteral("a%1").arg(++m_lastId); }

    // The linguistic type a tier is written with: its own when the file had it and it still
    // fits the tier's vocabulary, otherwise one made for it.
    QString typeFor(const Tier &t)
    {
        // A reference to a vocabulary the set does not hold would make a file ELAN (and our
        // reader) refuses: the tier is written unbound instead, and the note says so.
        QString vocabulary = t.vocabulary;
        if (!vocabulary.isEmpty() && !m_set.vocabularyOf(t)) {
            note(Text::tr("tier '%1' is bound to vocabulary '%2', which the annotations do not hold: written without it")
                     .arg(t.name, vocabulary));
            vocabulary.clear();
        }
        for (const LinguisticType &lt : m_set.eaf.linguisticTypes)
            if (lt.id == t.linguisticType && lt.vocabulary == vocabulary)
                return lt.id;
        LinguisticType lt;
        lt.id = vocabulary.isEmpty() ? QStringLiteral("default-lt") : QStringLiteral("aubs-cv-") + vocabulary;
        lt.vocabulary = vocabulary;
        const auto same = [&](const LinguisticType &o) { return o.id == lt.id; };
        const bool taken = std::any_of(m_set.eaf.linguisticTypes.begin(), m_set.eaf.linguisticTypes.end(), same);
        if (!taken && std::none_of(m_extraTypes.begin(), m_extraTypes.end(), same))
            m_extraTypes.append(lt);
        return lt.id;
    }

    const LinguisticType *preservedType(const QString &id) const
    {
        for (const LinguisticType &lt : m_set.eaf.linguisticTypes)
            if (lt.id == id)
                return &lt;
        return nullptr;
    }

    QString uniqueTierName(const QString &wanted) const
    {
        QString name = wanted;
        for (int i = 2; m_set.tier(name); ++i)
            name = wanted + QString::number(i);
        return name;
    }

    void planTiers()
    {
        // Ids first, for every tier, so symbolic annotations can refer to any parent.
        QHash<const Tier *, std::vector<QString>> ids;
        for (const Tier &t : m_set.tiers) {
            std::vector<QString> &list = ids[&t];
            for (int i = 0; i < t.size(); ++i)
                list.push_back(nextId());
        }
        for (const Tier &t : m_set.tiers) {
            OutTier out;
            out.name = t.name;
            out.type = typeFor(t);
            out.participant = t.participant;
            out.annotator = t.annotator;
            out.parent = t.parent;
            out.extra = t.extraAttributes;
            const LinguisticType *lt = preservedType(out.type);
            const Tier *parent = m_set.tier(t.parent);
            out.symbolic = lt && !lt->timeAlignable && parent;
            const ControlledVocabulary *cv = m_set.vocabularyOf(t);
            QHash<QString, QString> lastChild;  // parent annotation id -> its last symbolic child
            for (int i = 0; i < t.size(); ++i) {
                const Annotation &a = t.annotations()[size_t(i)];
                OutAnnotation o;
                o.id = ids[&t][size_t(i)];
                o.value = a.label;
                if (const VocabularyEntry *e = cv ? cv->entryByLabel(a.label) : nullptr)
                    o.cveRef = e->id;
                if (out.symbolic) {
                    const double mid = 0.5 * (a.start + a.end);
                    const std::vector<int> hits = parent->overlapping(mid, std::nextafter(mid, 1e300));
                    if (hits.empty()) {
                        note(Text::tr("Annotations of symbolic tier %1 outside any annotation of %2 were left out.")
                                 .arg(t.name, t.parent));
                        continue;
                    }
                    o.ref = ids[parent][size_t(hits.front())];
                    if (lt->constraint == QLatin1String("Symbolic_Subdivision"))
                        o.previous = lastChild.value(o.ref);
                    lastChild.insert(o.ref, o.id);
                } else {
                    o.startMs = ms(a.start);
                    o.endMs = t.kind == TierKind::Point ? o.startMs + qint64(eaf::kPointDuration * 1000) : ms(a.end);
                }
                out.annotations.push_back(o);
            }
            m_tiers.push_back(std::move(out));
            planFieldTiers(t, ids[&t]);
        }
    }

    // The "@text", "@value", ... child tiers of one tier, for the fields its annotations use.
    void planFieldTiers(const Tier &t, const std::vector<QString> &ids)
    {
        for (eaf::Field f : eaf::kFields) {
            OutTier out;
            out.name = uniqueTierName(t.name + eaf::fieldSuffix(f));
            out.type = eaf::fieldType(f);
            out.parent = t.name;
            out.participant = t.participant;
            out.annotator = t.annotator;
            out.symbolic = true;
            for (int i = 0; i < t.size(); ++i) {
                const Annotation &a = t.annotations()[size_t(i)];
                QString value;
                switch (f) {
                case eaf::Field::Text: value = a.text; break;
                case eaf::Field::Value: value = a.value ? shortest(*a.value) : QString(); break;
                case eaf::Field::Intensity: value = a.intensity.isNull() ? QString() : QString(a.intensity); break;
                case eaf::Field::Apex: value = a.apex ? shortest(*a.apex) : QString(); break;
                }
                if (value.isEmpty())
                    continue;
                OutAnnotation o;
                o.id = nextId();
                o.ref = ids[size_t(i)];
                o.value = value;
                out.annotations.push_back(o);
            }
            if (out.annotations.empty())
                continue;
            if (!m_fieldTypes.contains(f))
                m_fieldTypes.append(f);
            m_tiers.push_back(std::move(out));
        }
    }

    void writeFragment(QXmlStreamWriter &w, const QString &xml)
    {
        QXmlStreamReader r(xml);
        while (!r.atEnd()) {
            r.readNext();
            if (r.isStartDocument() || r.isEndDocument() || (r.isCharacters() && r.isWhitespace()))
                continue;
            w.writeCurrentToken(r);
        }
    }

    void writeFragments(QXmlStreamWriter &w, const char *name)
    {
        for (const QString &xml : m_set.eaf.fragments.value(QLatin1String(name)))
            writeFragment(w, xml);
    }

    void writeProperty(QXmlStreamWriter &w, const QString &name, const QString &value)
    {
        w.writeStartElement(QStringLiteral("PROPERTY"));
        w.writeAttribute(QStringLiteral("NAME"), name);
        w.writeCharacters(value);
        w.writeEndElement();
    }

    void writeHeader(QXmlStreamWriter &w)
    {
        w.writeStartElement(QStringLiteral("HEADER"));
        w.writeAttribute(QStringLiteral("MEDIA_FILE"), QString());
        w.writeAttribute(QStringLiteral("TIME_UNITS"), QStringLiteral("milliseconds"));
        for (const MediaDescriptor &m : m_set.media) {
            w.writeStartElement(QStringLiteral("MEDIA_DESCRIPTOR"));
            w.writeAttribute(QStringLiteral("MEDIA_URL"), m.url);
            w.writeAttribute(QStringLiteral("MIME_TYPE"), m.mimeType);
            if (!m.relativeUrl.isEmpty())
                w.writeAttribute(QStringLiteral("RELATIVE_MEDIA_URL"), m.relativeUrl);
            if (m.timeOrigin != 0.0)
                w.writeAttribute(QStringLiteral("TIME_ORIGIN"), QString::number(ms(m.timeOrigin)));
            if (!m.extractedFrom.isEmpty())
                w.writeAttribute(QStringLiteral("EXTRACTED_FROM"), m.extractedFrom);
            w.writeEndElement();
        }
        writeFragments(w, "LINKED_FILE_DESCRIPTOR");
        for (const auto &[name, value] : m_set.eaf.properties)
            writeProperty(w, name, value);
        for (const Tier &t : m_set.tiers)
            if (t.kind != TierKind::Interval)
                writeProperty(w, eaf::kTierKindProperty + t.name, tierKindId(t.kind));
        for (const ControlledVocabulary &cv : m_set.vocabularies)
            for (const VocabularyEntry &e : cv.entries) {
                const QString key = cv.id + QLatin1Char(':') + e.id;
                if (!e.colour.isEmpty())
                    writeProperty(w, eaf::kColourProperty + key, e.colour);
                if (!e.shortcut.isNull())
                    writeProperty(w, eaf::kShortcutProperty + key, QString(e.shortcut));
            }
        writeProperty(w, eaf::kLastIdProperty, QString::number(m_lastId));
        w.writeEndElement();
    }

    void writeTimeOrder(QXmlStreamWriter &w)
    {
        // Slots in time order, two per alignable annotation (ELAN shares slots between tiers;
        // the studio does not, which ELAN reads the same way).
        struct Slot {
            qint64 ms;
            OutAnnotation *a;
            bool end;
        };
        std::vector<Slot> timeSlots;
        for (OutTier &t : m_tiers)
            if (!t.symbolic)
                for (OutAnnotation &a : t.annotations) {
                    timeSlots.push_back({a.startMs, &a, false});
                    timeSlots.push_back({a.endMs, &a, true});
                }
        std::stable_sort(timeSlots.begin(), timeSlots.end(), [](const Slot &x, const Slot &y) { return x.ms < y.ms; });
        w.writeStartElement(QStringLiteral("TIME_ORDER"));
        for (size_t i = 0; i < timeSlots.size(); ++i) {
            const QString id = QStringLiteral("ts%1").arg(i + 1);
            (timeSlots[i].end ? m_slot2 : m_slot1).insert(timeSlots[i].a, id);
            w.writeEmptyElement(QStringLiteral("TIME_SLOT"));
            w.writeAttribute(QStringLiteral("TIME_SLOT_ID"), id);
            w.writeAttribute(QStringLiteral("TIME_VALUE"), QString::number(timeSlots[i].ms));
        }
        w.writeEndElement();
    }

    void writeTier(QXmlStreamWriter &w, const OutTier &t)
    {
        w.writeStartElement(QStringLiteral("TIER"));
        w.writeAttribute(QStringLiteral("LINGUISTIC_TYPE_REF"), t.type);
        if (!t.parent.isEmpty())
            w.writeAttribute(QStringLiteral("PARENT_REF"), t.parent);
        if (!t.participant.isEmpty())
            w.writeAttribute(QStringLiteral("PARTICIPANT"), t.participant);
        if (!t.annotator.isEmpty())
            w.writeAttribute(QStringLiteral("ANNOTATOR"), t.annotator);
        for (auto it = t.extra.begin(); it != t.extra.end(); ++it)
            w.writeAttribute(it.key(), it.value());
        w.writeAttribute(QStringLiteral("TIER_ID"), t.name);
        for (const OutAnnotation &a : t.annotations) {
            w.writeStartElement(QStringLiteral("ANNOTATION"));
            if (t.symbolic) {
                w.writeStartElement(QStringLiteral("REF_ANNOTATION"));
                w.writeAttribute(QStringLiteral("ANNOTATION_ID"), a.id);
                w.writeAttribute(QStringLiteral("ANNOTATION_REF"), a.ref);
                if (!a.previous.isEmpty())
                    w.writeAttribute(QStringLiteral("PREVIOUS_ANNOTATION"), a.previous);
            } else {
                w.writeStartElement(QStringLiteral("ALIGNABLE_ANNOTATION"));
                w.writeAttribute(QStringLiteral("ANNOTATION_ID"), a.id);
                w.writeAttribute(QStringLiteral("TIME_SLOT_REF1"), m_slot1.value(&a));
                w.writeAttribute(QStringLiteral("TIME_SLOT_REF2"), m_slot2.value(&a));
            }
            if (!a.cveRef.isEmpty())
                w.writeAttribute(QStringLiteral("CVE_REF"), a.cveRef);
            w.writeTextElement(QStringLiteral("ANNOTATION_VALUE"), a.value);
            w.writeEndElement();
            w.writeEndElement();
        }
        w.writeEndElement();
    }

    void writeLinguisticType(QXmlStreamWriter &w, const LinguisticType &lt)
    {
        w.writeEmptyElement(QStringLiteral("LINGUISTIC_TYPE"));
        w.writeAttribute(QStringLiteral("LINGUISTIC_TYPE_ID"), lt.id);
        w.writeAttribute(QStringLiteral("TIME_ALIGNABLE"), lt.timeAlignable ? QStringLiteral("true") : QStringLiteral("false"));
        if (!lt.constraint.isEmpty())
            w.writeAttribute(QStringLiteral("CONSTRAINTS"), lt.constraint);
        if (!lt.vocabulary.isEmpty())
            w.writeAttribute(QStringLiteral("CONTROLLED_VOCABULARY_REF"), lt.vocabulary);
        for (auto it = lt.extraAttributes.begin(); it != lt.extraAttributes.end(); ++it)
            w.writeAttribute(it.key(), it.value());
    }

    void writeLinguisticTypes(QXmlStreamWriter &w)
    {
        for (const LinguisticType &lt : m_set.eaf.linguisticTypes)
            writeLinguisticType(w, lt);
        for (const LinguisticType &lt : m_extraTypes)
            writeLinguisticType(w, lt);
        for (eaf::Field f : m_fieldTypes) {
            LinguisticType lt;
            lt.id = eaf::fieldType(f);
            lt.timeAlignable = false;
            lt.constraint = QStringLiteral("Symbolic_Association");
            writeLinguisticType(w, lt);
        }
    }

    void writeLanguages(QXmlStreamWriter &w)
    {
        QStringList present;
        for (const QString &xml : m_set.eaf.fragments.value(QStringLiteral("LANGUAGE"))) {
            QXmlStreamReader r(xml);
            if (r.readNextStartElement())
                present.append(r.attributes().value(QLatin1String("LANG_ID")).toString());
            writeFragment(w, xml);
        }
        for (const ControlledVocabulary &cv : m_set.vocabularies) {
            if (present.contains(cv.language))
                continue;
            present.append(cv.language);
            w.writeEmptyElement(QStringLiteral("LANGUAGE"));
            if (cv.language == QLatin1String("eng")) {  // ELAN's own reference for English
                w.writeAttribute(QStringLiteral("LANG_DEF"), QStringLiteral("http://cdb.iso.org/lg/CDB-00130975-001"));
                w.writeAttribute(QStringLiteral("LANG_LABEL"), QStringLiteral("English (eng)"));
            }
            w.writeAttribute(QStringLiteral("LANG_ID"), cv.language);
        }
    }

    void writeConstraints(QXmlStreamWriter &w)
    {
        // The schema's four stereotypes with ELAN's descriptions.
        const std::pair<const char *, const char *> constraints[] = {
            {"Time_Subdivision", "Time subdivision of parent annotation's time interval, no time gaps allowed within this interval"},
            {"Symbolic_Subdivision", "Symbolic subdivision of a parent annotation. Annotations refering to the same parent are ordered"},
            {"Symbolic_Association", "1-1 association with a parent annotation"},
            {"Included_In", "Time alignable annotations within the parent annotation's time interval, gaps are allowed"}};
        for (const auto &[stereotype, description] : constraints) {
            w.writeEmptyElement(QStringLiteral("CONSTRAINT"));
            w.writeAttribute(QStringLiteral("DESCRIPTION"), QLatin1String(description));
            w.writeAttribute(QStringLiteral("STEREOTYPE"), QLatin1String(stereotype));
        }
    }

    void writeVocabulary(QXmlStreamWriter &w, const ControlledVocabulary &cv)
    {
        w.writeStartElement(QStringLiteral("CONTROLLED_VOCABULARY"));
        w.writeAttribute(QStringLiteral("CV_ID"), cv.id);
        w.writeStartElement(QStringLiteral("DESCRIPTION"));
        w.writeAttribute(QStringLiteral("LANG_REF"), cv.language);
        w.writeCharacters(cv.description);
        w.writeEndElement();
        for (const VocabularyEntry &e : cv.entries) {
            w.writeStartElement(QStringLiteral("CV_ENTRY_ML"));
            w.writeAttribute(QStringLiteral("CVE_ID"), e.id);
            w.writeStartElement(QStringLiteral("CVE_VALUE"));
            w.writeAttribute(QStringLiteral("DESCRIPTION"), e.description);
            w.writeAttribute(QStringLiteral("LANG_REF"), cv.language);
            w.writeCharacters(e.label);
            w.writeEndElement();
            w.writeEndElement();
        }
        w.writeEndElement();
    }

    const AnnotationSet &m_set;
    QStringList *m_notes;
    std::vector<OutTier> m_tiers;
    QList<LinguisticType> m_extraTypes;
    QList<eaf::Field> m_fieldTypes;
    QHash<const OutAnnotation *, QString> m_slot1, m_slot2;
    int m_lastId = 0;
};

}  // namespace

QByteArray eafBytes(const AnnotationSet &set, QStringList *notes)
{
    return EafWriter(set, notes).write();
}

void writeEaf(const AnnotationSet &set, const QString &path, QStringList *notes)
{
    const QByteArray bytes = eafBytes(set, notes);
    writeFileAtomically(path, bytes);
}

}  // namespace aubs::annotation
