#pragma once
// What every subcommand shares: exit statuses, loading with diagnostics
// printed, and options that mean the same everywhere.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "analyse/plan.h"
#include "common/diagnostic.h"
#include "pipeline/pipeline.h"
#include "scene/scene.h"

namespace phongc::cli {

enum ExitStatus : int {
  kSuccess = 0,
  kCheckFailed = 1,    // A shader ran but disagreed with the reference, or no device could run it.
  kInvalidInput = 2,   // A scene, samples file or command line that phongc refuses; nothing was written.
  kInternalError = 3,  // A generated shader failed to compile or validate: a phongc bug.
};

// Prints each diagnostic to stderr, one per line.
void report(const std::vector<Diagnostic>& diagnostics);

// Loads and checks a scene, reporting errors; nullopt when it is refused.
std::optional<Scene> load_scene_or_report(const std::string& path);

struct BuildFlags;
// The plan to build for `scene`: its own (the analysis), or with --uber the
// uber-shader's, if the scene fits it. Reports errors; nullopt on refusal.
std::optional<Plan> plan_or_report(const Scene& scene, const BuildFlags& flags);

// The positional SCENE.json argument every subcommand takes.
CLI::Option* add_scene_argument(CLI::App& command, std::string& path);

// Status for a failure of a stage after loading: an internal error unless the
// diagnostics are about the input (they then carry a pointer).
int status_for(const std::vector<Diagnostic>& diagnostics);

// --target-env, -O and --uber, shared by build, run and check.
struct BuildFlags {
  std::string target_env = "vulkan1.1";
  std::string optimisation = "performance";
  bool uber = false;
  UberLimits uber_limits;
  std::string precision;  // Empty: the scene's "precision", else fp32.
  std::string power = "automatic";
  std::string normalize = "scaled";
  std::string sum = "plain";
  void add_to(CLI::App& command);
  BuildOptions options() const;  // Validated by the CLI11 checks in add_to.
};

}  // namespace phongc::cli
