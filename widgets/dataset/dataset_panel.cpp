#include "widgets/dataset/dataset_panel.h"

#include "core/io/file_error.h"
#include "core/project/dataset_recording.h"
#include "widgets/dataset/dataset_filter.h"
#include "widgets/dataset/dataset_model.h"
#include "widgets/dataset/label_metrics_model.h"
#include "widgets/metrics/metric_format.h"
#include "widgets/session/session.h"

#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTabWidget>
#include <QTableView>
#include <QThread>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <map>

namespace aubs {

namespace {

constexpr int kMaxColumnWidth = 130;  // long keys and set names are elided; the tooltip has them

QTableView *makeTable(QAbstractItemModel *model)
{
    auto *view = new QTableView;
    view->setModel(model);
    view->setSortingEnabled(true);
    view->setSelectionBehavior(QAbstractItemView::SelectRows);
    view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    view->verticalHeader()->hide();
    // Fixed row heights and interactive column widths: ResizeToContents would measure every row
    // of thousands on each batch.
    view->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    view->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
    view->horizontalHeader()->setStretchLastSection(true);
    view->horizontalHeader()->setDefaultSectionSize(78);
    return view;
}

QComboBox *valueFilter(const QString &all)
{
    auto *box = new QComboBox;
    box->addItem(all, QString());
    // Not AdjustToContents: that measures every item again on each insert (thousands of scripts).
    box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    box->setMinimumContentsLength(6);
    return box;
}

// Adds value in sorted place (after the "all" entry) unless it is there already. `sorted` mirrors
// the box's values: a binary search there instead of QComboBox::findData, which compares
// QVariants one by one (quadratic with thousands of distinct scripts).
void addValue(QComboBox *box, QStringList &sorted, const QString &value)
{
    const auto at = std::lower_bound(sorted.begin(), sorted.end(), value);
    if (value.isEmpty() || (at != sorted.end() && *at == value))
        return;
    const int index = int(at - sorted.begin());
    sorted.insert(index, value);
    box->insertItem(index + 1, value, value);
}

}  // namespace

DatasetPanel::DatasetPanel(Session &session, QWidget *parent)
    : QWidget(parent), m_session(session), m_model(new DatasetModel(this)), m_filter(new DatasetFilter(this)),
      m_labelModel(new LabelMetricsModel(this)), m_sourcesLabel(new QLabel), m_mode(new QComboBox),
      m_filterEdit(new QLineEdit), m_participant(valueFilter(tr("All participants"))),
      m_volume(valueFilter(tr("All volumes"))), m_script(valueFilter(tr("All scripts"))), m_progress(new QProgressBar),
      m_cancel(new QPushButton(tr("Cancel"))), m_status(new QLabel), m_summary(new QLabel), m_tabs(new QTabWidget),
      m_problems(new QTreeWidget)
{
    auto *openFolderButton = new QPushButton(tr("Open folder…"));
    openFolderButton->setToolTip(tr("A folder holding the ground-truth folder and prediction folders (files named _pred_<key>)"));
    auto *gtButton = new QPushButton(tr("Ground truth…"));
    auto *predButton = new QPushButton(tr("Add predictions…"));
    auto *reloadButton = new QPushButton(tr("Reload"));
    m_mode->addItem(tr("Paper mode"), QStringLiteral("paper"));
    m_mode->addItem(tr("Time mode"), QStringLiteral("time"));
    m_mode->setToolTip(tr("Paper: frames by index, truncated to the shorter file. Time: predictions interpolated at "
                          "the ground truth's times."));

    // Short rows and a wrapping status: the panel must fit beside the video on a small screen.
    auto *sourceRow = new QHBoxLayout;
    for (QWidget *w : {static_cast<QWidget *>(openFolderButton), static_cast<QWidget *>(gtButton),
                       static_cast<QWidget *>(predButton)})
        sourceRow->addWidget(w);
    sourceRow->addStretch(1);

    m_sourcesLabel->setWordWrap(true);
    m_sourcesLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto *progressRow = new QHBoxLayout;
    progressRow->addWidget(m_mode);
    progressRow->addWidget(reloadButton);
    progressRow->addWidget(m_progress, 1);
    progressRow->addWidget(m_cancel);
    m_status->setWordWrap(true);
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_cancel->setEnabled(false);

    m_filterEdit->setPlaceholderText(tr("Filter by key or prediction…"));
    m_filterEdit->setClearButtonEnabled(true);
    auto *filterRow = new QHBoxLayout;
    filterRow->addWidget(m_filterEdit, 2);
    filterRow->addWidget(m_participant, 1);
    filterRow->addWidget(m_volume);
    filterRow->addWidget(m_script, 1);

    m_filter->setSourceModel(m_model);
    m_view = makeTable(m_filter);
    m_view->sortByColumn(DatasetModel::Participant, Qt::AscendingOrder);
    m_view->setToolTip(tr("Double-click a recording to open it in the studio."));
    auto *labelProxy = new QSortFilterProxyModel(this);
    labelProxy->setSourceModel(m_labelModel);
    labelProxy->setSortRole(kSortRole);
    m_labelView = makeTable(labelProxy);
    m_problems->setColumnCount(2);
    m_problems->setHeaderLabels({tr("File"), tr("Problem")});
    m_problems->header()->setSectionResizeMode(QHeaderView::Interactive);
    m_problems->header()->resizeSection(0, 420);
    m_tabs->addTab(m_view, tr("Recordings"));
    m_tabs->addTab(m_labelView, tr("Per label"));
    m_tabs->addTab(m_problems, tr("Problems"));
    m_summary->setWordWrap(true);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(sourceRow);
    layout->addWidget(m_sourcesLabel);
    layout->addLayout(progressRow);
    layout->addWidget(m_status);
    layout->addLayout(filterRow);
    layout->addWidget(m_tabs, 1);
    layout->addWidget(m_summary);
    updateSourcesLabel();

    connect(openFolderButton, &QPushButton::clicked, this, &DatasetPanel::chooseFolder);
    connect(gtButton, &QPushButton::clicked, this, &DatasetPanel::chooseGroundTruth);
    connect(predButton, &QPushButton::clicked, this, &DatasetPanel::choosePredictions);
    connect(reloadButton, &QPushButton::clicked, this, &DatasetPanel::reload);
    connect(m_mode, &QComboBox::currentIndexChanged, this, &DatasetPanel::reload);
    connect(m_cancel, &QPushButton::clicked, this, &DatasetPanel::cancel);
    connect(m_filterEdit, &QLineEdit::textChanged, this, [this](const QString &t) {
        m_filter->setText(t);
        updateSummary();
    });
    // (Plain lambdas: with a captured pointer to DatasetFilter's setters, GCC 12's UBSan reported a
    // misaligned `this` inside the slot, though the filter worked in the tests without sanitizers.)
    connect(m_participant, &QComboBox::currentIndexChanged, this, [this] {
        m_filter->setParticipant(m_participant->currentData().toString());
        updateSummary();
    });
    connect(m_volume, &QComboBox::currentIndexChanged, this, [this] {
        m_filter->setVolume(m_volume->currentData().toString());
        updateSummary();
    });
    connect(m_script, &QComboBox::currentIndexChanged, this, [this] {
        m_filter->setScript(m_script->currentData().toString());
        updateSummary();
    });
    m_summaryTimer.setSingleShot(true);
    m_summaryTimer.setInterval(250);
    connect(&m_summaryTimer, &QTimer::timeout, this, &DatasetPanel::updateSummary);
    connect(m_view, &QTableView::doubleClicked, this, [this](const QModelIndex &index) { openRow(index.row()); });
    connect(&m_opening, &QFutureWatcher<Opening>::finished, this, [this] {
        const Opening opened = m_opening.result();
        if (opened.error) {
            m_status->setText(opened.error->toString());
            addProblems(tr("Could not be opened"), {opened.error->path() + QLatin1Char('\t') + opened.error->toString()});
            return;
        }
        m_status->clear();
        emit openRequested(opened.project);
    });

    connect(&m_watcher, &QFutureWatcher<DatasetBatch>::resultsReadyAt, this, [this](int begin, int end) {
        for (int i = begin; i < end; ++i)
            takeBatch(m_watcher.resultAt(i));
    });
    connect(&m_watcher, &QFutureWatcher<DatasetBatch>::progressRangeChanged, m_progress, &QProgressBar::setRange);
    connect(&m_watcher, &QFutureWatcher<DatasetBatch>::progressValueChanged, this, [this](int done) {
        m_progress->setValue(done);
        m_status->setText(tr("Scored %1 of %2 recordings…").arg(done).arg(m_progress->maximum()));
    });
    connect(&m_watcher, &QFutureWatcher<DatasetBatch>::finished, this, &DatasetPanel::whenFinished);
}

DatasetPanel::~DatasetPanel()
{
    m_job.cancel();
    m_watcher.waitForFinished();
}

void DatasetPanel::openFolder(const QString &folder)
{
    m_folder = folder;
    m_sources = {};
    start();
}

void DatasetPanel::setSources(const DatasetSources &sources)
{
    m_folder.clear();
    m_sources = sources;
    start();
}

void DatasetPanel::setGroundTruth(const QString &folder)
{
    DatasetSources s = m_sources;
    s.groundTruth = folder;
    setSources(s);
}

void DatasetPanel::addPredictions(const QString &folder)
{
    DatasetSources s = m_sources;
    QStringList names;
    for (const metrics::PredictionSource &p : s.predictions)
        names << p.name;
    s.predictions.push_back(predictionFolder(folder, names));
    setSources(s);
}

void DatasetPanel::reload()
{
    if (!m_folder.isEmpty() || !m_sources.groundTruth.isEmpty())
        start();
}

void DatasetPanel::cancel()
{
    if (!isRunning())
        return;
    m_job.cancel();
    m_status->setText(tr("Cancelling…"));
}

void DatasetPanel::start()
{
    m_job.cancel();
    m_watcher.waitForFinished();  // stops within one file read
    m_model->clear();
    m_labels.clear();
    m_labelModel->setLabels(m_labels);
    m_failures.clear();
    m_problems->clear();
    m_pairing.reset();
    m_pairIndex.clear();
    m_annotationFiles.clear();
    for (QComboBox *box : {m_participant, m_volume, m_script}) {
        const QSignalBlocker block(box);
        while (box->count() > 1)
            box->removeItem(1);
        box->setCurrentIndex(0);
    }
    for (QStringList &values : m_values)
        values.clear();
    m_filter->setParticipant({});
    m_filter->setVolume({});
    m_filter->setScript({});
    m_tabs->setTabText(2, tr("Problems"));
    updateSummary();
    if (m_sources.isEmpty() && m_folder.isEmpty()) {
        // Ground truth chosen but no predictions yet (or the reverse): wait for the other half.
        updateSourcesLabel();
        m_status->setText(m_sources.groundTruth.isEmpty() ? tr("Choose the ground-truth folder.")
                                                          : tr("Add a prediction folder."));
        return;
    }
    m_runOptions = {};
    m_runOptions.align.mode = metrics::modeFromName(m_mode->currentData().toString()).value_or(metrics::CompareMode::Paper);
    DatasetRequest request;
    request.folder = m_folder;
    request.sources = m_sources;
    request.options = m_runOptions;
    request.jobs = jobs();
    updateSourcesLabel();
    m_progress->setRange(0, 0);  // busy until the files are paired and counted
    m_cancel->setEnabled(true);
    m_status->setText(tr("Finding and pairing files…"));
    m_clock.start();
    m_running = true;
    m_job = startDatasetJob(std::move(request));
    m_watcher.setFuture(m_job.future());
}

void DatasetPanel::takeBatch(const DatasetBatch &batch)
{
    if (!batch.fatalError.isEmpty())
        addProblems(tr("Could not open"), {batch.fatalError});
    if (batch.sources) {
        m_sources = *batch.sources;
        updateSourcesLabel();
    }
    if (batch.pairing) {
        m_pairing = batch.pairing;
        m_annotationFiles = batch.annotationFiles;
        for (int i = 0; i < int(m_pairing->recordings.size()); ++i)
            m_pairIndex.insert(m_pairing->recordings[size_t(i)].key.text, i);
        addProblems(tr("Ground truth without prediction"), m_pairing->unpairedGroundTruth);
        for (int s = 0; s < m_pairing->predictionSets.size() && size_t(s) < m_pairing->unpairedPredictions.size(); ++s)
            addProblems(tr("%1: predictions without ground truth").arg(m_pairing->predictionSets[s]),
                        m_pairing->unpairedPredictions[size_t(s)]);
        addProblems(tr("Names the key pattern does not match"), m_pairing->unmatchedNames);
        addProblems(tr("Keys found twice"), m_pairing->duplicateKeys);
    }
    if (!batch.failures.empty()) {
        QStringList lines;
        for (const metrics::FileFailure &f : batch.failures) {
            m_failures.push_back(f);
            lines << f.path + QLatin1Char('\t') + f.message;
        }
        addProblems(tr("Could not be read"), lines);
    }
    if (!batch.recordings.empty()) {
        const bool first = m_model->rowCount() == 0;
        noteValues(batch.recordings);
        m_model->append(batch.recordings);
        // Size the columns to the first chunk once (keys can be long UUIDs); measuring thousands
        // of rows on every batch would stall the GUI.
        if (first) {
            m_view->resizeColumnsToContents();
            for (int c = 0; c < DatasetModel::ColumnCount; ++c)
                m_view->setColumnWidth(c, std::min(m_view->columnWidth(c), kMaxColumnWidth));
        }
    }
    if (!batch.labels.empty()) {
        m_labels.insert(m_labels.end(), batch.labels.begin(), batch.labels.end());
        m_labelModel->setLabels(m_labels);
    }
    // The mean of the shown rows is O(rows): refreshed at most every 250 ms while rows stream in.
    if (!m_summaryTimer.isActive())
        m_summaryTimer.start();
    emit batchArrived();
}

void DatasetPanel::whenFinished()
{
    m_lastLoadMs = m_clock.isValid() ? m_clock.elapsed() : -1;
    m_running = false;
    m_summaryTimer.stop();
    updateSummary();
    m_cancel->setEnabled(false);
    const int total = m_pairing ? int(m_pairing->recordings.size()) : 0;
    if (m_progress->maximum() == 0)
        m_progress->setRange(0, 1);
    const QString failed = m_failures.empty() ? QString() : tr(", %n file(s) could not be read", "", int(m_failures.size()));
    if (m_watcher.isCanceled())
        m_status->setText(tr("Cancelled: %1 of %2 recordings scored%3.").arg(m_model->rowCount()).arg(total).arg(failed));
    else if (m_pairing)
        m_status->setText(tr("%n recording(s) paired, scored in %1 s%2.", "", total)
                              .arg(double(m_lastLoadMs) / 1000.0, 0, 'f', 1)
                              .arg(failed));
    else
        m_status->setText(tr("Nothing loaded: see Problems."));
    emit finished();
}

void DatasetPanel::addProblems(const QString &what, const QStringList &lines)
{
    if (lines.isEmpty())
        return;
    QTreeWidgetItem *group = nullptr;
    for (int i = 0; i < m_problems->topLevelItemCount() && !group; ++i)
        if (m_problems->topLevelItem(i)->data(0, Qt::UserRole).toString() == what)
            group = m_problems->topLevelItem(i);
    if (!group) {
        group = new QTreeWidgetItem(m_problems);
        group->setData(0, Qt::UserRole, what);
        group->setFirstColumnSpanned(true);
    }
    for (const QString &line : lines) {
        auto *item = new QTreeWidgetItem(group);
        const int tab = int(line.indexOf(QLatin1Char('\t')));
        item->setText(0, tab < 0 ? line : line.left(tab));
        if (tab >= 0) {
            item->setText(1, line.mid(tab + 1));
            item->setToolTip(1, line.mid(tab + 1));
        }
    }
    group->setText(0, QStringLiteral("%1 (%2)").arg(what).arg(group->childCount()));
    int count = 0;
    for (int i = 0; i < m_problems->topLevelItemCount(); ++i)
        count += m_problems->topLevelItem(i)->childCount();
    m_tabs->setTabText(2, tr("Problems (%1)").arg(count));
}

void DatasetPanel::noteValues(const std::vector<metrics::RecordingMetrics> &rows)
{
    for (const metrics::RecordingMetrics &m : rows) {
        addValue(m_participant, m_values[0], m.key.participant);
        addValue(m_volume, m_values[1], m.key.volume);
        addValue(m_script, m_values[2], m.key.script);
    }
}

void DatasetPanel::updateSummary()
{
    std::map<QString, std::vector<const metrics::RecordingMetrics *>> bySet;
    for (int r = 0; r < m_filter->rowCount(); ++r) {
        const metrics::RecordingMetrics &m = m_model->row(m_filter->mapToSource(m_filter->index(r, 0)).row());
        bySet[m.predictionSet].push_back(&m);
    }
    metrics::BootstrapOptions noInterval;
    noInterval.resamples = 0;
    QStringList lines;
    for (const auto &[set, rows] : bySet) {
        const metrics::Summary s = metrics::summarise(rows, noInterval);
        QStringList values;
        for (metrics::Metric m : metrics::kRecordingMetrics)
            values << QStringLiteral("%1 %2").arg(metricHeader(m), metricText(metrics::metricValue(s.mean, m)));
        lines << tr("%1, mean of %n shown recording(s): %2", "", s.recordings).arg(set, values.join(QStringLiteral(", ")));
    }
    m_summary->setText(lines.join(QLatin1Char('\n')));
}

void DatasetPanel::updateSourcesLabel()
{
    if (m_sources.groundTruth.isEmpty() && m_folder.isEmpty()) {
        m_sourcesLabel->setText(tr("No data set: open a folder, or choose the ground truth and prediction folders."));
        return;
    }
    QStringList sets;
    for (const metrics::PredictionSource &p : m_sources.predictions)
        sets << QStringLiteral("%1 (%2)").arg(p.name, p.path);
    m_sourcesLabel->setText(m_sources.groundTruth.isEmpty()
                                ? tr("Folder: %1").arg(m_folder)
                                : tr("Ground truth: %1\nPredictions: %2")
                                      .arg(m_sources.groundTruth, sets.isEmpty() ? tr("none yet") : sets.join(QStringLiteral("; "))));
}

std::optional<metrics::MetricsRequest> DatasetPanel::metricsRequest() const
{
    if (m_sources.isEmpty() || !m_pairing)
        return std::nullopt;
    metrics::MetricsRequest r;
    r.pairing.groundTruthPath = m_sources.groundTruth;
    r.pairing.predictions = m_sources.predictions;
    r.options = m_runOptions;
    return r;
}

bool DatasetPanel::openRow(int viewRow)
{
    if (viewRow < 0 || viewRow >= m_filter->rowCount() || !m_pairing || m_opening.isRunning())
        return false;
    const metrics::RecordingMetrics &m = m_model->row(m_filter->mapToSource(m_filter->index(viewRow, 0)).row());
    const metrics::PairedRecording pair = m_pairing->recordings.at(size_t(m_pairIndex.value(m.key.text)));
    const QStringList sets = m_pairing->predictionSets;
    const QString eaf = m_annotationFiles.value(pair.key.text);
    m_status->setText(tr("Opening %1…").arg(pair.key.text));
    m_opening.setFuture(QtConcurrent::run([pair, sets, eaf] {
        Opening out;
        try {
            out.project = datasetRecordingProject(pair, sets, eaf);
        } catch (const FileError &e) {
            out.error = e;
        }
        return out;
    }));
    return true;
}

int DatasetPanel::jobs() const
{
    return m_jobs > 0 ? m_jobs : QThread::idealThreadCount();
}

QString DatasetPanel::statusText() const
{
    return m_status->text();
}

QString DatasetPanel::summaryText() const
{
    return m_summary->text();
}

void DatasetPanel::chooseFolder()
{
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Open a data set folder"));
    if (!folder.isEmpty())
        openFolder(folder);
}

void DatasetPanel::chooseGroundTruth()
{
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Ground-truth folder"));
    if (!folder.isEmpty())
        setGroundTruth(folder);
}

void DatasetPanel::choosePredictions()
{
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Prediction folder"));
    if (!folder.isEmpty())
        addPredictions(folder);
}

}  // namespace aubs
