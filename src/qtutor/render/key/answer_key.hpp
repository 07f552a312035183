#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/model/problem.hpp"
#include "qtutor/core/model/solution.hpp"
#include "qtutor/core/model/student.hpp"

namespace qtutor {

// What the key keeps of one item: what is needed to solve it again and to
// judge answers, not its JSON (a key of 10,000 students stays small in memory).
struct KeyItem {
    std::string id;                    // the exercise's id, the same for every student: "product-1"
    int number = 0;                    // its number on the sheet, from 1
    Kind kind = Kind::Parts;
    int points = 1;
    std::vector<std::string> operands; // as `qtutor solve KIND OPERANDS...` reads them
    std::string story;                 // the word problem it is told as (parameters.story), or empty
    CheckPolicy policy;                // from the item's "check"
};

// One variant of the key: its student (none for a sheet made without a roster) and its items.
struct KeyVariant {
    std::optional<Student> student;
    std::vector<KeyItem> items;

    // The item with this id, or nullptr.
    const KeyItem* find_item(std::string_view item_id) const;
};

// Whether a solution is worked out step by step or only its answer computed.
enum class WorkedSteps { Recorded, Omitted };

// An item ready to be checked: its problem solved afresh (the solution's answer
// is the authority; the key's stored answer was only compared with it) and the
// key's policy. `solution.steps` is the worked solution for --show-steps.
struct CheckableItem {
    const KeyItem* item = nullptr;
    Solution solution;

    const Problem& problem() const { return solution.problem; }
    const Answer& expected() const { return solution.answer; }
    const CheckPolicy& policy() const { return item->policy; }
};

// An answer key (schemas/answer-key.v1.schema.json) as read by read_answer_key.
class AnswerKey {
public:
    // A key as read_answer_key makes it: the file's name for messages, its title and variants.
    AnswerKey(std::string file_name, std::string title, std::vector<KeyVariant> variants);

    // The name the key's errors use for the file.
    const std::string& file_name() const { return m_file_name; }
    const std::string& title() const { return m_title; }
    // Every variant in file order; those outside the scope have no items.
    const std::vector<KeyVariant>& variants() const { return m_variants; }
    // Whether the variants have students (a sheet made from a roster).
    bool has_students() const;

    // The variant of the student, or with no id the only variant. Throws Error when
    // the id is unknown, when the key has no students but an id is given, or when
    // the key has several and none is given (each message lists the ids).
    const KeyVariant& variant(const std::optional<std::string>& student_id) const;
    // The variant of the student id, or nullptr.
    const KeyVariant* find_variant(std::string_view student_id) const;

    // The item read back from its operands and solved: with its steps, or only its
    // answer (the solution's steps, given and display then empty; enough to check,
    // and much faster for a grader). Throws Error only for an item the reader did
    // not verify (outside its scope).
    CheckableItem checkable(const KeyItem& item, WorkedSteps steps = WorkedSteps::Recorded) const;

private:
    std::string m_file_name;
    std::string m_title;
    std::vector<KeyVariant> m_variants;
};

} // namespace qtutor
