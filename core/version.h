#pragma once
/// The version recorded with every result (the project's VERSION in CMakeLists.txt). It is defined
/// in one generated file, so a version bump recompiles that file alone, not the whole tree.
namespace automode {

extern const char* const kAutomodeVersion;

}  // namespace automode
