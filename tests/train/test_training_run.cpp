// The training loop: it learns, stops early, keeps the best epoch (or the last, the paper's
// notebook), cancels all or nothing, and a run saved after any epoch and restored (the process
// killed in between) ends with the same weights, bit for bit, as one that never stopped.

#include "core/infer/gru_network.h"
#include "core/train/training_run.h"
#include "training_fixtures.h"

#include <QTest>
#include <random>

using namespace aubs;
using namespace aubs::train;

namespace {

// Teacher data: a random GRUNetPack with larger weights maps random AU-like sequences to targets.
std::vector<TrainingSequence> teacherData(int count, quint64 seed)
{
    const infer::GruWeights teacher = initialWeights(17, 12, 52, 0.4, 1234);
    std::mt19937_64 rng(seed);
    std::vector<TrainingSequence> out;
    GruTrainer trainer;
    for (int i = 0; i < count; ++i) {
        const int T = 4 + int(rng() % 37);
        TrainingSequence s{(Eigen::MatrixXf::Random(17, T).array() * 0.5f + 0.5f).matrix(), {}};
        out.push_back(std::move(s));
    }
    const auto predictions = trainer.predict(teacher, test::sequencePointers(out), 1);
    for (size_t i = 0; i < out.size(); ++i)
        out[i].target = predictions[i];
    return out;
}

TrainingOptions smallOptions()
{
    TrainingOptions o;
    o.hidden = 16;
    o.batchSize = 4;
    o.epochs = 6;
    o.patience = 10;
    o.adam.learningRate = 1e-2;
    o.dropout = 0.1;
    o.threads = 2;
    o.seed = 99;
    o.schedule.kind = Schedule::Cosine;
    o.schedule.tMax = 5;
    return o;
}

void runToEnd(TrainingRun &run)
{
    while (run.runEpoch(nullptr, {})) {
    }
}

}  // namespace

class TestTrainingRun : public QObject {
    Q_OBJECT

    std::vector<TrainingSequence> m_train = teacherData(30, 1), m_validation = teacherData(9, 2);

private slots:
    void learnsTheTeacher()
    {
        TrainingOptions o = smallOptions();
        o.epochs = 30;
        o.patience = 30;
        o.schedule.kind = Schedule::Step;
        o.schedule.stepSize = 10;
        o.schedule.gamma = 0.5;
        // Not the paper's N(0, 0.01): with it about half the output channels start below the
        // ReLU's zero for every input and never get a gradient (the paper's model does the same).
        TrainingRun run(o, m_train, m_validation, initialWeights(17, 16, 52, 0.2, 5));
        int batches = 0;
        while (run.runEpoch(nullptr, [&](int batch, int total, double loss) {
            QCOMPARE(total, 8);  // 30 sequences in batches of 4
            QVERIFY(batch >= 1 && batch <= total && std::isfinite(loss));
            ++batches;
        })) {
        }
        QCOMPARE(batches, 30 * 8);
        const auto &h = run.history();
        QCOMPARE(int(h.size()), 30);
        QVERIFY2(h.back().validationLoss < 0.6 * h.front().validationLoss,
                 qPrintable(QStringLiteral("%1 -> %2").arg(h.front().validationLoss).arg(h.back().validationLoss)));
        for (int e = 0; e < 30; ++e) {
            QCOMPARE(h[size_t(e)].epoch, e);
            QCOMPARE(h[size_t(e)].learningRate, o.schedule.rateAt(e, o.adam.learningRate));
        }
        // The trained model runs through the existing inference with the trainer's outputs.
        const infer::GruNetwork net(QStringLiteral("GRUNetPack"), run.resultWeights(), true);
        GruTrainer trainer;
        const auto ours = trainer.predict(run.resultWeights(), test::sequencePointers(m_validation), 2);
        for (size_t i = 0; i < m_validation.size(); ++i) {
            const infer::FrameMatrix theirs = net.predictOne(m_validation[i].input);
            QCOMPARE(theirs.cols(), ours[i].cols());
            QVERIFY2((theirs - ours[i]).cwiseAbs().maxCoeff() <= 1e-6f, qPrintable(QString::number(i)));
        }
    }

    void keepsTheBestEpochOrTheLast()
    {
        for (bool last : {false, true}) {
            TrainingOptions o = smallOptions();
            o.adam.learningRate = 0.2;  // noisy on purpose: the best epoch is rarely the last
            o.schedule.kind = Schedule::None;
            o.epochs = 12;
            o.patience = 3;
            o.keepLastEpoch = last;
            TrainingRun run(o, m_train, m_validation, initialWeights(17, 16, 52, 0.01, 5));
            runToEnd(run);
            QVERIFY(run.finished());
            QVERIFY(!run.runEpoch(nullptr, {}));
            const auto &h = run.history();
            int best = 0;
            for (size_t e = 0; e < h.size(); ++e)
                if (h[e].validationLoss < h[size_t(best)].validationLoss)
                    best = int(e);
            QCOMPARE(run.bestEpoch(), best);
            QCOMPARE(run.bestValidationLoss(), h[size_t(best)].validationLoss);
            // Stopped by patience exactly when patience epochs passed without improvement.
            if (int(h.size()) < o.epochs)
                QCOMPARE(int(h.size()) - 1 - best, o.patience);
            // The kept weights score what the history says.
            GruTrainer trainer;
            double sum = 0;
            int batches = 0;
            for (size_t i = 0; i < m_validation.size(); i += size_t(o.batchSize), ++batches) {
                std::vector<const TrainingSequence *> batch;
                for (size_t j = i; j < std::min(m_validation.size(), i + size_t(o.batchSize)); ++j)
                    batch.push_back(&m_validation[j]);
                sum += trainer.loss(run.resultWeights(), batch, o.loss, o.threads);
            }
            QCOMPARE(sum / batches, last ? h.back().validationLoss : h[size_t(best)].validationLoss);
            QCOMPARE(test::bitIdentical(run.resultWeights(), run.currentWeights()), last || best == int(h.size()) - 1);
        }
    }

    void resumedRunEndsBitIdentical()
    {
        const TrainingOptions o = smallOptions();
        const infer::GruWeights initial = initialWeights(17, 16, 52, 0.01, 5);
        TrainingRun straight(o, m_train, m_validation, initial);
        runToEnd(straight);
        QCOMPARE(int(straight.history().size()), o.epochs);
        for (int stopAfter : {1, 4}) {
            QByteArray saved;
            {
                TrainingRun first(o, m_train, m_validation, initial);
                for (int e = 0; e < stopAfter; ++e)
                    first.runEpoch(nullptr, {});
                saved = first.saveState();
            }  // the process "dies" here: only the saved bytes survive
            TrainingRun resumed = TrainingRun::restore(saved, m_train, m_validation);
            QCOMPARE(int(resumed.history().size()), stopAfter);
            runToEnd(resumed);
            QVERIFY(test::bitIdentical(resumed.resultWeights(), straight.resultWeights()));
            QVERIFY(test::bitIdentical(resumed.currentWeights(), straight.currentWeights()));
            QCOMPARE(resumed.bestEpoch(), straight.bestEpoch());
            for (size_t e = 0; e < straight.history().size(); ++e) {
                QCOMPARE(resumed.history()[e].trainLoss, straight.history()[e].trainLoss);
                QCOMPARE(resumed.history()[e].validationLoss, straight.history()[e].validationLoss);
            }
        }
    }

    void cancelLeavesTheRunAsBefore()
    {
        const TrainingOptions o = smallOptions();
        const infer::GruWeights initial = initialWeights(17, 16, 52, 0.01, 5);
        TrainingRun straight(o, m_train, m_validation, initial);
        runToEnd(straight);

        TrainingRun run(o, m_train, m_validation, initial);
        run.runEpoch(nullptr, {});
        const QByteArray before = run.saveState();
        std::atomic_bool cancel{false};
        QVERIFY(run.runEpoch(&cancel, [&](int batch, int, double) { cancel = batch == 3; }));
        QCOMPARE(int(run.history().size()), 1);
        QCOMPARE(run.saveState(), before);
        runToEnd(run);
        QVERIFY(test::bitIdentical(run.currentWeights(), straight.currentWeights()));
    }

    void restoreRefusesOtherStates()
    {
        const TrainingOptions o = smallOptions();
        TrainingRun run(o, m_train, m_validation, initialWeights(17, 16, 52, 0.01, 5));
        run.runEpoch(nullptr, {});
        const QByteArray state = run.saveState();
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, TrainingRun::restore(state.left(state.size() / 2), m_train, m_validation));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, TrainingRun::restore(state.left(10), m_train, m_validation));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, TrainingRun::restore(QByteArray("not a state"), m_train, m_validation));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, TrainingRun::restore(state + "x", m_train, m_validation));
        // Other data: fewer sequences, or the same lengths with other values.
        std::vector<TrainingSequence> fewer(m_validation.begin(), m_validation.end() - 1);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, TrainingRun::restore(state, m_train, fewer));
        std::vector<TrainingSequence> changed = m_validation;
        changed[3].target(5, 1) += 0.5f;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, TrainingRun::restore(state, m_train, changed));
        // The untouched state restores.
        QVERIFY(TrainingRun::restore(state, m_train, m_validation).history().size() == 1);
    }

    void badOptionsAndDataAreRefused()
    {
        const infer::GruWeights w = initialWeights(17, 16, 52, 0.01, 5);
        TrainingOptions o = smallOptions();
        const std::vector<TrainingSequence> empty;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, TrainingRun(o, empty, m_validation, w));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, TrainingRun(o, m_train, empty, w));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, TrainingRun(o, m_train, m_validation, initialWeights(17, 8, 52, 0.01, 5)));
        std::vector<TrainingSequence> bad = m_train;
        bad[2].target = Eigen::MatrixXf::Zero(52, bad[2].input.cols() + 1);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, TrainingRun(o, bad, m_validation, w));
        o.dropout = 1.0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, TrainingRun(o, m_train, m_validation, w));
        o = smallOptions();
        o.batchSize = 0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, TrainingRun(o, m_train, m_validation, w));
    }
};

QTEST_GUILESS_MAIN(TestTrainingRun)
#include "test_training_run.moc"
