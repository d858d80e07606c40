// Live Link Face's UDP packets (core/live/livelink_packet.h) and raw captures of them
// (core/live/raw_capture.h): the bytes as one datagram, then as a capture file.
#include "core/live/livelink_packet.h"
#include "core/live/raw_capture.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return aubs::fuzz::run(data, size, [](const QByteArray &bytes) {
        (void)aubs::live::parsePacket(bytes);  // refusals are results, not exceptions
        (void)aubs::live::packetLengthAt(bytes.constData(), bytes.size());
        (void)aubs::live::parseRawCapture(bytes, QStringLiteral("fuzz.udp"));
    });
}
