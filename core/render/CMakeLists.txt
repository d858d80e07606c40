# aubs_render: offscreen rendering of avatars with VTK (and the scene pieces the Qt view shares).
# A library of its own so that aubs_core stays free of VTK and OpenGL.
find_package(X11 REQUIRED)  # to check for a display before VTK's GLX window would abort
add_library(aubs_render STATIC
  avatar_scene.cpp
  scene_setup.cpp
  offscreen_renderer.cpp)
target_link_libraries(aubs_render
  PUBLIC aubs_core VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2
         VTK::RenderingFreeType VTK::InteractionStyle
  PRIVATE X11::X11)
set_target_properties(aubs_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
vtk_module_autoinit(TARGETS aubs_render MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
