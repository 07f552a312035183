#include "qtutor/core/model/kind.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace qtutor {

namespace {

// One row per kind, in Kind order: name, section, usage, example, summary; answer
// shape, whether −q is the same answer, picture, the zero quaternion's refusal.
constexpr std::array<KindInfo, kind_count> kinds{{
    {Kind::Parts, "parts", "1", "Q", "[5,3,1,7]", "real part and vector part of a quaternion",
     AnswerShape::Parts, NegatedAnswer::Different, Picture::None, ""},
    {Kind::FromParts, "from-parts", "1", "REAL VECTOR", "5 (2,6,-4)", "write the quaternion with a given real and vector part",
     AnswerShape::Quaternion, NegatedAnswer::Different, Picture::None, ""},
    {Kind::Norm, "norm", "2", "Q", "[1,0,2,-3]", "norm N(q) = a² + x² + y² + z²",
     AnswerShape::Scalar, NegatedAnswer::Different, Picture::None, ""},
    {Kind::Length, "length", "2", "Q", "[1,0,2,2]", "length L(q) = √N(q)",
     AnswerShape::Scalar, NegatedAnswer::Different, Picture::None, ""},
    {Kind::Normalize, "normalize", "2", "Q", "[1,1,2,-1]", "normalized quaternion q/L(q)",
     AnswerShape::Quaternion, NegatedAnswer::Different, Picture::None, "the zero quaternion cannot be normalized: N(q) = 0"},
    {Kind::Conjugate, "conjugate", "3", "Q", "[2,3,-5,7]", "conjugate q̃ = [a, −x, −y, −z]",
     AnswerShape::Quaternion, NegatedAnswer::Different, Picture::None, ""},
    {Kind::Inverse, "inverse", "4", "Q", "[1,2,2,1]", "inverse q⁻¹ = q̃/N(q)",
     AnswerShape::Quaternion, NegatedAnswer::Different, Picture::None, "the zero quaternion has no inverse: N(q) = 0"},
    {Kind::Dot, "dot", "5.a", "Q1 Q2", "[2,1,0,-1] [3,1,-2,1]", "dot product q₁ • q₂",
     AnswerShape::Scalar, NegatedAnswer::Different, Picture::None, ""},
    {Kind::Add, "add", "5.b", "Q1 Q2", "[2,1,0,-1] [3,1,-2,1]", "sum q₁ + q₂",
     AnswerShape::Quaternion, NegatedAnswer::Different, Picture::None, ""},
    {Kind::Combine, "combine", "5.b", "A Q1 B Q2", "3 [2,1,0,-1] -2 [3,1,-2,1]", "linear combination a·q₁ + b·q₂",
     AnswerShape::Quaternion, NegatedAnswer::Different, Picture::None, ""},
    {Kind::Product, "product", "5.c", "Q1 Q2", "[2,1,0,1] [3,1,2,1]", "Hamilton product q₁q₂ with dot and cross product",
     AnswerShape::Quaternion, NegatedAnswer::Different, Picture::None, ""},
    {Kind::Rotation, "rotation", "6", "AXIS ANGLE", "(1,2,2) 180", "rotation quaternion from an axis and an angle",
     AnswerShape::Quaternion, NegatedAnswer::SameRotation, Picture::Rotation, ""},
    {Kind::Angle, "angle", "7", "Q1 Q2", "[sqrt(2)/2,1/2,0,1/2] [sqrt(3)/2,0,1/2,0]", "angle between two quaternions, acos(q₁ • q₂)",
     AnswerShape::Angle, NegatedAnswer::Different, Picture::None, "the angle is undefined for the zero quaternion q"},
    {Kind::Exp, "exp", "8", "AXIS ANGLE", "(1,2,2) 90", "exponential form e^((θ/2)v̂) of a rotation",
     AnswerShape::Quaternion, NegatedAnswer::SameRotation, Picture::Rotation, ""},
    {Kind::Vector, "vector", "9.a", "VECTOR", "(1,3,-5)", "a vector as the pure quaternion [0, v]",
     AnswerShape::Quaternion, NegatedAnswer::Different, Picture::None, ""},
    {Kind::Rotate, "rotate", "9.b", "Q VECTOR | AXIS ANGLE VECTOR", "(1,0,0) 90 (0,1,2)", "rotate a vector: vector part of q[0, v]q̃",
     AnswerShape::Vector, NegatedAnswer::Different, Picture::Rotation, "the zero quaternion is not a rotation"},
    {Kind::Matrix, "matrix", "10", "Q", "[sqrt(3)/2,0,0,1/2]", "rotation matrix of a quaternion",
     AnswerShape::Matrix, NegatedAnswer::Different, Picture::Rotation, "the zero quaternion has no rotation matrix"},
    {Kind::Rodrigues, "rodrigues", "6", "AXIS ANGLE", "(0,0,1) 60", "rotation matrix by Rodrigues' formula",
     AnswerShape::Matrix, NegatedAnswer::Different, Picture::Rotation, ""},
    {Kind::Units, "units", "1", "UNITS", "-j i k", "product of the units 1, i, j, k: i² = j² = k² = −1, ij = k, ji = −k",
     AnswerShape::Quaternion, NegatedAnswer::Different, Picture::None, ""},
    {Kind::Compose, "compose", "6", "AXIS1 ANGLE1 AXIS2 ANGLE2", "(1,0,0) 90 (0,0,1) 90",
     "first a turn about AXIS1, then one about AXIS2: q = q₂q₁",
     AnswerShape::Quaternion, NegatedAnswer::SameRotation, Picture::None, ""},
    {Kind::FromMatrix, "from-matrix", "10", "M", "[[0,-1,0],[1,0,0],[0,0,1]]",
     "quaternion of a rotation matrix by the trace method, w ≥ 0",
     AnswerShape::Quaternion, NegatedAnswer::SameRotation, Picture::None, ""},
    {Kind::AxisAngle, "axis-angle", "6", "Q", "[1/2,1/2,1/2,1/2]",
     "axis and angle of the rotation q performs: θ = 2·acos(w), v̂ = v⃗/sin(θ/2)",
     AnswerShape::AxisAngle, NegatedAnswer::Different, Picture::None, "the zero quaternion is not a rotation"},
}};

constexpr bool in_kind_order() {
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        if (kinds[i].kind != static_cast<Kind>(i)) return false;
    }
    return true;
}
static_assert(in_kind_order(), "kinds: one row per Kind, in Kind order");

// −q is the same answer only where the answer is a quaternion.
constexpr bool negation_only_for_quaternions() {
    for (const auto& info : kinds) {
        if (info.negated == NegatedAnswer::SameRotation && info.answer != AnswerShape::Quaternion) return false;
    }
    return true;
}
static_assert(negation_only_for_quaternions(), "kinds: NegatedAnswer::SameRotation needs a quaternion answer");

// A picture shows a vector turned by the answer: a turned vector, a quaternion or a matrix.
constexpr bool pictures_have_a_turn() {
    for (const auto& info : kinds) {
        if (info.picture == Picture::Rotation && info.answer != AnswerShape::Vector &&
            info.answer != AnswerShape::Quaternion && info.answer != AnswerShape::Matrix) {
            return false;
        }
    }
    return true;
}
static_assert(pictures_have_a_turn(), "kinds: a picture needs a vector, quaternion or matrix answer");

// Its size follows from the rows, so a new row needs nothing else.
constexpr auto operand_names = std::to_array<OperandName>({
    {"Q", Operand::Quaternion, OperandField::Quaternions},
    {"Q1", Operand::Quaternion, OperandField::Quaternions},
    {"Q2", Operand::Quaternion, OperandField::Quaternions},
    {"A", Operand::Scalar, OperandField::Scalars},
    {"B", Operand::Scalar, OperandField::Scalars},
    {"REAL", Operand::Scalar, OperandField::Scalars},
    {"AXIS", Operand::Vector, OperandField::Axis},
    {"ANGLE", Operand::Angle, OperandField::Angle},
    {"VECTOR", Operand::Vector, OperandField::Vector},
    {"UNITS", Operand::Units, OperandField::Units},
    {"AXIS1", Operand::Vector, OperandField::Axis},
    {"ANGLE1", Operand::Angle, OperandField::Angle},
    {"AXIS2", Operand::Vector, OperandField::Axis2},
    {"ANGLE2", Operand::Angle, OperandField::Angle2},
    {"M", Operand::Matrix, OperandField::Matrix},
});

std::vector<std::string_view> split(std::string_view text, std::string_view separator) {
    std::vector<std::string_view> parts;
    for (;;) {
        const std::size_t at = text.find(separator);
        parts.push_back(text.substr(0, at));
        if (at == std::string_view::npos) return parts;
        text.remove_prefix(at + separator.size());
    }
}

} // namespace

std::vector<std::vector<std::string_view>> operand_forms(const KindInfo& info) {
    std::vector<std::vector<std::string_view>> forms;
    for (const auto form : split(info.usage, " | ")) forms.push_back(split(form, " "));
    return forms;
}

const OperandName& operand_named(std::string_view name) {
    for (const auto& o : operand_names) {
        if (o.name == name) return o;
    }
    throw std::logic_error("unknown operand name in a usage string: " + std::string(name));
}

std::span<const KindInfo> all_kinds() { return kinds; }

const KindInfo& kind_info(Kind kind) {
    const auto i = static_cast<std::size_t>(kind);
    if (i >= kinds.size()) throw std::logic_error("kind_info: unknown kind");
    return kinds[i];
}

std::optional<Kind> kind_from_name(std::string_view name) {
    for (const auto& info : kinds) {
        if (info.name == name) return info.kind;
    }
    return std::nullopt;
}

} // namespace qtutor
