# What `cmake --install` and `cpack` put beside the two executables (app/CMakeLists.txt installs those to bin).
# The layout is the one sim::EnvironmentFactory::modelDirectory() falls back to at run time:
# <exe dir>/../share/infosearch-studio/models.
include(GNUInstallDirs)

# MuJoCo models; the smoke-test models are for the test suite only.
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/resources/models DESTINATION ${CMAKE_INSTALL_DATADIR}/infosearch-studio
        PATTERN "smoke*.xml" EXCLUDE)

# Desktop integration: launcher entry, icon, AppStream metadata.
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/packaging/infosearch-studio.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/resources/icons/infosearch-studio.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/packaging/infosearch-studio.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)

# Licence and read-me.
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/LICENSE ${CMAKE_CURRENT_SOURCE_DIR}/README.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/infosearch-studio)

# For a lab connecting its own robot: the Python bridge template (docs/robot.md "Connecting your robot") and the
# protocol it implements.
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/hardware/bridge-template DESTINATION ${CMAKE_INSTALL_DATADIR}/infosearch-studio
        PATTERN "__pycache__" EXCLUDE)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/docs/robot-protocol.md ${CMAKE_CURRENT_SOURCE_DIR}/docs/robot.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/infosearch-studio)
