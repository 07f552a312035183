#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "qtutor/cli/output_files.hpp"
#include "qtutor/core/base/errors.hpp"
#include "support/scratch_folder.hpp"

namespace fs = std::filesystem;
using qtutor::cli::OutputFiles;

namespace {

// A folder that does not exist yet, in a scratch folder of this test process.
fs::path fresh_folder(const std::string& name) { return qtutor::testing::scratch_folder("output-" + name) / "out"; }

std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Everything in the folder, staging folders included.
std::size_t entries(const fs::path& dir) {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& e : fs::recursive_directory_iterator(dir)) ++n;
    return n;
}

} // namespace

TEST(OutputFiles, NothingAppearsBeforeCommit) {
    const fs::path dir = fresh_folder("commit");
    {
        OutputFiles out(dir, false);
        out.write("a/worksheet.md", "sheet");
        out.write("answer-key.json", "{}");
        EXPECT_FALSE(fs::exists(dir / "a/worksheet.md"));
        out.commit();
    }
    EXPECT_EQ(read(dir / "a/worksheet.md"), "sheet");
    EXPECT_EQ(read(dir / "answer-key.json"), "{}");
    EXPECT_EQ(entries(dir), 3U) << "no staging folder left behind";
}

TEST(OutputFiles, AnAbandonedRunLeavesNoTrace) {
    const fs::path dir = fresh_folder("abandon");
    {
        OutputFiles out(dir, false);
        out.write("worksheet.md", "half of the work");
    } // an error happened: no commit
    EXPECT_EQ(entries(dir), 0U);
}

TEST(OutputFiles, ExistingFilesAreKeptWithoutForce) {
    const fs::path dir = fresh_folder("keep");
    fs::create_directories(dir);
    std::ofstream(dir / "worksheet.md") << "the teacher's edits";
    {
        OutputFiles out(dir, false);
        EXPECT_THROW(out.refuse_existing({"answer-key.md", "worksheet.md"}), qtutor::Error);
        out.write("answer-key.md", "new key");
        out.write("worksheet.md", "new sheet");
        EXPECT_THROW(out.commit(), qtutor::Error);
    }
    EXPECT_EQ(read(dir / "worksheet.md"), "the teacher's edits");
    EXPECT_FALSE(fs::exists(dir / "answer-key.md")) << "all or nothing: no file of the failed run";
}

TEST(OutputFiles, ForceReplaces) {
    const fs::path dir = fresh_folder("force");
    fs::create_directories(dir);
    std::ofstream(dir / "worksheet.md") << "old";
    {
        OutputFiles out(dir, true);
        out.refuse_existing({"worksheet.md"});
        out.write("worksheet.md", "new");
        out.commit();
    }
    EXPECT_EQ(read(dir / "worksheet.md"), "new");
}
