/// @file
/// The rnsim exception hierarchy. Every user error derives from rnsim::Error; its
/// what() is a single line that names the file, line, key and offending value where
/// they are known, so the CLI can print it as it is.
#pragma once

#include <stdexcept>
#include <string>

namespace rnsim {

/// Base class of every error rnsim throws on purpose.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// A robot model that cannot be built or used (non-planar URDF, bad mass, loop, ...).
class ModelError : public Error {
 public:
  using Error::Error;
};

/// A plan or sweep file that is malformed or asks for something impossible.
class PlanError : public Error {
 public:
  using Error::Error;
};

/// A request the controllers cannot honour (singular split, unknown joint index, ...).
class ControlError : public Error {
 public:
  using Error::Error;
};

/// CVODE reported a failure; the message carries the flag name, time and CVODE's text.
class IntegrationError : public Error {
 public:
  using Error::Error;
};

}  // namespace rnsim
