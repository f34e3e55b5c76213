#include <iostream>
#include <nlohmann/json.hpp>

#include "core/fsm/fsm_validator.h"
#include "core/modules/module_registry.h"
#include "headless/cli_error.h"
#include "headless/command.h"

namespace automode::cli {

namespace {
nlohmann::json module_json(const ModuleSpec& m) {
  nlohmann::json params = nlohmann::json::array();
  for (const auto& p : m.params)
    params.push_back({{"flag", p.flag}, {"named_flag", p.named_flag}, {"symbol", p.symbol},
                      {"type", p.type == ParamType::Integer ? "integer" : "real"}, {"min", p.min}, {"max", p.max},
                      {"meaning", p.meaning}});
  return {{"id", m.id}, {"label", m.label}, {"name", m.name}, {"description", m.description}, {"parameters", params}};
}
}  // namespace

void register_modules(CLI::App& app, Action& action) {
  auto* c = app.add_subcommand("modules", "list the behaviours and conditions with their ids and parameters");
  auto json = std::make_shared<bool>(false);
  c->add_flag("--json", *json, "print JSON");
  c->callback([&action, json] {
    action = [json] {
      if (*json) {
        nlohmann::json j{{"behaviours", nlohmann::json::array()}, {"conditions", nlohmann::json::array()}};
        for (const auto& m : behaviours()) j["behaviours"].push_back(module_json(m));
        for (const auto& m : conditions()) j["conditions"].push_back(module_json(m));
        std::cout << j.dump(2) << "\n";
        return kExitOk;
      }
      auto print = [](const char* title, std::span<const ModuleSpec> list, const char* flag_suffix) {
        std::cout << title << "\n";
        for (const auto& m : list) {
          std::cout << "  " << m.id << "  " << m.label << " (" << m.name << ")";
          for (const auto& p : m.params)
            std::cout << "  --" << p.flag << flag_suffix << " " << p.symbol << " " << describe_domain(p);
          std::cout << "\n      " << m.description << "\n";
        }
      };
      print("behaviours (--sN ID):", behaviours(), "N");
      print("conditions (--cNxM ID):", conditions(), "NxM");
      return kExitOk;
    };
  });
}

}  // namespace automode::cli
