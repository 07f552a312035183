// `qtutor grade` as a teacher runs it: the real binary on a class's answers to a
// key that `qtutor sheet` wrote, and on a key written by hand.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/render/text/csv_text.hpp"
#include "qtutor/catalog/mistake_catalog.hpp"
#include "support/answer_key_fixture.hpp"
#include "support/answer_text.hpp"
#include "support/run_process.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace qtutor;
using namespace qtutor::testing;

namespace {

using Table = std::vector<std::vector<std::string>>;

// An RFC 4180 reader, written independently of the program's writer: quoted
// fields may hold commas, doubled quotes and line breaks.
Table parse_csv(const std::string& text) {
    Table rows;
    std::vector<std::string> row;
    std::string field;
    bool quoted = false;
    bool field_started = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                field += c;
            }
        } else if (c == '"' && !field_started) {
            quoted = true;
            field_started = true;
        } else if (c == ',') {
            row.push_back(field);
            field.clear();
            field_started = false;
        } else if (c == '\n' || c == '\r') {
            if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
            row.push_back(field);
            rows.push_back(row);
            row.clear();
            field.clear();
            field_started = false;
        } else {
            field += c;
            field_started = true;
        }
    }
    if (field_started || !row.empty()) {
        row.push_back(field);
        rows.push_back(row);
    }
    return rows;
}

ProcessResult grade(std::vector<std::string> args) {
    args.insert(args.begin(), "grade");
    return run_process(QTUTOR_BINARY, args);
}

std::string contains_message(const std::string& text, const std::string& part) {
    return text.find(part) == std::string::npos ? "'" + part + "' not in:\n" + text : "";
}

#define EXPECT_CONTAINS(text, part) EXPECT_EQ(contains_message((text), (part)), "")

const std::vector<std::string> header{"student_id", "name", "item", "kind", "verdict", "score", "points", "mistake", "feedback"};

// The row of grades.csv for the student and item.
std::vector<std::string> row_of(const Table& table, const std::string& student, const std::string& item) {
    for (const auto& row : table) {
        if (row.size() == header.size() && row[0] == student && row[2] == item) return row;
    }
    ADD_FAILURE() << "no row for " << student << " " << item;
    return std::vector<std::string>(header.size());
}

std::string csv_quoted(const std::string& text) {
    std::string out = "\"";
    for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

// The class: three students, a product and a norm each, two points an exercise.
struct Class {
    fs::path folder;
    fs::path key;
    Problem product_s2;
    std::string norm_kind;
};

const std::string tricky_name = "Wei \"W\" Chen, Jr.";

Class make_class(const std::string& name) {
    Class c;
    c.folder = fresh_folder(name);
    const fs::path roster =
        write_text(c.folder / "roster.csv", "id,name\ns1,Ana\ns2," + csv_quoted(tricky_name) + "\ns3,Zo\u00EB\n");
    c.key = make_key(c.folder / "sheet", {"--students", roster.string(), "--sections", "product,norm", "--count", "1",
                                          "--points", "2", "--seed", "21"});
    c.product_s2 = item_problem(key_item(c.key, "product-1", "s2"));
    c.norm_kind = key_item(c.key, "norm-1", "s3")["kind"].get<std::string>();
    return c;
}

std::string right_answer(const fs::path& key, const std::string& item, const std::string& student) {
    const Answer a = solve(item_problem(key_item(key, item, student))).answer;
    return answer_text(a.shape, a.values);
}

} // namespace

TEST(GradeCommand, GradesAClassAndReportsBadRowsWithTheirLines) {
    const Class c = make_class("grade-class");
    const Quaternion& q1 = c.product_s2.quaternions.at(0);
    const Quaternion& q2 = c.product_s2.quaternions.at(1);
    const Quaternion reversed = q2 * q1;
    const Quaternion right = q1 * q2;
    const std::string reversed_text = answer_text(AnswerShape::Quaternion, {reversed.w, reversed.x, reversed.y, reversed.z});
    const Answer norm_s3 = solve(item_problem(key_item(c.key, "norm-1", "s3"))).answer;

    const std::string answers = "student_id,item,answer\n"                                          // 1
                                "s1,product-1," + csv_quoted(right_answer(c.key, "product-1", "s1")) + "\n" // 2
                                "s1,norm-1," + csv_quoted(right_answer(c.key, "norm-1", "s1")) + "\n"       // 3
                                "s2,product-1," + csv_quoted(reversed_text) + "\n"                          // 4
                                "s2,norm-1,\"[1, \"\"2\"\"\"\n"                                              // 5
                                "s3,norm-1," + csv_quoted(answer_text(norm_s3.shape, {norm_s3.values[0] + Number(1)})) + "\n" // 6
                                "s1,frobnicate-1,3\n"                                                       // 7
                                "s9,norm-1,3\n"                                                             // 8
                                "s1,product-1,\"[1, 2, 3, 4]\"\n"                                           // 9
                                "s3,\"product-1,[1, 2\n"                                                    // 10
                                "\n"                                                                        // 11
                                "s3,product-1,\n";                                                          // 12
    const fs::path answers_csv = write_text(c.folder / "answers.csv", answers);
    const fs::path grades_csv = c.folder / "out" / "grades.csv";
    const fs::path report_md = c.folder / "report.md";
    const auto r = grade({"--key", c.key.string(), "--answers", answers_csv.string(), "--out", grades_csv.string(),
                          "--report", report_md.string()});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(r.out, "");
    const std::string where = "qtutor: warning: " + answers_csv.string() + ":";
    EXPECT_CONTAINS(r.err, where + "7: student s1 has no item 'frobnicate-1'\n");
    EXPECT_CONTAINS(r.err, where + "8: unknown student 's9'\n");
    EXPECT_CONTAINS(r.err, where + "9: a second answer of s1 to product-1 (the first, on line 2, counts)\n");
    EXPECT_CONTAINS(r.err, where + "10: a quoted field is not closed");
    EXPECT_CONTAINS(r.err, "qtutor: graded 5 answer(s) of 3 student(s); 1 of 6 item(s) unanswered\n");
    EXPECT_CONTAINS(r.err, "qtutor: 4 of 10 row(s) of " + answers_csv.string() + " could not be used (see the warnings above)\n");

    const Table table = parse_csv(read_text(grades_csv));
    ASSERT_EQ(table.size(), 1U + 3 * 3); // header, then two items and a total per student
    EXPECT_EQ(table[0], header);
    EXPECT_EQ(row_of(table, "s1", "product-1"),
              (std::vector<std::string>{"s1", "Ana", "product-1", "product", "correct", "1", "2", "", ""}));
    EXPECT_EQ(row_of(table, "s1", "norm-1")[4], "correct");
    EXPECT_EQ(row_of(table, "s1", "TOTAL"),
              (std::vector<std::string>{"s1", "Ana", "TOTAL", "", "", "1", "4", "", "4 of 4 points"}));

    // q₂q₁ keeps the real part of q₁q₂, but that component is right by the mistake's own
    // rule: the answer earns nothing, and the feedback says why.
    ASSERT_NE(reversed, right);
    const std::string points = "0";
    const auto order = row_of(table, "s2", "product-1");
    EXPECT_EQ(order[1], tricky_name); // commas and quotes come back as written
    EXPECT_EQ(order[4], "incorrect");
    EXPECT_EQ(order[5], "0");
    EXPECT_EQ(order[6], points);
    EXPECT_EQ(order[7], "product.order");
    EXPECT_EQ(order[8], "Product in the wrong order: " + std::string(mistake_text("product.order").feedback) + " " +
                            std::string(mistake_text("mistake_no_credit").feedback));
    const auto invalid = row_of(table, "s2", "norm-1");
    EXPECT_EQ(invalid[4], "invalid");
    EXPECT_EQ(invalid[6], "0");
    EXPECT_EQ(invalid[8].rfind("Cannot be read: ", 0), 0U) << invalid[8];
    EXPECT_EQ(row_of(table, "s2", "TOTAL")[6], points);
    EXPECT_EQ(row_of(table, "s2", "TOTAL")[8], points + " of 4 points");
    EXPECT_EQ(row_of(table, "s3", "product-1"),
              (std::vector<std::string>{"s3", "Zo\u00EB", "product-1", "product", "unanswered", "0", "0", "", "No answer."}));
    EXPECT_EQ(row_of(table, "s3", "norm-1"),
              (std::vector<std::string>{"s3", "Zo\u00EB", "norm-1", c.norm_kind, "incorrect", "0", "0", "", "Wrong: value."}));
    EXPECT_EQ(row_of(table, "s3", "TOTAL")[8], "0 of 4 points");

    const std::string report = read_text(report_md);
    EXPECT_CONTAINS(report, "| product-1 | product | 1 | 2 | 3 | 33% | Product in the wrong order (product.order) ×1 |\n");
    EXPECT_CONTAINS(report, "| norm-1 | " + c.norm_kind + " | 1 | 3 | 3 | 33% | – |\n");
    EXPECT_CONTAINS(report, "| s1 | Ana | 4 | 4 | 2 of 2 |\n");
    EXPECT_CONTAINS(report, "| s2 | Wei \"W\" Chen, Jr. | " + points + " | 4 | 2 of 2 |\n");
    EXPECT_CONTAINS(report, "| s3 | Zo\u00EB | 0 | 4 | 1 of 2 |\n");
    EXPECT_CONTAINS(report, "4 answer row(s) could not be used");
}

TEST(GradeCommand, AKeyWithoutARosterTakesItsStudentsFromTheAnswers) {
    const fs::path folder = fresh_folder("grade-anonymous");
    const fs::path key = write_text(folder / "key.json", hand_written_key());
    const fs::path answers = write_text(folder / "answers.csv",
                                        "item,answer,student_id,comment\n"
                                        "product-1,\"[4, 3, 4, 7]\",a1,columns in any order\n"
                                        "product-1,4 + 7i + 4j + 3k,a2,\n");
    const auto r = grade({"--key", key.string(), "--answers", answers.string()});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "qtutor: graded 2 answer(s) of 2 student(s); 0 of 2 item(s) unanswered\n");
    const Table table = parse_csv(r.out);
    ASSERT_EQ(table.size(), 5U);
    EXPECT_EQ(table[1], (std::vector<std::string>{"a1", "", "product-1", "product", "correct", "1", "2", "", ""}));
    EXPECT_EQ(table[2], (std::vector<std::string>{"a1", "", "TOTAL", "", "", "1", "2", "", "2 of 2 points"}));
    EXPECT_EQ(table[3][0], "a2");
    // w and y are right only by the wrong order's rule: no credit.
    EXPECT_EQ(table[3][4], "incorrect");
    EXPECT_EQ(table[3][5], "0");
    EXPECT_EQ(table[3][6], "0");
    EXPECT_EQ(table[3][7], "product.order");
    EXPECT_EQ(table[4], (std::vector<std::string>{"a2", "", "TOTAL", "", "", "0", "0", "", "0 of 2 points"}));
}

TEST(GradeCommand, BadKeysAndAnswersFilesStopWithExitStatus2) {
    const fs::path folder = fresh_folder("grade-bad");
    const fs::path key = write_text(folder / "key.json", hand_written_key());
    const fs::path answers = write_text(folder / "answers.csv", "student_id,item,answer\na1,product-1,\"[1, 1, 1, 1]\"\n");

    const fs::path broken = write_text(folder / "broken.json", hand_written_key().substr(0, 100));
    const auto bad_key = grade({"--key", broken.string(), "--answers", answers.string()});
    EXPECT_EQ(bad_key.status, 2);
    EXPECT_EQ(line_count(bad_key.err), 1) << bad_key.err;
    EXPECT_CONTAINS(bad_key.err, "qtutor: error: " + broken.string() + ": ");

    const fs::path no_column = write_text(folder / "no-column.csv", "student,item,answer\na1,product-1,1\n");
    const auto columns = grade({"--key", key.string(), "--answers", no_column.string()});
    EXPECT_EQ(columns.status, 2);
    EXPECT_EQ(line_count(columns.err), 1) << columns.err;
    EXPECT_CONTAINS(columns.err, "student_id");

    const auto absent = grade({"--key", key.string(), "--answers", (folder / "absent.csv").string()});
    EXPECT_EQ(absent.status, 2);
    EXPECT_EQ(absent.err, "qtutor: error: " + (folder / "absent.csv").string() + ": no such file\n");

    // Existing files are kept without --force, and nothing is written.
    const fs::path grades = write_text(folder / "grades.csv", "the teacher's own grades");
    const auto kept = grade({"--key", key.string(), "--answers", answers.string(), "--out", grades.string(), "--report",
                             (folder / "report.md").string()});
    EXPECT_EQ(kept.status, 2);
    EXPECT_CONTAINS(kept.err, "exists already (use --force to overwrite)");
    EXPECT_EQ(read_text(grades), "the teacher's own grades");
    EXPECT_FALSE(fs::exists(folder / "report.md"));
    const auto forced = grade({"--key", key.string(), "--answers", answers.string(), "--out", grades.string(), "--force"});
    EXPECT_EQ(forced.status, 0) << forced.err;
    EXPECT_EQ(parse_csv(read_text(grades)).at(1).at(4), "incorrect");
}

TEST(GradeCommand, CsvFieldsRoundTrip) {
    for (const std::string text : {"plain", "a, b", "say \"hi\"", "two\nlines", "crlf\r\nend", " lead", "trail ", "",
                                   "\"", ",\",\n", "\u221A2/2"}) {
        const Table t = parse_csv(csv_record({text, "next"}));
        ASSERT_EQ(t.size(), 1U) << text;
        EXPECT_EQ(t[0], (std::vector<std::string>{text, "next"})) << text;
    }
    EXPECT_EQ(csv_field("plain"), "plain");
    EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
}

// The grading run the README shows: examples/answers.csv against the sheet it documents.
TEST(GradeCommand, TheReadmeExampleGivesWhatTheReadmeShows) {
    const fs::path examples = fs::path(QTUTOR_TEST_DATA_DIR) / ".." / ".." / "examples";
    const fs::path folder = fresh_folder("grade-readme");
    const fs::path key = make_key(folder / "class", {"--students", (examples / "roster.csv").string(), "--sections",
                                                     "product,norm,rotation", "--count", "1", "--seed", "7"});
    const fs::path answers = examples / "answers.csv";
    const auto r = grade({"--key", key.string(), "--answers", answers.string(), "--out", (folder / "grades.csv").string(),
                          "--report", (folder / "report.md").string()});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, "qtutor: warning: " + answers.string() + ":13: unknown student 's05'\n"
                     "qtutor: graded 11 answer(s) of 4 student(s); 1 of 12 item(s) unanswered\n"
                     "qtutor: 1 of 12 row(s) of " + answers.string() + " could not be used (see the warnings above)\n");
    const Table table = parse_csv(read_text(folder / "grades.csv"));
    EXPECT_EQ(row_of(table, "s01", "product-1")[7], "product.order");
    // Each kind's own points: a product 8, a norm 2, a rotation quaternion 8.
    EXPECT_EQ(row_of(table, "s01", "product-1")[6], "0"); // right only by the mistake's rule
    EXPECT_EQ(row_of(table, "s01", "TOTAL")[8], "10 of 18 points");
    EXPECT_EQ(row_of(table, "s02", "norm-1")[7], "norm.is_length");
    EXPECT_EQ(row_of(table, "s03", "product-1")[4], "invalid");
    EXPECT_EQ(row_of(table, "s03", "rotation-1")[4], "unanswered");
    EXPECT_EQ(row_of(table, "s04", "rotation-1")[7], "rotation.full_angle");
    const std::string report = read_text(folder / "report.md");
    EXPECT_CONTAINS(report, "| product-1 | product | 2 | 4 | 4 | 50% | Product in the wrong order (product.order) ×1 |\n");
    EXPECT_CONTAINS(report, "| rotation-1 | rotation | 2 | 3 | 4 | 50% | θ instead of θ/2 (rotation.full\\_angle) ×1 |\n");
    EXPECT_CONTAINS(report, "| s02 | Wei Chen | 16 | 18 | 3 of 3 |\n");
    // The check the README shows: Ana's product in the wrong order.
    const auto check = run_process(QTUTOR_BINARY, {"check", "--key", key.string(), "--student", "s01", "--item", "product-1",
                                                   "--answer", "[-38, 58, -113, -69]"});
    EXPECT_EQ(check.status, 1);
    EXPECT_EQ(check.out, "Read as: q\u2081q\u2082 = [\u221238, 58, \u2212113, \u221269]\n"
                         "Verdict: incorrect\n"
                         "Score: 0/4 (0)\n"
                         "Components: w \u2713 (no credit), x \u2717, y \u2717, z \u2717\n"
                         "Mistake: Product in the wrong order\n"
                         "  This is q\u2082q\u2081, not q\u2081q\u2082. The quaternion product is not commutative: in [a\u2081a\u2082 \u2212\n"
                         "  v\u20D7\u2081 \u2022 v\u20D7\u2082, a\u2081v\u20D7\u2082 + a\u2082v\u20D7\u2081 + v\u20D7\u2081 \u00D7 v\u20D7\u2082] the cross product is v\u20D7\u2081 \u00D7 v\u20D7\u2082, in that order.\n"
                         "Note: No credit for what the mistake gets right\n"
                         "  The components this mistake also gets right earn no credit.\n");
}
