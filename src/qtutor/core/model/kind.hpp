#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "qtutor/core/model/answer_shape.hpp"

namespace qtutor {

// Every kind of exercise of the chapter, in the chapter's order.
enum class Kind {
    Parts,      // 1: real part and vector part of q
    FromParts,  // 1: write q from a real part and a vector part
    Norm,       // 2: N(q)
    Length,     // 2: L(q)
    Normalize,  // 2: q/L(q)
    Conjugate,  // 3: q̃
    Inverse,    // 4: q̃/N(q)
    Dot,        // 5.a: q₁ • q₂
    Add,        // 5.b: q₁ + q₂
    Combine,    // 5.b: a·q₁ + b·q₂
    Product,    // 5.c: q₁q₂
    Rotation,   // 6: axis and angle → rotation quaternion
    Angle,      // 7: angle between two quaternions
    Exp,        // 8: exponential form e^{(θ/2)v̂}
    Vector,     // 9.a: vector → pure quaternion
    Rotate,     // 9.b: v' = vector part of q[0, v]q̃
    Matrix,     // 10: rotation matrix of q
    Rodrigues,  // 6/10: the same matrix from axis and angle by Rodrigues' formula
    Units,      // 1: a product of the units 1, i, j, k and their negatives
    Compose,    // 6/5.c: two rotations in turn, q = q₂q₁
    FromMatrix, // 10 backwards: the quaternion of a rotation matrix (trace method)
    AxisAngle,  // 6 backwards: the axis and angle of the rotation a quaternion performs
};

// How many kinds there are (update it when a kind is added after AxisAngle); every
// per-kind table has this many rows, in Kind order.
inline constexpr std::size_t kind_count = static_cast<std::size_t>(Kind::AxisAngle) + 1;

// The operands a kind reads, in order, as typed after `qtutor solve KIND`.
// Units: a product of signed units written "i j k", "-j i". Matrix: a 3×3 matrix by rows.
enum class Operand { Quaternion, Vector, Scalar, Angle, Units, Matrix };

// Where an operand goes in a Problem (problem.hpp lists the fields per kind).
// Axis2 and Angle2: the second rotation of compose.
enum class OperandField { Quaternions, Scalars, Axis, Angle, Vector, Units, Axis2, Angle2, Matrix };

// One operand name of the usage strings ("Q1"): what it is and where it goes.
struct OperandName {
    std::string_view name;
    Operand type;
    OperandField field;
};

// Whether −a counts as the same answer as a: for kinds whose answer is a rotation
// quaternion, q and −q are the same rotation.
enum class NegatedAnswer { Different, SameRotation };

// Whether the kind's worked solution has a picture of the rotation (render/picture
// draws it from the problem's operands and the answer's shape).
enum class Picture { None, Rotation };

// The traits of a kind: what every layer may ask about it without solving it.
struct KindInfo {
    Kind kind;
    std::string_view name;        // as typed: "from-parts"
    std::string_view section;     // chapter section: "5.c"
    std::string_view usage;       // operands for --help: "Q1 Q2"; solve() requires them
    std::string_view example;     // a runnable example of the operands: "[2,1,0,1] [3,1,2,1]"
    std::string_view summary;     // one line for --help
    AnswerShape answer;           // the shape of the answer
    NegatedAnswer negated;        // SameRotation: −q is accepted, and is no mistake
    Picture picture;
    std::string_view zero_quaternion; // the MathError for q = 0; empty when the kind takes it
};

// The operand names of each form a kind accepts, read from its usage string:
// {{"Q1", "Q2"}} for product, {{"Q", "VECTOR"}, {"AXIS", "ANGLE", "VECTOR"}} for rotate.
std::vector<std::vector<std::string_view>> operand_forms(const KindInfo& info);

// The operand `name` of a usage string ("Q1", "AXIS"). Throws std::logic_error for
// a name no usage string may have.
const OperandName& operand_named(std::string_view name);

// All kinds, in chapter order (which is Kind order).
std::span<const KindInfo> all_kinds();
// The traits of `kind`. Throws std::logic_error for a value that is no Kind.
const KindInfo& kind_info(Kind kind);
// The kind named `name` ("product"), or nothing.
std::optional<Kind> kind_from_name(std::string_view name);

} // namespace qtutor
