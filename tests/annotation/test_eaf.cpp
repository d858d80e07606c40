// ELAN .eaf exchange: files written by hand to ELAN's EAF 3.0 schema are read field by field,
// ELAN's structures survive a read-write-read, the studio's own fields survive a
// write-read, and bad files give a FileError with line and column.

#include "core/annotation/eaf.h"
#include "core/annotation/facs.h"
#include "core/io/file_error.h"
#include "test_support.h"

#include <QTemporaryDir>
#include "annotation_test_support.h"

#include <QTest>
#include <QXmlStreamReader>

using namespace aubs::annotation;
using aubs::annotation::test::near;
using aubs::annotation::test::span;

namespace {

QStringList labelsOf(const Tier &t)
{
    QStringList out;
    for (const Annotation &a : t.annotations())
        out << a.label;
    return out;
}

// A set using every field the studio has, with times on whole milliseconds (what EAF stores).
AnnotationSet studioSet()
{
    AnnotationSet set;
    set.vocabularies.append(facs::vocabulary());
    ControlledVocabulary head;
    head.id = QStringLiteral("head");
    head.description = QStringLiteral("Head movements");
    head.entries = {{"n", "nod", "vertical", "#ff0000", QChar('n')}, {"s", "shake", "horizontal", {}, QChar('s')}};
    set.vocabularies.append(head);
    Tier coder = facs::tier(QStringLiteral("coder 1"));
    coder.annotator = QStringLiteral("MW");
    Annotation au = span(0.1, 0.734, QStringLiteral("AU12"));
    au.apex = 0.35;
    au.intensity = QChar('C');
    au.text = QStringLiteral("smile & <laugh>");
    coder.insert(au);
    coder.insert(span(0.5, 0.9, QStringLiteral("AU6")));
    set.addTier(coder);
    Tier gesture(QStringLiteral("gesture"));
    gesture.vocabulary = QStringLiteral("head");
    gesture.participant = QStringLiteral("B");
    Annotation nod = span(2, 3.001, QStringLiteral("nod"));
    nod.value = -1.25;
    gesture.insert(nod);
    set.addTier(gesture);
    Tier blinks(QStringLiteral("blinks"), TierKind::Point);
    blinks.insert(span(4.5, 4.5, QStringLiteral("blink")));
    set.addTier(blinks);
    set.media.append({"file:///x/take.mp4", "./take.mp4", "video/mp4", 1.5, {}});
    set.eaf.author = QStringLiteral("someone");
    set.eaf.date = QStringLiteral("2024-05-02T10:15:00+02:00");
    set.eaf.properties.append({QStringLiteral("URN"), QStringLiteral("urn:x")});
    return set;
}

}  // namespace

class TestEaf : public QObject {
    Q_OBJECT
private slots:
    void readsAnElanDocument()
    {
        QStringList notes;
        const AnnotationSet set = readEaf(aubs::test::dataPath(QStringLiteral("annotation/elan_session.eaf")), &notes);
        QCOMPARE(set.eaf.author, QStringLiteral("Test Coder"));
        QCOMPARE(set.media.size(), qsizetype(2));
        QCOMPARE(set.media[0].url, QStringLiteral("file:///data/takes/take1.mp4"));
        QCOMPARE(set.media[0].relativeUrl, QStringLiteral("./take1.mp4"));
        QCOMPARE(set.media[0].mimeType, QStringLiteral("video/mp4"));
        QCOMPARE(set.media[0].timeOrigin, 1.5);
        QCOMPARE(set.media[1].extractedFrom, QStringLiteral("file:///data/takes/take1.mp4"));

        QCOMPARE(set.tiers.size(), qsizetype(5));
        const Tier *speech = set.tier(QStringLiteral("speech-A"));
        QVERIFY(speech);
        QCOMPARE(speech->participant, QStringLiteral("A"));
        QCOMPARE(speech->annotator, QStringLiteral("coder1"));
        QCOMPARE(speech->extraAttributes.value(QStringLiteral("LANG_REF")), QStringLiteral("eng"));
        QCOMPARE(labelsOf(*speech), QStringList({"hello there", "good morning"}));
        QCOMPARE(speech->annotations()[1].start, 1.5);
        QCOMPARE(speech->annotations()[1].end, 2.4);

        // Symbolic subdivision: the parent's span shared equally, in PREVIOUS_ANNOTATION order.
        const Tier *words = set.tier(QStringLiteral("words-A"));
        QCOMPARE(words->parent, QStringLiteral("speech-A"));
        QCOMPARE(labelsOf(*words), QStringList({"hello", "there"}));
        QCOMPARE(words->annotations()[0].end, 0.6);
        QCOMPARE(words->annotations()[1].start, 0.6);
        // Symbolic association: the parent's span.
        const Tier *translation = set.tier(QStringLiteral("translation-A"));
        QCOMPARE(translation->annotations()[0].start, 1.5);
        QCOMPARE(translation->annotations()[0].end, 2.4);
        // Time subdivision with two unaligned slots between 1500 and 2400 ms.
        const Tier *phases = set.tier(QStringLiteral("phases-A"));
        QCOMPARE(labelsOf(*phases), QStringList({"onset", "hold", "release"}));
        QVERIFY(qAbs(phases->annotations()[0].end - 1.8) < 1e-12);
        QVERIFY(qAbs(phases->annotations()[1].end - 2.1) < 1e-12);

        const Tier *gesture = set.tier(QStringLiteral("gesture-B"));
        QCOMPARE(gesture->vocabulary, QStringLiteral("head"));
        QCOMPARE(gesture->linguisticType, QStringLiteral("gesture"));
        const ControlledVocabulary *cv = set.vocabulary(QStringLiteral("head"));
        QVERIFY(cv);
        QCOMPARE(cv->description, QStringLiteral("Head movements"));
        QCOMPARE(cv->language, QStringLiteral("eng"));
        QCOMPARE(cv->entries.size(), qsizetype(3));
        QCOMPARE(cv->entries[0].id, QStringLiteral("cveid_nod"));
        QCOMPARE(cv->entries[0].label, QStringLiteral("nod"));
        QCOMPARE(cv->entries[0].description, QStringLiteral("vertical head movement"));

        // Kept for the next export.
        QCOMPARE(set.eaf.linguisticTypes.size(), qsizetype(5));
        QCOMPARE(set.eaf.properties.size(), qsizetype(1));  // URN; lastUsedAnnotationId is regenerated
        for (const char *kept : {"LICENSE", "LINKED_FILE_DESCRIPTOR", "LOCALE", "EXTERNAL_REF"})
            QCOMPARE(set.eaf.fragments.value(QLatin1String(kept)).size(), qsizetype(1));
        QCOMPARE(set.eaf.fragments.value(QStringLiteral("LANGUAGE")).size(), qsizetype(2));
        // Reported: the German CV values and the unaligned slots.
        QVERIFY(notes.filter(QStringLiteral("several languages")).size() == 1);
        QVERIFY(notes.filter(QStringLiteral("2 time slots")).size() == 1);
    }

    void elanStructuresSurviveAReadWriteRead()
    {
        const AnnotationSet first = readEaf(aubs::test::dataPath(QStringLiteral("annotation/elan_session.eaf")));
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("out.eaf"));
        writeEaf(first, path);
        QStringList notes;
        const AnnotationSet second = readEaf(path, &notes);
        QVERIFY(second == first);
        QVERIFY2(notes.isEmpty(), qPrintable(notes.join('\n')));  // nothing more was lost
        // The symbolic tiers were written as symbolic tiers, in ELAN's form.
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray xml = f.readAll();
        QVERIFY(xml.contains("PREVIOUS_ANNOTATION="));
        QVERIFY(xml.contains("<LICENSE LICENSE_URL=\"https://creativecommons.org/licenses/by/4.0/\">CC BY 4.0</LICENSE>"));
        QVERIFY(xml.contains("CVE_REF=\"cveid_nod\""));
    }

    void studioFieldsSurviveAWriteRead()
    {
        const AnnotationSet set = studioSet();
        QStringList notes;
        const QByteArray xml = eafBytes(set, &notes);
        QVERIFY2(notes.isEmpty(), qPrintable(notes.join('\n')));
        AnnotationSet back = parseEaf(xml, QStringLiteral("mem.eaf"), &notes);
        QVERIFY2(notes.isEmpty(), qPrintable(notes.join('\n')));
        // ELAN needs a LANGUAGE for every vocabulary language: the writer declared one.
        QCOMPARE(back.eaf.fragments.take(QStringLiteral("LANGUAGE")).size(), qsizetype(1));
        // Tiers got the linguistic types the writer made for them.
        for (const Tier &t : set.tiers)
            QVERIFY(!back.tier(t.name)->linguisticType.isEmpty());
        for (Tier &t : back.tiers)
            t.linguisticType.clear();
        back.eaf.linguisticTypes.clear();
        QVERIFY(back == set);
        // And the extra tiers ELAN shows carry the fields.
        QVERIFY(xml.contains("TIER_ID=\"coder 1@apex\""));
        QVERIFY(xml.contains("TIER_ID=\"coder 1@intensity\""));
        QVERIFY(xml.contains("TIER_ID=\"coder 1@text\""));
        QVERIFY(xml.contains("TIER_ID=\"gesture@value\""));
        QVERIFY(xml.contains("<PROPERTY NAME=\"aubs:tierKind:blinks\">point</PROPERTY>"));
    }

    void writesElementsInTheSchemasOrder()
    {
        const QByteArray xml = eafBytes(studioSet());
        QXmlStreamReader r(xml);
        QVERIFY(r.readNextStartElement());
        QCOMPARE(r.name(), QLatin1String("ANNOTATION_DOCUMENT"));
        QCOMPARE(r.attributes().value(QLatin1String("FORMAT")), QLatin1String("3.0"));
        const QStringList order = {"LICENSE", "HEADER", "TIME_ORDER", "TIER", "LINGUISTIC_TYPE", "LOCALE",
                                   "LANGUAGE", "CONSTRAINT", "CONTROLLED_VOCABULARY", "LEXICON_REF",
                                   "REF_LINK_SET", "EXTERNAL_REF"};
        int last = 0;
        qint64 lastSlot = -1;
        while (r.readNextStartElement()) {
            const int at = int(order.indexOf(r.name().toString()));
            QVERIFY2(at >= last, qPrintable(r.name().toString()));
            last = at;
            if (r.name() == QLatin1String("TIME_ORDER")) {
                while (r.readNextStartElement()) {
                    const qint64 v = r.attributes().value(QLatin1String("TIME_VALUE")).toLongLong();
                    QVERIFY(v >= lastSlot);  // slots in time order
                    lastSlot = v;
                    r.skipCurrentElement();
                }
            } else {
                r.skipCurrentElement();
            }
        }
        QVERIFY(!r.hasError());
        QCOMPARE(lastSlot, qint64(4501));  // the point at 4.5 s as a 1 ms interval
    }

    void readsTheOlderVocabularyForm()
    {
        const AnnotationSet set = readEaf(aubs::test::dataPath(QStringLiteral("annotation/elan_old_cv.eaf")));
        const ControlledVocabulary *cv = set.vocabulary(QStringLiteral("emotions"));
        QVERIFY(cv);
        QCOMPARE(cv->description, QStringLiteral("Basic emotions"));
        QCOMPARE(cv->entries.size(), qsizetype(2));
        QCOMPARE(cv->entries[1].label, QStringLiteral("sad"));
        QCOMPARE(cv->entries[1].description, QStringLiteral("frowning"));
        const Tier *t = set.tier(QStringLiteral("emotion"));
        QCOMPARE(t->vocabulary, QStringLiteral("emotions"));
        QCOMPARE(t->extraAttributes.value(QStringLiteral("DEFAULT_LOCALE")), QStringLiteral("en"));
        QCOMPARE(t->annotations()[0].start, 0.1);
    }

    void badFilesNameLineAndColumn_data()
    {
        QTest::addColumn<QByteArray>("xml");
        QTest::addColumn<int>("line");
        QTest::addColumn<QString>("message");
        const QByteArray head = "<?xml version=\"1.0\"?>\n<ANNOTATION_DOCUMENT AUTHOR=\"\" DATE=\"\" VERSION=\"3.0\">\n"
                                "<HEADER TIME_UNITS=\"milliseconds\"/>\n"
                                "<TIME_ORDER><TIME_SLOT TIME_SLOT_ID=\"ts1\" TIME_VALUE=\"0\"/>"
                                "<TIME_SLOT TIME_SLOT_ID=\"ts2\" TIME_VALUE=\"10\"/></TIME_ORDER>\n";
        const QByteArray lt = "<LINGUISTIC_TYPE LINGUISTIC_TYPE_ID=\"lt\" TIME_ALIGNABLE=\"true\"/>\n";
        QTest::newRow("mismatched tag") << head + "<TIER TIER_ID=\"t\" LINGUISTIC_TYPE_REF=\"lt\">\n</TIR>\n" << 6
                                        << "Opening and ending tag mismatch";
        QTest::newRow("unknown slot")
            << head + "<TIER TIER_ID=\"t\" LINGUISTIC_TYPE_REF=\"lt\"><ANNOTATION>\n"
                      "<ALIGNABLE_ANNOTATION ANNOTATION_ID=\"a1\" TIME_SLOT_REF1=\"ts1\" TIME_SLOT_REF2=\"ts9\">"
                      "<ANNOTATION_VALUE>x</ANNOTATION_VALUE></ALIGNABLE_ANNOTATION></ANNOTATION></TIER>\n" + lt +
                   "</ANNOTATION_DOCUMENT>\n"
            << 6 << "unknown time slot ts9";
        QTest::newRow("unknown parent annotation")
            << head + "<TIER TIER_ID=\"t\" LINGUISTIC_TYPE_REF=\"lt\"><ANNOTATION>\n"
                      "<REF_ANNOTATION ANNOTATION_ID=\"a1\" ANNOTATION_REF=\"a7\">"
                      "<ANNOTATION_VALUE>x</ANNOTATION_VALUE></REF_ANNOTATION></ANNOTATION></TIER>\n" + lt +
                   "</ANNOTATION_DOCUMENT>\n"
            << 6 << "unknown annotation a7";
        QTest::newRow("unknown linguistic type")
            << head + "<TIER TIER_ID=\"t\" LINGUISTIC_TYPE_REF=\"nope\"/>\n</ANNOTATION_DOCUMENT>\n" << 5
            << "unknown linguistic type nope";
        QTest::newRow("time not a number")
            << QByteArray("<ANNOTATION_DOCUMENT>\n<TIME_ORDER>\n<TIME_SLOT TIME_SLOT_ID=\"ts1\" TIME_VALUE=\"1.5s\"/>"
                          "</TIME_ORDER></ANNOTATION_DOCUMENT>")
            << 3 << "TIME_VALUE must be a whole number";
        QTest::newRow("not an eaf") << QByteArray("<?xml version=\"1.0\"?>\n<html/>") << 2 << "ANNOTATION_DOCUMENT";
        QTest::newRow("truncated") << head << 5 << "Premature end of document";
    }

    void badFilesNameLineAndColumn()
    {
        QFETCH(QByteArray, xml);
        QFETCH(int, line);
        QFETCH(QString, message);
        try {
            parseEaf(xml, QStringLiteral("bad.eaf"));
            QFAIL("no error");
        } catch (const aubs::FileError &e) {
            QCOMPARE(e.path(), QStringLiteral("bad.eaf"));
            QVERIFY2(e.message().contains(message), qPrintable(e.toString()));
            QCOMPARE(e.line(), qint64(line));
            QVERIFY(e.column() > 0 || xml.endsWith('\n'));  // at the end of a file the column is 0
        }
    }

    // A tier bound to a vocabulary the set lacks (openFacePresenceTier without facs::vocabulary())
    // is written unbound with a note, so the file still opens, instead of a dangling reference.
    void danglingVocabularyIsWrittenUnbound()
    {
        AnnotationSet set;
        Tier t(QStringLiteral("AUs"), TierKind::Facs);
        t.vocabulary = QStringLiteral("FACS");
        t.insert(aubs::annotation::test::span(0.5, 1.0, QStringLiteral("AU12")));
        set.addTier(t);
        QStringList notes;
        const AnnotationSet back = parseEaf(eafBytes(set, &notes), QStringLiteral("dangling.eaf"));
        QVERIFY(notes.join(' ').contains(QStringLiteral("vocabulary 'FACS'")));
        QCOMPARE(back.tiers.size(), 1);
        QCOMPARE(back.tiers[0].annotations().size(), size_t(1));
        QVERIFY(back.tiers[0].vocabulary.isEmpty());
    }

    void missingFileIsAFileError()
    {
        QVERIFY_THROWS_EXCEPTION(aubs::FileError, readEaf(QStringLiteral("/nonexistent/x.eaf")));
    }
};

QTEST_GUILESS_MAIN(TestEaf)
#include "test_eaf.moc"
