// The `vereshchagin` command-line program: the command line, and the exit statuses.
//   0  done (a singular task is still solved)
//   2  bad input (one line on stderr naming the file and the field) or a wrong command line (usage)
//   1  internal failure
// The commands: solve.cpp (with task_io.cpp for JSON and text_report.cpp), info.cpp, demo.cpp.

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli_error.hpp"
#include "commands.hpp"
#include "vereshchagin/version.hpp"

namespace vereshchagin::cli {

namespace {

const char* const kUsage =
    "usage: vereshchagin solve ROBOT.urdf TASK.json [--policy svd|ldlt|rrqr] [--format json|text]\n"
    "                          [--allow-nonphysical-inertia]\n"
    "                              solve one instant of a hybrid-dynamics task (task and result\n"
    "                              files: docs/task-format.md; TASK.json '-' reads standard input);\n"
    "                              the result is JSON on stdout, or a readable report with --format text\n"
    "       vereshchagin info ROBOT.urdf [--base fixed|floating|planar] [--allow-nonphysical-inertia]\n"
    "                              root, tips, DoF, masses, links and joints of a robot\n"
    "       vereshchagin demo      walk the KUKA LWR, then a two-armed torso, into singularities and\n"
    "                              show what the report detects (which constraint set lost what);\n"
    "                              then the stretched KUKA on a fixed, a planar and a floating base\n"
    "       vereshchagin spatial   a worked Plücker-transform example\n"
    "       vereshchagin --version print the version\n"
    "       vereshchagin --help    print this help\n"
    "options:\n"
    "  --policy P                  how the coupling matrix is factored (overrides the task's \"policy\";\n"
    "                              default svd)\n"
    "  --format F                  json (default) or text\n"
    "  --base B                    info: the joint between the world and the root link (default fixed;\n"
    "                              a task says it with its \"base\" key)\n"
    "  --allow-nonphysical-inertia load inertias that no rigid body has (e.g. KDL's LWR numbers)\n"
    "exit status: 0 solved (also when singular), 2 bad input or usage, 1 internal failure\n";

/// Splits the arguments after the command into positionals and options.
struct Arguments {
  std::vector<std::string> positional;
  std::string policy, format;
  RootJoint base = RootJoint::Fixed;
  bool allow_nonphysical_inertia = false;
};

Arguments parseArguments(const std::vector<std::string>& args, bool solve_options) {
  Arguments a;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.size() < 2 || arg.compare(0, 2, "--") != 0) {  // "-" (stdin) is a positional
      a.positional.push_back(arg);
      continue;
    }
    const std::size_t eq = arg.find('=');
    const std::string name = arg.substr(0, eq);
    auto value = [&]() -> std::string {
      if (eq != std::string::npos) return arg.substr(eq + 1);
      if (i + 1 >= args.size()) throw UsageError("option " + name + " needs a value");
      return args[++i];
    };
    if (name == "--allow-nonphysical-inertia" && eq == std::string::npos) {
      a.allow_nonphysical_inertia = true;
    } else if (solve_options && name == "--policy") {
      a.policy = value();
      if (!policyKindFromName(a.policy)) throw UsageError("--policy: unknown policy '" + a.policy + "' (expected svd, ldlt or rrqr)");
    } else if (!solve_options && name == "--base") {
      const std::string b = value();
      const std::optional<RootJoint> base = rootJointFromName(b);
      if (!base) throw UsageError("--base: unknown base '" + b + "' (expected fixed, floating or planar)");
      a.base = *base;
    } else if (solve_options && name == "--format") {
      a.format = value();
      if (a.format != "json" && a.format != "text")
        throw UsageError("--format: unknown format '" + a.format + "' (expected json or text)");
    } else {
      throw UsageError("unknown option '" + arg + "'");
    }
  }
  return a;
}

int run(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError("no command given");
  const std::string& command = args[0];
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (command == "--help" || command == "-h" || command == "help") {
    std::fputs(kUsage, stdout);
    return outputStatus();
  }
  if (command == "--version") {
    if (!rest.empty()) throw UsageError("--version takes no arguments");
    std::printf("vereshchagin %s\n", VERESHCHAGIN_VERSION_STRING);
    return outputStatus();
  }
  if (command == "demo" || command == "spatial") {
    if (!rest.empty()) throw UsageError(command + " takes no arguments");
    const int status = command == "demo" ? demoCommand() : spatialCommand();
    return status != 0 ? status : outputStatus();
  }
  if (command == "solve" || command == "info") {
    const bool solve = command == "solve";
    const Arguments a = parseArguments(rest, solve);
    const std::size_t expected = solve ? 2 : 1;
    if (a.positional.size() != expected)
      throw UsageError(command + " takes " + (solve ? "2 arguments (ROBOT.urdf TASK.json)" : "1 argument (ROBOT.urdf)") +
                       ", got " + std::to_string(a.positional.size()));
#ifndef VERESHCHAGIN_HAVE_URDF
    std::fprintf(stderr, "vereshchagin %s: this build has no URDF support (VERESHCHAGIN_WITH_URDF=OFF)\n", command.c_str());
    return 1;
#else
    if (!solve) return infoCommand(a.positional[0], a.allow_nonphysical_inertia, a.base);
    SolveOptions options;
    options.urdf_path = a.positional[0];
    options.task_path = a.positional[1];
    if (!a.policy.empty()) options.policy = policyKindFromName(a.policy);
    options.format = a.format == "text" ? OutputFormat::Text : OutputFormat::Json;
    options.allow_nonphysical_inertia = a.allow_nonphysical_inertia;
    return solveCommand(options);
#endif
  }
  throw UsageError("unknown command '" + command + "'");
}

}  // namespace

}  // namespace vereshchagin::cli

int main(int argc, char** argv) {
  using namespace vereshchagin::cli;
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const UsageError& e) {
    std::fprintf(stderr, "vereshchagin: %s\n%s", e.what(), kUsage);
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vereshchagin: internal error: %s\n", e.what());
    return 1;
  } catch (...) {
    std::fprintf(stderr, "vereshchagin: internal error (unknown exception)\n");
    return 1;
  }
}
