#pragma once

#include <filesystem>
#include <string>

namespace qtutor::testing {

// A fresh, empty folder under the system's temporary directory, named after the
// process and `stem`, so that two test runs on one machine never share one;
// removed when the test program ends (kept when the environment has
// QTUTOR_KEEP_TEST_FILES, to look at a failure).
std::filesystem::path scratch_folder(const std::string& stem);

} // namespace qtutor::testing
