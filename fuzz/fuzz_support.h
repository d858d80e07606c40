#pragma once
// Shared body of the reader fuzzers: bytes in, FileError tolerated, anything else escapes.

#include "core/io/file_error.h"

#include <QByteArray>
#include <QtGlobal>
#include <cstddef>
#include <cstdint>

namespace aubs::fuzz {

// Qt's warnings are not findings, and printing them slows a target several times: the project
// reader's QFileInfo warns "Broken filename passed to function" for every path holding a NUL
// (205,000 lines in 5 minutes of fuzz_project, which ran at 4,500 exec/s instead of 32,000).
// qFatal still aborts (Qt aborts after the handler), and that is a finding.
inline const bool kQtWarningsDropped = [] {
    qInstallMessageHandler([](QtMsgType, const QMessageLogContext &, const QString &) {});
    return true;
}();

template <typename Parse>
int run(const uint8_t *data, size_t size, Parse parse)
{
    const QByteArray bytes = QByteArray::fromRawData(reinterpret_cast<const char *>(data), qsizetype(size));
    try {
        parse(bytes);
    } catch (const aubs::FileError &) {
        // The reader refused the input with a message: the expected outcome for bad bytes.
    }
    return 0;
}

}  // namespace aubs::fuzz
