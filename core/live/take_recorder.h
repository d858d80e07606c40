#pragma once
// Record / Stop over a receiver: every subject that sends samples while recording gets its own
// take folder in the app's layout (take_writer.h) inside the take's folder, named after the
// subject. A subject whose files cannot be written any more (a full disk) stops with a message;
// the rows written so far stay, and the other subjects go on.

#include "core/live/take_writer.h"

#include <QObject>
#include <map>
#include <memory>

namespace aubs::live {

class TakeRecorder : public QObject {
    Q_OBJECT
public:
    explicit TakeRecorder(Receiver *receiver, QObject *parent = nullptr);
    ~TakeRecorder() override;

    // Starts a take in dir (created; refused with FileError when it exists and is not empty).
    void start(const QString &dir, const QString &slate = QStringLiteral("aubs"), int take = 1);
    // Finishes every subject's take; the messages of those that could not be finished.
    QStringList stop();
    bool isRecording() const { return m_recording; }
    const QString &dir() const { return m_dir; }

    // The folders written, one per subject, and their rows.
    QStringList subjectDirs() const;
    qint64 rows() const;

signals:
    void message(const QString &text);

private:
    void onSample(int subject, const Sample &sample);

    Receiver *m_receiver;
    QString m_dir, m_slate;
    int m_take = 1;
    bool m_recording = false;
    std::map<int, std::unique_ptr<TakeWriter>> m_writers;  // by receiver subject index
    std::map<int, bool> m_stopped;                          // subjects stopped by a write error
};

}  // namespace aubs::live
