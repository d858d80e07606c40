target_sources(aubs_widgets PRIVATE live_panel.cpp)
