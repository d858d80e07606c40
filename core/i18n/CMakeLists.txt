# aubs_i18n: the translators and the compiled catalogues, linked by aubs and aubs-studio.
# translations/CMakeLists.txt adds the catalogues (lupdate, lrelease, resources) to this target.
add_library(aubs_i18n STATIC translators.cpp)
target_link_libraries(aubs_i18n PUBLIC aubs_core)
