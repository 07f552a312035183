#pragma once

#include <ostream>
#include <string>
#include <string_view>

#include "qtutor/render/report/grade_book.hpp"

namespace qtutor {

// grades.csv: the header student_id,name,item,kind,verdict,score,points,mistake,feedback,
// then for each student (in the key's order) a row per item of its variant and a
// row with the item TOTAL (score = points earned / points possible). Verdicts are
// those of verdict_name, or "unanswered"; scores have at most two decimals.
void write_grades_csv(std::ostream& out, const GradeBook& book);

// Where the grades came from, for the report's heading.
struct GradeReportInfo {
    std::string key_file;
    std::string answers_file;
    std::size_t bad_rows = 0;
};

// The class report in Markdown: per item (by id, in sheet order) the students
// who got it right, who answered it and who had it, the success rate (right of
// all students) and the most common named mistakes with their counts; per student
// the points earned of the points possible. Throws std::logic_error for a
// mistake key content/mistakes.json lacks.
std::string render_grade_report(const GradeBook& book, const GradeReportInfo& info);

// A number of points or a score with at most two decimals: "2.5", "1", "0.33".
std::string points_text(double value);

} // namespace qtutor
