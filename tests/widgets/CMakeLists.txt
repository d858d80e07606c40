aubs_add_test(test_session test_session.cpp LIBS aubs_widgets)
aubs_add_test(test_clock test_clock.cpp LIBS aubs_widgets)
aubs_add_test(test_curves test_curves.cpp LIBS aubs_widgets)
aubs_add_test(test_timeline test_timeline.cpp LIBS aubs_widgets)
aubs_add_test(test_video_widget test_video_widget.cpp LIBS aubs_widgets)
target_include_directories(test_video_widget PRIVATE "${PROJECT_SOURCE_DIR}/tests/video")
aubs_add_test(test_metrics_panel test_metrics_panel.cpp LIBS aubs_widgets)
# The dataset panel's double-click opens the recording in the real main window.
aubs_add_test(test_dataset_panel test_dataset_panel.cpp LIBS aubs_studio_app)
