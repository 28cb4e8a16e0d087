# Installation and the package config: `cmake --install build --prefix P` gives P/bin/derive,
# the runtime (library and headers), derive_generate() and deriveConfig.cmake, so that another
# project does find_package(derive) and gets derive::derive, derive::runtime, derive_generate().
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(DERIVE_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/derive")
set(DERIVE_INSTALL_PYTHONDIR "${CMAKE_INSTALL_DATADIR}/derive/python")

if(TARGET derive)
  install(TARGETS derive EXPORT deriveTargets RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()
# derive_warnings goes along because the static runtime names it (link-only, it adds nothing).
install(TARGETS derive_runtime derive_warnings EXPORT deriveTargets ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(DIRECTORY runtime/include/ DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(EXPORT deriveTargets NAMESPACE derive:: DESTINATION "${DERIVE_INSTALL_CMAKEDIR}")

configure_package_config_file(cmake/deriveConfig.cmake.in "${PROJECT_BINARY_DIR}/deriveConfig.cmake"
                              INSTALL_DESTINATION "${DERIVE_INSTALL_CMAKEDIR}" PATH_VARS DERIVE_INSTALL_PYTHONDIR)
# 0.x: a minor version may change the generated API, so only the same minor version is compatible.
write_basic_package_version_file("${PROJECT_BINARY_DIR}/deriveConfigVersion.cmake" COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/deriveConfig.cmake" "${PROJECT_BINARY_DIR}/deriveConfigVersion.cmake"
              cmake/DeriveGenerate.cmake
        DESTINATION "${DERIVE_INSTALL_CMAKEDIR}")
install(FILES python/module.cpp DESTINATION "${DERIVE_INSTALL_PYTHONDIR}")
install(FILES LICENSE LICENSE.MIT LICENSE.GPL-2.0 DESTINATION "${CMAKE_INSTALL_DOCDIR}")
