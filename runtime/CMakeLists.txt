# runtime: integrates generated models (SUNDIALS + Eigen).
