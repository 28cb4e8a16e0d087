# runtime: integrates generated models (SUNDIALS CVODE/ARKODE, or the header-only DP5 and RK4),
# open or closed loop; the LQR design of the control example.
find_package(SUNDIALS 6 REQUIRED)

add_library(derive_runtime STATIC
  src/simulate.cpp
  src/solvers.cpp
  src/model.cpp
  src/sundials_support.cpp
  src/cvode_stepper.cpp
  src/arkode_stepper.cpp
  src/rk4_stepper.cpp
  src/dp5_stepper.cpp
  src/lqr.cpp
  src/signals.cpp
  src/csv.cpp
)
target_include_directories(derive_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(derive_runtime PUBLIC SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
                      SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared SUNDIALS::sunnonlinsolfixedpoint_shared
                      PRIVATE derive_warnings)
