#pragma once
// PyTorch checkpoints as torch.save(model.state_dict()) writes them, so that
// torch.load(path, weights_only=True) gives the paper's GRUNetPack its state_dict back, and
// core/infer/torch_checkpoint.h reads them like any other .pth.
//
// The file is a zip of stored (uncompressed) entries: <archive>/data.pkl, the state_dict as a
// pickle of protocol 2 (an OrderedDict of torch._utils._rebuild_tensor_v2 calls whose storages
// are persistent ids ('storage', torch.FloatStorage, key, 'cpu', numel)), <archive>/byteorder
// ("little"), one raw little-endian float32 storage per tensor in <archive>/data/<n>, and
// <archive>/version ("3"). As PyTorch's writer does, every entry's data starts on a 64-byte
// boundary (padding in the local header's extra field), which is why this writes the zip
// itself: minizip's writer cannot place data. The state_dict's _metadata attribute (module
// versions) is not written: load_state_dict does not need it for GRU and Linear.

#include "core/infer/gru_network.h"
#include "core/infer/torch_checkpoint.h"

#include <QByteArray>
#include <QString>
#include <utility>
#include <vector>

namespace aubs::train {

using TensorList = std::vector<std::pair<QString, infer::Tensor>>;

// The bytes of the checkpoint (see above). Throws std::invalid_argument for a tensor whose
// values do not match its shape, a key given twice, or a file past the zip format's 4 GiB.
QByteArray torchCheckpointBytes(const TensorList &tensors, const QString &archive = QStringLiteral("archive"));

// Writes them atomically (core/io/atomic_write.h). Throws FileError.
void writeTorchCheckpoint(const QString &path, const TensorList &tensors);

// GRUNetPack's state_dict in the paper's key order: gru.weight_ih_l0 (3H x I), gru.weight_hh_l0
// (3H x H), gru.bias_ih_l0, gru.bias_hh_l0 (3H), linear.weight (O x H), linear.bias (O), values
// in PyTorch's row-major order.
TensorList gruStateDict(const infer::GruWeights &weights);
void writeGruCheckpoint(const QString &path, const infer::GruWeights &weights);

}  // namespace aubs::train
