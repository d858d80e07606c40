#include "core/train/training_run.h"

#include "core/train/mix_bits.h"

#include <QDataStream>
#include <QElapsedTimer>
#include <QIODevice>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace aubs::train {

namespace {

const char kMagic[] = "AUBS-TRAINING-STATE";
constexpr qint32 kVersion = 1;
constexpr int kInputs = 17, kOutputs = 52;


// The data a state belongs to: counts, lengths and a hash of every value, computed once.
quint64 fingerprint(const std::vector<TrainingSequence> &train, const std::vector<TrainingSequence> &validation)
{
    quint64 h = mixBits(train.size()) ^ mixBits(validation.size() + 1);
    auto words = [&h](const infer::FrameMatrix &m) {
        h = mixBits(h ^ quint64(m.rows()) ^ (quint64(m.cols()) << 20));
        const quint32 *p = reinterpret_cast<const quint32 *>(m.data());
        quint64 acc = 0;
        for (Eigen::Index i = 0; i < m.size(); ++i)
            acc = (acc ^ p[i]) * 0x100000001b3ULL;
        h = mixBits(h ^ acc);
    };
    for (const auto *set : {&train, &validation})
        for (const TrainingSequence &s : *set) {
            words(s.input);
            words(s.target);
        }
    return h;
}

void checkOptions(const TrainingOptions &o)
{
    auto require = [](bool ok, const char *what) {
        if (!ok)
            throw std::invalid_argument(std::string("training options: ") + what);
    };
    require(o.hidden >= 1 && o.hidden <= 4096, "hidden must be in 1..4096");
    require(o.batchSize >= 1, "batch size must be at least 1");
    require(o.epochs >= 1, "epochs must be at least 1");
    require(o.patience >= 1, "patience must be at least 1");
    require(o.dropout >= 0 && o.dropout < 1, "dropout must be in [0, 1)");
    require(o.threads >= 1 && o.threads <= 256, "threads must be in 1..256");
    require(o.adam.learningRate > 0 && std::isfinite(o.adam.learningRate), "the learning rate must be positive");
    require(o.adam.beta1 >= 0 && o.adam.beta1 < 1 && o.adam.beta2 >= 0 && o.adam.beta2 < 1, "Adam's betas must be in [0, 1)");
    require(o.adam.eps > 0 && o.adam.weightDecay >= 0, "Adam's eps must be positive, weight decay not negative");
    require(o.schedule.stepSize >= 1 && o.schedule.tMax >= 1, "step size and T_max must be at least 1");
}

void checkData(const std::vector<TrainingSequence> &set, const char *name)
{
    if (set.empty())
        throw std::invalid_argument(std::string("the ") + name + " set is empty");
    for (size_t i = 0; i < set.size(); ++i) {
        const TrainingSequence &s = set[i];
        if (s.input.rows() != kInputs || s.target.rows() != kOutputs || s.input.cols() < 1 ||
            s.input.cols() != s.target.cols())
            throw std::invalid_argument(std::string(name) + " sequence " + std::to_string(i) + ": input " +
                                        std::to_string(s.input.rows()) + " x " + std::to_string(s.input.cols()) +
                                        " and target " + std::to_string(s.target.rows()) + " x " +
                                        std::to_string(s.target.cols()) + ", expected 17 x T and 52 x T, T >= 1");
    }
}

void writeMatrix(QDataStream &out, const Eigen::MatrixXf &m)
{
    out << qint32(m.rows()) << qint32(m.cols());
    out.writeRawData(reinterpret_cast<const char *>(m.data()), int(m.size() * qsizetype(sizeof(float))));
}

void writeVector(QDataStream &out, const Eigen::VectorXf &v)
{
    out << qint32(v.size());
    out.writeRawData(reinterpret_cast<const char *>(v.data()), int(v.size() * qsizetype(sizeof(float))));
}

void writeWeights(QDataStream &out, const infer::GruWeights &w)
{
    writeMatrix(out, w.weightIh);
    writeMatrix(out, w.weightHh);
    writeVector(out, w.biasIh);
    writeVector(out, w.biasHh);
    writeMatrix(out, w.linearWeight);
    writeVector(out, w.linearBias);
}

[[noreturn]] void corrupt(const std::string &what)
{
    throw std::invalid_argument("training state: " + what);
}

void check(QDataStream &in, const char *field)
{
    if (in.status() != QDataStream::Ok)
        corrupt(std::string("truncated at ") + field);
}

// Reads a matrix that must have the given shape (checked before anything is allocated).
void readMatrix(QDataStream &in, Eigen::MatrixXf &m, qint32 rows, qint32 cols, const char *field)
{
    qint32 r = 0, c = 0;
    in >> r >> c;
    check(in, field);
    if (r != rows || c != cols)
        corrupt(std::string(field) + " is " + std::to_string(r) + " x " + std::to_string(c) + ", expected " +
                std::to_string(rows) + " x " + std::to_string(cols));
    m.resize(rows, cols);
    const int bytes = int(m.size() * qsizetype(sizeof(float)));
    if (in.readRawData(reinterpret_cast<char *>(m.data()), bytes) != bytes)
        corrupt(std::string("truncated in ") + field);
}

void readVector(QDataStream &in, Eigen::VectorXf &v, qint32 size, const char *field)
{
    qint32 n = 0;
    in >> n;
    check(in, field);
    if (n != size)
        corrupt(std::string(field) + " has " + std::to_string(n) + " values, expected " + std::to_string(size));
    v.resize(size);
    const int bytes = int(v.size() * qsizetype(sizeof(float)));
    if (in.readRawData(reinterpret_cast<char *>(v.data()), bytes) != bytes)
        corrupt(std::string("truncated in ") + field);
}

void readWeights(QDataStream &in, infer::GruWeights &w, int H)
{
    readMatrix(in, w.weightIh, 3 * H, kInputs, "weight_ih");
    readMatrix(in, w.weightHh, 3 * H, H, "weight_hh");
    readVector(in, w.biasIh, 3 * H, "bias_ih");
    readVector(in, w.biasHh, 3 * H, "bias_hh");
    readMatrix(in, w.linearWeight, kOutputs, H, "linear.weight");
    readVector(in, w.linearBias, kOutputs, "linear.bias");
}

// A uniform integer in [0, n) from 64 random bits (Lemire's multiply; bias below 2^-40 here).
quint64 below(std::mt19937_64 &rng, quint64 n)
{
    return quint64((static_cast<unsigned __int128>(rng()) * n) >> 64);
}

}  // namespace

struct TrainingRun::State {
    TrainingOptions options;
    const std::vector<TrainingSequence> *train = nullptr;
    const std::vector<TrainingSequence> *validation = nullptr;
    quint64 dataFingerprint = 0;

    // What saveState() writes; a cancelled epoch puts back its copy from the epoch's start.
    struct Progress {
        infer::GruWeights weights, best;
        AdamOptimizer adam;
        std::mt19937_64 rng;
        int epoch = 0;  // epochs completed
        int bestEpoch = -1;
        double bestLoss = std::numeric_limits<double>::infinity();
        int sinceBest = 0;
        bool finished = false;
        std::vector<EpochRecord> history;
    } progress;

    GruTrainer trainer;
    GruGradients gradients;
    std::vector<int> order;
};

TrainingRun::TrainingRun(std::unique_ptr<State> state) : m_state(std::move(state)) {}
TrainingRun::TrainingRun(TrainingRun &&) noexcept = default;
TrainingRun &TrainingRun::operator=(TrainingRun &&) noexcept = default;
TrainingRun::~TrainingRun() = default;

TrainingRun::TrainingRun(TrainingOptions options, const std::vector<TrainingSequence> &train,
                         const std::vector<TrainingSequence> &validation, infer::GruWeights initial)
    : m_state(std::make_unique<State>())
{
    checkOptions(options);
    checkData(train, "training");
    checkData(validation, "validation");
    checkWeights(initial, kInputs, kOutputs);
    if (initial.weightHh.cols() != options.hidden)
        throw std::invalid_argument("the initial weights have hidden size " + std::to_string(initial.weightHh.cols()) +
                                    ", the options " + std::to_string(options.hidden));
    State &s = *m_state;
    s.options = options;
    s.train = &train;
    s.validation = &validation;
    s.dataFingerprint = fingerprint(train, validation);
    s.progress.adam = AdamOptimizer(options.adam, initial);
    s.progress.rng.seed(options.seed);
    s.progress.best = initial;
    s.progress.weights = std::move(initial);
}

bool TrainingRun::runEpoch(const std::atomic_bool *cancel,
                           const std::function<void(int batch, int batches, double batchLoss)> &onBatch)
{
    State &s = *m_state;
    if (s.progress.finished)
        return false;
    const State::Progress before = s.progress;
    auto cancelled = [&] {
        if (cancel && cancel->load()) {
            s.progress = before;
            return true;
        }
        return false;
    };
    QElapsedTimer clock;
    clock.start();
    const TrainingOptions &o = s.options;
    State::Progress &p = s.progress;
    const int epoch = p.epoch;
    const double lr = o.schedule.rateAt(epoch, o.adam.learningRate);

    const int n = int(s.train->size());
    s.order.resize(size_t(n));
    std::iota(s.order.begin(), s.order.end(), 0);
    if (o.shuffle)  // Fisher-Yates, a fresh permutation each epoch as RandomSampler draws one
        for (int i = n - 1; i > 0; --i)
            std::swap(s.order[size_t(i)], s.order[size_t(below(p.rng, quint64(i) + 1))]);
    const int batches = (n + o.batchSize - 1) / o.batchSize;
    double trainSum = 0;
    std::vector<const TrainingSequence *> batch;
    for (int b = 0; b < batches; ++b) {
        if (cancelled())
            return !s.progress.finished;
        batch.clear();
        for (int i = b * o.batchSize; i < std::min(n, (b + 1) * o.batchSize); ++i)
            batch.push_back(&(*s.train)[size_t(s.order[size_t(i)])]);
        const DropoutDraw draw{o.dropout, mixBits(o.seed ^ mixBits(quint64(epoch) << 32 | quint64(b)))};
        const double loss = s.trainer.lossAndGradients(p.weights, batch, o.loss, draw, o.threads, s.gradients);
        if (!std::isfinite(loss)) {
            s.progress = before;
            throw std::runtime_error("training diverged: the loss of batch " + std::to_string(b + 1) + " of epoch " +
                                     std::to_string(epoch + 1) + " is not finite");
        }
        p.adam.step(p.weights, s.gradients, lr);
        trainSum += loss;
        if (onBatch)
            onBatch(b + 1, batches, loss);
    }
    if (cancelled())
        return !s.progress.finished;

    const int m = int(s.validation->size());
    const int validationBatches = (m + o.batchSize - 1) / o.batchSize;
    double validationSum = 0;
    for (int b = 0; b < validationBatches; ++b) {
        batch.clear();
        for (int i = b * o.batchSize; i < std::min(m, (b + 1) * o.batchSize); ++i)
            batch.push_back(&(*s.validation)[size_t(i)]);
        validationSum += s.trainer.loss(p.weights, batch, o.loss, o.threads);
    }
    const double validationLoss = validationSum / validationBatches;
    if (validationLoss < p.bestLoss) {
        p.bestLoss = validationLoss;
        p.bestEpoch = epoch;
        p.best = p.weights;
        p.sinceBest = 0;
    } else {
        ++p.sinceBest;
    }
    p.history.push_back({epoch, trainSum / batches, validationLoss, lr, double(clock.nsecsElapsed()) * 1e-9});
    p.epoch = epoch + 1;
    p.finished = p.epoch >= o.epochs || p.sinceBest >= o.patience;
    return !p.finished;
}

bool TrainingRun::finished() const { return m_state->progress.finished; }
const TrainingOptions &TrainingRun::options() const { return m_state->options; }
const std::vector<EpochRecord> &TrainingRun::history() const { return m_state->progress.history; }
int TrainingRun::bestEpoch() const { return m_state->progress.bestEpoch; }
double TrainingRun::bestValidationLoss() const { return m_state->progress.bestLoss; }
const infer::GruWeights &TrainingRun::currentWeights() const { return m_state->progress.weights; }

const infer::GruWeights &TrainingRun::resultWeights() const
{
    return m_state->options.keepLastEpoch ? m_state->progress.weights : m_state->progress.best;
}

QByteArray TrainingRun::saveState() const
{
    const State &s = *m_state;
    const TrainingOptions &o = s.options;
    const State::Progress &p = s.progress;
    QByteArray bytes;
    QDataStream out(&bytes, QIODevice::WriteOnly);
    out.setVersion(QDataStream::Qt_6_0);
    out.setByteOrder(QDataStream::LittleEndian);
    out.setFloatingPointPrecision(QDataStream::DoublePrecision);
    out.writeRawData(kMagic, int(sizeof kMagic));
    out << kVersion;
    out << qint32(o.hidden) << qint32(o.batchSize) << qint32(o.loss) << o.adam.learningRate << o.adam.beta1
        << o.adam.beta2 << o.adam.eps << o.adam.weightDecay << qint32(o.schedule.kind) << qint32(o.schedule.stepSize)
        << qint32(o.schedule.milestones.size());
    for (int m : o.schedule.milestones)
        out << qint32(m);
    out << o.schedule.gamma << qint32(o.schedule.tMax) << o.schedule.etaMin << qint32(o.patience) << qint32(o.epochs)
        << o.dropout << o.shuffle << o.seed << qint32(o.threads) << o.keepLastEpoch;
    out << s.dataFingerprint;
    writeWeights(out, p.weights);
    writeWeights(out, p.best);
    writeWeights(out, p.adam.firstMoment());
    writeWeights(out, p.adam.secondMoment());
    out << qint64(p.adam.steps());
    std::ostringstream rng;
    rng << p.rng;
    out << QByteArray::fromStdString(rng.str());
    out << qint32(p.epoch) << qint32(p.bestEpoch) << p.bestLoss << qint32(p.sinceBest) << p.finished;
    out << qint32(p.history.size());
    for (const EpochRecord &r : p.history)
        out << qint32(r.epoch) << r.trainLoss << r.validationLoss << r.learningRate << r.seconds;
    return bytes;
}

TrainingRun TrainingRun::restore(const QByteArray &state, const std::vector<TrainingSequence> &train,
                                 const std::vector<TrainingSequence> &validation)
{
    QDataStream in(state);
    in.setVersion(QDataStream::Qt_6_0);
    in.setByteOrder(QDataStream::LittleEndian);
    in.setFloatingPointPrecision(QDataStream::DoublePrecision);
    char magic[sizeof kMagic] = {};
    if (in.readRawData(magic, int(sizeof magic)) != int(sizeof magic) || std::memcmp(magic, kMagic, sizeof magic) != 0)
        corrupt("not a training state (no AUBS-TRAINING-STATE header)");
    qint32 version = 0;
    in >> version;
    check(in, "version");
    if (version != kVersion)
        corrupt("version " + std::to_string(version) + ", this build reads version " + std::to_string(kVersion));
    TrainingOptions o;
    qint32 hidden = 0, batchSize = 0, loss = -1, kind = -1, stepSize = 0, milestones = -1;
    in >> hidden >> batchSize >> loss >> o.adam.learningRate >> o.adam.beta1 >> o.adam.beta2 >> o.adam.eps >>
        o.adam.weightDecay >> kind >> stepSize >> milestones;
    check(in, "options");
    if (loss < 0 || loss > int(Loss::Rmse) || kind < 0 || kind > Schedule::Cosine || milestones < 0 || milestones > 100000)
        corrupt("options out of range");
    o.hidden = hidden;
    o.batchSize = batchSize;
    o.loss = Loss(loss);
    o.schedule.kind = Schedule::Kind(kind);
    o.schedule.stepSize = stepSize;
    for (qint32 i = 0; i < milestones; ++i) {
        qint32 m = 0;
        in >> m;
        o.schedule.milestones.push_back(m);
    }
    qint32 tMax = 0, patience = 0, epochs = 0, threads = 0;
    in >> o.schedule.gamma >> tMax >> o.schedule.etaMin >> patience >> epochs >> o.dropout >> o.shuffle >> o.seed >>
        threads >> o.keepLastEpoch;
    check(in, "options");
    o.schedule.tMax = tMax;
    o.patience = patience;
    o.epochs = epochs;
    o.threads = threads;
    try {
        checkOptions(o);
    } catch (const std::invalid_argument &e) {
        corrupt(e.what());
    }
    checkData(train, "training");
    checkData(validation, "validation");
    quint64 saved = 0;
    in >> saved;
    check(in, "data fingerprint");
    if (saved != fingerprint(train, validation))
        corrupt("it was saved with other training or validation data (counts, lengths or values differ)");

    auto s = std::make_unique<State>();
    s->options = o;
    s->train = &train;
    s->validation = &validation;
    s->dataFingerprint = saved;
    State::Progress &p = s->progress;
    readWeights(in, p.weights, o.hidden);
    readWeights(in, p.best, o.hidden);
    p.adam = AdamOptimizer(o.adam, p.weights);
    readWeights(in, p.adam.firstMoment(), o.hidden);
    readWeights(in, p.adam.secondMoment(), o.hidden);
    qint64 steps = 0;
    in >> steps;
    p.adam.setSteps(steps);
    QByteArray rng;
    in >> rng;
    check(in, "random generator");
    std::istringstream rngText(rng.toStdString());
    rngText >> p.rng;
    if (rngText.fail())
        corrupt("the random generator's state does not parse");
    qint32 epoch = -1, bestEpoch = -1, sinceBest = -1, records = -1;
    in >> epoch >> bestEpoch >> p.bestLoss >> sinceBest >> p.finished >> records;
    check(in, "progress");
    if (epoch < 0 || epoch > o.epochs || records != epoch || bestEpoch >= epoch || sinceBest < 0 || steps < 0)
        corrupt("inconsistent progress (epoch " + std::to_string(epoch) + ", " + std::to_string(records) + " records)");
    p.epoch = epoch;
    p.bestEpoch = bestEpoch;
    p.sinceBest = sinceBest;
    for (qint32 i = 0; i < records; ++i) {
        EpochRecord r;
        qint32 e = 0;
        in >> e >> r.trainLoss >> r.validationLoss >> r.learningRate >> r.seconds;
        r.epoch = e;
        p.history.push_back(r);
    }
    check(in, "history");
    if (!in.atEnd())
        corrupt("unexpected bytes after the history");
    return TrainingRun(std::move(s));
}

}  // namespace aubs::train
