# The `aubs` Python module (docs/python.md): pybind11 bindings over aubs_core only (no Qt Gui,
# Widgets or VTK), for Debian's python3. The package is assembled in <build>/python/aubs (the
# pure-Python part copied beside the compiled _aubs extension), so that PYTHONPATH=<build>/python
# imports it from the build tree, and installed into Debian's python3 path.
pybind11_add_module(_aubs MODULE
  src/module.cpp
  src/errors.cpp
  src/tracks.cpp
  src/align.cpp
  src/metrics.cpp
  src/models.cpp
  src/annotations.cpp
  src/training.cpp)
target_link_libraries(_aubs PRIVATE aubs_core)
# Python.h names a struct member `slots`, which Qt defines as a macro.
target_compile_definitions(_aubs PRIVATE QT_NO_KEYWORDS)
set(AUBS_PYTHON_PACKAGE_DIR "${CMAKE_CURRENT_BINARY_DIR}/aubs")
set_target_properties(_aubs PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${AUBS_PYTHON_PACKAGE_DIR}")

file(GLOB AUBS_PYTHON_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/aubs/*.py")
set(copied)
foreach(src ${AUBS_PYTHON_SOURCES})
  get_filename_component(name "${src}" NAME)
  add_custom_command(OUTPUT "${AUBS_PYTHON_PACKAGE_DIR}/${name}"
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different "${src}" "${AUBS_PYTHON_PACKAGE_DIR}/${name}"
                     DEPENDS "${src}")
  list(APPEND copied "${AUBS_PYTHON_PACKAGE_DIR}/${name}")
endforeach()
add_custom_target(aubs_python_package ALL DEPENDS ${copied})
add_dependencies(_aubs aubs_python_package)

# Debian's layout: /usr/lib/python3/dist-packages for the system prefix (the .deb), else
# <prefix>/lib/python3.X/dist-packages, which Debian's python3 searches for /usr/local.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(AUBS_PYTHON_INSTALL_DIR "lib/python3/dist-packages")
else()
  set(AUBS_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages")
endif()
install(TARGETS _aubs LIBRARY DESTINATION "${AUBS_PYTHON_INSTALL_DIR}/aubs" COMPONENT python)
install(FILES ${AUBS_PYTHON_SOURCES} DESTINATION "${AUBS_PYTHON_INSTALL_DIR}/aubs" COMPONENT python)

# The pytest suite (python/tests) against this build tree, as one CTest entry.
if(AUBS_BUILD_TESTS AND TARGET aubs)
  add_test(NAME test_python
           COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  set_tests_properties(test_python PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};AUBS_CLI=$<TARGET_FILE:aubs>;AUBS_SOURCE_DIR=${PROJECT_SOURCE_DIR};AUBS_SHARED_DIR=${AUBS_SHARED_DIR};QT_QPA_PLATFORM=offscreen"
    LABELS headless TIMEOUT 600)
endif()
