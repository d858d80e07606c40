#include "core/infer/state_dict_pickle.h"
#include "core/infer/torch_checkpoint.h"
#include "fuzz_support.h"

#include <sys/mman.h>
#include <unistd.h>

// PyTorch checkpoints: a zip (minizip, our entry and size checks) around a pickle (our restricted
// unpickler). Inputs that start like a zip go through the real file entry, readTorchCheckpoint, by
// way of an in-memory file (memfd: no disk I/O, the same open/read path as a checkpoint on disk);
// anything else is fed to the unpickler directly, so the fuzzer also explores pickles without
// first having to build a valid zip around them.
namespace {

QString memoryFile(const QByteArray &bytes)
{
    static const int fd = memfd_create("fuzz.pth", 0);
    if (fd < 0 || ftruncate(fd, 0) != 0 || pwrite(fd, bytes.constData(), size_t(bytes.size()), 0) != bytes.size())
        abort();
    return QStringLiteral("/proc/self/fd/%1").arg(fd);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return aubs::fuzz::run(data, size, [](const QByteArray &bytes) {
        if (bytes.startsWith("PK"))
            (void)aubs::infer::readTorchCheckpoint(memoryFile(bytes));
        else
            (void)aubs::infer::unpickleStateDict(bytes, QStringLiteral("fuzz.pth"), QStringLiteral("archive/data.pkl"));
    });
}
