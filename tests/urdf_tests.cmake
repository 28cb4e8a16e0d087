# Tests of URDF input: the importer, bad URDF files, real robots against MuJoCo and DART.
# The robots are DART's (Debian's dart-doc): the KUKA KR5 (6 joints, a space in its file
# name) and the Barrett WAM (7 joints named /j1 ... /j7).
set(DERIVE_URDF_DATA /usr/share/doc/dart/data/urdf CACHE PATH "DART's URDF robots (Debian package dart-doc)")
set(kr5_urdf "${DERIVE_URDF_DATA}/KR5/KR5 sixx R650.urdf")
set(wam_urdf "${DERIVE_URDF_DATA}/wam/wam.urdf")

derive_add_test(test_urdf_import)
derive_add_test(test_urdf_roundtrip)
if(DERIVE_HAVE_MUJOCO)
  derive_add_test(test_urdf_mujoco)
  target_link_libraries(test_urdf_mujoco PRIVATE derive_validation)

  # derive's code generated from the URDF files themselves, at build time.
  derive_add_test(test_urdf_generated)
  target_link_libraries(test_urdf_generated PRIVATE derive_validation derive_runtime Eigen3::Eigen)
  derive_generate(TARGET test_urdf_generated MODEL "${kr5_urdf}" NAMESPACE kr5 OPTIONS --formulation recursive)
  derive_generate(TARGET test_urdf_generated MODEL "${wam_urdf}" NAMESPACE wam OPTIONS --formulation recursive)
  derive_generate(TARGET test_urdf_generated MODEL ${CMAKE_CURRENT_SOURCE_DIR}/data/urdf/features.urdf NAMESPACE urdf_features
                  OPTIONS --formulation recursive)

  # Those headers compile clean under strict warnings, for float and double, with g++ and clang++.
  set(urdf_strict -std=c++17 -fsyntax-only -Wall -Wextra -Wshadow -Wconversion -Wsign-conversion -Werror
      -I${CMAKE_CURRENT_BINARY_DIR}/derive_generated/test_urdf_generated)
  add_test(NAME "headers generated from URDF files compile clean with g++"
           COMMAND g++ ${urdf_strict} ${CMAKE_CURRENT_SOURCE_DIR}/test_urdf_warnings.cpp)
  if(CLANGXX)
    add_test(NAME "headers generated from URDF files compile clean with clang++"
             COMMAND ${CLANGXX} ${urdf_strict} ${CMAKE_CURRENT_SOURCE_DIR}/test_urdf_warnings.cpp)
  endif()
endif()

# DART (libdart-utils-urdf-dev), a second engine, when installed.
find_package(DART 6.12 QUIET CONFIG COMPONENTS utils-urdf)
if(DART_FOUND AND DERIVE_HAVE_MUJOCO)
  derive_add_test(test_urdf_dart)
  target_link_libraries(test_urdf_dart PRIVATE derive_validation derive_runtime dart dart-utils-urdf)
  derive_generate(TARGET test_urdf_dart MODEL "${kr5_urdf}" NAMESPACE kr5 OPTIONS --formulation recursive)
  derive_generate(TARGET test_urdf_dart MODEL "${wam_urdf}" NAMESPACE wam OPTIONS --formulation recursive)
else()
  message(STATUS "DART (libdart-utils-urdf-dev) not found: the DART comparison is not built")
endif()
