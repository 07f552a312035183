#include "qtutor/catalog/content_catalog.hpp"

#include <algorithm>
#include <array>
#include <initializer_list>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "qtutor/content/content.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/math/exact.hpp"
#include "qtutor/core/math/trig.hpp"

namespace qtutor {

namespace {

using Json = nlohmann::json;

constexpr std::array<std::string_view, 15> all_placeholders{"q",     "q1",    "q2",     "a",     "b",
                                                             "real",  "v",     "axis",   "angle", "units",
                                                             "axis1", "angle1", "axis2", "angle2", "matrix"};

// Kinds whose single drawn quaternion the generators can make perfect-square.
constexpr std::array<Kind, 3> perfect_square_kinds{Kind::Length, Kind::Normalize, Kind::Inverse};

[[noreturn]] void bad(const std::string& path, const std::string& what) {
    throw std::logic_error("content/sections.json: " + path + ": " + what);
}

std::string join(const std::vector<std::string_view>& names, std::string_view open = "{", std::string_view close = "}") {
    std::string text;
    for (const auto name : names) {
        if (!text.empty()) text += ' ';
        text += open;
        text += name;
        text += close;
    }
    return text.empty() ? "nothing" : text;
}

// Rejects keys other than `allowed` (a typo would otherwise be silently ignored)
// and requires those in `required`.
void check_keys(const Json& object, const std::string& path, std::initializer_list<std::string_view> required,
                std::initializer_list<std::string_view> optional = {}) {
    if (!object.is_object()) bad(path, "expected an object");
    for (const auto& [key, value] : object.items()) {
        // An init-capture: clang 14 (the fuzzers' compiler) cannot capture a structured binding.
        const auto known = [&key = key](std::initializer_list<std::string_view> keys) {
            return std::find(keys.begin(), keys.end(), key) != keys.end();
        };
        if (!known(required) && !known(optional)) bad(path, "unknown key \"" + key + "\"");
    }
    for (const auto key : required) {
        if (!object.contains(key)) bad(path, "missing key \"" + std::string(key) + "\"");
    }
}

std::string text_at(const Json& object, std::string_view key, const std::string& path) {
    const Json& value = object.at(key);
    if (!value.is_string() || value.get<std::string>().empty()) bad(path + "." + std::string(key), "expected a non-empty string");
    return value.get<std::string>();
}

std::int64_t integer_of(const Json& value, const std::string& path, std::int64_t min, std::int64_t max) {
    if (!value.is_number_integer()) bad(path, "expected an integer");
    const auto n = value.get<std::int64_t>();
    if (n < min || n > max) bad(path, std::to_string(n) + " is outside [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    return n;
}

std::int64_t integer_at(const Json& object, std::string_view key, const std::string& path, std::int64_t min, std::int64_t max) {
    return integer_of(object.at(key), path + "." + std::string(key), min, max);
}

int percent_at(const Json& object, std::string_view key, const std::string& path) {
    return static_cast<int>(integer_at(object, key, path, 0, 100));
}

bool flag_at(const Json& object, std::string_view key, const std::string& path) {
    const Json& value = object.at(key);
    if (!value.is_boolean()) bad(path + "." + std::string(key), "expected true or false");
    return value.get<bool>();
}

const Json& array_at(const Json& object, std::string_view key, const std::string& path, bool allow_empty) {
    const Json& value = object.at(key);
    if (!value.is_array()) bad(path + "." + std::string(key), "expected an array");
    if (!allow_empty && value.empty()) bad(path + "." + std::string(key), "must not be empty");
    return value;
}

std::vector<std::int64_t> integers_at(const Json& object, std::string_view key, const std::string& path,
                                      std::int64_t min, std::int64_t max, bool allow_empty) {
    const Json& list = array_at(object, key, path, allow_empty);
    std::vector<std::int64_t> values;
    for (std::size_t i = 0; i < list.size(); ++i) {
        values.push_back(integer_of(list[i], path + "." + std::string(key) + "[" + std::to_string(i) + "]", min, max));
    }
    return values;
}

ComponentRange parse_components(const Json& object, const std::string& path) {
    check_keys(object, path, {"max", "min_nonzero", "vector_min_nonzero"}, {"fractions", "roots"});
    ComponentRange c;
    c.max = integer_at(object, "max", path, 1, 1000);
    c.min_nonzero = static_cast<int>(integer_at(object, "min_nonzero", path, 1, 4));
    c.vector_min_nonzero = static_cast<int>(integer_at(object, "vector_min_nonzero", path, 1, 3));
    if (object.contains("fractions")) {
        const Json& f = object.at("fractions");
        const std::string fpath = path + ".fractions";
        check_keys(f, fpath, {"denominators", "numerator_max", "percent"});
        c.fraction_denominators = integers_at(f, "denominators", fpath, 2, 1000, false);
        c.fraction_numerator_max = integer_at(f, "numerator_max", fpath, 1, 1000);
        // numerator_max ≥ 1 and d ≥ 2: 1/d can always be drawn.
        c.fraction_percent = percent_at(f, "percent", fpath);
    }
    if (object.contains("roots")) {
        const Json& r = object.at("roots");
        const std::string rpath = path + ".roots";
        check_keys(r, rpath, {"radicands", "coefficient_max", "percent"});
        c.root_radicands = integers_at(r, "radicands", rpath, 2, 1000, false);
        c.root_coefficient_max = integer_at(r, "coefficient_max", rpath, 1, 1000);
        c.root_percent = percent_at(r, "percent", rpath);
        for (const std::int64_t s : c.root_radicands) {
            if (split_square_free(s).root != 1) bad(rpath + ".radicands", std::to_string(s) + " is not square-free");
        }
    }
    return c;
}

AxisRange parse_axes(const Json& object, const std::string& path) {
    check_keys(object, path, {}, {"list", "permute", "max"});
    AxisRange axes;
    if (object.contains("list") == object.contains("max")) bad(path, "give either \"list\" or \"max\"");
    if (object.contains("max")) {
        if (object.contains("permute")) bad(path, "\"permute\" applies to a \"list\" only");
        axes.max = integer_at(object, "max", path, 1, 100);
        return axes;
    }
    const Json& list = array_at(object, "list", path, false);
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string ipath = path + ".list[" + std::to_string(i) + "]";
        if (!list[i].is_array() || list[i].size() != 3) bad(ipath, "expected [x, y, z]");
        std::array<std::int64_t, 3> axis{};
        for (std::size_t k = 0; k < 3; ++k) axis[k] = integer_of(list[i][k], ipath, -100, 100);
        if (axis == std::array<std::int64_t, 3>{0, 0, 0}) bad(ipath, "the zero vector is not an axis");
        axes.list.push_back(axis);
    }
    axes.permute = object.contains("permute") && flag_at(object, "permute", path);
    return axes;
}

// `halved`: the kinds drawing from this set use θ/2, which decides what avoid_exact excludes.
AngleRange parse_angles(const Json& object, const std::string& path, bool halved) {
    check_keys(object, path, {}, {"degrees", "general", "avoid_exact"});
    AngleRange angles;
    if (object.contains("degrees") == object.contains("general")) bad(path, "give either \"degrees\" or \"general\"");
    // 0° and 360° are the identity: no rotation to compute.
    if (object.contains("degrees")) {
        angles.degrees = integers_at(object, "degrees", path, 1, 359, false);
    } else {
        const Json& g = object.at("general");
        const std::string gpath = path + ".general";
        check_keys(g, gpath, {"min", "max", "step"});
        angles.general_min = integer_at(g, "min", gpath, 1, 359);
        angles.general_max = integer_at(g, "max", gpath, angles.general_min, 359);
        angles.general_step = integer_at(g, "step", gpath, 1, 359);
    }
    angles.avoid_exact = object.contains("avoid_exact") && flag_at(object, "avoid_exact", path);

    std::vector<std::int64_t> candidates = angles.degrees;
    for (std::int64_t d = angles.general_min; angles.degrees.empty() && d <= angles.general_max; d += angles.general_step) {
        candidates.push_back(d);
    }
    if (angles.avoid_exact) {
        std::erase_if(candidates, [halved](std::int64_t d) {
            return exact_cos(halved ? Rational(d, 2) : Rational(d)).has_value();
        });
    }
    if (candidates.empty()) bad(path, "no angle is left to draw");
    return angles;
}

DifficultyRange parse_difficulty(const Json& object, const std::string& path) {
    check_keys(object, path,
               {"description", "components", "scalar_max", "perfect_square_norm", "axes", "angles", "rodrigues_angles",
                "unit_quaternions", "angle_inputs", "caps", "units", "compose", "axis_angle"});
    DifficultyRange range;
    range.description = text_at(object, "description", path);
    range.components = parse_components(object.at("components"), path + ".components");
    range.scalar_max = integer_at(object, "scalar_max", path, 2, 100); // 1 alone would only allow a = b = ±1
    const Json& squares = array_at(object, "perfect_square_norm", path, true);
    for (std::size_t i = 0; i < squares.size(); ++i) {
        const std::string ipath = path + ".perfect_square_norm[" + std::to_string(i) + "]";
        if (!squares[i].is_string()) bad(ipath, "expected a kind name");
        const auto kind = kind_from_name(squares[i].get<std::string>());
        if (!kind) bad(ipath, "unknown kind \"" + squares[i].get<std::string>() + "\"");
        if (std::find(perfect_square_kinds.begin(), perfect_square_kinds.end(), *kind) == perfect_square_kinds.end()) {
            bad(ipath, "only length, normalize and inverse can ask for a perfect-square N(q)");
        }
        range.perfect_square_norm.push_back(*kind);
    }
    range.axes = parse_axes(object.at("axes"), path + ".axes");
    range.angles = parse_angles(object.at("angles"), path + ".angles", true);
    range.rodrigues_angles = parse_angles(object.at("rodrigues_angles"), path + ".rodrigues_angles", false);

    const Json& unit = object.at("unit_quaternions");
    const std::string upath = path + ".unit_quaternions";
    check_keys(unit, upath, {"rotation_percent", "normalized_max", "normalized_perfect_square"});
    range.unit_quaternions.rotation_percent = percent_at(unit, "rotation_percent", upath);
    range.unit_quaternions.normalized_max = integer_at(unit, "normalized_max", upath, 1, 100);
    range.unit_quaternions.normalized_perfect_square = flag_at(unit, "normalized_perfect_square", upath);

    const Json& inputs = object.at("angle_inputs");
    const std::string ipath = path + ".angle_inputs";
    check_keys(inputs, ipath, {"unit", "special_result"});
    range.angle_inputs.unit_inputs = flag_at(inputs, "unit", ipath);
    range.angle_inputs.special_result = flag_at(inputs, "special_result", ipath);

    const Json& caps = object.at("caps");
    const std::string cpath = path + ".caps";
    check_keys(caps, cpath, {"surds", "radicand", "denominator", "mixed_radicand", "mixed_denominator",
                             "step_radicand", "step_denominator"});
    constexpr std::int64_t largest_cap = 1'000'000'000;
    range.caps.surds = static_cast<int>(integer_at(caps, "surds", cpath, 0, 8));
    range.caps.radicand = integer_at(caps, "radicand", cpath, 1, largest_cap);
    range.caps.denominator = integer_at(caps, "denominator", cpath, 1, largest_cap);
    range.caps.mixed_radicand = integer_at(caps, "mixed_radicand", cpath, 1, largest_cap);
    range.caps.mixed_denominator = integer_at(caps, "mixed_denominator", cpath, 1, largest_cap);
    range.caps.step_radicand = integer_at(caps, "step_radicand", cpath, 1, largest_cap);
    range.caps.step_denominator = integer_at(caps, "step_denominator", cpath, 1, largest_cap);

    const Json& units = object.at("units");
    const std::string unpath = path + ".units";
    check_keys(units, unpath, {"factors_min", "factors_max", "negative_percent"});
    range.units.factors_min = static_cast<int>(integer_at(units, "factors_min", unpath, 2, 12));
    range.units.factors_max = static_cast<int>(integer_at(units, "factors_max", unpath, range.units.factors_min, 12));
    range.units.negative_percent = percent_at(units, "negative_percent", unpath);

    const Json& compose = object.at("compose");
    const std::string compose_path = path + ".compose";
    check_keys(compose, compose_path, {"coordinate_axes"});
    range.compose.coordinate_axes = flag_at(compose, "coordinate_axes", compose_path);

    // Optional: without it, axis-angle draws unit quaternions with w ≥ 0 only.
    if (object.contains("axis_angle")) {
        const Json& axis_angle = object.at("axis_angle");
        const std::string apath = path + ".axis_angle";
        check_keys(axis_angle, apath, {"general_percent", "negated_percent", "scaled_percent"});
        range.axis_angle.general_percent = percent_at(axis_angle, "general_percent", apath);
        range.axis_angle.negated_percent = percent_at(axis_angle, "negated_percent", apath);
        range.axis_angle.scaled_percent = percent_at(axis_angle, "scaled_percent", apath);
    }
    return range;
}

bool valid_slug(const std::string& slug) {
    if (slug.empty() || slug.front() < 'a' || slug.front() > 'z') return false;
    return std::all_of(slug.begin(), slug.end(), [](char c) { return (c >= 'a' && c <= 'z') || c == '-'; });
}

// The operand form a prompt is written for, from the placeholders it names.
OperandForm prompt_form(Kind kind, std::string_view prompt, const std::string& path) {
    std::vector<std::string_view> names;
    try {
        names = prompt_placeholders(prompt);
    } catch (const std::logic_error& e) {
        bad(path, e.what());
    }
    for (const auto name : names) {
        if (std::find(all_placeholders.begin(), all_placeholders.end(), name) == all_placeholders.end()) {
            bad(path, "unknown placeholder {" + std::string(name) + "}; valid: " +
                          join({all_placeholders.begin(), all_placeholders.end()}));
        }
    }
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    std::string expected;
    for (const OperandForm form : {OperandForm::Standard, OperandForm::AxisAngle}) {
        const auto wanted = placeholders_for(kind, form);
        if (wanted.empty()) continue;
        if (names == wanted) return form;
        expected += (expected.empty() ? "" : " or ") + join(wanted);
    }
    bad(path, "a " + std::string(kind_info(kind).name) + " prompt must name exactly " + expected + ", this one names " +
                  join(names));
}

SectionSpec parse_section(const Json& object, const std::string& path, SectionsContent& content,
                          std::set<std::string, std::less<>>& slugs) {
    auto& prompts = content.prompts;
    check_keys(object, path, {"slug", "chapter", "title", "rule", "exercises"}, {"optional"});
    SectionSpec section;
    section.slug = text_at(object, "slug", path);
    if (!valid_slug(section.slug) || section.slug == "all") {
        bad(path + ".slug", "\"" + section.slug + "\" is not a valid slug (lower-case letters and '-', not \"all\")");
    }
    if (!slugs.insert(section.slug).second) bad(path + ".slug", "slug \"" + section.slug + "\" appears twice");
    section.chapter = text_at(object, "chapter", path);
    section.optional = object.contains("optional") && flag_at(object, "optional", path);
    section.title = text_at(object, "title", path);
    const Json& rule = object.at("rule");
    check_keys(rule, path + ".rule", {"text", "latex", "ascii"});
    section.rule = {text_at(rule, "text", path + ".rule"), text_at(rule, "latex", path + ".rule"),
                    text_at(rule, "ascii", path + ".rule")};

    const Json& exercises = array_at(object, "exercises", path, false);
    for (std::size_t i = 0; i < exercises.size(); ++i) {
        const std::string epath = path + ".exercises[" + std::to_string(i) + "]";
        // A word problem (a story) tells a kind another section teaches, and is worth its points.
        const bool story = exercises[i].contains("story");
        if (story) {
            check_keys(exercises[i], epath, {"story", "kind", "prompts"});
        } else {
            check_keys(exercises[i], epath, {"kind", "points", "prompts"});
        }
        if (i > 0 && story != !section.kinds.front().story.empty()) {
            bad(epath, "a section has stories in all its exercises or in none");
        }
        const std::string name = text_at(exercises[i], "kind", epath);
        const auto kind = kind_from_name(name);
        if (!kind) bad(epath + ".kind", "unknown kind \"" + name + "\"");
        if (section.find_kind(*kind) != nullptr) bad(epath + ".kind", "kind \"" + name + "\" is twice in the section");
        for (const auto& [other, unused] : prompts) {
            if (other == *kind && !story) bad(epath + ".kind", "kind \"" + name + "\" is already in another section");
        }
        KindSpec kind_spec{*kind, {}, story ? 0 : static_cast<int>(integer_at(exercises[i], "points", epath, 1, 100))};
        if (story) {
            kind_spec.story = text_at(exercises[i], "story", epath);
            if (!valid_slug(kind_spec.story)) bad(epath + ".story", "\"" + kind_spec.story + "\" is not a valid slug");
            for (const auto& [other, unused] : content.story_prompts) {
                if (other == kind_spec.story) bad(epath + ".story", "story \"" + other + "\" appears twice");
            }
        }
        if (const AnswerShape shape = kind_info(*kind).answer; !story && !splits_into_whole_points(shape, kind_spec.points)) {
            const int unit = component_points_unit(shape);
            bad(epath + ".points", "a " + name + " answer is checked in " + std::to_string(unit) +
                                       " shares, so its points must be a multiple of " + std::to_string(unit));
        }
        std::vector<std::string> texts;
        const Json& list = array_at(exercises[i], "prompts", epath, false);
        for (std::size_t p = 0; p < list.size(); ++p) {
            const std::string ppath = epath + ".prompts[" + std::to_string(p) + "]";
            if (!list[p].is_string() || list[p].get<std::string>().empty()) bad(ppath, "expected a non-empty string");
            texts.push_back(list[p].get<std::string>());
            kind_spec.prompt_forms.push_back(prompt_form(*kind, texts.back(), ppath));
        }
        if (story) {
            content.story_prompts.emplace_back(kind_spec.story, std::move(texts));
        } else {
            prompts.emplace_back(*kind, std::move(texts));
        }
        section.kinds.push_back(std::move(kind_spec));
    }
    // resolve_sections reads a slug before a kind name: a slug naming another section's kind would hide it.
    if (const auto kind = kind_from_name(section.slug); kind && section.find_kind(*kind) == nullptr) {
        bad(path + ".slug", "\"" + section.slug + "\" is the name of a kind of another section");
    }
    return section;
}

const SectionsContent& catalog() {
    static const SectionsContent parsed = parse_sections_content(content::file("sections.json"));
    return parsed;
}

} // namespace

SectionsContent parse_sections_content(std::string_view json_text) {
    Json root;
    try {
        root = Json::parse(json_text);
    } catch (const Json::parse_error& e) {
        throw std::logic_error(std::string("content/sections.json: not valid JSON: ") + e.what());
    }
    check_keys(root, "top level", {"sections", "difficulties"});
    SectionsContent result;
    const Json& sections = array_at(root, "sections", "top level", false);
    std::set<std::string, std::less<>> slugs;
    for (std::size_t i = 0; i < sections.size(); ++i) {
        const std::string path = "sections[" + std::to_string(i) + "]";
        result.spec.sections.push_back(parse_section(sections[i], path, result, slugs));
    }
    // A story is worth what its kind is worth where the kind is taught.
    for (std::size_t i = 0; i < result.spec.sections.size(); ++i) {
        SectionSpec& section = result.spec.sections[i];
        for (std::size_t k = 0; k < section.kinds.size(); ++k) {
            KindSpec& story = section.kinds[k];
            if (story.story.empty()) continue;
            if (result.spec.section_of(story.kind) == nullptr) {
                bad("sections[" + std::to_string(i) + "].exercises[" + std::to_string(k) + "].kind",
                    "the story \"" + story.story + "\" tells a kind no section teaches");
            }
            story.points = result.spec.kind_points(story.kind);
        }
    }
    const Json& difficulties = root.at("difficulties");
    check_keys(difficulties, "difficulties", {"easy", "medium", "hard"});
    for (const Difficulty difficulty : all_difficulties) {
        const std::string name(difficulty_name(difficulty));
        result.spec.difficulties[static_cast<std::size_t>(difficulty)] =
            parse_difficulty(difficulties.at(name), "difficulties." + name);
    }
    return result;
}

const GeneratorSpec& generator_spec() { return catalog().spec; }

std::string_view prompt_template(Kind kind, int index) {
    for (const auto& [k, texts] : catalog().prompts) {
        if (k != kind) continue;
        if (index < 0 || static_cast<std::size_t>(index) >= texts.size()) {
            throw std::out_of_range("no prompt " + std::to_string(index) + " for " + std::string(kind_info(kind).name));
        }
        return texts[static_cast<std::size_t>(index)];
    }
    throw std::out_of_range("no prompt for " + std::string(kind_info(kind).name));
}

std::string_view prompt_template(const Exercise& exercise) {
    if (exercise.story.empty()) return prompt_template(exercise.problem.kind, exercise.prompt);
    for (const auto& [story, texts] : catalog().story_prompts) {
        if (story != exercise.story) continue;
        if (exercise.prompt < 0 || static_cast<std::size_t>(exercise.prompt) >= texts.size()) {
            throw std::out_of_range("no prompt " + std::to_string(exercise.prompt) + " for the story " + story);
        }
        return texts[static_cast<std::size_t>(exercise.prompt)];
    }
    throw std::out_of_range("no story " + exercise.story);
}

const KindSpec* find_story(std::string_view story) {
    for (const SectionSpec& section : generator_spec().sections) {
        for (const KindSpec& kind : section.kinds) {
            if (!kind.story.empty() && kind.story == story) return &kind;
        }
    }
    return nullptr;
}

int prompt_count(Kind kind) {
    for (const auto& [k, texts] : catalog().prompts) {
        if (k == kind) return static_cast<int>(texts.size());
    }
    return 0;
}

const SectionSpec& section(std::string_view slug) {
    if (const SectionSpec* found = generator_spec().find_section(slug)) return *found;
    throw Error("unknown section '" + std::string(slug) + "'");
}

const SectionSpec& section_of(Kind kind) {
    if (const SectionSpec* found = generator_spec().section_of(kind)) return *found;
    throw std::logic_error("content/sections.json has no section for " + std::string(kind_info(kind).name));
}

std::span<const std::string_view> placeholder_names() { return all_placeholders; }

std::string_view placeholder_of_operand(std::string_view usage_name) {
    if (usage_name == "Q") return "q";
    if (usage_name == "Q1") return "q1";
    if (usage_name == "Q2") return "q2";
    if (usage_name == "A") return "a";
    if (usage_name == "B") return "b";
    if (usage_name == "REAL") return "real";
    if (usage_name == "AXIS") return "axis";
    if (usage_name == "ANGLE") return "angle";
    if (usage_name == "VECTOR") return "v";
    if (usage_name == "UNITS") return "units";
    if (usage_name == "AXIS1") return "axis1";
    if (usage_name == "ANGLE1") return "angle1";
    if (usage_name == "AXIS2") return "axis2";
    if (usage_name == "ANGLE2") return "angle2";
    if (usage_name == "M") return "matrix";
    throw std::logic_error("unknown operand name in a usage string: " + std::string(usage_name));
}

std::vector<std::string_view> placeholders_for(Kind kind, OperandForm form) {
    // Derived from the kind's usage string, so prompts and `qtutor solve` agree.
    const auto forms = operand_forms(kind_info(kind));
    if (form == OperandForm::AxisAngle && forms.size() < 2) return {};
    std::vector<std::string_view> names;
    for (const auto usage_name : form == OperandForm::AxisAngle ? forms.back() : forms.front()) {
        names.push_back(placeholder_of_operand(usage_name));
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::vector<std::string_view> prompt_placeholders(std::string_view prompt) {
    std::vector<std::string_view> names;
    std::size_t pos = 0;
    while (pos < prompt.size()) {
        const char c = prompt[pos];
        if (c == '}') throw std::logic_error("'}' without '{' at position " + std::to_string(pos));
        if (c != '{') {
            ++pos;
            continue;
        }
        const auto close = prompt.find_first_of("{}", pos + 1);
        if (close == std::string_view::npos || prompt[close] == '{') {
            throw std::logic_error("'{' without '}' at position " + std::to_string(pos));
        }
        if (close == pos + 1) throw std::logic_error("empty placeholder {} at position " + std::to_string(pos));
        names.push_back(prompt.substr(pos + 1, close - pos - 1));
        pos = close + 1;
    }
    return names;
}

} // namespace qtutor
