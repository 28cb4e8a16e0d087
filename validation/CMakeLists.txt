# validation: independent models (MuJoCo) to check the generated ones against.
# Debian's mujoco CMake package names a qhull include folder that does not exist, so the
# library is found directly.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  add_library(derive_validation STATIC mujoco_furuta.cpp mujoco_urdf.cpp)
  target_include_directories(derive_validation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(derive_validation PUBLIC ${MUJOCO_LIBRARY} PRIVATE derive_warnings)
  # URDF robots: the file rewritten for MuJoCo with TinyXML (urdfdom's XML library).
  pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
  target_link_libraries(derive_validation PRIVATE PkgConfig::TINYXML Eigen3::Eigen)
  set(DERIVE_HAVE_MUJOCO ON PARENT_SCOPE)
else()
  message(WARNING "MuJoCo (libmujoco-dev) not found: the MuJoCo validation is not built")
  set(DERIVE_HAVE_MUJOCO OFF PARENT_SCOPE)
endif()
