#include "support/scratch_folder.hpp"

#include <unistd.h>

#include <cstdlib>
#include <system_error>
#include <vector>

namespace qtutor::testing {

namespace fs = std::filesystem;

namespace {

// Removes the scratch folders when the program ends.
class ScratchFolders {
public:
    ~ScratchFolders() {
        if (std::getenv("QTUTOR_KEEP_TEST_FILES") != nullptr) return;
        std::error_code ignored;
        for (const auto& folder : m_folders) fs::remove_all(folder, ignored);
    }
    void add(const fs::path& folder) { m_folders.push_back(folder); }

private:
    std::vector<fs::path> m_folders;
};

} // namespace

fs::path scratch_folder(const std::string& stem) {
    static ScratchFolders folders;
    const fs::path folder = fs::temp_directory_path() / ("qtutor-test-" + std::to_string(::getpid()) + "-" + stem);
    fs::remove_all(folder);
    fs::create_directories(folder);
    folders.add(folder);
    return folder;
}

} // namespace qtutor::testing
