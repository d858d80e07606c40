#include "gltf_accessor.h"

#include "core/io/file_error.h"

#include <cstring>

namespace aubs::avatar {
namespace {

float componentAsFloat(const unsigned char *p, int type, bool normalized)
{
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float f;
        std::memcpy(&f, p, 4);
        return f;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? *p / 255.f : float(*p);
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        const float v = float(int8_t(*p));
        return normalized ? std::max(v / 127.f, -1.f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? v / 65535.f : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? std::max(v / 32767.f, -1.f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        uint32_t v;
        std::memcpy(&v, p, 4);
        return float(v);
    }
    default: return 0.f;
    }
}

// Indices, dense or sparse, are unsigned bytes, shorts or ints in glTF. componentAsIndex reads
// only those; any other type must be refused before it (a signed byte read as 4 bytes overran the
// buffer: fuzz_gltf).
bool isIndexType(int type)
{
    return type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
           type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

uint32_t componentAsIndex(const unsigned char *p, int type)
{
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p, 2);
        return v;
    }
    default: {
        uint32_t v;
        std::memcpy(&v, p, 4);
        return v;
    }
    }
}

}  // namespace

const tinygltf::Accessor &AccessorReader::accessor(int index) const
{
    if (index < 0 || size_t(index) >= m_model.accessors.size())
        throw FileError(m_path, QStringLiteral("accessor %1 does not exist (the file has %2)")
                                    .arg(index).arg(m_model.accessors.size()));
    return m_model.accessors[size_t(index)];
}

QString AccessorReader::name(int accessor) const
{
    return QStringLiteral("accessor %1").arg(accessor);
}

const unsigned char *AccessorReader::viewData(int view, size_t offset, size_t count, size_t elementBytes,
                                              size_t &stride, const QString &what) const
{
    if (view < 0 || size_t(view) >= m_model.bufferViews.size())
        throw FileError(m_path, QStringLiteral("%1 names buffer view %2, which does not exist").arg(what).arg(view));
    const tinygltf::BufferView &bv = m_model.bufferViews[size_t(view)];
    if (bv.buffer < 0 || size_t(bv.buffer) >= m_model.buffers.size())
        throw FileError(m_path, QStringLiteral("buffer view %1 names a missing buffer").arg(view));
    const std::vector<unsigned char> &buffer = m_model.buffers[size_t(bv.buffer)].data;
    stride = bv.byteStride ? bv.byteStride : elementBytes;
    const size_t needed = count == 0 ? 0 : offset + (count - 1) * stride + elementBytes;
    if (bv.byteOffset + bv.byteLength > buffer.size() || needed > bv.byteLength)
        throw FileError(m_path, QStringLiteral("%1 reads past the end of buffer view %2").arg(what).arg(view));
    return buffer.data() + bv.byteOffset + offset;
}

std::vector<float> AccessorReader::floats(int index, int expectedComponents) const
{
    const tinygltf::Accessor &a = accessor(index);
    const int components = tinygltf::GetNumComponentsInType(uint32_t(a.type));
    const int componentBytes = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
    if (components != expectedComponents || componentBytes <= 0)
        throw FileError(m_path, QStringLiteral("%1 has %2 components of type %3; expected %4 numbers per element")
                                    .arg(name(index)).arg(components).arg(a.componentType).arg(expectedComponents));
    std::vector<float> out(a.count * size_t(components), 0.f);  // no buffer view: all zeros
    if (a.bufferView >= 0) {
        size_t stride = 0;
        const unsigned char *p = viewData(a.bufferView, a.byteOffset, a.count, size_t(components * componentBytes),
                                          stride, name(index));
        for (size_t i = 0; i < a.count; ++i)
            for (int c = 0; c < components; ++c)
                out[i * size_t(components) + size_t(c)] =
                    componentAsFloat(p + i * stride + size_t(c * componentBytes), a.componentType, a.normalized);
    }
    if (a.sparse.isSparse) {
        std::vector<uint32_t> idx;
        std::vector<float> values;
        sparseOnly(index, idx, values, components);
        for (size_t k = 0; k < idx.size(); ++k)
            std::copy_n(values.begin() + ptrdiff_t(k * size_t(components)), components,
                        out.begin() + ptrdiff_t(idx[k] * size_t(components)));
    }
    return out;
}

bool AccessorReader::sparseOnly(int index, std::vector<uint32_t> &indices, std::vector<float> &values,
                                int components) const
{
    const tinygltf::Accessor &a = accessor(index);
    if (!a.sparse.isSparse)
        return false;
    const size_t count = size_t(std::max(a.sparse.count, 0));
    const int indexBytes = tinygltf::GetComponentSizeInBytes(uint32_t(a.sparse.indices.componentType));
    const int componentBytes = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
    if (!isIndexType(a.sparse.indices.componentType))
        throw FileError(m_path, QStringLiteral("%1: sparse indices of component type %2; glTF allows unsigned "
                                               "bytes, shorts or ints (5121, 5123, 5125)")
                                    .arg(name(index)).arg(a.sparse.indices.componentType));
    if (componentBytes <= 0)
        throw FileError(m_path, QStringLiteral("%1: sparse accessor with an invalid component type").arg(name(index)));
    size_t stride = 0;
    const unsigned char *ip = viewData(a.sparse.indices.bufferView, size_t(a.sparse.indices.byteOffset), count,
                                       size_t(indexBytes), stride, name(index) + QStringLiteral(" sparse indices"));
    indices.resize(count);
    for (size_t k = 0; k < count; ++k) {
        indices[k] = componentAsIndex(ip + k * size_t(indexBytes), a.sparse.indices.componentType);
        if (indices[k] >= a.count)
            throw FileError(m_path, QStringLiteral("%1: sparse index %2 is not below the count %3")
                                        .arg(name(index)).arg(indices[k]).arg(a.count));
    }
    const size_t elementBytes = size_t(components * componentBytes);
    const unsigned char *vp = viewData(a.sparse.values.bufferView, size_t(a.sparse.values.byteOffset), count,
                                       elementBytes, stride, name(index) + QStringLiteral(" sparse values"));
    values.resize(count * size_t(components));
    for (size_t k = 0; k < count; ++k)
        for (int c = 0; c < components; ++c)
            values[k * size_t(components) + size_t(c)] =
                componentAsFloat(vp + k * elementBytes + size_t(c * componentBytes), a.componentType, a.normalized);
    // A base buffer view under the sparse values is allowed by glTF; callers wanting only
    // stored pairs get them when there is none.
    return a.bufferView < 0;
}

std::vector<uint32_t> AccessorReader::indices(int index) const
{
    const tinygltf::Accessor &a = accessor(index);
    const int bytes = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
    if (a.type != TINYGLTF_TYPE_SCALAR || !isIndexType(a.componentType))
        throw FileError(m_path, QStringLiteral("%1 is used as indices but is not a scalar of unsigned integers").arg(name(index)));
    std::vector<uint32_t> out(a.count);
    if (a.bufferView >= 0) {
        size_t stride = 0;
        const unsigned char *p = viewData(a.bufferView, a.byteOffset, a.count, size_t(bytes), stride, name(index));
        for (size_t i = 0; i < a.count; ++i)
            out[i] = componentAsIndex(p + i * stride, a.componentType);
    }
    return out;
}

}  // namespace aubs::avatar
