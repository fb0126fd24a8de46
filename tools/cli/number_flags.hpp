// The numbers of the command line, checked where they enter: CLI11 reads "nan", "inf" and
// 1e400 into a double, and "-1" into an unsigned seed (as 2^64 − 1), without a word. After
// parsing, every given value of a number flag is read again here; a non-finite or huge floating
// point value, or a negative or too large unsigned one, is a usage error naming the flag.
// (Flags made from option tables are parsed, and checked the same way, by the table.)
#pragma once

#include <CLI/CLI.hpp>

namespace icub::cli {

// Checks the parsed subcommands of `app` (recursively); throws icub::usage_error.
void check_number_flags(const CLI::App& app);

}  // namespace icub::cli
