#pragma once
// JSON in and out: the only code of the project that touches JSON (nlohmann-json).

#include <string>

#include "task.hpp"

namespace vereshchagin::cli {

/// Reads a task file ("-" = standard input, named "<stdin>" in messages) and checks everything that
/// does not need the robot. Throws InputError ("<file>: <field>: <what is wrong>").
Task readTaskFile(const std::string& path);

/// The same from a string; `source` names it in messages.
Task parseTask(const std::string& text, const std::string& source);

/// The result file (JSON, the documented fields in the documented order, then the extensions).
std::string resultToJson(const SolveResult& result);

}  // namespace vereshchagin::cli
