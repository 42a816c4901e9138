#pragma once
// The commands of the `vereshchagin` program. Each returns the exit status; bad input is thrown as
// InputError, a wrong command line as UsageError (see cli_error.hpp and main.cpp).

#include <optional>
#include <string>

#include "task.hpp"
#include "vereshchagin/model/model.hpp"

namespace vereshchagin::cli {

enum class OutputFormat { Json, Text };

struct SolveOptions {
  std::string urdf_path, task_path;
  std::optional<PolicyKind> policy;  ///< --policy: overrides the task's "policy"
  OutputFormat format = OutputFormat::Json;
  bool allow_nonphysical_inertia = false;
};

/// Loads the robot, reads the task, checks it against the robot and solves it (throws InputError).
SolveResult solveTask(const SolveOptions& options);

/// The same for a task already read and a robot already loaded (`full`, from options.urdf_path,
/// which names it in messages). The task fuzzer (tests/fuzz/) calls this.
SolveResult solveTask(const Task& task, const Model<double>& full, const SolveOptions& options);

int solveCommand(const SolveOptions& options);
int infoCommand(const std::string& urdf_path, bool allow_nonphysical_inertia, RootJoint base = RootJoint::Fixed);
int demoCommand();
int spatialCommand();

/// Text report of a result (text_report.cpp).
std::string resultToText(const SolveResult& result);

}  // namespace vereshchagin::cli
