#pragma once
// Errors the library reports for invalid input. Each message names the file, field or value
// at fault and says what would fix it; the CLI prints it as "error: ..." and exits non-zero.

#include <stdexcept>
#include <string>

namespace waymark {

// Base of every error waymark throws on purpose.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// A value given by the caller is out of range or malformed (a grid of 1x5, "28" without unit).
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

// A file, video or camera could not be opened, read or written.
class IoError : public Error {
 public:
  using Error::Error;
};

// A file was read but its content does not follow the expected format.
class FormatError : public Error {
 public:
  using Error::Error;
};

}  // namespace waymark
