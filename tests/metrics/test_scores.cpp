// Recording-level and per-blend-shape scores against values worked out by hand.

#include "core/metrics/scores.h"

#include <QTest>
#include <random>
#include <cmath>

using namespace aubs::metrics;

namespace {

Eigen::MatrixXd mat(int rows, int cols, std::initializer_list<double> rowMajor)
{
    Eigen::MatrixXd m(rows, cols);
    auto it = rowMajor.begin();
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
            m(r, c) = *it++;
    return m;
}

}  // namespace

class TestScores : public QObject {
    Q_OBJECT
private slots:
    void pooledValuesByHand()
    {
        // t = [0, 1, 2, 3], p = [0, 1, 1, 5] flattened over 2 frames x 2 shapes.
        const Eigen::MatrixXd t = mat(2, 2, {0, 1, 2, 3});
        const Eigen::MatrixXd p = mat(2, 2, {0, 1, 1, 5});
        const Scores s = pooledScores(t, p, {});
        // squared errors 0, 0, 1, 4 -> MSE 1.25; RMSE includes the paper's 1e-7.
        QCOMPARE(s.rmse, std::sqrt(1.25 + 1e-7));
        QCOMPARE(s.mae, 0.75);
        // mean(t) = 1.5, SStot = 2.25+0.25+0.25+2.25 = 5, SSres = 5 -> R2 = 0.
        QCOMPARE(s.r2, 0.0);
        // <t,p> = 0+1+2+15 = 18, |t| = sqrt(14), |p| = sqrt(27).
        QCOMPARE(s.cosine, 18.0 / (std::sqrt(14.0) * std::sqrt(27.0)));
        // active t: 3 (1,2,3), active p: 3 (1,1,5), both: 3.
        QCOMPARE(s.precision, 1.0);
        QCOMPARE(s.recall, 1.0);
        QCOMPARE(s.values, qint64(4));
        QVERIFY(std::isnan(s.pearson));
    }

    // The pooled scores come from per-column sums (no second pass over the flattened data):
    // they equal a direct two-pass computation in long double, also when the columns' means
    // are far apart and their spread small (where a careless one-pass formula loses digits).
    void pooledFromColumnsEqualsFlattenedTwoPass()
    {
        std::mt19937 rng(5);
        std::normal_distribution<double> noise(0.0, 1e-3);
        Eigen::MatrixXd t(500, 52), p(500, 52);
        for (int c = 0; c < 52; ++c)
            for (int r = 0; r < 500; ++r) {
                t(r, c) = 100.0 * c + noise(rng);
                p(r, c) = t(r, c) + noise(rng);
            }
        long double mean = 0, ssTot = 0, ssRes = 0;
        for (Eigen::Index i = 0; i < t.size(); ++i)
            mean += t.data()[i];
        mean /= t.size();
        for (Eigen::Index i = 0; i < t.size(); ++i) {
            ssTot += (t.data()[i] - mean) * (t.data()[i] - mean);
            ssRes += (p.data()[i] - t.data()[i]) * (p.data()[i] - t.data()[i]);
        }
        const double r2 = double(1.0L - ssRes / ssTot);
        const Scores s = pooledScores(t, p, {});
        QVERIFY2(std::abs(s.r2 - r2) <= 1e-12 * std::abs(r2), qPrintable(QString::number(s.r2 - r2)));
        const RecordingScores both = scoreRecording(t, p, QStringList(), {});
        QCOMPARE(both.overall.r2, s.r2);
        QCOMPARE(both.overall.rmse, s.rmse);
        QCOMPARE(both.channels.size(), size_t(52));
        QCOMPARE(both.channels[7].scores.pearson, channelScores(t, p, QStringList(), {})[7].scores.pearson);
    }

    void activationIsExactZeroByDefault()
    {
        const Eigen::MatrixXd t = mat(1, 4, {0, 0.5, 0.001, 0});
        const Eigen::MatrixXd p = mat(1, 4, {0.002, 0.4, 0, 0});
        const Scores s = pooledScores(t, p, {});
        // p active at 0 and 1, t active at 1 and 2; both at 1.
        QCOMPARE(s.precision, 0.5);
        QCOMPARE(s.recall, 0.5);
        // With a threshold of 0.01 only index 1 is active on either side.
        const Scores th = pooledScores(t, p, ActivationRule{0.01});
        QCOMPARE(th.precision, 1.0);
        QCOMPARE(th.recall, 1.0);
    }

    void nothingActiveGivesThePapersZero()
    {
        const Eigen::MatrixXd z = Eigen::MatrixXd::Zero(3, 2);
        const Eigen::MatrixXd t = mat(3, 2, {0, 1, 0, 1, 0, 1});
        const Scores s = pooledScores(t, z, {});
        QCOMPARE(s.precision, 0.0);  // no active prediction: the paper's code returns TP = 0
        QCOMPARE(s.recall, 0.0);
        QVERIFY(std::isnan(s.cosine));  // zero vector: undefined, not 0
    }

    void perShapeScores()
    {
        // shape 0: p = 2t (Pearson 1); shape 1: constant ground truth (R2, Pearson undefined).
        const Eigen::MatrixXd t = mat(3, 2, {1, 0, 2, 0, 3, 0});
        const Eigen::MatrixXd p = mat(3, 2, {2, 0, 4, 0.5, 6, 0});
        const auto ch = channelScores(t, p, {QStringLiteral("jawOpen"), QStringLiteral("tongueOut")}, {});
        QCOMPARE(int(ch.size()), 2);
        QCOMPARE(ch[0].name, QStringLiteral("jawOpen"));
        QVERIFY(qFuzzyCompare(ch[0].scores.pearson, 1.0));
        // SSres = 1+4+9 = 14, SStot = 2 -> R2 = -6.
        QCOMPARE(ch[0].scores.r2, -6.0);
        QCOMPARE(ch[0].scores.mae, 2.0);
        QVERIFY(std::isnan(ch[1].scores.r2));
        QVERIFY(std::isnan(ch[1].scores.pearson));
        QVERIFY(std::isnan(ch[1].scores.recall));  // never active in the ground truth
        QCOMPARE(ch[1].scores.precision, 0.0);     // one active prediction, none true
    }

    void perfectPredictionScoresPerfectly()
    {
        Eigen::MatrixXd t = Eigen::MatrixXd::Random(50, 52).cwiseAbs();
        const Scores s = pooledScores(t, t, {});
        QCOMPARE(s.rmse, std::sqrt(1e-7));
        QCOMPARE(s.mae, 0.0);
        QCOMPARE(s.r2, 1.0);
        QVERIFY(qFuzzyCompare(s.cosine, 1.0));
    }

    void emptyInputIsUndefined()
    {
        const Scores s = pooledScores(Eigen::MatrixXd(0, 52), Eigen::MatrixXd(0, 52), {});
        QVERIFY(std::isnan(s.rmse));
        QVERIFY(std::isnan(s.r2));
        QCOMPARE(s.values, qint64(0));
    }
};

QTEST_GUILESS_MAIN(TestScores)
#include "test_scores.moc"
