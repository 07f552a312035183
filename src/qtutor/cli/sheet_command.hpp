#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "qtutor/cli/input_text.hpp"

namespace qtutor::cli {

// `qtutor sheet`: a homework sheet with its answer keys, one variant per student.
struct SheetOptions {
    std::vector<std::string> sections{"all"};
    int count = 2;
    std::uint64_t seed = 1;
    std::string difficulty = "medium";
    std::string title = "Quaternions: homework";
    std::string school;
    std::string course;
    std::string date;
    std::vector<std::string> points; // --points entries: "3", "product=8"
    std::string plan; // a plan file: sections, counts, levels, points, angles, axes (instead of the four above)
    std::string students; // roster CSV; empty for one anonymous sheet
    Encoding encoding = Encoding::Utf8; // of the roster
    int pdf_timeout = 60; // seconds pdflatex may take for one PDF
    int significant_figures = 3;   // how decimal answers are judged (CheckPolicy)
    double angle_tolerance = 0.1;  // degrees
    std::vector<std::string> formats{"md", "tex", "json"};
    std::string out = "sheet";
    std::string templates; // folder of templates overriding the built-in ones
    bool force = false;
    bool rationalize = false;
    bool no_pictures = false; // no rotation pictures in the answer keys
    bool exam = false;        // worksheets without the rules, with the exam's instructions
    bool quiet = false;
};

// Adds the `sheet` subcommand to app; when chosen, runs it and stores its exit status in *status.
void setup_sheet(CLI::App& app, int* status);

// Reads the options and the roster, runs the sheet job (render/sheet/sheet_job.hpp)
// and writes its files; all files or none. Throws qtutor::Error for bad
// options, rosters, templates, existing files, or a failed pdflatex.
int run_sheet(const SheetOptions& options);

} // namespace qtutor::cli
