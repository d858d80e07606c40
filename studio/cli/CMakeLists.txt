# `aubs`: the command line, a thin layer of argument parsing and printing over core.
# One file per subcommand (cmd_<name>.cpp); commands.h lists them.
add_executable(aubs
  main.cpp
  cli_support.cpp
  slurm_environment.cpp)
target_link_libraries(aubs PRIVATE aubs_core aubs_i18n)
file(GLOB AUBS_CLI_COMMANDS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp")
if(NOT TARGET aubs_render)  # the headless build: render_not_built.cpp stands in (below)
  list(FILTER AUBS_CLI_COMMANDS EXCLUDE REGEX "/cmd_render\\.cpp$")
endif()
target_sources(aubs PRIVATE ${AUBS_CLI_COMMANDS})
# Shared by the metrics and report commands (metrics helper).
target_sources(aubs PRIVATE metrics_options.cpp)
# `aubs render` draws avatars offscreen with VTK (avatar helper). The headless build has no VTK:
# there the command only says that it is not built in (exit 2).
if(TARGET aubs_render)
  target_link_libraries(aubs PRIVATE aubs_render)
  vtk_module_autoinit(TARGETS aubs MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
else()
  target_sources(aubs PRIVATE render_not_built.cpp)
endif()
# `aubs report` writes its PDF with Qt Gui/Svg (metrics helper); main makes a QGuiApplication for it.
# Without the GUI build (no Qt Gui found) the report is HTML and data only.
if(TARGET aubs_report_pdf)
  target_link_libraries(aubs PRIVATE aubs_report_pdf Qt6::Gui)
  target_compile_definitions(aubs PRIVATE AUBS_HAVE_PDF)
endif()
