#pragma once

#include <filesystem>
#include <istream>
#include <optional>
#include <string>

#include "qtutor/render/key/answer_key.hpp"

namespace qtutor {

// Which variants read_answer_key keeps and verifies.
struct AnswerKeyScope {
    // Only this student's variant (its items are solved and compared with the key);
    // the others are checked for form and only their students are kept. Empty: all.
    std::optional<std::string> student;
    // Without a student: only the first variant (enough when the key has one).
    bool first_variant_only = false;
};

// Reads an answer key from a stream, one item at a time (no item's JSON is
// kept), and verifies what the checker uses: the document's schema and version,
// the types and ranges of students, ids, kinds, points, operands and check
// policies, and, for the variants in scope, that the operands read back and
// solve to the stored answer. Throws Error "FILE: PATH: what is wrong" (PATH such
// as variants[2].items[5].answer.value[1]) for a file that is not JSON, is cut
// short, has wrong types or absurd sizes, or was edited by hand; never crashes.
AnswerKey read_answer_key(std::istream& in, const std::string& file_name, const AnswerKeyScope& scope = {});

// As above, from a file. Throws Error naming the file when it cannot be opened.
AnswerKey read_answer_key(const std::filesystem::path& path, const AnswerKeyScope& scope = {});

} // namespace qtutor
