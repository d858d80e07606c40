# Live capture: packets, frame sequences, the UDP receiver over loopback, captures and takes.
foreach(t livelink_packet frame_sequence livelink_receiver raw_capture take_writer webcam_recorder)
  aubs_add_test(test_${t} test_${t}.cpp)
endforeach()

# The command line as users run it (the aubs binary, through QProcess).
if(TARGET aubs)
  aubs_add_test(test_cli_live test_cli_live.cpp)
  target_compile_definitions(test_cli_live PRIVATE AUBS_CLI="$<TARGET_FILE:aubs>")
  add_dependencies(test_cli_live aubs)
endif()

# The Live panel (widgets/live), driven as a user would.
if(TARGET aubs_widgets)
  aubs_add_test(test_live_panel test_live_panel.cpp LIBS aubs_widgets)
  aubs_add_test(test_microphone_recorder test_microphone_recorder.cpp LIBS aubs_widgets)
endif()
