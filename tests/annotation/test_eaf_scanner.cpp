// EafScanner, the fast .eaf reader: it reads whole the files ELAN and the studio write, gives a
// read equal to QXmlStreamReader's, and gives up on everything outside its subset of XML and
// on every error (which parseEaf then leaves to QXmlStreamReader).

#include "core/annotation/eaf.h"
#include "core/annotation/eaf_scanner.h"
#include "core/annotation/facs.h"
#include "test_support.h"

#include "annotation_test_support.h"

#include <QFile>
#include <QTest>

using namespace aubs::annotation;

namespace {

QByteArray dataFile(const char *relative)
{
    QFile f(aubs::test::dataPath(QString::fromLatin1(relative)));
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// A studio set whose file has entities in values and attributes, child tiers, properties and a
// vocabulary (a LANGUAGE fragment).
QByteArray studioFile()
{
    AnnotationSet set;
    set.vocabularies.append(facs::vocabulary());
    Tier coder = facs::tier(QStringLiteral("coder \"1\" & <2>"));
    Annotation au = test::span(0.1, 0.734, QStringLiteral("AU12"));
    au.text = QStringLiteral("smile & <laugh> 'ok'");
    au.intensity = QChar('C');
    au.value = 2.5;
    coder.insert(au);
    coder.insert(test::span(0.5, 0.9, QStringLiteral("AU6")));
    set.addTier(coder);
    set.eaf.properties.append({QStringLiteral("URN"), QStringLiteral("urn:x")});
    return eafBytes(set);
}

// Every element, reading the text of ANNOTATION_VALUE and every attribute: what parseEaf asks.
void walk(EafScanner &s)
{
    while (s.readNextStartElement()) {
        s.forEachAttribute([](const QString &, const QString &) {});
        if (s.name() == QLatin1StringView("ANNOTATION_VALUE"))
            (void)s.readElementText();
        else
            walk(s);
    }
}

QByteArray doc(const QByteArray &inner)
{
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ANNOTATION_DOCUMENT AUTHOR=\"\">" + inner + "</ANNOTATION_DOCUMENT>\n";
}

bool scannerReads(const QByteArray &xml)
{
    try {
        EafScanner s(xml);
        walk(s);
        return true;
    } catch (const EafScanner::Unsupported &) {
        return false;
    }
}

}  // namespace

class TestEafScanner : public QObject {
    Q_OBJECT
private slots:
    void readsTheFilesElanAndTheStudioWrite_data()
    {
        QTest::addColumn<QByteArray>("xml");
        QTest::newRow("elan_session.eaf") << dataFile("annotation/elan_session.eaf");
        QTest::newRow("elan_old_cv.eaf") << dataFile("annotation/elan_old_cv.eaf");
        QTest::newRow("studio") << studioFile();
    }

    // The scanner reads these whole, and parseEaf's result and notes equal those of the same
    // file read by QXmlStreamReader (a processing instruction makes the scanner give up).
    void readsTheFilesElanAndTheStudioWrite()
    {
        QFETCH(QByteArray, xml);
        QVERIFY(!xml.isEmpty());
        QVERIFY(scannerReads(xml));
        QByteArray slow = xml;
        slow.insert(slow.indexOf("<ANNOTATION_DOCUMENT"), "<?aubs-test read by QXmlStreamReader?>\n");
        QVERIFY(!scannerReads(slow));
        QStringList notes, slowNotes;
        const AnnotationSet fast = parseEaf(xml, QStringLiteral("a.eaf"), &notes);
        QCOMPARE(fast, parseEaf(slow, QStringLiteral("a.eaf"), &slowNotes));
        QCOMPARE(notes, slowNotes);
    }

    void readsCommentsEntitiesAndBothQuotes()
    {
        QVERIFY(scannerReads(doc("<HEADER/><!-- a comment --><T A='1' B=\"&amp;&lt;\">x &gt; y</T>")));
    }

    void givesUpOutsideItsSubset_data()
    {
        QTest::addColumn<QByteArray>("xml");
        QTest::newRow("DOCTYPE") << "<!DOCTYPE ANNOTATION_DOCUMENT>" + doc({});
        QTest::newRow("other encoding") << QByteArray("<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?><ANNOTATION_DOCUMENT/>");
        QTest::newRow("byte order mark") << "\xEF\xBB\xBF" + doc({});
        QTest::newRow("CDATA") << doc("<T><![CDATA[x]]></T>");
        QTest::newRow("character reference") << doc("<ANNOTATION_VALUE>&#65;</ANNOTATION_VALUE>");
        QTest::newRow("unknown entity") << doc("<T A=\"&nbsp;\"/>");
        QTest::newRow("carriage return in a value") << doc("<ANNOTATION_VALUE>a\rb</ANNOTATION_VALUE>");
        QTest::newRow("line break in an attribute") << doc("<T A=\"a\nb\"/>");
        QTest::newRow("processing instruction") << doc("<?pi x?>");
        QTest::newRow("default namespace") << QByteArray("<ANNOTATION_DOCUMENT xmlns=\"urn:x\"/>");
        QTest::newRow("prefixed element") << QByteArray("<ANNOTATION_DOCUMENT xmlns:p=\"urn:x\"><p:T/></ANNOTATION_DOCUMENT>");
        QTest::newRow("undeclared prefix") << QByteArray("<ANNOTATION_DOCUMENT p:A=\"1\"/>");
        QTest::newRow("prefix below the root") << QByteArray("<ANNOTATION_DOCUMENT xmlns:p=\"urn:x\"><T p:A=\"1\"/></ANNOTATION_DOCUMENT>");
        QTest::newRow("attribute twice") << doc("<T A=\"1\" A=\"2\"/>");
        QTest::newRow("attributes not separated") << doc("<T A=\"1\"B=\"2\"/>");
        QTest::newRow("'<' in an attribute") << doc("<T A=\"<\"/>");
        QTest::newRow("mismatched tag") << doc("<T></U>");
        QTest::newRow("element in a value") << doc("<ANNOTATION_VALUE><b/></ANNOTATION_VALUE>");
        QTest::newRow("truncated") << doc({}).left(60);
        QTest::newRow("text after the root") << doc({}) + "x";
        QTest::newRow("text before the root") << "x" + doc({});
        QTest::newRow("invalid UTF-8") << doc("<T A=\"\xC3\x28\"/>");
        QTest::newRow("control character") << doc("<T>\x01</T>");
        QTest::newRow("U+FFFF") << doc("<T>\xEF\xBF\xBF</T>");
        QTest::newRow("]]> in text") << doc("<T>]]></T>");
        QTest::newRow("-- in a comment") << doc("<!-- a -- b -->");
        QTest::newRow("non-ASCII name") << doc("<\xC3\xA9/>");
    }

    void givesUpOutsideItsSubset()
    {
        QFETCH(QByteArray, xml);
        QVERIFY(!scannerReads(xml));
    }
};

QTEST_GUILESS_MAIN(TestEafScanner)
#include "test_eaf_scanner.moc"
