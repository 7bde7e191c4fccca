#include "momentum/common/command_line.hpp"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "momentum/version.hpp"

namespace momentum::cli {

namespace {

constexpr const char* kExitCodes =
    "exit codes: 0 done (a plan: status OK), 1 error, 2 usage error, 3 plan not OK, 4 no momentumd answered";

// The text as a finite number, or an error message naming it.
std::string numberError(const std::string& text, double* value) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return "'" + text + "' is not a number";
  if (!std::isfinite(v)) return "'" + text + "' is not finite";
  *value = v;
  return "";
}

std::string fullName(const CLI::App& app) {
  std::string name = app.get_name();
  for (const CLI::App* p = app.get_parent(); p != nullptr; p = p->get_parent()) name = p->get_name() + " " + name;
  return name;
}

// The innermost command the words of argv name (options skipped); throws on a word that names no
// command where one is expected, which CLI11 itself reports only as "a subcommand is required".
CLI::App* commandNamed(CLI::App& app, int argc, char** argv) {
  CLI::App* current = &app;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') break;
    const auto subcommands = current->get_subcommands([](CLI::App*) { return true; });
    if (subcommands.empty()) break;
    CLI::App* next = nullptr;
    for (CLI::App* s : subcommands) {
      if (s->check_name(word)) next = s;
    }
    if (next == nullptr) {
      const std::string words = fullName(*current).substr(app.get_name().size());
      throw UsageError("unknown command '" + (words.empty() ? "" : words.substr(1) + " ") + word + "' (see " +
                       fullName(*current) + " --help)");
    }
    current = next;
  }
  return current;
}

}  // namespace

void configureRoot(CLI::App& app) {
  app.set_version_flag("--version", app.get_name() + " " + kVersion + " (git " + kGitRevision + ")");
  app.footer(kExitCodes);
  app.get_formatter()->column_width(34);
}

void setExamples(CLI::App& command, const std::vector<std::string>& examples) {
  std::string text = examples.size() == 1 ? "example:\n" : "examples:\n";
  for (const auto& e : examples) text += "  " + e + "\n";
  command.footer(text + "\n" + kExitCodes);
}

CLI::Validator number() {
  return CLI::Validator(
      [](std::string& text) {
        double v = 0.0;
        return numberError(text, &v);
      },
      "NUMBER");
}

CLI::Validator positive() {
  return CLI::Validator(
      [](std::string& text) {
        double v = 0.0;
        std::string error = numberError(text, &v);
        if (error.empty() && !(v > 0.0)) error = "must be > 0, got " + text;
        return error;
      },
      "> 0");
}

CLI::Validator nonNegative() {
  return CLI::Validator(
      [](std::string& text) {
        double v = 0.0;
        std::string error = numberError(text, &v);
        if (error.empty() && v < 0.0) error = "must be >= 0, got " + text;
        return error;
      },
      ">= 0");
}

CLI::Validator numberIn(double lowest, double highest) {
  std::ostringstream range;
  range << "[" << lowest << ", " << highest << "]";
  return CLI::Validator(
      [lowest, highest, range = range.str()](std::string& text) {
        double v = 0.0;
        std::string error = numberError(text, &v);
        if (error.empty() && (v < lowest || v > highest)) error = "must be in " + range + ", got " + text;
        return error;
      },
      "in " + range.str());
}

CLI::Validator wholeNumber(int lowest, int highest) {
  return CLI::Validator(
      [lowest, highest](std::string& text) {
        double v = 0.0;
        std::string error = numberError(text, &v);
        if (!error.empty()) return error;
        if (v != std::floor(v)) return "'" + text + "' is not a whole number";
        if (v < lowest || v > highest) {
          return "must be in [" + std::to_string(lowest) + ", " + std::to_string(highest) + "], got " + text;
        }
        return std::string();
      },
      "in [" + std::to_string(lowest) + ", " + std::to_string(highest) + "]");
}

int run(CLI::App& app, int argc, char** argv, const int& exit_code) {
  const std::string name = app.get_name();
  try {
    CLI::App* command = commandNamed(app, argc, argv);
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
      const bool needs_command = !command->get_subcommands([](CLI::App*) { return true; }).empty();
      if (needs_command && command->get_subcommands().empty()) {
        const CLI::App* parent = command->get_parent();
        std::cerr << fullName(*command) << ": a command is needed\n"
                  << command->help(parent == nullptr ? "" : fullName(*parent));
        return kExitUsage;
      }
      std::string message = e.what();
      for (const char* extras :
           {"The following argument was not expected: ", "The following arguments were not expected: "}) {
        if (message.rfind(extras, 0) == 0)
          message = "unexpected argument " + message.substr(std::string(extras).size());
      }
      std::cerr << fullName(*command) << ": " << message << " (see " << fullName(*command) << " --help)\n";
      return kExitUsage;
    }
    return exit_code;
  } catch (const UsageError& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return kExitUsage;
  } catch (const NoDaemonError& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return kExitNoDaemon;
  } catch (const std::exception& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return kExitError;
  }
}

}  // namespace momentum::cli
