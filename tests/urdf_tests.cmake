# Tests of URDF input: the importer, bad URDF files, real robots against MuJoCo.
derive_add_test(test_urdf_import)
if(DERIVE_HAVE_MUJOCO)
  derive_add_test(test_urdf_mujoco)
  target_link_libraries(test_urdf_mujoco PRIVATE derive_validation)
endif()
