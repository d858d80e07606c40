#pragma once
// The vocabulary of one tier, edited as a table: each entry's label (the value annotations
// carry), the key that applies it while coding, its colour on the tracks and a description.
// Opened from the annotation panel ("Vocabulary…"). For a tier without a vocabulary it starts
// from the labels the tier already uses, so binding it keeps every annotation valid.
//
// The dialog only edits a copy; the panel applies the result as one undoable step
// (AnnotationPanel::setTierVocabulary), where the document refuses a vocabulary that drops a
// label still in use. Entries keep their ids, so an ELAN export after a rename still refers to
// the same entry.

#include "core/annotation/annotation.h"

#include <QDialog>

class QDialogButtonBox;
class QLabel;
class QTableWidget;

namespace aubs {

class VocabularyEditor : public QDialog {
    Q_OBJECT
public:
    // usedBy: the tiers bound to this vocabulary besides the edited one (they change too).
    VocabularyEditor(const QString &tier, annotation::ControlledVocabulary vocabulary, const QStringList &usedBy,
                     QWidget *parent = nullptr);

    QTableWidget *table() const { return m_table; }
    void addEntry();
    void removeSelectedEntries();

    // The edited vocabulary; meaningful when problem() is empty.
    annotation::ControlledVocabulary vocabulary() const;
    // Why the table is not a valid vocabulary (an empty or repeated label, a key that is not one
    // letter or digit or is taken, a colour that is not #rrggbb), naming the row; empty if valid.
    QString problem() const;

    enum Column { LabelColumn, KeyColumn, ColourColumn, DescriptionColumn };

private:
    void appendRow(const annotation::VocabularyEntry &entry);
    void check();

    annotation::ControlledVocabulary m_original;
    QTableWidget *m_table;
    QLabel *m_problem;
    QDialogButtonBox *m_buttons;
};

}  // namespace aubs
