#pragma once
// Typed exceptions used inside semta. The CLI turns each into one line on
// stderr and an exit status: input errors (bad scene, flag, file, no device)
// exit 2, everything else exits 1.
#include <stdexcept>
#include <string>

namespace semta {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  virtual int exit_code() const noexcept { return 1; }
};

// Something the user supplied is wrong: a scene file, a --set override, a flag,
// a recording. The message names the file/line, the key and what was expected.
class InputError : public Error {
 public:
  using Error::Error;
  int exit_code() const noexcept override { return 2; }
};

// A scene that is well-formed TOML but violates the schema or physics.
class ConfigError : public InputError {
 public:
  using InputError::InputError;
};

// No usable OpenCL platform/device: a setup problem the user must fix.
class DeviceUnavailable : public InputError {
 public:
  using InputError::InputError;
};

// Reading or writing files failed.
class IoError : public Error {
 public:
  using Error::Error;
};

// A numerical contract was broken (NaN in a cube, singular matrix where none
// may be): always a bug or corrupt input, never silently passed on.
class NumericalError : public Error {
 public:
  using Error::Error;
};

// A broken contract between two parts of semta: a caller passed what the
// callee documents it never takes (records of two tracks to one smoother,
// a search position outside the sector). Always a bug, never bad input.
class InternalError : public Error {
 public:
  using Error::Error;
};

// The run was interrupted by SIGINT/SIGTERM; partial outputs were discarded.
class Interrupted : public Error {
 public:
  using Error::Error;
  int exit_code() const noexcept override { return 130; }
};

}  // namespace semta
