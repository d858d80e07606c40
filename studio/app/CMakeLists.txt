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
# File > Export report writes the same files as `aubs report` through core/report's one writer.
target_link_libraries(aubs_studio_app PUBLIC aubs_widgets aubs_core aubs_report_pdf Qt6::Widgets Qt6::Svg)
target_compile_definitions(aubs_studio_app PRIVATE AUBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

qt_add_executable(aubs-studio main.cpp)
target_link_libraries(aubs-studio PRIVATE aubs_studio_app)

# Translations: every tr() of studio/ and widgets/ (and core's QCoreApplication::translate) is
# collected into translations/aubs_*.ts by the update_translations target (lupdate); lrelease
# compiles them at build time into the executable's resources under :/i18n.
file(GLOB_RECURSE aubs_translated_sources CONFIGURE_DEPENDS
  "${PROJECT_SOURCE_DIR}/studio/app/*.cpp" "${PROJECT_SOURCE_DIR}/widgets/*.cpp" "${PROJECT_SOURCE_DIR}/widgets/*.h"
  "${PROJECT_SOURCE_DIR}/core/*.cpp")
set(aubs_ts_files "${PROJECT_SOURCE_DIR}/translations/aubs_en.ts" "${PROJECT_SOURCE_DIR}/translations/aubs_ja.ts")
qt_add_lupdate(aubs-studio TS_FILES ${aubs_ts_files} SOURCES ${aubs_translated_sources} OPTIONS -no-obsolete -locations none)
qt_add_lrelease(aubs-studio TS_FILES ${aubs_ts_files} QM_FILES_OUTPUT_VARIABLE aubs_qm_files)
qt_add_resources(aubs-studio "aubs_translations" PREFIX "/i18n" BASE "${CMAKE_CURRENT_BINARY_DIR}" FILES ${aubs_qm_files})
