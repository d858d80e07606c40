#include "core/infer/model.h"

#include "core/infer/baseline_model_json.h"
#include "core/infer/feedforward_network.h"
#include "core/infer/gru_network.h"
#include "core/infer/torch_checkpoint.h"
#include "core/io/file_error.h"
#include "core/model/name_normaliser.h"
#include "core/model/vocabulary.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace aubs::infer {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::infer::Model)
};

const QString kBuiltin = QStringLiteral(":builtin:facs_to_arkit_baseline.json");

QString shapeText(const std::vector<qint64> &shape)
{
    QStringList parts;
    for (qint64 s : shape)
        parts << QString::number(s);
    return QLatin1Char('(') + parts.join(QStringLiteral(", ")) + QLatin1Char(')');
}

const Tensor &require(const StateDict &dict, const QString &key, int dims)
{
    const Tensor *t = dict.find(key);
    if (!t)
        throw FileError(dict.path, Text::tr("the state_dict has no %1 (its keys: %2)").arg(key, dict.keys().join(QStringLiteral(", "))));
    if (int(t->shape.size()) != dims)
        throw FileError(dict.path, Text::tr("%1 has shape %2, expected %3 dimensions").arg(key, shapeText(t->shape)).arg(dims));
    return *t;
}

Eigen::MatrixXf matrix(const StateDict &dict, const QString &key)
{
    const Tensor &t = require(dict, key, 2);
    return Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
        t.values.data(), Eigen::Index(t.shape[0]), Eigen::Index(t.shape[1]));
}

Eigen::VectorXf vector(const StateDict &dict, const QString &key)
{
    const Tensor &t = require(dict, key, 1);
    return Eigen::Map<const Eigen::VectorXf>(t.values.data(), Eigen::Index(t.shape[0]));
}

// The paper's code names checkpoints "<Model>_<Loss>_<voice>.pth".
QString architectureFromFileName(const QString &path)
{
    const QString base = QFileInfo(path).completeBaseName();
    QString best;
    for (const QString &a : knownArchitectures())
        if (base.startsWith(a) && a.size() > best.size() &&
            (base.size() == a.size() || !base.at(a.size()).isLetterOrNumber()))
            best = a;
    return best;
}

std::shared_ptr<const Network> networkFromStateDict(const StateDict &dict, const QString &architecture)
{
    try {
        if (architecture == QLatin1String("FCNet")) {
            std::vector<AffineLayer> layers;
            for (const char *name : {"linear1", "linear2", "out"}) {
                const QString n = QString::fromLatin1(name);
                layers.push_back({matrix(dict, n + QLatin1String(".weight")), vector(dict, n + QLatin1String(".bias"))});
            }
            return std::make_shared<FeedForwardNetwork>(architecture, std::move(layers), OutputActivation::Relu);
        }
        for (const QString &unsupported : {QStringLiteral("gru.weight_ih_l1"), QStringLiteral("gru.weight_ih_l0_reverse")})
            if (dict.find(unsupported))
                throw FileError(dict.path, Text::tr("%1: only one unidirectional GRU layer (the paper's models) is supported").arg(unsupported));
        GruWeights w{matrix(dict, QStringLiteral("gru.weight_ih_l0")), matrix(dict, QStringLiteral("gru.weight_hh_l0")),
                     matrix(dict, QStringLiteral("linear.weight")), vector(dict, QStringLiteral("gru.bias_ih_l0")),
                     vector(dict, QStringLiteral("gru.bias_hh_l0")), vector(dict, QStringLiteral("linear.bias"))};
        return std::make_shared<GruNetwork>(architecture, w, architecture != QLatin1String("GRUNetNeg"));
    } catch (const std::invalid_argument &e) {
        throw FileError(dict.path, Text::tr("%1 weights do not fit together: %2").arg(architecture, QString::fromUtf8(e.what())));
    }
}

// The paper's outputs: the 52 blend shapes, or (output_size=61, the code's default) the 52 and
// the 9 rotations of Live Link Face.
QStringList defaultOutputs(int count, const QString &path)
{
    if (count == 52)
        return vocab::arkitLiveLinkOrder();
    if (count == 61)
        return vocab::arkitLiveLinkOrder() + vocab::rotationChannels();
    throw FileError(path, Text::tr("the model has %1 outputs; a checkpoint names none, so only the paper's 52 (or 61 with "
                             "rotations) are understood: describe other outputs in a .aubsmodel manifest").arg(count));
}

[[noreturn]] void manifestError(const QString &path, const QString &message)
{
    throw FileError(path, Text::tr("manifest: %1").arg(message));
}

QStringList stringList(const QJsonValue &v, const QString &path, const QString &field)
{
    if (!v.isArray())
        manifestError(path, Text::tr("%1 must be an array of names").arg(field));
    QStringList out;
    for (const QJsonValue &e : v.toArray()) {
        if (!e.isString())
            manifestError(path, Text::tr("%1 must hold only strings").arg(field));
        out << e.toString();
    }
    return out;
}

QString canonicalInput(const QString &raw, const QString &path)
{
    const auto au = names::actionUnit(raw);
    if (!au)
        manifestError(path, Text::tr("input channel %1 is not an action unit").arg(raw));
    return *au;
}

QString canonicalOutput(const QString &raw, const QString &path)
{
    const auto bs = names::blendShape(raw);
    if (!bs)
        manifestError(path, Text::tr("output channel %1 is not an ARKit blend shape or rotation").arg(raw));
    return *bs;
}

// The linear map of a LinearMap manifest: "map": {"jawOpen": {"weights": {"AU26_r": 1.0}}}.
std::shared_ptr<const Network> linearMap(const QJsonObject &map, const ModelInfo &info, bool clamp, const QString &path)
{
    AffineLayer layer{Eigen::MatrixXf::Zero(info.outputChannels.size(), info.inputChannels.size()),
                      Eigen::VectorXf::Zero(info.outputChannels.size())};
    for (auto it = map.begin(); it != map.end(); ++it) {
        const int row = int(info.outputChannels.indexOf(canonicalOutput(it.key(), path)));
        if (row < 0)
            manifestError(path, Text::tr("map entry %1 is not among the outputs").arg(it.key()));
        const QJsonObject weights = it.value().toObject().value(QLatin1String("weights")).toObject();
        if (weights.isEmpty())
            manifestError(path, Text::tr("map entry %1 has no \"weights\" object").arg(it.key()));
        for (auto w = weights.begin(); w != weights.end(); ++w) {
            const int col = int(info.inputChannels.indexOf(canonicalInput(w.key(), path)));
            if (col < 0)
                manifestError(path, Text::tr("map entry %1 uses %2, which is not an input").arg(it.key(), w.key()));
            if (!w.value().isDouble())
                manifestError(path, Text::tr("map entry %1: the weight of %2 is not a number").arg(it.key(), w.key()));
            layer.weight(row, col) = float(w.value().toDouble());
        }
    }
    return std::make_shared<FeedForwardNetwork>(QStringLiteral("LinearMap"), std::vector<AffineLayer>{layer},
                                                clamp ? OutputActivation::Clamp01 : OutputActivation::None);
}

}  // namespace

QString ModelInfo::provenance() const
{
    return Text::tr("%1 (%2) from %3").arg(name, architecture, sourcePath);
}

QStringList knownArchitectures()
{
    return {QStringLiteral("GRUNetPack"), QStringLiteral("GRUNet"), QStringLiteral("GRUNetNeg"), QStringLiteral("FCNet"),
            QStringLiteral("LinearMap")};
}

// The network of a .pth with its architecture: requested, else from the file name, else from the keys.
static std::shared_ptr<const Network> checkpointNetwork(const QString &path, const QString &requested)
{
    const StateDict dict = readTorchCheckpoint(path);
    QString architecture = requested.isEmpty() ? architectureFromFileName(path) : requested;
    if (architecture.isEmpty())
        architecture = dict.find(QStringLiteral("linear1.weight")) ? QStringLiteral("FCNet") : QStringLiteral("GRUNetPack");
    if (!knownArchitectures().contains(architecture) || architecture == QLatin1String("LinearMap"))
        throw FileError(path, Text::tr("architecture %1 is not one of GRUNetPack, GRUNet, GRUNetNeg, FCNet").arg(architecture));
    return networkFromStateDict(dict, architecture);
}

Model modelFromCheckpoint(const QString &path, const QString &requested)
{
    Model model;
    model.network = checkpointNetwork(path, requested);
    const QString architecture = model.network->architecture();
    ModelInfo &info = model.info;
    info.architecture = architecture;
    info.sourcePath = QFileInfo(path).absoluteFilePath();
    info.name = QFileInfo(path).completeBaseName();
    if (const auto *gru = dynamic_cast<const GruNetwork *>(model.network.get()))
        info.description = Text::tr("%1, GRU hidden size %2, read from a PyTorch state_dict").arg(architecture).arg(gru->hiddenSize());
    else
        info.description = Text::tr("%1, read from a PyTorch state_dict").arg(architecture);
    if (model.network->inputSize() != int(vocab::openFaceIntensityAus().size()))
        throw FileError(path, Text::tr("the model takes %1 inputs; a checkpoint names none, so only the paper's 17 OpenFace "
                                 "intensities are understood: describe other inputs in a .aubsmodel manifest")
                                  .arg(model.network->inputSize()));
    info.inputChannels = vocab::openFaceIntensityAus();
    info.outputChannels = defaultOutputs(model.network->outputSize(), path);
    return model;
}

Model modelFromManifestJson(const QByteArray &json, const QString &path)
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
    if (doc.isNull())
        manifestError(path, Text::tr("JSON error at byte %1: %2").arg(error.offset).arg(error.errorString()));
    const QJsonObject root = doc.object();
    if (root.value(QLatin1String("format")).toString() != QLatin1String("aubsmodel"))
        manifestError(path, Text::tr("\"format\" must be \"aubsmodel\""));
    if (root.value(QLatin1String("version")).toInt() != 1)
        manifestError(path, Text::tr("only \"version\": 1 is understood"));

    ModelInfo info;
    info.architecture = root.value(QLatin1String("architecture")).toString();
    if (!knownArchitectures().contains(info.architecture))
        manifestError(path, Text::tr("\"architecture\" %1 is not one of %2")
                                .arg(info.architecture, knownArchitectures().join(QStringLiteral(", "))));
    info.sourcePath = path.startsWith(QLatin1Char(':')) ? path : QFileInfo(path).absoluteFilePath();
    info.name = root.value(QLatin1String("name")).toString(QFileInfo(path).completeBaseName());
    info.description = root.value(QLatin1String("description")).toString();
    if (root.contains(QLatin1String("sources")))
        info.sources = stringList(root.value(QLatin1String("sources")), path, QStringLiteral("sources"));
    info.rateHz = root.value(QLatin1String("rate_hz")).toDouble(60.0);

    const QJsonObject input = root.value(QLatin1String("input")).toObject();
    for (const QString &c : stringList(input.value(QLatin1String("channels")), path, QStringLiteral("input.channels")))
        info.inputChannels << canonicalInput(c, path);
    info.inputScale = float(input.value(QLatin1String("scale")).toDouble(0.2));
    const QString pre = input.value(QLatin1String("preprocessing")).toString(QStringLiteral("moving_average"));
    if (pre == QLatin1String("moving_average"))
        info.preprocessing = Preprocessing::MovingAverage;
    else if (pre == QLatin1String("none"))
        info.preprocessing = Preprocessing::None;
    else
        manifestError(path, Text::tr("input.preprocessing %1 is not \"moving_average\" or \"none\"").arg(pre));
    info.movingAverageWindow = input.value(QLatin1String("window")).toInt(6);
    if (info.movingAverageWindow < 1)
        manifestError(path, Text::tr("input.window must be at least 1"));

    const QJsonObject output = root.value(QLatin1String("output")).toObject();
    for (const QString &c : stringList(output.value(QLatin1String("channels")), path, QStringLiteral("output.channels")))
        info.outputChannels << canonicalOutput(c, path);
    const QJsonArray clamp = output.value(QLatin1String("clamp")).toArray();
    const bool clamped = !clamp.isEmpty();
    if (clamped && (clamp.size() != 2 || clamp[0].toDouble() != 0.0 || clamp[1].toDouble() != 1.0))
        manifestError(path, Text::tr("output.clamp supports only [0, 1]"));

    Model model;
    if (info.architecture == QLatin1String("LinearMap")) {
        model.network = linearMap(root.value(QLatin1String("map")).toObject(), info, clamped, path);
    } else {
        const QString weights = root.value(QLatin1String("weights")).toString();
        if (weights.isEmpty())
            manifestError(path, Text::tr("\"weights\" must name the .pth checkpoint"));
        if (clamped)
            manifestError(path, Text::tr("output.clamp is only for LinearMap models (the paper's networks are not clamped)"));
        const QString weightsPath = QDir(QFileInfo(path).absolutePath()).filePath(weights);
        model.network = checkpointNetwork(weightsPath, info.architecture);
    }
    if (model.network->inputSize() != info.inputChannels.size())
        manifestError(path, Text::tr("input.channels names %1 channels, the network takes %2")
                                .arg(info.inputChannels.size()).arg(model.network->inputSize()));
    if (model.network->outputSize() != info.outputChannels.size())
        manifestError(path, Text::tr("output.channels names %1 channels, the network gives %2")
                                .arg(info.outputChannels.size()).arg(model.network->outputSize()));
    model.info = std::move(info);
    return model;
}

Model modelFromManifest(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw FileError(path, Text::tr("cannot open: %1").arg(f.errorString()));
    constexpr qint64 kMaxManifestBytes = 16 << 20;
    if (f.size() > kMaxManifestBytes)
        throw FileError(path, Text::tr("a manifest of %1 bytes is too large").arg(f.size()));
    return modelFromManifestJson(f.readAll(), path);
}

Model baselineModel()
{
    return modelFromManifestJson(QByteArray(kBaselineModelJson), kBuiltin);
}

Model loadModel(const QString &spec, const QString &architecture)
{
    if (spec == QLatin1String("baseline"))
        return baselineModel();
    const QString suffix = QFileInfo(spec).suffix().toLower();
    if (suffix == QLatin1String("aubsmodel") || suffix == QLatin1String("json"))
        return modelFromManifest(spec);
    return modelFromCheckpoint(spec, architecture);
}

}  // namespace aubs::infer
