#pragma once
// The PyTorch parity fixtures of tests/data/train (made by tools/train/make_training_fixtures.py).

#include "core/train/training_run.h"
#include "test_support.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cstring>

namespace aubs::test {

inline QByteArray trainingFixtureBytes(const QString &name)
{
    QFile f(dataPath(QStringLiteral("train/") + name));
    if (!f.open(QIODevice::ReadOnly))
        qFatal("fixture %s missing", qPrintable(f.fileName()));
    return f.readAll();
}

inline QJsonObject trainingFixtureIndex()
{
    return QJsonDocument::fromJson(trainingFixtureBytes(QStringLiteral("fixtures.json"))).object();
}

// A T x columns row-major file as a columns x T frame matrix (the same bytes).
inline infer::FrameMatrix trainingFrames(const QString &name, int columns)
{
    const QByteArray bytes = trainingFixtureBytes(name);
    infer::FrameMatrix m(columns, bytes.size() / qsizetype(sizeof(float)) / columns);
    std::memcpy(m.data(), bytes.constData(), size_t(m.size()) * sizeof(float));
    return m;
}

inline std::vector<train::TrainingSequence> trainingFixtureSequences()
{
    std::vector<train::TrainingSequence> out;
    for (const QJsonValue &v : trainingFixtureIndex().value(QLatin1String("sequences")).toArray()) {
        const QJsonObject s = v.toObject();
        out.push_back({trainingFrames(s.value(QLatin1String("input")).toString(), 17),
                       trainingFrames(s.value(QLatin1String("target")).toString(), 52)});
    }
    return out;
}

// The six tensors of a state_dict, each row-major, concatenated (PyTorch's parameter order).
inline infer::GruWeights trainingFixtureParameters(const QString &name, int hidden)
{
    const QByteArray bytes = trainingFixtureBytes(name);
    const float *p = reinterpret_cast<const float *>(bytes.constData());
    using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    auto matrix = [&p](int rows, int cols) {
        Eigen::MatrixXf m = Eigen::Map<const RowMajor>(p, rows, cols);
        p += rows * cols;
        return m;
    };
    auto vector = [&p](int n) {
        Eigen::VectorXf v = Eigen::Map<const Eigen::VectorXf>(p, n);
        p += n;
        return v;
    };
    const int H = hidden;
    const qsizetype expected = qsizetype(3 * H * 17 + 3 * H * H + 6 * H + 52 * H + 52) * qsizetype(sizeof(float));
    if (bytes.size() != expected)
        qFatal("fixture %s has %lld bytes, expected %lld", qPrintable(name), qlonglong(bytes.size()), qlonglong(expected));
    infer::GruWeights w;
    w.weightIh = matrix(3 * H, 17);
    w.weightHh = matrix(3 * H, H);
    w.biasIh = vector(3 * H);
    w.biasHh = vector(3 * H);
    w.linearWeight = matrix(52, H);
    w.linearBias = vector(52);
    return w;
}

inline std::vector<const train::TrainingSequence *> sequencePointers(const std::vector<train::TrainingSequence> &s)
{
    std::vector<const train::TrainingSequence *> p;
    for (const auto &x : s)
        p.push_back(&x);
    return p;
}

// max |a - b| / max |b| over one tensor (the relative error of the tensor as a whole).
inline double relativeError(const Eigen::MatrixXf &a, const Eigen::MatrixXf &b)
{
    if (a.rows() != b.rows() || a.cols() != b.cols())
        return 1e30;
    const double scale = b.cwiseAbs().maxCoeff();
    return (a - b).cwiseAbs().maxCoeff() / (scale > 0 ? scale : 1.0);
}

// The largest relativeError over the six tensors, naming the worst.
inline double worstRelativeError(const infer::GruWeights &a, const infer::GruWeights &b, QString *worst = nullptr)
{
    const std::pair<const char *, double> errors[] = {
        {"weight_ih", relativeError(a.weightIh, b.weightIh)},
        {"weight_hh", relativeError(a.weightHh, b.weightHh)},
        {"bias_ih", relativeError(a.biasIh, b.biasIh)},
        {"bias_hh", relativeError(a.biasHh, b.biasHh)},
        {"linear.weight", relativeError(a.linearWeight, b.linearWeight)},
        {"linear.bias", relativeError(a.linearBias, b.linearBias)}};
    double max = 0;
    for (const auto &[name, e] : errors)
        if (e >= max) {
            max = e;
            if (worst)
                *worst = QLatin1String(name);
        }
    return max;
}

inline bool bitIdentical(const infer::GruWeights &a, const infer::GruWeights &b)
{
    auto same = [](const auto &x, const auto &y) {
        return x.size() == y.size() && std::memcmp(x.data(), y.data(), size_t(x.size()) * sizeof(float)) == 0;
    };
    return same(a.weightIh, b.weightIh) && same(a.weightHh, b.weightHh) && same(a.biasIh, b.biasIh) &&
           same(a.biasHh, b.biasHh) && same(a.linearWeight, b.linearWeight) && same(a.linearBias, b.linearBias);
}

}  // namespace aubs::test
