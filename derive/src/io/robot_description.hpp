// A URDF robot as read and checked: bodies, joints and named parameters, every value with its URDF position.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "base/diagnostics.hpp"

namespace derive {

/// A value of the model as the importer decided it: "0" (a literal zero), a parameter's name,
/// or "-name" (a negative offset or length of a parameter in m or kg, which must be positive);
/// `pos` is the URDF attribute it came from.
struct RobotValue {
    std::string text = "0";
    SourcePos pos;
    bool zero() const { return text == "0"; }
};

/// A constant of the model: its URDF number, unit and description, and the attribute it came from.
struct RobotParameter {
    std::string name;
    double value = 0;
    std::string unit, description;
    SourcePos pos;
};

/// The parameters of one joint or link, with the comment that heads them in the model file.
struct RobotParameterGroup {
    std::string comment;
    std::vector<RobotParameter> parameters;
};

/// A moving URDF joint's coordinate: its unit (rad or m), its description, and the dissipation
/// its <dynamics> gives (empty values when none).
struct RobotCoordinate {
    std::string name, unit, description;
    SourcePos pos;  // of the <joint>
    int line = 0;
    RobotValue damping, coulomb, coulomb_smoothing;
};

/// The input tau_<coordinate>: a generalized force (N or N*m) on one coordinate.
struct RobotInput {
    std::string name, coordinate, unit, description;
    SourcePos pos;  // of the <joint>
};

/// A URDF link other than the root, with the joint that has it as its child.
struct RobotBody {
    std::string name, parent;  // identifiers; the root link is "world"
    std::string link, joint;   // URDF names, printable
    std::string urdf_type;     // revolute, continuous, prismatic or fixed, as URDF says
    SourcePos pos, joint_pos;  // of the <link> and of the <joint>

    enum class Type { revolute, prismatic, fixed } type = Type::fixed;
    std::string coordinate;  // moving joints
    std::array<double, 3> axis{0, 0, 1};  // normalized
    SourcePos axis_pos;
    std::vector<std::pair<std::string, double>> limits;  // lower, upper (not continuous), velocity, effort
    std::vector<SourcePos> limit_pos;
    std::optional<std::array<double, 4>> safety;  // soft_lower_limit, soft_upper_limit, k_position, k_velocity: data

    std::array<RobotValue, 3> xyz, rpy;  // the joint origin
    SourcePos origin_pos;                // of the <origin> (the joint's when none)

    bool has_mass = false;
    std::string massless;  // why not: "has mass 0" or "has no <inertial>"
    SourcePos inertial_pos;
    RobotValue mass;
    std::array<RobotValue, 3> com;
    bool inertia_rotated = false;  // the tensor was rotated from <inertial><origin rpy> into link axes
    std::array<std::array<RobotValue, 3>, 3> inertia;
};

/// One renamed or mapped name: URDF's spelling, what it became, and of what kind
/// ("robot", "joint", "link"); for a moving joint `to` is the coordinate (its input is
/// tau_<coordinate>).
struct UrdfName {
    std::string kind, from, to;
};

/// Everything the model builder (robot_model.hpp) and the model file writer
/// (model_file_writer.hpp) need, in the model file's order.
struct RobotDescription {
    std::string file;        // the path as given, for positions
    std::string file_name;   // its last component, for the model file's comments
    std::string model_name;  // the namespace of the generated code
    std::string description;
    std::string root_link;             // printable
    std::optional<double> root_mass;   // the root link's inertial (welded to the world)
    SourcePos robot_pos;               // of <robot>
    std::vector<UrdfName> names;       // in document order
    std::vector<RobotCoordinate> coordinates;  // moving joints in document order
    std::vector<RobotInput> inputs;            // the same order
    std::vector<RobotParameterGroup> parameters;  // by joint and link, in body order (g not included)
    std::vector<RobotBody> bodies;             // parents before children, siblings in document order
    std::size_t parameter_count = 0;
};

}  // namespace derive
