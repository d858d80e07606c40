#pragma once
// What the curves' A/B cursors read out (PlotJuggler's most asked-for feature, its issue #806):
// the two times and Δt, every shown curve's value at A, at B and their difference, and the
// metrics of the span between them: RMSE, R² and MAE pooled over the span and per shown shape,
// for every prediction against the ground truth. The metrics come from the metrics panel's own
// path (evaluationInput + evaluateRecording in widgets/metrics, core/metrics underneath) with
// the span as the one window (A up to B, B excluded, as annotation windows), in time mode (on the clock, offsets applied), so a span's numbers
// are the panel's numbers for that span, never a second computation.

#include <QCoreApplication>
#include <QString>
#include <QStringList>

namespace aubs {

class Session;

struct SpanReadout {
    Q_DECLARE_TR_FUNCTIONS(aubs::SpanReadout)
public:
    // Rich text (an HTML table) for the cursors at a and b (either order) over channels.
    static QString html(const Session &session, double a, double b, const QStringList &channels);
};

}  // namespace aubs
