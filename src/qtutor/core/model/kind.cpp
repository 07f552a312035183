#include "qtutor/core/model/kind.hpp"

#include <array>
#include <stdexcept>

namespace qtutor {

namespace {

constexpr std::array<KindInfo, 18> kinds{{
    {Kind::Parts, "parts", "1", "Q", "[5,3,1,7]", "real part and vector part of a quaternion"},
    {Kind::FromParts, "from-parts", "1", "REAL VECTOR", "5 (2,6,-4)", "write the quaternion with a given real and vector part"},
    {Kind::Norm, "norm", "2", "Q", "[1,0,2,-3]", "norm N(q) = a² + x² + y² + z²"},
    {Kind::Length, "length", "2", "Q", "[1,0,2,2]", "length L(q) = √N(q)"},
    {Kind::Normalize, "normalize", "2", "Q", "[1,1,2,-1]", "normalized quaternion q/L(q)"},
    {Kind::Conjugate, "conjugate", "3", "Q", "[2,3,-5,7]", "conjugate q̃ = [a, −x, −y, −z]"},
    {Kind::Inverse, "inverse", "4", "Q", "[1,2,2,1]", "inverse q⁻¹ = q̃/N(q)"},
    {Kind::Dot, "dot", "5.a", "Q1 Q2", "[2,1,0,-1] [3,1,-2,1]", "dot product q₁ • q₂"},
    {Kind::Add, "add", "5.b", "Q1 Q2", "[2,1,0,-1] [3,1,-2,1]", "sum q₁ + q₂"},
    {Kind::Combine, "combine", "5.b", "A Q1 B Q2", "3 [2,1,0,-1] -2 [3,1,-2,1]", "linear combination a·q₁ + b·q₂"},
    {Kind::Product, "product", "5.c", "Q1 Q2", "[2,1,0,1] [3,1,2,1]", "Hamilton product q₁q₂ with dot and cross product"},
    {Kind::Rotation, "rotation", "6", "AXIS ANGLE", "(1,2,2) 180", "rotation quaternion from an axis and an angle"},
    {Kind::Angle, "angle", "7", "Q1 Q2", "[sqrt(2)/2,1/2,0,1/2] [sqrt(3)/2,0,1/2,0]", "angle between two quaternions, acos(q₁ • q₂)"},
    {Kind::Exp, "exp", "8", "AXIS ANGLE", "(1,2,2) 90", "exponential form e^((θ/2)v̂) of a rotation"},
    {Kind::Vector, "vector", "9.a", "VECTOR", "(1,3,-5)", "a vector as the pure quaternion [0, v]"},
    {Kind::Rotate, "rotate", "9.b", "Q VECTOR | AXIS ANGLE VECTOR", "(1,0,0) 90 (0,1,2)", "rotate a vector: vector part of q[0, v]q̃"},
    {Kind::Matrix, "matrix", "10", "Q", "[sqrt(3)/2,0,0,1/2]", "rotation matrix of a quaternion"},
    {Kind::Rodrigues, "rodrigues", "6", "AXIS ANGLE", "(0,0,1) 60", "rotation matrix by Rodrigues' formula"},
}};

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

std::span<const KindInfo> all_kinds() { return kinds; }

const KindInfo& kind_info(Kind kind) {
    for (const auto& info : kinds) {
        if (info.kind == kind) return info;
    }
    throw std::logic_error("kind_info: unknown kind");
}

std::optional<Kind> kind_from_name(std::string_view name) {
    for (const auto& info : kinds) {
        if (info.name == name) return info.kind;
    }
    return std::nullopt;
}

} // namespace qtutor
