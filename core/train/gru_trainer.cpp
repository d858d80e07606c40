#include "core/train/gru_trainer.h"

#include "core/infer/gru_kernel.h"
#include "core/train/mix_bits.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>

namespace aubs::train {

namespace {

using infer::FrameMatrix;
using infer::GruWeights;
using infer::kGruTile;
using Map = Eigen::Map<Eigen::MatrixXf>;
using Index = Eigen::Index;

std::string shapeText(const Eigen::MatrixXf &m)
{
    return std::to_string(m.rows()) + " x " + std::to_string(m.cols());
}

// A float buffer that only grows: the trainer's workspace stays allocated from batch to batch.
struct Buffer {
    std::vector<float, Eigen::aligned_allocator<float>> data;
    Map matrix(Index rows, Index cols)
    {
        const size_t need = size_t(rows) * size_t(cols);
        if (data.size() < need)
            data.resize(need);
        return Map(data.data(), rows, cols);
    }
};

// The weights in the kernels' layout: gate blocks padded to P rows, b_hr and b_hz folded into
// the input bias (as infer::GruNetwork does), W_hh packed both ways.
struct PaddedWeights {
    int H = 0, P = 0;
    Eigen::MatrixXf inputWeights;  // 3P x I
    Eigen::VectorXf inputBias;     // 3P
    Eigen::MatrixXf outputWeights; // O x P
    Eigen::VectorXf outputBias;
    infer::PackedRecurrentWeights recurrent;
    infer::PackedTransposedRecurrentWeights transposed;

    void build(const GruWeights &w, bool backward)
    {
        H = int(w.weightHh.cols());
        recurrent = infer::packRecurrentWeights(w.weightHh, w.biasHh);
        P = recurrent.paddedHidden;
        if (backward)
            transposed = infer::packRecurrentWeightsTransposed(w.weightHh);
        const Index I = w.weightIh.cols();
        inputWeights = Eigen::MatrixXf::Zero(3 * P, I);
        inputBias = Eigen::VectorXf::Zero(3 * P);
        for (int g = 0; g < 3; ++g) {
            inputWeights.middleRows(g * P, H) = w.weightIh.middleRows(g * H, H);
            inputBias.segment(g * P, H) = w.biasIh.segment(g * H, H);
            if (g < 2)
                inputBias.segment(g * P, H) += w.biasHh.segment(g * H, H);
        }
        outputWeights = Eigen::MatrixXf::Zero(w.linearWeight.rows(), P);
        outputWeights.leftCols(H) = w.linearWeight;
        outputBias = w.linearBias;
    }
};

// Gradients in the padded layout, one set per thread.
struct PaddedGradients {
    Eigen::MatrixXf inputWeights, recurrentWeights, outputWeightsT;  // 3P x I, 3P x P, P x O (transposed)
    Eigen::VectorXf inputBias, recurrentBias, outputBias;           // 3P (dgi), 3P (dgh), O

    void reset(Index P, Index I, Index O)
    {
        inputWeights.setZero(3 * P, I);
        recurrentWeights.setZero(3 * P, P);
        outputWeightsT.setZero(P, O);
        inputBias.setZero(3 * P);
        recurrentBias.setZero(3 * P);
        outputBias.setZero(O);
    }
    void add(const PaddedGradients &o)
    {
        inputWeights += o.inputWeights;
        recurrentWeights += o.recurrentWeights;
        outputWeightsT += o.outputWeightsT;
        inputBias += o.inputBias;
        recurrentBias += o.recurrentBias;
        outputBias += o.outputBias;
    }
};

// dL/dy of one sequence's loss, written over diff = y - t; returns the loss.
double lossGradient(Loss loss, Eigen::Ref<Eigen::MatrixXf> diff)
{
    const double n = double(diff.size());
    switch (loss) {
    case Loss::L1: {
        const double value = diff.cast<double>().cwiseAbs().sum() / n;
        const float scale = float(1.0 / n);
        diff = diff.unaryExpr([scale](float d) { return d > 0 ? scale : (d < 0 ? -scale : 0.0f); });
        return value;
    }
    case Loss::Mse: {
        const double value = diff.cast<double>().squaredNorm() / n;
        diff *= float(2.0 / n);
        return value;
    }
    case Loss::Rmse: {
        const double mse = diff.cast<double>().squaredNorm() / n;
        const double value = std::sqrt(mse + 1e-7);
        diff *= float(2.0 / n * 0.5 / value);
        return value;
    }
    }
    return 0;
}

}  // namespace

double sequenceLoss(Loss loss, const FrameMatrix &y, const FrameMatrix &t)
{
    Eigen::MatrixXf diff = y - t;
    return lossGradient(loss, diff);
}

GruWeights initialWeights(int inputs, int hidden, int outputs, double stddev, quint64 seed)
{
    if (inputs < 1 || hidden < 1 || outputs < 1)
        throw std::invalid_argument("initialWeights: sizes must be positive");
    std::mt19937_64 rng(seed);
    // Box-Muller on 53-bit uniforms: the same numbers on every platform (std::normal_distribution
    // is implementation-defined).
    auto uniform = [&rng] { return (double(rng() >> 11) + 0.5) * 0x1.0p-53; };
    auto fill = [&](auto &m) {
        for (Index i = 0; i < m.size(); i += 2) {
            const double radius = std::sqrt(-2.0 * std::log(uniform())) * stddev;
            const double angle = 2.0 * M_PI * uniform();
            m.data()[i] = float(radius * std::cos(angle));
            if (i + 1 < m.size())
                m.data()[i + 1] = float(radius * std::sin(angle));
        }
    };
    GruWeights w{Eigen::MatrixXf(3 * hidden, inputs), Eigen::MatrixXf(3 * hidden, hidden),
                 Eigen::MatrixXf(outputs, hidden), Eigen::VectorXf(3 * hidden), Eigen::VectorXf(3 * hidden),
                 Eigen::VectorXf(outputs)};
    // PyTorch's parameter order: gru.weight_ih, weight_hh, bias_ih, bias_hh, linear.weight, bias.
    fill(w.weightIh);
    fill(w.weightHh);
    fill(w.biasIh);
    fill(w.biasHh);
    fill(w.linearWeight);
    fill(w.linearBias);
    return w;
}

void checkWeights(const GruWeights &w, int inputs, int outputs)
{
    const Index H = w.weightHh.cols();
    if (H == 0 || w.weightHh.rows() != 3 * H)
        throw std::invalid_argument("weight_hh_l0 is " + shapeText(w.weightHh) + ", expected 3H x H");
    if (w.weightIh.rows() != 3 * H || w.weightIh.cols() != inputs)
        throw std::invalid_argument("weight_ih_l0 is " + shapeText(w.weightIh) + ", expected " + std::to_string(3 * H) +
                                    " x " + std::to_string(inputs));
    if (w.biasIh.size() != 3 * H || w.biasHh.size() != 3 * H)
        throw std::invalid_argument("GRU biases must have 3H = " + std::to_string(3 * H) + " values");
    if (w.linearWeight.rows() != outputs || w.linearWeight.cols() != H)
        throw std::invalid_argument("linear.weight is " + shapeText(w.linearWeight) + ", expected " +
                                    std::to_string(outputs) + " x " + std::to_string(H));
    if (w.linearBias.size() != outputs)
        throw std::invalid_argument("linear.bias must have " + std::to_string(outputs) + " values");
}

GruGradients zeroLike(const GruWeights &w)
{
    return {Eigen::MatrixXf::Zero(w.weightIh.rows(), w.weightIh.cols()),
            Eigen::MatrixXf::Zero(w.weightHh.rows(), w.weightHh.cols()),
            Eigen::MatrixXf::Zero(w.linearWeight.rows(), w.linearWeight.cols()),
            Eigen::VectorXf::Zero(w.biasIh.size()),
            Eigen::VectorXf::Zero(w.biasHh.size()),
            Eigen::VectorXf::Zero(w.linearBias.size())};
}

FrameMatrix GruTrainer::dropoutMask(DropoutDraw dropout, int index, int outputs, int frames)
{
    FrameMatrix mask(outputs, frames);
    std::mt19937_64 rng(mixBits(dropout.seed ^ mixBits(quint64(index))));
    const float scale = float(1.0 / (1.0 - dropout.p));
    // Keep when a 53-bit uniform in [0, 1) is below 1 - p: Bernoulli(1 - p).
    const double keep = 1.0 - dropout.p;
    for (Index i = 0; i < mask.size(); ++i)
        mask.data()[i] = double(rng() >> 11) * 0x1.0p-53 < keep ? scale : 0.0f;
    return mask;
}

// One thread's share of a batch: its sequences (sorted by length, descending) and the
// workspace of their forward and backward.
struct Worker {
    std::vector<const TrainingSequence *> sequences;
    std::vector<int> indices;  // position of each sequence in the caller's batch (dropout masks)
    Buffer inputGates, gates, hidden, outputs, outputGrad, gateGrad, carry;
    PaddedGradients gradients;
    double loss = 0;
    std::vector<FrameMatrix> predictions;
};

struct GruTrainer::Impl {
    PaddedWeights weights;
    std::vector<Worker> workers;

    // Forward (and, with gradients, backward) of worker k's sequences.
    void run(Worker &work, Loss loss, DropoutDraw dropout, bool gradients, bool keepPredictions);
    void split(const std::vector<const TrainingSequence *> &batch, int threads);
    void runAll(int threads, const std::function<void(Worker &)> &body);
};

GruTrainer::GruTrainer() : m_impl(std::make_unique<Impl>()) {}
GruTrainer::~GruTrainer() = default;
GruTrainer::GruTrainer(GruTrainer &&) noexcept = default;
GruTrainer &GruTrainer::operator=(GruTrainer &&) noexcept = default;

void GruTrainer::Impl::split(const std::vector<const TrainingSequence *> &batch, int threads)
{
    std::vector<int> order(batch.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return batch[size_t(a)]->input.cols() > batch[size_t(b)]->input.cols(); });
    const int count = std::clamp(threads, 1, std::max<int>(1, int(batch.size())));
    workers.resize(size_t(count));
    for (auto &w : workers) {
        w.sequences.clear();
        w.indices.clear();
    }
    // Dealt round robin in length order: each thread gets a similar number of frames.
    for (size_t i = 0; i < order.size(); ++i) {
        Worker &w = workers[i % size_t(count)];
        w.sequences.push_back(batch[size_t(order[i])]);
        w.indices.push_back(order[i]);
    }
}

void GruTrainer::Impl::runAll(int threads, const std::function<void(Worker &)> &body)
{
    const int count = std::min<int>(threads, int(workers.size()));
    if (count <= 1) {
        for (auto &w : workers)
            body(w);
        return;
    }
    std::vector<std::exception_ptr> failure(static_cast<size_t>(count));
    std::vector<std::thread> pool;
    for (int k = 1; k < count; ++k)
        pool.emplace_back([&, k] {
            try {
                body(workers[size_t(k)]);
            } catch (...) {
                failure[k] = std::current_exception();
            }
        });
    try {
        body(workers[0]);
    } catch (...) {
        failure[0] = std::current_exception();
    }
    for (auto &t : pool)
        t.join();
    for (int k = 0; k < count; ++k)
        if (failure[k])
            std::rethrow_exception(failure[k]);
}

void GruTrainer::Impl::run(Worker &work, Loss loss, DropoutDraw dropout, bool gradients, bool keepPredictions)
{
    const PaddedWeights &w = weights;
    const Index P = w.P, I = w.inputWeights.cols(), O = w.outputWeights.rows();
    const size_t S = work.sequences.size();
    // Column offsets: frame columns (inputGates, gates, outputs, gradients) and hidden columns
    // (each sequence has T + 1, the first its h_0 = 0).
    std::vector<Index> frameStart(S + 1, 0), hiddenStart(S + 1, 0);
    for (size_t s = 0; s < S; ++s) {
        const Index T = work.sequences[s]->input.cols();
        frameStart[s + 1] = frameStart[s] + T;
        hiddenStart[s + 1] = hiddenStart[s] + T + 1;
    }
    const Index N = frameStart[S];
    Map inputGates = work.inputGates.matrix(3 * P, N);
    Map hidden = work.hidden.matrix(P, hiddenStart[S]);
    Map gates = work.gates.matrix(gradients ? 4 * P : 0, gradients ? N : 0);
    Map outputs = work.outputs.matrix(O, N);
    for (size_t s = 0; s < S; ++s) {
        const Index T = work.sequences[s]->input.cols();
        inputGates.middleCols(frameStart[s], T).noalias() = w.inputWeights * work.sequences[s]->input;
        inputGates.middleCols(frameStart[s], T).colwise() += w.inputBias;
        hidden.col(hiddenStart[s]).setZero();
    }
    // The recurrence, kGruTile sequences in lock step (sorted: the active ones are a prefix).
    for (size_t first = 0; first < S; first += kGruTile) {
        const int count = int(std::min<size_t>(kGruTile, S - first));
        const Index steps = work.sequences[first]->input.cols();
        infer::GruStepColumn columns[kGruTile];
        for (Index t = 0; t < steps; ++t) {
            int active = 0;
            while (active < count && work.sequences[first + size_t(active)]->input.cols() > t) {
                const size_t s = first + size_t(active);
                columns[active] = {inputGates.col(frameStart[s] + t).data(), hidden.col(hiddenStart[s] + t).data(),
                                   hidden.col(hiddenStart[s] + t + 1).data(),
                                   gradients ? gates.col(frameStart[s] + t).data() : nullptr};
                ++active;
            }
            infer::gruStep(w.recurrent, columns, active);
        }
    }
    // Output layer, dropout, ReLU, loss and its gradient, per sequence.
    work.loss = 0;
    Map outputGrad = work.outputGrad.matrix(gradients ? P : 0, gradients ? N : 0);
    if (gradients)
        work.gradients.reset(P, I, O);
    if (keepPredictions)
        work.predictions.resize(S);
    for (size_t s = 0; s < S; ++s) {
        const TrainingSequence &seq = *work.sequences[s];
        const Index T = seq.input.cols();
        auto h = hidden.middleCols(hiddenStart[s] + 1, T);
        auto y = outputs.middleCols(frameStart[s], T);
        y.noalias() = w.outputWeights * h;
        y.colwise() += w.outputBias;
        FrameMatrix mask;
        if (dropout.p > 0) {
            mask = GruTrainer::dropoutMask(dropout, work.indices[s], int(O), int(T));
            y.array() *= mask.array();
        }
        y = y.cwiseMax(0.0f);
        if (keepPredictions) {
            work.predictions[s] = y;
            continue;
        }
        // y becomes dL/dy, then dL/d(linear output) through the ReLU and the mask.
        const Eigen::MatrixXf active = (y.array() > 0.0f).cast<float>();
        y -= seq.target;
        work.loss += lossGradient(loss, y);
        if (!gradients)
            continue;
        y.array() *= active.array();
        if (dropout.p > 0)
            y.array() *= mask.array();
        infer::accumulateOuterProducts(work.gradients.outputWeightsT.data(), int(P), h.data(), int(P), y.data(), int(O),
                                       int(P), int(O), int(T));
        work.gradients.outputBias += y.rowwise().sum();
        outputGrad.middleCols(frameStart[s], T).noalias() = w.outputWeights.transpose() * y;
    }
    if (!gradients)
        return;
    // Back through time, the same tiles backwards; carry is dL/dh through the next step.
    Map gateGrad = work.gateGrad.matrix(4 * P, N);
    Map carry = work.carry.matrix(P, 2 * kGruTile);
    for (size_t first = 0; first < S; first += kGruTile) {
        const int count = int(std::min<size_t>(kGruTile, S - first));
        const Index steps = work.sequences[first]->input.cols();
        carry.setZero();
        infer::GruBackwardColumn columns[kGruTile];
        for (Index t = steps - 1; t >= 0; --t) {
            int active = 0;
            while (active < count && work.sequences[first + size_t(active)]->input.cols() > t) {
                const size_t s = first + size_t(active);
                const Index parity = t & 1;
                columns[active] = {gates.col(frameStart[s] + t).data(), hidden.col(hiddenStart[s] + t).data(),
                                   outputGrad.col(frameStart[s] + t).data(), carry.col(2 * active + parity).data(),
                                   gateGrad.col(frameStart[s] + t).data(), carry.col(2 * active + 1 - parity).data()};
                ++active;
            }
            infer::gruStepBackward(w.transposed, columns, active);
        }
    }
    // The weight gradients as products over all steps at once.
    for (size_t s = 0; s < S; ++s) {
        const Index T = work.sequences[s]->input.cols();
        const auto dg = gateGrad.middleCols(frameStart[s], T);
        const auto &x = work.sequences[s]->input;
        const int lda = int(4 * P), p = int(P), t = int(T);
        PaddedGradients &g = work.gradients;
        infer::accumulateOuterProducts(g.inputWeights.data(), 3 * p, dg.data(), lda, x.data(), int(I), 2 * p, int(I), t);
        infer::accumulateOuterProducts(g.inputWeights.data() + 2 * p, 3 * p, dg.data() + 3 * p, lda, x.data(), int(I), p,
                                       int(I), t);
        infer::accumulateOuterProducts(g.recurrentWeights.data(), 3 * p, dg.data(), lda,
                                       hidden.col(hiddenStart[s]).data(), p, 3 * p, p, t);
        work.gradients.inputBias.head(2 * P) += dg.topRows(2 * P).rowwise().sum();
        work.gradients.inputBias.tail(P) += dg.bottomRows(P).rowwise().sum();
        work.gradients.recurrentBias += dg.topRows(3 * P).rowwise().sum();
    }
}

namespace {

void checkBatch(const GruWeights &w, const std::vector<const TrainingSequence *> &batch, bool targets)
{
    for (size_t i = 0; i < batch.size(); ++i) {
        const TrainingSequence &s = *batch[i];
        if (s.input.rows() != w.weightIh.cols() || s.input.cols() < 1)
            throw std::invalid_argument("sequence " + std::to_string(i) + ": input is " + shapeText(s.input) +
                                        ", expected " + std::to_string(w.weightIh.cols()) + " x T with T >= 1");
        if (targets && (s.target.rows() != w.linearWeight.rows() || s.target.cols() != s.input.cols()))
            throw std::invalid_argument("sequence " + std::to_string(i) + ": target is " + shapeText(s.target) +
                                        ", expected " + std::to_string(w.linearWeight.rows()) + " x " +
                                        std::to_string(s.input.cols()));
    }
}

}  // namespace

double GruTrainer::lossAndGradients(const GruWeights &w, const std::vector<const TrainingSequence *> &batch, Loss loss,
                                    DropoutDraw dropout, int threads, GruGradients &gradients)
{
    checkWeights(w, int(w.weightIh.cols()), int(w.linearWeight.rows()));
    checkBatch(w, batch, true);
    m_impl->weights.build(w, true);
    m_impl->split(batch, threads);
    m_impl->runAll(threads, [&](Worker &work) { m_impl->run(work, loss, dropout, true, false); });
    // Summed in thread order: the same bits for the same thread count.
    PaddedGradients &total = m_impl->workers[0].gradients;
    double value = m_impl->workers[0].loss;
    for (size_t k = 1; k < m_impl->workers.size(); ++k) {
        total.add(m_impl->workers[k].gradients);
        value += m_impl->workers[k].loss;
    }
    const Index H = m_impl->weights.H, P = m_impl->weights.P;
    gradients = zeroLike(w);
    for (int g = 0; g < 3; ++g) {
        gradients.weightIh.middleRows(g * H, H) = total.inputWeights.middleRows(g * P, H);
        gradients.weightHh.middleRows(g * H, H) = total.recurrentWeights.block(g * P, 0, H, H);
        gradients.biasIh.segment(g * H, H) = total.inputBias.segment(g * P, H);
        gradients.biasHh.segment(g * H, H) = total.recurrentBias.segment(g * P, H);
    }
    gradients.linearWeight = total.outputWeightsT.topRows(H).transpose();
    gradients.linearBias = total.outputBias;
    return value;
}

double GruTrainer::loss(const GruWeights &w, const std::vector<const TrainingSequence *> &batch, Loss loss, int threads)
{
    checkWeights(w, int(w.weightIh.cols()), int(w.linearWeight.rows()));
    checkBatch(w, batch, true);
    m_impl->weights.build(w, false);
    m_impl->split(batch, threads);
    m_impl->runAll(threads, [&](Worker &work) { m_impl->run(work, loss, {}, false, false); });
    double value = 0;
    for (const Worker &work : m_impl->workers)
        value += work.loss;
    return value;
}

std::vector<FrameMatrix> GruTrainer::predict(const GruWeights &w, const std::vector<const TrainingSequence *> &batch,
                                             int threads)
{
    checkWeights(w, int(w.weightIh.cols()), int(w.linearWeight.rows()));
    checkBatch(w, batch, false);
    m_impl->weights.build(w, false);
    m_impl->split(batch, threads);
    m_impl->runAll(threads, [&](Worker &work) { m_impl->run(work, Loss::Mse, {}, false, true); });
    std::vector<FrameMatrix> out(batch.size());
    for (Worker &work : m_impl->workers)
        for (size_t s = 0; s < work.sequences.size(); ++s)
            out[size_t(work.indices[s])] = std::move(work.predictions[s]);
    return out;
}

}  // namespace aubs::train
