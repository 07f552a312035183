#pragma once

namespace qtutor::cli {

// Runs qtutor with the command line; returns the exit status: 0 success,
// 1 a check that did not pass, 2 bad input (one line on stderr says why).
int run(int argc, char** argv);

} // namespace qtutor::cli
