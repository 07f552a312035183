#include "qtutor/cli/grade_command.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <unordered_map>
#include <functional>
#include <vector>

#include <fmt/format.h>

#include "qtutor/cli/csv_rows.hpp"
#include "qtutor/cli/output_files.hpp"
#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/render/key/answer_key_reader.hpp"
#include "qtutor/render/report/grade_book.hpp"
#include "qtutor/render/report/grade_report.hpp"
#include "qtutor/render/text/text_width.hpp"

namespace qtutor::cli {

namespace fs = std::filesystem;

namespace {

bool blank(std::string_view text) { return text.find_first_not_of(" \t\r\n") == std::string_view::npos; }

// Writes a file's text to a stream, so that a large grades.csv is never held whole.
using Writer = std::function<void(std::ostream&)>;

fs::path folder_of(const fs::path& path) { return path.parent_path().empty() ? fs::path(".") : path.parent_path(); }

// The output files of a grading, which may lie in different folders: one
// OutputFiles per folder, locked and checked before the work.
class GradeOutputs {
public:
    GradeOutputs(const std::vector<fs::path>& targets, const std::vector<fs::path>& inputs, bool force) {
        for (const fs::path& target : targets) {
            auto& files = m_by_folder[folder_of(target)];
            if (!files) {
                files = std::make_unique<OutputFiles>(folder_of(target), force);
                for (const fs::path& input : inputs) files->protect_input(input);
            }
            files->refuse_existing({target.filename()});
        }
    }

    // Every file staged before any is moved into place; a folder's failing
    // commit undoes the folders committed before it.
    void write(const std::vector<std::pair<fs::path, Writer>>& files) {
        for (const auto& [path, writer] : files) {
            OutputFiles& staged = *m_by_folder.at(folder_of(path));
            std::ofstream file(staged.staged_path(path.filename()), std::ios::binary);
            writer(file);
            file.close();
            if (!file) throw Error(fmt::format("cannot write {}", path.string()));
            staged.adopt(path.filename());
        }
        std::vector<OutputFiles*> done;
        try {
            for (auto& [folder, staged] : m_by_folder) {
                staged->commit();
                done.push_back(staged.get());
            }
        } catch (...) {
            for (OutputFiles* committed : done) committed->undo();
            throw;
        }
    }

private:
    std::map<fs::path, std::unique_ptr<OutputFiles>> m_by_folder;
};

} // namespace

void setup_grade(CLI::App& app, int* status) {
    auto options = std::make_shared<GradeOptions>();
    CLI::App* grade = app.add_subcommand("grade", "Grade a class's answers against an answer key");
    grade->add_option("--key", options->key, "The JSON answer key that qtutor sheet wrote (answer-key.json)")->required();
    grade->add_option("--answers", options->answers, "CSV with the columns student_id,item,answer, one answer a row")
        ->required();
    grade->add_option("--out", options->out, "Where to write grades.csv (default, or -: standard output)");
    grade->add_option("--report", options->report, "Where to write the class report (Markdown)");
    grade->add_flag("--force", options->force, "Overwrite files that exist already");
    add_encoding_option(*grade, options->encoding, "the answers");
    grade->footer("Exit status: 0 every row graded, 1 some rows could not be used (warnings say which), "
                  "2 a bad key or answers file.");
    grade->callback([options, status] { *status = run_grade(*options, std::cout, std::cerr); });
}

int run_grade(const GradeOptions& options, std::ostream& out, std::ostream& err) {
    const std::string out_file = options.out == "-" ? "" : options.out; // "-": standard output, as without --out
    std::vector<fs::path> targets;
    if (!out_file.empty()) targets.emplace_back(out_file);
    if (!options.report.empty()) targets.emplace_back(options.report);
    // Before the work: nothing is lost, no input overwritten.
    refuse_same_files({{"--out", out_file}, {"--report", options.report}, {"--key", options.key},
                       {"--answers", options.answers}});
    GradeOutputs outputs(targets, {options.key, options.answers}, options.force);

    const AnswerKey key = read_answer_key(fs::path(options.key));
    GradeBook book(key);
    const std::string& answers_name = options.answers;
    std::size_t rows = 0;
    std::size_t bad_rows = 0;
    std::size_t graded = 0;
    // The first warnings are shown, the rest counted: a million duplicate rows are not a million lines.
    constexpr std::size_t max_warnings = 20;
    auto warn = [&](unsigned line, const std::string& message) {
        if (++bad_rows > max_warnings) return;
        err << terminal_text(fmt::format("qtutor: warning: {}:{}: {}", answers_name, line, message)) << '\n';
    };
    // Each item solved once however many answer it (every student of a key made
    // without a roster has the same items); bounded, for a roster key's many items.
    // Without steps: checking needs only the answer.
    std::unordered_map<const KeyItem*, CheckableItem> solved;
    auto checkable = [&](const KeyItem& key_item) -> const CheckableItem& {
        if (const auto it = solved.find(&key_item); it != solved.end()) return it->second;
        if (solved.size() >= 256) solved.clear();
        return solved.emplace(&key_item, key.checkable(key_item, WorkedSteps::Omitted)).first->second;
    };
    read_csv_rows<3>(
        options.answers, {"student_id", "item", "answer"},
        [&](unsigned line, CsvFields<3>& fields) {
            ++rows;
            auto& [student_id, item_id, answer] = fields;
            field_to_utf8(student_id, options.encoding, answers_name, line, "student_id");
            field_to_utf8(item_id, options.encoding, answers_name, line, "item");
            field_to_utf8(answer, options.encoding, answers_name, line, "answer");
            if (student_id.empty()) return warn(line, "empty student_id");
            if (item_id.empty()) return warn(line, "empty item");
            const GradeBook::Found found = book.find(student_id, item_id);
            if (!found.slot) return warn(line, found.error);
            const GradeEntry& entry = book.entry(*found.slot);
            if (entry.answered) {
                return warn(line, fmt::format("a second answer of {} to {} (the first, on line {}, counts)", student_id,
                                              item_id, entry.line));
            }
            if (blank(answer)) return; // an empty answer is no answer
            const CheckableItem& item = checkable(book.item(*found.slot));
            book.record(*found.slot, check_answer(item.solution, answer, item.policy()), line);
            ++graded;
        },
        [&](unsigned line, const std::string& message) {
            ++rows;
            warn(line, message);
        });

    std::size_t entries = 0;
    for (const auto& s : book.students()) entries += s.entries.size();
    const std::string summary =
        fmt::format("graded {} answer(s) of {} student(s); {} of {} item(s) unanswered", graded, book.students().size(),
                    entries - graded, entries);
    std::vector<std::pair<fs::path, Writer>> written;
    if (!out_file.empty()) written.emplace_back(out_file, [&](std::ostream& o) { write_grades_csv(o, book); });
    if (!options.report.empty()) {
        written.emplace_back(options.report, [&](std::ostream& o) {
            o << render_grade_report(book, {options.key, options.answers, bad_rows});
        });
    }
    outputs.write(written);
    if (out_file.empty()) write_grades_csv(out, book);
    if (bad_rows > max_warnings) {
        err << fmt::format("qtutor: warning: and {} more row(s) of {} that could not be used\n", bad_rows - max_warnings,
                           answers_name);
    }
    err << fmt::format("qtutor: {}\n", summary);
    if (bad_rows > 0) {
        err << fmt::format("qtutor: {} of {} row(s) of {} could not be used (see the warnings above)\n", bad_rows, rows,
                           answers_name);
        return 1;
    }
    return 0;
}

} // namespace qtutor::cli
