# CPack, DEB generator: `cpack -G DEB` in the build folder (bash tools/dev.sh package) writes
# kjosim_<version>_amd64.deb. Dependencies are computed by dpkg-shlibdeps from the binaries
# (dpkg-dev). The Qt platform plugins (xcb, offscreen), loaded with dlopen and so invisible to
# dpkg-shlibdeps, ship in libqt6gui6 on Debian 12, which the binaries link anyway.
# docs/packaging.md has the decisions and the lintian results.
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "kjosim")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_VENDOR "the KJO Sim authors")
set(CPACK_PACKAGE_CONTACT "${KJOSIM_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_STRIP_FILES ON)  # Debian ships stripped binaries (policy 10.1)
set(CPACK_DEBIAN_FILE_NAME "DEB-DEFAULT")  # kjosim_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${KJOSIM_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS OFF)
if(TARGET kjosim)
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fonts-dejavu-core, qt6-translations-l10n")
endif()
# Synopsis, then the extended description (each line of it starts with a space in the control
# file; CPack adds that).
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
"simulator of a powered knee orthosis and its sliding-mode controller
KJO Sim simulates a powered knee-joint orthosis (a knee rehabilitation
exoskeleton) under the fast finite-time fractional-order adaptive
sliding-mode controller (FFOASMC) and its integer-order baselines (ITSMC,
ISMC, PD with gravity compensation).
.
For therapists and rehabilitation engineers: pick a patient profile, design
a knee exercise, and watch the knee angle, tracking error, sliding surface,
adaptive estimates and motor current; every run is judged against the
patient's clinical limits. The desktop app is kjosim; kjosim-cli runs the
same engine from scripts, validates files and runs population studies.")
include(CPack)
