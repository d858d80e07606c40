# aubs_widgets: reusable Qt widgets over core (timeline, curves, video, avatar, tables).
add_library(aubs_widgets STATIC)
target_include_directories(aubs_widgets PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(aubs_widgets PUBLIC aubs_core Qt6::Widgets Qt6::OpenGLWidgets QCustomPlotQt6::QCustomPlotQt6)

aubs_add_areas(session timeline curves video audio avatar align metrics dataset infer train annotation live)
