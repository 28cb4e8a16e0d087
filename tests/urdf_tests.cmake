# Tests of URDF input: the importer, bad URDF files, real robots against MuJoCo.
derive_add_test(test_urdf_import)
if(DERIVE_HAVE_MUJOCO)
  derive_add_test(test_urdf_mujoco)
  target_link_libraries(test_urdf_mujoco PRIVATE derive_validation)
endif()

# DART (libdart-utils-urdf-dev), a second engine, when installed.
find_package(DART 6.12 QUIET CONFIG COMPONENTS utils-urdf)
if(DART_FOUND AND DERIVE_HAVE_MUJOCO)
  derive_add_test(test_urdf_dart)
  target_link_libraries(test_urdf_dart PRIVATE derive_validation dart dart-utils-urdf)
else()
  message(STATUS "DART (libdart-utils-urdf-dev) not found: the DART comparison is not built")
endif()
