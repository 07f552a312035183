#include "qtutor/render/report/grade_report.hpp"

#include <algorithm>
#include <map>
#include <vector>

#include <fmt/format.h>

#include "qtutor/core/model/kind.hpp"

#include "qtutor/render/report/check_report.hpp"
#include "qtutor/render/text/csv_text.hpp"
#include "qtutor/render/text/markdown_text.hpp"
#include "qtutor/catalog/mistake_catalog.hpp"

namespace qtutor {

namespace {

constexpr std::size_t mistakes_shown = 3;

// One item id across the class: the same id is the same exercise for every student.
struct ItemStats {
    std::string id;
    std::vector<std::string> kinds; // in order of appearance: a section may draw several
    std::size_t students = 0;
    std::size_t answered = 0;
    std::size_t correct = 0;
    std::map<std::string, std::size_t> mistakes;
};

std::vector<ItemStats> item_stats(const GradeBook& book) {
    std::vector<ItemStats> stats;
    std::map<std::string, std::size_t, std::less<>> index;
    for (const auto& grades : book.students()) {
        for (std::size_t i = 0; i < grades.entries.size(); ++i) {
            const KeyItem& item = grades.variant->items[i];
            auto it = index.find(item.id);
            if (it == index.end()) {
                it = index.emplace(item.id, stats.size()).first;
                stats.push_back({item.id, {}, 0, 0, 0, {}});
            }
            ItemStats& s = stats[it->second];
            const std::string kind(kind_info(item.kind).name);
            if (std::find(s.kinds.begin(), s.kinds.end(), kind) == s.kinds.end()) s.kinds.push_back(kind);
            const GradeEntry& e = grades.entries[i];
            ++s.students;
            if (e.answered) ++s.answered;
            if (e.answered && e.verdict == Verdict::Correct) ++s.correct;
            if (e.mistake) ++s.mistakes[*e.mistake];
        }
    }
    return stats;
}

std::string percent(std::size_t part, std::size_t whole) {
    if (whole == 0) return "–";
    return fmt::format("{}%", (200 * part + whole) / (2 * whole)); // rounded half up
}

std::string joined(const std::vector<std::string>& words) {
    std::string out;
    for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
    return out;
}

std::string most_common_mistakes(const ItemStats& s) {
    std::vector<std::pair<std::string, std::size_t>> sorted(s.mistakes.begin(), s.mistakes.end());
    // Most frequent first; ties in key order, so that the report is the same on every run.
    std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    std::string out;
    for (std::size_t i = 0; i < sorted.size() && i < mistakes_shown; ++i) {
        out += fmt::format("{}{} ({}) ×{}", i == 0 ? "" : "; ", mistake_text(sorted[i].first).name, sorted[i].first,
                           sorted[i].second);
    }
    return out.empty() ? "–" : markdown_inline_text(out);
}

struct Totals {
    double earned = 0;
    int possible = 0;
};

Totals totals(const StudentGrades& grades) {
    Totals t;
    for (std::size_t i = 0; i < grades.entries.size(); ++i) {
        const int points = grades.variant->items[i].points;
        t.possible += points;
        if (grades.entries[i].answered) t.earned += grades.entries[i].score * points;
    }
    return t;
}

} // namespace

std::string points_text(double value) { return score_decimal(value); }

void write_grades_csv(std::ostream& out, const GradeBook& book) {
    out << csv_record({"student_id", "name", "item", "kind", "verdict", "score", "points", "mistake", "feedback"});
    for (const auto& grades : book.students()) {
        const Student& student = grades.student;
        for (std::size_t i = 0; i < grades.entries.size(); ++i) {
            const KeyItem& item = grades.variant->items[i];
            const GradeEntry& e = grades.entries[i];
            const std::string_view kind = kind_info(item.kind).name;
            if (!e.answered) {
                out << csv_record({student.id, student.name, item.id, kind, "unanswered", "0", "0", "", "No answer."});
                continue;
            }
            out << csv_record({student.id, student.name, item.id, kind, verdict_name(e.verdict), score_decimal(e.score),
                               points_text(e.score * item.points), e.mistake ? std::string_view(*e.mistake) : "",
                               e.feedback ? std::string_view(*e.feedback) : ""});
        }
        const Totals t = totals(grades);
        const double fraction = t.possible == 0 ? 0.0 : t.earned / t.possible;
        out << csv_record({student.id, student.name, "TOTAL", "", "", score_decimal(fraction), points_text(t.earned), "",
                           fmt::format("{} of {} points", points_text(t.earned), t.possible)});
    }
}

std::string render_grade_report(const GradeBook& book, const GradeReportInfo& info) {
    const auto& students = book.students();
    std::string out = fmt::format("# Class report: {}\n\n", markdown_inline_text(book.key().title()));
    out += fmt::format("Key: {}; answers: {}; {} student(s).", markdown_inline_text(info.key_file),
                       markdown_inline_text(info.answers_file), students.size());
    if (info.bad_rows > 0) out += fmt::format(" {} answer row(s) could not be used (see the warnings).", info.bad_rows);
    out += "\n\n## Items\n\n";
    out += "Success rate: the students who got the item right, of all students who had it.\n\n";
    out += "| Item | Kind | Correct | Answered | Students | Success rate | Most common mistakes |\n";
    out += "|---|---|---:|---:|---:|---:|---|\n";
    for (const auto& s : item_stats(book)) {
        out += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", markdown_inline_text(s.id), joined(s.kinds),
                           s.correct, s.answered, s.students, percent(s.correct, s.students), most_common_mistakes(s));
    }
    out += "\n## Students\n\n";
    out += "| Student | Name | Points | Out of | Answered |\n";
    out += "|---|---|---:|---:|---:|\n";
    for (const auto& grades : students) {
        const Totals t = totals(grades);
        const auto answered = std::count_if(grades.entries.begin(), grades.entries.end(),
                                            [](const GradeEntry& e) { return e.answered; });
        out += fmt::format("| {} | {} | {} | {} | {} of {} |\n", markdown_inline_text(grades.student.id),
                           markdown_inline_text(grades.student.name), points_text(t.earned), t.possible, answered,
                           grades.entries.size());
    }
    return out;
}

} // namespace qtutor
