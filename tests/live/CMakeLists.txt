# Live capture: packets, frame sequences, the UDP receiver over loopback, captures and takes.
foreach(t livelink_packet frame_sequence livelink_receiver raw_capture take_writer)
  aubs_add_test(test_${t} test_${t}.cpp)
endforeach()
