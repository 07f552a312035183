#include "qtutor/render/key/answer_key_reader.hpp"

#include <fstream>
#include <map>
#include <set>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/render/key/answer_key_json.hpp"
#include "qtutor/render/key/key_fields.hpp"
#include "qtutor/render/key/key_verification.hpp"

namespace qtutor {

namespace {

using namespace detail;

// Sizes of the document no key written by qtutor comes near; beyond them a file
// is refused rather than read into memory or solved for minutes.
constexpr std::size_t max_depth = 64;
constexpr std::size_t max_variants = 1'000'000;
constexpr std::size_t max_items_per_variant = 10'000;
constexpr std::size_t max_item_elements = 10'000; // JSON values kept of one item (its steps are skipped)

// The parts of an item that only documents show: not kept while reading.
bool skipped_item_field(std::string_view key) {
    return key == "steps" || key == "notes" || key == "prompt" || key == "given" || key == "title";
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

} // namespace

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
