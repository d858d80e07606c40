#include "widgets/session/session.h"

#include <QCoreApplication>
#include <QUndoCommand>
#include <algorithm>
#include <cmath>

namespace aubs {

namespace {

// One edit as a pair of closures. The first redo() is skipped when the edit was already applied:
// an EditGroup applies its edits at once (later edits must see the effect of earlier ones) and
// pushes them as one command whose first redo() does nothing.
class EditCommand : public QUndoCommand {
public:
    EditCommand(const QString &text, std::function<void()> apply, std::function<void()> revert,
                bool alreadyApplied)
        : QUndoCommand(text), m_apply(std::move(apply)), m_revert(std::move(revert)),
          m_skipRedo(alreadyApplied)
    {
    }
    void redo() override
    {
        if (m_skipRedo)
            m_skipRedo = false;
        else
            m_apply();
    }
    void undo() override { m_revert(); }

private:
    std::function<void()> m_apply;
    std::function<void()> m_revert;
    bool m_skipRedo;
};

// An offset edit that merges with the previous one of the same track while a drag goes on.
class OffsetCommand : public QUndoCommand {
public:
    static constexpr int kId = 0x0ff5e7;
    OffsetCommand(std::function<void(int, double)> set, int index, double from, double to,
                  bool mergeable)
        : QUndoCommand(QCoreApplication::translate("aubs::Session", "Change offset")),
          m_set(std::move(set)), m_index(index), m_from(from), m_to(to), m_mergeable(mergeable)
    {
    }
    int id() const override { return kId; }
    bool mergeWith(const QUndoCommand *other) override
    {
        const auto *o = static_cast<const OffsetCommand *>(other);
        if (!o->m_mergeable || o->m_index != m_index)
            return false;
        m_to = o->m_to;
        return true;
    }
    void redo() override { m_set(m_index, m_to); }
    void undo() override { m_set(m_index, m_from); }

private:
    std::function<void(int, double)> m_set;
    int m_index;
    double m_from;
    double m_to;
    bool m_mergeable;
};

bool fail(QString *whyNot, const QString &message)
{
    if (whyNot)
        *whyNot = message;
    return false;
}

}  // namespace

// The open EditGroup's commands, applied already, pushed as one macro on commit.
class Session::Group {
public:
    QString text;
    std::vector<std::unique_ptr<QUndoCommand>> commands;
    int depth = 0;
    bool abandoned = false;
};

Session::Session(QObject *parent) : QObject(parent) {}

Session::~Session() = default;

void Session::setProjectPath(const QString &path)
{
    if (path == m_projectPath)
        return;
    m_projectPath = path;
    emit projectPathChanged(path);
}

void Session::replaceProject(Project project, const QString &projectPath)
{
    m_clock.pause();
    m_undo.clear();
    m_project = std::move(project);
    m_selectedTrack = m_project.recording.tracks.empty() ? -1 : 0;
    m_shownChannels.clear();
    updateClockRange();
    setProjectPath(projectPath);
    emit recordingReplaced();
    emit selectedTrackChanged(m_selectedTrack);
    emit shownChannelsChanged(m_shownChannels);
}

void Session::clear()
{
    replaceProject(Project{}, QString());
}

void Session::push(QUndoCommand *command)
{
    if (m_group) {
        m_group->commands.emplace_back(command);
        return;
    }
    m_undo.push(command);
}

void Session::pushEdit(const QString &undoText, std::function<void()> apply, std::function<void()> revert)
{
    if (m_group)
        apply();  // a group applies now; its children are not redone when the group is pushed
    push(new EditCommand(undoText, std::move(apply), std::move(revert), false));
}

bool Session::checkIndex(int index, QString *whyNot) const
{
    if (index >= 0 && index < trackCount())
        return true;
    return fail(whyNot, tr("There is no track %1 (the recording has %2).").arg(index + 1).arg(trackCount()));
}

void Session::updateClockRange()
{
    m_clock.setRange(m_project.recording.startTime(), m_project.recording.endTime());
}

void Session::insertTrackAt(int index, RecordingTrack track)
{
    auto &tracks = m_project.recording.tracks;
    tracks.insert(tracks.begin() + index, std::move(track));
    auto &extra = m_project.unknownTrackKeys;
    if (int(extra.size()) >= index)
        extra.insert(extra.begin() + index, QJsonObject());
    if (m_selectedTrack >= index)
        ++m_selectedTrack;
    else if (m_selectedTrack < 0)
        m_selectedTrack = index;
    updateClockRange();
    emit tracksChanged();
    emit selectedTrackChanged(m_selectedTrack);
}

RecordingTrack Session::takeTrackAt(int index)
{
    auto &tracks = m_project.recording.tracks;
    RecordingTrack taken = std::move(tracks[size_t(index)]);
    tracks.erase(tracks.begin() + index);
    auto &extra = m_project.unknownTrackKeys;
    if (int(extra.size()) > index)
        extra.erase(extra.begin() + index);
    if (m_selectedTrack > index || m_selectedTrack >= trackCount())
        --m_selectedTrack;
    updateClockRange();
    emit tracksChanged();
    emit selectedTrackChanged(m_selectedTrack);
    return taken;
}

void Session::setTrackAt(int index, RecordingTrack track)
{
    m_project.recording.tracks[size_t(index)] = std::move(track);
    updateClockRange();
    emit trackChanged(index);
}

void Session::pushTrackChange(int index, RecordingTrack after, const QString &undoText)
{
    RecordingTrack before = track(index);
    pushEdit(undoText, [this, index, after] { setTrackAt(index, after); },
             [this, index, before] { setTrackAt(index, before); });
}

void Session::applyOffset(int index, double seconds)
{
    m_project.recording.tracks[size_t(index)].offsetSeconds = seconds;
    updateClockRange();
    emit trackOffsetChanged(index);
}

int Session::addTrack(RecordingTrack track, QString *whyNot)
{
    if (!track.track && !track.video) {
        fail(whyNot, tr("The track \"%1\" has neither data nor a video.").arg(track.name));
        return -1;
    }
    const int index = trackCount();
    pushEdit(tr("Add track \"%1\"").arg(track.name),
             [this, index, track] { insertTrackAt(index, track); },
             [this, index] { takeTrackAt(index); });
    return index;
}

bool Session::removeTrack(int index, QString *whyNot)
{
    if (!checkIndex(index, whyNot))
        return false;
    const RecordingTrack kept = track(index);
    pushEdit(tr("Remove track \"%1\"").arg(kept.name),
             [this, index] { takeTrackAt(index); },
             [this, index, kept] { insertTrackAt(index, kept); });
    return true;
}

bool Session::setTrackOffset(int index, double seconds, QString *whyNot, Merge merge)
{
    if (!checkIndex(index, whyNot))
        return false;
    if (!std::isfinite(seconds))
        return fail(whyNot, tr("An offset must be a finite number of seconds."));
    const double from = track(index).offsetSeconds;
    if (from == seconds)
        return true;
    auto set = [this](int i, double s) { applyOffset(i, s); };
    if (m_group)
        applyOffset(index, seconds);
    push(new OffsetCommand(set, index, from, seconds, merge == Merge::WithPrevious));
    return true;
}

bool Session::renameTrack(int index, const QString &name, QString *whyNot)
{
    if (!checkIndex(index, whyNot))
        return false;
    const QString trimmed = name.trimmed();
    if (trimmed.isEmpty())
        return fail(whyNot, tr("A track name cannot be empty."));
    RecordingTrack after = track(index);
    after.name = trimmed;
    pushTrackChange(index, std::move(after), tr("Rename track to \"%1\"").arg(trimmed));
    return true;
}

bool Session::setTrackRole(int index, TrackRole role, QString *whyNot)
{
    if (!checkIndex(index, whyNot))
        return false;
    RecordingTrack before = track(index);
    if ((role == TrackRole::Video) != bool(before.video))
        return fail(whyNot, tr("Only a video can have the video role."));
    RecordingTrack after = before;
    after.role = role;
    pushTrackChange(index, std::move(after), tr("Change role of \"%1\"").arg(before.name));
    return true;
}

bool Session::setTrackRate(int index, double hz, QString *whyNot)
{
    if (!checkIndex(index, whyNot))
        return false;
    const RecordingTrack before = track(index);
    if (!before.track || before.track->isEmpty())
        return fail(whyNot, tr("\"%1\" has no samples to re-time.").arg(before.name));
    if (!(hz > 0.0 && hz <= 1000.0))
        return fail(whyNot, tr("A rate must be between 0 and 1000 Hz (got %1).").arg(hz));
    RecordingTrack after = before;
    after.track = std::make_shared<const Track>(retimed(*before.track, hz));
    pushTrackChange(index, std::move(after), tr("Set rate of \"%1\" to %2 Hz").arg(before.name).arg(hz));
    return true;
}

bool Session::replaceTrackData(int index, RecordingTrack source, QString *whyNot)
{
    if (!checkIndex(index, whyNot))
        return false;
    if (!source.track && !source.video)
        return fail(whyNot, tr("The replacement has neither data nor a video."));
    const RecordingTrack before = track(index);
    RecordingTrack after = before;
    after.track = source.track;
    after.video = source.video;
    pushTrackChange(index, std::move(after), tr("Replace data of \"%1\"").arg(before.name));
    return true;
}

void Session::setAnnotations(const QJsonObject &annotations, const QString &undoText)
{
    const QJsonObject before = m_project.annotations;
    auto set = [this](const QJsonObject &a) {
        m_project.annotations = a;
        emit annotationsChanged();
    };
    pushEdit(undoText, [set, annotations] { set(annotations); }, [set, before] { set(before); });
}

Session::EditGroup::EditGroup(Session &session, const QString &undoText) : m_session(session)
{
    if (!session.m_group) {
        session.m_group = std::make_unique<Group>();
        session.m_group->text = undoText;
    }
    ++session.m_group->depth;
}

void Session::EditGroup::commit()
{
    m_committed = true;
}

Session::EditGroup::~EditGroup()
{
    Group &g = *m_session.m_group;
    auto revertAll = [&g] {
        for (auto it = g.commands.rbegin(); it != g.commands.rend(); ++it)
            (*it)->undo();
        g.commands.clear();
    };
    // An abandoned inner group abandons the outer one too: a partly applied composite edit is
    // what all-or-nothing forbids.
    if (!m_committed)
        g.abandoned = true;
    if (g.abandoned)
        revertAll();
    if (--g.depth > 0)
        return;
    std::unique_ptr<Group> done = std::move(m_session.m_group);
    if (done->commands.empty())
        return;
    // One step on the stack; its children were applied already, so its first redo() is skipped.
    auto children = std::make_shared<std::vector<std::unique_ptr<QUndoCommand>>>(std::move(done->commands));
    m_session.m_undo.push(new EditCommand(
        done->text,
        [children] { for (auto &c : *children) c->redo(); },
        [children] { for (auto it = children->rbegin(); it != children->rend(); ++it) (*it)->undo(); },
        true));
}

QJsonObject Session::viewSettings(const QString &panelKey) const
{
    return m_project.view.value(panelKey).toObject();
}

void Session::setViewSettings(const QString &panelKey, const QJsonObject &settings)
{
    m_project.view.insert(panelKey, settings);
    emit viewSettingsChanged(panelKey);
}

void Session::setSelectedTrack(int index)
{
    const int i = (index >= 0 && index < trackCount()) ? index : -1;
    if (i == m_selectedTrack)
        return;
    m_selectedTrack = i;
    emit selectedTrackChanged(i);
}

void Session::setShownChannels(const QStringList &channels)
{
    if (channels == m_shownChannels)
        return;
    m_shownChannels = channels;
    emit shownChannelsChanged(channels);
}

double Session::frameRate() const
{
    auto rateOf = [](const RecordingTrack &t) {
        if (t.track && t.track->nominalRate() > 0)
            return t.track->nominalRate();
        if (t.video && t.video->fps > 0)
            return t.video->fps;
        return 0.0;
    };
    if (m_selectedTrack >= 0) {
        if (const double r = rateOf(track(m_selectedTrack)); r > 0)
            return r;
    }
    for (const auto &t : m_project.recording.tracks)
        if (const double r = rateOf(t); r > 0)
            return r;
    return kFallbackFrameRateHz;
}

qint64 Session::frameAt(double clockTime) const
{
    double start = 0.0;
    if (m_selectedTrack >= 0)
        start = track(m_selectedTrack).startOnClock();
    // A small epsilon so that a time computed as frame / rate maps back to that frame.
    return qint64(std::floor((clockTime - start) * frameRate() + 1e-6));
}

void Session::stepFrames(int frames)
{
    const double rate = frameRate();
    double start = 0.0;
    if (m_selectedTrack >= 0)
        start = track(m_selectedTrack).startOnClock();
    // Snap to the reference track's frame grid, then step: repeated steps never drift.
    const qint64 frame = frameAt(m_clock.time()) + frames;
    m_clock.setTime(start + double(frame) / rate);
}

void Session::stepSeconds(double seconds)
{
    m_clock.setTime(m_clock.time() + seconds);
}

}  // namespace aubs
