#include "qtutor/render/key/answer_key_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/input/input_parser.hpp"
#include "qtutor/core/input/problem_reader.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/render/print/answer_display.hpp"
#include "qtutor/render/key/answer_key_json.hpp"

namespace qtutor {

namespace {

using nlohmann::json;

// Sizes no key written by qtutor comes near; beyond them a file is refused
// rather than read into memory or solved for minutes.
constexpr std::size_t max_depth = 64;
constexpr std::size_t max_variants = 1'000'000;
constexpr std::size_t max_items_per_variant = 10'000;
constexpr std::size_t max_item_elements = 10'000; // JSON values kept of one item (its steps are skipped)
constexpr std::size_t max_id_length = 200;
constexpr std::size_t max_name_length = 1000;
constexpr std::size_t max_operand_length = 500;
constexpr std::int64_t max_points = 1000;
constexpr std::int64_t max_number = 1'000'000;
constexpr double max_absolute_tolerance = 1.0;

// The parts of an item that only documents show: not kept while reading.
bool skipped_item_field(std::string_view key) {
    return key == "steps" || key == "notes" || key == "prompt" || key == "given" || key == "title";
}

std::string shape_list() { return "scalar, angle, quaternion, vector, matrix, parts"; }

std::optional<AnswerShape> shape_from_name(std::string_view name) {
    for (const AnswerShape shape : {AnswerShape::Scalar, AnswerShape::Angle, AnswerShape::Quaternion,
                                    AnswerShape::Vector, AnswerShape::Matrix, AnswerShape::Parts}) {
        if (name == answer_shape_name(shape)) return shape;
    }
    return std::nullopt;
}

const char* type_name(const json& v) {
    if (v.is_null()) return "null";
    if (v.is_boolean()) return "a boolean";
    if (v.is_number()) return "a number";
    if (v.is_string()) return "a string";
    if (v.is_array()) return "an array";
    return "an object";
}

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
        }
        return out;
    }

    const std::string& path() const { return m_path; }

private:
    const std::string& m_file;
    std::string m_path;
    const json& m_item;
};

// What an item keeps until its variant ends: the stored answer, to compare with a fresh solve.
struct PendingItem {
    KeyItem item;
    std::string path;
    json answer; // "shape", "value", "exact"
};

KeyItem read_item_fields(const ItemFields& f, json& item, json& stored_answer) {
    KeyItem k;
    k.id = f.string("id", max_id_length);
    k.number = static_cast<int>(f.integer("number", 1, max_number));
    const std::string kind_name = f.string("kind", 32);
    const auto kind = kind_from_name(kind_name);
    if (!kind) f.fail("kind", fmt::format("unknown kind '{}'", kind_name));
    k.kind = *kind;
    k.points = static_cast<int>(f.integer("points", 0, max_points));
    const json& operands = f.field("parameters.operands");
    if (!operands.is_array() || operands.empty() || operands.size() > 4) {
        f.fail("parameters.operands", "expected an array of 1 to 4 operands");
    }
    for (std::size_t i = 0; i < operands.size(); ++i) {
        k.operands.push_back(f.string(fmt::format("parameters.operands.{}", i), max_operand_length));
    }

    const AnswerShape shape = f.shape("check.shape");
    if (f.shape("answer.shape") != shape) f.fail("check.shape", "differs from answer.shape");
    const auto components = f.integer("check.components", 1, 9);
    if (static_cast<std::size_t>(components) != answer_value_count(shape)) {
        f.fail("check.components", fmt::format("{} does not fit the shape {} ({})", components, answer_shape_name(shape),
                                               answer_value_count(shape)));
    }
    k.policy.significant_figures = static_cast<int>(f.integer("check.tolerance.significant_figures", 1, 17));
    const json& tolerance = f.field("check.tolerance");
    if (const auto it = tolerance.find("absolute"); it != tolerance.end()) {
        if (!it->is_number()) f.fail("check.tolerance.absolute", fmt::format("expected a number, found {}", type_name(*it)));
        const double a = it->get<double>();
        if (!(a > 0 && a <= max_absolute_tolerance)) {
            f.fail("check.tolerance.absolute", fmt::format("{} is out of range (above 0, at most {})", it->dump(),
                                                           max_absolute_tolerance));
        }
        k.policy.absolute_tolerance = a;
    }
    k.policy.accept_negated = f.boolean("check.accept_negated");

    // Checked now for form; compared with a fresh solve when the variant is in scope.
    for (const auto& [path, leaf] : f.leaves("answer.value", shape)) {
        if (!leaf->is_number()) f.fail(path, fmt::format("expected a number, found {}", type_name(*leaf)));
    }
    for (const auto& [path, leaf] : f.leaves("answer.exact", shape)) {
        if (!leaf->is_string() || leaf->get_ref<const std::string&>().size() > max_operand_length) {
            f.fail(path, "expected a string of at most " + std::to_string(max_operand_length) + " bytes");
        }
    }
    json& answer = item["answer"];
    stored_answer = json::object({{"shape", std::move(answer["shape"])},
                                  {"value", std::move(answer["value"])},
                                  {"exact", std::move(answer["exact"])}});
    return k;
}

std::string number_text(double x) { return fmt::format("{:.10g}", x); }

// The answer of the item's operands read back (no steps: only the answer is compared);
// Error with the item's path when they cannot be read or solved.
Answer solve_item(const std::string& file, const std::string& path, const KeyItem& item) {
    try {
        return solve_answer(read_problem(item.kind, item.operands));
    } catch (const InputError& e) {
        throw Error(fmt::format("{}: {}.parameters.operands: cannot be read back: {}", file, path, e.what()));
    } catch (const Error& e) {
        throw Error(fmt::format("{}: {}.parameters.operands: cannot be solved: {}", file, path, e.what()));
    }
}

// The stored answer against a fresh solve: the same shape, numbers and exact values.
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

// Receives the parser's events and keeps only what the key needs: the root's
// schema, version and title, each variant's student, and each item while it is
// checked. Everything else is skipped as it streams by.
class KeySax : public nlohmann::json_sax<json> {
public:
    KeySax(std::string file, AnswerKeyScope scope) : m_file(std::move(file)), m_scope(std::move(scope)) {}

    bool null() override { return scalar(nullptr); }
    bool boolean(bool v) override { return scalar(v); }
    bool number_integer(number_integer_t v) override { return scalar(v); }
    bool number_unsigned(number_unsigned_t v) override { return scalar(v); }
    bool number_float(number_float_t v, const string_t& /*text*/) override { return scalar(v); }
    bool string(string_t& v) override { return scalar(std::move(v)); }
    bool binary(binary_t& /*v*/) override { fail(path(), "binary values are not JSON"); }

    bool start_object(std::size_t /*size*/) override { return start(json::object()); }
    bool start_array(std::size_t /*size*/) override { return start(json::array()); }
    bool end_object() override { return end(); }
    bool end_array() override { return end(); }

    bool key(string_t& k) override {
        Frame& top = m_frames.back();
        // nlohmann would keep the last of two equal members silently: a key
        // with "points" twice was not written by qtutor.
        if (top.role != Role::Skip && !top.keys.insert(k).second) {
            fail(child_path("." + k), "a second member of this name in the same object");
        }
        top.key = k;
        if (top.role == Role::Root) m_root_keys.insert(k);
        if (top.role == Role::Variant) {
            if (k == "student") m_variant_has_student = true;
            if (k == "items") m_variant_has_items = true;
        }
        return true;
    }

    bool parse_error(std::size_t /*position*/, const std::string& /*last_token*/,
                     const nlohmann::detail::exception& e) override {
        // "[json.exception.parse_error.101] parse error at line 3, column 7: ..." without its tag.
        std::string what = e.what();
        if (const auto close = what.find("] "); what.starts_with("[json.exception") && close != std::string::npos) {
            what.erase(0, close + 2);
        }
        const std::string where = path();
        throw Error(fmt::format("{}: {}not valid JSON: {}", m_file, where.empty() ? "" : where + ": ", what));
    }

    AnswerKey finish() {
        auto require = [&](const char* key) {
            if (!m_root_keys.contains(key)) {
                throw Error(fmt::format("{}: not a qtutor answer key: no \"{}\"", m_file, key));
            }
        };
        require("schema");
        if (m_schema != "qtutor-answer-key") {
            throw Error(fmt::format("{}: schema: not a qtutor answer key (expected \"qtutor-answer-key\")", m_file));
        }
        require("version");
        if (m_version != answer_key_version) {
            throw Error(fmt::format("{}: version: {} is not supported (this qtutor reads version {})", m_file,
                                    m_version_text, answer_key_version));
        }
        require("variants");
        if (m_variants.empty()) throw Error(fmt::format("{}: variants: the key has no variants", m_file));
        if (m_variants.size() > 1 && !m_variants.front().student) {
            throw Error(fmt::format("{}: variants[0].student: null, but the key has several variants", m_file));
        }
        return AnswerKey(m_file, m_title, std::move(m_variants));
    }

private:
    // Where a frame is in the document, as far as the key is concerned.
    enum class Role { Root, Variants, Variant, Items, Capture, Skip };

    struct Frame {
        Role role;
        std::string step; // ".variants", "[3]": how the parent reaches it
        std::string key;  // objects: the key of the member being read
        std::size_t count = 0; // arrays: elements so far
        bool is_array = false;
        std::set<std::string> keys; // objects that are read: the members so far
    };

    [[noreturn]] void fail(const std::string& where, const std::string& what) const {
        throw Error(fmt::format("{}: {}{}", m_file, where.empty() ? "" : where + ": ", what));
    }

    // The path of the open containers; past max_steps the rest is "…".
    std::string path(std::size_t max_steps = max_depth) const {
        std::string p;
        for (std::size_t i = 0; i < m_frames.size(); ++i) {
            if (i == max_steps) {
                p += "…";
                break;
            }
            p += m_frames[i].step;
        }
        if (!p.empty() && p.front() == '.') p.erase(0, 1);
        return p;
    }

    // The step by which the next child of the top frame is reached (advancing arrays).
    std::string next_step() {
        Frame& top = m_frames.back();
        if (top.is_array) return fmt::format("[{}]", top.count++);
        return "." + top.key;
    }

    std::string child_path(const std::string& step) const {
        std::string p = path() + step;
        if (!p.empty() && p.front() == '.') p.erase(0, 1);
        return p;
    }

    // The role of a child of the top frame, given the child's JSON type.
    Role child_role(bool container, bool array) {
        const Frame& top = m_frames.back();
        switch (top.role) {
        case Role::Root:
            if (top.key == "variants") {
                if (!array) fail(child_path("." + top.key), "expected an array of variants");
                return Role::Variants;
            }
            // The root's scalars are read as they stream by; an object or array there is not skipped quietly.
            if (container && (top.key == "version" || top.key == "title")) {
                fail(child_path("." + top.key), fmt::format("expected {}, found {}",
                                                            top.key == "version" ? "an integer" : "a string",
                                                            array ? "an array" : "an object"));
            }
            return Role::Skip;
        case Role::Variants:
            if (container && !array) return Role::Variant;
            fail(child_path(fmt::format("[{}]", top.count)), "expected an object (a variant)");
        case Role::Variant:
            if (top.key == "items") {
                if (!array) fail(child_path(".items"), "expected an array of items");
                return Role::Items;
            }
            if (top.key == "student") return Role::Capture;
            return Role::Skip;
        case Role::Items:
            if (container && !array) return Role::Capture;
            fail(child_path(fmt::format("[{}]", top.count)), "expected an object (an item)");
        case Role::Capture: {
            const bool item_level = m_capture_depth == 1 && m_capturing_item;
            return item_level && skipped_item_field(top.key) ? Role::Skip : Role::Capture;
        }
        case Role::Skip: return Role::Skip;
        }
        return Role::Skip;
    }

    bool scalar(json value) {
        if (m_frames.empty()) fail("", "expected an object (an answer key), found a single value");
        const Role role = child_role(false, false);
        const std::string step = next_step();
        if (role == Role::Capture) {
            if (m_capture_depth == 0) {
                // A student that is not an object: null is an anonymous variant.
                if (!value.is_null()) fail(child_path(step), "expected an object with id and name, or null");
                return true;
            }
            add_captured(std::move(value));
        } else if (m_frames.back().role == Role::Root) {
            root_value(m_frames.back().key, value);
        }
        return true;
    }

    bool start(json container) {
        const bool array = container.is_array();
        if (m_frames.empty()) {
            if (array) fail("", "expected an object (an answer key), found an array");
            m_frames.push_back({Role::Root, "", "", 0, false, {}});
            return true;
        }
        if (m_frames.size() >= max_depth) fail(path(4), fmt::format("nested deeper than {} levels", max_depth));
        const Role role = child_role(true, array);
        const std::string step = next_step();
        if (role == Role::Variants) m_variant_count = 0;
        if (role == Role::Variant) {
            if (++m_variant_count > max_variants) fail(child_path(step), fmt::format("more than {} variants", max_variants));
            m_variant = KeyVariant{};
            m_pending.clear();
            m_ids.clear();
            m_variant_has_student = m_variant_has_items = false;
        }
        if (role == Role::Items) m_item_count = 0;
        if (role == Role::Capture) {
            if (m_capture_depth == 0) {
                m_capture = std::move(container);
                m_capture_stack.clear();
                m_capture_stack.push_back(&m_capture);
                m_capture_elements = 0;
                m_capturing_item = m_frames.back().role == Role::Items;
                if (m_capturing_item && ++m_item_count > max_items_per_variant) {
                    fail(child_path(step), fmt::format("more than {} items in a variant", max_items_per_variant));
                }
            } else {
                m_capture_stack.push_back(add_captured(std::move(container)));
            }
            ++m_capture_depth;
        }
        m_frames.push_back({role, step, "", 0, array, {}});
        return true;
    }

    // Adds a value to the captured container being built; returns where it went.
    json* add_captured(json value) {
        if (++m_capture_elements > max_item_elements) fail(path(), "too large for an item of an answer key");
        json& parent = *m_capture_stack.back();
        if (parent.is_array()) {
            parent.push_back(std::move(value));
            return &parent.back();
        }
        json& slot = parent[m_frames.back().key];
        slot = std::move(value);
        return &slot;
    }

    bool end() {
        const Frame frame = std::move(m_frames.back());
        m_frames.pop_back();
        const std::string where = path() + frame.step;
        const std::string full = !where.empty() && where.front() == '.' ? where.substr(1) : where;
        switch (frame.role) {
        case Role::Capture:
            m_capture_stack.pop_back();
            if (--m_capture_depth == 0) {
                if (m_capturing_item) end_item(full);
                else end_student(full);
            }
            break;
        case Role::Variant: end_variant(full); break;
        case Role::Root:
        case Role::Variants:
        case Role::Items:
        case Role::Skip: break;
        }
        return true;
    }

    void root_value(const std::string& key, const json& value) {
        if (key == "schema") m_schema = value.is_string() ? value.get<std::string>() : value.dump();
        if (key == "version") {
            m_version = value.is_number_integer() ? value.get<std::int64_t>() : -1;
            m_version_text = value.dump();
        }
        if (key == "title") {
            if (!value.is_string()) fail("title", fmt::format("expected a string, found {}", type_name(value)));
            m_title = value.get<std::string>();
            if (m_title.size() > max_name_length) fail("title", fmt::format("longer than {} bytes", max_name_length));
        }
    }

    void end_student(const std::string& where) {
        const ItemFields f(m_file, where, m_capture);
        Student s;
        s.id = f.string("id", max_id_length);
        const json& name = f.field("name");
        if (!name.is_string()) f.fail("name", fmt::format("expected a string, found {}", type_name(name)));
        s.name = name.get<std::string>();
        if (s.name.size() > max_name_length) f.fail("name", fmt::format("longer than {} bytes", max_name_length));
        m_variant.student = std::move(s);
    }

    void end_item(const std::string& where) {
        const ItemFields f(m_file, where, m_capture);
        PendingItem pending;
        pending.path = where;
        pending.item = read_item_fields(f, m_capture, pending.answer);
        if (const auto [it, inserted] = m_ids.emplace(pending.item.id, where); !inserted) {
            f.fail("id", fmt::format("'{}' is also the id of {}", pending.item.id, it->second));
        }
        m_pending.push_back(std::move(pending));
        m_capture = json();
    }

    void end_variant(const std::string& where) {
        if (!m_variant_has_student) fail(where, "no \"student\" (null for a sheet without a roster)");
        if (!m_variant_has_items) fail(where, "no \"items\"");
        if (m_variant.student) {
            const auto [it, inserted] = m_student_ids.emplace(m_variant.student->id, where);
            if (!inserted) {
                fail(where + ".student.id", fmt::format("'{}' is also the student of {}", m_variant.student->id, it->second));
            }
        } else if (!m_variants.empty()) {
            fail(where + ".student", "null, but the key has several variants");
        }
        const bool in_scope = m_scope.student ? m_variant.student && m_variant.student->id == *m_scope.student
                                              : !m_scope.first_variant_only || m_variants.empty();
        if (in_scope) {
            for (auto& pending : m_pending) {
                compare_stored_answer(m_file, pending, solve_item(m_file, pending.path, pending.item));
                m_variant.items.push_back(std::move(pending.item));
            }
        }
        m_pending.clear();
        m_variants.push_back(std::move(m_variant));
        m_variant = KeyVariant{};
    }

    std::string m_file;
    AnswerKeyScope m_scope;
    std::vector<Frame> m_frames;

    std::set<std::string> m_root_keys;
    std::string m_schema;
    std::int64_t m_version = -1;
    std::string m_version_text;
    std::string m_title;

    std::size_t m_variant_count = 0;
    std::size_t m_item_count = 0;
    KeyVariant m_variant;
    bool m_variant_has_student = false;
    bool m_variant_has_items = false;
    std::vector<PendingItem> m_pending;
    std::map<std::string, std::string> m_ids;         // item id → its path, in the current variant
    std::map<std::string, std::string> m_student_ids; // student id → its variant's path
    std::vector<KeyVariant> m_variants;

    // The value being captured (a student or an item) and where its open containers are.
    json m_capture;
    std::vector<json*> m_capture_stack;
    std::size_t m_capture_depth = 0;
    std::size_t m_capture_elements = 0;
    bool m_capturing_item = false;
};

std::string id_list(const std::vector<KeyVariant>& variants) {
    std::string out;
    std::size_t shown = 0;
    for (const auto& v : variants) {
        if (!v.student) continue;
        if (shown == 8) return out + ", …";
        out += (shown++ == 0 ? "" : ", ") + v.student->id;
    }
    return out;
}

} // namespace

const KeyItem* KeyVariant::find_item(std::string_view item_id) const {
    for (const auto& item : items) {
        if (item.id == item_id) return &item;
    }
    return nullptr;
}

AnswerKey::AnswerKey(std::string file_name, std::string title, std::vector<KeyVariant> variants)
    : m_file_name(std::move(file_name)), m_title(std::move(title)), m_variants(std::move(variants)) {}

bool AnswerKey::has_students() const { return !m_variants.empty() && m_variants.front().student.has_value(); }

const KeyVariant* AnswerKey::find_variant(std::string_view student_id) const {
    for (const auto& v : m_variants) {
        if (v.student && v.student->id == student_id) return &v;
    }
    return nullptr;
}

const KeyVariant& AnswerKey::variant(const std::optional<std::string>& student_id) const {
    if (!student_id) {
        if (m_variants.size() == 1) return m_variants.front();
        throw Error(fmt::format("{} has {} students: name one with --student ({})", m_file_name, m_variants.size(),
                                id_list(m_variants)));
    }
    if (!has_students()) {
        throw Error(fmt::format("{} has no students (its sheet was made without a roster): leave out --student",
                                m_file_name));
    }
    if (const KeyVariant* v = find_variant(*student_id)) return *v;
    throw Error(fmt::format("{} has no student '{}' (students: {})", m_file_name, *student_id, id_list(m_variants)));
}

CheckableItem AnswerKey::checkable(const KeyItem& item, WorkedSteps steps) const {
    try {
        Problem problem = read_problem(item.kind, item.operands);
        if (steps == WorkedSteps::Recorded) return CheckableItem{&item, solve(problem)};
        Answer answer = solve_answer(problem);
        return CheckableItem{&item, Solution{std::move(problem), {}, {}, std::move(answer), {}}};
    } catch (const Error& e) {
        throw Error(fmt::format("{}: item {}: {}", m_file_name, item.id, e.what()));
    }
}

AnswerKey read_answer_key(std::istream& in, const std::string& file_name, const AnswerKeyScope& scope) {
    KeySax sax(file_name, scope);
    try {
        json::sax_parse(in, &sax);
    } catch (const Error&) {
        throw;
    } catch (const json::exception& e) {
        throw Error(fmt::format("{}: not valid JSON: {}", file_name, e.what()));
    }
    if (in.bad()) throw Error(fmt::format("{}: cannot be read", file_name));
    return sax.finish();
}

AnswerKey read_answer_key(const std::filesystem::path& path, const AnswerKeyScope& scope) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw Error(fmt::format("{}: no such file", path.string()));
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(fmt::format("{}: cannot be opened", path.string()));
    return read_answer_key(in, path.string(), scope);
}

} // namespace qtutor
