// rnsim._rnsim.spatial: spatial plans and runs. The GIL is released while C++ simulates;
// Ctrl-C is polled. The result object has the planar run's attributes, so rnsim.Result
// serves both.
#include <optional>

#include "bindings.hpp"

namespace rnsim_py {

namespace {

namespace sp = rnsim::spatial;

struct SpatialRunOutput {
  std::vector<std::string> columns;
  std::vector<std::string> phase_names;
  Eigen::MatrixXd table;  // rows x columns
  std::string report_json, report_text;
  std::shared_ptr<const sp::Plan> plan;
};

SpatialRunOutput runSpatial(const sp::Plan& plan_in, const std::optional<std::string>& mode) {
  SpatialRunOutput out;
  auto copy = std::make_shared<sp::Plan>(plan_in);
  if (mode) sp::overrideSimMode(*copy, rnsim::simModeFromName(*mode), "mode");  // as rnsim run --mode
  out.plan = copy;
  const sp::Plan& plan = *out.plan;
  sp::TrajectoryColumns cols(plan.model, plan.phases);
  out.columns = cols.names();
  for (const auto& p : plan.phases) out.phase_names.push_back(p.name);
  std::vector<double> values;
  sp::SimResult res;
  {
    py::gil_scoped_release release;
    SignalPoll poll;
    sp::Simulator sim(plan.model, plan.options);
    const size_t w = static_cast<size_t>(cols.size());
    res = sim.run(plan.initial, plan.phases, [&](const sp::Sample& s) {
      values.resize(values.size() + w);
      cols.values(s, values.data() + values.size() - w);
      poll();
    });
  }
  const long rows = static_cast<long>(values.size()) / cols.size();
  out.table = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(values.data(), rows,
                                                                                                        cols.size());
  out.report_json = sp::reportJson(plan, res, "");
  out.report_text = sp::formatReport(plan, res);
  return out;
}

void writeSpatialCsv(const SpatialRunOutput& r, const std::string& path) {
  const sp::Plan& plan = *r.plan;
  for (const std::string& in : {plan.path, plan.urdf_path, plan.wheels_path})
    if (!in.empty() && in.front() != '<') rnsim::protectInput(in);
  rnsim::AtomicFile file(path);
  sp::TrajectoryColumns cols(plan.model, plan.phases);
  file.write(cols.header());
  std::string line;
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> t = r.table;
  for (long i = 0; i < t.rows(); ++i) {
    cols.formatRow(t.row(i).data(), line);
    file.write(line);
  }
  file.commit();
}

}  // namespace

void bindSpatialSim(py::module_& m) {
  py::class_<sp::TorquePhase>(m, "Phase", "One phase of a spatial plan: a joint torque law and wheel torques")
      .def_readonly("name", &sp::TorquePhase::name)
      .def_readonly("duration", &sp::TorquePhase::duration, "[s]")
      .def_property_readonly("controller", [](const sp::TorquePhase& p) { return std::string(p.controllerName()); })
      .def_readonly("torque", &sp::TorquePhase::torque, "torque: joint torques [N m or N]")
      .def_readonly("goal", &sp::TorquePhase::goal, "joint_pd: goal [rad or m]")
      .def_readonly("wheel_torque", &sp::TorquePhase::wheel_torque, "wheel motor torques [N m]");
  py::class_<sp::Plan, std::shared_ptr<sp::Plan>>(m, "Plan", "A spatial phase plan (docs/spatial.md), validated")
      .def_readonly("path", &sp::Plan::path)
      .def_readonly("name", &sp::Plan::name)
      .def_readonly("model", &sp::Plan::model, "the robot, with its wheels")
      .def_readonly("phases", &sp::Plan::phases)
      .def_readonly("notes", &sp::Plan::notes, "what the parser chose (e.g. attitude_joints: auto), one line each")
      .def_readonly("warnings", &sp::Plan::warnings, "what the CLI prints as warnings (a deprecated spelling), as planar plans'")
      .def_property_readonly("theta0", [](const sp::Plan& p) { return p.initial.theta; }, "initial joints [rad or m]")
      .def_property_readonly("formulation", [](const sp::Plan& p) { return std::string(sp::formulationName(p.options.formulation)); })
      .def("default_csv_path", &sp::Plan::defaultCsvPath);
  m.def("load_plan", &sp::loadPlan, py::arg("path"),
        "Reads and checks a spatial plan file: PlanError with the CLI's FILE:LINE:COL: KEY messages.");
  m.def("_plan_from_text", &sp::loadPlanString, py::arg("yaml"), py::arg("source"));
  py::class_<SpatialRunOutput>(m, "_RunOutput")
      .def_readonly("columns", &SpatialRunOutput::columns)
      .def_readonly("phase_names", &SpatialRunOutput::phase_names)
      .def_readonly("table", &SpatialRunOutput::table)
      .def_readonly("report_json", &SpatialRunOutput::report_json)
      .def_readonly("report_text", &SpatialRunOutput::report_text)
      .def("write_csv", &writeSpatialCsv, py::arg("path"));
  m.def("_run", &runSpatial, py::arg("plan"), py::arg("mode") = py::none());
  m.def("_plan_backend_text", [](const std::string& yaml, const std::string& source) {
    return rnsim::backendName(rnsim::planBackendString(yaml, source));
  });
  m.def("_plan_backend", [](const std::string& path) { return rnsim::planBackend(path) == rnsim::Backend::Spatial ? "spatial" : "planar"; },
        py::arg("path"));
}

}  // namespace rnsim_py
