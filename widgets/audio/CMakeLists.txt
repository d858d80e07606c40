target_sources(aubs_widgets PRIVATE
  waveform_view.cpp
  audio_feed.cpp
  audio_player.cpp
  audio_panel.cpp)
target_link_libraries(aubs_widgets PUBLIC Qt6::Multimedia PkgConfig::SOUNDTOUCH)
