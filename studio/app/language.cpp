#include "language.h"

#include "core/i18n/translators.h"

#include <QSettings>

namespace aubs::studio {

QString languageSetting()
{
    return QSettings().value(QStringLiteral("language")).toString();
}

void setLanguageSetting(const QString &language)
{
    QSettings().setValue(QStringLiteral("language"), language);
}

QString installTranslations(QCoreApplication &app, const QString &override)
{
    QString language = override.isEmpty() ? languageSetting() : override;
    if (!availableLanguages().contains(language))
        language = systemLanguage();
    installTranslators(app, language);
    return language;
}

}  // namespace aubs::studio
