#include "core/train/json_file.h"

#include "core/io/file_error.h"

#include <QCoreApplication>
#include <QFile>

namespace aubs::train {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::train::JsonFile)
};

}  // namespace

QJsonDocument parseJson(const QByteArray &bytes, const QString &path)
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &error);
    if (doc.isNull())
        throw FileError(path, Text::tr("JSON error at byte %1: %2").arg(error.offset).arg(error.errorString()));
    return doc;
}

QJsonDocument readJsonFile(const QString &path, qint64 maxBytes)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw FileError(path, Text::tr("cannot open: %1").arg(f.errorString()));
    if (f.size() > maxBytes)
        throw FileError(path, Text::tr("%1 bytes: more than the %2 a file of this kind may have").arg(f.size()).arg(maxBytes));
    return parseJson(f.readAll(), path);
}

}  // namespace aubs::train
