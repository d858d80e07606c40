#include "core/metrics/scores.h"

#include <cmath>
#include <limits>

namespace aubs::metrics {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Sums over a set of paired values, accumulated in one pass; every metric derives from them.
struct Sums {
    qint64 n = 0;
    double sumT = 0, sumP = 0, sumTT = 0, sumPP = 0, sumTP = 0, sumSq = 0, sumAbs = 0;
    qint64 activeT = 0, activeP = 0, activeBoth = 0;

    void add(double t, double p, const ActivationRule &rule)
    {
        ++n;
        sumT += t;
        sumP += p;
        sumTT += t * t;
        sumPP += p * p;
        sumTP += t * p;
        const double d = p - t;
        sumSq += d * d;
        sumAbs += std::abs(d);
        const bool at = rule.isActive(t), ap = rule.isActive(p);
        activeT += at;
        activeP += ap;
        activeBoth += at && ap;
    }
};

// Centred sums of squares by a second pass: the one-pass form sum(t^2) - n*mean^2 loses digits
// when values are nearly constant, and R2 and Pearson are ratios of exactly such terms.
struct Centred {
    double ssT = 0, ssP = 0, sp = 0;
};

Scores finish(const Sums &s, const Centred &c, bool paperZeroDivision, bool withPearson)
{
    Scores r;
    r.values = s.n;
    if (s.n == 0) {
        r.rmse = r.mae = r.r2 = r.cosine = r.pearson = r.precision = r.recall = kNaN;
        return r;
    }
    const double n = double(s.n);
    r.rmse = std::sqrt(s.sumSq / n + kPaperRmseEpsilon);
    r.mae = s.sumAbs / n;
    r.r2 = c.ssT > 0 ? 1.0 - s.sumSq / c.ssT : kNaN;
    const double norms = std::sqrt(s.sumTT) * std::sqrt(s.sumPP);
    r.cosine = norms > 0 ? s.sumTP / norms : kNaN;
    r.pearson = withPearson && c.ssT > 0 && c.ssP > 0 ? c.sp / std::sqrt(c.ssT * c.ssP) : kNaN;
    const double undefined = paperZeroDivision ? 0.0 : kNaN;
    r.precision = s.activeP > 0 ? double(s.activeBoth) / double(s.activeP) : undefined;
    r.recall = s.activeT > 0 ? double(s.activeBoth) / double(s.activeT) : undefined;
    return r;
}

void accumulate(const double *t, const double *p, Eigen::Index n, const ActivationRule &rule, Sums &s)
{
    for (Eigen::Index i = 0; i < n; ++i)
        s.add(t[i], p[i], rule);
}

void centre(const double *t, const double *p, Eigen::Index n, double meanT, double meanP, Centred &c)
{
    for (Eigen::Index i = 0; i < n; ++i) {
        const double dt = t[i] - meanT, dp = p[i] - meanP;
        c.ssT += dt * dt;
        c.ssP += dp * dp;
        c.sp += dt * dp;
    }
}

// One column's sums and centred sums (two passes over it).
struct ColumnStats {
    Sums sums;
    Centred centred;
};

ColumnStats columnStats(const double *t, const double *p, Eigen::Index n, const ActivationRule &rule)
{
    ColumnStats c;
    accumulate(t, p, n, rule, c.sums);
    if (c.sums.n > 0)
        centre(t, p, n, c.sums.sumT / double(c.sums.n), c.sums.sumP / double(c.sums.n), c.centred);
    return c;
}

// The pooled (flattened) scores from the columns' stats, without another pass over the data:
// sums add up, and centred sums about the pooled means follow from each column's by the
// parallel-variance identity ss = sum_j [ss_j + n_j (mean_j - mean)(mean'_j - mean')] (Chan et
// al.), which keeps the second pass's accuracy.
Scores pooledFrom(const std::vector<ColumnStats> &columns)
{
    Sums all;
    for (const ColumnStats &c : columns) {
        const Sums &s = c.sums;
        all.n += s.n;
        all.sumT += s.sumT;
        all.sumP += s.sumP;
        all.sumTT += s.sumTT;
        all.sumPP += s.sumPP;
        all.sumTP += s.sumTP;
        all.sumSq += s.sumSq;
        all.sumAbs += s.sumAbs;
        all.activeT += s.activeT;
        all.activeP += s.activeP;
        all.activeBoth += s.activeBoth;
    }
    Centred pooled;
    if (all.n > 0) {
        const double meanT = all.sumT / double(all.n), meanP = all.sumP / double(all.n);
        for (const ColumnStats &c : columns) {
            if (c.sums.n == 0)
                continue;
            const double n = double(c.sums.n), dt = c.sums.sumT / n - meanT, dp = c.sums.sumP / n - meanP;
            pooled.ssT += c.centred.ssT + n * dt * dt;
            pooled.ssP += c.centred.ssP + n * dp * dp;
            pooled.sp += c.centred.sp + n * dt * dp;
        }
    }
    return finish(all, pooled, /*paperZeroDivision=*/true, /*withPearson=*/false);
}

std::vector<ColumnStats> allColumns(const Eigen::MatrixXd &gt, const Eigen::MatrixXd &pred, const ActivationRule &rule)
{
    std::vector<ColumnStats> columns;
    columns.reserve(size_t(gt.cols()));
    for (Eigen::Index j = 0; j < gt.cols(); ++j)
        columns.push_back(columnStats(gt.col(j).data(), pred.col(j).data(), gt.rows(), rule));
    return columns;
}

}  // namespace

Scores pooledScores(const Eigen::MatrixXd &gt, const Eigen::MatrixXd &pred, const ActivationRule &rule)
{
    // Column-major storage: the flattened order differs from the paper's row-major view, which
    // changes nothing but the summation order of the same values.
    return pooledFrom(allColumns(gt, pred, rule));
}

std::vector<ChannelScores> channelScores(const Eigen::MatrixXd &gt, const Eigen::MatrixXd &pred,
                                         const QStringList &names, const ActivationRule &rule)
{
    return scoreRecording(gt, pred, names, rule).channels;
}

RecordingScores scoreRecording(const Eigen::MatrixXd &gt, const Eigen::MatrixXd &pred, const QStringList &names,
                               const ActivationRule &rule)
{
    const std::vector<ColumnStats> columns = allColumns(gt, pred, rule);
    RecordingScores out;
    out.overall = pooledFrom(columns);
    out.channels.reserve(columns.size());
    for (size_t j = 0; j < columns.size(); ++j)
        out.channels.push_back({names.value(int(j)), finish(columns[j].sums, columns[j].centred, /*paperZeroDivision=*/false,
                                                            /*withPearson=*/true)});
    return out;
}

}  // namespace aubs::metrics
