#pragma once

#include <functional>
#include <string_view>
#include <vector>

#include "qtutor/core/check/mistakes.hpp"
#include "qtutor/core/model/problem.hpp"
#include "qtutor/core/model/solution.hpp"

// The check layer's column of the kind registry (core/kinds/kind_registry.cpp):
// each kind's common mistakes, added to a Collector by common_mistakes.
namespace qtutor::mistakes {

// The wrong answers of one problem, each kept once and only when it can be told
// apart from the right answer (for a kind of NegatedAnswer::SameRotation, ± it).
class Collector {
public:
    Collector(std::vector<Number> right, AnswerShape shape, bool rotation)
        : m_right(std::move(right)), m_shape(shape), m_rotation(rotation) {}

    // Adds the mistake of `key` computed by `compute`, in the answer's shape, unless
    // it cannot be told apart from the right answer or an earlier mistake, or its
    // computation fails.
    void add(std::string_view key, const std::function<std::vector<Number>()>& compute);
    // The same, for a wrong answer of another shape (a quaternion for a dot product).
    void add(std::string_view key, AnswerShape shape, const std::function<std::vector<Number>()>& compute);

    std::vector<Mistake> take() { return std::move(m_mistakes); }

private:
    // For a rotation q and −q are the same answer.
    bool indistinguishable(const std::vector<Number>& a, const std::vector<Number>& b) const;

    std::vector<Number> m_right;
    AnswerShape m_shape;
    bool m_rotation;
    std::vector<Mistake> m_mistakes;
};

// Add the common mistakes of the kind, in a fixed order, for a problem the kind's solver solved.
void parts_mistakes(Collector& c, const Problem& p);
void from_parts_mistakes(Collector& c, const Problem& p);
void norm_mistakes(Collector& c, const Problem& p);
void length_mistakes(Collector& c, const Problem& p);
void normalize_mistakes(Collector& c, const Problem& p);
void conjugate_mistakes(Collector& c, const Problem& p);
void inverse_mistakes(Collector& c, const Problem& p);
void dot_mistakes(Collector& c, const Problem& p);
void add_mistakes(Collector& c, const Problem& p);
void units_mistakes(Collector& c, const Problem& p);
void compose_mistakes(Collector& c, const Problem& p);
void from_matrix_mistakes(Collector& c, const Problem& p);
void axis_angle_mistakes(Collector& c, const Problem& p);
void combine_mistakes(Collector& c, const Problem& p);
void product_mistakes(Collector& c, const Problem& p);
// The mistakes of writing the rotation quaternion of an axis and an angle: rotation and exp.
void rotation_mistakes(Collector& c, const Problem& p);
void exp_mistakes(Collector& c, const Problem& p);
void angle_mistakes(Collector& c, const Problem& p);
void vector_mistakes(Collector& c, const Problem& p);
void rotate_mistakes(Collector& c, const Problem& p);
void matrix_mistakes(Collector& c, const Problem& p);
void rodrigues_mistakes(Collector& c, const Problem& p);

} // namespace qtutor::mistakes
