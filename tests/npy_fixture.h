#pragma once
// An .npy as numpy.save writes it, for the tests that make EmoTalk-like files: magic, version
// 1.0, a space-padded dict ending in '\n' so that the data starts at a multiple of 64.

#include <QByteArray>
#include <QtEndian>

namespace aubs::test {

inline QByteArray npyBytes(const QByteArray &descr, bool fortran, const QByteArray &shape, const QByteArray &data)
{
    QByteArray dict = "{'descr': '" + descr + "', 'fortran_order': " + (fortran ? "True" : "False") + ", 'shape': " + shape + ", }";
    while ((10 + dict.size() + 1) % 64 != 0)
        dict += ' ';
    dict += '\n';
    QByteArray out("\x93NUMPY\x01\x00", 8);
    const quint16 len = qToLittleEndian<quint16>(quint16(dict.size()));
    out.append(reinterpret_cast<const char *>(&len), 2);
    return out + dict + data;
}

}  // namespace aubs::test
