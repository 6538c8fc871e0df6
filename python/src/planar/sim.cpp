// Plans, runs and sweeps. The GIL is released while C++ simulates; Ctrl-C is polled and
// raises KeyboardInterrupt (no file is written by run or sweep; write_csv is atomic).
#include <algorithm>
#include <map>

#include "bindings.hpp"

namespace rnsim_py {

namespace {

// What rnsim.run returns to the Python layer: the trajectory as a (rows x columns) table
// of TrajectoryColumns values, the reports, and what write_csv needs.
struct RunOutput {
  std::vector<std::string> columns;
  std::vector<std::string> phase_names;
  Eigen::MatrixXd table;  // rows x columns
  std::string report_json, report_text;
  std::shared_ptr<const rnsim::Plan> plan;
};

using LawMap = std::map<std::string, LawHandle>;

// A copy of @p plan_in with the mode and phase laws overridden.
std::shared_ptr<const rnsim::Plan> withOverrides(const rnsim::Plan& plan_in, const std::optional<std::string>& mode,
                                                 const LawMap& laws) {
  auto plan = std::make_shared<rnsim::Plan>(plan_in);
  const rnsim::SimMode m = mode ? rnsim::simModeFromName(*mode) : plan->options.mode;
  for (const auto& entry : laws) {
    const std::string& name = entry.first;
    auto it = std::find_if(plan->phases.begin(), plan->phases.end(), [&](const rnsim::Phase& p) { return p.name == name; });
    if (it == plan->phases.end()) throw py::key_error("controllers: no phase '" + name + "' in plan '" + plan->name + "'");
    it->law = entry.second.law;
  }
  // the override, or the plan's own mode checked again (Plan.mode may have been set), with the laws given
  rnsim::overrideSimMode(*plan, m, "mode");
  return plan;
}

RunOutput runPlan(const rnsim::Plan& plan_in, const std::optional<std::string>& mode, const LawMap& laws) {
  std::shared_ptr<const rnsim::Plan> plan = withOverrides(plan_in, mode, laws);
  RunOutput out;
  out.plan = plan;
  rnsim::TrajectoryColumns cols(plan->model, plan->phases);
  out.columns = cols.names();
  for (const auto& p : plan->phases) out.phase_names.push_back(p.name);
  std::vector<double> values;
  rnsim::SimResult res;
  {
    py::gil_scoped_release release;
    SignalPoll poll;
    rnsim::Simulator sim(plan->model, plan->options);
    const size_t w = static_cast<size_t>(cols.size());
    res = sim.run(plan->theta0, plan->dtheta0, plan->phases, [&](const rnsim::Sample& s) {
      values.resize(values.size() + w);
      cols.values(s, values.data() + values.size() - w);
      poll();
    });
  }
  const long rows = static_cast<long>(values.size()) / cols.size();
  out.table = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      values.data(), rows, cols.size());
  out.report_json = rnsim::reportJson(*plan, res, "");
  out.report_text = rnsim::formatReport(*plan, res);
  return out;
}

void writeCsv(const RunOutput& r, const std::string& path) {
  if (!r.plan->path.empty() && r.plan->path.front() != '<') rnsim::protectInput(r.plan->path);
  if (!r.plan->urdf_path.empty()) rnsim::protectInput(r.plan->urdf_path);
  rnsim::AtomicFile file(path);
  rnsim::CsvWriter csv(file, r.plan->model, r.plan->phases);
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> t = r.table;
  for (long i = 0; i < t.rows(); ++i) csv.writeValues(t.row(i).data());
  file.commit();
}

void bindPlan(py::module_& m) {
  py::class_<rnsim::Phase>(m, "Phase", "One phase of a plan: its name, duration and law")
      .def_readonly("name", &rnsim::Phase::name, "phase name")
      .def_readonly("duration", &rnsim::Phase::duration, "[s]")
      .def_property_readonly(
          "law", [](const rnsim::Phase& p) { return p.law ? py::cast(LawHandle{p.law}) : py::none(); },
          "the phase's Law (None for open-loop torque)")
      .def_property_readonly(
          "controller", [](const rnsim::Phase& p) { return p.law ? p.law->kind() : std::string("torque"); },
          "controller name");
  py::class_<rnsim::Plan, std::shared_ptr<rnsim::Plan>>(m, "Plan", "A phase plan (docs/plan.md), validated")
      .def_readonly("path", &rnsim::Plan::path, "the plan file (or the source name of a dict)")
      .def_readonly("name", &rnsim::Plan::name, "plan name")
      .def_readonly("model", &rnsim::Plan::model, "the robot")
      .def_readonly("theta0", &rnsim::Plan::theta0, "initial joint positions [rad, m]")
      .def_readonly("phases", &rnsim::Plan::phases, "the phases in order")
      .def_readonly("warnings", &rnsim::Plan::warnings, "what the CLI prints as warnings (e.g. a target outside R_ex)")
      .def_readonly("notes", &rnsim::Plan::notes, "what the parser chose (e.g. attitude_joints: auto), one line each")
      .def_property(
          "mode", [](const rnsim::Plan& p) { return p.options.mode == rnsim::SimMode::Dynamic ? "dynamic" : "kinematic"; },
          [](rnsim::Plan& p, const std::string& v) { p.options.mode = rnsim::simModeFromName(v); },
          "simulation mode, 'kinematic' or 'dynamic' (run() checks that every phase can run in it)")
      .def("default_csv_path", &rnsim::Plan::defaultCsvPath, "where the CLI writes the CSV by default");
  m.def("load_plan", &rnsim::loadPlan, py::arg("path"),
        "Reads and validates a plan file: PlanError / ModelError with the CLI's FILE:LINE:COL: KEY messages.");
  m.def(
      "_plan_from_text",
      [](const std::string& yaml, const std::string& source, const std::optional<rnsim::Model>& model) {
        return model ? rnsim::loadPlanString(yaml, source, *model) : rnsim::loadPlanString(yaml, source);
      },
      py::arg("yaml"), py::arg("source"), py::arg("model") = py::none());
}

void bindRun(py::module_& m) {
  py::class_<RunOutput>(m, "_RunOutput")
      .def_readonly("columns", &RunOutput::columns)
      .def_readonly("phase_names", &RunOutput::phase_names)
      .def_readonly("table", &RunOutput::table)
      .def_readonly("report_json", &RunOutput::report_json)
      .def_readonly("report_text", &RunOutput::report_text)
      .def("write_csv", &writeCsv, py::arg("path"));
  m.def("_run", &runPlan, py::arg("plan"), py::arg("mode") = py::none(), py::arg("controllers") = LawMap());
}

struct SweepOutput {
  std::string header, summary;
  std::vector<std::string> rows;
};

SweepOutput runSweep(const rnsim::SweepPlan& plan, int jobs, int k, int n) {
  if (jobs < 1) throw py::value_error("jobs must be >= 1");
  if (n < 1 || k < 1 || k > n) throw py::value_error("shard must be (k, n) with 1 <= k <= n");
  const rnsim::Shard shard{k, n};
  SweepOutput out;
  out.header = rnsim::sweepCsvHeader(plan);
  rnsim::SweepSummary sums(plan.lawNames());
  {
    py::gil_scoped_release release;
    SignalPoll poll;
    rnsim::SweepCaseStream cases(plan, shard);
    rnsim::runSweep(
        plan.runner(), [&](rnsim::SweepCase& c) { return cases.next(c); },
        [&](const rnsim::SweepCase& c, const rnsim::CaseResult& r) {
          out.rows.push_back(rnsim::sweepCsvRow(plan, c, r, shard));
          sums.add(rnsim::sweepRecord(plan, c, r));
          poll();
        },
        jobs, shard.caseCount(plan.caseCount()));
  }
  out.summary = rnsim::formatSummary(sums.rows()) + rnsim::sweepSettingsLine(plan);
  return out;
}

void bindSweep(py::module_& m) {
  py::class_<rnsim::SweepPlan>(m, "SweepPlan", "A parsed sweep file (docs/sweeps.md)")
      .def_readonly("path", &rnsim::SweepPlan::path, "the sweep file")
      .def_readonly("fingerprint", &rnsim::SweepPlan::fingerprint, "16 hex digits of the sweep file and its URDF")
      .def_readonly("warnings", &rnsim::SweepPlan::warnings, "what to fix (a deprecated spelling), as a plan's")
      .def_property_readonly("name", [](const rnsim::SweepPlan& p) { return p.spec.name; }, "sweep name")
      .def_property_readonly(
          "model",
          [](const rnsim::SweepPlan& p) -> py::object {
            if (p.spatial) return py::cast(p.spatial->model);
            return py::cast(p.spec.model);
          },
          "the robot (rnsim.Model, or rnsim.spatial.Model for a spatial sweep)")
      .def_property_readonly(
          "backend", [](const rnsim::SweepPlan& p) { return p.backend == rnsim::Backend::Spatial ? "spatial" : "planar"; },
          "'planar' or 'spatial'")
      .def_property_readonly("case_count", &rnsim::SweepPlan::caseCount, "cases (starts x targets x laws)")
      .def_property_readonly("law_names", &rnsim::SweepPlan::lawNames, "the laws' controller names");
  m.def("load_sweep", &rnsim::loadSweep, py::arg("path"), "Reads and validates a sweep file (PlanError as the CLI).");
  m.def("_sweep_from_text", &rnsim::loadSweepString, py::arg("yaml"), py::arg("source"));
  py::class_<SweepOutput>(m, "_SweepOutput")
      .def_readonly("header", &SweepOutput::header)
      .def_readonly("rows", &SweepOutput::rows)
      .def_readonly("summary", &SweepOutput::summary);
  m.def("_sweep", &runSweep, py::arg("plan"), py::arg("jobs"), py::arg("k"), py::arg("n"));
}

}  // namespace

void bindSim(py::module_& m) {
  bindPlan(m);
  bindRun(m);
  bindSweep(m);
}

}  // namespace rnsim_py
