#pragma once
// Errors of the command-line program and how they map to exit statuses.
//   InputError  bad input (task file, URDF file, option value): exit 2, its message is one line that
//               names the file and the field ("task.json: constraints[0].directions[2]: ...").
//   UsageError  wrong command line: exit 2 with the usage text.
//   anything else is an internal failure: exit 1.

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace vereshchagin::cli {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(oneLine(message)) {}

  /// Newlines (e.g. in captured parser messages) become "; " so that the message stays one line;
  /// other control characters (a name from a task file may hold a NUL, which would end what() there)
  /// are shown as JSON writes them, \u0000.
  static std::string oneLine(const std::string& text) {
    std::string out;
    for (char c : text) {
      if (c == '\r') continue;
      if (c == '\n') {
        out += "; ";
      } else if (static_cast<unsigned char>(c) < 0x20 && c != '\t') {
        char escaped[8];
        std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
        out += escaped;
      } else {
        out += c;
      }
    }
    while (out.size() >= 2 && out.compare(out.size() - 2, 2, "; ") == 0) out.resize(out.size() - 2);
    return out;
  }
};

/// "<source>: <field>: <text>" (the field is left out when empty).
[[noreturn]] inline void failInput(const std::string& source, const std::string& field, const std::string& text) {
  throw InputError(source + ": " + (field.empty() ? std::string() : field + ": ") + text);
}

/// The exit status once the output is written: 1, with a message, when not all of it reached stdout
/// (a full disk, a closed pipe), else 0.
inline int outputStatus() {
  if (std::fflush(stdout) == 0 && !std::ferror(stdout)) return 0;
  std::fprintf(stderr, "vereshchagin: the output could not be written (%s)\n", std::strerror(errno));
  return 1;
}

class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace vereshchagin::cli
