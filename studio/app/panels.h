#pragma once
// The studio's dockable panels, listed once (panels.cpp). A panel is any QWidget constructed as
// Panel(aubs::Session &session, QWidget *parent); it observes and edits the session only (see
// widgets/session/session.h). Adding a panel is one line in panels.cpp.

#include <QString>
#include <functional>
#include <vector>

class QWidget;

namespace aubs {
class Session;
}

namespace aubs::studio {

struct PanelSpec {
    const char *id;     // object name of the dock: saved layouts refer to it, never change it
    const char *title;  // untranslated (QT_TRANSLATE_NOOP in context "aubs::studio::Panels")
    Qt::DockWidgetArea area;
    const char *tabifyWith;  // id of a panel to share a tab group with, or nullptr
    std::function<QWidget *(Session &, QWidget *)> create;
};

template <class Panel>
PanelSpec panel(const char *id, const char *title, Qt::DockWidgetArea area, const char *tabifyWith = nullptr)
{
    return {id, title, area, tabifyWith, [](Session &s, QWidget *parent) -> QWidget * { return new Panel(s, parent); }};
}

// A panel taller than a dock leaves room for (a form, a table and a plot), in a scroll area: the
// window's smallest height stays what the other panels need.
QWidget *inScrollArea(QWidget *panel, QWidget *parent);
template <class Panel>
PanelSpec scrollingPanel(const char *id, const char *title, Qt::DockWidgetArea area, const char *tabifyWith = nullptr)
{
    return {id, title, area, tabifyWith,
            [](Session &s, QWidget *parent) -> QWidget * { return inScrollArea(new Panel(s, nullptr), parent); }};
}

const std::vector<PanelSpec> &panelSpecs();
QString panelTitle(const PanelSpec &spec);  // translated

}  // namespace aubs::studio
