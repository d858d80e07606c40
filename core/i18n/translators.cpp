#include "core/i18n/translators.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace aubs {

QStringList availableLanguages()
{
    return {QStringLiteral("en"), QStringLiteral("ja")};
}

QString systemLanguage()
{
    const QString system = QLocale::system().name().section(QLatin1Char('_'), 0, 0);
    return availableLanguages().contains(system) ? system : QStringLiteral("en");
}

bool installTranslators(QCoreApplication &app, const QString &language)
{
    const QLocale locale(language);
    QLocale::setDefault(locale);
    auto *ours = new QTranslator(&app);
    const bool found = ours->load(locale, QStringLiteral("aubs"), QStringLiteral("_"), QStringLiteral(":/i18n"));
    if (found)
        app.installTranslator(ours);
    else
        delete ours;
    auto *qt = new QTranslator(&app);
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        app.installTranslator(qt);
    else
        delete qt;
    return found;
}

}  // namespace aubs
