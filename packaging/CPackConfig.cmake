# Debian package of the application: `cpack -G DEB` in the build directory (packaging/check-deb.sh builds,
# packs, extracts and runs it). The install rules it packs are in packaging/InstallRules.cmake.
include(${CMAKE_CURRENT_LIST_DIR}/InstallRules.cmake)

set(CPACK_PACKAGE_NAME "infosearch-studio")
set(CPACK_PACKAGE_VENDOR "Informed Search Studio developers")
set(CPACK_PACKAGE_CONTACT "Informed Search Studio developers <infosearch-studio@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_INSTALL_DIRECTORY "infosearch-studio")
set(CPACK_RESOURCE_FILE_LICENSE "${CMAKE_CURRENT_SOURCE_DIR}/LICENSE")
set(CPACK_RESOURCE_FILE_README "${CMAKE_CURRENT_SOURCE_DIR}/README.md")
set(CPACK_GENERATOR "DEB")
set(CPACK_STRIP_FILES ON)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT) # infosearch-studio_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_NAME "infosearch-studio")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CPACK_PACKAGE_CONTACT}")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_PACKAGE_LICENSE "GPL-3.0-or-later")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Sample-efficient robot skill learning in movement-parameter space
 Informed Search Studio is a Qt desktop application, with a headless command line
 (infosearch-cli), for teaching a robot, or a MuJoCo simulation of one, a skill by
 trial and error. Gaussian-process task models over a discretised movement-parameter
 grid, a penalisation function that learns where trials fail and the models'
 uncertainty choose each next trial (Informed Search, Rakicevic and Kormushev 2019).
 Includes the 2-link and 5-link MuJoCo reacher environments.")
# Linked libraries come from dpkg-shlibdeps (dpkg-dev). The renderer opens Mesa at run time: libEGL.so.1 and
# libOSMesa.so.8 are dlopen'ed (sim/src/egl_context.cpp, osmesa_library.cpp), and EGL surfaceless / OSMesa need
# Mesa's EGL vendor library and its software rasteriser (swrast_dri.so), so no ELF dependency names any of them.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl1, libegl-mesa0, libosmesa6, libgl1-mesa-dri")
include(CPack)
