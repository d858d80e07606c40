# The catalogues against the code: lupdate over the translated folders (translations/CMakeLists.txt)
# must find nothing new and nothing gone, every Japanese entry must be finished, and `aubs` must
# speak Japanese under LANG=ja_JP.UTF-8.
aubs_add_test(test_translations test_translations.cpp)
target_compile_definitions(test_translations PRIVATE
  AUBS_LUPDATE="$<TARGET_FILE:Qt6::lupdate>"
  AUBS_TRANSLATED_SOURCES="${AUBS_TRANSLATED_SOURCES_FILE}"
  AUBS_TS_DIR="${PROJECT_SOURCE_DIR}/translations"
  AUBS_CLI="$<TARGET_FILE:aubs>")
add_dependencies(test_translations aubs)
