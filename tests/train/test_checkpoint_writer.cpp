// The outputs of training. The .pth writer: what it writes reads back through core/infer's checkpoint reader (its
// allow-listed unpickler) tensor for tensor, runs as the same GRUNetPack (PyTorch's outputs of
// tests/data/infer), has torch.save's layout (stored entries, data on 64-byte boundaries), and
// never leaves a fragment in place of the output. tools/train/check_torch_load.py checks the same
// file with PyTorch itself (weights_only=True): set AUBS_CHECKPOINT_OUT=FILE to keep it. The
// .aubsmodel manifest beside it loads through core/infer's model loader and keeps the training's
// record.

#include "core/infer/gru_network.h"
#include "core/infer/model.h"
#include "core/infer/torch_checkpoint.h"
#include "core/io/file_error.h"
#include "core/train/model_manifest_writer.h"
#include "core/train/torch_checkpoint_writer.h"
#include "infer/fixtures.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>
#include <unzip.h>

using namespace aubs;
using namespace aubs::infer;

namespace {

// The GRUNetPack weights of a state_dict (Eigen, column-major), as the model loader builds them.
GruWeights weightsOf(const StateDict &d)
{
    auto matrix = [&](const char *k) {
        const Tensor &t = *d.find(QLatin1String(k));
        return Eigen::MatrixXf(Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            t.values.data(), t.shape[0], t.shape[1]));
    };
    auto vector = [&](const char *k) {
        const Tensor &t = *d.find(QLatin1String(k));
        return Eigen::VectorXf(Eigen::Map<const Eigen::VectorXf>(t.values.data(), t.shape[0]));
    };
    return {matrix("gru.weight_ih_l0"), matrix("gru.weight_hh_l0"), matrix("linear.weight"),
            vector("gru.bias_ih_l0"), vector("gru.bias_hh_l0"), vector("linear.bias")};
}

quint32 le(const QByteArray &b, qsizetype at, int bytes)
{
    quint32 v = 0;
    for (int i = 0; i < bytes; ++i)
        v |= quint32(quint8(b[at + i])) << (8 * i);
    return v;
}

}  // namespace

class TestCheckpointWriter : public QObject {
    Q_OBJECT

private slots:
    void roundTripsThroughTheReader()
    {
        const StateDict original = readTorchCheckpoint(test::dataPath(QStringLiteral("infer/gru_h128.pth")));
        QTemporaryDir tmp;
        const QString out = tmp.filePath(QStringLiteral("GRUNetPack_RMSELoss_whole.pth"));
        train::writeGruCheckpoint(out, weightsOf(original));
        if (const QString keep = qEnvironmentVariable("AUBS_CHECKPOINT_OUT"); !keep.isEmpty()) {
            QFile::remove(keep);
            QVERIFY(QFile::copy(out, keep));
        }
        const StateDict back = readTorchCheckpoint(out);
        QCOMPARE(back.keys(), original.keys());  // the paper's keys, in GRUNetPack's order
        for (const auto &[key, t] : original.tensors) {
            QCOMPARE(back.find(key)->shape, t.shape);
            QVERIFY2(back.find(key)->values == t.values, qPrintable(key));  // bit for bit
        }
        // It runs as the paper's model and gives PyTorch's outputs.
        const Model model = loadModel(out);
        QCOMPARE(model.network->architecture(), QStringLiteral("GRUNetPack"));
        const auto inputs = test::fixtureInputs();
        const auto outputs = model.network->predict(test::pointers(inputs), 1);
        const QJsonArray expected = test::fixtureIndex().value(QLatin1String("models")).toArray()[0][QLatin1String("outputs")].toArray();
        for (size_t i = 0; i < inputs.size(); ++i)
            QVERIFY(test::maxAbsDiff(outputs[i], test::readFrames(expected[qsizetype(i)].toString(), 52)) < 1e-5f);
    }

    void hasTorchSavesLayout()
    {
        const train::TensorList tensors = {{QStringLiteral("a.weight"), {{3, 2}, {1, 2, 3, 4, 5, 6}}},
                                           {QStringLiteral("a.bias"), {{3}, {7, 8, 9}}},
                                           {QStringLiteral("big"), {{70000}, std::vector<float>(70000, 0.5f)}}};
        const QByteArray bytes = train::torchCheckpointBytes(tensors);
        QTemporaryDir tmp;
        const QString path = tmp.filePath(QStringLiteral("t.pth"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size());
        f.close();
        // minizip (an independent reader) lists the entries, stored, in torch.save's order.
        unzFile z = unzOpen64(QFile::encodeName(path).constData());
        QVERIFY(z);
        QStringList names;
        for (int rc = unzGoToFirstFile(z); rc == UNZ_OK; rc = unzGoToNextFile(z)) {
            unz_file_info64 info;
            char name[256];
            QCOMPARE(unzGetCurrentFileInfo64(z, &info, name, sizeof name, nullptr, 0, nullptr, 0), UNZ_OK);
            QCOMPARE(info.compression_method, 0ul);
            names << QString::fromUtf8(name);
            // The data start on a 64-byte boundary (local header 30 bytes + name + extra).
            const qsizetype central = qsizetype(unzGetOffset64(z));  // this entry's directory record
            QCOMPARE(le(bytes, central, 4), 0x02014b50u);
            const qsizetype local = qsizetype(le(bytes, central + 42, 4));
            QCOMPARE(le(bytes, local, 4), 0x04034b50u);
            const qsizetype data = local + 30 + qsizetype(le(bytes, local + 26, 2)) + qsizetype(le(bytes, local + 28, 2));
            QCOMPARE(data % 64, 0);
            QCOMPARE(unzOpenCurrentFile(z), UNZ_OK);
            QByteArray content(qsizetype(info.uncompressed_size), Qt::Uninitialized);
            QCOMPARE(unzReadCurrentFile(z, content.data(), unsigned(content.size())), int(content.size()));
            QCOMPARE(unzCloseCurrentFile(z), UNZ_OK);  // CRC checked
            QCOMPARE(content, bytes.mid(data, content.size()));
        }
        unzClose(z);
        QCOMPARE(names, QStringList({"archive/data.pkl", "archive/byteorder", "archive/data/0", "archive/data/1",
                                     "archive/data/2", "archive/version"}));
        const StateDict back = readTorchCheckpoint(path);
        QCOMPARE(back.find(QStringLiteral("a.weight"))->values, (std::vector<float>{1, 2, 3, 4, 5, 6}));
        QCOMPARE(back.find(QStringLiteral("big"))->shape, (std::vector<qint64>{70000}));  // BININT (J) sizes
        QCOMPARE(back.find(QStringLiteral("big"))->values.back(), 0.5f);
    }

    void manifestLoadsAndKeepsTheRecord()
    {
        const StateDict original = readTorchCheckpoint(test::dataPath(QStringLiteral("infer/gru_h128.pth")));
        QTemporaryDir tmp;
        train::writeGruCheckpoint(tmp.filePath(QStringLiteral("m.pth")), weightsOf(original));
        train::TrainedModel m;
        m.name = QStringLiteral("GRUNetPack H=128 test");
        m.weightsFile = QStringLiteral("m.pth");
        m.training.dataKind = QStringLiteral("pairs");
        m.training.dataSources = {QStringLiteral("/data/pairs")};
        m.training.splitSource = QStringLiteral("paper");
        m.training.splitOptions.seed = 18446744073709551615ull;
        m.training.split = {{QStringLiteral("a!x!s")}, {QStringLiteral("b!x!s")}, {QStringLiteral("c!x!s")}};
        m.training.hyperparameters = {{QStringLiteral("hidden"), 128}, {QStringLiteral("loss"), QStringLiteral("rmse")}};
        m.training.epochs = {QJsonObject{{QStringLiteral("epoch"), 1}, {QStringLiteral("train_loss"), 0.5}}};
        m.training.keptEpoch = 1;
        m.training.keptRule = QStringLiteral("best validation loss");
        m.training.testMetrics = {{QStringLiteral("r2"), 0.93}};
        m.training.seconds = 12.5;
        const QString path = tmp.filePath(QStringLiteral("m.aubsmodel"));
        train::writeModelManifest(path, m);

        // core/infer reads it as any manifest: the paper's inputs and outputs, the checkpoint beside it.
        const Model model = loadModel(path);
        QCOMPARE(model.info.name, m.name);
        QCOMPARE(model.info.architecture, QStringLiteral("GRUNetPack"));
        QCOMPARE(model.info.inputChannels, modelFromCheckpoint(tmp.filePath(QStringLiteral("m.pth"))).info.inputChannels);
        QCOMPARE(model.info.outputChannels.size(), 52);
        QCOMPARE(model.info.inputScale, 0.2f);
        QCOMPARE(model.info.movingAverageWindow, 6);
        const auto inputs = test::fixtureInputs();
        QVERIFY(model.network->predictOne(inputs[0]) == loadModel(tmp.filePath(QStringLiteral("m.pth"))).network->predictOne(inputs[0]));

        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject training = QJsonDocument::fromJson(f.readAll()).object().value(QLatin1String("training")).toObject();
        const QJsonObject split = training.value(QLatin1String("split")).toObject();
        QCOMPARE(train::splitFromJson(QJsonDocument(split).toJson(), path), m.training.split);
        QCOMPARE(split.value(QLatin1String("seed")).toString(), QStringLiteral("18446744073709551615"));
        QCOMPARE(split.value(QLatin1String("fractions")).toArray().size(), 3);
        QCOMPARE(training.value(QLatin1String("hyperparameters")).toObject(), m.training.hyperparameters);
        QCOMPARE(training.value(QLatin1String("epochs")).toArray(), m.training.epochs);
        QCOMPARE(training.value(QLatin1String("kept_epoch")).toInt(), 1);
        QCOMPARE(training.value(QLatin1String("test_metrics")).toObject().value(QLatin1String("r2")).toDouble(), 0.93);
        QCOMPARE(training.value(QLatin1String("data")).toObject().value(QLatin1String("folders")).toArray().size(), 1);
        QCOMPARE(training.value(QLatin1String("seconds")).toDouble(), 12.5);
    }

    void badTensorsAndBadPathsAreRefused()
    {
        QTemporaryDir tmp;
        const QString path = tmp.filePath(QStringLiteral("m.pth"));
        QString e = test::errorOf([&] { train::writeTorchCheckpoint(path, {{QStringLiteral("w"), {{2, 2}, {1, 2, 3}}}}); });
        QVERIFY2(e.startsWith(path) && e.contains(QLatin1String("holds 3 values")), qPrintable(e));
        QVERIFY(!QFile::exists(path));
        e = test::errorOf([&] {
            train::writeTorchCheckpoint(path, {{QStringLiteral("w"), {{1}, {1}}}, {QStringLiteral("w"), {{1}, {2}}}});
        });
        QVERIFY2(e.contains(QLatin1String("twice")), qPrintable(e));
        // A folder in the way, and an existing checkpoint kept whole when the write fails.
        QVERIFY(QDir(tmp.path()).mkdir(QStringLiteral("dir.pth")));
        QVERIFY(test::errorOf([&] { train::writeTorchCheckpoint(tmp.filePath(QStringLiteral("dir.pth")), {}); }).contains(QLatin1String("dir.pth")));
        const QString missing = tmp.filePath(QStringLiteral("no/such/folder/m.pth"));
        QVERIFY(test::errorOf([&] { train::writeTorchCheckpoint(missing, {}); }).startsWith(missing));
    }
};

QTEST_GUILESS_MAIN(TestCheckpointWriter)
#include "test_checkpoint_writer.moc"
