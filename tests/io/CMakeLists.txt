# One QtTest per reader or writer (see docs/io.md).
foreach(t format openface_reader livelinkface_reader blendshape_table_reader emotalk_npy_reader json_blendshape_readers
        blendshape_writer video_probe batch_loader decimal atomic_write csv_table)
  aubs_add_test(test_${t} test_${t}.cpp)
endforeach()

# The command line as users run it (the aubs binary, through QProcess).
if(TARGET aubs)
  aubs_add_test(test_cli_io test_cli_io.cpp)
  target_compile_definitions(test_cli_io PRIVATE AUBS_CLI="$<TARGET_FILE:aubs>")
  add_dependencies(test_cli_io aubs)
endif()
