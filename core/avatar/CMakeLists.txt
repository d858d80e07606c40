# avatar/: glTF 2.0 loading (tinygltf) and CPU morph-target evaluation. No rendering here:
# core/render (aubs_render) and widgets/avatar draw with VTK.
target_sources(aubs_core PRIVATE
  avatar_model.cpp
  avatar_summary.cpp
  bundled_avatar.cpp
  gltf_accessor.cpp
  gltf_loader.cpp
  target_mapping.cpp
  morph_evaluator.cpp
  face_pose.cpp)
target_link_libraries(aubs_core PRIVATE TinyGLTF::TinyGLTF)
set_property(SOURCE "${CMAKE_CURRENT_SOURCE_DIR}/bundled_avatar.cpp" TARGET_DIRECTORY aubs_core
  APPEND PROPERTY COMPILE_DEFINITIONS
  AUBS_AVATAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}/resources/avatars")
