// Every kind with a numeric answer, solved by qtutor on 10,000 random inputs of
// each component style (textbook numbers; three-decimal numbers; decimals and
// fractions mixed), against Eigen (an independent implementation, in doubles).
// None may be refused: the exact numbers have no size limit a homework reaches.
// The sanitizer run (ctest --preset asan) sets QTUTOR_CROSSCHECK_INPUTS to a
// tenth: there the inputs hunt memory errors, which a thousand find as well.
#include <cmath>
#include <cstdlib>
#include <functional>
#include <numbers>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "support/random_inputs.hpp"

using namespace qtutor;
using qtutor::testing::RandomInputs;

namespace {

int inputs_per_style() {
    const char* count = std::getenv("QTUTOR_CROSSCHECK_INPUTS");
    return count != nullptr ? std::atoi(count) : 10000;
}

Eigen::Quaterniond to_eigen(const Quaternion& q) {
    return {q.w.to_double(), q.x.to_double(), q.y.to_double(), q.z.to_double()};
}

Eigen::Vector3d to_eigen(const Vec3& v) { return {v.x.to_double(), v.y.to_double(), v.z.to_double()}; }

std::vector<double> values(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }
std::vector<double> values(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
std::vector<double> values(const Eigen::Matrix3d& m) {
    std::vector<double> out;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out.push_back(m(r, c));
    return out;
}

double radians(const Angle& a) { return a.degrees.to_double() * std::numbers::pi / 180.0; }

Eigen::AngleAxisd eigen_rotation(const Problem& p) { return {radians(*p.angle), to_eigen(*p.axis).normalized()}; }

// Draws a problem, solves it with qtutor, computes the expected values with
// Eigen, and compares component by component.
void cross_check(Kind kind, std::uint64_t seed, const std::function<Problem(RandomInputs&)>& draw,
                 const std::function<std::vector<double>(const Problem&)>& expected) {
    using qtutor::testing::ComponentStyle;
    for (const ComponentStyle style : {ComponentStyle::Textbook, ComponentStyle::Decimals, ComponentStyle::DecimalsAndFractions}) {
        RandomInputs random(seed, style);
        const int style_number = static_cast<int>(style);
        const int inputs = inputs_per_style();
        ASSERT_GT(inputs, 0) << "QTUTOR_CROSSCHECK_INPUTS";
        for (int i = 0; i < inputs; ++i) {
            Problem problem = draw(random);
            problem.kind = kind;
            Solution solution;
            ASSERT_NO_THROW(solution = solve(problem)) << kind_info(kind).name << " style " << style_number << " input " << i;
            const std::vector<double> want = expected(problem);
            ASSERT_EQ(solution.answer.values.size(), want.size()) << kind_info(kind).name;
            for (std::size_t c = 0; c < want.size(); ++c) {
                const double got = solution.answer.values[c].to_double();
                ASSERT_NEAR(got, want[c], 1e-9 * std::max(1.0, std::fabs(want[c])))
                    << kind_info(kind).name << " style " << style_number << " input " << i << " component " << c;
            }
        }
    }
}

Problem one_quaternion(RandomInputs& r) {
    Problem p;
    p.quaternions = {r.nonzero_quaternion()};
    return p;
}

Problem two_quaternions(RandomInputs& r) {
    Problem p;
    p.quaternions = {r.nonzero_quaternion(), r.nonzero_quaternion()};
    return p;
}

Problem axis_and_angle(RandomInputs& r) {
    Problem p;
    p.axis = r.axis();
    p.angle = r.angle();
    return p;
}

// A problem of `draw` with a vector to rotate, drawn after its other operands.
std::function<Problem(RandomInputs&)> with_vector(Problem (*draw)(RandomInputs&)) {
    return [draw](RandomInputs& r) {
        Problem p = draw(r);
        p.vector = r.vector();
        return p;
    };
}

// The problem's vector turned by the unit quaternion q, as Eigen computes it.
std::vector<double> rotated(const Eigen::Quaterniond& q, const Problem& p) {
    return values(Eigen::Vector3d(q * to_eigen(*p.vector)));
}

} // namespace

TEST(CrossCheckEigen, Parts) {
    cross_check(Kind::Parts, 11, one_quaternion, [](const Problem& p) { return values(to_eigen(p.quaternions[0])); });
}

TEST(CrossCheckEigen, FromParts) {
    cross_check(
        Kind::FromParts, 12,
        [](RandomInputs& r) {
            Problem p;
            p.scalars = {r.component()};
            p.vector = r.vector();
            return p;
        },
        [](const Problem& p) {
            const Eigen::Vector3d v = to_eigen(*p.vector);
            return values(Eigen::Quaterniond(p.scalars[0].to_double(), v.x(), v.y(), v.z()));
        });
}

TEST(CrossCheckEigen, Norm) {
    cross_check(Kind::Norm, 13, one_quaternion,
                [](const Problem& p) { return std::vector{to_eigen(p.quaternions[0]).squaredNorm()}; });
}

TEST(CrossCheckEigen, Length) {
    cross_check(Kind::Length, 14, one_quaternion,
                [](const Problem& p) { return std::vector{to_eigen(p.quaternions[0]).norm()}; });
}

TEST(CrossCheckEigen, Normalize) {
    cross_check(Kind::Normalize, 15, one_quaternion,
                [](const Problem& p) { return values(to_eigen(p.quaternions[0]).normalized()); });
}

TEST(CrossCheckEigen, Conjugate) {
    cross_check(Kind::Conjugate, 16, one_quaternion,
                [](const Problem& p) { return values(to_eigen(p.quaternions[0]).conjugate()); });
}

TEST(CrossCheckEigen, Inverse) {
    cross_check(Kind::Inverse, 17, one_quaternion,
                [](const Problem& p) { return values(to_eigen(p.quaternions[0]).inverse()); });
}

TEST(CrossCheckEigen, Dot) {
    cross_check(Kind::Dot, 18, two_quaternions, [](const Problem& p) {
        return std::vector{to_eigen(p.quaternions[0]).dot(to_eigen(p.quaternions[1]))};
    });
}

TEST(CrossCheckEigen, Add) {
    cross_check(Kind::Add, 19, two_quaternions, [](const Problem& p) {
        return values(Eigen::Quaterniond(to_eigen(p.quaternions[0]).coeffs() + to_eigen(p.quaternions[1]).coeffs()));
    });
}

TEST(CrossCheckEigen, Combine) {
    cross_check(
        Kind::Combine, 20,
        [](RandomInputs& r) {
            Problem p = two_quaternions(r);
            p.scalars = {Number(r.integer(-5, 5)), Number(r.integer(-5, 5))};
            return p;
        },
        [](const Problem& p) {
            return values(Eigen::Quaterniond(p.scalars[0].to_double() * to_eigen(p.quaternions[0]).coeffs() +
                                             p.scalars[1].to_double() * to_eigen(p.quaternions[1]).coeffs()));
        });
}

TEST(CrossCheckEigen, Product) {
    cross_check(Kind::Product, 21, two_quaternions, [](const Problem& p) {
        return values(to_eigen(p.quaternions[0]) * to_eigen(p.quaternions[1]));
    });
}

TEST(CrossCheckEigen, Rotation) {
    cross_check(Kind::Rotation, 22, axis_and_angle,
                [](const Problem& p) { return values(Eigen::Quaterniond(eigen_rotation(p))); });
}

TEST(CrossCheckEigen, AngleBetween) {
    cross_check(Kind::Angle, 23, two_quaternions, [](const Problem& p) {
        const double cosine = to_eigen(p.quaternions[0]).normalized().dot(to_eigen(p.quaternions[1]).normalized());
        return std::vector{std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / std::numbers::pi};
    });
}

TEST(CrossCheckEigen, Exponential) {
    cross_check(Kind::Exp, 24, axis_and_angle,
                [](const Problem& p) { return values(Eigen::Quaterniond(eigen_rotation(p))); });
}

TEST(CrossCheckEigen, Vector) {
    cross_check(
        Kind::Vector, 25,
        [](RandomInputs& r) {
            Problem p;
            p.vector = r.vector();
            return p;
        },
        [](const Problem& p) {
            const Eigen::Vector3d v = to_eigen(*p.vector);
            return values(Eigen::Quaterniond(0.0, v.x(), v.y(), v.z()));
        });
}

TEST(CrossCheckEigen, Rotate) {
    cross_check(Kind::Rotate, 26, with_vector(axis_and_angle),
                [](const Problem& p) { return rotated(Eigen::Quaterniond(eigen_rotation(p)), p); });
}

// Rotation by a given quaternion, which qtutor normalizes first (the case the
// 64-bit engine refused most often with decimals and fractions mixed).
TEST(CrossCheckEigen, RotateByAQuaternion) {
    cross_check(Kind::Rotate, 29, with_vector(one_quaternion),
                [](const Problem& p) { return rotated(to_eigen(p.quaternions[0]).normalized(), p); });
}

TEST(CrossCheckEigen, Matrix) {
    cross_check(
        Kind::Matrix, 27,
        [](RandomInputs& r) {
            // Section 10's matrix is a rotation for unit quaternions.
            Problem p;
            const Vec3 axis = r.axis();
            p.quaternions = {rotation_quaternion(axis, r.angle())};
            return p;
        },
        [](const Problem& p) { return values(Eigen::Matrix3d(to_eigen(p.quaternions[0]).toRotationMatrix())); });
}

TEST(CrossCheckEigen, Rodrigues) {
    cross_check(Kind::Rodrigues, 28, axis_and_angle,
                [](const Problem& p) { return values(Eigen::Matrix3d(eigen_rotation(p).toRotationMatrix())); });
}

// Products of up to 8 signed units 1, i, j, k, multiplied by Eigen left to right.
TEST(CrossCheckEigen, Units) {
    cross_check(
        Kind::Units, 30,
        [](RandomInputs& r) {
            Problem p;
            p.units = r.signed_units(8);
            return p;
        },
        [](const Problem& p) {
            Eigen::Quaterniond product = to_eigen(p.units.front());
            for (std::size_t n = 1; n < p.units.size(); ++n) product = product * to_eigen(p.units[n]);
            return values(product);
        });
}

// First θ₁ about v⃗₁, then θ₂ about v⃗₂: Eigen's AngleAxis quaternions, the second times the first.
TEST(CrossCheckEigen, Compose) {
    cross_check(
        Kind::Compose, 31,
        [](RandomInputs& r) {
            Problem p = axis_and_angle(r);
            p.axis2 = r.axis();
            p.angle2 = r.angle();
            return p;
        },
        [](const Problem& p) {
            const Eigen::Quaterniond q1(eigen_rotation(p));
            const Eigen::Quaterniond q2(Eigen::AngleAxisd(radians(*p.angle2), to_eigen(*p.axis2).normalized()));
            return values(q2 * q1);
        });
}

TEST(CrossCheckEigen, FromMatrix) {
    // The matrix of a random rotation (section 10's formula); Eigen's quaternion of that
    // matrix, its sign chosen as from-matrix chooses it: w > 0, or for w = 0 the first
    // nonzero component positive.
    cross_check(
        Kind::FromMatrix, 37,
        [](RandomInputs& r) {
            Problem p;
            p.matrix = rotation_matrix(rotation_quaternion(r.axis(), r.angle()));
            return p;
        },
        [](const Problem& p) {
            Eigen::Matrix3d m;
            for (int row = 0; row < 3; ++row)
                for (int col = 0; col < 3; ++col) m(row, col) = p.matrix->at(row, col).to_double();
            std::vector<double> q = values(Eigen::Quaterniond(m));
            for (const double c : q) {
                if (std::fabs(c) < 1e-12) continue;
                if (c < 0)
                    for (double& d : q) d = -d;
                break;
            }
            return q;
        });
}

TEST(CrossCheckEigen, AxisAngle) {
    // Any nonzero quaternion with a vector part, unit or not, w of either sign; Eigen's
    // AngleAxisd of the normalized Eigen::Quaterniond, its sign chosen as axis-angle
    // chooses it: the angle in [0°, 180°] (Eigen gives [0, π] too), the axis with it.
    cross_check(
        Kind::AxisAngle, 41,
        [](RandomInputs& r) {
            Problem p;
            do {
                p.quaternions = {r.nonzero_quaternion()};
            } while (p.quaternions[0].vector().is_zero());
            return p;
        },
        [](const Problem& p) {
            const Eigen::AngleAxisd a(to_eigen(p.quaternions[0]).normalized());
            std::vector<double> out = values(Eigen::Vector3d(a.axis()));
            double degrees = a.angle() * 180.0 / std::numbers::pi;
            // Eigen keeps the angle in [0, π] by flipping the axis; the same convention.
            if (degrees > 180.0) {
                degrees = 360.0 - degrees;
                for (double& c : out) c = -c;
            }
            out.push_back(degrees);
            return out;
        });
}
