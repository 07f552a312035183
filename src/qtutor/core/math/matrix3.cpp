#include "qtutor/core/math/matrix3.hpp"

namespace qtutor {

Matrix3 Matrix3::identity() {
    Matrix3 m;
    for (int i = 0; i < 3; ++i) m.rows[i][i] = Number(1);
    return m;
}

Matrix3 Matrix3::skew(const Vec3& v) {
    Matrix3 m;
    m.rows = {{{Number(0), -v.z, v.y}, {v.z, Number(0), -v.x}, {-v.y, v.x, Number(0)}}};
    return m;
}

Matrix3 operator+(const Matrix3& a, const Matrix3& b) {
    Matrix3 m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m.rows[i][j] = a.rows[i][j] + b.rows[i][j];
    return m;
}

Matrix3 operator*(const Number& s, const Matrix3& a) {
    Matrix3 m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m.rows[i][j] = s * a.rows[i][j];
    return m;
}

Matrix3 operator*(const Matrix3& a, const Matrix3& b) {
    Matrix3 m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            m.rows[i][j] = a.rows[i][0] * b.rows[0][j] + a.rows[i][1] * b.rows[1][j] + a.rows[i][2] * b.rows[2][j];
    return m;
}

Vec3 operator*(const Matrix3& m, const Vec3& v) {
    const auto& r = m.rows;
    return {r[0][0] * v.x + r[0][1] * v.y + r[0][2] * v.z, r[1][0] * v.x + r[1][1] * v.y + r[1][2] * v.z,
            r[2][0] * v.x + r[2][1] * v.y + r[2][2] * v.z};
}

Matrix3 transpose(const Matrix3& a) {
    Matrix3 m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m.rows[i][j] = a.rows[j][i];
    return m;
}

Number determinant(const Matrix3& m) {
    const auto& r = m.rows;
    return r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
           r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
}

} // namespace qtutor
