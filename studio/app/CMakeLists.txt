# aubs-studio: the application shell (main window, docks, menus) over widgets/ and core/.
# The shell is a library too, so tests/studio can drive the real window.
add_library(aubs_studio_app STATIC
  autosave.cpp
  demo.cpp
  export_report_dialog.cpp
  language.cpp
  main_window.cpp
  panels.cpp
  report_export.cpp)
target_include_directories(aubs_studio_app PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# File > Export report writes the same files as `aubs report` through core/report's one writer;
# aubs_i18n: the translators and catalogues, shared with `aubs` (translations/CMakeLists.txt).
target_link_libraries(aubs_studio_app PUBLIC aubs_widgets aubs_core aubs_report_pdf aubs_i18n Qt6::Widgets Qt6::Svg)
target_compile_definitions(aubs_studio_app PRIVATE AUBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

qt_add_executable(aubs-studio main.cpp)
target_link_libraries(aubs-studio PRIVATE aubs_studio_app)
