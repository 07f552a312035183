#pragma once

#include <optional>
#include <span>
#include <string_view>
#include <vector>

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
};

// The operands a kind reads, in order, as typed after `qtutor solve KIND`.
enum class Operand { Quaternion, Vector, Scalar, Angle };

struct KindInfo {
    Kind kind;
    std::string_view name;        // as typed: "from-parts"
    std::string_view section;     // chapter section: "5.c"
    std::string_view usage;       // operands for --help: "Q1 Q2"
    std::string_view example;     // a runnable example of the operands: "[2,1,0,1] [3,1,2,1]"
    std::string_view summary;     // one line for --help
};

// The operand names of each form a kind accepts, read from its usage string:
// {{"Q1", "Q2"}} for product, {{"Q", "VECTOR"}, {"AXIS", "ANGLE", "VECTOR"}} for rotate.
std::vector<std::vector<std::string_view>> operand_forms(const KindInfo& info);

// All kinds, in chapter order.
std::span<const KindInfo> all_kinds();
const KindInfo& kind_info(Kind kind);
// The kind named `name` ("product"), or nothing.
std::optional<Kind> kind_from_name(std::string_view name);

} // namespace qtutor
