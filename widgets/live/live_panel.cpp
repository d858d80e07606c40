#include "widgets/live/live_panel.h"

#include "core/io/file_error.h"
#include "core/io/format.h"
#include "core/live/take_project.h"
#include "core/live/host_clock.h"
#include "core/live/livelink_receiver.h"
#include "core/live/take_recorder.h"
#include "core/live/webcam_recorder.h"
#include "widgets/live/microphone_recorder.h"
#include "widgets/session/session.h"

#include <QCheckBox>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

namespace aubs {

namespace {
QString defaultTakesFolder()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation)).filePath(QStringLiteral("aubs-takes"));
}
}  // namespace

LivePanel::LivePanel(Session &session, QWidget *parent)
    : QWidget(parent), m_session(session), m_receiver(std::make_unique<live::Receiver>()),
      m_recorder(std::make_unique<live::TakeRecorder>(m_receiver.get()))
{
    m_address = new QLineEdit(QStringLiteral("0.0.0.0"), this);
    m_address->setToolTip(tr("Address to listen on: 0.0.0.0 for every IPv4 address, :: for IPv6 too, 127.0.0.1 for this machine only."));
    m_port = new QSpinBox(this);
    m_port->setRange(0, 65535);
    m_port->setValue(live::kDefaultPort);
    m_listen = new QPushButton(tr("Listen"), this);
    m_takeDir = new QLineEdit(this);
    m_takeDir->setPlaceholderText(tr("take folder (created; default: a new folder in Documents/aubs-takes)"));
    m_camera = new QLineEdit(this);
    m_camera->setPlaceholderText(tr("camera: /dev/video0, a video file as a stand-in, or empty for none"));
    m_useMicrophone = new QCheckBox(tr("microphone"), this);
    m_useMicrophone->setToolTip(tr("Record the default audio input beside the take."));
    m_record = new QPushButton(tr("Record"), this);
    m_record->setEnabled(false);
    m_subjects = new QTableWidget(0, 7, this);
    m_subjects->setHorizontalHeaderLabels({tr("Subject"), tr("From"), tr("Packets"), tr("Frames"), tr("Lost"), tr("Repeated"), tr("Out of order")});
    m_subjects->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_subjects->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_refused = new QLabel(this);
    m_refused->setWordWrap(true);
    m_messages = new QPlainTextEdit(this);
    m_messages->setReadOnly(true);
    m_messages->setMaximumBlockCount(500);

    auto *form = new QFormLayout;
    auto *where = new QHBoxLayout;
    where->addWidget(m_address, 1);
    where->addWidget(m_port);
    where->addWidget(m_listen);
    form->addRow(tr("Stream"), where);
    auto *take = new QHBoxLayout;
    take->addWidget(m_takeDir, 1);
    take->addWidget(m_record);
    form->addRow(tr("Take"), take);
    form->addRow(tr("Camera"), m_camera);
    form->addRow(tr("Audio"), m_useMicrophone);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_subjects, 2);
    layout->addWidget(m_refused);
    layout->addWidget(m_messages, 1);

    connect(m_listen, &QPushButton::clicked, this, &LivePanel::toggleListening);
    connect(m_record, &QPushButton::clicked, this, &LivePanel::toggleRecording);
    connect(m_recorder.get(), &live::TakeRecorder::message, this, &LivePanel::say);
    connect(m_receiver.get(), &live::Receiver::subjectAdded, this, [this](int s) {
        const live::Subject &subject = m_receiver->subjects()[size_t(s)];
        say(tr("phone %1 (%2) from %3").arg(subject.name, subject.deviceId, subject.from.toString()));
    });
    m_refreshTimer = new QTimer(this);
    connect(m_refreshTimer, &QTimer::timeout, this, &LivePanel::refresh);
    m_refreshTimer->start(250);
    refresh();
    // A take the studio was killed during: completed now, on the next start (docs/live.md).
    for (const QString &line : live::recoverUnfinishedTakes(defaultTakesFolder()))
        say(tr("unfinished take recovered: %1").arg(line));
}

LivePanel::~LivePanel()
{
    if (m_recorder->isRecording())
        stopRecording();
}

void LivePanel::say(const QString &text)
{
    m_messages->appendPlainText(QDateTime::currentDateTime().toString(QStringLiteral("HH:mm:ss  ")) + text);
}

void LivePanel::toggleListening()
{
    if (m_receiver->isListening()) {
        if (m_recorder->isRecording())
            stopRecording();
        m_receiver->close();
        say(tr("stopped listening"));
    } else {
        QHostAddress address;
        QString error;
        if (!address.setAddress(m_address->text().trimmed()))
            say(tr("'%1' is not an IPv4 or IPv6 address").arg(m_address->text()));
        else if (!m_receiver->listen(address, quint16(m_port->value()), &error))
            say(error);
        else
            say(tr("listening on %1 port %2").arg(address.toString()).arg(m_receiver->port()));
    }
    refresh();
}

void LivePanel::toggleRecording()
{
    if (m_recorder->isRecording())
        stopRecording();
    else
        startRecording();
    refresh();
}

void LivePanel::startRecording()
{
    QString dir = m_takeDir->text().trimmed();
    if (dir.isEmpty())
        dir = QDir(defaultTakesFolder()).filePath(QStringLiteral("take-") + QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss")));
    try {
        m_recorder->start(dir);
        if (!m_camera->text().trimmed().isEmpty()) {
            try {
                m_webcam = std::make_unique<live::WebcamRecorder>(m_camera->text().trimmed(), QDir(dir).filePath(QStringLiteral("camera")));
                m_webcam->start();
            } catch (const FileError &e) {
                say(tr("recording without the camera: %1").arg(e.toString()));  // each device is optional
            }
        }
        if (m_useMicrophone->isChecked()) {
            QString error;
            try {
                m_microphone = std::make_unique<MicrophoneRecorder>(QDir(dir).filePath(QStringLiteral("audio")));
                connect(m_microphone.get(), &MicrophoneRecorder::message, this, &LivePanel::say);
                if (!m_microphone->start(&error)) {
                    say(tr("recording without the microphone: %1").arg(error));  // each device is optional
                    m_microphone.reset();
                }
            } catch (const FileError &e) {
                say(tr("recording without the microphone: %1").arg(e.toString()));
                m_microphone.reset();
            }
        }
        say(tr("recording into %1").arg(QDir::toNativeSeparators(dir)));
    } catch (const FileError &e) {
        say(e.toString());
    }
}

void LivePanel::stopRecording()
{
    for (const QString &problem : m_recorder->stop())
        say(problem);
    QString video, stamps;
    if (m_webcam) {
        if (const QString m = m_webcam->stop(); !m.isEmpty())
            say(m);
        if (m_webcam->frames() > 0) {
            video = m_webcam->videoPath();
            stamps = m_webcam->timestampsPath();
        }
        m_webcam.reset();
    }
    if (m_microphone) {
        m_microphone->stop();
        say(tr("audio: %1 s in %2").arg(double(m_microphone->frames()) / m_microphone->format().sampleRate(), 0, 'f', 1)
                .arg(QDir::toNativeSeparators(m_microphone->wavPath())));
        m_microphone.reset();
    }
    if (m_recorder->subjectDirs().isEmpty()) {
        say(tr("take stopped: no sample arrived"));
        return;
    }
    try {
        QString path;
        const Project take = live::writeTakeProject(m_recorder->dir(), m_recorder->subjectDirs(), video, stamps, &path);
        for (const RecordingTrack &t : take.recording.tracks) {
            QString why;
            if (m_session.addTrack(t, &why) < 0)
                say(why);
        }
        say(tr("take added to the session, its project saved as %1").arg(QDir::toNativeSeparators(path)));
    } catch (const FileError &e) {
        say(e.toString());
    }
}

void LivePanel::refresh()
{
    const bool listening = m_receiver->isListening();
    m_listen->setText(listening ? tr("Stop listening") : tr("Listen"));
    m_address->setEnabled(!listening);
    m_port->setEnabled(!listening);
    m_record->setEnabled(listening);
    m_record->setText(m_recorder->isRecording() ? tr("Stop (%1 rows)").arg(m_recorder->rows()) : tr("Record"));
    const auto &subjects = m_receiver->subjects();
    m_subjects->setRowCount(int(subjects.size()));
    const qint64 now = live::hostClockNs();
    for (size_t i = 0; i < subjects.size(); ++i) {
        const live::Subject &s = subjects[i];
        const bool silent = double(now - s.lastArrivalNs) / 1e9 > 2.0;
        const QStringList cells{silent ? tr("%1 (silent)").arg(s.name) : s.name, s.from.toString(), QString::number(s.packets),
                                QString::number(s.sequence.unique()), QString::number(s.sequence.lost()),
                                QString::number(s.sequence.repeats()), QString::number(s.sequence.reordered())};
        for (int c = 0; c < cells.size(); ++c) {
            auto *item = m_subjects->item(int(i), c);
            if (!item)
                m_subjects->setItem(int(i), c, item = new QTableWidgetItem);
            item->setText(cells[c]);
        }
    }
    m_refused->setText(m_receiver->refused() == 0 ? tr("%1 datagrams, none refused").arg(m_receiver->datagrams())
                                                  : tr("%1 datagrams, %2 refused; last: %3")
                                                        .arg(m_receiver->datagrams())
                                                        .arg(m_receiver->refused())
                                                        .arg(m_receiver->lastRefusal()));
}

}  // namespace aubs
