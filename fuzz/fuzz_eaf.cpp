#include "core/annotation/eaf.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return aubs::fuzz::run(data, size, [](const QByteArray &bytes) {
        const auto set = aubs::annotation::parseEaf(bytes, QStringLiteral("fuzz.eaf"));
        // What was read must also write: export is the other half of the round trip.
        (void)aubs::annotation::eafBytes(set);
    });
}
