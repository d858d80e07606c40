#include "widgets/audio/audio_panel.h"

#include "core/audio/audio_decoder.h"
#include "core/io/file_error.h"
#include "widgets/audio/audio_player.h"
#include "widgets/audio/waveform_view.h"
#include "widgets/session/session.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QJsonArray>
#include <QLabel>
#include <QSlider>
#include <QtConcurrent>

namespace aubs {

AudioPanel::AudioPanel(Session &session, QWidget *parent)
    : QWidget(parent), m_session(session), m_view(new WaveformView(this)), m_mute(new QCheckBox(tr("Mute"), this)),
      m_volume(new QSlider(Qt::Horizontal, this)), m_status(new QLabel(this)),
      m_player(std::make_unique<AudioPlayer>(*session.clock()))
{
    m_volume->setRange(0, 100);
    m_volume->setValue(100);
    m_volume->setMaximumWidth(140);
    m_volume->setToolTip(tr("Volume"));
    // One row, controls beside the waveform: the dock under the curves stays one lane high.
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_mute);
    layout->addWidget(m_volume);
    layout->addWidget(m_view, 1);
    m_status->hide();  // its text is drawn in the view (and kept here for tests and tooltips)

    connect(m_mute, &QCheckBox::toggled, this, [this](bool on) {
        m_player->setMuted(on);
        m_view->setMuted(on);
    });
    connect(m_volume, &QSlider::valueChanged, this, [this](int v) { m_player->setVolume(v / 100.0); });
    connect(m_player.get(), &AudioPlayer::stateChanged, this, &AudioPanel::updateStatus);
    connect(m_view, &WaveformView::seekRequested, session.clock(), &Clock::setTime);
    connect(session.clock(), &Clock::timeChanged, m_view, &WaveformView::setCursorTime);
    connect(session.clock(), &Clock::rangeChanged, this, &AudioPanel::followCurves);
    connect(&session, &Session::viewSettingsChanged, this, [this](const QString &key) {
        if (key == QLatin1String("curves"))
            followCurves();
    });
    connect(&session, &Session::tracksChanged, this, &AudioPanel::chooseTrack);
    connect(&session, &Session::recordingReplaced, this, &AudioPanel::chooseTrack);
    connect(&session, &Session::selectedTrackChanged, this, &AudioPanel::chooseTrack);
    connect(&session, &Session::trackOffsetChanged, this, [this](int index) {
        if (index != m_track)
            return;
        m_view->setClockOffset(clockOffset());
        m_player->setClockOffset(clockOffset());
    });
    connect(&m_watcher, &QFutureWatcher<Built>::finished, this, [this] {
        const Built built = m_watcher.result();
        m_error = built.error;
        if (built.cache) {
            m_view->setCache(built.cache, clockOffset());
            if (built.cache->truncated())
                m_error = tr("the waveform shows the first %1 hours").arg(audio::PeakCache::kMaxSeconds / 3600.0);
        }
        updateStatus();
    });
    chooseTrack();
    followCurves();
    m_view->setCursorTime(session.clock()->time());
}

AudioPanel::~AudioPanel()
{
    cancelBuild();
}

bool AudioPanel::isReady() const
{
    return m_view->cache() != nullptr;
}

double AudioPanel::clockOffset() const
{
    return m_track >= 0 ? m_session.track(m_track).offsetSeconds + m_streamOffset : 0.0;
}

void AudioPanel::cancelBuild()
{
    if (m_cancel)
        *m_cancel = true;
    m_watcher.waitForFinished();
}

void AudioPanel::chooseTrack()
{
    int track = -1;
    const int selected = m_session.selectedTrack();
    if (selected >= 0 && m_session.track(selected).video)
        track = selected;
    for (int i = 0; track < 0 && i < m_session.trackCount(); ++i)
        if (m_session.track(i).video)
            track = i;
    const QString path = track >= 0 ? m_session.track(track).video->path : QString();
    m_track = track;
    if (path == m_path && !path.isEmpty()) {
        m_view->setClockOffset(clockOffset());
        return;
    }
    cancelBuild();
    m_path = path;
    m_error.clear();
    m_view->setCache(nullptr, 0.0);
    m_player->close();
    if (path.isEmpty()) {
        m_error = tr("no video with audio in the recording");
        updateStatus();
        return;
    }
    try {
        const audio::AudioProbe probe = audio::probeAudio(path);
        if (probe.streams.empty())
            throw FileError(path, tr("has no audio stream"));
        const audio::AudioStreamInfo &s = probe.streams[size_t(std::max(0, probe.bestStream))];
        m_stream = s.index;
        m_streamOffset = s.offsetToVideo;
        m_player->open(path, m_stream, clockOffset());
    } catch (const FileError &e) {
        m_error = e.toString();
        m_view->setMessage(tr("Silent: %1").arg(m_error));
        updateStatus();
        return;
    }
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    m_view->setMessage(tr("Reading the audio ..."));
    m_watcher.setFuture(QtConcurrent::run([path, stream = m_stream, cancel = m_cancel]() -> Built {
        Built built;
        try {
            audio::AudioDecoder decoder(path, stream);
            auto cache = std::make_shared<audio::PeakCache>();
            cache->build(decoder, [&](double) { return !*cancel; });
            built.cache = std::move(cache);
        } catch (const FileError &e) {
            built.error = e.toString();
        } catch (const audio::Cancelled &) {
        }
        return built;
    }));
    updateStatus();
}

void AudioPanel::followCurves()
{
    const QJsonArray x = m_session.viewSettings(QStringLiteral("curves")).value(QLatin1String("time_range")).toArray();
    if (x.size() == 2 && x[1].toDouble() > x[0].toDouble())
        m_view->setTimeRange(x[0].toDouble(), x[1].toDouble());
    else if (m_session.clock()->rangeEnd() > m_session.clock()->rangeStart())
        m_view->setTimeRange(m_session.clock()->rangeStart(), m_session.clock()->rangeEnd());
}

void AudioPanel::updateStatus()
{
    QString text;
    if (!m_error.isEmpty())
        text = tr("Silent: %1").arg(m_error);
    else if (m_track >= 0 && !isReady())
        text = tr("reading the audio ...");
    else if (const QString why = m_player->silenceReason(); !why.isEmpty())
        text = why;
    else if (const audio::PeakCache *c = m_view->cache())
        text = tr("%1 Hz, %2 s, starts %3 ms after the video").arg(c->sampleRate())
                   .arg(double(c->sampleCount()) / c->sampleRate(), 0, 'f', 2).arg(m_streamOffset * 1000.0, 0, 'f', 1);
    m_status->setText(text);
    m_view->setMessage(text);
    m_view->setToolTip(text);
}

}  // namespace aubs
