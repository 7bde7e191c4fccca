#pragma once
#include <string>
#include <vector>

namespace momentum::cli {

// Each command takes the arguments after its name and returns the process exit code.
int modelInspect(const std::vector<std::string>& args);
int plan(const std::vector<std::string>& args);
int demo(const std::vector<std::string>& args);
int bench(const std::vector<std::string>& args);
int submit(const std::vector<std::string>& args);
int status(const std::vector<std::string>& args);
int load(const std::vector<std::string>& args);
int benchDaemon(const std::vector<std::string>& args);
int report(const std::vector<std::string>& args);

}  // namespace momentum::cli
