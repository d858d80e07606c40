#pragma once
// File > Export report: where to write, for what (the current recording or the data set of the
// dataset panel), which blend shapes to plot and in which mode, and for the current recording
// whether to score only where the metrics panel does (its annotation restriction); then makes
// the report in the background (ReportExportJob) with a progress bar and Cancel, and offers to open it.

#include "report_export.h"

#include <QDialog>
#include <QFutureWatcher>

class QButtonGroup;
class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QProgressBar;
class QPushButton;
class QRadioButton;

namespace aubs::studio {

class ExportReportDialog : public QDialog {
    Q_OBJECT
public:
    // dataset: the dataset panel's request, or nullopt when it shows none. restriction: the
    // metrics panel's, offered (and checked) for the current recording when it restricts.
    ExportReportDialog(const Session &session, std::optional<metrics::MetricsRequest> dataset,
                       AnnotationRestriction restriction = {}, QWidget *parent = nullptr);
    ~ExportReportDialog() override;

    QLineEdit *outputEdit() const { return m_output; }
    QRadioButton *recordingChoice() const { return m_recording; }
    QRadioButton *datasetChoice() const { return m_dataset; }
    QComboBox *modeBox() const { return m_mode; }
    QListWidget *shapeList() const { return m_shapes; }
    QCheckBox *pdfBox() const { return m_pdf; }
    QCheckBox *restrictionBox() const { return m_restrict; }
    QPushButton *cancelButton() const { return m_cancelButton; }
    QPushButton *openButton() const { return m_openButton; }

    // Starts the export; false (with the reason shown) when the choices cannot make a report.
    bool start();
    bool isRunning() const { return m_watcher.isRunning(); }
    const ReportExportOutcome &outcome() const { return m_outcome; }
    QString message() const;

signals:
    void exported(bool ok);

protected:
    void reject() override;

private:
    void browse();
    void finish();
    QStringList chosenShapes() const;
    // The metrics panel's restriction when the report is on the recording and the box is checked.
    AnnotationRestriction chosenRestriction() const;

    const Session &m_session;
    std::optional<metrics::MetricsRequest> m_datasetRequest;
    AnnotationRestriction m_restriction;
    QLineEdit *m_output;
    QLineEdit *m_title;
    QRadioButton *m_recording, *m_dataset;
    QComboBox *m_mode;
    QListWidget *m_shapes;
    QCheckBox *m_pdf;
    QCheckBox *m_restrict;
    QProgressBar *m_progress;
    QLabel *m_message;
    QPushButton *m_exportButton, *m_cancelButton, *m_openButton;
    ReportExportJob m_job;
    QFutureWatcher<ReportExportOutcome> m_watcher;
    ReportExportOutcome m_outcome;
};

}  // namespace aubs::studio
