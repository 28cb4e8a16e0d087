// MJCF text, loading, and the queries: mass matrix, bias forces, accelerations (with damping), a simulation.
#include "mujoco_furuta.hpp"

#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace validation {

std::string furuta_mjcf(const FurutaMachine& m, double timestep) {
    char buf[2048];
    // The arm's centre of mass sits on the motor axis, so only its inertia about z (I0) acts,
    // as in the paper's eq. (5); its mass (1 kg) never enters the motion.
    std::snprintf(buf, sizeof buf, R"(<mujoco model="furuta">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option gravity="0 0 %.17g" timestep="%.17g" integrator="RK4">
    <flag contact="disable"/>
  </option>
  <worldbody>
    <body name="arm" pos="0 0 0">
      <joint name="theta0" type="hinge" axis="0 0 1" pos="0 0 0" damping="0" armature="0" frictionloss="0"/>
      <inertial pos="0 0 0" mass="1" diaginertia="%.17g %.17g %.17g"/>
      <body name="pendulum" pos="%.17g 0 0">
        <joint name="theta1" type="hinge" axis="-1 0 0" pos="0 0 0" damping="0" armature="0" frictionloss="0"/>
        <inertial pos="0 0 %.17g" mass="%.17g" diaginertia="%.17g %.17g %.17g"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="tau" joint="theta0" gear="1"/>
  </actuator>
</mujoco>
)",
                  -m.g, timestep, m.I0, m.I0, m.I0, m.L0, m.l1, m.m1, m.I1, m.I1, m.Ia);
    return buf;
}

struct MujocoFuruta::Impl {
    mjModel* model = nullptr;
    mjData* data = nullptr;
};

MujocoFuruta::MujocoFuruta(const FurutaMachine& machine, double timestep) : impl_(new Impl) {
    char path[] = "/tmp/derive-mujoco-XXXXXX";
    int fd = ::mkstemp(path);
    if (fd < 0) throw std::runtime_error("cannot create a temporary MJCF file");
    std::string xml = furuta_mjcf(machine, timestep);
    bool ok = ::write(fd, xml.data(), xml.size()) == static_cast<ssize_t>(xml.size());
    ::close(fd);
    char error[1000] = "";
    if (ok) impl_->model = mj_loadXML(path, nullptr, error, sizeof error);
    ::unlink(path);
    if (!impl_->model) {
        delete impl_;
        throw std::runtime_error(std::string("MuJoCo rejected the model: ") + error);
    }
    impl_->data = mj_makeData(impl_->model);
}

MujocoFuruta::~MujocoFuruta() {
    mj_deleteData(impl_->data);
    mj_deleteModel(impl_->model);
    delete impl_;
}

void MujocoFuruta::mass_matrix(const double* q, double* M) {
    mjData* d = impl_->data;
    d->qpos[0] = q[0];
    d->qpos[1] = q[1];
    d->qvel[0] = d->qvel[1] = 0;
    mj_forward(impl_->model, d);
    double dense[4];
    mj_fullM(impl_->model, dense, d->qM);  // row-major; symmetric, so also column-major
    for (int i = 0; i < 4; ++i) M[i] = dense[i];
}

void MujocoFuruta::bias(const double* q, const double* dq, double* h) {
    mjData* d = impl_->data;
    d->qpos[0] = q[0];
    d->qpos[1] = q[1];
    d->qvel[0] = dq[0];
    d->qvel[1] = dq[1];
    mj_forward(impl_->model, d);
    h[0] = d->qfrc_bias[0];
    h[1] = d->qfrc_bias[1];
}

void MujocoFuruta::set_damping(double b0, double b1) {
    impl_->model->dof_damping[0] = b0;
    impl_->model->dof_damping[1] = b1;
}

void MujocoFuruta::accelerations(const double* q, const double* dq, double torque, double* ddq) {
    mjData* d = impl_->data;
    d->qpos[0] = q[0];
    d->qpos[1] = q[1];
    d->qvel[0] = dq[0];
    d->qvel[1] = dq[1];
    d->ctrl[0] = torque;
    mj_forward(impl_->model, d);
    ddq[0] = d->qacc[0];
    ddq[1] = d->qacc[1];
}

MujocoTrajectory MujocoFuruta::simulate(const std::vector<double>& x0, double t_end, double dt_out, double t_step, double torque) {
    mjModel* m = impl_->model;
    mjData* d = impl_->data;
    mj_resetData(m, d);
    d->qpos[0] = x0[0];
    d->qpos[1] = x0[1];
    d->qvel[0] = x0[2];
    d->qvel[1] = x0[3];
    const double h = m->opt.timestep;
    const long steps = std::lround(t_end / h), every = std::lround(dt_out / h);
    MujocoTrajectory out;
    for (long k = 0;; ++k) {
        const double t = static_cast<double>(k) * h;  // by multiplication: no drift, exact 0.2
        if (k % every == 0) {
            out.t.push_back(t);
            out.x.push_back({d->qpos[0], d->qpos[1], d->qvel[0], d->qvel[1]});
        }
        if (k == steps) break;
        d->ctrl[0] = t >= t_step - 1e-9 * h ? torque : 0.0;  // held over each step
        mj_step(m, d);
    }
    return out;
}

}  // namespace validation
