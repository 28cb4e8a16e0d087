# Tests, laid out as the sources are: unit/<layer>/ (one layer of derive's library each),
# physics/ (against independent derivations and engines), cli/ (the command as users run it),
# compile/ (generated code under strict warnings), runtime/, packaging/, layering/; data/ holds
# the models and robots they read, support/ the shared helpers. Every folder's tests.cmake is
# included here (not added as a subdirectory), so that every test's generated headers sit in
# one build folder, derive_generated/<target>.
find_package(doctest REQUIRED)
include(${doctest_DIR}/doctest.cmake)
find_package(Eigen3 REQUIRED NO_MODULE)
find_program(CLANGXX clang++)

set(DERIVE_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(DERIVE_TEST_SUPPORT ${CMAKE_CURRENT_SOURCE_DIR}/support)
# The flags the generated headers must compile clean under, with g++ and clang++.
set(DERIVE_STRICT_FLAGS -std=c++17 -fsyntax-only -Wall -Wextra -Wshadow -Wconversion -Wsign-conversion -Werror
    -I${DERIVE_TEST_SUPPORT})

add_library(derive_test_main STATIC support/test_main.cpp)
target_link_libraries(derive_test_main PUBLIC doctest::doctest)
target_include_directories(derive_test_main PUBLIC ${DERIVE_TEST_SUPPORT})
target_compile_definitions(derive_test_main PUBLIC
  DERIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DERIVE_BINARY="$<TARGET_FILE:derive>")

# derive_add_test(<folder>/<name>): the doctest executable <name> from <folder>/<name>.cpp.
function(derive_add_test path)
  get_filename_component(name ${path} NAME)
  add_executable(${name} ${path}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE derive_test_main derive_lib derive_warnings)
  add_dependencies(${name} derive)
  doctest_discover_tests(${name})
endfunction()

# derive_add_compile_test(NAME SOURCE <file> FLAGS ...): the file compiles clean with g++, and
# with clang++ when installed.
function(derive_add_compile_test name)
  cmake_parse_arguments(ARG "" "SOURCE" "FLAGS" ${ARGN})
  add_test(NAME "${name} compile clean with g++" COMMAND g++ ${DERIVE_STRICT_FLAGS} ${ARG_FLAGS} ${ARG_SOURCE})
  if(CLANGXX)
    add_test(NAME "${name} compile clean with clang++" COMMAND ${CLANGXX} ${DERIVE_STRICT_FLAGS} ${ARG_FLAGS} ${ARG_SOURCE})
  endif()
endfunction()

# DART's robots (Debian's dart-doc): the KUKA KR5 (6 joints, a space in its file name) and the
# Barrett WAM (7 joints named /j1 ... /j7).
set(DERIVE_URDF_DATA /usr/share/doc/dart/data/urdf CACHE PATH "DART's URDF robots (Debian package dart-doc)")
set(kr5_urdf "${DERIVE_URDF_DATA}/KR5/KR5 sixx R650.urdf")
set(wam_urdf "${DERIVE_URDF_DATA}/wam/wam.urdf")

include(layering/tests.cmake)
include(unit/tests.cmake)
include(physics/tests.cmake)
include(cli/tests.cmake)
include(runtime/tests.cmake)
include(compile/tests.cmake)
include(packaging/tests.cmake)
