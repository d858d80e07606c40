#include "widgets/annotation/vocabulary_editor.h"

#include <QColor>
#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QSet>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <functional>

namespace aubs {

using namespace annotation;

namespace {

// The entry id of a row rides on its label cell, so renaming a label keeps the entry.
constexpr int kIdRole = Qt::UserRole;

QString cellText(const QTableWidget *table, int row, int column)
{
    const QTableWidgetItem *item = table->item(row, column);
    return item ? item->text().trimmed() : QString();
}

bool isColour(const QString &text)
{
    static const QRegularExpression rgb(QStringLiteral("^#[0-9a-fA-F]{6}$"));
    return rgb.match(text).hasMatch();
}

// A square of the colour beside its code (a decoration, so a selected row still shows it).
void showSwatch(QTableWidgetItem *item)
{
    const QString text = item->text().trimmed();
    item->setData(Qt::DecorationRole, isColour(text) ? QVariant(QColor(text)) : QVariant());
}

}  // namespace

VocabularyEditor::VocabularyEditor(const QString &tier, ControlledVocabulary vocabulary, const QStringList &usedBy,
                                   QWidget *parent)
    : QDialog(parent), m_original(std::move(vocabulary)), m_table(new QTableWidget(0, 4, this)), m_problem(new QLabel(this)),
      m_buttons(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this))
{
    setWindowTitle(tr("Vocabulary of %1").arg(tier));
    auto *intro = new QLabel(usedBy.isEmpty() ? tr("Vocabulary \"%1\". Labels still used by annotations must stay.").arg(m_original.id)
                                              : tr("Vocabulary \"%1\", shared with %2: they change too. Labels still used by "
                                                   "annotations must stay.")
                                                    .arg(m_original.id, usedBy.join(QStringLiteral(", "))),
                             this);
    intro->setWordWrap(true);

    m_table->setHorizontalHeaderLabels({tr("Label"), tr("Key"), tr("Colour (#rrggbb)"), tr("Description")});
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->setVisible(false);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    for (const VocabularyEntry &e : m_original.entries)
        appendRow(e);
    m_table->resizeColumnsToContents();
    // Room to type into the empty row of a new entry.
    for (const auto &[column, width] : {std::pair{LabelColumn, 140}, {KeyColumn, 48}, {ColourColumn, 130}})
        m_table->setColumnWidth(column, std::max(width, m_table->columnWidth(column)));

    auto *add = new QPushButton(tr("Add entry"), this);
    auto *remove = new QPushButton(tr("Remove selected"), this);
    auto *rowButtons = new QHBoxLayout;
    rowButtons->addWidget(add);
    rowButtons->addWidget(remove);
    rowButtons->addStretch(1);

    m_problem->setWordWrap(true);
    m_problem->setStyleSheet(QStringLiteral("color: #b00020"));

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(intro);
    layout->addWidget(m_table, 1);
    layout->addLayout(rowButtons);
    layout->addWidget(m_problem);
    layout->addWidget(m_buttons);
    resize(560, 380);

    connect(add, &QPushButton::clicked, this, &VocabularyEditor::addEntry);
    connect(remove, &QPushButton::clicked, this, &VocabularyEditor::removeSelectedEntries);
    connect(m_table, &QTableWidget::itemChanged, this, [this](QTableWidgetItem *item) {
        if (item->column() == ColourColumn) {
            // The cell shows its colour, so a typo is seen before it is applied.
            const QSignalBlocker block(m_table);
            showSwatch(item);
        }
        check();
    });
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    check();
}

void VocabularyEditor::appendRow(const VocabularyEntry &e)
{
    const QSignalBlocker block(m_table);
    const int row = m_table->rowCount();
    m_table->insertRow(row);
    auto *label = new QTableWidgetItem(e.label);
    label->setData(kIdRole, e.id);
    m_table->setItem(row, LabelColumn, label);
    m_table->setItem(row, KeyColumn, new QTableWidgetItem(e.shortcut.isNull() ? QString() : QString(e.shortcut)));
    auto *colour = new QTableWidgetItem(e.colour);
    showSwatch(colour);
    m_table->setItem(row, ColourColumn, colour);
    m_table->setItem(row, DescriptionColumn, new QTableWidgetItem(e.description));
}

void VocabularyEditor::addEntry()
{
    appendRow({});
    m_table->setCurrentCell(m_table->rowCount() - 1, LabelColumn);
    m_table->editItem(m_table->item(m_table->rowCount() - 1, LabelColumn));
    check();
}

void VocabularyEditor::removeSelectedEntries()
{
    QList<int> rows;
    for (const QModelIndex &index : m_table->selectionModel()->selectedRows())
        rows << index.row();
    std::sort(rows.begin(), rows.end(), std::greater<>());
    for (int row : rows)
        m_table->removeRow(row);
    check();
}

ControlledVocabulary VocabularyEditor::vocabulary() const
{
    ControlledVocabulary cv = m_original;
    cv.entries.clear();
    QSet<QString> ids;
    for (int row = 0; row < m_table->rowCount(); ++row)
        ids.insert(m_table->item(row, LabelColumn)->data(kIdRole).toString());
    int next = 1;  // new entries get the first free ids of ELAN's own pattern
    for (int row = 0; row < m_table->rowCount(); ++row) {
        VocabularyEntry e;
        e.id = m_table->item(row, LabelColumn)->data(kIdRole).toString();
        while (e.id.isEmpty()) {
            const QString id = QStringLiteral("cveid_%1").arg(next++);
            if (!ids.contains(id)) {
                e.id = id;
                ids.insert(id);
            }
        }
        e.label = cellText(m_table, row, LabelColumn);
        const QString key = cellText(m_table, row, KeyColumn);
        e.shortcut = key.isEmpty() ? QChar() : key.front();
        e.colour = cellText(m_table, row, ColourColumn).toLower();
        e.description = cellText(m_table, row, DescriptionColumn);
        cv.entries.append(e);
    }
    return cv;
}

QString VocabularyEditor::problem() const
{
    if (m_table->rowCount() == 0)
        return tr("A vocabulary needs at least one entry.");
    QSet<QString> labels, keys;
    for (int row = 0; row < m_table->rowCount(); ++row) {
        const QString label = cellText(m_table, row, LabelColumn), key = cellText(m_table, row, KeyColumn),
                      colour = cellText(m_table, row, ColourColumn);
        if (label.isEmpty())
            return tr("Row %1 has no label.").arg(row + 1);
        if (labels.contains(label))
            return tr("Row %1: the label \"%2\" is there twice.").arg(row + 1).arg(label);
        labels.insert(label);
        // Space, Enter and the arrows already code and move on the tracks.
        if (key.size() > 1 || (!key.isEmpty() && !key.front().isLetterOrNumber()))
            return tr("Row %1: a key is one letter or digit, not \"%2\".").arg(row + 1).arg(key);
        if (!key.isEmpty() && keys.contains(key.toLower()))
            return tr("Row %1: the key \"%2\" is already taken.").arg(row + 1).arg(key);
        if (!key.isEmpty())
            keys.insert(key.toLower());
        if (!colour.isEmpty() && !isColour(colour))
            return tr("Row %1: the colour \"%2\" is not #rrggbb.").arg(row + 1).arg(colour);
    }
    return {};
}

void VocabularyEditor::check()
{
    const QString why = problem();
    m_problem->setText(why);
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(why.isEmpty());
}

}  // namespace aubs
