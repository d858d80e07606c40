# Audio: decoding with FFmpeg's libraries, speech measures (loudness with libebur128, voice
# activity), the waveform's peak cache. Headless.
target_sources(aubs_core PRIVATE
  audio_stream.cpp
  audio_decoder.cpp
  speech_measures.cpp
  loudness_csv.cpp
  wav_writer.cpp
  peak_cache.cpp)
target_link_libraries(aubs_core PUBLIC PkgConfig::FFMPEG_AUDIO PkgConfig::EBUR128)
