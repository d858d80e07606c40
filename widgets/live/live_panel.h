#pragma once
// The Live panel: listens for Live Link Face's stream (address, port), shows each phone and its
// packet counters, and records takes (Record / Stop) with an optional camera; a finished take is
// added to the session as ground truth (and its video), aligned on the host clock. Everything
// it does is core/live's: this is its view.

#include <QWidget>
#include <memory>

class QCheckBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QTimer;

namespace aubs {
class MicrophoneRecorder;
class Session;
namespace live {
class Receiver;
class TakeRecorder;
class WebcamRecorder;
}  // namespace live

class LivePanel : public QWidget {
    Q_OBJECT
public:
    explicit LivePanel(Session &session, QWidget *parent = nullptr);
    ~LivePanel() override;

private:
    void toggleListening();
    void toggleRecording();
    void startRecording();
    void stopRecording();
    void refresh();
    void say(const QString &text);

    Session &m_session;
    std::unique_ptr<live::Receiver> m_receiver;
    std::unique_ptr<live::TakeRecorder> m_recorder;
    std::unique_ptr<live::WebcamRecorder> m_webcam;
    std::unique_ptr<MicrophoneRecorder> m_microphone;
    QLineEdit *m_address, *m_takeDir, *m_camera;
    QCheckBox *m_useMicrophone;
    QSpinBox *m_port;
    QPushButton *m_listen, *m_record;
    QTableWidget *m_subjects;
    QLabel *m_refused;
    QPlainTextEdit *m_messages;
    QTimer *m_refreshTimer;
};

}  // namespace aubs
