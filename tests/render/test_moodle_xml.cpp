// moodle.xml as Moodle's XML import reads it: parsed with pugixml, every question
// checked for the elements its type needs, every answer and gap against a fresh
// solve() and against the checker `qtutor check` uses.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <pugixml.hpp>

#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/render/sheet/moodle_xml.hpp"
#include "render/moodle_fixtures.hpp"
#include "render/sheet_fixtures.hpp"

namespace qtutor {
namespace {

using testing::expected_tolerance;
using testing::make_variant;
using testing::sample_header;
using testing::write_moodle_bank;

const std::string hostile = "</text>]]><x>&";

std::vector<SheetVariant> class_variants(Difficulty difficulty = Difficulty::Medium, int count = 2) {
    return {make_variant(difficulty, 11, count, Student{"s01", "Ana García"}),
            make_variant(difficulty, 12, count, Student{"s02", "Wei Chen"})};
}

struct Parsed {
    pugi::xml_document doc;
    pugi::xml_parse_result result;
};

std::unique_ptr<Parsed> parse(const std::string& xml) {
    auto p = std::make_unique<Parsed>();
    p->result = p->doc.load_buffer(xml.data(), xml.size(), pugi::parse_default, pugi::encoding_utf8);
    return p;
}

// The text of <parent><text>…</text></parent>, CDATA sections joined.
std::string text_of(const pugi::xml_node& parent) {
    std::string out;
    for (const auto& child : parent.child("text").children()) out += child.value();
    return out;
}

// Whether the <text> child holds its content in CDATA sections only.
bool in_cdata(const pugi::xml_node& parent) {
    const auto text = parent.child("text");
    if (!text.first_child()) return false;
    for (const auto& child : text.children()) {
        if (child.type() != pugi::node_cdata) return false;
    }
    return true;
}

bool same(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max({1.0, std::fabs(a), std::fabs(b)}); }

struct Gap {
    int weight = 0;
    double value = 0;
    double tolerance = 0;
};

// Every {w:NUMERICAL:=value:tolerance~%0%filler:0} of a cloze text, in order
// (the filler is checked in test_moodle_import.cpp).
std::vector<Gap> gaps_of(const std::string& text) {
    static const std::regex gap(
        R"(\{([0-9]*):NUMERICAL:=(-?[0-9]+(?:\.[0-9]+)?):([0-9]+(?:\.[0-9]+)?)~%0%-9\.9999999999999E\+99:0\})");
    std::vector<Gap> out;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), gap); it != std::sregex_iterator(); ++it) {
        out.push_back({std::stoi((*it)[1].str()), std::stod((*it)[2].str()), std::stod((*it)[3].str())});
    }
    return out;
}

// An answer as a student would type it, with the values given, for check_answer.
std::string answer_text(AnswerShape shape, const std::vector<double>& v) {
    std::vector<std::string> t;
    for (const double x : v) t.push_back(fmt::format("{:.12g}", x));
    switch (shape) {
    case AnswerShape::Scalar:
    case AnswerShape::Angle: return t[0];
    case AnswerShape::Quaternion: return fmt::format("[{}, {}, {}, {}]", t[0], t[1], t[2], t[3]);
    case AnswerShape::Vector: return fmt::format("({}, {}, {})", t[0], t[1], t[2]);
    case AnswerShape::Parts: return fmt::format("{}, ({}, {}, {})", t[0], t[1], t[2], t[3]);
    case AnswerShape::AxisAngle: return fmt::format("({}, {}, {}), {}", t[0], t[1], t[2], t[3]);
    case AnswerShape::Matrix:
        return fmt::format("[[{}, {}, {}], [{}, {}, {}], [{}, {}, {}]]", t[0], t[1], t[2], t[3], t[4], t[5], t[6], t[7],
                           t[8]);
    }
    return {};
}

// The policy `qtutor check` applies to a key item made from this solution.
CheckPolicy key_policy(const Solution& s) { return default_check_policy(s.problem.kind); }

// Whether a rotation question asks for −q: q's first nonzero component is negative.
bool expected_sign_flip(const Solution& s) {
    if (!(s.answer.shape == AnswerShape::Quaternion && default_check_policy(s.problem.kind).accept_negated)) return false;
    for (const auto& c : s.answer.values) {
        if (c.sign() != 0) return c.sign() < 0;
    }
    return false;
}

// The non-category questions in document order.
std::vector<pugi::xml_node> questions(const pugi::xml_document& doc) {
    std::vector<pugi::xml_node> out;
    for (const auto& q : doc.child("quiz").children("question")) {
        if (std::string(q.attribute("type").value()) != "category") out.push_back(q);
    }
    return out;
}

TEST(MoodleXml, IsWellFormedWithTheElementsEachQuestionTypeNeeds) {
    const auto variants = class_variants();
    const auto parsed = parse(write_moodle_bank(sample_header(), variants));
    ASSERT_TRUE(parsed->result) << parsed->result.description() << " at " << parsed->result.offset;
    const auto quiz = parsed->doc.child("quiz");
    ASSERT_TRUE(quiz);
    std::set<std::string> names;
    std::size_t count = 0;
    for (const auto& q : quiz.children()) {
        ASSERT_EQ(std::string(q.name()), "question");
        const std::string type = q.attribute("type").value();
        if (type == "category") {
            EXPECT_FALSE(text_of(q.child("category")).empty());
            EXPECT_TRUE(q.child("info"));
            continue;
        }
        ++count;
        ASSERT_TRUE(type == "numerical" || type == "cloze") << type;
        const std::string name = text_of(q.child("name"));
        EXPECT_FALSE(name.empty());
        EXPECT_TRUE(names.insert(name).second) << "duplicate name " << name;
        EXPECT_STREQ(q.child("questiontext").attribute("format").value(), "html");
        EXPECT_STREQ(q.child("generalfeedback").attribute("format").value(), "html");
        // Text with markup is in CDATA.
        EXPECT_TRUE(in_cdata(q.child("questiontext"))) << name;
        EXPECT_TRUE(in_cdata(q.child("generalfeedback"))) << name;
        EXPECT_NE(text_of(q.child("generalfeedback")).find("<strong>Answer:</strong>"), std::string::npos);
        EXPECT_EQ(std::string(q.child_value("hidden")), "0");
        EXPECT_FALSE(std::string(q.child_value("penalty")).empty());
        if (type == "numerical") {
            // The exercise's points (MoodleImport.EachQuestionsMarkIsTheKeysPoints checks the value).
            EXPECT_GT(q.child("defaultgrade").text().as_int(0), 0) << name;
            int full = 0;
            for (const auto& a : q.children("answer")) {
                const int fraction = a.attribute("fraction").as_int(-1);
                EXPECT_GE(fraction, 0);
                EXPECT_LE(fraction, 100);
                if (fraction == 100) ++full;
                EXPECT_FALSE(std::string(a.child_value("text")).empty());
                EXPECT_FALSE(std::string(a.child_value("tolerance")).empty());
                EXPECT_TRUE(a.child("feedback"));
            }
            EXPECT_EQ(full, 1) << name;
            for (const char* tag : {"unitgradingtype", "unitpenalty", "showunits", "unitsleft"}) {
                EXPECT_TRUE(q.child(tag)) << tag;
            }
        } else {
            // A cloze question's answers are its gaps; Moodle sums their weights for the grade.
            EXPECT_FALSE(q.child("answer"));
            EXPECT_FALSE(q.child("defaultgrade"));
            EXPECT_FALSE(gaps_of(text_of(q.child("questiontext"))).empty());
        }
    }
    EXPECT_EQ(count, variants[0].items.size() + variants[1].items.size());
}

TEST(MoodleXml, PutsEachQuestionIntoTheCategoryOfItsSection) {
    const auto variants = class_variants();
    const SheetHeader header = sample_header();
    const auto parsed = parse(write_moodle_bank(header, variants));
    ASSERT_TRUE(parsed->result);
    std::vector<const SolvedExercise*> items;
    for (const auto& v : variants) {
        for (const auto& item : v.items) items.push_back(&item);
    }
    std::string current;
    std::set<std::string> categories;
    std::size_t i = 0;
    for (const auto& q : parsed->doc.child("quiz").children("question")) {
        if (std::string(q.attribute("type").value()) == "category") {
            current = text_of(q.child("category"));
            categories.insert(current);
            continue;
        }
        ASSERT_LT(i, items.size());
        const SectionSpec& s = section(item_section(items[i]->exercise));
        EXPECT_EQ(current, "$course$/top/" + header.title + "/" + s.chapter + " " + s.title);
        ++i;
    }
    std::set<std::string> sections;
    for (const auto* item : items) sections.insert(item_section(item->exercise));
    EXPECT_EQ(categories.size(), sections.size());
}

TEST(MoodleXml, NumericalAnswersAndClozeGapsHoldTheSolvedValuesWithTheCheckersTolerance) {
    for (const Difficulty difficulty : {Difficulty::Easy, Difficulty::Medium, Difficulty::Hard}) {
        const auto variants = class_variants(difficulty, 2);
        const auto parsed = parse(write_moodle_bank(sample_header(), variants));
        ASSERT_TRUE(parsed->result);
        const auto qs = questions(parsed->doc);
        std::size_t i = 0;
        std::size_t clozes = 0;
        std::size_t numericals = 0;
        for (const auto& v : variants) {
            for (const auto& item : v.items) {
                ASSERT_LT(i, qs.size());
                const auto& q = qs[i++];
                const Solution solution = solve(item.exercise.problem); // afresh, not the writer's copy
                // Rotation questions ask for the sign w ≥ 0 (test_moodle_import.cpp checks the rule).
                const bool stated_sign = expected_sign_flip(solution);
                std::vector<Number> expected = solution.answer.values;
                if (stated_sign) {
                    for (auto& x : expected) x = -x;
                }
                const std::string name = text_of(q.child("name"));
                std::vector<double> values;
                std::vector<double> tolerances;
                if (expected.size() == 1) {
                    ++numericals;
                    ASSERT_STREQ(q.attribute("type").value(), "numerical") << name;
                    const auto right = q.find_child_by_attribute("answer", "fraction", "100");
                    values.push_back(std::stod(right.child_value("text")));
                    tolerances.push_back(std::stod(right.child_value("tolerance")));
                } else {
                    ++clozes;
                    ASSERT_STREQ(q.attribute("type").value(), "cloze") << name;
                    const auto gaps = gaps_of(text_of(q.child("questiontext")));
                    ASSERT_EQ(gaps.size(), expected.size()) << name;
                    for (std::size_t k = 0; k < gaps.size(); ++k) {
                        // The checker's weights of the exercise's points: parts count the real part 1/2,
                        // each vector component 1/6; the others each component alike.
                        const bool parts_real = solution.answer.shape == AnswerShape::Parts && k == 0;
                        const int share = solution.answer.shape == AnswerShape::Parts ? (parts_real ? 3 : 1) : 1;
                        const int unit = solution.answer.shape == AnswerShape::Parts ? 6 : static_cast<int>(gaps.size());
                        EXPECT_EQ(gaps[k].weight, item.points / unit * share) << name;
                        values.push_back(gaps[k].value);
                        tolerances.push_back(gaps[k].tolerance);
                    }
                }
                for (std::size_t k = 0; k < expected.size(); ++k) {
                    const double e = expected[k].to_double();
                    EXPECT_TRUE(same(tolerances[k], expected_tolerance(solution)))
                        << name << " component " << k << ": " << tolerances[k];
                    // The decimal written is the value, to far better than the tolerance.
                    EXPECT_NEAR(values[k], e, 1e-9 * std::max(1.0, std::fabs(e))) << name;
                }
                // What Moodle accepts at the edges, `qtutor check` judges alike: 0.9 of the
                // tolerance away counts, 1.5 of it away (on one component) does not.
                const CheckPolicy policy = key_policy(solution);
                std::vector<double> inside;
                for (std::size_t k = 0; k < expected.size(); ++k) {
                    inside.push_back(expected[k].to_double() + 0.9 * tolerances[k]);
                }
                const auto in = check_answer(solution.problem, solution.answer,
                                             answer_text(solution.answer.shape, inside), policy);
                EXPECT_EQ(in.verdict, Verdict::Correct) << name << ": " << answer_text(solution.answer.shape, inside);
                for (std::size_t k = 0; k < expected.size(); ++k) {
                    if (tolerances[k] == 0) continue;
                    std::vector<double> outside = inside;
                    outside[k] = expected[k].to_double() + 1.5 * tolerances[k];
                    const auto out = check_answer(solution.problem, solution.answer,
                                                  answer_text(solution.answer.shape, outside), policy);
                    EXPECT_NE(out.verdict, Verdict::Correct) << name << ": " << answer_text(solution.answer.shape, outside);
                    break;
                }
            }
        }
        EXPECT_EQ(i, qs.size());
        EXPECT_GT(clozes, 0u);
        EXPECT_GT(numericals, 0u);
    }
}

TEST(MoodleXml, MistakeAnswersScoreZeroAndAreWrongForTheChecker) {
    const auto variants = class_variants(Difficulty::Medium, 3);
    const auto parsed = parse(write_moodle_bank(sample_header(), variants));
    ASSERT_TRUE(parsed->result);
    const auto qs = questions(parsed->doc);
    std::size_t i = 0;
    std::size_t mistakes = 0;
    for (const auto& v : variants) {
        for (const auto& item : v.items) {
            const auto& q = qs.at(i++);
            if (std::string(q.attribute("type").value()) != "numerical") continue;
            const Solution solution = solve(item.exercise.problem);
            for (const auto& a : q.children("answer")) {
                if (a.attribute("fraction").as_int() == 100) continue;
                ++mistakes;
                EXPECT_EQ(a.attribute("fraction").as_int(-1), 0);
                EXPECT_TRUE(in_cdata(a.child("feedback")));
                EXPECT_NE(text_of(a.child("feedback")).find("<strong>"), std::string::npos);
                const auto r = check_answer(solution.problem, solution.answer, a.child_value("text"),
                                            key_policy(solution));
                EXPECT_NE(r.verdict, Verdict::Correct) << a.child_value("text");
                EXPECT_TRUE(r.mistake.has_value()) << "the checker names the mistake of " << a.child_value("text");
            }
        }
    }
    EXPECT_GT(mistakes, 0u);
}

TEST(MoodleXml, RotationQuestionsSayWhichSignOfQIsAsked) {
    const auto variant = make_variant(Difficulty::Medium, 5, 2, std::nullopt, {"rotation"});
    const auto parsed = parse(write_moodle_bank(sample_header(), {variant}));
    ASSERT_TRUE(parsed->result);
    const auto qs = questions(parsed->doc);
    ASSERT_FALSE(qs.empty());
    for (const auto& q : qs) {
        EXPECT_NE(text_of(q.child("questiontext")).find("give the one with \\(w \\ge 0\\)"), std::string::npos);
    }
}

TEST(MoodleXml, HostileTitlesAndNamesSurvive) {
    SheetHeader header = sample_header();
    header.title = "Homework " + hostile + " 1/2";
    const auto variant = make_variant(Difficulty::Easy, 3, 1, Student{"id" + hostile, hostile + "\xff\x01 Zoë"},
                                      {"norm", "product"});
    const std::string xml = write_moodle_bank(header, {variant});
    const auto parsed = parse(xml);
    ASSERT_TRUE(parsed->result) << parsed->result.description();
    const auto qs = questions(parsed->doc);
    ASSERT_EQ(qs.size(), variant.items.size());
    const std::string name = text_of(qs[0].child("name"));
    EXPECT_EQ(name.rfind("id" + hostile + " " + hostile + "\uFFFD\uFFFD Zoë: ", 0), 0u) << name;
    const auto category = parsed->doc.child("quiz").find_child_by_attribute("question", "type", "category");
    // Moodle's category paths double a '/' inside a name.
    EXPECT_EQ(text_of(category.child("category")).rfind("$course$/top/Homework <//text>]]><x>& 1//2/", 0), 0u);
    EXPECT_TRUE(in_cdata(category.child("info")));
    EXPECT_NE(text_of(category.child("info")).find("Homework &lt;/text&gt;]]&gt;&lt;x&gt;&amp; 1/2"), std::string::npos);
}

TEST(MoodleXml, CdataSplitsItsEndMarker) {
    for (const std::string text : {"a]]>b", "]]>", "]]]]>>", "x]]>y]]>z", "plain"}) {
        const std::string xml = "<t>" + xml_cdata(text) + "</t>";
        pugi::xml_document doc;
        ASSERT_TRUE(doc.load_string(xml.c_str())) << xml;
        std::string joined;
        for (const auto& child : doc.child("t").children()) {
            EXPECT_EQ(child.type(), pugi::node_cdata);
            joined += child.value();
        }
        EXPECT_EQ(joined, text) << xml;
    }
}

TEST(MoodleXml, NumbersArePlainDecimalsMoodleReads) {
    EXPECT_EQ(moodle_number(std::sqrt(2.0) / 2), "0.707106781187");
    EXPECT_EQ(moodle_number(-14), "-14");
    EXPECT_EQ(moodle_number(0.0005), "0.0005");
    EXPECT_EQ(moodle_number(-0.0), "0");
    EXPECT_EQ(moodle_number(65.905157447889), "65.9051574479");
    EXPECT_EQ(moodle_number(1e-20), "0");
    EXPECT_THROW(moodle_number(std::nan("")), std::logic_error);
}

TEST(MoodleXml, TextIsMadeValidForXml) {
    EXPECT_EQ(xml_valid_text("Zoë\tok\n"), "Zoë\tok\n");
    EXPECT_EQ(xml_valid_text("a\x01" "b"), "a\uFFFD" "b");
    EXPECT_EQ(xml_valid_text("\xff"), "\uFFFD");
    EXPECT_EQ(xml_valid_text("\xc3"), "\uFFFD");             // cut short
    EXPECT_EQ(xml_valid_text("\xed\xa0\x80"), "\uFFFD\uFFFD\uFFFD"); // a surrogate
    EXPECT_EQ(xml_valid_text("\xef\xbf\xbf"), "\uFFFD");     // U+FFFF
    EXPECT_EQ(xml_valid_text("\xf0\x9f\x98\x80"), "\xf0\x9f\x98\x80");
}

TEST(MoodleXml, SameInputsGiveTheSameBytes) {
    const auto variants = class_variants();
    EXPECT_EQ(write_moodle_bank(sample_header(), variants), write_moodle_bank(sample_header(), variants));
}

TEST(MoodleXml, AnEmptyBankIsAWholeDocument) {
    const auto parsed = parse(write_moodle_bank(sample_header(), {}));
    ASSERT_TRUE(parsed->result);
    EXPECT_TRUE(parsed->doc.child("quiz"));
    std::ostringstream out;
    MoodleXmlWriter writer(out, sample_header());
    writer.finish();
    EXPECT_THROW(writer.add(make_variant(Difficulty::Easy, 1, 1)), std::logic_error);
}

} // namespace
} // namespace qtutor
