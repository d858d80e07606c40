target_sources(aubs_widgets PRIVATE live_panel.cpp microphone_recorder.cpp)
target_link_libraries(aubs_widgets PUBLIC Qt6::Multimedia)
