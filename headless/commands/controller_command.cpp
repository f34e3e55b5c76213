#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "core/sdk/automode/controller.h"
#include "headless/cli_error.h"
#include "headless/command.h"
#include "headless/controller_skeleton.h"
#include "headless/design_input.h"
#include "simulation/controller_process.h"

namespace automode::cli {

namespace fs = std::filesystem;

namespace {

fs::path own_directory() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : self.parent_path();
}

// the in-tree header first (this build), then an installed one
std::string sdk_search_dirs() {
  std::string dirs = "\"" AUTOMODE_SDK_SOURCE_DIR "\"";
  const fs::path installed = own_directory().parent_path() / "include";
  dirs += " \"" + installed.string() + "\" \"" AUTOMODE_SDK_INSTALL_DIR "\"";
  return dirs;
}

// Writes the project beside its destination, then renames it: either the whole skeleton exists or nothing.
void write_project(const fs::path& dir, const std::map<std::string, std::string>& files) {
  std::error_code ec;
  if (fs::exists(dir, ec) || fs::is_symlink(dir, ec))
    throw UsageError(dir.string() + ": already exists; choose another directory with -o, or remove it");
  const fs::path parent = fs::absolute(dir, ec).parent_path();
  if (!fs::is_directory(parent, ec)) throw UsageError(parent.string() + ": no such directory");
  const fs::path tmp = parent / (dir.filename().string() + ".tmp-" + std::to_string(::getpid()));
  fs::create_directory(tmp, ec);
  if (ec) throw UsageError(tmp.string() + ": cannot create: " + ec.message());
  for (const auto& [name, content] : files) {
    std::ofstream out(tmp / name, std::ios::binary);
    out << content;
    if (!out) {
      fs::remove_all(tmp, ec);
      throw UsageError((dir / name).string() + ": cannot write");
    }
  }
  fs::permissions(tmp / "run.sh", fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add, ec);
  fs::rename(tmp, dir, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove_all(tmp, ignored);
    throw UsageError(dir.string() + ": cannot create: " + ec.message());
  }
}

}  // namespace

void register_controller(CLI::App& app, Action& action) {
  auto* c = app.add_subcommand("controller", "U-Human controllers: new skeleton projects, library checks");
  c->require_subcommand(1);

  auto* make = c->add_subcommand("new", "write a controller project (CMake, the class, run.sh) that builds a .so");
  auto name = std::make_shared<std::string>();
  auto dir = std::make_shared<std::string>();
  auto task = std::make_shared<std::string>("aac");
  make->add_option("NAME", *name, "class and library name")->required();
  make->add_option("-o,--output", *dir, "project directory to create (default ./NAME); must not exist");
  make->add_option("--task", *task, "the task run.sh scores and shows by default");
  make->callback([&action, name, dir, task] {
    action = [name, dir, task] {
      if (const std::string wrong = check_controller_name(*name); !wrong.empty()) throw UsageError("NAME " + wrong);
      load_task(*task);  // a bad task is reported now, not at the first ./run.sh
      SkeletonSettings s;
      s.name = *name;
      s.task = *task;
      s.sdk_dirs = sdk_search_dirs();
      s.automode = (own_directory() / "automode").string();
      s.studio = (own_directory() / "automode-studio").string();
      s.host = controller_host_path();
      const fs::path where = dir->empty() ? fs::path(*name) : fs::path(*dir);
      write_project(where, controller_skeleton(s));
      std::cout << "wrote " << where.string() << "/: " << *name << ".cpp, CMakeLists.txt, run.sh, README.md\n"
                << "next: " << (where / "run.sh").string() << "   (builds, scores on " << *task
                << " and opens the studio)\n";
      return kExitOk;
    };
  });

  auto* check = c->add_subcommand("check", "load a controller library in its host and report its name or what is wrong");
  auto library = std::make_shared<std::string>();
  check->add_option("LIB", *library, "the .so")->required();
  check->callback([&action, library] {
    action = [library] {
      ExternalController spec;
      spec.library = *library;
      auto loaded = check_controller_library(spec);
      if (!loaded) throw UsageError(loaded.error().message);
      std::cout << *library << ": controller " << *loaded << ", ABI version " << AUTOMODE_CONTROLLER_ABI_VERSION
                << "\n";
      return kExitOk;
    };
  });
}

}  // namespace automode::cli
