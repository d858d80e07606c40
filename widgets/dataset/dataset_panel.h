#pragma once
// The dataset panel: a whole data set at a glance. Open a folder (the paper's layout: a
// ground-truth folder beside prediction folders) or choose the ground-truth folder and one or more
// prediction folders; files pair by recording key (core/metrics/pairing). Recordings are listed
// with participant, volume, script, frames and the paper's metrics in a sortable table filtered
// by text and by participant, volume and script, with the paper's mean of the rows shown. Files
// that do not pair and files that fail to load are listed with their messages (the rest load).
// Recordings with an ELAN file `<key>.eaf` beside their ground truth are also scored per label.
// Double-click a recording to open it in the studio (openRequested).
//
// Pairing, loading and scoring run on worker threads (DatasetJob); results stream into the table
// chunk by chunk, with a progress bar and a Cancel button, so the window stays responsive with
// the paper's 3,780 recordings.

#include "core/io/file_error.h"
#include "core/metrics/metrics_run.h"
#include "core/project/project.h"
#include "widgets/dataset/dataset_job.h"

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QHash>
#include <QTimer>
#include <QWidget>

class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTabWidget;
class QTableView;
class QTreeWidget;
class QTreeWidgetItem;

namespace aubs {

class DatasetFilter;
class DatasetModel;
class LabelMetricsModel;
class Session;

class DatasetPanel : public QWidget {
    Q_OBJECT
public:
    explicit DatasetPanel(Session &session, QWidget *parent = nullptr);
    ~DatasetPanel() override;

    // Start loading (cancelling a load in progress).
    void openFolder(const QString &folder);
    void setSources(const DatasetSources &sources);
    void setGroundTruth(const QString &folder);  // keeps the prediction folders
    void addPredictions(const QString &folder);
    void reload();
    void cancel();
    // True from the start of a load until finished() (the worker may be done before its last
    // results are delivered to the GUI thread).
    bool isRunning() const { return m_running; }
    qint64 lastLoadMs() const { return m_lastLoadMs; }
    // Worker threads for loading and scoring (<= 0: one per core); from the next load on.
    void setJobs(int jobs) { m_jobs = jobs; }
    int jobs() const;

    // The sources and comparison options of what is shown, as a metrics request (for reports);
    // nullopt when nothing is loaded.
    std::optional<metrics::MetricsRequest> metricsRequest() const;

    // Opens the recording of a row of the (filtered, sorted) view: its files are read on a worker
    // thread (core/project/dataset_recording.h), then openRequested is emitted, or the problem
    // listed. False when there is no such row or another recording is still being read.
    bool openRow(int viewRow);

    DatasetModel *model() const { return m_model; }
    DatasetFilter *filter() const { return m_filter; }
    LabelMetricsModel *labelModel() const { return m_labelModel; }
    QTableView *view() const { return m_view; }
    QTableView *labelView() const { return m_labelView; }
    QTreeWidget *problemsTree() const { return m_problems; }
    QComboBox *modeBox() const { return m_mode; }
    QLineEdit *filterEdit() const { return m_filterEdit; }
    QComboBox *participantBox() const { return m_participant; }
    QComboBox *volumeBox() const { return m_volume; }
    QComboBox *scriptBox() const { return m_script; }
    QProgressBar *progressBar() const { return m_progress; }
    QPushButton *cancelButton() const { return m_cancel; }
    QString statusText() const;
    QString summaryText() const;
    const std::vector<metrics::FileFailure> &failures() const { return m_failures; }
    const std::optional<metrics::Pairing> &pairing() const { return m_pairing; }

signals:
    void openRequested(const aubs::Project &project);
    void batchArrived();
    void finished();

private:
    void start();
    void takeBatch(const DatasetBatch &batch);
    void whenFinished();
    void addProblems(const QString &what, const QStringList &lines);
    void noteValues(const std::vector<metrics::RecordingMetrics> &rows);
    void updateSummary();
    void updateSourcesLabel();
    void chooseFolder();
    void chooseGroundTruth();
    void choosePredictions();

    Session &m_session;
    DatasetSources m_sources;
    QString m_folder;
    DatasetJob m_job;
    QFutureWatcher<DatasetBatch> m_watcher;
    // A recording being read for openRow.
    struct Opening {
        Project project;
        std::optional<FileError> error;
    };
    QFutureWatcher<Opening> m_opening;
    QElapsedTimer m_clock;
    qint64 m_lastLoadMs = -1;
    bool m_running = false;
    int m_jobs = 0;
    std::optional<metrics::Pairing> m_pairing;
    QHash<QString, int> m_pairIndex;  // key -> index in m_pairing->recordings
    QHash<QString, QString> m_annotationFiles;
    std::vector<metrics::FileFailure> m_failures;
    std::vector<LabelMetrics> m_labels;
    metrics::MetricOptions m_runOptions;

    DatasetModel *m_model;
    DatasetFilter *m_filter;
    LabelMetricsModel *m_labelModel;
    QLabel *m_sourcesLabel;
    QComboBox *m_mode;
    QLineEdit *m_filterEdit;
    QComboBox *m_participant, *m_volume, *m_script;
    QStringList m_values[3];  // the three boxes' values, sorted (addValue)
    QTimer m_summaryTimer;
    QProgressBar *m_progress;
    QPushButton *m_cancel;
    QLabel *m_status;
    QLabel *m_summary;
    QTabWidget *m_tabs;
    QTableView *m_view;
    QTableView *m_labelView;
    QTreeWidget *m_problems;
};

}  // namespace aubs
