#pragma once
/// Where `automode export --to argos` points the .argos file for AutoMoDe's library and the loop
/// functions' build, so a user sets them once: the command-line option wins, then an environment
/// variable, then a small JSON config file, then the default relative path (docs/deployment.md).
#include <functional>
#include <optional>
#include <string>

namespace automode::cli {

inline constexpr char kAutomodeLibraryEnv[] = "AUTOMODE_LIBRARY";
inline constexpr char kLoopFunctionsBuildEnv[] = "AUTOMODE_LOOP_FUNCTIONS_BUILD";
inline constexpr char kAutomodeLibraryKey[] = "automode_library";
inline constexpr char kLoopFunctionsBuildKey[] = "loop_functions_build";

/// A variable of the environment; nullopt when unset or empty.
using EnvLookup = std::function<std::optional<std::string>(const char* name)>;
EnvLookup process_environment();

/// $XDG_CONFIG_HOME/automode-studio/argos.json, else $HOME/.config/automode-studio/argos.json;
/// empty when neither variable is set.
std::string argos_config_path(const EnvLookup& env);

struct ArgosPath {
  std::string value;
  std::string source;  ///< "--automode-library", "$AUTOMODE_LIBRARY", "FILE: \"automode_library\"" or "default"
};

struct ArgosPaths {
  ArgosPath automode_library;
  ArgosPath loop_functions_build;
};

/// The two paths from the options given (nullopt: not on the command line), the environment and
/// the config file; the file is read only when a path is given neither way, and a missing file is
/// no error. Throws UsageError naming the file (and the key) when it is not a JSON object of
/// non-empty strings under the two known keys.
ArgosPaths resolve_argos_paths(const std::optional<std::string>& automode_library_option,
                               const std::optional<std::string>& loop_functions_build_option, const EnvLookup& env);

}  // namespace automode::cli
