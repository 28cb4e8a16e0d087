// validate(): units and physical validity as a function of the Model alone, at the positions it keeps.
#include <doctest/doctest.h>

#include "io/model_file.hpp"
#include "model/validate.hpp"

using namespace derive;

namespace {

// A tree-form pendulum: one revolute joint, a body with mass, centre of mass and inertia.
const char* pendulum = R"(name = "pendulum"
coordinates = [{ name = "q" }]
gravity = ["0", "0", "-g"]
[parameters]
g = { value = 9.81, unit = "m/s^2" }
m = { value = 2.0, unit = "kg" }
l = { value = 0.5, unit = "m" }
[[bodies]]
name = "arm"
joint = { type = "revolute", axis = ["0", "1", "0"], coordinate = "q" }
mass = "m"
com = ["0", "0", "-l"]
inertia = [["0.1", "0", "0"], ["0", "0.1", "0"], ["0", "0", "0.1"]]
)";

std::string message(Model model) {
    try {
        validate(model);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST_CASE("validate reads only the model: a value changed after reading is refused at the position the model keeps") {
    const Model read = load_model_text(pendulum, "p.toml");
    CHECK(message(read) == "no error");

    Model heavy = read;
    heavy.bodies[0].mass = -1;
    CHECK(message(heavy) == "p.toml:11:8: error: body 'arm' mass must be positive, got -1");

    Model moved = read;  // a position set by another reader (here: by hand) is the one named
    moved.bodies[0].mass = -1;
    moved.bodies[0].mass_pos = {"robot.urdf", 40, 9};
    CHECK(message(moved) == "robot.urdf:40:9: error: body 'arm' mass must be positive, got -1");

    Model flat = read;  // principal moments 0.1, 0.1, 0.3: no rigid body
    flat.bodies[0].inertia(2, 2) = GiNaC::numeric(3, 10);
    CHECK(message(flat) == "p.toml:13:11: error: body 'arm' inertia tensor breaks the triangle inequality (principal moments "
                           "0.1, 0.1, 0.3): no rigid body has it");

    Model long_com = read;  // a length where a mass belongs: the entry's own position
    long_com.bodies[0].com[1] = read.parameters[2].symbol;  // m (parameters sorted by name: g, l, m)
    CHECK(message(long_com) == "p.toml:12:13: error: body 'arm' com[1]: term m has dimension kg but m was expected");
}

TEST_CASE("validate completes units: a coordinate a revolute joint moves is in rad, its input in N*m") {
    Model m = load_model_text(pendulum, "p.toml");
    CHECK(m.coordinates[0].unit == "rad");  // load_model_text ends with validate()
    m.coordinates[0].unit.clear();
    m.coordinates[0].dimension.reset();
    validate(m);
    CHECK(m.coordinates[0].unit == "rad");
    REQUIRE(m.coordinates[0].dimension);
    CHECK(*m.coordinates[0].dimension == Dimension());
}
