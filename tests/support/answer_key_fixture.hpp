#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/input/problem_reader.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/render/sheet/sheet_documents.hpp"
#include "support/run_process.hpp"
#include "support/scratch_folder.hpp"

// Answer keys for the tests of `qtutor check` and `qtutor grade`: made by the
// real `qtutor sheet`, or written by hand, in fresh temporary folders.
namespace qtutor::testing {

// An empty folder of this test process (support/scratch_folder).
inline std::filesystem::path fresh_folder(const std::string& name) { return scratch_folder("key-" + name); }

inline std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline std::filesystem::path write_text(const std::filesystem::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

// `qtutor sheet --formats json` into `folder`: the path of its answer-key.json.
inline std::filesystem::path make_key(const std::filesystem::path& folder, std::vector<std::string> args) {
    args.insert(args.begin(), {"sheet", "--formats", "json", "--quiet", "--force", "--out", folder.string()});
    const auto r = run_process(QTUTOR_BINARY, args);
    if (r.status != 0) throw std::runtime_error("qtutor sheet failed: " + r.err);
    return folder / "answer-key.json";
}

// The program under test with these arguments (and this standard input).
inline ProcessResult run_qtutor(const std::vector<std::string>& args, const std::string& input = {}) {
    return run_process(QTUTOR_BINARY, args, input);
}

// `qtutor sheet` with `args` in every format (practice too where the module is built) into a
// fresh folder of this name: the folder.
inline std::filesystem::path sheet_in_every_format(const std::string& name, std::vector<std::string> args) {
    const std::filesystem::path folder = fresh_folder(name);
    args.insert(args.begin(), {"sheet", "--formats", practice_pages_available() ? "md,tex,json,html,moodle,practice"
                                                                                 : "md,tex,json,html,moodle",
                               "--quiet", "--force", "--out", folder.string()});
    const auto r = run_process(QTUTOR_BINARY, args);
    if (r.status != 0) throw std::runtime_error("qtutor sheet failed: " + r.err);
    return folder;
}

// The item with this id in the key's variant of the student (or its only variant).
inline nlohmann::json key_item(const std::filesystem::path& key, const std::string& item_id,
                               const std::string& student_id = "") {
    const auto j = nlohmann::json::parse(read_text(key));
    for (const auto& variant : j.at("variants")) {
        if (!student_id.empty() && variant.at("student").at("id") != student_id) continue;
        for (const auto& item : variant.at("items")) {
            if (item.at("id") == item_id) return item;
        }
    }
    throw std::runtime_error("no item " + item_id + " for " + student_id);
}

// The problem of a key's item, read from its operands as the checker reads them.
inline Problem item_problem(const nlohmann::json& item) {
    const auto kind = kind_from_name(item.at("kind").get<std::string>());
    if (!kind) throw std::runtime_error("unknown kind in the key");
    return read_problem(*kind, item.at("parameters").at("operands").get<std::vector<std::string>>());
}

// A small anonymous key written by hand: Example 5.c.1, q₁q₂ = [4, 3, 4, 7], worth 2 points.
inline std::string hand_written_key() {
    return R"({"schema": "qtutor-answer-key", "version": 1, "title": "Hand-written",
  "variants": [
    {"student": null, "items": [
      {"id": "product-1", "number": 1, "kind": "product", "points": 2,
       "parameters": {"operands": ["[2,1,0,1]", "[3,1,2,1]"]},
       "answer": {"shape": "quaternion", "value": [4, 3, 4, 7], "exact": ["4", "3", "4", "7"]},
       "check": {"shape": "quaternion", "components": 4, "tolerance": {"significant_figures": 3},
                 "accept_negated": false}}
    ]}
  ]}
)";
}

inline int line_count(const std::string& text) {
    return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

} // namespace qtutor::testing
