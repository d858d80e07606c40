#pragma once
// The JSON files training reads (split files, sweep configurations, model manifests): read with
// a size bound, parse errors as FileErrors naming the file and the byte.

#include <QJsonDocument>
#include <QString>

namespace aubs::train {

// Throws FileError naming path when it cannot be opened, exceeds maxBytes, or is not JSON.
QJsonDocument readJsonFile(const QString &path, qint64 maxBytes);
// The same on bytes already read (path only names them in errors).
QJsonDocument parseJson(const QByteArray &bytes, const QString &path);

}  // namespace aubs::train
