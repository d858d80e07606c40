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

# aubs_add_test(NAME source.cpp... [GUI] [LIBS lib...]) adds a QtTest executable and its CTest entry.
# Tests that need neither the widgets, the studio nor VTK rendering (no GUI flag, no such LIBS) get
# the label "headless" and belong to the target headless_tests: what the sanitizer CI step builds
# and runs (.ci/run, docs/hardening.md).
function(aubs_add_test name)
  cmake_parse_arguments(ARG "GUI" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE aubs_core Qt6::Test ${ARG_LIBS})
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests")
  target_compile_definitions(${name} PRIVATE
    AUBS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    AUBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    AUBS_SHARED_DIR="${AUBS_SHARED_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT ${AUBS_TEST_TIMEOUT})
  set(gui ${ARG_GUI})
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
foreach(area model io video align metrics infer avatar render report project annotation widgets studio hardening)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt")
    add_subdirectory(${area})
  endif()
endforeach()

get_property(aubs_headless_tests GLOBAL PROPERTY AUBS_HEADLESS_TESTS)
add_custom_target(headless_tests)
add_dependencies(headless_tests ${aubs_headless_tests})
