#pragma once
// Filters the dataset table by free text (anywhere in the recording key or the prediction set's
// name, case-insensitive) and by exact participant, volume and script; sorts on kSortRole.

#include <QSortFilterProxyModel>

namespace aubs {

class DatasetFilter : public QSortFilterProxyModel {
    Q_OBJECT
public:
    explicit DatasetFilter(QObject *parent = nullptr);

    void setText(const QString &text);
    // Empty: any value.
    void setParticipant(const QString &value);
    void setVolume(const QString &value);
    void setScript(const QString &value);

protected:
    bool filterAcceptsRow(int sourceRow, const QModelIndex &sourceParent) const override;

private:
    void set(QString &field, const QString &value);

    QString m_text, m_participant, m_volume, m_script;
};

}  // namespace aubs
