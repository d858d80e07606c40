aubs_add_test(test_sound_server test_sound_server.cpp)
aubs_add_test(test_audio_decoder test_audio_decoder.cpp)
aubs_add_test(test_peak_cache test_peak_cache.cpp)
# Runs the aubs binary: needs it built first and its path.
aubs_add_test(test_audio_cli test_audio_cli.cpp)
add_dependencies(test_audio_cli aubs)
target_compile_definitions(test_audio_cli PRIVATE AUBS_CLI="$<TARGET_FILE:aubs>")
# Plays through a private PulseAudio (tests/sound_server.h).
aubs_add_test(test_audio_player test_audio_player.cpp LIBS aubs_widgets)
aubs_add_test(test_audio_panel test_audio_panel.cpp LIBS aubs_widgets)
# Its clicks are timed against the clock in real time: alone, not beside another test's load.
set_tests_properties(test_audio_player PROPERTIES RUN_SERIAL TRUE)
