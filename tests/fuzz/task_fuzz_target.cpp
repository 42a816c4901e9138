// Fuzz target: a task file on the KUKA LWR (a chain) and on the two-armed torso (a tree): parsed,
// checked against the robot, solved with the task's policy and written in both output formats. The
// input is either solved or rejected with cli::InputError; anything else is a defect.

#include <cstddef>
#include <cstdint>
#include <string>

#include "cli_error.hpp"
#include "commands.hpp"
#include "robot.hpp"
#include "task_io.hpp"

namespace {

const vereshchagin::Model<double>& robot(const char* file) {
  static const auto load = [](const char* f) {
    return vereshchagin::cli::loadRobot(std::string(VERESHCHAGIN_SOURCE_DIR) + "/robots/" + f, false);
  };
  static const vereshchagin::Model<double> kuka = load("kuka_lwr.urdf");
  static const vereshchagin::Model<double> torso = load("torso_two_arms.urdf");
  return std::string(file) == "kuka_lwr.urdf" ? kuka : torso;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace vereshchagin::cli;
  const std::string text(reinterpret_cast<const char*>(data), size);
  Task task;
  try {
    task = parseTask(text, "fuzz.json");
  } catch (const InputError&) {
    return 0;
  }
  for (const char* file : {"kuka_lwr.urdf", "torso_two_arms.urdf"}) {
    SolveOptions options;
    options.urdf_path = std::string("robots/") + file;
    options.task_path = "fuzz.json";
    try {
      const SolveResult result = solveTask(task, robot(file), options);
      if (resultToJson(result).empty() || resultToText(result).empty()) __builtin_trap();
    } catch (const InputError&) {
      // rejected with a message naming the field: fine
    }
  }
  return 0;
}
