# runtime: integrates generated models (SUNDIALS CVODE/ARKODE, or header-only RK4).
find_package(SUNDIALS 6 REQUIRED)

add_library(derive_runtime STATIC
  src/simulate.cpp
  src/cvode_stepper.cpp
  src/arkode_stepper.cpp
  src/rk4_stepper.cpp
  src/signals.cpp
  src/csv.cpp
)
target_include_directories(derive_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(derive_runtime PUBLIC SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
                      SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared SUNDIALS::sunnonlinsolfixedpoint_shared
                      PRIVATE derive_warnings)
