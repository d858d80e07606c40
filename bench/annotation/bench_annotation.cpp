// Figures for the annotation core at the sizes a coded study reaches: tiers of 20,000
// annotations, overlap queries as a view scrolls, .eaf and project JSON round trips, and
// agreement over a 30-minute take at 60 fps. Prints one line per measurement (median of runs).
// `--read-only` parses the .eaf once and prints nothing more (for callgrind); `--events N`
// changes the tier size (a smaller file keeps a profile short).

#include "core/annotation/agreement.h"
#include "core/annotation/annotation_json.h"
#include "core/annotation/eaf.h"
#include "core/annotation/facs.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <algorithm>
#include <cstdio>
#include <functional>
#include <random>

using namespace aubs;
using namespace aubs::annotation;

namespace {

double medianMs(int runs, const std::function<void()> &work)
{
    std::vector<double> ms;
    for (int r = 0; r < runs; ++r) {
        QElapsedTimer t;
        t.start();
        work();
        ms.push_back(double(t.nsecsElapsed()) / 1e6);
    }
    std::sort(ms.begin(), ms.end());
    return ms[ms.size() / 2];
}

Tier randomFacsTier(const QString &name, int count, double span, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> start(0, span), length(0.2, 3.0);
    std::uniform_int_distribution<int> au(0, 17);
    Tier t = facs::tier(name);
    std::vector<Annotation> list;
    const QStringList aus = {"AU1", "AU2", "AU4", "AU5", "AU6", "AU7", "AU9", "AU10", "AU12",
                             "AU14", "AU15", "AU17", "AU20", "AU23", "AU25", "AU26", "AU28", "AU45"};
    for (int i = 0; i < count; ++i) {
        Annotation a;
        a.start = std::round(start(rng) * 1000) / 1000;
        a.end = a.start + std::round(length(rng) * 1000) / 1000;
        a.label = aus[au(rng)];
        a.intensity = QChar(char16_t('A' + i % 5));
        list.push_back(a);
    }
    t.assign(std::move(list));
    return t;
}

}  // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const QStringList args = QCoreApplication::arguments();
    const bool readOnly = args.contains(QStringLiteral("--read-only"));
    const qsizetype eventsAt = args.indexOf(QStringLiteral("--events"));
    const int n = eventsAt > 0 && eventsAt + 1 < args.size() ? args[eventsAt + 1].toInt() : 20000;
    const double span = 1800.0;  // a 30-minute take
    std::printf("annotation bench: %d FACS events per tier over %.0f s\n", n, span);

    Tier built;
    std::printf("build a tier (one bulk assign)  %8.2f ms\n",
                medianMs(5, [&] { built = randomFacsTier(QStringLiteral("a"), n, span, 1); }));
    {
        Tier edited = built;
        std::mt19937 r(5);
        std::uniform_real_distribution<double> t0(0, span);
        std::printf("1,000 single inserts into it    %8.2f ms\n", medianMs(1, [&] {
                        for (int i = 0; i < 1000; ++i) {
                            Annotation a;
                            a.start = t0(r);
                            a.end = a.start + 0.5;
                            edited.insert(a);
                        }
                    }));
    }

    std::mt19937 rng(2);
    std::uniform_real_distribution<double> at(0, span - 10);
    size_t hits = 0;
    const double q = medianMs(5, [&] {
        for (int i = 0; i < 10000; ++i) {
            const double from = at(rng);
            hits += built.overlapping(from, from + 10.0).size();
        }
    });
    std::printf("10,000 overlap queries (10 s)   %8.2f ms  (%.2f us each, %zu hits)\n", q, q * 1000 / 10000, hits / 5);

    AnnotationSet set;
    set.vocabularies.append(facs::vocabulary());
    set.addTier(built);
    set.addTier(randomFacsTier(QStringLiteral("b"), n, span, 3));
    QByteArray xml;
    std::printf("write .eaf (2 tiers, %d)      %8.2f ms\n", set.annotationCount(),
                medianMs(5, [&] { xml = eafBytes(set); }));
    if (readOnly) {
        parseEaf(xml, QStringLiteral("bench.eaf"));
        return 0;
    }
    const double readMs = medianMs(5, [&] { parseEaf(xml, QStringLiteral("bench.eaf")); });
    std::printf("read .eaf (%.1f MB)             %8.2f ms  (%.1f MB/s)\n", xml.size() / 1e6, readMs,
                xml.size() / 1e3 / readMs);
    QJsonObject json;
    std::printf("project JSON out                %8.2f ms\n", medianMs(5, [&] { json = toJson(set); }));
    std::printf("project JSON in                 %8.2f ms\n", medianMs(5, [&] { fromJson(json, QStringLiteral("b.aubs")); }));
    std::printf("agreement two coders, 60 fps    %8.2f ms  (%d frames x 18 AUs)\n",
                medianMs(5, [&] { agreeBetweenCoders(set.tiers[0], set.tiers[1], 60.0); }), int(span * 60));
    return 0;
}
