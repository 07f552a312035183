#include "qtutor/render/key/key_verification.hpp"

#include <algorithm>
#include <cmath>

#include "qtutor/core/input/input_parser.hpp"
#include "qtutor/core/input/problem_reader.hpp"
#include "qtutor/core/solve/solve.hpp"

namespace qtutor::detail {

namespace {

std::string number_text(double x) { return fmt::format("{:.10g}", x); }

} // namespace

Answer solve_item(const std::string& file, const std::string& path, const KeyItem& item) {
    try {
        return solve_answer(read_problem(item.kind, item.operands));
    } catch (const InputError& e) {
        throw Error(fmt::format("{}: {}.parameters.operands: cannot be read back: {}", file, path, e.what()));
    } catch (const Error& e) {
        throw Error(fmt::format("{}: {}.parameters.operands: cannot be solved: {}", file, path, e.what()));
    }
}

void compare_stored_answer(const std::string& file, const PendingItem& pending, const Answer& fresh) {
    const ItemFields f(file, pending.path + ".answer", pending.answer);
    auto edited = [&](const std::string& where, const std::string& stored, const std::string& solved) {
        f.fail(where,
               fmt::format("the stored answer {} differs from a fresh solve of the operands ({}): the key was edited "
                           "or comes from another version of qtutor",
                           stored, solved));
    };
    const AnswerShape stored_shape = f.shape("shape");
    if (stored_shape != fresh.shape) edited("shape", answer_shape_name(stored_shape), answer_shape_name(fresh.shape));
    const Leaves values = f.leaves("value", fresh.shape);
    const Leaves exacts = f.leaves("exact", fresh.shape);
    for (std::size_t i = 0; i < fresh.values.size(); ++i) {
        const Number& solved = fresh.values[i];
        const double x = solved.to_double();
        const double stored = values[i].second->get<double>();
        if (!(std::fabs(stored - x) <= 1e-9 * std::max(1.0, std::fabs(x)))) {
            edited(values[i].first, number_text(stored), number_text(x));
        }
        const std::string& text = exacts[i].second->get_ref<const std::string&>();
        Number read;
        try {
            read = parse_number(text);
        } catch (const Error& e) {
            f.fail(exacts[i].first, fmt::format("cannot be read: {}", e.what()));
        }
        // Approximate values are stored with a few decimals; exact ones must be equal.
        const bool same = solved.is_exact() ? read.is_exact() && read == solved
                                            : std::fabs(read.to_double() - x) <= 0.01 * std::max(1.0, std::fabs(x));
        if (!same) edited(exacts[i].first, "'" + text + "'", number_text(x));
    }
}

} // namespace qtutor::detail
