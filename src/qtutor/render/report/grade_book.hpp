#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/model/student.hpp"
#include "qtutor/render/key/answer_key.hpp"

namespace qtutor {

// What one student got for one item of the key.
struct GradeEntry {
    bool answered = false;
    Verdict verdict = Verdict::Invalid; // only when answered
    double score = 0;                   // 0..1
    const std::string* mistake = nullptr;  // the named mistake's key, or null
    const std::string* feedback = nullptr; // feedback_line of the result, or null for none
    unsigned line = 0;                     // where the answer came from (its line in the answers file)
};

// One student's row of the grade book. The student comes from the key's roster,
// or, for a key made without a roster (every student got the same sheet), is
// first seen in the answers (and has no name).
struct StudentGrades {
    Student student;
    const KeyVariant* variant = nullptr;
    std::vector<GradeEntry> entries; // one per item of the variant, in its order
};

// The grades of a class while the answers stream in: one small entry per student
// and item of the key, whatever the number of answer rows. Feedback texts and
// mistake keys are stored once each, however many students share them.
class GradeBook {
public:
    explicit GradeBook(const AnswerKey& key);

    // Where an answer of the student to the item goes: (student index, item index).
    struct Slot {
        std::size_t student = 0;
        std::size_t item = 0;
    };

    // The slot of (student id, item id), or a message saying why there is none:
    // "unknown student 'x'", "student s01 has no item 'y'". For a key without a
    // roster, a new student id gets a fresh row of entries.
    struct Found {
        std::optional<Slot> slot;
        std::string error;
    };
    Found find(std::string_view student_id, std::string_view item_id);

    // What is recorded in a slot that find gave, and the key's item it belongs to.
    const GradeEntry& entry(const Slot& slot) const { return m_students[slot.student].entries[slot.item]; }
    const KeyItem& item(const Slot& slot) const { return m_students[slot.student].variant->items[slot.item]; }

    // Records the checked answer, read from `line` of the answers, in its slot. Throws
    // std::logic_error when the slot is answered already (callers report duplicates first).
    void record(const Slot& slot, const CheckResult& result, unsigned line);

    // Every student so far, in the key's order (without a roster: as first seen), and the key.
    const std::vector<StudentGrades>& students() const { return m_students; }
    const AnswerKey& key() const { return m_key; }

private:
    const std::string* intern(std::string text);

    const AnswerKey& m_key;
    std::vector<StudentGrades> m_students;
    std::map<std::string, std::size_t, std::less<>> m_index_of_student;
    std::set<std::string, std::less<>> m_texts;
};

} // namespace qtutor
