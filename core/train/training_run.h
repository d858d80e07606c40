#pragma once
// A training of GRUNetPack, one epoch at a time, resumable bit for bit.
//
// Each epoch: the training sequences in a new random order (the paper's
// DataLoader(shuffle=True); our own Fisher-Yates on mt19937_64, seeded), cut into batches of
// batchSize; per batch the summed loss, its gradient (gru_trainer.h) and one Adam step at the
// epoch's scheduled rate; then the validation loss with dropout off. The epoch's train and
// validation losses are the mean over its batches of the batch loss (a sum over the batch's
// sequences, the paper's code), validation cut in batches of batchSize in its given order.
// Early stopping: the best validation loss so far is kept with its weights; patience epochs
// without a strictly lower one end the run.
//
// The whole state (options, weights, Adam moments and step, epoch and so the schedule position,
// the RNG, best so far, patience counter, history) is what saveState() writes; a run restored
// from it continues exactly as the uninterrupted one, to the same final weights bit for bit.
// The training and validation sequences are not copied: the caller keeps them alive (and
// unchanged) as long as the run. saveState() records their count and lengths so that restore()
// refuses other data.

#include "core/train/adam.h"
#include "core/train/gru_trainer.h"
#include "core/train/schedule.h"

#include <QByteArray>
#include <atomic>
#include <functional>
#include <memory>

namespace aubs::train {

struct TrainingOptions {
    int hidden = 256;
    int batchSize = 8;
    Loss loss = Loss::Rmse;
    AdamOptions adam;
    Schedule schedule;
    int patience = 10;
    int epochs = 100;
    double dropout = 0.1;
    bool shuffle = true;  // the paper's DataLoader(shuffle=True); false: the given order every epoch
    quint64 seed = 42;    // batch order and dropout masks
    int threads = 1;      // the same seed and threads give bit-identical weights
    bool keepLastEpoch = false;  // the paper's notebook: evaluate the last epoch's weights, not the best
};

struct EpochRecord {
    int epoch = 0;  // 0-based
    double trainLoss = 0, validationLoss = 0, learningRate = 0, seconds = 0;
};

class TrainingRun {
public:
    // Throws std::invalid_argument on options out of range (hidden, batchSize, epochs,
    // patience >= 1, 0 <= dropout < 1, threads >= 1), an empty training or validation set, a
    // sequence whose input and target do not fit (17 x T, 52 x T of the initial weights' shapes,
    // T >= 1) or initial weights of another shape than options.hidden.
    TrainingRun(TrainingOptions options, const std::vector<TrainingSequence> &train,
                const std::vector<TrainingSequence> &validation, infer::GruWeights initial);
    TrainingRun(TrainingRun &&) noexcept;
    TrainingRun &operator=(TrainingRun &&) noexcept;
    ~TrainingRun();

    // Trains one epoch, then validates. onBatch (may be empty) is called after each batch.
    // Returns false once the run has finished (epochs done or patience exhausted), before or
    // by this epoch. When *cancel becomes true the epoch is abandoned and the run is left
    // exactly as before it (all or nothing); it then returns !finished().
    bool runEpoch(const std::atomic_bool *cancel,
                  const std::function<void(int batch, int batches, double batchLoss)> &onBatch);

    bool finished() const;
    const TrainingOptions &options() const;
    const std::vector<EpochRecord> &history() const;
    int bestEpoch() const;  // -1 before the first epoch
    double bestValidationLoss() const;
    // The best epoch's weights, or the last epoch's with keepLastEpoch; the initial weights
    // before the first epoch.
    const infer::GruWeights &resultWeights() const;
    const infer::GruWeights &currentWeights() const;

    // The whole training state, to be written (atomically) after every epoch.
    QByteArray saveState() const;
    // Throws std::invalid_argument when state is not a training state of this version, is
    // truncated, or was saved with other data (count or lengths of the sequences).
    static TrainingRun restore(const QByteArray &state, const std::vector<TrainingSequence> &train,
                               const std::vector<TrainingSequence> &validation);

private:
    struct State;
    TrainingRun(std::unique_ptr<State> state);
    std::unique_ptr<State> m_state;
};

}  // namespace aubs::train
