// `rnsim model ROBOT.urdf`: print the parsed planar model.
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "rnsim/control/diagnostics.hpp"
#include "rnsim/io/spatial_output.hpp"
#include "rnsim/io/urdf.hpp"

namespace rnsim_cli {

namespace {
struct ModelOptions {
  std::string urdf, ee_link, backend = "auto";
  std::vector<double> ee_offset;
};

int printSpatial(const ModelOptions& opt) {
  rnsim::spatial::UrdfOptions uo;
  uo.end_effector_link = opt.ee_link;
  if (opt.ee_offset.size() == 2) throw UsageError("--ee-offset takes 3 numbers (x y z) for a spatial robot");
  if (opt.ee_offset.size() == 3) uo.end_effector_offset = Eigen::Vector3d(opt.ee_offset[0], opt.ee_offset[1], opt.ee_offset[2]);
  std::cout << rnsim::spatial::describeModel(rnsim::spatial::loadUrdf(opt.urdf, uo));
  return kOk;
}
}  // namespace

void setupModel(CLI::App& app, std::function<int()>& action) {
  auto opt = std::make_shared<ModelOptions>();
  CLI::App* c = app.add_subcommand("model", "Print a URDF robot as rnsim parses it (bodies, joints, inertias, frames)");
  c->add_option("urdf", opt->urdf, "Robot description (URDF, planar or spatial)")->required();
  c->add_option("--backend", opt->backend,
                "planar, spatial, or auto (default): planar if every joint keeps the robot in the xy plane")
      ->check(CLI::IsMember({"auto", "planar", "spatial"}));
  c->add_option("--ee-link", opt->ee_link, "End-effector link (default: the only massless leaf frame)");
  c->add_option("--ee-offset", opt->ee_offset, "End-effector point in that link's frame [m] (x y, or x y z spatial)")
      ->expected(2, 3);
  c->callback([&action, opt] {
    action = [opt]() -> int {
      if (opt->backend == "spatial" || (opt->backend == "auto" && !rnsim::urdfIsPlanar(opt->urdf))) return printSpatial(*opt);
      if (opt->ee_offset.size() == 3) throw UsageError("--ee-offset takes 2 numbers (x y) for a planar robot");
      rnsim::UrdfOptions uo;
      uo.end_effector_link = opt->ee_link;
      if (opt->ee_offset.size() == 2) uo.end_effector_offset = Eigen::Vector2d(opt->ee_offset[0], opt->ee_offset[1]);
      const rnsim::Model m = rnsim::loadUrdf(opt->urdf, uo);
      std::printf("robot '%s': %d bodies, %d moving joints, total mass %.6g kg\n", m.name.c_str(), m.nb(), m.nj(),
                  m.totalMass());
      std::printf("%-4s %-16s %-10s %-16s %10s %22s %12s  %-14s %s\n", "#", "body", "joint", "joint name", "mass [kg]",
                  "CoM [m]", "izz [kg m2]", "origin [m]", "yaw [deg]");
      for (int i = 0; i < m.nb(); ++i) {
        const rnsim::Body& b = m.bodies[i];
        char com[64], org[64];
        std::snprintf(com, sizeof com, "(%.4g, %.4g)", b.com.x(), b.com.y());
        std::snprintf(org, sizeof org, "(%.4g, %.4g)", b.joint_xy.x(), b.joint_xy.y());
        const std::string jt = i == 0 ? "floating" : rnsim::jointTypeName(b.joint) +
                                                         std::string(b.joint == rnsim::JointType::Revolute && b.axis_sign < 0 ? " -z" : "");
        std::printf("%-4d %-16s %-10s %-16s %10.6g %22s %12.6g  %-14s %.6g\n", i, b.name.c_str(), jt.c_str(),
                    i == 0 ? "-" : b.joint_name.c_str(), b.mass, com, b.izz, i == 0 ? "-" : org,
                    b.joint_angle * 180 / M_PI);
      }
      for (const auto& f : m.frames)
        std::printf("frame '%s': (%.6g, %.6g) m in body '%s'\n", f.name.c_str(), f.offset.x(), f.offset.y(),
                    m.bodies[f.body].name.c_str());
      std::printf("end-effector '%s': (%.6g, %.6g) m in body '%s'\n", m.endEffector().name.c_str(), m.endEffector().offset.x(),
                  m.endEffector().offset.y(), m.bodies[m.endEffector().body].name.c_str());
      try {
        const rnsim::AccessibleArea a = rnsim::accessibleArea(m);
        std::printf("accessible area (eq. 10): R_ex = -l_1 + sum l_free = -%.6g + %.6g = %.6g m (%s)\n",
                    a.attitude_link, a.free_reach, a.radius,
                    a.valid ? "valid: l_1 < sum l_free" : "invalid: needs l_1 < sum l_free");
      } catch (const rnsim::ModelError& e) {
        std::printf("accessible area: not defined (%s)\n", e.what());
      }
      return kOk;
    };
  });
}

}  // namespace rnsim_cli
