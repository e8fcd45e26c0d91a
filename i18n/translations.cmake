# The GUI's translations (docs/gui.md, "Languages"): every i18n/kjosim_<code>.ts of
# KJOSIM_LANGUAGES, plus the pseudo locale generated from the German file's source texts
# (i18n/pseudo_ts.py), compiled by lrelease at build time and embedded in kjosim_ui as
# resources under :/i18n/. Included from ui/CMakeLists.txt (the target is kjosim_ui).
# lupdate and lrelease from Debian's qt6-l10n-tools. Not Qt6LinguistTools' CMake functions:
# their config file comes only with qt6-tools-dev (Designer, Assistant, ~16 packages more), and
# two custom commands are all the build needs.
get_target_property(kjosim_qmake Qt6::qmake IMPORTED_LOCATION)
get_filename_component(kjosim_qt_bin "${kjosim_qmake}" DIRECTORY)
find_program(KJOSIM_LUPDATE lupdate HINTS "${kjosim_qt_bin}" /usr/lib/qt6/bin NO_DEFAULT_PATH REQUIRED)
find_program(KJOSIM_LRELEASE lrelease HINTS "${kjosim_qt_bin}" /usr/lib/qt6/bin NO_DEFAULT_PATH
             REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# A new language: its code here, its .ts (see below) and its row in ui/widgets/language.cpp.
set(KJOSIM_LANGUAGES de)
# English is the source text; kjosim_en.ts holds only its plural forms ("%n candidate(s)" ->
# "1 candidate", "2 candidates"), made by lupdate -pluralonly.
# What lupdate reads: every source that shows words (the UI library and the GUI's own files).
set(KJOSIM_TR_SOURCES
  ${PROJECT_SOURCE_DIR}/ui
  ${PROJECT_SOURCE_DIR}/app/kjosim_gui.cpp
  ${PROJECT_SOURCE_DIR}/app/gui_options.cpp
  ${PROJECT_SOURCE_DIR}/app/report_command.cpp
  CACHE INTERNAL "")
# -locations none: a moved line does not change the .ts (no churn, no merge conflicts).
set(KJOSIM_LUPDATE_OPTIONS -locations none -no-obsolete -silent CACHE INTERNAL "")

set(i18n_out "${CMAKE_CURRENT_BINARY_DIR}/i18n")
file(MAKE_DIRECTORY "${i18n_out}")
set(kjosim_ts_files "${PROJECT_SOURCE_DIR}/i18n/kjosim_en.ts")
foreach(lang ${KJOSIM_LANGUAGES})
  list(APPEND kjosim_ts_files "${PROJECT_SOURCE_DIR}/i18n/kjosim_${lang}.ts")
endforeach()
add_custom_command(OUTPUT "${i18n_out}/kjosim_pseudo.ts"
  COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/i18n/pseudo_ts.py"
          "${PROJECT_SOURCE_DIR}/i18n/kjosim_de.ts" "${i18n_out}/kjosim_pseudo.ts"
  DEPENDS "${PROJECT_SOURCE_DIR}/i18n/pseudo_ts.py" "${PROJECT_SOURCE_DIR}/i18n/kjosim_de.ts"
  COMMENT "Writing the pseudo locale" VERBATIM)

set(kjosim_qm_files "")
foreach(ts ${kjosim_ts_files} "${i18n_out}/kjosim_pseudo.ts")
  get_filename_component(stem "${ts}" NAME_WE)
  set(qm "${i18n_out}/${stem}.qm")
  add_custom_command(OUTPUT "${qm}"
    COMMAND ${KJOSIM_LRELEASE} -silent "${ts}" -qm "${qm}"
    DEPENDS "${ts}" COMMENT "lrelease ${stem}" VERBATIM)
  list(APPEND kjosim_qm_files "${qm}")
endforeach()
qt_add_resources(kjosim_ui kjosim_translations PREFIX /i18n BASE "${i18n_out}"
  FILES ${kjosim_qm_files})

# `cmake --build build/default --target kjosim_lupdate`: the .ts files brought up to the
# sources (new texts unfinished, gone ones dropped), to translate in Linguist.
set(lupdate_commands "")
foreach(ts ${kjosim_ts_files})
  set(only "")
  if(ts MATCHES "_en\\.ts$")
    set(only -pluralonly)
  endif()
  list(APPEND lupdate_commands COMMAND ${KJOSIM_LUPDATE} ${KJOSIM_LUPDATE_OPTIONS} ${only}
       ${KJOSIM_TR_SOURCES} -ts "${ts}")
endforeach()
add_custom_target(kjosim_lupdate ${lupdate_commands}
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" COMMENT "lupdate: ${KJOSIM_LANGUAGES}" VERBATIM)
