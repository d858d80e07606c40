#include "widgets/annotation/annotation_tracks_view.h"

#include "widgets/timeline/clock_axis.h"
#include "widgets/annotation/session_annotations.h"
#include "widgets/session/session.h"
#include "widgets/timeline/timeline_view.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace aubs {

using namespace annotation;

namespace {

constexpr int kGutter = ClockAxis::kGutter;  // the timeline's, so the two line up
constexpr int kMargin = ClockAxis::kMargin;
constexpr int kRow = 24;
constexpr int kEdge = 4;      // pixels within which a press grabs an annotation's edge

}  // namespace

AnnotationTracksView::AnnotationTracksView(SessionAnnotations &annotations, QWidget *parent)
    : QWidget(parent), m_annotations(annotations)
{
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    Session &s = m_annotations.session();
    auto refresh = [this] { update(); };
    connect(s.clock(), &Clock::timeChanged, this, refresh);
    connect(s.clock(), &Clock::rangeChanged, this, refresh);
    connect(&s, &Session::trackOffsetChanged, this, refresh);
    AnnotationDocument &doc = m_annotations.document();
    connect(&doc, &AnnotationDocument::tierChanged, this, refresh);
    connect(&doc, &AnnotationDocument::vocabulariesChanged, this, refresh);
    auto structure = [this] {
        const int n = int(m_annotations.set().tiers.size());
        if (m_currentTier >= n || (m_currentTier < 0 && n > 0))
            setCurrentTier(n - 1);
        if (m_selectedTier >= n)
            select(-1, 0);
        m_open.reset();
        setMinimumHeight(std::max(2, n) * kRow + 4);  // every tier shown; the panel scrolls
        updateGeometry();
        update();
    };
    connect(&doc, &AnnotationDocument::tiersChanged, this, structure);
    connect(&m_annotations, &SessionAnnotations::reloaded, this, structure);
    structure();
}

QSize AnnotationTracksView::sizeHint() const
{
    return {900, std::max(2, int(m_annotations.set().tiers.size())) * kRow + 4};
}

QSize AnnotationTracksView::minimumSizeHint() const
{
    return {400, kRow * 2};
}

void AnnotationTracksView::setTimeline(TimelineView *timeline)
{
    m_timeline = timeline;
    update();
}

const Tier *AnnotationTracksView::tier(int index) const
{
    const auto &tiers = m_annotations.set().tiers;
    return index >= 0 && index < tiers.size() ? &tiers[index] : nullptr;
}

void AnnotationTracksView::setCurrentTier(int index)
{
    if (index == m_currentTier)
        return;
    m_currentTier = index;
    emit currentTierChanged(index);
    update();
}

QString AnnotationTracksView::labelForNew() const
{
    if (!m_currentLabel.isEmpty())
        return m_currentLabel;
    const Tier *t = tier(m_currentTier);
    const ControlledVocabulary *cv = t ? m_annotations.set().vocabularyOf(*t) : nullptr;
    return cv && !cv->entries.isEmpty() ? cv->entries.first().label : QString();
}

void AnnotationTracksView::select(int tierIndex, AnnotationId id)
{
    m_selectedTier = tierIndex;
    m_selected = id;
    if (tierIndex >= 0)
        setCurrentTier(tierIndex);
    emit selectionChanged(tierIndex, id);
    update();
}

double AnnotationTracksView::xOf(double seconds) const
{
    if (m_timeline)
        return mapFromGlobal(m_timeline->mapToGlobal(QPointF(m_timeline->xOf(seconds), 0))).x();
    return ClockAxis::of(*m_annotations.session().clock(), width()).xOf(seconds);
}

double AnnotationTracksView::timeAtX(double x) const
{
    if (m_timeline)
        return m_timeline->timeAtX(m_timeline->mapFromGlobal(mapToGlobal(QPointF(x, 0))).x());
    return ClockAxis::of(*m_annotations.session().clock(), width()).timeAtX(x);
}

QRect AnnotationTracksView::rowRect(int tierIndex) const
{
    return {0, 2 + tierIndex * kRow, width(), kRow - 2};
}

int AnnotationTracksView::tierAt(QPoint p) const
{
    const int i = (p.y() - 2) / kRow;
    return p.y() >= 2 && tier(i) ? i : -1;
}

QColor AnnotationTracksView::colourFor(const AnnotationSet &set, const Tier &t, const QString &label)
{
    if (const ControlledVocabulary *cv = set.vocabularyOf(t))
        if (const VocabularyEntry *e = cv->entryByLabel(label); e && QColor::isValidColorName(e->colour))
            return QColor::fromString(e->colour);
    // A stable colour per label (qHash is seeded per process, so not that).
    uint h = 2166136261u;
    for (QChar c : label)
        h = (h ^ c.unicode()) * 16777619u;
    return QColor::fromHsv(int(h % 360), 140, 215);
}

void AnnotationTracksView::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    const double from = timeAtX(kGutter), to = timeAtX(width());
    for (int i = 0; i < m_annotations.set().tiers.size(); ++i)
        paintTier(p, i, from, to);
    if (m_annotations.set().tiers.isEmpty()) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(rect().adjusted(kGutter, 0, 0, 0), Qt::AlignCenter,
                   tr("No annotation tiers: add one with the toolbar, or import an ELAN file."));
    }
    const double x = xOf(m_annotations.session().clock()->time());
    p.setPen(QPen(QColor(220, 30, 30), 2));
    p.drawLine(QPointF(x, 0), QPointF(x, height()));
}

void AnnotationTracksView::paintTier(QPainter &p, int index, double from, double to)
{
    const Tier &t = *tier(index);
    const QRect row = rowRect(index);
    p.fillRect(QRect(0, row.top(), kGutter - 4, row.height()),
               index == m_currentTier ? palette().highlight() : palette().alternateBase());
    p.setPen(index == m_currentTier ? palette().color(QPalette::HighlightedText) : palette().color(QPalette::Text));
    const QString kind = t.kind == TierKind::Facs ? tr("FACS") : t.kind == TierKind::Point ? tr("points") : QString();
    p.drawText(QRect(6, row.top(), kGutter - 14, row.height()), Qt::AlignVCenter | Qt::AlignLeft,
               kind.isEmpty() ? t.name : QStringLiteral("%1 (%2)").arg(t.name, kind));
    p.setClipRect(QRect(kGutter, row.top(), width() - kGutter, row.height()));
    const QFontMetrics fm = p.fontMetrics();
    for (int i : t.overlapping(from, to)) {
        Annotation a = t.annotations()[size_t(i)];
        if (m_drag != Drag::None && m_drag != Drag::Create && a.id == m_dragId) {
            a.start = m_dragFrom;
            a.end = m_dragTo;
        }
        const QColor colour = colourFor(m_annotations.set(), t, a.label);
        const bool selected = index == m_selectedTier && a.id == m_selected;
        const double x0 = xOf(a.start), x1 = xOf(a.end);
        if (t.kind == TierKind::Point) {
            p.setPen(QPen(colour.darker(130), selected ? 3 : 2));
            p.drawLine(QPointF(x0, row.top() + 2), QPointF(x0, row.bottom() - 2));
            continue;
        }
        const QRectF box(QPointF(x0, row.top() + 2), QPointF(std::max(x1, x0 + 1), row.bottom() - 1));
        p.fillRect(box, colour);
        p.setPen(QPen(selected ? palette().color(QPalette::Highlight) : colour.darker(140), selected ? 2 : 1));
        p.drawRect(box);
        QString text = a.label;
        if (!a.intensity.isNull())
            text += a.intensity;
        if (box.width() > fm.horizontalAdvance(text) + 4) {
            p.setPen(Qt::black);
            p.drawText(box.adjusted(3, 0, 0, 0), Qt::AlignVCenter | Qt::AlignLeft, text);
        }
        if (a.apex) {
            const double xa = xOf(*a.apex);
            p.drawLine(QPointF(xa, row.top() + 2), QPointF(xa, row.top() + 7));
        }
    }
    // What is being created: a drag, or an interval opened by key and still running.
    std::optional<std::pair<double, double>> pending;
    if (m_drag == Drag::Create && m_dragTier == index)
        pending = std::minmax(m_dragFrom, m_dragTo);
    if (m_open && m_open->tier == index)
        pending = std::minmax(m_open->start, m_annotations.session().clock()->time());
    if (pending) {
        const QRectF box(QPointF(xOf(pending->first), row.top() + 2), QPointF(xOf(pending->second), row.bottom() - 1));
        p.setPen(QPen(palette().color(QPalette::Highlight), 1, Qt::DashLine));
        p.fillRect(box, QColor(70, 130, 220, 60));
        p.drawRect(box);
    }
    p.setClipping(false);
    p.setPen(palette().color(QPalette::Mid));
    p.drawLine(QPoint(0, row.bottom() + 1), QPoint(width(), row.bottom() + 1));
}

std::optional<int> AnnotationTracksView::annotationAt(int tierIndex, double x, Drag *edge) const
{
    const Tier *t = tier(tierIndex);
    if (!t)
        return std::nullopt;
    const double slack = std::fabs(timeAtX(x + kEdge) - timeAtX(x));
    const double at = timeAtX(x);
    const std::vector<int> hits = t->overlapping(at - slack, at + slack);
    *edge = Drag::None;
    for (int i : hits) {
        const Annotation &a = t->annotations()[size_t(i)];
        if (std::fabs(xOf(a.end) - x) <= kEdge && t->kind != TierKind::Point)
            *edge = Drag::MoveEnd;
        else if (std::fabs(xOf(a.start) - x) <= kEdge)
            *edge = Drag::MoveStart;
        if (*edge != Drag::None || (a.start <= at && at < a.end))
            return i;
    }
    return std::nullopt;
}

void AnnotationTracksView::mousePressEvent(QMouseEvent *event)
{
    const int ti = tierAt(event->position().toPoint());
    if (event->button() != Qt::LeftButton || ti < 0)
        return QWidget::mousePressEvent(event);
    setFocus();
    setCurrentTier(ti);
    if (event->position().x() < kGutter)
        return;
    Drag edge = Drag::None;
    const auto hit = annotationAt(ti, event->position().x(), &edge);
    m_dragTier = ti;
    if (hit) {
        const Annotation &a = tier(ti)->annotations()[size_t(*hit)];
        select(ti, a.id);
        if (edge != Drag::None) {
            m_drag = edge;
            m_dragId = a.id;
            m_dragFrom = a.start;
            m_dragTo = a.end;
        }
        return;
    }
    select(-1, 0);
    m_drag = Drag::Create;
    m_dragFrom = m_dragTo = m_annotations.snap(timeAtX(event->position().x()));
}

void AnnotationTracksView::mouseMoveEvent(QMouseEvent *event)
{
    if (m_drag == Drag::None) {
        Drag edge = Drag::None;
        const int ti = tierAt(event->position().toPoint());
        annotationAt(ti, event->position().x(), &edge);
        setCursor(edge == Drag::None ? Qt::ArrowCursor : Qt::SizeHorCursor);
        return;
    }
    const double t = m_annotations.snap(timeAtX(event->position().x()));
    const bool point = tier(m_dragTier) && tier(m_dragTier)->kind == TierKind::Point;
    if (m_drag == Drag::MoveStart) {
        m_dragFrom = point ? t : std::min(t, m_dragTo);
        if (point)
            m_dragTo = t;
    } else {
        m_dragTo = m_drag == Drag::MoveEnd ? std::max(t, m_dragFrom) : t;
    }
    update();
}

void AnnotationTracksView::mouseReleaseEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton || m_drag == Drag::None)
        return QWidget::mouseReleaseEvent(event);
    const Drag drag = std::exchange(m_drag, Drag::None);
    const Tier *t = tier(m_dragTier);
    if (!t)
        return;
    if (drag == Drag::Create) {
        Annotation a;
        std::tie(a.start, a.end) = std::minmax(m_dragFrom, m_dragTo);
        if (t->kind == TierKind::Point)
            a.end = a.start = m_dragTo;
        else if (a.end <= a.start)
            return update();  // a click, not a drag: nothing to create
        a.label = labelForNew();
        AnnotationId id = 0;
        const EditResult r = m_annotations.document().addAnnotation(t->name, a, &id);
        commit(r);
        if (r)
            select(m_dragTier, id);
        return;
    }
    const Annotation *old = t->find(m_dragId);
    if (!old)
        return;
    Annotation a = *old;
    if (a.start == m_dragFrom && a.end == m_dragTo)
        return update();
    a.start = m_dragFrom;
    a.end = m_dragTo;
    if (a.apex)
        a.apex = std::clamp(*a.apex, a.start, a.end);
    commit(m_annotations.document().updateAnnotation(t->name, m_dragId, a));
}

void AnnotationTracksView::mouseDoubleClickEvent(QMouseEvent *event)
{
    const int ti = tierAt(event->position().toPoint());
    Drag edge = Drag::None;
    if (const auto hit = annotationAt(ti, event->position().x(), &edge))
        m_annotations.session().clock()->setTime(tier(ti)->annotations()[size_t(*hit)].start);
    else
        m_annotations.session().clock()->setTime(timeAtX(event->position().x()));
}

void AnnotationTracksView::commit(const EditResult &result)
{
    QString why;
    if (!m_annotations.apply(result, &why))
        emit editFailed(why);
    update();
}

void AnnotationTracksView::toggleInterval(const QString &label)
{
    const Tier *t = tier(m_currentTier);
    if (!t)
        return;
    const double now = m_annotations.snap(m_annotations.session().clock()->time());
    if (t->kind == TierKind::Point) {
        Annotation a;
        a.start = a.end = now;
        a.label = label;
        commit(m_annotations.document().addAnnotation(t->name, a));
        return;
    }
    if (!m_open || m_open->tier != m_currentTier) {
        m_open = Open{m_currentTier, label, now};
        update();
        return;
    }
    Annotation a;
    std::tie(a.start, a.end) = std::minmax(m_open->start, now);
    a.label = m_open->label;
    m_open.reset();
    // Not selected afterwards: the coder's next key press opens the next interval.
    if (a.end > a.start)
        commit(m_annotations.document().addAnnotation(t->name, a));
    update();
}

void AnnotationTracksView::applyShortcut(QChar key)
{
    const Tier *t = tier(m_currentTier);
    const ControlledVocabulary *cv = t ? m_annotations.set().vocabularyOf(*t) : nullptr;
    const VocabularyEntry *e = cv ? cv->entryByShortcut(key) : nullptr;
    if (!e)
        return;
    // An interval open with this label closes; a selection (and no open interval) is relabelled.
    if (!m_open && m_selectedTier == m_currentTier && m_selected != 0) {
        if (const Annotation *a = t->find(m_selected)) {
            Annotation relabelled = *a;
            relabelled.label = e->label;
            commit(m_annotations.document().updateAnnotation(t->name, m_selected, relabelled));
            return;
        }
    }
    if (m_open && m_open->label != e->label)
        m_open->label = e->label;  // a different key while open: relabel what is being coded
    toggleInterval(e->label);
}

void AnnotationTracksView::keyPressEvent(QKeyEvent *event)
{
    const Tier *t = tier(m_currentTier);
    switch (event->key()) {
    case Qt::Key_Up:
        return setCurrentTier(std::max(0, m_currentTier - 1));
    case Qt::Key_Down:
        return setCurrentTier(std::min(int(m_annotations.set().tiers.size()) - 1, m_currentTier + 1));
    case Qt::Key_Escape:
        m_open.reset();
        select(-1, 0);
        return;
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
        if (t && m_selectedTier == m_currentTier && m_selected != 0) {
            commit(m_annotations.document().removeAnnotation(t->name, m_selected));
            select(-1, 0);
        }
        return;
    case Qt::Key_Return:
    case Qt::Key_Enter:
        select(-1, 0);
        return toggleInterval(labelForNew());
    default:
        break;
    }
    if (!event->text().isEmpty() && event->modifiers() == Qt::NoModifier) {
        applyShortcut(event->text().at(0));
        return;
    }
    QWidget::keyPressEvent(event);
}

}  // namespace aubs
