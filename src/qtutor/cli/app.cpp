#include "qtutor/cli/app.hpp"

#include <iostream>

#include <CLI/CLI.hpp>

#include "qtutor/core/errors.hpp"
#include "qtutor/cli/error_report.hpp"

namespace qtutor::cli {

int run(int argc, char** argv) {
    CLI::App app{"qtutor: step-by-step worked solutions for quaternion algebra", "qtutor"};
    app.set_version_flag("--version", "qtutor 0.1.0");
    app.require_subcommand(1);

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        report_error(std::cerr, e.what());
        return 2;
    }
    return 0;
}

} // namespace qtutor::cli
