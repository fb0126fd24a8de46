// Checks of the paths named on the command line, run by CLI11 while it parses, so that a path the
// command cannot use is refused before any work starts (exit code 2, one line naming the flag):
// an input that does not exist, an output file whose folder is missing or not writable, an
// output that is a folder where a file is wanted, and the reverse.
#pragma once

#include <CLI/CLI.hpp>

namespace icub::cli {

// A file the command writes: not a folder; its folder exists and a file can be created in it; an
// existing file can be overwritten. Nothing is created by the check.
const CLI::Validator& output_file();

// A folder the command writes into (created when missing): if it exists it is a folder a file
// can be created in; otherwise its nearest existing ancestor is such a folder.
const CLI::Validator& output_directory();

// An existing regular file (CLI::ExistingFile, with the message in our words).
const CLI::Validator& input_file();

// An existing folder.
const CLI::Validator& input_directory();

}  // namespace icub::cli
