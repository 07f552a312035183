#include <filesystem>
#include <functional>
#include <map>
#include <fstream>
#include <sstream>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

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
    EXPECT_FALSE(fs::exists(dir)) << "the folder the run made goes too";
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

namespace {

// Every entry of the folder and what it holds, symlinks not followed.
std::map<std::string, std::string> tree(const fs::path& dir) {
    std::map<std::string, std::string> entries;
    for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
        const fs::file_status status = it->symlink_status();
        entries[fs::relative(it->path(), dir).generic_string()] =
            fs::is_symlink(status)        ? "link"
            : fs::is_directory(status)    ? "folder"
            : fs::is_regular_file(status) ? "file " + read(it->path())
                                          : "other";
    }
    return entries;
}

// An earlier sheet's set and a file of the teacher's beside it.
void write_old_set(const fs::path& dir) {
    OutputFiles out(dir, false, OutputFiles::Kind::set);
    out.write("s01/worksheet.md", "old s01");
    out.write("s02/worksheet.md", "old s02");
    out.write("s02/pictures/p1.svg", "old picture");
    out.write("answer-key.json", "old key");
    out.commit();
    std::ofstream(dir / "notes.txt") << "the teacher's";
}

// A forced rerun with another roster: s01 kept, s02 gone, s03 new.
void write_new_set(const fs::path& dir) {
    OutputFiles out(dir, true, OutputFiles::Kind::set);
    out.refuse_existing({"s01/worksheet.md", "s03/deep/worksheet.md", "answer-key.json"});
    out.write("s01/worksheet.md", "new s01");
    out.write("s03/deep/worksheet.md", "new s03");
    out.write("answer-key.json", "new key");
    out.commit();
}

// Sets the commit's test seam for one scope.
struct Fault {
    explicit Fault(std::function<void(std::string_view, const fs::path&)> hook) { OutputFiles::fault_for_tests = std::move(hook); }
    ~Fault() { OutputFiles::fault_for_tests = nullptr; }
};

} // namespace

// F16: a forced rerun replaces the earlier set whole (no stale folders), and
// keeps the teacher's files.
TEST(OutputFiles, AForcedSetReplacesTheWholeOldSet) {
    const fs::path dir = fresh_folder("whole-set");
    write_old_set(dir);
    write_new_set(dir);
    const std::map<std::string, std::string> expected = {
        {".qtutor-set", "file qtutor set 1\nanswer-key.json\ns01/worksheet.md\ns03/deep/worksheet.md\n"},
        {"answer-key.json", "file new key"}, {"notes.txt", "file the teacher's"},
        {"s01", "folder"}, {"s01/worksheet.md", "file new s01"},
        {"s03", "folder"}, {"s03/deep", "folder"}, {"s03/deep/worksheet.md", "file new s03"}};
    EXPECT_EQ(tree(dir), expected);
}

// F1: a failure at every step of the commit (the Nth rename, folder, journal)
// leaves the folder as it was, byte for byte.
TEST(OutputFiles, AFailureAtAnyStepOfTheCommitLeavesTheOldSet) {
    const fs::path reference = fresh_folder("fault-reference");
    write_old_set(reference);
    const auto old_set = tree(reference);
    int steps = 0;
    {
        Fault count([&](std::string_view, const fs::path&) { ++steps; });
        write_new_set(reference);
    }
    ASSERT_GE(steps, 8);
    for (int failing = 0; failing < steps; ++failing) {
        const fs::path dir = fresh_folder("fault-" + std::to_string(failing));
        write_old_set(dir);
        int step = 0;
        std::string failed;
        {
            Fault fail([&](std::string_view name, const fs::path& file) {
                if (step++ == failing) {
                    failed = std::string(name) + " " + file.generic_string();
                    throw qtutor::Error("injected failure");
                }
            });
            EXPECT_THROW(write_new_set(dir), qtutor::Error);
        }
        EXPECT_EQ(tree(dir), old_set) << "failing at " << failed;
    }
}

// F5: a kill at every step of the commit (a child process ends there): the
// next run rolls back the half-done commit, or finishes one past its commit point.
TEST(OutputFiles, AKillAtAnyStepIsRolledBackOrFinishedByTheNextRun) {
    const fs::path reference = fresh_folder("kill-reference");
    write_old_set(reference);
    const auto old_set = tree(reference);
    int steps = 0;
    {
        Fault count([&](std::string_view, const fs::path&) { ++steps; });
        write_new_set(reference);
    }
    const auto new_set = tree(reference);
    for (int killed = 0; killed <= steps; ++killed) { // the last: killed after the commit point
        const fs::path dir = fresh_folder("kill-" + std::to_string(killed));
        write_old_set(dir);
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            int step = 0;
            OutputFiles::fault_for_tests = [&](std::string_view, const fs::path&) {
                if (step++ == killed) ::_exit(9);
            };
            OutputFiles out(dir, true, OutputFiles::Kind::set);
            out.write("s01/worksheet.md", "new s01");
            out.write("s03/deep/worksheet.md", "new s03");
            out.write("answer-key.json", "new key");
            out.commit();
            ::_exit(9); // before the destructor tidies up
        }
        int status = 0;
        ASSERT_EQ(::waitpid(child, &status, 0), child);
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 9);
        { OutputFiles next(dir, false); }
        EXPECT_EQ(tree(dir), killed < steps ? old_set : new_set) << "killed at step " << killed;
    }
}

// F2: one run at a time: a second OutputFiles on the folder refuses.
TEST(OutputFiles, ASecondRunIntoTheFolderRefuses) {
    const fs::path dir = fresh_folder("lock");
    OutputFiles first(dir, false);
    try {
        OutputFiles second(dir, false);
        ADD_FAILURE() << "the second run was let in";
    } catch (const qtutor::Error& e) {
        EXPECT_EQ(std::string(e.what()), "another qtutor run is writing to " + dir.string() + "; try again when it has finished");
    }
}

// F3, F4: --force replaces regular files only, and never writes through a
// symlinked folder; a FIFO and symlinks made here stay as they were.
TEST(OutputFiles, OnlyRegularFilesAreReplacedAndNoSymlinkIsFollowed) {
    const fs::path dir = fresh_folder("special");
    fs::create_directories(dir / "victim");
    ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
    std::ofstream(dir / "real.txt") << "keep";
    fs::create_symlink("real.txt", dir / "link");
    fs::create_directory_symlink("victim", dir / "s01");
    const auto before = tree(dir);
    for (const char* target : {"fifo", "link", "s01/worksheet.md", "victim"}) {
        OutputFiles out(dir, true);
        EXPECT_THROW(out.refuse_existing({target}), qtutor::Error) << target;
        out.write(target == std::string("victim") ? "victim/x" : target, "new");
        if (target != std::string("victim")) {
            EXPECT_THROW(out.commit(), qtutor::Error) << target;
        }
    }
    EXPECT_EQ(tree(dir), before);
}

// F12: a target that is an input of the run (the same inode) is refused.
TEST(OutputFiles, AnInputIsNeverOverwritten) {
    const fs::path dir = fresh_folder("input");
    fs::create_directories(dir);
    std::ofstream(dir / "answers.csv") << "the answers";
    OutputFiles out(dir, true);
    out.protect_input(dir / "answers.csv");
    EXPECT_THROW(out.refuse_existing({"answers.csv"}), qtutor::Error);
    EXPECT_THROW(qtutor::cli::refuse_same_files({{"--out", dir / "a.csv"}, {"--report", dir / "." / "a.csv"}}), qtutor::Error);
    EXPECT_NO_THROW(qtutor::cli::refuse_same_files({{"--out", dir / "a.csv"}, {"--report", dir / "b.csv"}}));
    EXPECT_EQ(read(dir / "answers.csv"), "the answers");
}

// A commit that fails names the file and the cause, never a staging path.
TEST(OutputFiles, AFailedCommitNamesTheFileAndTheCause) {
    const fs::path dir = fresh_folder("message");
    OutputFiles out(dir, false);
    out.write("s03/worksheet.md", "new");
    std::ofstream(dir / "s03") << "in the way";
    try {
        out.commit();
        ADD_FAILURE() << "committed through a file";
    } catch (const qtutor::Error& e) {
        EXPECT_EQ(std::string(e.what()), (dir / "s03").string() + " is a file where the folder of " +
                                             (dir / "s03/worksheet.md").string() + " must go");
    }
}
