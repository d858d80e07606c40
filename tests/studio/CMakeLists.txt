aubs_add_test(test_main_window test_main_window.cpp LIBS aubs_studio_app)
target_compile_definitions(test_main_window PRIVATE AUBS_STUDIO_EXE="$<TARGET_FILE:aubs-studio>")
add_dependencies(test_main_window aubs-studio)
aubs_add_test(test_export_report test_export_report.cpp LIBS aubs_studio_app)
