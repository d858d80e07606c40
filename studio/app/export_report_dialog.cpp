#include "export_report_dialog.h"

#include "core/model/vocabulary.h"
#include "widgets/session/session.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDesktopServices>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QThread>
#include <QUrl>
#include <QVBoxLayout>

namespace aubs::studio {

namespace {

metrics::MetricOptions metricOptions(metrics::CompareMode mode)
{
    metrics::MetricOptions options;
    options.align.mode = mode;
    return options;
}

}  // namespace

ExportReportDialog::ExportReportDialog(const Session &session, std::optional<metrics::MetricsRequest> dataset,
                                       AnnotationRestriction restriction, QWidget *parent)
    : QDialog(parent), m_session(session), m_datasetRequest(std::move(dataset)), m_restriction(std::move(restriction)),
      m_output(new QLineEdit),
      m_title(new QLineEdit), m_recording(new QRadioButton(tr("The current recording"))),
      m_dataset(new QRadioButton(tr("The data set of the dataset panel"))), m_mode(new QComboBox), m_shapes(new QListWidget),
      m_pdf(new QCheckBox(tr("Also write the PDF"))), m_restrict(new QCheckBox), m_progress(new QProgressBar), m_message(new QLabel),
      m_exportButton(new QPushButton(tr("Export"))), m_cancelButton(new QPushButton(tr("Cancel"))),
      m_openButton(new QPushButton(tr("Open report")))
{
    setWindowTitle(tr("Export report"));
    const QString base = session.projectPath().isEmpty() ? QDir::homePath() : QFileInfo(session.projectPath()).path();
    m_output->setText(QDir(base).filePath(QStringLiteral("report.html")));
    auto *browseButton = new QPushButton(tr("Browse…"));
    auto *outputRow = new QHBoxLayout;
    outputRow->addWidget(m_output, 1);
    outputRow->addWidget(browseButton);
    m_title->setText(report::ReportOptions{}.title);

    m_recording->setChecked(true);
    m_dataset->setEnabled(m_datasetRequest.has_value());
    if (!m_datasetRequest)
        m_dataset->setToolTip(tr("Open a data set in the dataset panel first."));
    // The metrics panel's annotations belong to the current recording: offered for it alone.
    m_restrict->setText(m_restriction.exclude
                            ? tr("Only outside the annotations the metrics panel leaves out (%1)").arg(selectionName(m_restriction))
                            : tr("Only inside the annotations the metrics panel scores (%1)").arg(selectionName(m_restriction)));
    m_restrict->setChecked(true);
    m_restrict->setVisible(!m_restriction.tier.isEmpty());
    connect(m_recording, &QRadioButton::toggled, m_restrict, &QCheckBox::setEnabled);
    auto *scope = new QVBoxLayout;
    scope->addWidget(m_recording);
    scope->addWidget(m_restrict);
    scope->addWidget(m_dataset);

    m_mode->addItem(tr("Paper: frames by index"), QStringLiteral("paper"));
    m_mode->addItem(tr("Time: predictions interpolated at ground-truth times"), QStringLiteral("time"));
    for (const QString &shape : vocab::arkitAppleOrder()) {
        auto *item = new QListWidgetItem(shape, m_shapes);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(session.shownChannels().contains(shape) ? Qt::Checked : Qt::Unchecked);
    }
    m_shapes->setToolTip(tr("Shapes whose curves the report plots; none checked: the four the ground truth moves most."));
    m_pdf->setChecked(true);

    auto *form = new QFormLayout;
    form->addRow(tr("Output (HTML):"), outputRow);
    form->addRow(tr("Title:"), m_title);
    form->addRow(tr("Report on:"), scope);
    form->addRow(tr("Mode:"), m_mode);
    form->addRow(tr("Shapes to plot:"), m_shapes);
    form->addRow(QString(), m_pdf);

    m_progress->setRange(0, 100);
    m_progress->setValue(0);
    m_message->setWordWrap(true);
    m_cancelButton->setEnabled(false);
    m_openButton->setEnabled(false);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    buttons->addButton(m_exportButton, QDialogButtonBox::ActionRole);
    buttons->addButton(m_cancelButton, QDialogButtonBox::ActionRole);
    buttons->addButton(m_openButton, QDialogButtonBox::ActionRole);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_progress);
    layout->addWidget(m_message);
    layout->addWidget(buttons);

    connect(browseButton, &QPushButton::clicked, this, &ExportReportDialog::browse);
    connect(m_exportButton, &QPushButton::clicked, this, &ExportReportDialog::start);
    connect(m_cancelButton, &QPushButton::clicked, this, [this] {
        m_job.cancel();
        m_message->setText(tr("Cancelling…"));
    });
    connect(m_openButton, &QPushButton::clicked, this, [this] {
        QDesktopServices::openUrl(QUrl::fromLocalFile(m_output->text()));
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &ExportReportDialog::reject);
    connect(&m_watcher, &QFutureWatcher<ReportExportOutcome>::progressValueChanged, m_progress, &QProgressBar::setValue);
    connect(&m_watcher, &QFutureWatcher<ReportExportOutcome>::finished, this, &ExportReportDialog::finish);
}

ExportReportDialog::~ExportReportDialog()
{
    m_job.cancel();
    m_watcher.waitForFinished();
}

QString ExportReportDialog::message() const
{
    return m_message->text();
}

QStringList ExportReportDialog::chosenShapes() const
{
    QStringList out;
    for (int i = 0; i < m_shapes->count(); ++i)
        if (m_shapes->item(i)->checkState() == Qt::Checked)
            out << m_shapes->item(i)->text();
    return out;
}

AnnotationRestriction ExportReportDialog::chosenRestriction() const
{
    return m_recording->isChecked() && m_restrict->isChecked() ? m_restriction : AnnotationRestriction{};
}

bool ExportReportDialog::start()
{
    if (isRunning())
        return false;
    const auto mode = metrics::modeFromName(m_mode->currentData().toString()).value_or(metrics::CompareMode::Paper);
    ReportExport what;
    QString why;
    if (m_dataset->isChecked() && m_datasetRequest) {
        what.request = *m_datasetRequest;
        what.request.options.align.mode = mode;
    } else if (auto r = sessionRequest(m_session, metricOptions(mode), chosenRestriction(), &why)) {
        // The metrics panel's request: the tracks as the session holds them, each prediction's offset.
        what.request = *r;
    } else {
        m_message->setText(why);
        return false;
    }
    what.htmlPath = m_output->text().trimmed();
    if (what.htmlPath.isEmpty()) {
        m_message->setText(tr("Choose where to write the report."));
        return false;
    }
    what.options.title = m_title->text().trimmed().isEmpty() ? what.options.title : m_title->text().trimmed();
    what.options.shapes = chosenShapes();
    // The provenance says where the report came from and, when restricted, to which annotations
    // (their windows are in its settings).
    QString origin = tr("(File > Export report)");
    if (const AnnotationRestriction r = chosenRestriction(); !r.tier.isEmpty())
        origin = (r.exclude ? tr("(File > Export report, scored outside %1)") : tr("(File > Export report, scored inside %1)"))
                     .arg(selectionName(r));
    what.options.commandLine = {QApplication::applicationFilePath(), origin};
    what.options.jobs = QThread::idealThreadCount();
    what.pdf = m_pdf->isChecked();
    m_outcome = {};
    m_progress->setValue(0);
    m_message->setText(tr("Computing the metrics and writing the report…"));
    m_exportButton->setEnabled(false);
    m_cancelButton->setEnabled(true);
    m_openButton->setEnabled(false);
    m_job = startReportExport(std::move(what), QThread::idealThreadCount());
    m_watcher.setFuture(m_job.future());
    return true;
}

void ExportReportDialog::finish()
{
    m_exportButton->setEnabled(true);
    m_cancelButton->setEnabled(false);
    if (m_watcher.isCanceled() || m_watcher.future().resultCount() == 0) {
        m_outcome.cancelled = true;
    } else {
        m_outcome = m_watcher.result();
    }
    const bool ok = !m_outcome.cancelled && m_outcome.error.isEmpty();
    if (m_outcome.cancelled)
        m_message->setText(tr("Cancelled: nothing was written."));
    else if (!ok)
        m_message->setText(tr("The report could not be written: %1").arg(m_outcome.error));
    else {
        QString text = tr("Wrote %1.").arg(m_outcome.written.join(QStringLiteral(", ")));
        if (!m_outcome.problems.isEmpty())
            text += QLatin1Char('\n') + tr("%n file(s) could not be read (listed in the report).", "", int(m_outcome.problems.size()));
        m_message->setText(text);
    }
    m_openButton->setEnabled(ok);
    emit exported(ok);
}

void ExportReportDialog::browse()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export report"), m_output->text(), tr("HTML report (*.html)"));
    if (!path.isEmpty())
        m_output->setText(path.endsWith(QLatin1String(".html"), Qt::CaseInsensitive) ? path : path + QStringLiteral(".html"));
}

void ExportReportDialog::reject()
{
    if (isRunning()) {
        m_job.cancel();
        m_watcher.waitForFinished();
    }
    QDialog::reject();
}

}  // namespace aubs::studio
