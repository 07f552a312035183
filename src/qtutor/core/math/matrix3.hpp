#pragma once

#include <array>

#include "qtutor/core/math/number.hpp"
#include "qtutor/core/math/vec3.hpp"

namespace qtutor {

// A 3×3 matrix over qtutor's numbers, stored by rows.
struct Matrix3 {
    std::array<std::array<Number, 3>, 3> rows;

    static Matrix3 identity();
    // Skew(v): the matrix with Skew(v)·u = v × u.
    static Matrix3 skew(const Vec3& v);

    const Number& at(int row, int col) const { return rows[row][col]; }
    Number& at(int row, int col) { return rows[row][col]; }

    friend bool operator==(const Matrix3&, const Matrix3&) = default;
};

Matrix3 operator+(const Matrix3& a, const Matrix3& b);
Matrix3 operator*(const Number& s, const Matrix3& m);
Matrix3 operator*(const Matrix3& a, const Matrix3& b);
Vec3 operator*(const Matrix3& m, const Vec3& v);
Matrix3 transpose(const Matrix3& m);
Number determinant(const Matrix3& m);

} // namespace qtutor
