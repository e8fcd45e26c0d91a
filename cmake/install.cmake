# cmake --install rules (GNUInstallDirs): what a Debian user expects under the prefix.
#   bin/kjosim, bin/kjosim-cli
#   share/kjosim/profiles/ (profiles, profiles/trajectories/, profiles/studies/: the source
#     tree's layout, so the relative paths inside sessions and studies keep working)
#   share/applications/kjosim.desktop, share/metainfo/kjosim.metainfo.xml
#   share/icons/hicolor/scalable/apps/kjosim.svg and <N>x<N>/apps/kjosim.png
#   share/man/man1/kjosim.1.gz, kjosim-cli.1.gz
#   share/doc/kjosim/copyright, changelog.gz (Debian policy)
# The programs find share/kjosim relative to themselves (engine/io/data_location.h), so the prefix
# may be anything, and moved. docs/packaging.md has the decisions.

set(CMAKE_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
  OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

install(TARGETS kjosim-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY profiles/ DESTINATION ${CMAKE_INSTALL_DATADIR}/kjosim/profiles
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ)
install(FILES ${KJOSIM_MAN_PAGES} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# The Debian changelog and copyright go to share/doc/kjosim (Debian policy 12.5, 12.7).
set(KJOSIM_PACKAGE_MAINTAINER "KJO Sim maintainers <kjosim@example.org>" CACHE STRING
  "The Debian package's Maintainer (and the changelog's signer): Name <address>")
configure_file(resources/debian/changelog.in "${CMAKE_BINARY_DIR}/changelog.txt" @ONLY)
set(KJOSIM_CHANGELOG_GZ "${CMAKE_BINARY_DIR}/changelog.gz")
add_custom_command(OUTPUT "${KJOSIM_CHANGELOG_GZ}"
  COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_BINARY_DIR}/changelog.txt" "${CMAKE_BINARY_DIR}/changelog"
  COMMAND "${KJOSIM_GZIP}" -9nf "${CMAKE_BINARY_DIR}/changelog"
  DEPENDS "${CMAKE_BINARY_DIR}/changelog.txt"
  VERBATIM)
add_custom_target(kjosim_changelog ALL DEPENDS "${KJOSIM_CHANGELOG_GZ}")
install(FILES resources/debian/copyright "${KJOSIM_CHANGELOG_GZ}"
  DESTINATION ${CMAKE_INSTALL_DOCDIR})

if(TARGET kjosim)
  install(TARGETS kjosim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES resources/kjosim.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES resources/kjosim.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES resources/icons/kjosim.svg
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  # The PNG sizes are rendered from the SVG at build time (librsvg2-bin's rsvg-convert), so the
  # SVG is the icon's only source and no size can drift from it.
  find_program(KJOSIM_RSVG_CONVERT rsvg-convert)
  if(NOT KJOSIM_RSVG_CONVERT)
    message(FATAL_ERROR "rsvg-convert not found: apt-get install librsvg2-bin (renders the "
                        "icon's PNG sizes; bash tools/dev.sh installs it)")
  endif()
  set(icons "")
  foreach(size 16 22 24 32 48 64 128 256)
    set(png "${CMAKE_BINARY_DIR}/icons/${size}x${size}/kjosim.png")
    add_custom_command(OUTPUT "${png}"
      COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_BINARY_DIR}/icons/${size}x${size}"
      COMMAND "${KJOSIM_RSVG_CONVERT}" -w ${size} -h ${size} -o "${png}"
              "${PROJECT_SOURCE_DIR}/resources/icons/kjosim.svg"
      DEPENDS "${PROJECT_SOURCE_DIR}/resources/icons/kjosim.svg"
      VERBATIM)
    list(APPEND icons "${png}")
    install(FILES "${png}" DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
  endforeach()
  add_custom_target(kjosim_icons ALL DEPENDS ${icons})
endif()
