#include "widgets/annotation/annotation_panel.h"

#include "core/annotation/eaf.h"
#include "core/annotation/facs.h"
#include "core/annotation/tab_export.h"
#include "core/io/atomic_write.h"
#include "core/io/file_error.h"
#include "core/project/project_sources.h"
#include "widgets/annotation/agreement_view.h"
#include "widgets/annotation/annotation_list.h"
#include "widgets/annotation/annotation_tracks_view.h"
#include "widgets/annotation/session_annotations.h"
#include "widgets/annotation/vocabulary_editor.h"
#include "widgets/session/session.h"

#include <QComboBox>
#include <QFileDialog>
#include <QInputDialog>
#include <QLabel>
#include <QScrollArea>
#include <QSplitter>
#include <QToolBar>
#include <QTabWidget>
#include <QVBoxLayout>

namespace aubs {

using namespace annotation;

AnnotationPanel::AnnotationPanel(Session &session, QWidget *parent)
    : QWidget(parent),
      m_session(session),
      m_annotations(new SessionAnnotations(session, this)),
      m_tracks(new AnnotationTracksView(*m_annotations, this)),
      m_list(new AnnotationList(*m_annotations, this)),
      m_agreement(new AgreementView(*m_annotations, this)),
      m_label(new QComboBox(this)),
      m_message(new QLabel(this))
{
    auto *bar = new QToolBar(this);
    bar->addAction(tr("New tier"), this, [this] {
        bool ok = false;
        const QString name = QInputDialog::getText(this, tr("New tier"), tr("Tier name:"), QLineEdit::Normal, {}, &ok);
        if (ok)
            addTier(name, false);
    });
    bar->addAction(tr("New point tier"), this, [this] {
        bool ok = false;
        const QString name = QInputDialog::getText(this, tr("New point tier"), tr("Tier name:"), QLineEdit::Normal, {}, &ok);
        if (ok)
            addTier(name, true);
    });
    bar->addAction(tr("New FACS tier"), this, [this] {
        bool ok = false;
        const QString name = QInputDialog::getText(this, tr("New FACS tier"), tr("Coder or tier name:"),
                                                   QLineEdit::Normal, tr("FACS"), &ok);
        if (ok)
            addFacsTier(name);
    });
    bar->addSeparator();
    bar->addWidget(new QLabel(tr("Label: "), bar));
    m_label->setEditable(true);
    m_label->setMinimumContentsLength(14);
    m_label->setToolTip(tr("The label new annotations get (drag in a row, or Enter to start and end "
                           "one while playing). A vocabulary entry's key does the same with its label."));
    bar->addWidget(m_label);
    bar->addAction(tr("Vocabulary…"), this, &AnnotationPanel::openVocabularyEditor)
        ->setToolTip(tr("The current tier's labels, their keys and colours"));
    bar->addSeparator();
    bar->addAction(tr("Import ELAN…"), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Import ELAN file"), {}, tr("ELAN files (*.eaf)"));
        if (!path.isEmpty())
            importEaf(path);
    });
    bar->addAction(tr("Export ELAN…"), this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Export ELAN file"), {}, tr("ELAN files (*.eaf)"));
        if (!path.isEmpty())
            exportEaf(path);
    });
    bar->addAction(tr("Export table…"), this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Export annotations as a table"), {},
                                                          tr("Tab-delimited text (*.txt *.tsv);;CSV (*.csv)"));
        if (!path.isEmpty())
            exportDelimited(path);
    });
    auto *scroll = new QScrollArea(this);
    scroll->setWidget(m_tracks);
    scroll->setWidgetResizable(true);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setFrameShape(QFrame::NoFrame);
    auto *below = new QTabWidget(this);
    below->addTab(m_list, tr("List"));
    below->addTab(m_agreement, tr("Agreement"));
    auto *split = new QSplitter(Qt::Vertical, this);
    split->addWidget(scroll);
    split->addWidget(below);
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 2);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(bar);
    layout->addWidget(split, 1);
    layout->addWidget(m_message);

    // Up to eight tiers in view without scrolling; more scroll.
    auto fitTracks = [this, scroll] { scroll->setMinimumHeight(std::min(m_tracks->minimumHeight(), 8 * 24 + 4) + 2); };
    connect(&m_annotations->document(), &AnnotationDocument::tiersChanged, this, fitTracks);
    connect(m_annotations, &SessionAnnotations::reloaded, this, fitTracks);
    fitTracks();
    connect(m_label, &QComboBox::currentTextChanged, this, [this] { m_tracks->setCurrentLabel(currentLabel()); });
    connect(m_tracks, &AnnotationTracksView::currentTierChanged, this, &AnnotationPanel::updateLabels);
    connect(&m_annotations->document(), &AnnotationDocument::vocabulariesChanged, this, &AnnotationPanel::updateLabels);
    connect(&m_annotations->document(), &AnnotationDocument::tierChanged, this, &AnnotationPanel::updateLabels);  // (un)bound
    connect(m_tracks, &AnnotationTracksView::editFailed, this, [this](const QString &why) { showMessage(why, true); });
    connect(m_tracks, &AnnotationTracksView::selectionChanged, m_list, &AnnotationList::showAnnotation);
    connect(m_list, &AnnotationList::activated, m_tracks, &AnnotationTracksView::select);
    updateLabels();
}

void AnnotationPanel::setTimeline(TimelineView *timeline)
{
    m_tracks->setTimeline(timeline);
}

void AnnotationPanel::showMessage(const QString &text, bool error)
{
    m_message->setText(text);
    m_message->setStyleSheet(error ? QStringLiteral("color: #b00020") : QString());
}

void AnnotationPanel::updateLabels()
{
    const auto &tiers = m_annotations->set().tiers;
    const int index = m_tracks->currentTier();
    const QString keep = m_label->currentText();
    m_label->blockSignals(true);
    m_label->clear();
    if (index >= 0 && index < tiers.size()) {
        const Tier &t = tiers[index];
        if (const ControlledVocabulary *cv = m_annotations->set().vocabularyOf(t)) {
            for (const VocabularyEntry &e : cv->entries)
                m_label->addItem(e.shortcut.isNull() ? e.label : tr("%1 (key %2)").arg(e.label, e.shortcut), e.label);
            m_label->setEditable(false);
        } else {
            m_label->setEditable(true);
            m_label->addItems(t.labels());
            m_label->setEditText(keep);
        }
    }
    m_label->blockSignals(false);
    m_tracks->setCurrentLabel(currentLabel());
}

QString AnnotationPanel::currentLabel() const
{
    const QVariant entry = m_label->currentData();  // vocabulary items carry their label
    return entry.isValid() && !m_label->isEditable() ? entry.toString() : m_label->currentText();
}

bool AnnotationPanel::addTier(const QString &name, bool points)
{
    QString why;
    if (!m_annotations->apply(m_annotations->document().addTier(Tier(name.trimmed(), points ? TierKind::Point : TierKind::Interval)), &why)) {
        showMessage(why, true);
        return false;
    }
    m_tracks->setCurrentTier(m_annotations->set().tierIndex(name.trimmed()));
    return true;
}

bool AnnotationPanel::addFacsTier(const QString &name)
{
    AnnotationDocument &doc = m_annotations->document();
    Session::EditGroup group(m_session, tr("New FACS tier %1").arg(name));
    QString why;
    if (!doc.set().vocabulary(facs::vocabulary().id) && !m_annotations->apply(doc.setVocabulary(facs::vocabulary()), &why)) {
        showMessage(why, true);
        return false;
    }
    if (!m_annotations->apply(doc.addTier(facs::tier(name.trimmed())), &why)) {
        showMessage(why, true);
        return false;  // the group reverts the vocabulary too
    }
    group.commit();
    m_tracks->setCurrentTier(doc.set().tierIndex(name.trimmed()));
    return true;
}

bool AnnotationPanel::setTierVocabulary(const QString &tier, const ControlledVocabulary &cv)
{
    AnnotationDocument &doc = m_annotations->document();
    Session::EditGroup group(m_session, tr("Vocabulary of %1").arg(tier));
    QString why;
    if (!m_annotations->apply(doc.setVocabulary(cv), &why)) {
        showMessage(why, true);
        return false;
    }
    const Tier *t = doc.set().tier(tier);
    if (t && t->vocabulary != cv.id && !m_annotations->apply(doc.setTierVocabulary(tier, cv.id), &why)) {
        showMessage(why, true);
        return false;  // the group reverts the vocabulary too
    }
    group.commit();
    showMessage(tr("Vocabulary %1: %n label(s).", "", int(cv.entries.size())).arg(cv.id), false);
    return true;
}

VocabularyEditor *AnnotationPanel::openVocabularyEditor()
{
    const auto &tiers = m_annotations->set().tiers;
    const int index = m_tracks->currentTier();
    if (index < 0 || index >= tiers.size()) {
        showMessage(tr("Add a tier first: a vocabulary belongs to a tier."), true);
        return nullptr;
    }
    const Tier &t = tiers[index];
    ControlledVocabulary cv;
    QStringList sharedWith;
    if (const ControlledVocabulary *own = m_annotations->set().vocabularyOf(t)) {
        cv = *own;
        for (const Tier &other : tiers)
            if (other.name != t.name && other.vocabulary == cv.id)
                sharedWith << other.name;
    } else {
        // A new vocabulary named after the tier, holding the labels it already uses.
        cv.id = t.name;
        for (int n = 2; m_annotations->set().vocabulary(cv.id); ++n)
            cv.id = QStringLiteral("%1 %2").arg(t.name).arg(n);
        for (const QString &label : t.labels())
            if (!label.isEmpty())
                cv.entries.append({{}, label, {}, {}, {}});  // the editor gives new entries their ids
    }
    auto *editor = new VocabularyEditor(t.name, cv, sharedWith, this);
    editor->setAttribute(Qt::WA_DeleteOnClose);
    editor->setWindowModality(Qt::WindowModal);
    const QString tierName = t.name;
    connect(editor, &QDialog::accepted, this, [this, editor, tierName] { setTierVocabulary(tierName, editor->vocabulary()); });
    editor->open();
    return editor;
}

bool AnnotationPanel::importEaf(const QString &path)
{
    try {
        QStringList notes;
        AnnotationSet set = readEaf(path, &notes);
        QString why;
        if (!m_annotations->apply(m_annotations->document().replaceAll(std::move(set)), &why)) {
            showMessage(why, true);
            return false;
        }
        showMessage(notes.isEmpty() ? tr("Imported %1.").arg(path) : tr("Imported %1. %2").arg(path, notes.join(QLatin1Char(' '))),
                    false);
        return true;
    } catch (const FileError &e) {
        showMessage(e.toString(), true);
        return false;
    }
}

bool AnnotationPanel::exportEaf(const QString &path)
{
    try {
        refuseOutputOntoInputs(path, projectSourceFiles(m_session.project()));
        QStringList notes;
        writeEaf(m_annotations->set(), path, &notes);
        showMessage(notes.isEmpty() ? tr("Exported %1.").arg(path) : tr("Exported %1. %2").arg(path, notes.join(QLatin1Char(' '))),
                    false);
        return true;
    } catch (const FileError &e) {
        showMessage(e.toString(), true);
        return false;
    }
}

bool AnnotationPanel::exportDelimited(const QString &path)
{
    TabExportOptions options;
    options.separator = path.endsWith(QLatin1String(".csv"), Qt::CaseInsensitive) ? QLatin1Char(',') : QLatin1Char('\t');
    options.frameRate = m_session.frameRate();
    try {
        refuseOutputOntoInputs(path, projectSourceFiles(m_session.project()));
        writeFileAtomically(path, annotation::exportDelimited(m_annotations->set(), options));
    } catch (const FileError &e) {
        showMessage(e.toString(), true);
        return false;
    }
    showMessage(tr("Exported %1.").arg(path), false);
    return true;
}

}  // namespace aubs
