// An independent model of the Furuta pendulum in MuJoCo, built from bodies, hinges and
// inertias only (never from our equations), for validating the generated models.
#pragma once

#include <string>
#include <vector>

namespace validation {

/// The machine's physical data, in SI units.
struct FurutaMachine {
    double m1, L0, l1, I0, I1, Ia, g;  // Ia: the rod's axial inertia; MuJoCo needs it > 1e-15
};

/// MJCF: arm hinge about z at the origin, pendulum hinge along the arm at its tip (L0 along
/// the arm), gravity −z; contacts, damping, armature and friction off; a motor on the arm.
/// qpos = (theta0, theta1) with theta1 = 0 upright, signs as in the paper's eqs. (11)–(13).
std::string furuta_mjcf(const FurutaMachine& machine, double timestep);

struct MujocoTrajectory {
    std::vector<double> t;
    std::vector<std::vector<double>> x;  // theta0, theta1, dtheta0, dtheta1
};

class MujocoFuruta {
public:
    /// Loads the MJCF (through a temporary file: MuJoCo 2.2 reads models from files).
    MujocoFuruta(const FurutaMachine& machine, double timestep);
    ~MujocoFuruta();
    MujocoFuruta(const MujocoFuruta&) = delete;
    MujocoFuruta& operator=(const MujocoFuruta&) = delete;

    /// M(q) from mj_fullM after mj_forward, column-major 2×2.
    void mass_matrix(const double* q, double* M);
    /// qfrc_bias = C(q, dq) dq + G(q).
    void bias(const double* q, const double* dq, double* h);
    /// Viscous damping of the two hinges (MuJoCo's joint `damping`, qfrc_passive = -b dq); 0 as built.
    void set_damping(double b0, double b1);
    /// qacc from mj_forward with `torque` on the arm's motor (damping included: RK4 applies it
    /// explicitly, unlike the Euler integrator's implicit damping).
    void accelerations(const double* q, const double* dq, double torque, double* ddq);
    /// The paper's experiment with MuJoCo's RK4 at the model's time step: at rest from x0,
    /// torque 0 until t_step and `torque` after, samples every dt_out (a multiple of the step).
    MujocoTrajectory simulate(const std::vector<double>& x0, double t_end, double dt_out, double t_step, double torque);

private:
    struct Impl;
    Impl* impl_;
};

}  // namespace validation
