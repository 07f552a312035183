#include "qtutor/cli/output_files.hpp"

#include <fstream>
#include <system_error>

#include <unistd.h>

#include <fmt/format.h>

#include "qtutor/core/base/errors.hpp"

namespace qtutor::cli {

namespace fs = std::filesystem;

namespace {

// A staging folder name no other run uses at the same time.
fs::path make_staging(const fs::path& root) {
    for (int attempt = 0; attempt < 1000; ++attempt) {
        fs::path candidate = root / fmt::format(".qtutor-staging-{}-{}", static_cast<long>(::getpid()), attempt);
        std::error_code ec;
        if (fs::create_directory(candidate, ec)) return candidate;
    }
    throw Error(fmt::format("cannot create a staging folder in {}", root.string()));
}

} // namespace

OutputFiles::OutputFiles(fs::path root, bool force) : m_root(std::move(root)), m_force(force) {
    std::error_code ec;
    fs::create_directories(m_root, ec);
    if (ec || !fs::is_directory(m_root)) {
        throw Error(fmt::format("cannot create the output folder {}: {}", m_root.string(), ec ? ec.message() : "not a folder"));
    }
    m_staging = make_staging(m_root);
}

OutputFiles::~OutputFiles() {
    std::error_code ec;
    fs::remove_all(m_staging, ec); // nothing half-written stays behind
}

namespace {

void refuse_if_exists(const fs::path& path) {
    if (fs::exists(path)) throw Error(fmt::format("{} exists already (use --force to overwrite)", path.string()));
}

} // namespace

void OutputFiles::refuse_existing(const std::vector<fs::path>& relative_paths) const {
    if (m_force) return;
    for (const auto& relative : relative_paths) refuse_if_exists(m_root / relative);
}

fs::path OutputFiles::staged_path(const fs::path& relative_path) {
    const fs::path staged = m_staging / relative_path;
    std::error_code ec;
    fs::create_directories(staged.parent_path(), ec);
    if (ec) throw Error(fmt::format("cannot create {}: {}", staged.parent_path().string(), ec.message()));
    return staged;
}

void OutputFiles::adopt(const fs::path& relative_path) {
    if (!fs::exists(m_staging / relative_path)) {
        throw Error(fmt::format("{} was not written", relative_path.string()));
    }
    m_files.push_back(relative_path.generic_string());
}

fs::path OutputFiles::write(const fs::path& relative_path, std::string_view text) {
    const fs::path staged = staged_path(relative_path);
    std::ofstream out(staged, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) throw Error(fmt::format("cannot write {}", staged.string()));
    m_files.push_back(relative_path.generic_string());
    return staged;
}

void OutputFiles::commit() {
    if (!m_force) {
        for (const auto& relative : m_files) refuse_if_exists(m_root / relative);
    }
    for (const auto& relative : m_files) {
        const fs::path target = m_root / relative;
        std::error_code ec;
        fs::create_directories(target.parent_path(), ec);
        if (!ec) fs::rename(m_staging / relative, target, ec);
        if (ec) throw Error(fmt::format("cannot move {} into place: {}", target.string(), ec.message()));
    }
}

} // namespace qtutor::cli
