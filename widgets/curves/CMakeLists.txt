target_sources(aubs_widgets PRIVATE
  channel_list.cpp
  column_graph.cpp
  curves_widget.cpp
  span_readout.cpp)
