#include "qtutor/cli/app.hpp"

#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "qtutor/cli/check_command.hpp"
#include "qtutor/cli/error_report.hpp"
#include "qtutor/cli/grade_command.hpp"
#include "qtutor/cli/output_files.hpp"
#include "qtutor/cli/practice_command.hpp"
#include "qtutor/cli/sheet_command.hpp"
#include "qtutor/cli/solve_command.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/version.hpp"

namespace qtutor::cli {

int run(int argc, char** argv) {
    CLI::App app{"qtutor: step-by-step worked solutions for quaternion algebra (chapter 7)", "qtutor"};
    app.set_version_flag("--version", std::string(program_version));
    app.require_subcommand(1);
    app.footer(kinds_help());

    int status = 0;
    setup_solve(app, &status);
    setup_sheet(app, &status);
    setup_check(app, &status);
    setup_grade(app, &status);
    setup_practice(app, &status);

    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {
        return app.exit(e); // --help, --version
    } catch (const CLI::ParseError& e) {
        report_error(std::cerr, e.what());
        return 2;
    } catch (const Interrupted& e) {
        report_error(std::cerr, e.what());
        return 128 + e.signal(); // as the shell reports a run a signal ended
    } catch (const InputError& e) {
        report_input_error(std::cerr, e);
        return 2;
    } catch (const Error& e) {
        report_error(std::cerr, e.what());
        return 2;
    } catch (const std::exception& e) {
        // A bug, not the user's fault: say so plainly instead of aborting.
        report_error(std::cerr, std::string("internal error: ") + e.what());
        return 70;
    }
    return status;
}

} // namespace qtutor::cli
