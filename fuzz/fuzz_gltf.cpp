#include "core/avatar/gltf_loader.h"
#include "fuzz_support.h"

// glTF 2.0 / GLB avatars from bytes: tinygltf's parser, then our validation of accessors, buffer
// bounds, morph targets and the node hierarchy (loadAvatarFromBytes refuses external files).
extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return aubs::fuzz::run(data, size, [](const QByteArray &bytes) {
        (void)aubs::avatar::loadAvatarFromBytes(bytes, QStringLiteral("fuzz.glb"));
    });
}
