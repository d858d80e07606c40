#include "core/train/torch_checkpoint_writer.h"

#include "core/io/atomic_write.h"
#include "core/io/file_error.h"

#include <QSet>
#include <bit>
#include <cstring>
#include <stdexcept>
#include <zlib.h>

namespace aubs::train {

static_assert(std::endian::native == std::endian::little, "storages are written as little-endian");

namespace {

void appendLe(QByteArray &out, quint64 v, int bytes)
{
    for (int i = 0; i < bytes; ++i)
        out.append(char((v >> (8 * i)) & 0xff));
}

// The few pickle opcodes a state_dict needs (protocol 2, as torch.save writes it; no memo).
class Pickle {
public:
    Pickle() { m_out.append("\x80\x02", 2); }  // PROTO 2
    void global(const char *module, const char *name)
    {
        m_out.append('c').append(module).append('\n').append(name).append('\n');
    }
    void mark() { m_out.append('('); }
    void tuple() { m_out.append('t'); }  // TUPLE: everything since the MARK
    void emptyTuple() { m_out.append(')'); }
    void reduce() { m_out.append('R'); }
    void setItems() { m_out.append('u'); }
    void persistentId() { m_out.append('Q'); }  // BINPERSID
    void newFalse() { m_out.append('\x89'); }
    void stop() { m_out.append('.'); }
    void string(const QString &s)
    {
        const QByteArray utf8 = s.toUtf8();
        m_out.append('X');  // BINUNICODE
        appendLe(m_out, quint64(utf8.size()), 4);
        m_out.append(utf8);
    }
    void integer(qint64 v)
    {
        if (v >= 0 && v < 256) {
            m_out.append('K');  // BININT1
            appendLe(m_out, quint64(v), 1);
        } else if (v >= 0 && v < 65536) {
            m_out.append('M');  // BININT2
            appendLe(m_out, quint64(v), 2);
        } else if (v >= INT32_MIN && v <= INT32_MAX) {
            m_out.append('J');  // BININT, signed
            appendLe(m_out, quint64(quint32(qint32(v))), 4);
        } else {
            m_out.append('\x8a').append('\x08');  // LONG1, 8 bytes two's complement
            appendLe(m_out, quint64(v), 8);
        }
    }
    void intTuple(const std::vector<qint64> &values)
    {
        mark();
        for (qint64 v : values)
            integer(v);
        tuple();
    }
    const QByteArray &bytes() const { return m_out; }

private:
    QByteArray m_out;
};

QByteArray statePickle(const TensorList &tensors)
{
    Pickle p;
    p.global("collections", "OrderedDict");
    p.emptyTuple();
    p.reduce();
    p.mark();
    for (size_t i = 0; i < tensors.size(); ++i) {
        const auto &[key, t] = tensors[i];
        p.string(key);
        p.global("torch._utils", "_rebuild_tensor_v2");
        p.mark();
        // The storage: persistent id ('storage', torch.FloatStorage, '<n>', 'cpu', numel).
        p.mark();
        p.string(QStringLiteral("storage"));
        p.global("torch", "FloatStorage");
        p.string(QString::number(i));
        p.string(QStringLiteral("cpu"));
        p.integer(t.numel());
        p.tuple();
        p.persistentId();
        p.integer(0);  // storage offset
        p.intTuple(t.shape);
        std::vector<qint64> stride(t.shape.size());
        qint64 s = 1;
        for (size_t d = t.shape.size(); d-- > 0;) {
            stride[d] = s;
            s *= t.shape[d];
        }
        p.intTuple(stride);
        p.newFalse();  // requires_grad
        p.global("collections", "OrderedDict");  // backward hooks: OrderedDict()
        p.emptyTuple();
        p.reduce();
        p.tuple();
        p.reduce();
    }
    p.setItems();
    p.stop();
    return p.bytes();
}

// A zip of stored entries whose data start on 64-byte boundaries.
class StoredZip {
public:
    void add(const QString &name, const QByteArray &data)
    {
        const QByteArray n = name.toUtf8();
        const quint64 offset = quint64(m_out.size());
        const quint64 unpadded = offset + 30 + quint64(n.size()) + 4;  // the extra field's own header
        const quint64 padding = (64 - unpadded % 64) % 64;
        const quint32 crc = quint32(crc32(crc32(0, nullptr, 0), reinterpret_cast<const Bytef *>(data.constData()), uInt(data.size())));
        QByteArray local;
        appendLe(local, 0x04034b50, 4);
        appendLe(local, 10, 2);  // version needed: 1.0, stored
        appendLe(local, 0, 2);   // flags
        appendLe(local, 0, 2);   // method: stored
        appendLe(local, 0, 4);   // time and date: 0, as PyTorch's writer (reproducible files)
        appendLe(local, crc, 4);
        appendLe(local, quint64(data.size()), 4);
        appendLe(local, quint64(data.size()), 4);
        appendLe(local, quint64(n.size()), 2);
        appendLe(local, 4 + padding, 2);
        local.append(n);
        appendLe(local, 0x4246, 2);  // "FB", PyTorch's padding record
        appendLe(local, padding, 2);
        local.append(QByteArray(qsizetype(padding), 'Z'));
        m_out.append(local).append(data);
        checkSize();

        appendLe(m_directory, 0x02014b50, 4);
        appendLe(m_directory, 10, 2);  // made by
        appendLe(m_directory, 10, 2);  // needed
        appendLe(m_directory, 0, 2);
        appendLe(m_directory, 0, 2);
        appendLe(m_directory, 0, 4);
        appendLe(m_directory, crc, 4);
        appendLe(m_directory, quint64(data.size()), 4);
        appendLe(m_directory, quint64(data.size()), 4);
        appendLe(m_directory, quint64(n.size()), 2);
        appendLe(m_directory, 0, 2);  // extra
        appendLe(m_directory, 0, 2);  // comment
        appendLe(m_directory, 0, 2);  // disk
        appendLe(m_directory, 0, 2);  // internal attributes
        appendLe(m_directory, 0, 4);  // external attributes
        appendLe(m_directory, offset, 4);
        m_directory.append(n);
        ++m_entries;
    }
    QByteArray finish()
    {
        const quint64 directoryOffset = quint64(m_out.size());
        m_out.append(m_directory);
        checkSize();
        appendLe(m_out, 0x06054b50, 4);
        appendLe(m_out, 0, 2);
        appendLe(m_out, 0, 2);
        appendLe(m_out, m_entries, 2);
        appendLe(m_out, m_entries, 2);
        appendLe(m_out, quint64(m_directory.size()), 4);
        appendLe(m_out, directoryOffset, 4);
        appendLe(m_out, 0, 2);
        return m_out;
    }

private:
    void checkSize() const
    {
        if (quint64(m_out.size()) >= 0xffffffffull || m_entries >= 0xffff)
            throw std::invalid_argument("the checkpoint exceeds the zip format's 4 GiB / 65,535 entries (no zip64)");
    }
    QByteArray m_out, m_directory;
    quint64 m_entries = 0;
};

infer::Tensor rowMajor(const Eigen::MatrixXf &m)
{
    infer::Tensor t;
    t.shape = {qint64(m.rows()), qint64(m.cols())};
    t.values.resize(size_t(m.size()));
    Eigen::Map<Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(t.values.data(), m.rows(), m.cols()) = m;
    return t;
}

infer::Tensor vector(const Eigen::VectorXf &v)
{
    return {{qint64(v.size())}, std::vector<float>(v.data(), v.data() + v.size())};
}

}  // namespace

QByteArray torchCheckpointBytes(const TensorList &tensors, const QString &archive)
{
    QSet<QString> keys;
    for (const auto &[key, t] : tensors) {
        qint64 numel = 1;
        for (qint64 d : t.shape) {
            if (d < 0)
                throw std::invalid_argument(("tensor " + key + " has a negative dimension").toStdString());
            numel *= d;
        }
        if (numel != t.numel())
            throw std::invalid_argument(("tensor " + key + " holds " + QString::number(t.numel()) +
                                         " values, its shape " + QString::number(numel)).toStdString());
        if (keys.contains(key))
            throw std::invalid_argument(("key " + key + " is given twice").toStdString());
        keys.insert(key);
    }
    StoredZip zip;
    const QString prefix = archive + QLatin1Char('/');
    zip.add(prefix + QStringLiteral("data.pkl"), statePickle(tensors));
    zip.add(prefix + QStringLiteral("byteorder"), QByteArrayLiteral("little"));
    for (size_t i = 0; i < tensors.size(); ++i) {
        const infer::Tensor &t = tensors[i].second;
        zip.add(prefix + QStringLiteral("data/") + QString::number(i),
                QByteArray(reinterpret_cast<const char *>(t.values.data()), qsizetype(t.values.size() * sizeof(float))));
    }
    zip.add(prefix + QStringLiteral("version"), QByteArrayLiteral("3\n"));
    return zip.finish();
}

void writeTorchCheckpoint(const QString &path, const TensorList &tensors)
{
    QByteArray bytes;
    try {
        bytes = torchCheckpointBytes(tensors);
    } catch (const std::invalid_argument &e) {
        throw FileError(path, QString::fromUtf8(e.what()));
    }
    writeFileAtomically(path, bytes);
}

TensorList gruStateDict(const infer::GruWeights &w)
{
    return {{QStringLiteral("gru.weight_ih_l0"), rowMajor(w.weightIh)},
            {QStringLiteral("gru.weight_hh_l0"), rowMajor(w.weightHh)},
            {QStringLiteral("gru.bias_ih_l0"), vector(w.biasIh)},
            {QStringLiteral("gru.bias_hh_l0"), vector(w.biasHh)},
            {QStringLiteral("linear.weight"), rowMajor(w.linearWeight)},
            {QStringLiteral("linear.bias"), vector(w.linearBias)}};
}

void writeGruCheckpoint(const QString &path, const infer::GruWeights &weights)
{
    writeTorchCheckpoint(path, gruStateDict(weights));
}

}  // namespace aubs::train
