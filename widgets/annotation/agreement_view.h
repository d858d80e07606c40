#pragma once
// Agreement of a coding tier with OpenFace or with a second coder, per action unit (or label):
// Cohen's kappa, precision, recall and F1 frame by frame, and event counts with mean onset and
// offset errors (core/annotation/agreement.h). It recomputes off the GUI thread whenever the
// choices or the compared tier change, so coding and the table stay in step.

#include "core/annotation/agreement.h"

#include <QFutureWatcher>
#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QTableWidget;
class QTimer;

namespace aubs {

class Session;
class SessionAnnotations;

class AgreementView : public QWidget {
    Q_OBJECT
public:
    AgreementView(SessionAnnotations &annotations, QWidget *parent = nullptr);

    // The controls, for scripts and tests. The "compare with" entries are OpenFace tracks
    // (presence AUxx_c, or intensity AUxx_r at the threshold) and the other tiers.
    QComboBox *referenceBox() const { return m_reference; }
    QComboBox *otherBox() const { return m_other; }
    QDoubleSpinBox *thresholdBox() const { return m_threshold; }
    QTableWidget *table() const { return m_table; }
    QString summary() const;

    // Computes now, on the calling thread (tests; the view itself computes in the background).
    void computeNow();

signals:
    void computed();  // the table shows a new result

private:
    void rebuildChoices();
    void scheduleCompute();
    std::function<annotation::AgreementReport()> job(QString *whyNot) const;
    void show(const annotation::AgreementReport &report);
    void showProblem(const QString &text);

    SessionAnnotations &m_annotations;
    Session &m_session;
    QComboBox *m_reference;
    QComboBox *m_other;
    QDoubleSpinBox *m_threshold;
    QLabel *m_summary;
    QTableWidget *m_table;
    QTimer *m_debounce;
    QFutureWatcher<annotation::AgreementReport> m_watcher;
    int m_pending = 0;  // computations started whose result would be stale
};

}  // namespace aubs
