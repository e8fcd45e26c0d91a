# The translations are finished and match the sources (lupdate over them into a copy of each
# .ts changes nothing; no entry unfinished): i18n/translations.cmake, docs/gui.md "Languages".
add_test(NAME i18n.lupdate
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_ts.sh ${KJOSIM_LUPDATE} ${PROJECT_SOURCE_DIR}
          ${KJOSIM_TR_SOURCES} -- ${KJOSIM_LUPDATE_OPTIONS})
