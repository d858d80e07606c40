#pragma once
// The interface language of both programs: the catalogues of translations/aubs_*.ts, compiled by
// lrelease into the resources (:/i18n) of this library, aubs_i18n, plus Qt's own catalogue (dialog
// buttons, Qt's error texts) from Qt's installed translations. The studio chooses the language
// from --lang or its setting (studio/app/language.h); `aubs` follows the locale (LANG, LC_ALL,
// LC_MESSAGES), so LANG=ja_JP.UTF-8 gives Japanese messages.

#include <QString>
#include <QStringList>

class QCoreApplication;

namespace aubs {

// The languages the catalogues hold: "en", "ja".
QStringList availableLanguages();
// The system locale's language if a catalogue holds it, else "en".
QString systemLanguage();
// Installs the translators for language (one of availableLanguages()) on app and makes it the
// default locale; returns false when the program holds no catalogue for it (the .qm missing from
// the resources), in which case the texts stay English.
bool installTranslators(QCoreApplication &app, const QString &language);

}  // namespace aubs
