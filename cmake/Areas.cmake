# aubs_add_areas(area...): add_subdirectory() for each listed folder of the current directory.
# A listed folder without a CMakeLists.txt is a configure error, not a silent skip: a typo or a
# removed folder must not quietly drop its code or its tests from the build.
# A macro, not a function, so that each area's CMakeLists.txt sees the caller's scope.
macro(aubs_add_areas)
  foreach(aubs_area ${ARGN})
    if(NOT EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${aubs_area}/CMakeLists.txt")
      message(FATAL_ERROR "${CMAKE_CURRENT_LIST_FILE} lists the area '${aubs_area}', but "
                          "${CMAKE_CURRENT_SOURCE_DIR}/${aubs_area}/CMakeLists.txt does not exist")
    endif()
    add_subdirectory(${aubs_area})
  endforeach()
endmacro()
