#pragma once

// The fields of an answer key's JSON, checked by path: what answer_key_reader
// and key_verification share. Not a public interface.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/render/key/answer_key.hpp"
#include "qtutor/render/key/field_limits.hpp"
#include "qtutor/render/print/answer_display.hpp"

namespace qtutor::detail {

using nlohmann::json;

// The sizes of ids, names and operands (max_id_length, ...) are in field_limits.hpp.

// "null", "a boolean", "a number", "a string", "an array" or "an object", for messages.
const char* type_name(const json& v);

// The shape of this name, or nothing; shape_list names them all, for messages.
std::optional<AnswerShape> shape_from_name(std::string_view name);
std::string shape_list();

// The leaves of an answer's "value" or "exact" laid out by shape, each with its path.
using Leaves = std::vector<std::pair<std::string, const json*>>;

// The item's fields are checked relative to its path: "variants[0].items[3]".
class ItemFields {
public:
    ItemFields(const std::string& file, std::string path, const json& item)
        : m_file(file), m_path(std::move(path)), m_item(item) {}

    [[noreturn]] void fail(const std::string& where, const std::string& what) const {
        throw Error(fmt::format("{}: {}{}: {}", m_file, m_path, where.empty() ? "" : "." + where, what));
    }

    const json& member(const json& object, const std::string& where, const std::string& key) const {
        const auto it = object.find(key);
        if (it == object.end()) fail(where, fmt::format("no \"{}\"", key));
        return *it;
    }

    // The value at a dotted path ("check.tolerance.significant_figures", "parameters.operands.1"):
    // each step must be an object with the key, or an array long enough for the index.
    const json& field(const std::string& path) const {
        const json* at = &m_item;
        std::string where;
        std::size_t start = 0;
        while (start <= path.size()) {
            const std::size_t dot = std::min(path.find('.', start), path.size());
            const std::string key = path.substr(start, dot - start);
            if (at->is_array() && !key.empty() && key.find_first_not_of("0123456789") == std::string::npos) {
                const std::size_t index = std::stoul(key);
                if (index >= at->size()) fail(where, fmt::format("has no element {}", index));
                at = &(*at)[index];
                where += "[" + key + "]";
            } else {
                if (!at->is_object()) fail(where, fmt::format("expected an object, found {}", type_name(*at)));
                at = &member(*at, where, key);
                where += (where.empty() ? "" : ".") + key;
            }
            start = dot + 1;
        }
        return *at;
    }

    // "parameters.operands.1" as the path is written in messages: "parameters.operands[1]".
    static std::string display(const std::string& path) {
        std::string out;
        std::size_t start = 0;
        while (start <= path.size()) {
            const std::size_t dot = std::min(path.find('.', start), path.size());
            const std::string key = path.substr(start, dot - start);
            const bool index = !key.empty() && key.find_first_not_of("0123456789") == std::string::npos;
            out += index ? "[" + key + "]" : (out.empty() ? "" : ".") + key;
            start = dot + 1;
        }
        return out;
    }

    std::string string(const std::string& path, std::size_t max_length) const {
        const json& v = field(path);
        if (!v.is_string()) fail(display(path), fmt::format("expected a string, found {}", type_name(v)));
        const auto& s = v.get_ref<const std::string&>();
        if (s.empty()) fail(display(path), "is empty");
        if (s.size() > max_length) fail(display(path), fmt::format("longer than {} bytes", max_length));
        return s;
    }

    std::int64_t integer(const std::string& path, std::int64_t low, std::int64_t high) const {
        const json& v = field(path);
        if (!v.is_number_integer()) fail(display(path), fmt::format("expected an integer, found {}", type_name(v)));
        if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(high)) {
            fail(display(path), fmt::format("{} is out of range ({} to {})", v.dump(), low, high));
        }
        const auto n = v.get<std::int64_t>();
        if (n < low || n > high) fail(display(path), fmt::format("{} is out of range ({} to {})", n, low, high));
        return n;
    }

    bool boolean(const std::string& path) const {
        const json& v = field(path);
        if (!v.is_boolean()) fail(display(path), fmt::format("expected true or false, found {}", type_name(v)));
        return v.get<bool>();
    }

    AnswerShape shape(const std::string& path) const {
        const std::string name = string(path, 32);
        const auto s = shape_from_name(name);
        if (!s) fail(display(path), fmt::format("unknown shape '{}' (one of {})", name, shape_list()));
        return *s;
    }

    // The leaves of `path` ("answer.value") laid out as the shape documents them.
    Leaves leaves(const std::string& path, AnswerShape shape) const {
        const json& v = field(path);
        Leaves out;
        auto tuple = [&](const json& t, const std::string& where, std::size_t n) {
            if (!t.is_array() || t.size() != n) fail(where, fmt::format("expected an array of {}", n));
            for (std::size_t i = 0; i < n; ++i) out.emplace_back(fmt::format("{}[{}]", where, i), &t[i]);
        };
        switch (shape) {
        case AnswerShape::Scalar:
        case AnswerShape::Angle: out.emplace_back(path, &v); break;
        case AnswerShape::Quaternion: tuple(v, path, 4); break;
        case AnswerShape::Vector: tuple(v, path, 3); break;
        case AnswerShape::Matrix:
            if (!v.is_array() || v.size() != 3) fail(path, "expected 3 rows");
            for (std::size_t r = 0; r < 3; ++r) tuple(v[r], fmt::format("{}[{}]", path, r), 3);
            break;
        case AnswerShape::Parts:
            if (!v.is_object()) fail(path, "expected an object with real and vector");
            out.emplace_back(path + ".real", &member(v, path, "real"));
            tuple(member(v, path, "vector"), path + ".vector", 3);
            break;
        case AnswerShape::AxisAngle:
            if (!v.is_object()) fail(path, "expected an object with axis and angle");
            tuple(member(v, path, "axis"), path + ".axis", 3);
            out.emplace_back(path + ".angle", &member(v, path, "angle"));
            break;
        }
        return out;
    }

    const std::string& path() const { return m_path; }

private:
    const std::string& m_file;
    std::string m_path;
    const json& m_item;
};

// The item's fields as the checker needs them, each checked for type and range;
// its stored answer (shape, value, exact) is moved into stored_answer to be
// compared with a fresh solve. Throws Error with the item's path.
KeyItem read_item_fields(const ItemFields& f, json& item, json& stored_answer);

} // namespace qtutor::detail
