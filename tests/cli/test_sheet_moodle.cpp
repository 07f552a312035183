// `qtutor sheet --formats moodle` as a teacher runs it: the real binary, a roster,
// the moodle.xml it writes next to the JSON key of the same run.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include "support/required_tool.hpp"
#include "support/run_process.hpp"
#include "support/scratch_folder.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using qtutor::testing::ProcessResult;
using qtutor::testing::run_process;

namespace {

// A folder that does not exist yet, in a scratch folder of this test process.
fs::path fresh_folder(const std::string& name) { return qtutor::testing::scratch_folder("moodle-" + name) / "out"; }

std::string read_file(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

ProcessResult sheet(std::vector<std::string> args) {
    args.insert(args.begin(), "sheet");
    args.push_back("--quiet");
    return run_process(QTUTOR_BINARY, args);
}

fs::path write_roster(const std::string& name, const std::string& text) {
    const fs::path p = qtutor::testing::scratch_folder("moodle-roster-" + name) / "roster.csv";
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

// The program's path when it is on PATH, else empty.
std::string find_program(const std::string& name) {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "");
    for (std::string dir; std::getline(dirs, dir, ':');) {
        const fs::path candidate = fs::path(dir) / name;
        if (!dir.empty() && fs::exists(candidate)) return candidate.string();
    }
    return {};
}

std::string text_of(const pugi::xml_node& parent) {
    std::string out;
    for (const auto& child : parent.child("text").children()) out += child.value();
    return out;
}

const std::string roster_text = "id,name\ns01,Ana García\ns02,\"</text>]]><x>&\"\ns03,Zoë Müller\n";

} // namespace

TEST(SheetMoodle, WritesOneQuestionBankForTheWholeRoster) {
    const fs::path out = fresh_folder("roster");
    const fs::path roster = write_roster("class", roster_text);
    const auto r = sheet({"--students", roster.string(), "--formats", "moodle,json", "--sections", "product,norm,rotation",
                          "--count", "1", "--seed", "7", "--out", out.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(out / "moodle.xml"));
    EXPECT_TRUE(fs::exists(out / "answer-key.json"));
    EXPECT_FALSE(fs::exists(out / "s01")) << "moodle and json need no per-student folders";

    const std::string xml = read_file(out / "moodle.xml");
    pugi::xml_document doc;
    const auto parsed = doc.load_buffer(xml.data(), xml.size());
    ASSERT_TRUE(parsed) << parsed.description();
    const json key = json::parse(read_file(out / "answer-key.json"));

    // One question per item of the key, named by student, section and item.
    std::map<std::string, pugi::xml_node> by_name;
    std::size_t categories = 0;
    for (const auto& q : doc.child("quiz").children("question")) {
        if (std::string(q.attribute("type").value()) == "category") {
            ++categories;
            EXPECT_EQ(text_of(q.child("category")).rfind("$course$/top/Quaternions: homework/", 0), 0u);
            continue;
        }
        by_name[text_of(q.child("name"))] = q;
    }
    EXPECT_GE(categories, 3u);
    std::size_t items = 0;
    for (const auto& variant : key.at("variants")) {
        const std::string who = variant.at("student").at("id").get<std::string>() + " " +
                                variant.at("student").at("name").get<std::string>();
        for (const auto& item : variant.at("items")) {
            ++items;
            // "s01 Ana García: 5.c product-1": the student, the chapter's section number, the item.
            const std::string id = item.at("id");
            std::vector<std::string> matches;
            for (const auto& [name, q] : by_name) {
                if (name.rfind(who + ": ", 0) == 0 && name.size() > id.size() &&
                    name.compare(name.size() - id.size() - 1, std::string::npos, " " + id) == 0) {
                    matches.push_back(name);
                }
            }
            ASSERT_EQ(matches.size(), 1u) << who << " " << id;
            const std::string& name = matches.front();
            const auto q = by_name.at(name);
            const std::string shape = item.at("answer").at("shape");
            if (shape == "scalar" || shape == "angle") {
                ASSERT_STREQ(q.attribute("type").value(), "numerical") << name;
                const auto right = q.find_child_by_attribute("answer", "fraction", "100");
                EXPECT_NEAR(std::stod(right.child_value("text")), item.at("answer").at("value").get<double>(), 1e-9);
            } else {
                EXPECT_STREQ(q.attribute("type").value(), "cloze") << name;
            }
        }
    }
    EXPECT_EQ(items, by_name.size());
}

TEST(SheetMoodle, XmllintAcceptsTheFile) {
    const std::string xmllint = find_program("xmllint");
    QTUTOR_REQUIRE_TOOL(!xmllint.empty(), "xmllint");
    const fs::path out = fresh_folder("xmllint");
    const fs::path roster = write_roster("lint", roster_text);
    ASSERT_EQ(sheet({"--students", roster.string(), "--formats", "moodle", "--out", out.string()}).status, 0);
    const auto lint = run_process(xmllint, {"--noout", (out / "moodle.xml").string()});
    EXPECT_EQ(lint.status, 0) << lint.err;
}

TEST(SheetMoodle, WithoutARosterOneAnonymousVariant) {
    const fs::path out = fresh_folder("one");
    ASSERT_EQ(sheet({"--formats", "moodle", "--sections", "norm", "--count", "2", "--out", out.string()}).status, 0);
    const std::string xml = read_file(out / "moodle.xml");
    pugi::xml_document doc;
    ASSERT_TRUE(doc.load_buffer(xml.data(), xml.size()));
    std::vector<std::string> names;
    for (const auto& q : doc.child("quiz").children("question")) {
        if (std::string(q.attribute("type").value()) != "category") names.push_back(text_of(q.child("name")));
    }
    EXPECT_EQ(names, (std::vector<std::string>{"2 norm-1", "2 norm-2"}));
}

TEST(SheetMoodle, KeepsAnExistingFileAndNamesTheFormatWhenUnknown) {
    const fs::path out = fresh_folder("exists");
    ASSERT_EQ(sheet({"--formats", "moodle", "--out", out.string()}).status, 0);
    const std::string before = read_file(out / "moodle.xml");
    const auto again = sheet({"--formats", "moodle", "--seed", "9", "--out", out.string()});
    EXPECT_EQ(again.status, 2);
    EXPECT_NE(again.err.find("moodle.xml"), std::string::npos) << again.err;
    EXPECT_EQ(read_file(out / "moodle.xml"), before);
    EXPECT_EQ(sheet({"--formats", "moodle", "--seed", "9", "--out", out.string(), "--force"}).status, 0);
    EXPECT_NE(read_file(out / "moodle.xml"), before);

    const auto bad = sheet({"--formats", "moodel", "--out", fresh_folder("bad").string()});
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("moodle"), std::string::npos) << bad.err;
}
