#include "widgets/metrics/metrics_panel.h"

#include "core/annotation/annotation_json.h"
#include "widgets/metrics/metric_format.h"
#include "widgets/metrics/shape_metrics_model.h"
#include "widgets/session/session.h"

#include <QComboBox>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QScrollArea>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

namespace aubs {

namespace {
const QString kSettingsKey = QStringLiteral("metrics");
constexpr int kDebounceMs = 40;  // an offset drag emits per mouse move; score once it pauses
}  // namespace

MetricsPanel::MetricsPanel(Session &session, QWidget *parent)
    : QWidget(parent), m_session(session), m_mode(new QComboBox), m_restriction(new QComboBox), m_inside(new QComboBox),
      m_summary(new QTableWidget), m_shapes(new QTableView), m_model(new ShapeMetricsModel(this)),
      m_proxy(new QSortFilterProxyModel(this)), m_message(new QLabel)
{
    m_mode->addItem(tr("Paper: frames by index"), QStringLiteral("paper"));
    m_mode->addItem(tr("Time: on the clock, offsets applied"), QStringLiteral("time"));
    m_mode->setToolTip(tr("Paper mode pairs frames by index and truncates to the shorter track, as the paper's code; "
                          "time mode interpolates each prediction at the ground truth's times."));
    // Narrow: the panel shares the left column with the video (the full texts are in the lists).
    for (QComboBox *box : {m_mode, m_restriction, m_inside}) {
        box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        box->setMinimumContentsLength(6);
    }
    m_inside->addItem(tr("only inside"), false);
    m_inside->addItem(tr("everywhere except"), true);
    m_restriction->setToolTip(tr("Score only where a tier (or one of its labels) holds, or everywhere except there."));

    auto *controls = new QGridLayout;
    controls->addWidget(new QLabel(tr("Mode:")), 0, 0);
    controls->addWidget(m_mode, 0, 1, 1, 2);
    controls->addWidget(new QLabel(tr("Annotations:")), 1, 0);
    controls->addWidget(m_inside, 1, 1);
    controls->addWidget(m_restriction, 1, 2);
    controls->setColumnStretch(2, 1);

    QStringList summaryHeader{tr("Prediction"), tr("Frames")};
    for (metrics::Metric m : metrics::kRecordingMetrics)
        summaryHeader << metricHeader(m);
    m_summary->setColumnCount(int(summaryHeader.size()));
    m_summary->setHorizontalHeaderLabels(summaryHeader);
    m_summary->verticalHeader()->hide();
    m_summary->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_summary->setSelectionMode(QAbstractItemView::NoSelection);
    m_summary->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_summary->horizontalHeader()->setStretchLastSection(true);
    m_summary->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_summary->setToolTip(tr("The paper's recording-level metrics over all frames and shapes pooled."));

    m_proxy->setSourceModel(m_model);
    m_proxy->setSortRole(kSortRole);
    m_shapes->setModel(m_proxy);
    m_shapes->setSortingEnabled(true);
    m_shapes->sortByColumn(ShapeMetricsModel::Rmse, Qt::DescendingOrder);
    m_shapes->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_shapes->setSelectionMode(QAbstractItemView::SingleSelection);
    m_shapes->verticalHeader()->hide();
    m_shapes->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_shapes->horizontalHeader()->setStretchLastSection(true);
    m_message->setWordWrap(true);

    // In a scroll area: the panel shares the left column with the video and must not make the
    // window taller than a small screen (its tables need ~250 px; below that it scrolls).
    auto *content = new QWidget;
    auto *layout = new QVBoxLayout(content);
    layout->addLayout(controls);
    layout->addWidget(m_summary);
    layout->addWidget(m_message);
    layout->addWidget(m_shapes, 1);
    auto *scroll = new QScrollArea;
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto *outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->addWidget(scroll);

    m_debounce.setSingleShot(true);
    m_debounce.setInterval(kDebounceMs);
    connect(&m_debounce, &QTimer::timeout, this, &MetricsPanel::recompute);
    connect(&m_watcher, &QFutureWatcher<RecordingEvaluation>::finished, this, [this] {
        if (m_pending) {
            m_pending = false;
            recompute();
            return;
        }
        showEvaluation(m_watcher.result());
    });

    connect(&session, &Session::tracksChanged, this, &MetricsPanel::scheduleUpdate);
    connect(&session, &Session::trackChanged, this, &MetricsPanel::scheduleUpdate);
    connect(&session, &Session::trackOffsetChanged, this, [this] {
        if (options().align.mode == metrics::CompareMode::Time)
            scheduleUpdate();
    });
    connect(&session, &Session::annotationsChanged, this, [this] {
        rebuildRestrictionChoices(m_restriction->currentData().toStringList());
        scheduleUpdate();
    });
    connect(&session, &Session::recordingReplaced, this, [this] {
        restoreViewSettings();
        scheduleUpdate();
    });
    const auto changed = [this] {
        saveViewSettings();
        scheduleUpdate();
    };
    connect(m_mode, &QComboBox::currentIndexChanged, this, changed);
    connect(m_restriction, &QComboBox::currentIndexChanged, this, changed);
    connect(m_inside, &QComboBox::currentIndexChanged, this, changed);
    connect(m_shapes->selectionModel(), &QItemSelectionModel::selectionChanged, this, &MetricsPanel::showSelectedShape);

    restoreViewSettings();
    scheduleUpdate();
}

MetricsPanel::~MetricsPanel()
{
    // The worker holds only its own copy of the input; wait so it does not outlive the watcher.
    m_watcher.waitForFinished();
}

QString MetricsPanel::message() const
{
    return m_message->text();
}

metrics::MetricOptions MetricsPanel::options() const
{
    metrics::MetricOptions o;
    o.align.mode = metrics::modeFromName(m_mode->currentData().toString()).value_or(metrics::CompareMode::Paper);
    return o;
}

AnnotationRestriction MetricsPanel::restriction() const
{
    const QStringList sel = m_restriction->currentData().toStringList();
    AnnotationRestriction r;
    if (sel.size() == 2) {
        r.tier = sel[0];
        r.label = sel[1];
    }
    r.exclude = m_inside->currentData().toBool();
    return r;
}

void MetricsPanel::scheduleUpdate()
{
    m_debounce.start();
}

void MetricsPanel::recompute()
{
    if (m_watcher.isRunning()) {
        m_pending = true;
        return;
    }
    QString why;
    std::optional<metrics::MetricsRequest> request = sessionRequest(m_session, options(), restriction(), &why);
    if (!request) {
        RecordingEvaluation none;
        none.problems << why;
        showEvaluation(none);
        return;
    }
    m_message->setText(tr("Computing…"));
    m_watcher.setFuture(QtConcurrent::run([r = std::move(*request)] { return evaluateRecording(r); }));
}

void MetricsPanel::showEvaluation(const RecordingEvaluation &evaluation)
{
    m_evaluation = evaluation;
    m_model->setResults(evaluation.results);
    m_summary->setRowCount(int(evaluation.results.size()));
    for (int r = 0; r < int(evaluation.results.size()); ++r) {
        const metrics::RecordingMetrics &m = evaluation.results[size_t(r)];
        const metrics::Scores &s = m.overall;
        QStringList cells{m.predictionSet, QString::number(m.frames)};
        for (metrics::Metric metric : metrics::kRecordingMetrics)
            cells << metricText(metrics::metricValue(s, metric));
        for (int c = 0; c < cells.size(); ++c) {
            auto *item = new QTableWidgetItem(cells[c]);
            if (c > 0)
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            m_summary->setItem(r, c, item);
        }
    }
    // As tall as its rows: the space below belongs to the per-shape table.
    int height = m_summary->horizontalHeader()->height() + 2 * m_summary->frameWidth();
    for (int r = 0; r < m_summary->rowCount(); ++r)
        height += m_summary->rowHeight(r);
    m_summary->setFixedHeight(height);
    QStringList lines = evaluation.problems;
    const AnnotationRestriction rs = restriction();
    if (!rs.tier.isEmpty() && !evaluation.results.empty())
        lines.prepend((rs.exclude ? tr("Scored outside %1.") : tr("Scored inside %1."))
                          .arg(selectionName(rs)));
    m_message->setText(lines.join(QLatin1Char('\n')));
    emit updated();
}

void MetricsPanel::restoreViewSettings()
{
    const QJsonObject s = m_session.viewSettings(kSettingsKey);
    const QSignalBlocker blockMode(m_mode), blockInside(m_inside);
    m_mode->setCurrentIndex(std::max(0, m_mode->findData(s.value(QStringLiteral("mode")).toString(QStringLiteral("paper")))));
    m_inside->setCurrentIndex(s.value(QStringLiteral("exclude")).toBool() ? 1 : 0);
    rebuildRestrictionChoices({s.value(QStringLiteral("tier")).toString(), s.value(QStringLiteral("label")).toString()});
}

void MetricsPanel::rebuildRestrictionChoices(const QStringList &wanted)
{
    const QSignalBlocker block(m_restriction);
    m_restriction->clear();
    m_restriction->addItem(tr("(none: the whole recording)"), QStringList{});
    annotation::AnnotationSet set;
    try {
        if (!m_session.project().annotations.isEmpty())
            set = annotation::fromJson(m_session.project().annotations, m_session.projectPath());
    } catch (const std::exception &) {
        // The annotation panel reports unreadable annotations; here there is just nothing to choose.
    }
    for (const annotation::Tier &t : set.tiers) {
        if (t.kind == annotation::TierKind::Point)
            continue;  // points have no duration to score
        m_restriction->addItem(t.name, QStringList{t.name, QString()});
        for (const QString &label : t.labels())
            if (!label.isEmpty())
                m_restriction->addItem(QStringLiteral("%1: %2").arg(t.name, label), QStringList{t.name, label});
    }
    m_restriction->setCurrentIndex(std::max(0, m_restriction->findData(wanted)));
}

void MetricsPanel::showSelectedShape()
{
    const QModelIndexList rows = m_shapes->selectionModel()->selectedRows();
    if (rows.isEmpty())
        return;
    const QString shape = m_model->row(m_proxy->mapToSource(rows.front()).row()).name;
    m_session.setShownChannels({shape});
}

void MetricsPanel::saveViewSettings()
{
    const AnnotationRestriction r = restriction();
    m_session.setViewSettings(kSettingsKey, QJsonObject{{QStringLiteral("mode"), m_mode->currentData().toString()},
                                                        {QStringLiteral("tier"), r.tier},
                                                        {QStringLiteral("label"), r.label},
                                                        {QStringLiteral("exclude"), r.exclude}});
}

}  // namespace aubs
