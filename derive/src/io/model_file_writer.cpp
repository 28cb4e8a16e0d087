// RobotDescription → model file text, byte for byte what `derive import` has always written.
#include "io/model_file_writer.hpp"

#include "io/xml_scan.hpp"

#include <charconv>
#include <cstdio>
#include <sstream>

namespace derive {
namespace {

std::string value(const RobotValue& v) { return toml_string(v.text); }

bool all_zero(const std::array<RobotValue, 3>& v) { return v[0].zero() && v[1].zero() && v[2].zero(); }

std::string axis_component(double v) {
    if (v == 0) return "\"0\"";
    if (v == 1) return "\"1\"";
    if (v == -1) return "\"-1\"";
    return toml_number(v);  // a TOML float: the exact double, which the reader takes as it is
}

void write_body(const RobotBody& b, std::ostringstream& out) {
    const bool moving = b.type != RobotBody::Type::fixed;
    out << "\n# link " << b.link << " (line " << b.pos.line << "), child of joint " << b.joint << " (" << b.urdf_type << ", line "
        << b.joint_pos.line << ")\n";
    out << "[[bodies]]\nname = " << toml_string(b.name) << "\n";
    out << "parent = " << toml_string(b.parent) << "\n";
    out << "joint = { type = \"" << (b.type == RobotBody::Type::fixed ? "fixed" : b.type == RobotBody::Type::prismatic ? "prismatic" : "revolute")
        << "\"";
    if (moving) {
        out << ", axis = [" << axis_component(b.axis[0]) << ", " << axis_component(b.axis[1]) << ", " << axis_component(b.axis[2])
            << "], coordinate = " << toml_string(b.coordinate);
        if (!b.limits.empty()) {
            out << ", limit = { ";
            for (std::size_t k = 0; k < b.limits.size(); ++k) out << (k ? ", " : "") << b.limits[k].first << " = " << toml_number(b.limits[k].second);
            out << " }";
        }
    }
    out << " }\n";
    if (moving && b.safety)
        out << "# safety_controller (data, not dynamics): soft_lower_limit " << toml_number((*b.safety)[0]) << ", soft_upper_limit "
            << toml_number((*b.safety)[1]) << ", k_position " << toml_number((*b.safety)[2]) << ", k_velocity " << toml_number((*b.safety)[3]) << "\n";
    if (!all_zero(b.xyz) || !all_zero(b.rpy))
        out << "origin = { xyz = [" << value(b.xyz[0]) << ", " << value(b.xyz[1]) << ", " << value(b.xyz[2]) << "], rpy = [" << value(b.rpy[0]) << ", "
            << value(b.rpy[1]) << ", " << value(b.rpy[2]) << "] }\n";
    if (!b.has_mass) {
        out << "# massless: the URDF link " << b.massless << "\n";
        return;
    }
    out << "mass = " << value(b.mass) << "\n";
    if (!all_zero(b.com)) out << "com = [" << value(b.com[0]) << ", " << value(b.com[1]) << ", " << value(b.com[2]) << "]\n";
    if (b.inertia_rotated) out << "# inertia rotated into the link frame from the <inertial><origin rpy> frame\n";
    if (!b.inertia[0][0].zero() || !b.inertia[1][1].zero() || !b.inertia[2][2].zero()) {
        out << "inertia = [";
        for (int i = 0; i < 3; ++i)
            out << (i ? ", " : "") << "[" << value(b.inertia[i][0]) << ", " << value(b.inertia[i][1]) << ", " << value(b.inertia[i][2]) << "]";
        out << "]\n";
    }
}

}  // namespace

std::string toml_number(double v) {
    if (v == 0) return "0.0";  // also -0
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    std::string s(buf, r.ptr);
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
}

std::string toml_string(const std::string& s) {
    std::string out = "\"";
    for (unsigned char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += static_cast<char>(c);
        } else if (c < 0x20 || c == 0x7F) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04X", c);
            out += buf;
        } else {
            out += static_cast<char>(c);
        }
    }
    return out + "\"";
}

std::string write_model_file(const RobotDescription& robot) {
    std::ostringstream out;
    out << "# Imported from the URDF file " << toml_string(robot.file_name) << " by derive import.\n"
        << "# Frames are URDF's: a body's frame is its parent's, moved by the joint origin (translation\n"
        << "# xyz, then rotation Rz(yaw) Ry(pitch) Rx(roll)) and then by the joint's motion. The root\n"
        << "# link '" << robot.root_link << "' is the world frame (welded; gravity along its -z). Every\n"
        << "# number is a parameter with its unit, except zeros and the joint axes (normalized).\n"
        << "# Inertias are about the centre of mass in link axes; where <inertial><origin rpy> is not\n"
        << "# zero the URDF tensor was rotated into the link frame, so the I.. parameters are the\n"
        << "# rotated entries.\n#\n# Names (URDF -> model file):\n";
    for (const UrdfName& n : robot.names) {
        if (n.kind == "robot") out << "#   robot " << printable(n.from) << " -> model " << n.to << "\n";
        else if (n.kind == "joint") out << "#   joint " << printable(n.from) << " -> coordinate " << n.to << ", input tau_" << n.to << "\n";
        else out << "#   link " << printable(n.from) << " -> " << (n.to == "world" ? "the world frame" : "body " + n.to) << "\n";
    }
    if (robot.root_mass) out << "# The root link's inertial (mass " << toml_number(*robot.root_mass) << ") is welded to the world: it never moves.\n";
    out << "\nname = " << toml_string(robot.model_name) << "\n";
    out << "description = " << toml_string(robot.description) << "\n";
    out << "coordinates = [\n";
    for (const RobotCoordinate& c : robot.coordinates) {
        out << "    { name = " << toml_string(c.name) << ", unit = \"" << c.unit << "\", description = " << toml_string(c.description);
        if (!c.damping.zero()) out << ", damping = " << value(c.damping);
        if (!c.coulomb.zero()) out << ", coulomb = " << value(c.coulomb) << ", coulomb_smoothing = " << value(c.coulomb_smoothing);
        out << " },\n";
    }
    out << "]\ngravity = [\"0\", \"0\", \"-g\"]\n\n[parameters]\n";
    out << "g = { value = 9.81, unit = \"m/s^2\", description = \"gravitational acceleration along -z of the world (URDF states none)\" }\n";
    for (const RobotParameterGroup& group : robot.parameters) {
        if (group.parameters.empty()) continue;
        out << group.comment << "\n";
        for (const RobotParameter& p : group.parameters)
            out << p.name << " = { value = " << toml_number(p.value) << ", unit = " << toml_string(p.unit) << ", description = " << toml_string(p.description)
                << " }\n";
    }
    for (const RobotInput& u : robot.inputs)
        out << "\n[[inputs]]\nname = " << toml_string(u.name) << "\ncoordinate = " << toml_string(u.coordinate) << "\nunit = \"" << u.unit
            << "\"\ndescription = " << toml_string(u.description) << "\n";
    for (const RobotBody& b : robot.bodies) write_body(b, out);
    return out.str();
}

}  // namespace derive
