#include "momentum/common/install_paths.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace momentum {

namespace {

// <prefix>/share/momentum of the running binary, when its layout is an installed one ("" if not).
std::filesystem::path installedShareDir() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return {};
  const std::filesystem::path share = exe.parent_path().parent_path() / "share" / "momentum";
  return std::filesystem::is_directory(share, error) ? share : std::filesystem::path();
}

}  // namespace

std::string configDir() {
  if (const char* dir = std::getenv("MOMENTUM_CONFIG_DIR"); dir != nullptr && *dir != '\0') return dir;
  const std::filesystem::path share = installedShareDir();
  if (!share.empty()) return (share / "config").string();
  return MOMENTUM_CONFIG_DIR;
}

std::string installedDataFile(const std::string& relative, const std::string& build_tree_path) {
  const std::filesystem::path share = installedShareDir();
  std::error_code error;
  if (!share.empty() && std::filesystem::exists(share / relative, error)) return (share / relative).string();
  return build_tree_path;
}

}  // namespace momentum
