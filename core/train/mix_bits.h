#pragma once
// SplitMix64's finaliser: a well-spread 64-bit hash of a 64-bit value, for deriving the seeds of
// dropout masks from (seed, epoch, batch, position) and for the training state's data fingerprint.

#include <QtGlobal>

namespace aubs::train {

inline quint64 mixBits(quint64 x)
{
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

}  // namespace aubs::train
