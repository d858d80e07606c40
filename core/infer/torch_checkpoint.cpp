#include "core/infer/torch_checkpoint.h"

#include "core/infer/state_dict_pickle.h"
#include "core/infer/zip_archive.h"
#include "core/io/file_error.h"

#include <QCoreApplication>
#include <QHash>
#include <QStringList>
#include <bit>
#include <cstring>

namespace aubs::infer {

static_assert(std::endian::native == std::endian::little, "storages are read as little-endian");

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::infer::TorchCheckpoint)
};

constexpr qint64 kMaxPickleBytes = 64LL << 20;    // a state_dict's pickle is a few kB
constexpr qint64 kMaxStorageBytes = 1LL << 30;    // 1 GiB: far beyond any model the studio runs

QString shapeText(const std::vector<qint64> &shape)
{
    QStringList parts;
    for (qint64 s : shape)
        parts << QString::number(s);
    return QLatin1Char('(') + parts.join(QStringLiteral(", ")) + QLatin1Char(')');
}

// The archive's folder: every entry lives under "<archive>/", the one holding data.pkl.
QString archivePrefix(const ZipArchive &zip)
{
    for (const QString &name : zip.entryNames())
        if (name.endsWith(QLatin1String("/data.pkl")) && name.count(QLatin1Char('/')) == 1)
            return name.left(name.size() - int(qstrlen("data.pkl")));
    throw FileError(zip.path(), Text::tr("zip archive without <archive>/data.pkl: not a PyTorch checkpoint"));
}

struct Storage {
    int elementSize = 4;
    bool isDouble = false;
    QByteArray bytes;
};

Storage loadStorage(const ZipArchive &zip, const QString &prefix, const StorageRef &ref, const QString &key)
{
    Storage s;
    if (ref.type == QLatin1String("FloatStorage")) {
        s.elementSize = 4;
    } else if (ref.type == QLatin1String("DoubleStorage")) {
        s.elementSize = 8;
        s.isDouble = true;
    } else {
        throw FileError(zip.path(), Text::tr("tensor %1 has dtype %2; float32 or float64 expected").arg(key, ref.type));
    }
    const QString entry = prefix + QLatin1String("data/") + ref.key;
    if (!zip.contains(entry))
        throw FileError(zip.path(), Text::tr("tensor %1: storage entry %2 is missing").arg(key, entry));
    const qint64 expected = ref.numel * s.elementSize;
    if (ref.numel > kMaxStorageBytes / s.elementSize)
        throw FileError(zip.path(), Text::tr("tensor %1: storage of %2 elements exceeds the 1 GiB limit").arg(key).arg(ref.numel));
    if (zip.declaredSize(entry) != expected)
        throw FileError(zip.path(), Text::tr("tensor %1: storage entry %2 has %3 bytes, the pickle says %4 elements (%5 bytes)")
                                        .arg(key, entry).arg(zip.declaredSize(entry)).arg(ref.numel).arg(expected));
    s.bytes = zip.read(entry, expected);
    return s;
}

Tensor materialise(const TensorRef &ref, const Storage &storage, const QString &key, const QString &path)
{
    qint64 numel = 1;
    for (qint64 d : ref.size) {
        if (d < 0)
            throw FileError(path, Text::tr("tensor %1 has a negative dimension %2").arg(key, shapeText(ref.size)));
        if (d > 0 && numel > kMaxStorageBytes / d)
            throw FileError(path, Text::tr("tensor %1 of shape %2 is too large").arg(key, shapeText(ref.size)));
        numel *= d;
    }
    // Contiguous C order: stride[i] is the product of the later sizes (ignored where size is 1).
    qint64 expectedStride = 1;
    for (size_t i = ref.size.size(); i-- > 0;) {
        if (ref.size[i] > 1 && ref.stride[i] != expectedStride)
            throw FileError(path, Text::tr("tensor %1 of shape %2 has strides %3: only contiguous tensors are read")
                                      .arg(key, shapeText(ref.size), shapeText(ref.stride)));
        expectedStride *= ref.size[i];
    }
    if (ref.offset < 0 || ref.offset + numel > ref.storage.numel)
        throw FileError(path, Text::tr("tensor %1 of shape %2 at offset %3 reaches outside its storage of %4 elements")
                                  .arg(key, shapeText(ref.size)).arg(ref.offset).arg(ref.storage.numel));
    Tensor t;
    t.shape = ref.size;
    t.values.resize(size_t(numel));
    const char *base = storage.bytes.constData() + ref.offset * storage.elementSize;
    if (storage.isDouble) {
        for (qint64 i = 0; i < numel; ++i) {
            double v;
            std::memcpy(&v, base + i * 8, 8);
            t.values[size_t(i)] = float(v);
        }
    } else if (numel > 0) {
        std::memcpy(t.values.data(), base, size_t(numel) * 4);
    }
    return t;
}

}  // namespace

const Tensor *StateDict::find(const QString &key) const
{
    for (const auto &[k, t] : tensors)
        if (k == key)
            return &t;
    return nullptr;
}

QStringList StateDict::keys() const
{
    QStringList out;
    for (const auto &kv : tensors)
        out << kv.first;
    return out;
}

StateDict readTorchCheckpoint(const QString &path)
{
    const ZipArchive zip(path);
    const QString prefix = archivePrefix(zip);
    const QString byteorder = prefix + QLatin1String("byteorder");
    if (zip.contains(byteorder)) {
        const QByteArray order = zip.read(byteorder, 16).trimmed();
        if (order != "little")
            throw FileError(path, Text::tr("%1 says %2; only little-endian checkpoints are read")
                                      .arg(byteorder, QString::fromLatin1(order)));
    }
    const QString pickleEntry = prefix + QLatin1String("data.pkl");
    const auto refs = unpickleStateDict(zip.read(pickleEntry, kMaxPickleBytes), path, pickleEntry);

    StateDict dict;
    dict.path = path;
    QHash<QString, Storage> storages;  // tensors may share a storage
    for (const auto &[key, ref] : refs) {
        auto it = storages.find(ref.storage.key);
        if (it == storages.end())
            it = storages.insert(ref.storage.key, loadStorage(zip, prefix, ref.storage, key));
        else if (ref.storage.numel * it->elementSize != it->bytes.size())
            throw FileError(path, Text::tr("tensor %1: storage %2 is described with two different sizes").arg(key, ref.storage.key));
        dict.tensors.emplace_back(key, materialise(ref, *it, key, path));
    }
    return dict;
}

}  // namespace aubs::infer
