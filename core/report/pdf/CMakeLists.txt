# aubs_report_pdf: the report's PDF, drawn with Qt Gui and Qt Svg. A library of its own beside
# aubs_core (which has no Qt Gui) that both `aubs report` and the studio's Export report link.
add_library(aubs_report_pdf STATIC report_pdf.cpp)
target_link_libraries(aubs_report_pdf PUBLIC aubs_core PRIVATE Qt6::Gui Qt6::Svg)
set_target_properties(aubs_report_pdf PROPERTIES POSITION_INDEPENDENT_CODE ON)
