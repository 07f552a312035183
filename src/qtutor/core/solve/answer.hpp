#pragma once

#include <string_view>
#include <vector>

#include "qtutor/core/math/angle.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/math/matrix3.hpp"
#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/model/solution.hpp"
#include "qtutor/core/solve/literals.hpp"
#include "qtutor/core/math/vec3.hpp"

// Small builders for the parts of a Solution every solver fills the same way.
namespace qtutor::solvers {

// The answer with one form per value (missing forms are Textbook).
Answer make_answer(AnswerShape shape, std::vector<Number> values, Forms forms, Expr display);

// The values of an answer, in the order AnswerShape documents.
std::vector<Number> values_of(const Quaternion& q);
std::vector<Number> values_of(const Vec3& v);
std::vector<Number> values_of(const Matrix3& m);

// name = value (≈ when the value is approximate).
Expr named(const Expr& name, const Expr& value);
// name = [w, x, y, z] of a given quaternion, its components in guessed forms.
Expr given_quaternion(const Expr& name, const Quaternion& q);
// θ = 90° of a given angle.
Expr given_angle(const Angle& angle);
// The angle as a Degrees node: 90°.
Expr degrees_of(const Angle& angle);

// Throws the kind's MathError (KindInfo::zero_quaternion, then `operand`, which
// names angle's q1 or q2: "1", "2") when q is the zero quaternion, which normalize,
// inverse, angle, rotate and matrix cannot take; one message per kind, for the
// solvers and solve_answer alike.
void refuse_zero_quaternion(const Quaternion& q, Kind kind, std::string_view operand = {});

// A Step, written in one line.
Step step(std::string phrase, Expr math = {}, std::vector<Step> substeps = {});

} // namespace qtutor::solvers
