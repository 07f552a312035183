#include "qtutor/render/key/answer_key.hpp"

#include <utility>

#include <fmt/format.h>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/input/problem_reader.hpp"
#include "qtutor/core/generate/solved_exercises.hpp"
#include "qtutor/core/solve/solve.hpp"

namespace qtutor {

namespace {

std::string id_list(const std::vector<KeyVariant>& variants) {
    std::string out;
    std::size_t shown = 0;
    for (const auto& v : variants) {
        if (!v.student) continue;
        if (shown == 8) return out + ", …";
        out += (shown++ == 0 ? "" : ", ") + v.student->id;
    }
    return out;
}

} // namespace

const KeyItem* KeyVariant::find_item(std::string_view item_id) const {
    for (const auto& item : items) {
        if (item.id == item_id) return &item;
    }
    return nullptr;
}

AnswerKey::AnswerKey(std::string file_name, std::string title, std::vector<KeyVariant> variants)
    : m_file_name(std::move(file_name)), m_title(std::move(title)), m_variants(std::move(variants)) {}

bool AnswerKey::has_students() const { return !m_variants.empty() && m_variants.front().student.has_value(); }

const KeyVariant* AnswerKey::find_variant(std::string_view student_id) const {
    for (const auto& v : m_variants) {
        if (v.student && v.student->id == student_id) return &v;
    }
    return nullptr;
}

const KeyVariant& AnswerKey::variant(const std::optional<std::string>& student_id) const {
    if (!student_id) {
        if (m_variants.size() == 1) return m_variants.front();
        throw Error(fmt::format("{} has {} students: name one with --student ({})", m_file_name, m_variants.size(),
                                id_list(m_variants)));
    }
    if (!has_students()) {
        throw Error(fmt::format("{} has no students (its sheet was made without a roster): leave out --student",
                                m_file_name));
    }
    if (const KeyVariant* v = find_variant(*student_id)) return *v;
    throw Error(fmt::format("{} has no student '{}' (students: {})", m_file_name, *student_id, id_list(m_variants)));
}

CheckableItem AnswerKey::checkable(const KeyItem& item, WorkedSteps steps) const {
    try {
        Problem problem = read_problem(item.kind, item.operands);
        if (steps == WorkedSteps::Recorded) return CheckableItem{&item, solve_told(problem, item.story)};
        Answer answer = solve_answer(problem);
        return CheckableItem{&item, Solution{std::move(problem), {}, {}, std::move(answer), {}}};
    } catch (const Error& e) {
        throw Error(fmt::format("{}: item {}: {}", m_file_name, item.id, e.what()));
    }
}

} // namespace qtutor
