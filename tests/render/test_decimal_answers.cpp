// Decimals in, decimals out: every kind's --help example with each of its
// integers replaced by a random three-decimal number, read as a user types it,
// solved, and its answer printed as `qtutor solve` prints it. The answer line
// holds decimals only (no fraction bar, no root), each equal to the exact value:
// digit for digit where the value terminates, rounded to the stated places elsewhere.
#include <cmath>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/input/problem_reader.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/render/print/answer_display.hpp"
#include "qtutor/render/print/expr_printer.hpp"

using namespace qtutor;

namespace {

constexpr int variants_per_kind = 200;

// The example's operands with every run of digits replaced by d.ddd (never 0.000).
std::vector<std::string> decimal_operands(std::string_view example, std::mt19937_64& engine) {
    const auto three_decimals = [&] {
        const std::uint64_t v = 1 + engine() % 9999; // 0.001 … 9.999
        return std::to_string(v / 1000) + "." + std::to_string(1000 + v % 1000).substr(1);
    };
    std::vector<std::string> operands;
    std::string current;
    for (std::size_t i = 0; i <= example.size(); ++i) {
        if (i == example.size() || example[i] == ' ') {
            if (!current.empty()) operands.push_back(current);
            current.clear();
        } else if (std::isdigit(static_cast<unsigned char>(example[i]))) {
            while (i + 1 < example.size() && std::isdigit(static_cast<unsigned char>(example[i + 1]))) ++i;
            current += three_decimals();
        } else {
            current += example[i];
        }
    }
    return operands;
}

// The numbers of a printed answer line (ASCII minus), in order, with where each begins.
struct PrintedNumber {
    std::string text;
    std::size_t position;
};
std::vector<PrintedNumber> printed_numbers(const std::string& line) {
    std::vector<PrintedNumber> numbers;
    const std::regex number(R"(-?[0-9]+(\.[0-9]+)?)");
    for (auto it = std::sregex_iterator(line.begin(), line.end(), number); it != std::sregex_iterator(); ++it) {
        numbers.push_back({it->str(), static_cast<std::size_t>(it->position())});
    }
    return numbers;
}

} // namespace

TEST(DecimalAnswers, EveryKindAnswersInDecimalsEqualToTheExactValue) {
    std::mt19937_64 engine(2026);
    PrintOptions options;
    options.decimal_numbers = true;
    options.decimals = 6;
    for (const KindInfo& info : all_kinds()) {
        if (info.kind == Kind::Units) continue; // its operand, i j k, has no number to write in decimals
        // Its operand must be a rotation matrix exactly: random decimals are none (RᵀR ≠ I), refused.
        if (info.kind == Kind::FromMatrix) continue;
        for (int v = 0; v < variants_per_kind; ++v) {
            const std::vector<std::string> operands = decimal_operands(info.example, engine);
            std::string what = std::string(info.name);
            for (const auto& o : operands) what += " " + o;
            Problem problem;
            try {
                problem = read_problem(info.kind, operands);
            } catch (const Error& e) {
                FAIL() << what << ": " << e.what();
            }
            ASSERT_TRUE(problem.written_in_decimals) << what;
            Solution solution;
            ASSERT_NO_THROW(solution = solve(problem)) << what;

            std::string line = print(answer_expression(solution.answer, options), Syntax::Unicode, options);
            const std::size_t said = line.find(", to ");
            const bool rounded = said != std::string::npos;
            if (rounded) {
                const bool angle = solution.answer.shape == AnswerShape::Angle;
                EXPECT_EQ(line.substr(said), angle ? ", to 2 decimal places" : ", to 6 decimal places") << what;
                EXPECT_NE(line.find("\u2248"), std::string::npos) << what << ": " << line;
                line.erase(said);
            }
            for (std::size_t at; (at = line.find("\u2212")) != std::string::npos;) line.replace(at, 3, "-");
            // The values are the line's last numbers (a label such as e^(…) may hold some before them).
            const std::vector<PrintedNumber> all = printed_numbers(line);
            const std::size_t count = solution.answer.values.size();
            ASSERT_GE(all.size(), count) << what << ": " << line;
            const std::vector<PrintedNumber> numbers(all.end() - static_cast<std::ptrdiff_t>(count), all.end());
            const std::string values_part = line.substr(numbers.front().position);
            EXPECT_EQ(values_part.find('/'), std::string::npos) << what << ": " << line;
            EXPECT_EQ(values_part.find("\u221A"), std::string::npos) << what << ": " << line;
            for (std::size_t c = 0; c < numbers.size(); ++c) {
                const double exact = solution.answer.values[c].to_double();
                const double printed = std::stod(numbers[c].text);
                const std::size_t dot = numbers[c].text.find('.');
                const int places = dot == std::string::npos ? 0 : static_cast<int>(numbers[c].text.size() - dot - 1);
                // Exact digits differ from the value by nothing; rounded ones by at most half a unit of the last place.
                const double slack = rounded ? 0.5 * std::pow(10.0, -places) * (1 + 1e-9) : 1e-12 * std::max(1.0, std::fabs(exact));
                EXPECT_NEAR(printed, exact, slack + 1e-12 * std::fabs(exact)) << what << ": " << line << " component " << c;
            }
        }
    }
}
