// The validated model: symbols in a fixed order, expressions, numeric defaults. No I/O.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <string>
#include <vector>

#include "diagnostics.hpp"
#include "expression_parser.hpp"

namespace derive {

/// A generalized coordinate q_i with its velocity and acceleration symbols.
/// In expressions they are written NAME, dNAME and ddNAME.
struct Coordinate {
    std::string name, unit, description;
    GiNaC::symbol q, dq, ddq;
    SourcePos pos;  // of its declaration
};

/// A constant of the model with its default value (SI units).
struct Parameter {
    std::string name, unit, description;
    double value = 0;
    GiNaC::symbol symbol;
    SourcePos pos;
};

/// A generalized force u_k that acts on one coordinate (it appears on the right of (3)).
struct Input {
    std::string name, unit, description;
    std::size_t coordinate = 0;
    GiNaC::symbol symbol;
};

/// One factor of an orientation: a rotation by `angle` about the body's current `axis`.
struct ElementaryRotation {
    char axis = 'z';  // 'x', 'y' or 'z'
    GiNaC::ex angle;
};

/// A rigid body. Translational energy needs `mass` and `position` (of the centre of mass);
/// rotational energy is either the paper's scalar form ½ I ω² (eqs. 5, 6) or an orientation
/// R = R1 R2 ... with the inertia tensor about the centre of mass in body axes.
struct Body {
    enum class Rotation { none, scalar, tensor };

    std::string name;
    SourcePos pos;
    bool has_mass = false;
    GiNaC::ex mass = 0;
    std::array<GiNaC::ex, 3> position{0, 0, 0};
    Rotation rotation = Rotation::none;
    GiNaC::ex axis_inertia = 0, rate = 0;      // scalar form
    std::vector<ElementaryRotation> orientation;  // tensor form
    GiNaC::matrix inertia{3, 3};                  // tensor form, body axes
    GiNaC::ex potential = 0;                      // explicit potential of this body
};

struct Model {
    std::string name, description, file;
    std::vector<Coordinate> coordinates;  // the order of q, as declared
    std::vector<Parameter> parameters;    // sorted by name
    std::vector<Input> inputs;            // sorted by name
    std::vector<Body> bodies;             // sorted by name
    GiNaC::ex potential = 0;              // explicit potential not tied to a body
    bool has_gravity = false;
    std::array<GiNaC::ex, 3> gravity{0, 0, 0};  // gravity vector in world axes

    std::size_t nq() const { return coordinates.size(); }
    std::size_t nu() const { return inputs.size(); }

    /// Every name an expression of this model may use.
    SymbolTable symbols() const;
    /// Parameter symbols → their default values, for numeric evaluation.
    GiNaC::exmap parameter_values() const;
    /// A text that determines the model and nothing else (not the file's layout, order
    /// of declarations or comments): its hash identifies the model in generated files.
    std::string canonical_text() const;
};

/// 64-bit FNV-1a, printed as 16 hex digits: a stable content hash.
std::string content_hash(const std::string& text);

}  // namespace derive
