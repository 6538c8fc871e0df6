// The rnsim subcommands: each registers its options on a CLI11 subcommand and runs.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "rnsim/errors.hpp"
#include "rnsim/io/atomic_file.hpp"
#include "rnsim/io/npy.hpp"

namespace rnsim_cli {

/// Documented exit codes (README, `rnsim --help`).
enum ExitCode : int {
  kOk = 0,
  kUsage = 2,             ///< bad command line
  kInputError = 3,        ///< plan, URDF or sweep file invalid
  kSimulationFailed = 4,  ///< CVODE failure or a controller that cannot act (singular split)
  kTaskFailed = 5,        ///< --strict: a task constraint violated or a goal not met
  kOutputError = 6,       ///< output file not writable
};

/// A bad command-line value found after CLI11's parse (e.g. --shard 3/2): exit 2.
class UsageError : public rnsim::Error {
 public:
  using rnsim::Error::Error;
};

/// Runs @p body, maps rnsim errors to exit codes and prints them as one line.
inline int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::cerr << "rnsim: usage error: " << e.what() << " (run 'rnsim --help')\n";
    return kUsage;
  } catch (const rnsim::PlanError& e) {
    std::cerr << "rnsim: error: " << e.what() << "\n";
    return kInputError;
  } catch (const rnsim::ModelError& e) {
    std::cerr << "rnsim: error: " << e.what() << "\n";
    return kInputError;
  } catch (const rnsim::IntegrationError& e) {
    std::cerr << "rnsim: integration failed: " << e.what() << "\n";
    return kSimulationFailed;
  } catch (const rnsim::ControlError& e) {
    std::cerr << "rnsim: controller failed: " << e.what() << "\n";
    return kSimulationFailed;
  } catch (const rnsim::Error& e) {
    std::cerr << "rnsim: error: " << e.what() << "\n";
    return kOutputError;
  } catch (const std::exception& e) {
    std::cerr << "rnsim: internal error: " << e.what() << "\n";
    return 70;
  }
}

/// Options of `rnsim run`.
struct RunOptions {
  std::string plan, csv, json, mode;
  bool strict = false, quiet = false, no_csv = false;
};

/// The trajectory file of `rnsim run`: CSV (@p Csv, e.g. rnsim::CsvWriter), or a NumPy
/// `.npy` file when the path ends in ".npy" (the same @p Columns, unformatted). Written
/// atomically: nothing appears at the path unless commit() is reached.
template <class Columns, class Csv>
class TrajectoryFile {
 public:
  template <class Model, class Phases>
  TrajectoryFile(const std::string& path, const Model& model, const Phases& phases) : file_(path) {
    if (!rnsim::isNpyPath(path)) {
      csv_.emplace(file_, model, phases);
      return;
    }
    columns_.emplace(model, phases);
    row_.resize(static_cast<size_t>(columns_->size()));
    std::vector<std::string> names;
    for (const auto& p : phases) names.push_back(p.name);
    npy_.emplace(file_, columns_->names(), names);
  }
  template <class Sample>
  void write(const Sample& s) {
    if (csv_) return csv_->write(s);
    columns_->values(s, row_.data());
    npy_->writeValues(row_.data());
  }
  void commit() {
    if (npy_) npy_->finish();
    file_.commit();
  }
  /// "csv: PATH (N rows)" or "npy: ...", for the report.
  std::string summary() const {
    return std::string(npy_ ? "npy: " : "csv: ") + file_.path() + " (" + std::to_string(npy_ ? npy_->rows() : csv_->rows()) +
           " rows)";
  }

 private:
  rnsim::AtomicFile file_;
  std::optional<Csv> csv_;
  std::optional<Columns> columns_;
  std::vector<double> row_;
  std::optional<rnsim::NpyWriter> npy_;
};

void setupRun(CLI::App& app, std::function<int()>& action);
void setupCheck(CLI::App& app, std::function<int()>& action);
void setupModel(CLI::App& app, std::function<int()>& action);
void setupSweep(CLI::App& app, std::function<int()>& action);
void setupControllers(CLI::App& app, std::function<int()>& action);

}  // namespace rnsim_cli
