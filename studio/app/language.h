#pragma once
// The studio's interface language: the system locale by default, overridden by the "language"
// setting (View > Language) or --lang. The catalogues and the translators are core's
// (core/i18n/translators.h), shared with `aubs`.

#include <QString>

class QCoreApplication;

namespace aubs::studio {

// "" means "follow the system".
QString languageSetting();
void setLanguageSetting(const QString &language);
// Installs the translators for override (or the setting, or the system locale); returns the
// language used.
QString installTranslations(QCoreApplication &app, const QString &override);

}  // namespace aubs::studio
