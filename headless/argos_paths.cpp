#include "headless/argos_paths.h"

#include <cstdlib>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "core/util/json_document.h"
#include "headless/atomic_file.h"
#include "headless/cli_error.h"
#include "tasks/argos_export.h"

namespace automode::cli {

namespace {

using Config = std::map<std::string, std::string>;

// the file's values by key; empty when the file does not exist
Config read_config(const std::string& path) {
  Config out;
  std::error_code ec;
  if (path.empty() || !std::filesystem::exists(path, ec)) return out;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(path));
  } catch (const nlohmann::json::parse_error& e) {
    throw UsageError(path + ": not valid JSON (byte " + std::to_string(e.byte) + ")");
  }
  if (!j.is_object())
    throw UsageError(path + ": expected a JSON object with \"" + kAutomodeLibraryKey + "\" and/or \"" +
                     kLoopFunctionsBuildKey + "\"");
  for (const auto& [key, value] : j.items()) {
    if (key != kAutomodeLibraryKey && key != kLoopFunctionsBuildKey)
      throw UsageError(path + ": unknown key \"" + key + "\" (expected \"" + kAutomodeLibraryKey + "\" or \"" +
                       kLoopFunctionsBuildKey + "\")");
    if (!value.is_string() || value.get<std::string>().empty())
      throw UsageError(path + ": \"" + key + "\" must be a non-empty path string, got " + value.dump());
    out[key] = value.get<std::string>();
  }
  return out;
}

}  // namespace

EnvLookup process_environment() {
  return [](const char* name) -> std::optional<std::string> {
    const char* v = std::getenv(name);
    if (v == nullptr || *v == '\0') return std::nullopt;
    return std::string(v);
  };
}

std::string argos_config_path(const EnvLookup& env) {
  if (auto xdg = env("XDG_CONFIG_HOME")) return *xdg + "/automode-studio/argos.json";
  if (auto home = env("HOME")) return *home + "/.config/automode-studio/argos.json";
  return "";
}

ArgosPaths resolve_argos_paths(const std::optional<std::string>& automode_library_option,
                               const std::optional<std::string>& loop_functions_build_option, const EnvLookup& env) {
  const ArgosExportOptions defaults;
  const std::string config_path = argos_config_path(env);
  std::optional<Config> config;  // read once, and only when needed
  auto resolve = [&](const std::optional<std::string>& option, const char* option_name, const char* env_name,
                     const char* key, const std::string& fallback) -> ArgosPath {
    if (option) return {*option, option_name};
    if (auto v = env(env_name)) return {*v, std::string("$") + env_name};
    if (!config) config = read_config(config_path);
    if (auto it = config->find(key); it != config->end()) return {it->second, config_path + ": \"" + key + "\""};
    return {fallback, "default"};
  };
  ArgosPaths out;
  out.automode_library = resolve(automode_library_option, "--automode-library", kAutomodeLibraryEnv,
                                 kAutomodeLibraryKey, defaults.automode_library);
  out.loop_functions_build = resolve(loop_functions_build_option, "--loop-functions-build", kLoopFunctionsBuildEnv,
                                     kLoopFunctionsBuildKey, defaults.loop_functions_build);
  return out;
}

}  // namespace automode::cli
