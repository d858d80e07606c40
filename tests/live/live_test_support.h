#pragma once
// Packets for the live tests: a phone's subject with recognisable values per frame.

#include "core/live/livelink_packet.h"

namespace aubs::test {

inline live::Packet phonePacket(qint32 frame, const QString &subject = QStringLiteral("Test_iPhone13"), bool values = true)
{
    live::Packet p;
    p.deviceId = QStringLiteral("6F1D3C2A-8B4E-4F7A-9C0D-1E2F3A4B5C6D");
    p.subject = subject;
    p.time.frame = frame;
    p.time.subframe = 0.25f;
    p.hasValues = values;
    for (int i = 0; i < live::kValueCount; ++i)
        p.values[size_t(i)] = float(frame % 100) / 100.0f + float(i) / 1000.0f;
    return p;
}

}  // namespace aubs::test
