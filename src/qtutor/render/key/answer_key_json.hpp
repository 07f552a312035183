#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/render/print/expr_printer.hpp"
#include "qtutor/render/sheet/sheet_documents.hpp"

namespace qtutor {

// What the whole sheet was made from, for the top of the JSON answer key.
struct SheetInfo {
    SheetHeader header;
    std::uint64_t seed = 0;
    std::string difficulty;            // "easy", "medium", "hard"
    std::vector<std::string> sections; // the section selectors, as resolve_sections gives them
    int count_per_section = 0;
    std::vector<SectionPlan> plan;     // a plan file's sections, written as "plan" when there is one
};

// The version of schemas/answer-key.v1.schema.json that the writer follows.
inline constexpr int answer_key_version = 1;

// Writes answer-key.json (schemas/answer-key.v1.schema.json) to a stream one
// variant at a time, so that a sheet of 10,000 students is never held whole.
// The output is deterministic: same inputs, same bytes.
class AnswerKeyWriter {
public:
    // Writes the sheet's fields and opens the list of variants.
    AnswerKeyWriter(std::ostream& out, const SheetInfo& info, const PrintOptions& options = {});

    // Appends one variant with all its items. Throws std::logic_error after
    // finish(), and what answer_key_item throws.
    void add(const SheetVariant& variant);

    // Closes the document; the stream then holds valid JSON. A second call does nothing.
    void finish();

private:
    std::ostream& m_out;
    PrintOptions m_options;
    CheckPolicy m_rules;
    bool m_first = true;
    bool m_finished = false;
};

// One item of the key: id, number, section, kind, points, parameters
// (operands that `qtutor solve KIND OPERANDS...` reads back to the same
// problem), prompt in three syntaxes, solution_json's answer, steps and notes,
// and what a checker needs ("check": shape, components, tolerance,
// accept_negated). Throws std::logic_error like solution_json.
nlohmann::json answer_key_item(const SolvedExercise& item, int number, const PrintOptions& options = {},
                               const CheckPolicy& rules = {});

// How the key's item for this solution wants answers checked (its "check"): the
// sheet's rules (by default 3 significant figures, ±0.1° for angles), with −q
// accepted for the kinds whose answer is a rotation.
CheckPolicy answer_key_policy(const Solution& solution, const CheckPolicy& rules = {});

// The operands of the problem as ASCII texts in the order of its kind's usage
// string (rotate: Q VECTOR or AXIS ANGLE VECTOR, whichever the problem has),
// each readable by the input parser. Throws std::logic_error for a missing operand.
std::vector<std::string> solve_operands(const Problem& problem);

} // namespace qtutor
