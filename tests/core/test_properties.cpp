// Algebraic properties of the engine on many random exact inputs: identities
// hold exactly (no tolerance) wherever the numbers are exact.
#include <gtest/gtest.h>

#include "qtutor/core/math/matrix3.hpp"
#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/core/solve/answer.hpp"
#include "support/random_inputs.hpp"

using namespace qtutor;
using qtutor::solvers::values_of;
using qtutor::testing::RandomInputs;

namespace {

constexpr int trials = 500;
const Quaternion one{Number(1), Number(0), Number(0), Number(0)};

Problem problem_of(Kind kind) {
    Problem p;
    p.kind = kind;
    return p;
}

} // namespace

TEST(Properties, QuaternionTimesItsInverseIsOne) {
    RandomInputs random(1);
    for (int i = 0; i < trials; ++i) {
        const Quaternion q = random.nonzero_quaternion();
        ASSERT_EQ(q * inverse(q), one) << i;
        ASSERT_EQ(inverse(q) * q, one) << i;
    }
}

TEST(Properties, NormAndLengthAreMultiplicative) {
    RandomInputs random(2);
    for (int i = 0; i < trials; ++i) {
        const Quaternion p = random.quaternion();
        const Quaternion q = random.quaternion();
        ASSERT_EQ(norm_squared(p * q), norm_squared(p) * norm_squared(q)) << i;
        ASSERT_EQ(length(p * q), length(p) * length(q)) << i;
    }
}

TEST(Properties, ConjugateReversesProducts) {
    RandomInputs random(3);
    for (int i = 0; i < trials; ++i) {
        const Quaternion p = random.quaternion();
        const Quaternion q = random.quaternion();
        ASSERT_EQ(conjugate(p * q), conjugate(q) * conjugate(p)) << i;
        ASSERT_EQ(p * conjugate(p), (Quaternion{norm_squared(p), Number(0), Number(0), Number(0)})) << i;
    }
}

TEST(Properties, RotationQuaternionsAreUnitAndKeepLengths) {
    RandomInputs random(4);
    for (int i = 0; i < trials; ++i) {
        const Vec3 axis = random.axis();
        const Quaternion q = rotation_quaternion(axis, random.exact_angle());
        ASSERT_EQ(norm_squared(q), Number(1)) << i;
        const Vec3 v = random.vector();
        const Vec3 turned = rotate(q, v);
        ASSERT_TRUE(turned.x.is_exact()) << i;
        ASSERT_EQ(length_squared(turned), length_squared(v)) << i;
    }
}

TEST(Properties, ApproximateRotationsKeepLengthsToRounding) {
    RandomInputs random(5);
    for (int i = 0; i < trials; ++i) {
        const Vec3 axis = random.axis();
        const Quaternion q = rotation_quaternion(axis, random.angle());
        const Vec3 v = random.vector();
        ASSERT_NEAR(length_squared(rotate(q, v)).to_double(), length_squared(v).to_double(), 1e-9) << i;
    }
}

TEST(Properties, RotationMatrixIsOrthogonalWithDeterminantOne) {
    RandomInputs random(6);
    for (int i = 0; i < trials; ++i) {
        const Vec3 axis = random.axis();
        const Matrix3 r = rotation_matrix(rotation_quaternion(axis, random.exact_angle()));
        ASSERT_TRUE(r.at(0, 0).is_exact()) << i;
        ASSERT_EQ(r * transpose(r), Matrix3::identity()) << i;
        ASSERT_EQ(determinant(r), Number(1)) << i;
    }
}

TEST(Properties, RotationMatrixEqualsRodrigues) {
    RandomInputs random(7);
    for (int i = 0; i < trials; ++i) {
        const Vec3 axis = random.axis();
        const Angle angle = random.exact_angle();
        ASSERT_EQ(rotation_matrix(rotation_quaternion(axis, angle)), rodrigues_matrix(axis, angle)) << i;
    }
}

TEST(Properties, RotatingEqualsMultiplyingByTheMatrix) {
    RandomInputs random(8);
    for (int i = 0; i < trials; ++i) {
        const Vec3 axis = random.axis();
        const Quaternion q = rotation_quaternion(axis, random.exact_angle());
        const Vec3 v = random.vector();
        ASSERT_EQ(rotate(q, v), rotation_matrix(q) * v) << i;
    }
}

// The solvers' answers are the engine's values: the step recording never changes the result.
TEST(Properties, SolverAnswersAgreeWithTheEngine) {
    RandomInputs random(9);
    for (int i = 0; i < 200; ++i) {
        const Quaternion p = random.nonzero_quaternion();
        const Quaternion q = random.nonzero_quaternion();
        const Vec3 axis = random.axis();
        const Angle angle = random.exact_angle();
        const Vec3 v = random.vector();

        Problem product = problem_of(Kind::Product);
        product.quaternions = {p, q};
        ASSERT_EQ(solve(product).answer.values, values_of(p * q)) << i;

        Problem inv = problem_of(Kind::Inverse);
        inv.quaternions = {p};
        ASSERT_EQ(solve(inv).answer.values, values_of(inverse(p))) << i;

        Problem rotation = problem_of(Kind::Rotation);
        rotation.axis = axis;
        rotation.angle = angle;
        const Quaternion rq = rotation_quaternion(axis, angle);
        ASSERT_EQ(solve(rotation).answer.values, values_of(rq)) << i;

        Problem turn = problem_of(Kind::Rotate);
        turn.axis = axis;
        turn.angle = angle;
        turn.vector = v;
        ASSERT_EQ(solve(turn).answer.values, values_of(rotate(rq, v))) << i;

        Problem matrix = problem_of(Kind::Matrix);
        matrix.quaternions = {rq};
        ASSERT_EQ(solve(matrix).answer.values, values_of(rotation_matrix(rq))) << i;

        Problem rodrigues = problem_of(Kind::Rodrigues);
        rodrigues.axis = axis;
        rodrigues.angle = angle;
        ASSERT_EQ(solve(rodrigues).answer.values, values_of(rotation_matrix(rq))) << i;
    }
}
