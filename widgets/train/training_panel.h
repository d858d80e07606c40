#pragma once
// The Training panel: trains GRUNetPack on a folder of corrected pairs with core/train's
// trainModel (the same run as `aubs train`) on a worker thread, and shows it live: the train and
// validation loss of every epoch, a smoothed per-batch loss, the best epoch marked, progress and
// the time left. Start / Pause (between batches) / Cancel (the epoch in progress is abandoned,
// the state of the last finished one stays for a resume). Hyperparameters come from Table 1's
// rows (resources/train/table1_sweep.json, compiled in) or are set by hand.

#include "core/train/model_training.h"

#include <QThread>
#include <QWidget>
#include <atomic>
#include <condition_variable>
#include <mutex>

class QComboBox;
class QCustomPlot;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QDoubleSpinBox;

namespace aubs {

class Session;

class TrainingPanel : public QWidget {
    Q_OBJECT
public:
    explicit TrainingPanel(Session &session, QWidget *parent = nullptr);
    ~TrainingPanel() override;

    void setDataFolder(const QString &folder);
    QString dataFolder() const;
    void setOutput(const QString &modelPath);
    // Table 1's rows by name, then "custom".
    QStringList presetNames() const;
    void applyPreset(const QString &name);
    void setEpochs(int epochs);
    // Starts a training of the settings shown; false (with the reason in the status) when one runs.
    bool start();
    void setPaused(bool paused);
    void cancel();
    bool isRunning() const;
    int epochsShown() const;  // epochs plotted so far

signals:
    void epochFinished(int epoch);
    // The run ended: the model's manifest (empty when cancelled or failed) and a message.
    void trainingFinished(const QString &manifest, const QString &message);

private:
    void onEpoch(const train::EpochRecord &record, int bestEpoch, int epochs);
    void onBatch(int batch, int batches, double loss);
    void onFinished(const QString &manifest, const QString &message);
    train::TrainingRequest request() const;
    void updateButtons();

    Session &m_session;
    QLineEdit *m_folder, *m_out;
    QComboBox *m_preset, *m_split, *m_loss, *m_scheduler;
    QSpinBox *m_hidden, *m_batch, *m_patience, *m_epochs;
    QDoubleSpinBox *m_lr;
    QPushButton *m_start, *m_pause, *m_cancel;
    QProgressBar *m_progress;
    QLabel *m_status;
    QCustomPlot *m_plot;
    QList<QJsonObject> m_presets;

    QThread *m_thread = nullptr;
    std::atomic_bool m_cancelFlag{false};
    std::mutex m_pauseMutex;
    std::condition_variable m_pauseWake;
    bool m_paused = false;
    double m_smoothed = 0;
    qint64 m_batchesSeen = 0;
    double m_epochSeconds = 0;
    int m_epochsDone = 0;
};

}  // namespace aubs
