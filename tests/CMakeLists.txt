# QtTest suites, one executable per class or reader, run by CTest.
# Tests that need ../shared (real third-party data that the project may not copy) look for it at
# AUBS_SHARED_DIR and QSKIP when it is absent, so the suite passes on a user's machine.
set(AUBS_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared data folder beside the checkout")

# ASan + UBSan (the asan preset) make the suite several times slower: the same tests get longer.
if(AUBS_SANITIZE)
  set(AUBS_TEST_TIMEOUT 1800)
else()
  set(AUBS_TEST_TIMEOUT 600)
endif()

# aubs_add_test(NAME source.cpp... [GUI] [VTK_RENDER] [LIBS lib...]) adds a QtTest executable and
# its CTest entry. Tests that need neither the widgets, the studio nor VTK rendering (no GUI flag,
# no such LIBS) get the label "headless" and belong to the target headless_tests (.ci/run runs
# them under the sanitizers with the strictest options, then the rest; docs/hardening.md).
# VTK_RENDER: the test renders with VTK through Mesa's llvmpipe. Under the sanitizers its leak
# check is off: VTK and Mesa keep blocks until the process ends whose callers LeakSanitizer cannot
# name (Debian builds both without frame pointers, and llvmpipe calls from JIT-compiled code), so
# they could only be hidden with suppressions broad enough to hide our own leaks too. ASan's other
# checks and UBSan stay on.
function(aubs_add_test name)
  cmake_parse_arguments(ARG "GUI;VTK_RENDER" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE aubs_core Qt6::Test ${ARG_LIBS})
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests")
  target_compile_definitions(${name} PRIVATE
    AUBS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    AUBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    AUBS_SHARED_DIR="${AUBS_SHARED_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT ${AUBS_TEST_TIMEOUT})
  if(ARG_VTK_RENDER AND AUBS_SANITIZE)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")
  endif()
  # A test that renders with VTK needs a display as a GUI test does (.ci/run gives it Xvfb).
  set(gui ${ARG_GUI})
  if(ARG_VTK_RENDER)
    set(gui TRUE)
  endif()
  foreach(lib aubs_widgets aubs_studio_app aubs_render)
    if(lib IN_LIST ARG_LIBS)
      set(gui TRUE)
    endif()
  endforeach()
  if(NOT gui)
    set_tests_properties(${name} PROPERTIES LABELS headless)
    set_property(GLOBAL APPEND PROPERTY AUBS_HEADLESS_TESTS ${name})
  endif()
endfunction()

# One folder per area, mirroring core/ and widgets/.
aubs_add_areas(model io video align metrics infer train avatar report project annotation audio live i18n widgets studio hardening cluster)

get_property(aubs_headless_tests GLOBAL PROPERTY AUBS_HEADLESS_TESTS)
add_custom_target(headless_tests)
add_dependencies(headless_tests ${aubs_headless_tests})
