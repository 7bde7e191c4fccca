#pragma once
// The command line of the three binaries (momentum, momentumd, momentum-controller): one parser
// (CLI11) and one form for everything around it — --help on every command with an example,
// --version with the git revision, errors that name the option and the value, the exit codes.
#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace momentum::cli {

// The exit codes of all three binaries (listed in every --help).
enum ExitCode : int {
  kExitOk = 0,         // done (for a plan: its status is OK)
  kExitError = 1,      // an error while running: a file that cannot be read or is malformed, ...
  kExitUsage = 2,      // a mistake on the command line
  kExitPlanNotOk = 3,  // a plan came back, but its status is not OK (TIMEOUT, INVALID_REQUEST, ...)
  kExitNoDaemon = 4,   // no momentumd answered
};

// A mistake on the command line found after parsing (exit code 2).
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// No momentumd answered (exit code 4).
class NoDaemonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The root command: its description, --version ("NAME VERSION (git REVISION)"), the exit codes.
void configureRoot(CLI::App& app);
// A command's --help ends with its examples and the exit codes.
void setExamples(CLI::App& command, const std::vector<std::string>& examples);

// Validators whose messages name the value ("'abc' is not a number"); CLI11 prefixes the option.
CLI::Validator number();                                 // finite
CLI::Validator positive();                               // finite and > 0
CLI::Validator nonNegative();                            // finite and >= 0
CLI::Validator numberIn(double lowest, double highest);  // finite, in [lowest, highest]
CLI::Validator wholeNumber(int lowest, int highest);     // an integer in [lowest, highest]

// Parses the command line and runs the chosen command's callback, which sets exit_code. Returns the
// process's exit code: a parse error or UsageError prints "NAME: message" and gives 2,
// NoDaemonError 4, any other exception 1 (each "NAME: message"); --help and --version print to stdout and give 0.
int run(CLI::App& app, int argc, char** argv, const int& exit_code);

}  // namespace momentum::cli
