// The translation catalogues (translations/aubs_*.ts) against the code that asks for them.
// A message lupdate cannot file under the context the code asks for is never shown: the code
// looks it up under one context, the catalogue holds it under another. So lupdate is run here,
// over the same folders as the update_translations target, into copies of the catalogues, and
// - the copies must equal the committed catalogues (no message missing, none stale);
// - lupdate must not have warned about a tr() it could not place;
// - no context may be the name of a Q_DECLARE_TR_FUNCTIONS holder (a Text::tr lupdate did not
//   resolve) and no source may forward a variable to QCoreApplication::translate (a tr() helper);
// - every Japanese entry must be finished and keep the source's placeholders (%1, %n).
// Then `aubs` under LANG=ja_JP.UTF-8 prints the catalogue's Japanese.

#include "cli_support.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>
#include <map>

namespace {

struct Entry {
    QString translation;
    bool unfinished = false;
};
// (context, source, disambiguation) -> the entry
using Key = std::tuple<QString, QString, QString>;
using Catalogue = std::map<Key, Entry>;

QString describe(const Key &k)
{
    return QStringLiteral("[%1] \"%2\"").arg(std::get<0>(k), std::get<1>(k).left(90));
}

Catalogue readCatalogue(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot open %s", qPrintable(path));
    Catalogue c;
    QXmlStreamReader xml(&f);
    QString context;
    Key key;
    Entry entry;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement())
            continue;
        const auto name = xml.name();
        if (name == QLatin1String("name"))
            context = xml.readElementText();
        else if (name == QLatin1String("message"))
            key = {context, {}, {}}, entry = {};
        else if (name == QLatin1String("source"))
            std::get<1>(key) = xml.readElementText();
        else if (name == QLatin1String("comment"))
            std::get<2>(key) = xml.readElementText();
        else if (name == QLatin1String("translation")) {
            const QString type = xml.attributes().value(QLatin1String("type")).toString();
            entry.unfinished = type == QLatin1String("unfinished") || type == QLatin1String("vanished") ||
                               type == QLatin1String("obsolete");
            entry.translation = xml.readElementText(QXmlStreamReader::IncludeChildElements);
            c[key] = entry;
        }
    }
    if (xml.hasError())
        qFatal("%s: %s", qPrintable(path), qPrintable(xml.errorString()));
    return c;
}

QStringList translatedSources()
{
    QFile f(QStringLiteral(AUBS_TRANSLATED_SOURCES));
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        qFatal("cannot open %s", AUBS_TRANSLATED_SOURCES);
    return QString::fromUtf8(f.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
}

QSet<QString> placeholders(const QString &text)
{
    static const QRegularExpression re(QStringLiteral("%(\\d+|n)"));
    QSet<QString> s;
    for (auto it = re.globalMatch(text); it.hasNext();)
        s.insert(it.next().captured(0));
    return s;
}

}  // namespace

class TestTranslations : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_lupdateWarnings;

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        // As the update_translations target runs it: the includes resolve from the checkout's root.
        QStringList args{QStringLiteral("-no-obsolete"), QStringLiteral("-locations"), QStringLiteral("none"),
                         QStringLiteral("-I"), QStringLiteral(AUBS_SOURCE_DIR),
                         QLatin1Char('@') + QStringLiteral(AUBS_TRANSLATED_SOURCES), QStringLiteral("-ts")};
        for (const char *lang : {"en", "ja"}) {
            const QString name = QStringLiteral("aubs_%1.ts").arg(QLatin1String(lang));
            QVERIFY(QFile::copy(QDir(QStringLiteral(AUBS_TS_DIR)).filePath(name), m_dir.filePath(name)));
            QFile::setPermissions(m_dir.filePath(name), QFile::ReadOwner | QFile::WriteOwner);
            args << m_dir.filePath(name);
        }
        QProcess lupdate;
        lupdate.start(QStringLiteral(AUBS_LUPDATE), args);
        QVERIFY2(lupdate.waitForFinished(300000), "lupdate did not finish");
        m_lupdateWarnings = QString::fromUtf8(lupdate.readAllStandardError());
        QVERIFY2(lupdate.exitStatus() == QProcess::NormalExit && lupdate.exitCode() == 0, qPrintable(m_lupdateWarnings));
    }

    // What lupdate finds in the code is what the catalogues hold: nothing new, nothing gone.
    void cataloguesAreCurrent_data()
    {
        QTest::addColumn<QString>("name");
        QTest::newRow("en") << QStringLiteral("aubs_en.ts");
        QTest::newRow("ja") << QStringLiteral("aubs_ja.ts");
    }
    void cataloguesAreCurrent()
    {
        QFETCH(QString, name);
        const Catalogue committed = readCatalogue(QDir(QStringLiteral(AUBS_TS_DIR)).filePath(name));
        const Catalogue fresh = readCatalogue(m_dir.filePath(name));
        QStringList missing, stale;
        for (const auto &[key, entry] : fresh)
            if (!committed.count(key))
                missing << describe(key);
        for (const auto &[key, entry] : committed)
            if (!fresh.count(key))
                stale << describe(key);
        QVERIFY2(missing.isEmpty(), qPrintable(QStringLiteral("%1 message(s) of the code are not in translations/%2 "
                                                              "(run scripts/update-translations.sh):\n  %3")
                                                   .arg(missing.size()).arg(name, missing.join(QStringLiteral("\n  ")))));
        QVERIFY2(stale.isEmpty(), qPrintable(QStringLiteral("%1 message(s) of translations/%2 are no longer in the code "
                                                            "(run scripts/update-translations.sh):\n  %3")
                                                 .arg(stale.size()).arg(name, stale.join(QStringLiteral("\n  ")))));
    }

    // lupdate says so when it cannot tell which context a tr() belongs to.
    void lupdatePlacedEveryTr()
    {
        QStringList ours;
        for (const QString &line : m_lupdateWarnings.split(QLatin1Char('\n')))
            if (line.startsWith(QStringLiteral(AUBS_SOURCE_DIR)) &&
                (line.contains(QLatin1String("Q_OBJECT")) || line.contains(QLatin1String("tr()")) ||
                 line.contains(QLatin1String("unknown namespace/class"))))
                ours << line;
        QVERIFY2(ours.isEmpty(), qPrintable(ours.join(QLatin1Char('\n'))));
    }

    // The two ways a context can go astray without a warning.
    void noContextLupdateCannotSee()
    {
        static const QRegularExpression holder(QStringLiteral("struct\\s+(\\w+)\\s*\\{\\s*Q_DECLARE_TR_FUNCTIONS"));
        // translate("Context", text): lupdate extracts only string literals, so text must be one
        // the sources mark with QT_TRANSLATE_NOOP("Context", ...) (a table of labels, the
        // commands' summaries).
        static const QRegularExpression forwarding(QStringLiteral("translate\\(\\s*(\"[^\"]*\")\\s*,\\s*[A-Za-z_]"));
        static const QRegularExpression marked(QStringLiteral("QT_TRANSLATE_NOOP\\(\\s*(\"[^\"]*\")"));
        QSet<QString> holders, markedContexts;
        QList<std::pair<QString, QString>> forwarded;  // (file, context)
        for (const QString &path : translatedSources()) {
            QFile f(path);
            QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(path));
            const QString text = QString::fromUtf8(f.readAll());
            for (auto it = holder.globalMatch(text); it.hasNext();)
                holders.insert(it.next().captured(1));
            for (auto it = marked.globalMatch(text); it.hasNext();)
                markedContexts.insert(it.next().captured(1));
            for (auto it = forwarding.globalMatch(text); it.hasNext();)
                forwarded.append({path, it.next().captured(1)});
        }
        QStringList helpers;
        for (const auto &[path, context] : forwarded)
            if (!markedContexts.contains(context))
                helpers << path + QStringLiteral(" (") + context + QLatin1Char(')');
        QVERIFY2(helpers.isEmpty(), qPrintable(QStringLiteral("tr() helpers forwarding a variable to translate(), whose "
                                                              "strings lupdate cannot extract; use Q_DECLARE_TR_FUNCTIONS:\n  ") +
                                               helpers.join(QStringLiteral("\n  "))));
        QStringList astray;
        for (const auto &[key, entry] : readCatalogue(QDir(QStringLiteral(AUBS_TS_DIR)).filePath(QStringLiteral("aubs_en.ts"))))
            if (holders.contains(std::get<0>(key)))
                astray << describe(key);
        QVERIFY2(astray.isEmpty(), qPrintable(QStringLiteral("messages filed under a holder's name, not its context:\n  ") +
                                              astray.join(QStringLiteral("\n  "))));
    }

    void japaneseIsFinished()
    {
        const Catalogue ja = readCatalogue(QDir(QStringLiteral(AUBS_TS_DIR)).filePath(QStringLiteral("aubs_ja.ts")));
        QVERIFY(ja.size() > 500);
        QStringList unfinished, placeholderLost;
        for (const auto &[key, entry] : ja) {
            if (entry.unfinished || entry.translation.trimmed().isEmpty())
                unfinished << describe(key);
            else if (!placeholders(entry.translation).contains(placeholders(std::get<1>(key))))
                placeholderLost << describe(key) + QStringLiteral(" -> ") + entry.translation;
        }
        QVERIFY2(unfinished.isEmpty(), qPrintable(QStringLiteral("%1 unfinished Japanese entries:\n  %2")
                                                      .arg(unfinished.size()).arg(unfinished.join(QStringLiteral("\n  ")))));
        QVERIFY2(placeholderLost.isEmpty(), qPrintable(QStringLiteral("Japanese entries without a placeholder of their source:\n  ") +
                                                       placeholderLost.join(QStringLiteral("\n  "))));
    }

    // `aubs` follows the locale: its own messages and core's come out in Japanese.
    void commandLineFollowsTheLocale()
    {
        const Catalogue ja = readCatalogue(QDir(QStringLiteral(AUBS_TS_DIR)).filePath(QStringLiteral("aubs_ja.ts")));
        const auto japanese = [&](const char *context, const char *source) {
            const auto it = ja.find({QLatin1String(context), QLatin1String(source), {}});
            return it == ja.end() ? QString() : it->second.translation;
        };
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove(QStringLiteral("LC_ALL"));
        env.remove(QStringLiteral("LC_MESSAGES"));
        env.remove(QStringLiteral("LANGUAGE"));
        env.insert(QStringLiteral("LANG"), QStringLiteral("ja_JP.UTF-8"));

        const QString unknown = japanese("aubs::cli::Main", "aubs: unknown command '%1' (see aubs --help)");
        QVERIFY(!unknown.isEmpty());
        aubs::test::CliRun r = aubs::test::runAubs({QStringLiteral("frobnicate")}, 60000, env);
        QCOMPARE(r.exitCode, 2);
        QCOMPARE(QString::fromUtf8(r.err).trimmed(), unknown.arg(QLatin1String("frobnicate")));

        // A message of core (a reader's), through the same translator.
        const QString missing = japanese("aubs", "cannot open: %1");
        QVERIFY(!missing.isEmpty());
        const QString absent = QDir(m_dir.path()).filePath(QStringLiteral("absent.csv"));
        r = aubs::test::runAubs({QStringLiteral("inspect"), absent}, 60000, env);
        QCOMPARE(r.exitCode, 2);
        const QString prefix = missing.section(QLatin1String("%1"), 0, 0);
        QVERIFY2(QString::fromUtf8(r.err).contains(prefix), r.err.constData());

        // The commands' summaries in `aubs --help`: each one is in the catalogue, and shown translated.
        r = aubs::test::runAubs({QStringLiteral("--help")}, 60000, env);
        QCOMPARE(r.exitCode, 0);
        const QString japaneseHelp = QString::fromUtf8(r.out);
        env.insert(QStringLiteral("LANG"), QStringLiteral("C.UTF-8"));
        r = aubs::test::runAubs({QStringLiteral("--help")}, 60000, env);
        QCOMPARE(r.exitCode, 0);
        const QString englishHelp = QString::fromUtf8(r.out);
        const QString commandsLine = QStringLiteral("Commands:\n");
        QVERIFY(englishHelp.contains(commandsLine));
        int summaries = 0;
        for (const QString &line : englishHelp.section(commandsLine, 1).split(QLatin1Char('\n'))) {
            if (!line.startsWith(QLatin1String("  ")))
                break;
            const QString summary = line.trimmed().section(QRegularExpression(QStringLiteral("\\s{2,}")), 1);
            const auto it = ja.find({QStringLiteral("aubs::cli::Commands"), summary, {}});
            QVERIFY2(it != ja.end(), qPrintable(QStringLiteral("the summary of `%1` is not in the catalogues: mark it "
                                                                "QT_TRANSLATE_NOOP(\"aubs::cli::Commands\", ...)")
                                                     .arg(line.trimmed().section(QLatin1Char(' '), 0, 0))));
            QVERIFY2(japaneseHelp.contains(it->second.translation), qPrintable(it->second.translation));
            ++summaries;
        }
        QVERIFY(summaries >= 10);

        // And English under the C locale.
        env.insert(QStringLiteral("LANG"), QStringLiteral("C.UTF-8"));
        r = aubs::test::runAubs({QStringLiteral("frobnicate")}, 60000, env);
        QCOMPARE(QString::fromUtf8(r.err).trimmed(), QStringLiteral("aubs: unknown command 'frobnicate' (see aubs --help)"));
    }
};

QTEST_GUILESS_MAIN(TestTranslations)
#include "test_translations.moc"
