// Backpropagation, losses, Adam and the schedules against PyTorch (fixtures from
// tools/train/make_training_fixtures.py), and the properties the trainer promises: its forward is
// inference's, dropout masks are Bernoulli with the right scaling and off at evaluation, the same
// thread count gives the same bits.

#include "core/infer/gru_network.h"
#include "training_fixtures.h"

#include <QTest>

using namespace aubs;
using namespace aubs::train;

namespace {

constexpr double kTolerance = 1e-5;

Loss lossNamed(const QString &name)
{
    return name == QLatin1String("l1") ? Loss::L1 : name == QLatin1String("mse") ? Loss::Mse : Loss::Rmse;
}

Schedule scheduleFrom(const QJsonObject &o)
{
    Schedule s;
    const QString kind = o.value(QLatin1String("kind")).toString();
    s.kind = kind == QLatin1String("step")        ? Schedule::Step
             : kind == QLatin1String("multistep") ? Schedule::MultiStep
             : kind == QLatin1String("cosine")    ? Schedule::Cosine
                                                  : Schedule::None;
    s.stepSize = o.value(QLatin1String("stepSize")).toInt(30);
    s.gamma = o.value(QLatin1String("gamma")).toDouble(0.1);
    for (const QJsonValue &m : o.value(QLatin1String("milestones")).toArray())
        s.milestones.push_back(m.toInt());
    s.tMax = o.value(QLatin1String("tMax")).toInt(100);
    s.etaMin = o.value(QLatin1String("etaMin")).toDouble(0);
    return s;
}

}  // namespace

class TestGruTrainer : public QObject {
    Q_OBJECT

private slots:
    void gradientsMatchPyTorch_data()
    {
        QTest::addColumn<QString>("initial");
        QTest::addColumn<QString>("gradients");
        QTest::addColumn<int>("hidden");
        QTest::addColumn<QString>("loss");
        QTest::addColumn<int>("threads");
        const QJsonObject index = test::trainingFixtureIndex();
        const int H = index.value(QLatin1String("hidden")).toInt();
        for (const QString loss : {QStringLiteral("l1"), QStringLiteral("mse"), QStringLiteral("rmse")})
            for (int threads : {1, 2})
                QTest::newRow(qPrintable(QStringLiteral("H%1 %2 threads %3").arg(H).arg(loss).arg(threads)))
                    << QStringLiteral("initial.f32") << QStringLiteral("grad_%1.f32").arg(loss) << H << loss << threads;
        QTest::newRow("H13 rmse (padded units)") << QStringLiteral("initial_h13.f32") << QStringLiteral("grad_h13_rmse.f32")
                                                 << 13 << QStringLiteral("rmse") << 2;
    }
    void gradientsMatchPyTorch()
    {
        QFETCH(QString, initial);
        QFETCH(QString, gradients);
        QFETCH(int, hidden);
        QFETCH(QString, loss);
        QFETCH(int, threads);
        const auto sequences = test::trainingFixtureSequences();
        const infer::GruWeights w = test::trainingFixtureParameters(initial, hidden);
        const infer::GruWeights expected = test::trainingFixtureParameters(gradients, hidden);
        GruTrainer trainer;
        GruGradients got;
        const double value = trainer.lossAndGradients(w, test::sequencePointers(sequences), lossNamed(loss), {}, threads, got);
        QString worst;
        const double error = test::worstRelativeError(got, expected, &worst);
        QVERIFY2(error <= kTolerance, qPrintable(QStringLiteral("%1: relative error %2").arg(worst).arg(error)));
        if (hidden == test::trainingFixtureIndex().value(QLatin1String("hidden")).toInt()) {
            const double torchLoss = test::trainingFixtureIndex()
                                         .value(QLatin1String("gradients"))
                                         .toObject()
                                         .value(loss)
                                         .toObject()
                                         .value(QLatin1String("loss"))
                                         .toDouble();
            QVERIFY2(std::abs(value - torchLoss) <= kTolerance * std::abs(torchLoss),
                     qPrintable(QStringLiteral("loss %1, PyTorch %2").arg(value, 0, 'g', 10).arg(torchLoss, 0, 'g', 10)));
            // The loss without gradients (evaluation) is the same number.
            QCOMPARE(trainer.loss(w, test::sequencePointers(sequences), lossNamed(loss), threads), value);
        }
    }

    void adamStepsMatchPyTorch_data()
    {
        QTest::addColumn<QJsonObject>("adamCase");
        for (const QJsonValue &v : test::trainingFixtureIndex().value(QLatin1String("adam")).toArray())
            QTest::newRow(qPrintable(v.toObject().value(QLatin1String("name")).toString())) << v.toObject();
    }
    void adamStepsMatchPyTorch()
    {
        QFETCH(QJsonObject, adamCase);
        const QJsonObject index = test::trainingFixtureIndex();
        const int H = index.value(QLatin1String("hidden")).toInt();
        const auto sequences = test::trainingFixtureSequences();
        infer::GruWeights w = test::trainingFixtureParameters(QStringLiteral("initial.f32"), H);
        AdamOptions options;
        options.learningRate = adamCase.value(QLatin1String("lr")).toDouble();
        options.weightDecay = adamCase.value(QLatin1String("weightDecay")).toDouble();
        const Schedule schedule = scheduleFrom(adamCase.value(QLatin1String("schedule")).toObject());
        const Loss loss = lossNamed(adamCase.value(QLatin1String("loss")).toString());
        AdamOptimizer adam(options, w);
        GruTrainer trainer;
        GruGradients g;
        const int epochs = index.value(QLatin1String("epochs")).toInt();
        for (int epoch = 0; epoch < epochs; ++epoch)
            for (const QJsonValue &b : index.value(QLatin1String("batches")).toArray()) {
                std::vector<const TrainingSequence *> batch;
                for (const QJsonValue &i : b.toArray())
                    batch.push_back(&sequences[size_t(i.toInt())]);
                trainer.lossAndGradients(w, batch, loss, {}, 1, g);
                adam.step(w, g, schedule.rateAt(epoch, options.learningRate));
            }
        QCOMPARE(adam.steps(), qint64(epochs * index.value(QLatin1String("batches")).toArray().size()));
        const infer::GruWeights expected =
            test::trainingFixtureParameters(adamCase.value(QLatin1String("file")).toString(), H);
        QString worst;
        const double error = test::worstRelativeError(w, expected, &worst);
        QVERIFY2(error <= kTolerance, qPrintable(QStringLiteral("%1: relative error %2").arg(worst).arg(error)));
    }

    void schedulesMatchPyTorch()
    {
        for (const QJsonValue &v : test::trainingFixtureIndex().value(QLatin1String("schedules")).toArray()) {
            const QJsonObject o = v.toObject();
            const Schedule s = scheduleFrom(o.value(QLatin1String("schedule")).toObject());
            const double base = o.value(QLatin1String("base")).toDouble();
            const QJsonArray rates = o.value(QLatin1String("rates")).toArray();
            QVERIFY(rates.size() >= 40);
            for (int e = 0; e < rates.size(); ++e) {
                const double torch = rates[e].toDouble(), ours = s.rateAt(e, base);
                QVERIFY2(std::abs(ours - torch) <= 1e-12 + 1e-9 * std::abs(torch),
                         qPrintable(QStringLiteral("kind %1 epoch %2: %3, PyTorch %4")
                                        .arg(int(s.kind)).arg(e).arg(ours, 0, 'g', 17).arg(torch, 0, 'g', 17)));
            }
        }
    }

    void forwardIsInferences()
    {
        // A trained model runs through the existing inference: the same outputs.
        const auto sequences = test::trainingFixtureSequences();
        for (int H : {13, 16}) {
            const infer::GruWeights w = test::trainingFixtureParameters(
                H == 13 ? QStringLiteral("initial_h13.f32") : QStringLiteral("initial.f32"), H);
            GruTrainer trainer;
            const auto ours = trainer.predict(w, test::sequencePointers(sequences), 2);
            const infer::GruNetwork net(QStringLiteral("GRUNetPack"), w, true);
            std::vector<const infer::FrameMatrix *> inputs;
            for (const auto &s : sequences)
                inputs.push_back(&s.input);
            const auto theirs = net.predict(inputs, 1);
            QCOMPARE(ours.size(), theirs.size());
            for (size_t i = 0; i < ours.size(); ++i) {
                QCOMPARE(ours[i].rows(), theirs[i].rows());
                QCOMPARE(ours[i].cols(), theirs[i].cols());
                QVERIFY2((ours[i] - theirs[i]).cwiseAbs().maxCoeff() <= 1e-6f, qPrintable(QString::number(i)));
            }
        }
    }

    void dropoutMasksAreBernoulli()
    {
        for (double p : {0.1, 0.5}) {
            const DropoutDraw draw{p, 7};
            const infer::FrameMatrix mask = GruTrainer::dropoutMask(draw, 3, 52, 4000);
            const float scale = float(1.0 / (1.0 - p));
            const Eigen::Index dropped = (mask.array() == 0.0f).count();
            QCOMPARE(dropped + (mask.array() == scale).count(), mask.size());  // only 0 and 1 / (1 - p)
            const double n = double(mask.size());
            const double sigma = std::sqrt(n * p * (1 - p));
            QVERIFY2(std::abs(double(dropped) - n * p) < 5 * sigma, qPrintable(QString::number(double(dropped) / n)));
            // Each batch position and each draw gets its own mask; the same draw, the same mask.
            QVERIFY(GruTrainer::dropoutMask(draw, 4, 52, 4000) != mask);
            QVERIFY(GruTrainer::dropoutMask({p, 8}, 3, 52, 4000) != mask);
            QVERIFY(GruTrainer::dropoutMask(draw, 3, 52, 4000) == mask);
        }
    }

    void dropoutActsInTrainingOnly()
    {
        const auto sequences = test::trainingFixtureSequences();
        const auto batch = test::sequencePointers(sequences);
        const infer::GruWeights w = test::trainingFixtureParameters(QStringLiteral("initial.f32"), 16);
        GruTrainer trainer;
        GruGradients plain, dropped;
        const double without = trainer.lossAndGradients(w, batch, Loss::Mse, {}, 1, plain);
        const double with = trainer.lossAndGradients(w, batch, Loss::Mse, {0.5, 11}, 1, dropped);
        QVERIFY(with != without);
        QVERIFY(test::worstRelativeError(dropped, plain) > 1e-3);
        // Evaluation ignores dropout: predictions and the evaluation loss are the p = 0 ones.
        QCOMPARE(trainer.loss(w, batch, Loss::Mse, 1), without);
    }

    void sameThreadsSameBits()
    {
        const auto sequences = test::trainingFixtureSequences();
        const auto batch = test::sequencePointers(sequences);
        const infer::GruWeights w0 = test::trainingFixtureParameters(QStringLiteral("initial.f32"), 16);
        for (int threads : {1, 2}) {
            infer::GruWeights result[2];
            for (auto &w : result) {
                w = w0;
                GruTrainer trainer;
                AdamOptimizer adam({}, w);
                GruGradients g;
                for (int step = 0; step < 5; ++step) {
                    trainer.lossAndGradients(w, batch, Loss::Rmse, {0.1, quint64(step)}, threads, g);
                    adam.step(w, g, 1e-2);
                }
            }
            QVERIFY(test::bitIdentical(result[0], result[1]));
            QVERIFY(!test::bitIdentical(result[0], w0));
        }
    }

    void initialWeightsArePapers()
    {
        const infer::GruWeights w = initialWeights(17, 256, 52, 0.01, 42);
        QCOMPARE(w.weightIh.rows(), 768);
        QCOMPARE(w.weightHh.cols(), 256);
        QCOMPARE(w.linearWeight.rows(), 52);
        const double mean = w.weightHh.cast<double>().mean();
        const double sd = std::sqrt((w.weightHh.cast<double>().array() - mean).square().mean());
        QVERIFY2(std::abs(mean) < 1e-4 && std::abs(sd - 0.01) < 2e-4, qPrintable(QStringLiteral("%1 %2").arg(mean).arg(sd)));
        QVERIFY(test::bitIdentical(w, initialWeights(17, 256, 52, 0.01, 42)));
        QVERIFY(!test::bitIdentical(w, initialWeights(17, 256, 52, 0.01, 43)));
    }

    void badShapesAreRefused()
    {
        const auto sequences = test::trainingFixtureSequences();
        infer::GruWeights w = test::trainingFixtureParameters(QStringLiteral("initial.f32"), 16);
        GruTrainer trainer;
        GruGradients g;
        TrainingSequence wrong{Eigen::MatrixXf::Zero(16, 5), Eigen::MatrixXf::Zero(52, 5)};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, trainer.lossAndGradients(w, {&wrong}, Loss::Mse, {}, 1, g));
        TrainingSequence mismatch{Eigen::MatrixXf::Zero(17, 5), Eigen::MatrixXf::Zero(52, 4)};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, trainer.lossAndGradients(w, {&mismatch}, Loss::Mse, {}, 1, g));
        w.biasHh.resize(3);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 trainer.lossAndGradients(w, test::sequencePointers(sequences), Loss::Mse, {}, 1, g));
    }
};

QTEST_GUILESS_MAIN(TestGruTrainer)
#include "test_gru_trainer.moc"
