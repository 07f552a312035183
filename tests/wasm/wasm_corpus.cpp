// Writes the requests the WebAssembly module is held to, with the native answer to
// each, one JSON object a line: {"request": TEXT, "response": TEXT}. The requests
// check answers of every section and level (right, rounded, wrong, the common
// mistakes, unreadable), read some (with the item, and with its kind alone), show the steps of each item and draw practice
// exercises; the responses come from web::call compiled natively, the function the
// module exports. compare_with_native.js replays them through the module.
//   wasm_corpus OUT.jsonl
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/core/check/mistakes.hpp"
#include "qtutor/core/generate/solved_exercises.hpp"
#include "qtutor/render/key/answer_key_json.hpp"
#include "qtutor/wasm/web_api.hpp"

namespace {

using nlohmann::json;
using namespace qtutor;

constexpr int seeds = 12;
constexpr int count_per_section = 2;

// The values written as a student of this shape would, each with `digits` significant figures.
std::string written(AnswerShape shape, const std::vector<double>& v, int digits) {
    auto n = [&](std::size_t i) { return fmt::format("{:.{}g}", v.at(i), digits); };
    switch (shape) {
    case AnswerShape::Scalar: return n(0);
    case AnswerShape::Angle: return n(0) + "°";
    case AnswerShape::Quaternion: return fmt::format("[{}, {}, {}, {}]", n(0), n(1), n(2), n(3));
    case AnswerShape::Vector: return fmt::format("({}, {}, {})", n(0), n(1), n(2));
    case AnswerShape::Parts: return fmt::format("{}, ({}, {}, {})", n(0), n(1), n(2), n(3));
    case AnswerShape::AxisAngle: return fmt::format("({}, {}, {}), {}°", n(0), n(1), n(2), n(3));
    case AnswerShape::Matrix:
        return fmt::format("[[{}, {}, {}], [{}, {}, {}], [{}, {}, {}]]", n(0), n(1), n(2), n(3), n(4), n(5), n(6), n(7),
                           n(8));
    }
    return "";
}

std::vector<double> doubles(const std::vector<Number>& values) {
    std::vector<double> out;
    for (const Number& n : values) out.push_back(n.to_double());
    return out;
}

// Texts no reader accepts, or of a shape no item of the kind expects.
const std::vector<std::string> unreadable = {"",          "[1, 2",    "hello",    "[1, 2, 3, 4, 5]", "1/0",
                                             "√",         "[1,, 2]",  "((1, 2)",  "(1, 2, 3)",       "[1, 2, 3, 4]",
                                             "2 + + 3i",  "1e999999", "[[1, 2]]", "45 rad deg",      "a = "};

class Corpus {
public:
    explicit Corpus(std::ostream& out) : m_out(out) {}

    void add(const json& request) {
        const std::string text = request.dump();
        m_out << json{{"request", text}, {"response", web::call(text)}}.dump() << '\n';
        ++m_count;
    }
    int count() const { return m_count; }

private:
    std::ostream& m_out;
    int m_count = 0;
};

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: wasm_corpus OUT.jsonl\n";
        return 2;
    }
    std::ofstream out(argv[1], std::ios::binary);
    Corpus corpus(out);
    const GeneratorSpec& spec = generator_spec();
    std::vector<std::string> sections;
    for (const SectionSpec& section : spec.sections) sections.push_back(section.slug);
    std::size_t next_unreadable = 0;
    for (const Difficulty difficulty : {Difficulty::Easy, Difficulty::Medium, Difficulty::Hard}) {
        for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
            const auto items = solved_exercises(sections, count_per_section, difficulty, spec, seed);
            int number = 1;
            for (const SolvedExercise& solved : items) {
                const json item = answer_key_item(solved, number++);
                const Answer& right = solved.solution.answer;
                const std::vector<double> values = doubles(right.values);
                std::vector<std::string> answers = {item.at("answer").at("ascii").get<std::string>(),
                                                    item.at("answer").at("text").get<std::string>(),
                                                    written(right.shape, values, 6), written(right.shape, values, 3),
                                                    written(right.shape, values, 2)};
                std::vector<double> off = values;
                off.front() += 1;
                answers.push_back(written(right.shape, off, 6));
                std::vector<double> negated = values;
                for (double& x : negated) x = -x;
                answers.push_back(written(right.shape, negated, 4));
                for (const Mistake& mistake : common_mistakes(solved.solution.problem, right)) {
                    answers.push_back(written(mistake.shape, doubles(mistake.values), 6));
                }
                for (int i = 0; i < 2; ++i) answers.push_back(unreadable[next_unreadable++ % unreadable.size()]);

                for (std::size_t i = 0; i < answers.size(); ++i) {
                    corpus.add({{"call", "check"}, {"item", item}, {"answer", answers[i]}});
                    if (i % 4 == 0) corpus.add({{"call", "read"}, {"item", item}, {"answer", answers[i]}});
                    if (i % 4 == 1) corpus.add({{"call", "read_answer"}, {"kind", item.at("kind")}, {"answer", answers[i]}});
                }
                if (seed <= 2) corpus.add({{"call", "steps"}, {"item", item}});
            }
            for (const std::string& section : sections) {
                if (seed <= 2) {
                    corpus.add({{"call", "practice"}, {"sections", section},
                                {"difficulty", std::string(difficulty_name(difficulty))}, {"seed", seed * 1000}});
                }
            }
        }
    }
    // What the API refuses, each with its one line.
    corpus.add({{"call", "check"}, {"answer", "1"}});
    corpus.add({{"call", "frobnicate"}});
    corpus.add({{"call", "read_answer"}, {"kind", "frobnicate"}, {"answer", "1"}});
    corpus.add({{"call", "read_answer"}, {"answer", "1"}});
    corpus.add({{"call", "check"}, {"item", {{"id", "x"}}}, {"answer", "1"}});
    corpus.add({{"call", "practice"}, {"sections", "nowhere"}, {"difficulty", "easy"}, {"seed", 1}});
    corpus.add({{"call", "practice"}, {"sections", "norm"}, {"difficulty", "easy"}, {"seed", "18446744073709551615"}});
    out.close();
    if (!out) {
        std::cerr << "wasm_corpus: cannot write " << argv[1] << '\n';
        return 1;
    }
    std::cout << "wasm_corpus: " << corpus.count() << " requests in " << argv[1] << '\n';
    return 0;
}
