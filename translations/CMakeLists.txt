# The catalogues of both programs. translations/aubs_*.ts hold every user-visible string of the
# folders below; lrelease compiles them at build time into the resources (:/i18n) of the
# aubs_i18n library (core/i18n), which aubs and aubs-studio link.
#
# After adding or changing strings: `cmake --build build/dev --target update_translations`
# (lupdate over the same folders; scripts/update-translations.sh does it and lists what is left to
# translate). tests/i18n fails while a string is missing from the catalogues or unfinished in Japanese.
#
# A new folder with user-visible strings goes into this list (core/ and widgets/ are taken whole).
set(AUBS_TRANSLATED_FOLDERS core widgets studio/app studio/cli)
set(aubs_translated_sources)
foreach(folder ${AUBS_TRANSLATED_FOLDERS})
  if(NOT IS_DIRECTORY "${PROJECT_SOURCE_DIR}/${folder}")
    message(FATAL_ERROR "translations/CMakeLists.txt lists '${folder}', which does not exist")
  endif()
  file(GLOB_RECURSE folder_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/${folder}/*.cpp" "${PROJECT_SOURCE_DIR}/${folder}/*.h")
  list(APPEND aubs_translated_sources ${folder_sources})
endforeach()
list(SORT aubs_translated_sources)
set(AUBS_TS_FILES "${CMAKE_CURRENT_SOURCE_DIR}/aubs_en.ts" "${CMAKE_CURRENT_SOURCE_DIR}/aubs_ja.ts")
# The test (tests/i18n) runs lupdate over exactly these sources.
set(AUBS_TRANSLATED_SOURCES_FILE "${CMAKE_CURRENT_BINARY_DIR}/translated_sources.txt" CACHE INTERNAL "")
list(JOIN aubs_translated_sources "\n" aubs_translated_lines)
file(CONFIGURE OUTPUT "${AUBS_TRANSLATED_SOURCES_FILE}" CONTENT "${aubs_translated_lines}\n")

qt_add_lupdate(aubs_i18n TS_FILES ${AUBS_TS_FILES} SOURCES ${aubs_translated_sources}
               OPTIONS -no-obsolete -locations none)
qt_add_lrelease(aubs_i18n TS_FILES ${AUBS_TS_FILES} QM_FILES_OUTPUT_VARIABLE aubs_qm_files)
qt_add_resources(aubs_i18n "aubs_translations" PREFIX "/i18n" BASE "${CMAKE_CURRENT_BINARY_DIR}"
                 FILES ${aubs_qm_files})
