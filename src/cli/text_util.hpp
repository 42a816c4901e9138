#pragma once
// Small formatting helpers for the text output of the commands.

#include <cstdarg>
#include <cstdio>
#include <string>

namespace vereshchagin::cli {

/// printf into a std::string.
#if defined(__GNUC__)
__attribute__((format(printf, 1, 2)))
#endif
inline std::string format(const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  va_list copy;
  va_copy(copy, args);
  const int size = std::vsnprintf(nullptr, 0, fmt, copy);
  va_end(copy);
  std::string out(size > 0 ? static_cast<std::size_t>(size) : 0u, '\0');
  if (size > 0) std::vsnprintf(&out[0], out.size() + 1, fmt, args);
  va_end(args);
  return out;
}

/// `s` padded with spaces on the right to `width`.
inline std::string pad(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

/// "1 number", "7 numbers".
inline std::string count(long n, const std::string& noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

/// A number right-aligned in a column of width 13 (6 significant digits; −0 printed as 0).
inline std::string num(double x) { return format(" %12.6g", x == 0.0 ? 0.0 : x); }

}  // namespace vereshchagin::cli
