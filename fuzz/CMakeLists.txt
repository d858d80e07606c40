# libFuzzer targets, one per reader. Built only with clang and -DAUBS_BUILD_FUZZERS=ON (the
# script scripts/fuzz.sh configures build/fuzz and runs them over the committed corpora).
# Each target feeds arbitrary bytes to a reader's parse-from-bytes entry: a FileError is the
# expected answer to bad input; any other exception, crash, sanitizer report, leak or timeout
# is a finding.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "AUBS_BUILD_FUZZERS needs clang: CC=clang CXX=clang++")
endif()

function(aubs_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE aubs_core)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

foreach(target fuzz_openface fuzz_livelinkface fuzz_plain_csv fuzz_npy fuzz_mediapipe_csv
               fuzz_mediapipe_json fuzz_audio2face_json fuzz_format_detect fuzz_eaf fuzz_project
               fuzz_pth fuzz_gltf fuzz_livelink_packet)
  aubs_add_fuzzer(${target})
endforeach()
