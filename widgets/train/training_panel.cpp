#include "widgets/train/training_panel.h"

#include "core/io/file_error.h"
#include "core/train/json_file.h"

#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QJsonArray>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <qcustomplot.h>

namespace aubs {

namespace {

// The per-batch curve: an exponential moving average, as loss curves are usually smoothed.
constexpr double kBatchSmoothing = 0.9;

// The axes around every curve with a margin, so the best-epoch marker at an edge stays visible.
void fitAxes(QCustomPlot *plot)
{
    plot->rescaleAxes();
    plot->xAxis->setRange(0, std::max(1.0, plot->xAxis->range().upper));
    const QCPRange y = plot->yAxis->range();
    const double pad = std::max(1e-9, 0.06 * y.size());
    plot->yAxis->setRange(y.lower - pad, y.upper + pad);
    plot->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace

TrainingPanel::TrainingPanel(Session &session, QWidget *parent)
    : QWidget(parent), m_session(session), m_folder(new QLineEdit(this)), m_out(new QLineEdit(this)),
      m_preset(new QComboBox(this)), m_split(new QComboBox(this)), m_loss(new QComboBox(this)),
      m_scheduler(new QComboBox(this)), m_hidden(new QSpinBox(this)), m_batch(new QSpinBox(this)),
      m_patience(new QSpinBox(this)), m_epochs(new QSpinBox(this)), m_lr(new QDoubleSpinBox(this)),
      m_start(new QPushButton(tr("Start"), this)), m_pause(new QPushButton(tr("Pause"), this)),
      m_cancel(new QPushButton(tr("Cancel"), this)), m_progress(new QProgressBar(this)), m_status(new QLabel(this)),
      m_plot(new QCustomPlot(this))
{
    m_folder->setPlaceholderText(tr("corrected pairs (aubs lag --export-aligned DIR)"));
    auto *browse = new QPushButton(tr("Browse…"), this);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString d = QFileDialog::getExistingDirectory(this, tr("Folder of corrected pairs"), m_folder->text());
        if (!d.isEmpty())
            setDataFolder(d);
    });
    auto *folderRow = new QHBoxLayout;
    folderRow->addWidget(m_folder, 1);
    folderRow->addWidget(browse);

    m_split->addItem(tr("the paper's (random_split, seed 42)"), QStringLiteral("paper"));
    m_split->addItem(tr("by participant"), QStringLiteral("participant"));
    m_loss->addItem(QStringLiteral("RMSE"), QStringLiteral("rmse"));
    m_loss->addItem(QStringLiteral("MSE"), QStringLiteral("mse"));
    m_loss->addItem(QStringLiteral("L1"), QStringLiteral("l1"));
    for (const char *s : {"none", "step", "multistep", "cosine"})
        m_scheduler->addItem(QLatin1String(s), QLatin1String(s));
    m_hidden->setRange(1, 4096);
    m_hidden->setValue(256);
    m_batch->setRange(1, 4096);
    m_batch->setValue(8);
    m_patience->setRange(1, 10000);
    m_patience->setValue(10);
    m_epochs->setRange(1, 100000);
    m_epochs->setValue(100);
    m_lr->setDecimals(5);
    m_lr->setRange(1e-5, 1.0);
    m_lr->setSingleStep(1e-4);
    m_lr->setValue(1e-3);

    // Table 1's rows, the same file `aubs train --sweep` is given.
    try {
        for (const QJsonValue &c : train::readJsonFile(QStringLiteral(":/train/table1_sweep.json"), 1 << 20)
                                       .object().value(QLatin1String("configs")).toArray())
            m_presets << c.toObject();
    } catch (const FileError &e) {
        m_status->setText(e.toString());
    }
    for (const QJsonObject &p : m_presets)
        m_preset->addItem(p.value(QLatin1String("name")).toString());
    m_preset->addItem(tr("custom"));
    connect(m_preset, &QComboBox::currentTextChanged, this, &TrainingPanel::applyPreset);

    auto *form = new QFormLayout;
    form->addRow(tr("Data"), folderRow);
    form->addRow(tr("Split"), m_split);
    form->addRow(tr("Preset (Table 1)"), m_preset);
    auto *grid = new QHBoxLayout;
    for (QWidget *w : std::initializer_list<QWidget *>{new QLabel(tr("hidden"), this), m_hidden, new QLabel(tr("batch"), this), m_batch,
                                                       new QLabel(tr("patience"), this), m_patience, new QLabel(tr("epochs"), this), m_epochs})
        grid->addWidget(w);
    form->addRow(tr("Network"), grid);
    auto *optim = new QHBoxLayout;
    for (QWidget *w : std::initializer_list<QWidget *>{new QLabel(tr("loss"), this), m_loss, new QLabel(tr("lr"), this), m_lr,
                                                       new QLabel(tr("scheduler"), this), m_scheduler})
        optim->addWidget(w);
    form->addRow(tr("Training"), optim);
    m_out->setPlaceholderText(tr("MODEL.pth"));
    form->addRow(tr("Output"), m_out);

    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_start);
    buttons->addWidget(m_pause);
    buttons->addWidget(m_cancel);
    buttons->addWidget(m_progress, 1);
    m_pause->setCheckable(true);
    connect(m_start, &QPushButton::clicked, this, [this] { start(); });
    connect(m_pause, &QPushButton::toggled, this, &TrainingPanel::setPaused);
    connect(m_cancel, &QPushButton::clicked, this, &TrainingPanel::cancel);

    m_plot->setMinimumHeight(220);
    m_plot->legend->setVisible(true);
    m_plot->xAxis->setLabel(tr("epoch"));
    m_plot->yAxis->setLabel(tr("loss (summed over a batch)"));
    const std::pair<QString, QColor> graphs[] = {{tr("train"), QColor(31, 119, 180)},
                                                 {tr("validation"), QColor(214, 39, 40)},
                                                 {tr("per batch (smoothed)"), QColor(31, 119, 180, 90)},
                                                 {tr("best epoch"), QColor(44, 160, 44)}};
    for (const auto &[name, colour] : graphs) {
        QCPGraph *g = m_plot->addGraph();
        g->setName(name);
        g->setPen(QPen(colour, 2));
    }
    m_plot->graph(3)->setLineStyle(QCPGraph::lsNone);
    m_plot->graph(3)->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, 10));

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addWidget(m_status);
    layout->addWidget(m_plot, 1);
    m_status->setWordWrap(true);
    m_status->setMinimumHeight(3 * m_status->fontMetrics().lineSpacing());  // the final summary takes two lines
    m_status->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    if (!m_presets.isEmpty())
        applyPreset(m_preset->itemText(0));
    updateButtons();
}

TrainingPanel::~TrainingPanel()
{
    if (m_thread) {  // closing the studio mid-run: the epoch is abandoned, the last state kept
        cancel();
        m_thread->wait();
        delete m_thread;
    }
}

void TrainingPanel::setDataFolder(const QString &folder)
{
    m_folder->setText(folder);
    if (m_out->text().isEmpty())
        m_out->setText(QDir(folder).filePath(QStringLiteral("../GRUNetPack_RMSELoss_trained.pth")));
}

QString TrainingPanel::dataFolder() const { return m_folder->text(); }

void TrainingPanel::setOutput(const QString &modelPath) { m_out->setText(modelPath); }

void TrainingPanel::setEpochs(int epochs) { m_epochs->setValue(epochs); }

QStringList TrainingPanel::presetNames() const
{
    QStringList names;
    for (int i = 0; i < m_preset->count(); ++i)
        names << m_preset->itemText(i);
    return names;
}

void TrainingPanel::applyPreset(const QString &name)
{
    for (const QJsonObject &p : m_presets) {
        if (p.value(QLatin1String("name")).toString() != name)
            continue;
        m_preset->setCurrentText(name);
        m_hidden->setValue(p.value(QLatin1String("hidden")).toInt(m_hidden->value()));
        m_batch->setValue(p.value(QLatin1String("batch")).toInt(m_batch->value()));
        m_patience->setValue(p.value(QLatin1String("patience")).toInt(m_patience->value()));
        m_scheduler->setCurrentText(p.value(QLatin1String("scheduler")).toString(m_scheduler->currentText()));
    }
}

train::TrainingRequest TrainingPanel::request() const
{
    train::TrainingRequest r;
    r.pairsDir = m_folder->text();
    r.splitSpec = m_split->currentData().toString();
    r.outPath = m_out->text();
    train::TrainingOptions &o = r.options;
    o.hidden = m_hidden->value();
    o.batchSize = m_batch->value();
    o.patience = m_patience->value();
    o.epochs = m_epochs->value();
    o.adam.learningRate = m_lr->value();
    const QString loss = m_loss->currentData().toString();
    o.loss = loss == QLatin1String("l1") ? train::Loss::L1 : loss == QLatin1String("mse") ? train::Loss::Mse : train::Loss::Rmse;
    const QString s = m_scheduler->currentData().toString();
    o.schedule.kind = s == QLatin1String("step")        ? train::Schedule::Step
                      : s == QLatin1String("multistep") ? train::Schedule::MultiStep
                      : s == QLatin1String("cosine")    ? train::Schedule::Cosine
                                                        : train::Schedule::None;
    if (o.schedule.kind == train::Schedule::MultiStep)
        o.schedule.milestones = {30, 60, 90};
    o.threads = std::max(1, QThread::idealThreadCount());
    r.jobs = o.threads;
    return r;
}

bool TrainingPanel::start()
{
    if (m_thread) {
        m_status->setText(tr("A training is running."));
        return false;
    }
    if (m_folder->text().isEmpty() || m_out->text().isEmpty()) {
        m_status->setText(tr("Choose the data folder and the output first."));
        return false;
    }
    for (int g = 0; g < m_plot->graphCount(); ++g)
        m_plot->graph(g)->data()->clear();
    m_smoothed = 0;
    m_batchesSeen = 0;
    m_epochsDone = 0;
    m_epochSeconds = 0;
    m_cancelFlag = false;
    m_paused = false;
    m_pause->setChecked(false);
    m_status->setText(tr("Reading the data…"));
    const train::TrainingRequest r = request();
    m_thread = QThread::create([this, r] {
        train::TrainingCallbacks cb;
        cb.cancel = &m_cancelFlag;
        cb.onEpoch = [this](const train::EpochRecord &e, const train::TrainingRun &run) {
            QMetaObject::invokeMethod(this, [this, e, best = run.bestEpoch(), n = run.options().epochs] { onEpoch(e, best, n); },
                                      Qt::QueuedConnection);
        };
        cb.onBatch = [this](int batch, int batches, double loss) {
            QMetaObject::invokeMethod(this, [this, batch, batches, loss] { onBatch(batch, batches, loss); }, Qt::QueuedConnection);
            std::unique_lock lock(m_pauseMutex);  // Pause holds the worker here, between batches
            m_pauseWake.wait(lock, [this] { return !m_paused || m_cancelFlag.load(); });
        };
        QString manifest, message;
        try {
            const train::TrainingOutcome out = train::trainModel(r, cb);
            if (out.cancelled) {
                message = tr("Cancelled; the last finished epoch is kept in %1.").arg(out.stateDir);
            } else {
                manifest = out.manifestPath;
                const metrics::Scores &m = out.testSummary.mean;
                message = tr("Done: epoch %1 kept; test (%2 recordings) R² %3, RMSE %4, precision %5, recall %6. Wrote %7.")
                              .arg(out.model.training.keptEpoch).arg(out.testSummary.recordings)
                              .arg(m.r2, 0, 'f', 3).arg(m.rmse, 0, 'f', 4).arg(m.precision, 0, 'f', 3).arg(m.recall, 0, 'f', 3)
                              .arg(out.manifestPath);
            }
        } catch (const train::DataCancelled &) {
            message = tr("Cancelled while reading the data.");
        } catch (const std::exception &e) {
            message = QString::fromUtf8(e.what());
        }
        QMetaObject::invokeMethod(this, [this, manifest, message] { onFinished(manifest, message); }, Qt::QueuedConnection);
    });
    m_thread->start();
    updateButtons();
    return true;
}

void TrainingPanel::setPaused(bool paused)
{
    {
        const std::lock_guard lock(m_pauseMutex);
        m_paused = paused;
    }
    m_pauseWake.notify_all();
    if (m_thread)
        m_status->setText(paused ? tr("Paused (between batches).") : tr("Training…"));
}

void TrainingPanel::cancel()
{
    m_cancelFlag = true;
    m_pauseWake.notify_all();
}

bool TrainingPanel::isRunning() const { return m_thread != nullptr; }

int TrainingPanel::epochsShown() const { return m_epochsDone; }

void TrainingPanel::onBatch(int batch, int batches, double loss)
{
    m_smoothed = m_batchesSeen == 0 ? loss : kBatchSmoothing * m_smoothed + (1 - kBatchSmoothing) * loss;
    ++m_batchesSeen;
    m_plot->graph(2)->addData(m_epochsDone + double(batch) / batches, m_smoothed);
    m_progress->setRange(0, batches);
    m_progress->setValue(batch);
    if (batch == batches || batch % 16 == 0)
        fitAxes(m_plot);
}

void TrainingPanel::onEpoch(const train::EpochRecord &e, int bestEpoch, int epochs)
{
    m_epochsDone = e.epoch + 1;
    m_epochSeconds += e.seconds;
    m_plot->graph(0)->addData(m_epochsDone, e.trainLoss);
    m_plot->graph(1)->addData(m_epochsDone, e.validationLoss);
    m_plot->graph(3)->data()->clear();
    if (bestEpoch >= 0) {
        const auto it = m_plot->graph(1)->data()->findBegin(bestEpoch + 1, false);
        if (it != m_plot->graph(1)->data()->constEnd())
            m_plot->graph(3)->addData(it->key, it->value);
    }
    fitAxes(m_plot);
    const double left = m_epochSeconds / m_epochsDone * (epochs - m_epochsDone);
    m_status->setText(tr("Epoch %1 of at most %2: train %3, validation %4, best epoch %5; at most %6 s left (early stopping may end sooner).")
                          .arg(m_epochsDone).arg(epochs).arg(e.trainLoss, 0, 'g', 5).arg(e.validationLoss, 0, 'g', 5)
                          .arg(bestEpoch + 1).arg(left, 0, 'f', 0));
    emit epochFinished(m_epochsDone);
}

void TrainingPanel::onFinished(const QString &manifest, const QString &message)
{
    m_thread->wait();
    delete m_thread;
    m_thread = nullptr;
    m_status->setText(message);
    updateButtons();
    emit trainingFinished(manifest, message);
}

void TrainingPanel::updateButtons()
{
    m_start->setEnabled(!m_thread);
    m_pause->setEnabled(m_thread != nullptr);
    m_cancel->setEnabled(m_thread != nullptr);
}

}  // namespace aubs
