#pragma once
// The exception every set-up step (building a model, loading a file, sizing a solver) throws.
// Real-time calls never throw: they report through return values.

#include <stdexcept>
#include <string>

namespace vereshchagin {

class ModelError : public std::runtime_error {
 public:
  explicit ModelError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace vereshchagin
