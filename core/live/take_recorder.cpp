#include "core/live/take_recorder.h"

#include "core/io/file_error.h"

#include <QDir>

namespace aubs::live {

TakeRecorder::TakeRecorder(Receiver *receiver, QObject *parent) : QObject(parent), m_receiver(receiver)
{
    connect(receiver, &Receiver::sampleReceived, this, &TakeRecorder::onSample);
}

TakeRecorder::~TakeRecorder()
{
    if (m_recording)
        stop();
}

void TakeRecorder::start(const QString &dir, const QString &slate, int take)
{
    if (m_recording)
        stop();
    QDir d(dir);
    if (d.exists() && !d.isEmpty())
        throw FileError(dir, tr("the take folder exists and is not empty: a take is never written over another"));
    if (!QDir().mkpath(dir))
        throw FileError(dir, tr("cannot create the take folder"));
    m_dir = dir;
    m_slate = slate;
    m_take = take;
    m_writers.clear();
    m_stopped.clear();
    m_recording = true;
}

QStringList TakeRecorder::stop()
{
    QStringList problems;
    for (auto &[subject, writer] : m_writers) {
        try {
            writer->finish();
        } catch (const FileError &e) {
            problems << e.toString();
            emit message(e.toString());
        }
    }
    m_recording = false;
    return problems;
}

QStringList TakeRecorder::subjectDirs() const
{
    QStringList dirs;
    for (const auto &[subject, writer] : m_writers)
        dirs << writer->dir();
    return dirs;
}

qint64 TakeRecorder::rows() const
{
    qint64 n = 0;
    for (const auto &[subject, writer] : m_writers)
        n += writer->rows();
    return n;
}

void TakeRecorder::onSample(int subject, const Sample &sample)
{
    if (!m_recording || m_stopped[subject])
        return;
    try {
        auto it = m_writers.find(subject);
        if (it == m_writers.end()) {
            const Subject &s = m_receiver->subjects()[size_t(subject)];
            QString folder = fileNamePart(s.name.isEmpty() ? QStringLiteral("subject") : s.name);
            if (QDir(m_dir).exists(folder))
                folder += QStringLiteral("_%1").arg(subject + 1);  // two phones of one name
            TakeInfo info{m_slate, m_take, s.name, s.deviceId};
            it = m_writers.emplace(subject, std::make_unique<TakeWriter>(QDir(m_dir).filePath(folder), info)).first;
        }
        it->second->append(sample);
    } catch (const FileError &e) {
        m_stopped[subject] = true;
        emit message(tr("recording of subject %1 stopped, the rows so far are kept: %2")
                         .arg(m_receiver->subjects()[size_t(subject)].name, e.toString()));
    }
}

}  // namespace aubs::live
