#pragma once
// How every benchmark runs its Python peer (PyTorch, pandas, SciPy) so that the ratio is honest:
// this machine sets OPENBLAS_CORETYPE and OPENBLAS_L2_SIZE, which slow OpenBLAS, and so Debian's
// NumPy, SciPy and PyTorch, 2-3x. The peer alone runs without them (aubs does not use OpenBLAS),
// and reports through tools/blas_info.py which kernel OpenBLAS chose; printPeerBlas shows it.

#include <QJsonArray>
#include <QJsonObject>
#include <QProcessEnvironment>
#include <cstdio>

namespace aubs::bench {

inline QProcessEnvironment peerEnvironment()
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("OPENBLAS_CORETYPE"));
    env.remove(QStringLiteral("OPENBLAS_L2_SIZE"));
    return env;
}

// One line per BLAS library of the peer's {"blas": ...} output (tools/blas_info.py).
inline void printPeerBlas(const char *peer, const QJsonObject &output)
{
    const QJsonObject blas = output.value(QLatin1String("blas")).toObject();
    if (blas.contains(QLatin1String("error"))) {
        std::printf("%s: BLAS unknown (%s)\n", peer, qPrintable(blas.value(QLatin1String("error")).toString()));
        return;
    }
    std::printf("%s ran with OPENBLAS_CORETYPE=%s, OPENBLAS_L2_SIZE=%s\n", peer,
                blas.value(QLatin1String("OPENBLAS_CORETYPE")).isString() ? qPrintable(blas.value(QLatin1String("OPENBLAS_CORETYPE")).toString()) : "(unset)",
                blas.value(QLatin1String("OPENBLAS_L2_SIZE")).isString() ? qPrintable(blas.value(QLatin1String("OPENBLAS_L2_SIZE")).toString()) : "(unset)");
    for (const QJsonValue &l : blas.value(QLatin1String("libraries")).toArray())
        std::printf("  %s %s %s, kernel %s, %d threads\n", qPrintable(l[QLatin1String("library")].toString()),
                    qPrintable(l[QLatin1String("api")].toString()), qPrintable(l[QLatin1String("version")].toString()),
                    qPrintable(l[QLatin1String("architecture")].toString()), l[QLatin1String("threads")].toInt());
}

}  // namespace aubs::bench
