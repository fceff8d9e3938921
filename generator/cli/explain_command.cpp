// phongc explain SCENE.json [--json]: every decision of the analysis, with its reason.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <memory>

#include "analyse/plan.h"
#include "cli/commands.h"
#include "cli/support.h"

namespace phongc::cli {
namespace {

struct ExplainArguments {
  std::string scene;
  bool json = false;
};

int explain(const ExplainArguments& args) {
  auto scene = load_scene_or_report(args.scene);
  if (!scene) return kInvalidInput;
  auto plan = plan_or_report(*scene, BuildFlags{});
  if (!plan) return kInvalidInput;
  if (args.json) {
    nlohmann::json decisions = nlohmann::json::array();
    for (const auto& d : plan->decisions)
      decisions.push_back({{"subject", d.subject}, {"action", d.action}, {"reason", d.reason}});
    std::puts(nlohmann::json{{"scene", plan->scene_name},
                             {"run_time_values", !plan->block.empty()},
                             {"decisions", decisions}}
                  .dump(2)
                  .c_str());
    return kSuccess;
  }
  fmt::print("{}:\n", plan->scene_name);
  for (const auto& d : plan->decisions) fmt::print("  {} {}: {}\n", d.subject, d.action, d.reason);
  return kSuccess;
}

}  // namespace

void add_explain_command(CLI::App& app, int& status) {
  auto args = std::make_shared<ExplainArguments>();
  CLI::App* command = app.add_subcommand("explain", "Print what the shader computes for a scene, and why");
  add_scene_argument(*command, args->scene);
  command->add_flag("--json", args->json, "Print JSON");
  command->callback([args, &status] { status = explain(*args); });
}

}  // namespace phongc::cli
