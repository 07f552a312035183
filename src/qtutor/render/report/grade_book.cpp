#include "qtutor/render/report/grade_book.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "qtutor/render/report/check_report.hpp"

namespace qtutor {

GradeBook::GradeBook(const AnswerKey& key) : m_key(key) {
    if (!key.has_students()) return; // students come from the answers
    for (const auto& variant : key.variants()) {
        m_index_of_student.emplace(variant.student->id, m_students.size());
        m_students.push_back({*variant.student, &variant, std::vector<GradeEntry>(variant.items.size())});
    }
}

GradeBook::Found GradeBook::find(std::string_view student_id, std::string_view item_id) {
    auto it = m_index_of_student.find(student_id);
    if (it == m_index_of_student.end()) {
        if (m_key.has_students()) return {std::nullopt, fmt::format("unknown student '{}'", student_id)};
        // Without a roster every student has the one variant.
        const KeyVariant& only = m_key.variants().front();
        it = m_index_of_student.emplace(std::string(student_id), m_students.size()).first;
        m_students.push_back({Student{std::string(student_id), ""}, &only, std::vector<GradeEntry>(only.items.size())});
    }
    const StudentGrades& grades = m_students[it->second];
    const auto& items = grades.variant->items;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (items[i].id == item_id) return {Slot{it->second, i}, {}};
    }
    return {std::nullopt, fmt::format("student {} has no item '{}'", grades.student.id, item_id)};
}

const std::string* GradeBook::intern(std::string text) {
    if (text.empty()) return nullptr;
    return &*m_texts.insert(std::move(text)).first;
}

void GradeBook::record(const Slot& slot, const CheckResult& result, unsigned line) {
    GradeEntry& e = m_students.at(slot.student).entries.at(slot.item);
    if (e.answered) throw std::logic_error("GradeBook::record: the slot is answered already");
    e.answered = true;
    e.verdict = result.verdict;
    e.score = result.score;
    e.mistake = result.mistake ? intern(*result.mistake) : nullptr;
    e.feedback = intern(feedback_line(result));
    e.line = line;
}

} // namespace qtutor
