#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "qtutor/core/model/kind.hpp"

namespace qtutor {

// How hard the exercises of a sheet are: easy = small integers and clean results,
// medium = larger integers and exact rotations, hard = fractions, roots and general angles.
enum class Difficulty { Easy, Medium, Hard };

// Every difficulty, easiest first.
inline constexpr std::array<Difficulty, 3> all_difficulties{Difficulty::Easy, Difficulty::Medium, Difficulty::Hard};

// "easy", "medium" or "hard".
std::string_view difficulty_name(Difficulty difficulty);
// The difficulty named `name` (as difficulty_name writes it), or nothing.
std::optional<Difficulty> difficulty_from_name(std::string_view name);

// Which operands a prompt wording names. Only rotate has a choice: Standard is
// "Q VECTOR" ({q} {v}), AxisAngle is "AXIS ANGLE VECTOR" ({axis} {angle} {v}).
enum class OperandForm { Standard, AxisAngle };

// One exercise kind of a section and the operand form of each of its prompt
// wordings (the wordings themselves are text for the render layer).
struct KindSpec {
    Kind kind = Kind::Parts;
    std::vector<OperandForm> prompt_forms{};
    // What an exercise of the kind is worth on a sheet unless the teacher says
    // otherwise: the work it asks for, a multiple of component_points_unit.
    int points = 1;
    // The word problem this entry tells ("robot-joint"), or empty for the kind's own
    // exercises. A story's prompts tell the kind's exercise in the story's words, and
    // its worked solution begins with the step "story.<story>" that maps the story
    // onto the kind; it is checked as the kind and worth the kind's points.
    std::string story{};

    // How many prompt wordings the kind has.
    int prompt_count() const { return static_cast<int>(prompt_forms.size()); }
    friend bool operator==(const KindSpec&, const KindSpec&) = default;
};

// The rule of a section as the chapter states it (slips corrected), written
// for each output: Unicode text, LaTeX (math mode where needed) and plain ASCII.
struct RuleText {
    std::string text;
    std::string latex;
    std::string ascii;

    friend bool operator==(const RuleText&, const RuleText&) = default;
};

// One section of the chapter as qtutor teaches it.
struct SectionSpec {
    std::string slug;    // "product"
    std::string chapter; // the chapter's numbering: "5.c"
    std::string title;
    RuleText rule;
    std::vector<KindSpec> kinds{}; // in the order exercises cycle through them
    // Chosen only by its slug or a kind's name: `all` and chapter numbers leave it out,
    // so that sheets of those stay what they were before the section was added.
    bool optional = false;

    // The kind's entry, or nullptr when the section does not have it.
    const KindSpec* find_kind(Kind kind) const;
    friend bool operator==(const SectionSpec&, const SectionSpec&) = default;
};

// Components of drawn quaternions and vectors: integers in [−max, max]; with
// fraction_percent % chance a fraction p/d (d from fraction_denominators, p not a
// multiple of d, |p| ≤ fraction_numerator_max); else with root_percent % chance
// c·√s (s from root_radicands, 0 < |c| ≤ root_coefficient_max).
struct ComponentRange {
    std::int64_t max = 3;
    int min_nonzero = 2;         // nonzero components of a quaternion, at least
    int vector_min_nonzero = 1;  // nonzero components of a vector, at least
    std::vector<std::int64_t> fraction_denominators{};
    std::int64_t fraction_numerator_max = 0;
    int fraction_percent = 0;
    std::vector<std::int64_t> root_radicands{};
    std::int64_t root_coefficient_max = 0;
    int root_percent = 0;

    friend bool operator==(const ComponentRange&, const ComponentRange&) = default;
};

// Rotation axes: one of `list` (with permute: any permutation and signs of its
// components, which keeps the length) or, when the list is empty, any nonzero
// integer axis with components in [−max, max].
struct AxisRange {
    std::vector<std::array<std::int64_t, 3>> list{};
    bool permute = false;
    std::int64_t max = 0;

    friend bool operator==(const AxisRange&, const AxisRange&) = default;
};

// Rotation angles in degrees: one of `degrees`, or when that is empty a multiple
// of general_step in [general_min, general_max]; with avoid_exact, never one whose
// cosine (of the half angle, where the kind halves it) has an exact form.
struct AngleRange {
    std::vector<std::int64_t> degrees{};
    std::int64_t general_min = 0;
    std::int64_t general_max = 0;
    std::int64_t general_step = 1;
    bool avoid_exact = false;

    friend bool operator==(const AngleRange&, const AngleRange&) = default;
};

// Unit quaternions (matrix, rotate by q, unit inputs of angle): rotation_percent %
// are rotation_quaternion(axis, angle) from `axes` and `angles` (when that has an
// exact form), the others an integer quaternion with components in
// [−normalized_max, normalized_max] divided by its length.
struct UnitQuaternionRange {
    int rotation_percent = 100;
    std::int64_t normalized_max = 2;
    bool normalized_perfect_square = false; // N of that integer quaternion a perfect square
    // Every unit quaternion a rotation from `axes` and `angles`, never a normalized
    // one (a sheet plan that chooses the angles or axes sets it).
    bool rotations_only = false;

    friend bool operator==(const UnitQuaternionRange&, const UnitQuaternionRange&) = default;
};

// The two quaternions of an `angle` exercise: unit ones (exact, drawn as
// unit_quaternions says) or any nonzero ones (the solver normalizes them);
// with special_result, only pairs whose angle is a multiple of 15°.
struct AngleInputRange {
    bool unit_inputs = true;
    bool special_result = false;

    friend bool operator==(const AngleInputRange&, const AngleInputRange&) = default;
};

// How heavy an exercise of a difficulty may be (exercise_size measures it): a
// draw beyond any cap is redrawn. "Mixed" components are those with two or more
// kinds of square root, which get tighter caps: (234 + 29√22 − 59√3)/44 is not medium.
struct LevelCaps {
    int surds = 1;                       // distinct square roots in one answer component
    std::int64_t radicand = 100;         // largest radicand in the answer
    std::int64_t denominator = 100;      // largest denominator in the answer
    std::int64_t mixed_radicand = 100;   // the same in a component with two or more kinds of root
    std::int64_t mixed_denominator = 100;
    std::int64_t step_radicand = 100;    // the same in the steps
    std::int64_t step_denominator = 100;

    friend bool operator==(const LevelCaps&, const LevelCaps&) = default;
};

// Products of units (kind units): factors_min to factors_max factors i, j, k, each
// negative with negative_percent % chance.
struct UnitsRange {
    int factors_min = 2;
    int factors_max = 3;
    int negative_percent = 0;

    friend bool operator==(const UnitsRange&, const UnitsRange&) = default;
};

// Two rotations in turn (kind compose): with coordinate_axes the axes are two of
// x, y, z, else two axes of the axis range that are not parallel; angles of `angles`.
struct ComposeRange {
    bool coordinate_axes = false;

    friend bool operator==(const ComposeRange&, const ComposeRange&) = default;
};

// The quaternions of kind axis-angle: with general_percent % chance any quaternion of the
// level's components (not unit, w of either sign, θ mostly a decimal); else rotation(axis,
// angle) of the level's axes and angles (only where q is exact), negated with negated_percent %
// chance (w < 0: the sign step), and times 2 or 3 with scaled_percent % (normalize first).
struct AxisAngleRange {
    int general_percent = 0;
    int negated_percent = 0;
    int scaled_percent = 0;

    friend bool operator==(const AxisAngleRange&, const AxisAngleRange&) = default;
};

// Everything the generators draw from at one difficulty.
struct DifficultyRange {
    std::string description{}; // one line for a sheet's header or --help
    ComponentRange components;
    std::int64_t scalar_max = 3;           // combine: a, b nonzero in [−scalar_max, scalar_max], not both 1
    std::vector<Kind> perfect_square_norm{}; // kinds whose q must have N(q) a perfect square
    AxisRange axes;
    AngleRange angles;           // rotation, exp, rotate and unit rotation quaternions (halved)
    AngleRange rodrigues_angles; // rodrigues (used whole: sin θ, cos θ)
    UnitQuaternionRange unit_quaternions;
    AngleInputRange angle_inputs;
    LevelCaps caps;
    UnitsRange units;
    ComposeRange compose;
    AxisAngleRange axis_angle;

    friend bool operator==(const DifficultyRange&, const DifficultyRange&) = default;
};

// What content/sections.json says, as plain data: the sections in chapter order
// and the parameter ranges of each difficulty.
struct GeneratorSpec {
    std::vector<SectionSpec> sections{};
    std::array<DifficultyRange, 3> difficulties; // indexed by Difficulty

    // The ranges of one difficulty.
    const DifficultyRange& range(Difficulty difficulty) const { return difficulties[static_cast<std::size_t>(difficulty)]; }
    // The section with this slug, or nullptr.
    const SectionSpec* find_section(std::string_view slug) const;
    // The section that teaches this kind (its own exercises, not a story of it), or nullptr.
    const SectionSpec* section_of(Kind kind) const;
    // What an exercise of the kind is worth by default (its KindSpec's points).
    // Throws std::logic_error for a kind no section has.
    int kind_points(Kind kind) const;
    friend bool operator==(const GeneratorSpec&, const GeneratorSpec&) = default;
};

} // namespace qtutor
