#include "agreement_view.h"

#include "widgets/annotation/session_annotations.h"
#include "widgets/session/session.h"

#include "core/annotation/annotation_document.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <QtConcurrent>
#include <cmath>

namespace aubs {

using namespace annotation;

namespace {

// What the "compare with" box holds per entry.
constexpr int kKindRole = Qt::UserRole;       // "presence", "intensity" (OpenFace track) or "tier"
constexpr int kTargetRole = Qt::UserRole + 1;  // track index, or tier name

// Sorts numerically by the value kept in UserRole; undefined values (shown "–") sort first.
class NumberItem : public QTableWidgetItem {
public:
    NumberItem(double v, int decimals)
        : QTableWidgetItem(std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("–"))
    {
        setData(Qt::UserRole, std::isfinite(v) ? v : -1e300);
        setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    }
    bool operator<(const QTableWidgetItem &other) const override
    {
        return data(Qt::UserRole).toDouble() < other.data(Qt::UserRole).toDouble();
    }
};

// The tier moved onto a track's own time (clock time minus the track's offset).
Tier shifted(const Tier &tier, double offset)
{
    if (offset == 0.0)
        return tier;
    Tier out(tier.name, tier.kind);
    for (Annotation a : tier.annotations()) {
        a.start -= offset;
        a.end -= offset;
        if (a.apex)
            *a.apex -= offset;
        out.insert(a);
    }
    return out;
}

}  // namespace

AgreementView::AgreementView(SessionAnnotations &annotations, QWidget *parent)
    : QWidget(parent),
      m_annotations(annotations),
      m_session(annotations.session()),
      m_reference(new QComboBox(this)),
      m_other(new QComboBox(this)),
      m_threshold(new QDoubleSpinBox(this)),
      m_summary(new QLabel(this)),
      m_table(new QTableWidget(this)),
      m_debounce(new QTimer(this))
{
    m_threshold->setRange(0.0, 5.0);
    m_threshold->setSingleStep(0.25);
    m_threshold->setValue(1.0);
    m_threshold->setToolTip(tr("OpenFace intensity (0-5) from which an AU counts as present"));
    // One row of controls: the panel shares its height with the annotation tracks above.
    auto *controls = new QHBoxLayout;
    controls->addWidget(new QLabel(tr("Coding:"), this));
    controls->addWidget(m_reference, 1);
    controls->addWidget(new QLabel(tr("against"), this));
    controls->addWidget(m_other, 2);
    controls->addWidget(new QLabel(tr("threshold"), this));
    controls->addWidget(m_threshold);
    m_reference->setToolTip(tr("The coding tier taken as the reference (precision and recall count against it)"));
    m_other->setToolTip(tr("An OpenFace track (AU presence, or intensity at the threshold) or a second coder's tier"));
    m_reference->setMinimumContentsLength(8);
    m_other->setMinimumContentsLength(12);
    m_reference->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_other->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    const QStringList header{tr("AU / label"), tr("kappa"), tr("precision"), tr("recall"), tr("F1"), tr("events ref."),
                             tr("events other"), tr("matched"), tr("|onset| s"), tr("|offset| s")};
    m_table->setColumnCount(int(header.size()));
    m_table->setHorizontalHeaderLabels(header);
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_summary->setWordWrap(true);
    m_table->setMinimumHeight(40);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addLayout(controls);
    layout->addWidget(m_summary);
    layout->addWidget(m_table, 1);

    m_debounce->setSingleShot(true);
    m_debounce->setInterval(250);  // coding keystrokes come in bursts; compute once they pause
    connect(m_debounce, &QTimer::timeout, this, [this] {
        QString why;
        auto work = job(&why);
        if (!work) {
            showProblem(why);
            return;
        }
        ++m_pending;
        m_watcher.setFuture(QtConcurrent::run(std::move(work)));
    });
    connect(&m_watcher, &QFutureWatcher<AgreementReport>::finished, this, [this] {
        if (--m_pending > 0)
            return;  // a newer computation is running: this result is stale
        try {
            show(m_watcher.result());
        } catch (const std::exception &e) {
            showProblem(QString::fromUtf8(e.what()));
        }
    });
    connect(m_reference, &QComboBox::currentIndexChanged, this, &AgreementView::scheduleCompute);
    connect(m_other, &QComboBox::currentIndexChanged, this, [this] {
        m_threshold->setEnabled(m_other->currentData(kKindRole).toString() == QLatin1String("intensity"));
        scheduleCompute();
    });
    connect(m_threshold, &QDoubleSpinBox::valueChanged, this, &AgreementView::scheduleCompute);
    connect(&m_annotations.document(), &AnnotationDocument::tiersChanged, this, &AgreementView::rebuildChoices);
    connect(&m_annotations, &SessionAnnotations::reloaded, this, &AgreementView::rebuildChoices);
    connect(&m_annotations.document(), &AnnotationDocument::tierChanged, this, [this](const QString &tier) {
        if (tier == m_reference->currentText() || tier == m_other->currentData(kTargetRole).toString())
            scheduleCompute();
    });
    connect(&m_session, &Session::tracksChanged, this, &AgreementView::rebuildChoices);
    connect(&m_session, &Session::recordingReplaced, this, &AgreementView::rebuildChoices);
    rebuildChoices();
}

QString AgreementView::summary() const { return m_summary->text(); }

void AgreementView::rebuildChoices()
{
    const QString reference = m_reference->currentText(), other = m_other->currentText();
    const QSignalBlocker a(m_reference), b(m_other);
    m_reference->clear();
    m_other->clear();
    const AnnotationSet &set = m_annotations.set();
    int firstFacs = -1;
    for (const Tier &t : set.tiers) {
        m_reference->addItem(t.name);
        if (t.kind == TierKind::Facs && firstFacs < 0)
            firstFacs = m_reference->count() - 1;
    }
    for (int i = 0; i < m_session.trackCount(); ++i) {
        const RecordingTrack &rt = m_session.track(i);
        if (!rt.track || rt.track->kind() != TrackKind::ActionUnits)
            continue;
        m_other->addItem(tr("%1: OpenFace presence (AUxx_c)").arg(rt.name));
        m_other->setItemData(m_other->count() - 1, QStringLiteral("presence"), kKindRole);
        m_other->setItemData(m_other->count() - 1, i, kTargetRole);
        m_other->addItem(tr("%1: OpenFace intensity (AUxx_r ≥ threshold)").arg(rt.name));
        m_other->setItemData(m_other->count() - 1, QStringLiteral("intensity"), kKindRole);
        m_other->setItemData(m_other->count() - 1, i, kTargetRole);
    }
    for (const Tier &t : set.tiers) {
        m_other->addItem(tr("tier %1 (second coder)").arg(t.name));
        m_other->setItemData(m_other->count() - 1, QStringLiteral("tier"), kKindRole);
        m_other->setItemData(m_other->count() - 1, t.name, kTargetRole);
    }
    const int keptReference = m_reference->findText(reference);
    m_reference->setCurrentIndex(keptReference >= 0 ? keptReference : std::max(firstFacs, m_reference->count() ? 0 : -1));
    const int keptOther = m_other->findText(other);
    m_other->setCurrentIndex(keptOther >= 0 ? keptOther : (m_other->count() ? 0 : -1));
    m_threshold->setEnabled(m_other->currentData(kKindRole).toString() == QLatin1String("intensity"));
    scheduleCompute();
}

void AgreementView::scheduleCompute() { m_debounce->start(); }

std::function<AgreementReport()> AgreementView::job(QString *whyNot) const
{
    const Tier *reference = m_annotations.set().tier(m_reference->currentText());
    if (!reference) {
        *whyNot = tr("Add a coding tier (e.g. New FACS tier) to compare.");
        return {};
    }
    const QString kind = m_other->currentData(kKindRole).toString();
    if (kind.isEmpty()) {
        *whyNot = tr("Nothing to compare with: load an OpenFace CSV or add a second tier.");
        return {};
    }
    // The job works on copies: the document and the tracks may change while it runs.
    if (kind == QLatin1String("tier")) {
        const Tier *other = m_annotations.set().tier(m_other->currentData(kTargetRole).toString());
        if (!other) {
            *whyNot = tr("The compared tier no longer exists.");
            return {};
        }
        const double rate = m_session.frameRate();
        return [a = *reference, b = *other, rate] { return agreeBetweenCoders(a, b, rate); };
    }
    const RecordingTrack &rt = m_session.track(m_other->currentData(kTargetRole).toInt());
    OpenFaceAgreementOptions options;
    if (kind == QLatin1String("intensity"))
        options.intensityThreshold = m_threshold->value();
    return [coding = shifted(*reference, rt.offsetSeconds), track = rt.track, options, name = rt.name] {
        AgreementReport r = agreeWithOpenFace(coding, *track, options);
        r.other = name;
        return r;
    };
}

void AgreementView::computeNow()
{
    m_debounce->stop();
    QString why;
    auto work = job(&why);
    if (!work) {
        showProblem(why);
        return;
    }
    try {
        show(work());
    } catch (const std::exception &e) {
        showProblem(QString::fromUtf8(e.what()));
    }
}

void AgreementView::show(const AgreementReport &report)
{
    m_table->setSortingEnabled(false);
    m_table->setRowCount(int(report.labels.size()));
    for (int row = 0; row < int(report.labels.size()); ++row) {
        const LabelAgreement &l = report.labels[size_t(row)];
        m_table->setItem(row, 0, new QTableWidgetItem(l.label));
        const double values[] = {l.frames.kappa(), l.frames.precision(), l.frames.recall(), l.frames.f1(),
                                 double(l.events.referenceEvents), double(l.events.otherEvents), double(l.events.matched),
                                 l.events.meanAbsOnsetError, l.events.meanAbsOffsetError};
        const int decimals[] = {3, 3, 3, 3, 0, 0, 0, 3, 3};
        for (int c = 0; c < 9; ++c)
            m_table->setItem(row, c + 1, new NumberItem(values[c], decimals[c]));
    }
    m_table->setSortingEnabled(true);
    QString text = tr("%1 frames compared").arg(report.frames);
    if (report.excludedFrames > 0)
        text += tr(", %1 OpenFace frames left out (tracking failed)").arg(report.excludedFrames);
    m_summary->setText(text + tr(". Kappa: Cohen's, frame by frame; precision and recall take the coding as truth; "
                                 "onset/offset: mean error of matched events."));
    emit computed();
}

void AgreementView::showProblem(const QString &text)
{
    m_table->setRowCount(0);
    m_summary->setText(text);
    emit computed();
}

}  // namespace aubs
