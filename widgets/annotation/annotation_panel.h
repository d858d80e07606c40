#pragma once
// The annotation panel: a toolbar (new tier, new FACS tier, the label new annotations get, the
// current tier's vocabulary, ELAN import/export, tab-delimited export), the annotation tracks,
// and the list of all annotations with search beside the agreement of a coding with OpenFace or
// a second coder. Everything it changes goes through SessionAnnotations, so it is undoable and
// saved with the project.

#include "core/annotation/annotation.h"

#include <QWidget>

class QComboBox;
class QLabel;

namespace aubs {

class AgreementView;
class AnnotationList;
class AnnotationTracksView;
class Session;
class SessionAnnotations;
class TimelineView;
class VocabularyEditor;

class AnnotationPanel : public QWidget {
    Q_OBJECT
public:
    explicit AnnotationPanel(Session &session, QWidget *parent = nullptr);

    AnnotationTracksView *tracks() const { return m_tracks; }
    AnnotationList *list() const { return m_list; }
    AgreementView *agreement() const { return m_agreement; }
    SessionAnnotations &annotations() const { return *m_annotations; }
    // Lines the tracks up with the timeline panel's view.
    void setTimeline(TimelineView *timeline);

    // The toolbar's actions without their dialogs (for scripts and tests). Each returns false
    // and shows the reason in the panel when it fails.
    bool addTier(const QString &name, bool points);
    bool addFacsTier(const QString &name);
    bool importEaf(const QString &path);  // replaces the annotations (one undo step)
    bool exportEaf(const QString &path);
    bool exportDelimited(const QString &path);  // .csv: comma, otherwise tab; frames at the session's rate
    // Binds the tier to this vocabulary, added or replacing the one with its id: one undo step.
    bool setTierVocabulary(const QString &tier, const annotation::ControlledVocabulary &cv);
    // The toolbar's "Vocabulary…": opens the editor (window-modal) on the current tier's
    // vocabulary, or on a new one holding its labels; OK applies it. nullptr without a tier.
    VocabularyEditor *openVocabularyEditor();

private:
    void showMessage(const QString &text, bool error);
    void updateLabels();
    QString currentLabel() const;

    Session &m_session;
    SessionAnnotations *m_annotations;
    AnnotationTracksView *m_tracks;
    AnnotationList *m_list;
    AgreementView *m_agreement;
    QComboBox *m_label;
    QLabel *m_message;
};

}  // namespace aubs
