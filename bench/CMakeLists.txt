# Benchmarks: repeatable programs that print their figures (see README, "Benchmarks").
# Build them in Release: cmake --preset release && cmake --build build/release --target bench.
add_custom_target(bench)
function(aubs_add_bench name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE aubs_core ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE AUBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(bench ${name})
endfunction()

aubs_add_areas(io align metrics infer train avatar annotation audio widgets cluster)
