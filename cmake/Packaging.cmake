# install() rules and CPack: `cmake --install build/dev --prefix P` installs the programs and their
# data; `cpack -G DEB` in the build folder (the `package` target) writes two Debian packages:
#   aubs         the command line (/usr/bin/aubs): all a cluster node needs
#   aubs-studio  the studio (/usr/bin/aubs-studio) with its bundled demo and avatar; depends on aubs
#   python3-aubs the Python module (`import aubs`, python/), when it is built
# Their library dependencies come from dpkg-shlibdeps (dpkg-dev), plus the run-time pieces no
# library names (Qt's X11 platform plugin, Mesa's drivers, a CJK font). scripts/check-package.sh
# builds, installs and runs them (CI's .ci/run). The headless build (AUBS_BUILD_GUI=OFF) packages aubs alone.
include(GNUInstallDirs)

# The data the programs look for beside themselves, in ../share/aubs-studio
# (core/avatar/bundled_avatar.cpp, studio/app/demo.cpp).
set(AUBS_DATA_DESTINATION "${CMAKE_INSTALL_DATADIR}/aubs-studio")

install(TARGETS aubs RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT cli)
install(FILES README.md COPYING DESTINATION "${CMAKE_INSTALL_DOCDIR}" COMPONENT cli)
if(TARGET aubs-studio)
  install(TARGETS aubs-studio RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT studio)
  install(DIRECTORY resources/demo resources/avatars DESTINATION "${AUBS_DATA_DESTINATION}" COMPONENT studio)
endif()

set(CPACK_PACKAGE_NAME "aubs-studio")
set(CPACK_PACKAGE_VENDOR "aubs-studio")
set(CPACK_PACKAGE_CONTACT "aubs-studio developers <aubs-studio@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/COPYING")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_GENERATOR "DEB")
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL cli)
if(TARGET aubs-studio)
  list(APPEND CPACK_COMPONENTS_ALL studio)
endif()
if(TARGET _aubs)
  list(APPEND CPACK_COMPONENTS_ALL python)
endif()
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # <name>_<version>-<release>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)  # the debug info stays in the build folder
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
set(CPACK_DEBIAN_CLI_PACKAGE_NAME "aubs")
set(CPACK_DEBIAN_CLI_DESCRIPTION "command line of aubs-studio: facial action units and ARKit blend shapes
 Inspects, converts, aligns and measures OpenFace action-unit and ARKit blend-shape data, runs
 the GRU of Wolff et al. and writes comparison reports, headless and in batch.")
set(CPACK_DEBIAN_STUDIO_PACKAGE_NAME "aubs-studio")
set(CPACK_DEBIAN_STUDIO_DESCRIPTION "studio for research on facial action units and ARKit blend shapes
 Plots, aligns, annotates and scores face videos, OpenFace output, Live Link Face captures and
 model predictions on one timeline, with an avatar driven by each.")
# Loaded at run time, so dpkg-shlibdeps cannot see them: Qt's xcb platform plugin, Mesa's OpenGL
# drivers (VTK renders through llvmpipe without a GPU), a font with Japanese glyphs.
set(CPACK_DEBIAN_STUDIO_PACKAGE_DEPENDS "aubs (= ${PROJECT_VERSION}-1), qt6-qpa-plugins, libgl1-mesa-dri, fonts-noto-cjk | fonts-ipafont")
# `aubs render` needs an X display (xvfb-run); Qt's own strings in Japanese come from Qt's catalogues.
set(CPACK_DEBIAN_CLI_PACKAGE_RECOMMENDS "xvfb, qt6-translations-l10n")
set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME "python3-aubs")
set(CPACK_DEBIAN_PYTHON_DESCRIPTION "aubs-studio's core in Python: import aubs
 The readers of every OpenFace, Live Link Face and blend-shape format, the paper's lag and
 metrics, GRU inference and training, and ELAN files, with NumPy arrays in and out.")
# Built for Debian 12's python3 (3.11) and its NumPy, which it imports at run time.
set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS "python3 (>= 3.11), python3 (<< 3.12), python3-numpy")
set(CPACK_DEBIAN_PYTHON_PACKAGE_SUGGESTS "python3-pandas")
include(CPack)
cpack_add_component(cli DISPLAY_NAME "aubs command line")
cpack_add_component(studio DISPLAY_NAME "aubs-studio" DEPENDS cli)
cpack_add_component(python DISPLAY_NAME "aubs Python module")
