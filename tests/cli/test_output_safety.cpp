// The output promise of `qtutor sheet`, `grade` and `practice --log` under
// failure, concurrency and hostile targets: --out holds the old set or the new
// one, byte for byte, whatever fails and whenever the run is killed; one run at
// a time; only regular files are replaced, never through a symlink; an output
// never overwrites an input.
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <array>
#include <csignal>
#include <iostream>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "qtutor/cli/output_files.hpp"
#include "support/run_process.hpp"
#include "support/scratch_folder.hpp"

extern char** environ;

namespace fs = std::filesystem;
using qtutor::cli::OutputFiles;
using qtutor::testing::run_process;
using qtutor::testing::scratch_folder;

namespace {

std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
}

// Every entry of the folder, what it is and holds, symlinks not followed.
std::map<std::string, std::string> tree(const fs::path& dir) {
    std::map<std::string, std::string> entries;
    for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
        const std::string name = fs::relative(it->path(), dir).generic_string();
        const fs::file_status status = it->symlink_status();
        if (fs::is_symlink(status)) entries[name] = "link " + fs::read_symlink(it->path()).string();
        else if (fs::is_directory(status)) entries[name] = "folder";
        else if (fs::is_regular_file(status)) entries[name] = "file " + read(it->path());
        else entries[name] = "other";
    }
    return entries;
}

bool has_staging(const fs::path& dir) {
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.path().filename().string().starts_with(".qtutor-staging-")) return true;
    }
    return false;
}

std::size_t line_count(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

// A roster of `count` students s0001, s0002, ...
fs::path make_roster(const fs::path& dir, int count) {
    std::string text = "id,name\n";
    for (int i = 1; i <= count; ++i) text += "s" + std::to_string(10000 + i).substr(1) + ",Student " + std::to_string(i) + "\n";
    const fs::path path = dir / ("roster-" + std::to_string(count) + ".csv");
    write(path, text);
    return path;
}

std::vector<std::string> sheet_args(const fs::path& roster, int seed, const fs::path& out, bool force) {
    std::vector<std::string> args = {"sheet", "-q", "--students", roster.string(), "--sections", "norm,product",
                                     "--count", "1", "--seed", std::to_string(seed), "--formats", "md,json",
                                     "--out", out.string()};
    if (force) args.emplace_back("--force");
    return args;
}

// A qtutor run in the background; its output goes to files beside `log`.
class Child {
public:
    Child(const std::vector<std::string>& args, const fs::path& log) : m_log(log) {
        std::vector<std::string> all = {QTUTOR_BINARY};
        all.insert(all.end(), args.begin(), args.end());
        std::vector<char*> argv;
        for (auto& a : all) argv.push_back(a.data());
        argv.push_back(nullptr);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        const std::string err = log.string() + ".err";
        posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
        posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
        posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        EXPECT_EQ(posix_spawn(&m_pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
        posix_spawn_file_actions_destroy(&actions);
    }
    void signal(int number) const { ::kill(m_pid, number); }
    // The exit status, or 128 + the signal that ended it.
    int wait() {
        int status = 0;
        while (::waitpid(m_pid, &status, 0) < 0 && errno == EINTR) {
        }
        m_signalled = WIFSIGNALED(status);
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    // Whether the signal's default action ended it (it had no handler then), not qtutor's exit.
    bool signalled() const { return m_signalled; }
    std::string err() const { return read(m_log.string() + ".err"); }

private:
    pid_t m_pid = 0;
    fs::path m_log;
    bool m_signalled = false;
};

} // namespace

// F1: a file where a student's folder must go: refused before anything is
// written, one line with the cause and no staging path; the rerun is free.
TEST(OutputSafety, AFileInTheWayLeavesTheFolderAsItWas) {
    const fs::path dir = scratch_folder("safety-in-the-way");
    const fs::path roster = make_roster(dir, 4);
    const fs::path out = dir / "pc";
    write(out / "s0003", "x\n");
    const auto before = tree(out);
    const auto result = run_process(QTUTOR_BINARY, sheet_args(roster, 1, out, false));
    EXPECT_EQ(result.status, 2);
    EXPECT_EQ(line_count(result.err), 1U) << result.err;
    EXPECT_NE(result.err.find("s0003 is a file where the folder of"), std::string::npos) << result.err;
    EXPECT_EQ(result.err.find(".qtutor-staging"), std::string::npos) << result.err;
    EXPECT_EQ(tree(out), before);
    fs::remove(out / "s0003");
    EXPECT_EQ(run_process(QTUTOR_BINARY, sheet_args(roster, 1, out, false)).status, 0);
}

// F4: a student folder that is a symlink is never written through, with or without --force.
TEST(OutputSafety, ASymlinkedStudentFolderIsRefused) {
    const fs::path dir = scratch_folder("safety-symlink-folder");
    const fs::path roster = make_roster(dir, 2);
    fs::create_directories(dir / "victim");
    fs::create_directories(dir / "out");
    fs::create_directory_symlink("../victim", dir / "out" / "s0001");
    for (const bool force : {false, true}) {
        const auto result = run_process(QTUTOR_BINARY, sheet_args(roster, 1, dir / "out", force));
        EXPECT_EQ(result.status, 2);
        EXPECT_NE(result.err.find("is a symlink where the folder of"), std::string::npos) << result.err;
        EXPECT_TRUE(fs::is_empty(dir / "victim"));
        EXPECT_EQ(tree(dir / "out").size(), 1U);
    }
}

// F16: a forced rerun with a smaller roster replaces the whole earlier set:
// no stale student folders; the teacher's own files stay.
TEST(OutputSafety, AForcedRerunReplacesTheWholeSet) {
    const fs::path dir = scratch_folder("safety-whole-set");
    const fs::path out = dir / "out";
    ASSERT_EQ(run_process(QTUTOR_BINARY, sheet_args(make_roster(dir, 5), 1, out, false)).status, 0);
    write(out / "notes.txt", "mine\n");
    const fs::path small = make_roster(dir, 2);
    ASSERT_EQ(run_process(QTUTOR_BINARY, sheet_args(small, 2, out, true)).status, 0);
    const fs::path fresh = dir / "fresh";
    ASSERT_EQ(run_process(QTUTOR_BINARY, sheet_args(small, 2, fresh, false)).status, 0);
    auto expected = tree(fresh);
    expected["notes.txt"] = "file mine\n";
    EXPECT_EQ(tree(out), expected);
}

// Case-insensitive file systems: 'Ann' and 'ann' would be one folder.
TEST(OutputSafety, FolderNamesThatDifferOnlyInCaseAreRefused) {
    const fs::path dir = scratch_folder("safety-case");
    write(dir / "roster.csv", "id,name\nAnn,Ann A.\nann,Ann B.\n");
    const auto result = run_process(QTUTOR_BINARY, sheet_args(dir / "roster.csv", 1, dir / "out", false));
    EXPECT_EQ(result.status, 2);
    EXPECT_NE(result.err.find("student ids 'Ann' and 'ann' would share the folder 'ann' where file names ignore case"),
              std::string::npos)
        << result.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
    // Beyond ASCII too: APFS and NTFS take É and é, Ω and ω as one.
    for (const auto& [upper, lower] : {std::pair<std::string, std::string>{"Émile", "émile"}, {"ΩΜΕΓΑ", "ωμεγα"}}) {
        write(dir / "roster.csv", "id,name\n" + upper + ",A\n" + lower + ",B\n");
        const auto refused = run_process(QTUTOR_BINARY, sheet_args(dir / "roster.csv", 1, dir / "out", false));
        EXPECT_EQ(refused.status, 2) << upper;
        EXPECT_NE(refused.err.find("student ids '" + upper + "' and '" + lower + "' would share the folder '" + lower +
                                   "' where file names ignore case"),
                  std::string::npos)
            << refused.err;
        EXPECT_FALSE(fs::exists(dir / "out"));
    }
    // Different letters are different folders.
    write(dir / "roster.csv", "id,name\nΩμέγα,A\nωμεγα,B\n");
    EXPECT_EQ(run_process(QTUTOR_BINARY, sheet_args(dir / "roster.csv", 1, dir / "out", false)).status, 0);
}

// F3: --force replaces regular files only: a FIFO and a symlink (made here,
// never the real /dev nodes) are refused and stay as they were.
TEST(OutputSafety, ForceRefusesFifosAndSymlinks) {
    const fs::path dir = scratch_folder("safety-special");
    ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
    write(dir / "real.txt", "keep\n");
    fs::create_symlink("real.txt", dir / "link");
    write(dir / "key" / "k", "");
    ASSERT_EQ(run_process(QTUTOR_BINARY, {"sheet", "-q", "--formats", "json", "--out", (dir / "key").string()}).status, 0);
    write(dir / "answers.csv", "student_id,item,answer\n");
    const std::string key = (dir / "key" / "answer-key.json").string();
    const auto before = tree(dir);
    for (const char* target : {"fifo", "link"}) {
        const auto grade = run_process(QTUTOR_BINARY, {"grade", "--key", key, "--answers", (dir / "answers.csv").string(),
                                                       "--out", (dir / target).string(), "--force"});
        EXPECT_EQ(grade.status, 2) << grade.err;
        EXPECT_NE(grade.err.find("qtutor replaces regular files only"), std::string::npos) << grade.err;
        const auto practice = run_process(QTUTOR_BINARY, {"practice", "--seed", "1", "--count", "1", "--log",
                                                          (dir / target).string(), "--force"},
                                          "quit\n");
        EXPECT_EQ(practice.status, 2) << practice.err;
        EXPECT_NE(practice.err.find("qtutor replaces regular files only"), std::string::npos) << practice.err;
    }
    EXPECT_EQ(tree(dir), before);
    EXPECT_TRUE(fs::is_fifo(dir / "fifo"));
    // "-" is standard output, as without --out.
    const auto stream = run_process(QTUTOR_BINARY, {"grade", "--key", key, "--answers", (dir / "answers.csv").string(),
                                                    "--out", "-"});
    EXPECT_EQ(stream.status, 0) << stream.err;
    EXPECT_TRUE(stream.out.starts_with("student_id")) << stream.out;
}

// F12: an output that is an input, or two outputs that are one file, are refused before anything is written.
TEST(OutputSafety, OutputsThatAreInputsOrEachOtherAreRefused) {
    const fs::path dir = scratch_folder("safety-same-file");
    ASSERT_EQ(run_process(QTUTOR_BINARY, {"sheet", "-q", "--formats", "json", "--out", dir.string()}).status, 0);
    const std::string answers = "student_id,item,answer\nsheet,1,[1 0 0 0]\n";
    write(dir / "answers.csv", answers);
    const std::string key = (dir / "answer-key.json").string();
    const auto over_input = run_process(QTUTOR_BINARY, {"grade", "--key", key, "--answers", (dir / "answers.csv").string(),
                                                        "--out", (dir / "answers.csv").string(), "--force"});
    EXPECT_EQ(over_input.status, 2);
    EXPECT_EQ(line_count(over_input.err), 1U) << over_input.err;
    EXPECT_NE(over_input.err.find("--out and --answers name the same file"), std::string::npos) << over_input.err;
    EXPECT_EQ(read(dir / "answers.csv"), answers);
    const auto twice = run_process(QTUTOR_BINARY, {"grade", "--key", key, "--answers", (dir / "answers.csv").string(),
                                                   "--out", (dir / "same.csv").string(), "--report",
                                                   (dir / "." / "same.csv").string()});
    EXPECT_EQ(twice.status, 2);
    EXPECT_NE(twice.err.find("--out and --report name the same file"), std::string::npos) << twice.err;
    EXPECT_FALSE(fs::exists(dir / "same.csv"));
    // Through a hard link too: the same device and inode.
    fs::create_hard_link(dir / "answers.csv", dir / "copy.csv");
    const auto linked = run_process(QTUTOR_BINARY, {"grade", "--key", key, "--answers", (dir / "answers.csv").string(),
                                                    "--out", (dir / "copy.csv").string(), "--force"});
    EXPECT_EQ(linked.status, 2) << linked.err;
    EXPECT_EQ(read(dir / "answers.csv"), answers);
}

// F2: two runs into one --out started together: exactly one writes its set,
// the other refuses in one line; the folder holds one run's set whole.
TEST(OutputSafety, TwoRunsIntoOneFolderNeverMix) {
    const fs::path dir = scratch_folder("safety-concurrent");
    const fs::path roster = make_roster(dir, 30);
    ASSERT_EQ(run_process(QTUTOR_BINARY, sheet_args(roster, 1, dir / "one", false)).status, 0);
    ASSERT_EQ(run_process(QTUTOR_BINARY, sheet_args(roster, 2, dir / "two", false)).status, 0);
    const auto one = tree(dir / "one");
    const auto two = tree(dir / "two");
    for (int attempt = 0; attempt < 20; ++attempt) {
        const fs::path out = dir / ("out" + std::to_string(attempt));
        Child a(sheet_args(roster, 1, out, false), dir / "a");
        Child b(sheet_args(roster, 2, out, false), dir / "b");
        const int status_a = a.wait();
        const int status_b = b.wait();
        ASSERT_EQ((status_a == 0) + (status_b == 0), 1) << a.err() << b.err();
        const std::string refusal = status_a == 0 ? b.err() : a.err();
        EXPECT_EQ(status_a == 0 ? status_b : status_a, 2);
        EXPECT_EQ(line_count(refusal), 1U) << refusal;
        EXPECT_EQ(tree(out), status_a == 0 ? one : two) << "attempt " << attempt;
    }
}

// F5: SIGKILL at random moments of a forced rerun: once the next run has
// tidied up, --out is the old set or the new set, byte for byte, and no staging remains.
TEST(OutputSafety, AKillAtAnyMomentLeavesTheOldSetOrTheNew) {
    const fs::path dir = scratch_folder("safety-kill");
    const fs::path roster = make_roster(dir, 40);
    ASSERT_EQ(run_process(QTUTOR_BINARY, sheet_args(roster, 1, dir / "old", false)).status, 0);
    write(dir / "old" / "notes.txt", "mine\n");
    const auto start = std::chrono::steady_clock::now();
    ASSERT_EQ(run_process(QTUTOR_BINARY, sheet_args(roster, 2, dir / "new", false)).status, 0);
    const auto run_time = std::chrono::steady_clock::now() - start;
    write(dir / "new" / "notes.txt", "mine\n");
    const auto old_set = tree(dir / "old");
    const auto new_set = tree(dir / "new");
    std::mt19937 random(19);
    int old_count = 0;
    int new_count = 0;
    for (int attempt = 0; attempt < 20; ++attempt) {
        const fs::path out = dir / ("out" + std::to_string(attempt));
        fs::copy(dir / "old", out, fs::copy_options::recursive);
        const auto delay = std::chrono::duration_cast<std::chrono::microseconds>(run_time) *
                           std::uniform_real_distribution<double>(0.1, 1.1)(random);
        Child run(sheet_args(roster, 2, out, true), dir / "kill");
        std::this_thread::sleep_for(delay);
        run.signal(SIGKILL);
        run.wait();
        { OutputFiles next(out, false); } // the next run tidies up
        const auto now = tree(out);
        EXPECT_TRUE(now == old_set || now == new_set) << "attempt " << attempt << " after " << delay.count() << " µs";
        EXPECT_FALSE(has_staging(out));
        (now == old_set ? old_count : new_count) += 1;
    }
    std::cout << "[ kill ] " << old_count << " old set(s), " << new_count << " new set(s)\n";
}

// F5: SIGTERM, SIGINT and SIGHUP stop the run after it has tidied up itself.
TEST(OutputSafety, AStopSignalLeavesNoStaging) {
    const fs::path dir = scratch_folder("safety-term");
    const fs::path roster = make_roster(dir, 40);
    ASSERT_EQ(run_process(QTUTOR_BINARY, sheet_args(roster, 1, dir / "old", false)).status, 0);
    const auto start = std::chrono::steady_clock::now();
    ASSERT_EQ(run_process(QTUTOR_BINARY, sheet_args(roster, 2, dir / "new", false)).status, 0);
    const auto run_time = std::chrono::steady_clock::now() - start;
    const auto old_set = tree(dir / "old");
    const auto new_set = tree(dir / "new");
    std::mt19937 random(5);
    int stopped = 0;
    // Each signal in turn, until one has stopped a run (a run on a loaded machine
    // may finish before the signal comes; the next attempt signals it sooner).
    for (int attempt = 0; attempt < 15 && (attempt < 3 || stopped == 0); ++attempt) {
        const int number = std::array{SIGTERM, SIGINT, SIGHUP}[attempt % 3];
        const fs::path out = dir / ("out" + std::to_string(attempt));
        fs::copy(dir / "old", out, fs::copy_options::recursive);
        Child run(sheet_args(roster, 2, out, true), dir / "term");
        const double late = attempt < 3 ? 0.8 : 0.8 / attempt;
        std::this_thread::sleep_for(std::chrono::duration_cast<std::chrono::microseconds>(run_time) *
                                    std::uniform_real_distribution<double>(0.2 * late / 0.8, late)(random));
        run.signal(number);
        const int status = run.wait();
        EXPECT_TRUE(status == 0 || status == 128 + number) << status << run.err();
        if (status != 0) ++stopped;
        EXPECT_FALSE(has_staging(out)) << "attempt " << attempt;
        const auto now = tree(out);
        if (run.signalled()) {
            // Ended by the signal's default action: before the run staged anything (a slow
            // start, as under AddressSanitizer) or after its commit, when there is nothing to tidy.
            EXPECT_TRUE(now == old_set || now == new_set) << "attempt " << attempt;
        } else if (status != 0) {
            // Stopped by qtutor's handler: rolled back, with one line saying so.
            EXPECT_EQ(line_count(run.err()), 1U) << run.err();
            EXPECT_TRUE(now == old_set) << "attempt " << attempt;
        } else {
            EXPECT_TRUE(now == new_set) << "attempt " << attempt;
        }
    }
    EXPECT_GT(stopped, 0);
}

// F1 (disk full): the forced run meets ENOSPC at a different point for each
// size of a small tmpfs, from its first file to the last; --out must be the
// old set each time it fails (one line, status 2, no staging left) and the new
// set when it fits. The tmpfs is mounted in a user and mount namespace of its
// own (`unshare`), which needs no privileges where user namespaces are allowed.
TEST(OutputSafety, ADiskFullAtAnyPointLeavesTheOldSet) {
    const fs::path dir = scratch_folder("safety-enospc");
    const fs::path roster = make_roster(dir, 5);
    const auto new_args = [&](const fs::path& out, bool force) {
        std::vector<std::string> args = {"sheet", "-q", "--students", roster.string(), "--sections", "all",
                                         "--count", "2", "--seed", "2", "--formats", "md,json", "--out", out.string()};
        if (force) args.emplace_back("--force");
        return args;
    };
    ASSERT_EQ(run_process(QTUTOR_BINARY, sheet_args(roster, 1, dir / "old", false)).status, 0);
    ASSERT_EQ(run_process(QTUTOR_BINARY, new_args(dir / "new", false)).status, 0);
    const auto old_set = tree(dir / "old");
    const auto new_set = tree(dir / "new");
    std::uintmax_t new_bytes = 0;
    for (const auto& entry : fs::recursive_directory_iterator(dir / "new")) {
        if (entry.is_regular_file()) new_bytes += (entry.file_size() + 4095) / 4096 * 4096; // tmpfs pages
    }
    fs::create_directories(dir / "mnt");
    int failed = 0;
    int fitted = 0;
    for (int step = 1; step <= 8; ++step) {
        // From a tenth of the new set's size to a little more than old and new together.
        const std::uintmax_t kib = (200 * 1024 + new_bytes * step * 15 / 100) / 1024;
        const fs::path result = dir / ("result" + std::to_string(step));
        std::string script = "mount -t tmpfs -o size=" + std::to_string(kib) + "k tmpfs '" + (dir / "mnt").string() +
                             "' || exit 77\ncp -a '" + (dir / "old").string() + "' '" + (dir / "mnt" / "out").string() +
                             "' || exit 78\n'" + std::string(QTUTOR_BINARY) + "'";
        for (const std::string& a : new_args(dir / "mnt" / "out", true)) script += " '" + a + "'";
        script += " 2>'" + result.string() + ".err'\necho $? >'" + result.string() + ".status'\ncp -a '" +
                  (dir / "mnt" / "out").string() + "' '" + result.string() + "'\n";
        const auto run = run_process("/usr/bin/unshare", {"--user", "--map-root-user", "--mount", "sh", "-c", script});
        if (run.status == 77) GTEST_SKIP() << "cannot mount a tmpfs in a user namespace here: " << run.err;
        ASSERT_EQ(run.status, 0) << run.err;
        const int status = std::stoi(read(result.string() + ".status"));
        const std::string err = read(result.string() + ".err");
        const auto now = tree(result);
        EXPECT_FALSE(has_staging(result)) << kib << " KiB";
        if (status == 0) {
            ++fitted;
            EXPECT_TRUE(now == new_set) << kib << " KiB";
        } else {
            ++failed;
            EXPECT_EQ(status, 2) << kib << " KiB: " << err;
            EXPECT_EQ(line_count(err), 1U) << err;
            EXPECT_NE(err.find("no space left on the device"), std::string::npos) << err;
            EXPECT_TRUE(now == old_set) << kib << " KiB: " << err;
        }
    }
    std::cout << "[ enospc ] " << failed << " size(s) full, " << fitted << " size(s) fitted\n";
    EXPECT_GE(failed, 5);
    EXPECT_GE(fitted, 1);
}
