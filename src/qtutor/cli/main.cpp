#include "qtutor/cli/app.hpp"

int main(int argc, char** argv) { return qtutor::cli::run(argc, argv); }
