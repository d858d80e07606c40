#include "panels.h"

#include "widgets/annotation/annotation_panel.h"
#include "widgets/audio/audio_panel.h"
#include "widgets/avatar/avatar_panel.h"
#include "widgets/align/lag_panel.h"
#include "widgets/curves/channel_list.h"
#include "widgets/dataset/dataset_panel.h"
#include "widgets/infer/model_panel.h"
#include "widgets/live/live_panel.h"
#include "widgets/metrics/metrics_panel.h"
#include "widgets/curves/curves_widget.h"
#include "widgets/timeline/timeline_widget.h"
#include "widgets/train/training_panel.h"
#include "widgets/video/video_widget.h"

#include <QCoreApplication>
#include <QScrollArea>

namespace aubs::studio {

QWidget *inScrollArea(QWidget *panel, QWidget *parent)
{
    auto *area = new QScrollArea(parent);
    area->setWidgetResizable(true);
    area->setFrameShape(QFrame::NoFrame);
    area->setWidget(panel);
    return area;
}

const std::vector<PanelSpec> &panelSpecs()
{
    // One line per panel: id (never change it: saved layouts use it), title, default dock area and
    // an optional panel to share a tab group with. The order is the View menu's order.
    static const std::vector<PanelSpec> specs{
        panel<VideoWidget>("video", QT_TRANSLATE_NOOP("aubs::studio::Panels", "Video"), Qt::LeftDockWidgetArea),
        panel<ChannelList>("channels", QT_TRANSLATE_NOOP("aubs::studio::Panels", "Channels"), Qt::LeftDockWidgetArea),
        panel<CurvesWidget>("curves", QT_TRANSLATE_NOOP("aubs::studio::Panels", "Curves"), Qt::RightDockWidgetArea),
        panel<TimelineWidget>("timeline", QT_TRANSLATE_NOOP("aubs::studio::Panels", "Timeline"), Qt::BottomDockWidgetArea),
        panel<AudioPanel>("audio", QT_TRANSLATE_NOOP("aubs::studio::Panels", "Audio"), Qt::BottomDockWidgetArea, "annotations"),
        panel<AnnotationPanel>("annotations", QT_TRANSLATE_NOOP("aubs::studio::Panels", "Annotations"), Qt::BottomDockWidgetArea),
        panel<ModelPanel>("model", QT_TRANSLATE_NOOP("aubs::studio::Panels", "Model"), Qt::LeftDockWidgetArea, "channels"),
        panel<AvatarPanel>("avatar", QT_TRANSLATE_NOOP("aubs::studio::Panels", "Avatar"), Qt::RightDockWidgetArea, "curves"),
        panel<LagPanel>("lag", QT_TRANSLATE_NOOP("aubs::studio::Panels", "Lag"), Qt::RightDockWidgetArea, "curves"),
        panel<MetricsPanel>("metrics", QT_TRANSLATE_NOOP("aubs::studio::Panels", "Metrics"), Qt::LeftDockWidgetArea, "channels"),
        panel<DatasetPanel>("dataset", QT_TRANSLATE_NOOP("aubs::studio::Panels", "Dataset"), Qt::RightDockWidgetArea, "curves"),
        scrollingPanel<LivePanel>("live", QT_TRANSLATE_NOOP("aubs::studio::Panels", "Live"), Qt::LeftDockWidgetArea, "channels"),
        scrollingPanel<TrainingPanel>("training", QT_TRANSLATE_NOOP("aubs::studio::Panels", "Training"), Qt::RightDockWidgetArea, "curves"),
    };
    return specs;
}

QString panelTitle(const PanelSpec &spec)
{
    return QCoreApplication::translate("aubs::studio::Panels", spec.title);
}

}  // namespace aubs::studio
