// One error style for a block's validation of its parameters: the dotted path of the
// field (in the block's own struct, e.g. "drive.speed_loop.rate_Hz") and what is wrong
// with it ("must be current_loop.rate_Hz / an integer >= 1, got 3000"). Blocks throw it
// as FieldErrorException, which is a std::invalid_argument whose what() is
// "field_path: message"; the scenario loader maps field_path to the key and its
// position in the file without reading the text.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace heavesim {

struct FieldError {
  std::string field_path;  // "drive.motor.electrical.R_s_ohm", "control.pi.kp_1ps"
  std::string message;     // "must be > 0 and finite, got -1"

  std::string What() const { return field_path + ": " + message; }
  bool operator==(const FieldError&) const = default;
};

class FieldErrorException : public std::invalid_argument {
 public:
  explicit FieldErrorException(FieldError error)
      : std::invalid_argument(error.What()), error_(std::move(error)) {}
  const FieldError& error() const { return error_; }

 private:
  FieldError error_;
};

}  // namespace heavesim
