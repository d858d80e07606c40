#pragma once
// The lag panel: lines a blend-shape track (ARKit) up with an action-unit track (OpenFace) in
// time. It overlays one channel of each on the clock (AU intensities / 5, as in the paper), each
// shifted by its track's offset, plots the correlation against lag of the last estimate with its
// peak marked, and changes the blend-shape track's offset by an estimate (core/align, any
// method), by a frame or a millisecond from the keyboard ([ ], Shift+[ Shift+]), by dragging its
// curve in the overlay, or by typing seconds. Every change goes through
// Session::setTrackOffset, so it is undoable, saved with the project and shown everywhere.

#include "core/align/lag_estimator.h"

#include <QWidget>
#include <optional>

class QComboBox;
class QCPGraph;
class QCPItemStraightLine;
class QCPItemText;
class QCustomPlot;
class QDoubleSpinBox;
class QLabel;
class QMouseEvent;

namespace aubs {

class Session;

class LagPanel : public QWidget {
    Q_OBJECT
public:
    explicit LagPanel(Session &session, QWidget *parent = nullptr);
    ~LagPanel() override;

    // The controls and actions, for scripts and tests; each action returns false and shows why
    // in the panel when it cannot run.
    QComboBox *auTrackBox() const { return m_auTrack; }
    QComboBox *blendShapeTrackBox() const { return m_bsTrack; }
    QComboBox *channelPairBox() const { return m_pair; }
    QComboBox *methodBox() const { return m_method; }
    QDoubleSpinBox *offsetBox() const { return m_offset; }
    QCustomPlot *overlayPlot() const { return m_overlay; }
    QCustomPlot *lagPlot() const { return m_lagPlot; }
    QString message() const;

    bool estimate();
    bool apply();  // the last estimate's offset onto the blend-shape track
    bool nudge(double seconds);
    bool nudgeFrames(int frames);  // frames of the blend-shape track's rate
    const std::optional<align::LagEstimate> &lastEstimate() const { return m_estimate; }

    // Track indices in the session of the current choices, -1 when none.
    int auTrackIndex() const;
    int blendShapeTrackIndex() const;

private:
    // The choices of tracks, channel pair and method, in the project's view settings ("lag").
    void restoreViewSettings();
    void saveViewSettings();
    void rebuildTrackChoices();
    void rebuildPairChoices();
    void refreshOverlay();
    void refreshOffsetBox();
    void refreshLagPlot();
    void clearEstimate();
    bool setBlendShapeOffset(double seconds, bool mergeWithPrevious);
    void showMessage(const QString &text, bool error);
    void onOverlayPress(QMouseEvent *event);
    void onOverlayMove(QMouseEvent *event);
    void onOverlayRelease(QMouseEvent *event);

    Session &m_session;
    QComboBox *m_auTrack;
    QComboBox *m_bsTrack;
    QComboBox *m_pair;
    QComboBox *m_method;
    QDoubleSpinBox *m_offset;
    QLabel *m_result;
    QLabel *m_message;
    QCustomPlot *m_overlay;
    QCPGraph *m_auGraph = nullptr;
    QCPGraph *m_bsGraph = nullptr;
    QCPItemStraightLine *m_cursor = nullptr;
    QCustomPlot *m_lagPlot;
    QCPGraph *m_curveGraph = nullptr;
    QCPGraph *m_peakGraph = nullptr;
    QCPItemStraightLine *m_peakLine = nullptr;
    QCPItemText *m_peakLabel = nullptr;
    std::optional<align::LagEstimate> m_estimate;

    // A drag of the blend-shape curve in progress: where it started and the offset then.
    bool m_dragging = false;
    bool m_dragMoved = false;
    double m_dragStartX = 0.0;
    double m_dragStartOffset = 0.0;
};

}  // namespace aubs
