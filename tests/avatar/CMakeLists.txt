add_library(aubs_gltf_fixture STATIC gltf_fixture.cpp)
target_link_libraries(aubs_gltf_fixture PUBLIC aubs_core Qt6::Test TinyGLTF::TinyGLTF)
target_include_directories(aubs_gltf_fixture PUBLIC "${PROJECT_SOURCE_DIR}/tests")

aubs_add_test(test_gltf_loader test_gltf_loader.cpp LIBS aubs_gltf_fixture)
aubs_add_test(test_morph_evaluator test_morph_evaluator.cpp LIBS aubs_gltf_fixture)
# Offscreen VTK rendering: needs an X display (scripts/test.sh runs ctest under xvfb-run).
aubs_add_test(test_avatar_render test_avatar_render.cpp VTK_RENDER LIBS aubs_render)
vtk_module_autoinit(TARGETS test_avatar_render MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
if(AUBS_BUILD_GUI)
  aubs_add_test(test_avatar_view test_avatar_view.cpp VTK_RENDER LIBS aubs_widgets)
endif()
# `aubs inspect` and `aubs render` on a generated full-body figure, as users run them.
if(TARGET aubs)
  aubs_add_test(test_avatar_cli test_avatar_cli.cpp VTK_RENDER LIBS aubs_gltf_fixture)
  target_compile_definitions(test_avatar_cli PRIVATE AUBS_CLI="$<TARGET_FILE:aubs>")
  add_dependencies(test_avatar_cli aubs)
endif()
