#pragma once
// Session: the one shared state of the studio (PlotJuggler's single data model + time tracker,
// Kdenlive's request-style undoable edits). Every panel gets a Session& and nothing else.
//
// What it holds
//   - the project (core/project/project.h): the Recording (tracks with roles and offsets), the
//     view settings and the annotations that are saved in the .aubs file;
//   - the Clock (clock.h): the one time cursor, in seconds on the recording clock, and playback;
//   - the QUndoStack every edit goes through;
//   - selection state shared between panels (selected track, channels shown in the curves).
//
// How a panel observes (never keep a copy of the data; re-read on the signal)
//   - structure (tracks added/removed/replaced data, renamed, role): tracksChanged(), or
//     trackChanged(index) for an in-place change of one track;
//   - offsets: trackOffsetChanged(index) (cheap: shift what you draw, the samples did not change);
//   - a new project opened: recordingReplaced() only (not tracksChanged): rebuild everything;
//     the selection and the undo history were reset;
//   - time: clock()->timeChanged(seconds). Seek with clock()->setTime(t). A track's own time is
//     clock time minus its offset: trackTime(index, clockTime).
//   Track indices are positions in recording().tracks; they change on add/remove, so hold an index
//   only until the next tracksChanged()/recordingReplaced().
//
// How to make an edit undoable (all-or-nothing)
//   - Use the edit methods below. Each validates first: it either applies whole and pushes one
//     undo step, or changes nothing and returns false with a message in *whyNot.
//   - Several edits as one undo step ("Apply all lags"): open an EditGroup; if you return early or
//     an edit fails before commit(), everything applied inside the group is reverted:
//         Session::EditGroup group(session, tr("Apply lags"));
//         for (...) if (!session.setTrackOffset(i, lag[i], &why)) return showError(why);
//         group.commit();
//   - State a panel owns but that lives in the project (annotations): setAnnotations(), or for
//     anything else pushEdit(text, apply, revert) with two closures that must not throw; both
//     work inside an EditGroup.
//   - Do not push commands on undoStack() directly: they would bypass EditGroup.
//
// Selection (not undoable, not saved): selectedTrack(), shownChannels(). The curves panel shows
// exactly shownChannels(); any panel may ask for channels to be shown with setShownChannels().

#include "core/project/project.h"
#include "widgets/session/clock.h"

#include <QJsonObject>
#include <QObject>
#include <QStringList>
#include <QUndoStack>
#include <functional>
#include <memory>

namespace aubs {

class Session : public QObject {
    Q_OBJECT
public:
    explicit Session(QObject *parent = nullptr);
    ~Session() override;

    const Project &project() const { return m_project; }
    const Recording &recording() const { return m_project.recording; }
    const RecordingTrack &track(int index) const { return m_project.recording.tracks.at(size_t(index)); }
    int trackCount() const { return int(m_project.recording.tracks.size()); }
    // The .aubs file this session was loaded from or saved to (empty for an unsaved session).
    QString projectPath() const { return m_projectPath; }
    void setProjectPath(const QString &path);

    Clock *clock() { return &m_clock; }
    const Clock *clock() const { return &m_clock; }
    QUndoStack *undoStack() { return &m_undo; }
    bool isModified() const { return !m_undo.isClean(); }

    // --- Replacing everything (open a project or file, new session): not undoable ---
    // Clears the undo history and the selection, keeps the clock time when it is still in range.
    void replaceProject(Project project, const QString &projectPath);
    void clear();

    // --- Edits: undoable, all-or-nothing ---
    enum class Merge { Separate, WithPrevious };  // WithPrevious: a drag in progress
    // Returns the new index, or -1 (with *whyNot) when the track has neither data nor a video.
    int addTrack(RecordingTrack track, QString *whyNot = nullptr);
    bool removeTrack(int index, QString *whyNot = nullptr);
    // Consecutive WithPrevious offset edits of the same track become one undo step.
    bool setTrackOffset(int index, double seconds, QString *whyNot = nullptr, Merge merge = Merge::Separate);
    bool renameTrack(int index, const QString &name, QString *whyNot = nullptr);
    bool setTrackRole(int index, TrackRole role, QString *whyNot = nullptr);
    // Re-times a data track to a regular rate (sample i at start + i / hz), e.g. the paper's files
    // that carry no timestamps; hz in (0, 1000].
    bool setTrackRate(int index, double hz, QString *whyNot = nullptr);
    // Replaces the data (or video) of a track and keeps its name, role and offset: locating a
    // moved file, re-running a model.
    bool replaceTrackData(int index, RecordingTrack source, QString *whyNot = nullptr);
    void setAnnotations(const QJsonObject &annotations, const QString &undoText);
    // A panel's own undoable edit; apply runs now (or when the group commits it), revert on undo.
    void pushEdit(const QString &undoText, std::function<void()> apply, std::function<void()> revert);

    // Groups edits into one undo step; reverts them all unless commit() is called.
    class EditGroup {
    public:
        EditGroup(Session &session, const QString &undoText);
        ~EditGroup();
        void commit();
        EditGroup(const EditGroup &) = delete;
        EditGroup &operator=(const EditGroup &) = delete;

    private:
        Session &m_session;
        bool m_committed = false;
    };

    // --- View settings saved with the project (not undoable): each panel uses its own key ---
    QJsonObject viewSettings(const QString &panelKey) const;
    void setViewSettings(const QString &panelKey, const QJsonObject &settings);

    // --- Selection ---
    int selectedTrack() const { return m_selectedTrack; }  // -1 when none
    void setSelectedTrack(int index);
    const QStringList &shownChannels() const { return m_shownChannels; }
    void setShownChannels(const QStringList &channels);

    // --- Time helpers (on the selected track, else the first track with a rate) ---
    double trackTime(int index, double clockTime) const { return clockTime - track(index).offsetSeconds; }
    // The frame rate steps and frame numbers use: selected track's, else the first known, else
    // kFallbackFrameRateHz (core/model/track.h).
    double frameRate() const;
    // Frame number of the reference track at a clock time (may be negative before its start).
    qint64 frameAt(double clockTime) const;
    void stepFrames(int frames);
    void stepSeconds(double seconds);

signals:
    void tracksChanged();
    void trackChanged(int index);
    void trackOffsetChanged(int index);
    void recordingReplaced();
    void annotationsChanged();
    void projectPathChanged(const QString &path);
    void selectedTrackChanged(int index);
    void shownChannelsChanged(const QStringList &channels);
    // A panel saved its view settings (e.g. "curves" and its time_range: the waveform follows it).
    void viewSettingsChanged(const QString &panelKey);

private:
    class Group;
    friend class EditGroup;
    void push(class QUndoCommand *command);  // into the open group, or the stack
    void updateClockRange();
    bool checkIndex(int index, QString *whyNot) const;
    void insertTrackAt(int index, RecordingTrack track);
    RecordingTrack takeTrackAt(int index);
    void setTrackAt(int index, RecordingTrack track);
    void pushTrackChange(int index, RecordingTrack after, const QString &undoText);
    void applyOffset(int index, double seconds);

    Project m_project;
    QString m_projectPath;
    Clock m_clock;
    QUndoStack m_undo;
    std::unique_ptr<Group> m_group;
    int m_selectedTrack = -1;
    QStringList m_shownChannels;
};

}  // namespace aubs
