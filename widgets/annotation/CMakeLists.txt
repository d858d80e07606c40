target_sources(aubs_widgets PRIVATE
  session_annotations.cpp
  annotation_tracks_view.cpp
  annotation_list.cpp
  agreement_view.cpp
  annotation_panel.cpp
  vocabulary_editor.cpp)
