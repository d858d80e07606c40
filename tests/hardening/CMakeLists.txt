# Hardening: what fuzzing, killing and damaged data showed the studio must survive (docs/hardening.md).
aubs_add_test(test_broken_video test_broken_video.cpp)

if(AUBS_BUILD_GUI)
  aubs_add_test(test_crash_safe_work test_crash_safe_work.cpp GUI)
  target_compile_definitions(test_crash_safe_work PRIVATE AUBS_STUDIO_EXE="$<TARGET_FILE:aubs-studio>")
  add_dependencies(test_crash_safe_work aubs-studio)
endif()
aubs_add_test(test_fuzz_findings test_fuzz_findings.cpp)
aubs_add_test(test_size_limits test_size_limits.cpp)

# Runs the aubs binary on a generated data set.
aubs_add_test(test_corrupt_dataset test_corrupt_dataset.cpp)
add_dependencies(test_corrupt_dataset aubs)
target_compile_definitions(test_corrupt_dataset PRIVATE AUBS_CLI="$<TARGET_FILE:aubs>")

# Issue 18: the aubs binary's outputs, limits and verdicts, and random command lines (docs/hardening.md).
foreach(t test_cli_writers test_cli_limits test_cli_fuzz)
  aubs_add_test(${t} ${t}.cpp)
  add_dependencies(${t} aubs)
  target_compile_definitions(${t} PRIVATE AUBS_CLI="$<TARGET_FILE:aubs>")
endforeach()
if(AUBS_SANITIZE)
  target_compile_definitions(test_cli_fuzz PRIVATE AUBS_SANITIZE)
endif()
