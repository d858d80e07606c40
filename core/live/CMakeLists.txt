# live/: Live Link Face's network stream (packets, the UDP receiver), raw captures and takes.
target_link_libraries(aubs_core PUBLIC Qt6::Network)
target_sources(aubs_core PRIVATE
  livelink_packet.cpp
  frame_sequence.cpp
  livelink_receiver.cpp
  raw_capture.cpp
  take_writer.cpp
  take_recorder.cpp
  capture_sender.cpp
  webcam_recorder.cpp
  take_project.cpp)
