// Sweep files (yaml-cpp) and sweep CSVs.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "rnsim/io/output.hpp"
#include "rnsim/io/sweep.hpp"
#include "rnsim/io/urdf.hpp"
#include "controller_params.hpp"
#include "yaml_field.hpp"

namespace fs = std::filesystem;

namespace rnsim {

using namespace yamlio;

std::vector<std::string> SweepPlan::lawNames() const {
  std::vector<std::string> v;
  for (const SweepLaw& l : spec.laws) v.push_back(l.kind);
  return v;
}

namespace {

// Lengths along the end-effector chain from joint 1 (serial chains).
void chainGeometry(const Model& m, double& r_ex, double& reach) {
  const AccessibleArea a = accessibleArea(m);
  r_ex = a.radius;
  reach = a.attitude_link + a.free_reach;
}

std::string num(double v) {
  std::string s;
  appendNumber(s, v);
  return s;
}

}  // namespace

SweepPlan loadSweepString(const std::string& yaml, const std::string& path) {
  const YAML::Node root = parseYaml(yaml, path);
  const Field top(path, root, "", root.Mark());
  if (!root.IsMap()) top.fail("a sweep must be a mapping with keys model, laws, starts, targets, ...");
  top.allowOnly({"name", "model", "mode", "integrator", "time_limit", "tolerance", "sample_dt", "laws", "starts",
                 "targets"});
  SweepPlan sp;
  sp.path = path;
  SweepSpec& spec = sp.spec;
  spec.name = top.has("name") ? top["name"].text() : fs::path(path).stem().string();

  const Field mf = top["model"];
  std::string urdf_path;
  spec.model = parseModel(mf, path, urdf_path);
  try {
    chainGeometry(spec.model, spec.r_ex, spec.reach);
  } catch (const ModelError& e) {
    mf["urdf"].fail(e.what());
  }
  const Model& m = spec.model;
  const int n = m.nj();

  spec.options.mode = SimMode::Kinematic;
  if (top.has("mode")) spec.options.mode = top["mode"].choice({"kinematic", "dynamic"}) == "dynamic" ? SimMode::Dynamic : SimMode::Kinematic;
  spec.options.integrator.method = Method::Bdf;  // converged PTP cases are mildly stiff
  spec.options.integrator.rtol = 1e-10;
  spec.options.integrator.atol = 1e-12;
  if (top.has("integrator")) parseIntegrator(top["integrator"], spec.options.integrator);
  spec.time_limit = positiveOr(top, "time_limit", 60);
  spec.tolerance = positiveOr(top, "tolerance", 1e-3);
  spec.options.output_dt = positiveOr(top, "sample_dt", 0.1);

  // laws
  const Field lf = top["laws"];
  if (!lf.node().IsSequence() || lf.size() == 0) lf.fail("expected a non-empty list of laws, got " + lf.shown());
  std::set<std::string> seen;
  for (size_t i = 0; i < lf.size(); ++i) {
    const Field f = lf.at(i);
    f.requireMap();
    SweepLaw l;
    std::vector<std::string> sweepable;
    for (const ControllerSpec& c : controllers())
      if (c.goal == GoalKind::EndEffector && c.goal_frame_A) sweepable.push_back(c.name);
    l.kind = f["controller"].choice(sweepable);
    if (!seen.insert(l.kind).second) f["controller"].fail("law '" + l.kind + "' listed twice");
    const ControllerSpec& cs = controller(l.kind);
    std::vector<std::string> allowed = {"controller"};
    for (const ParamSpec& ps : cs.params) allowed.push_back(ps.key);
    f.allowOnly(allowed);
    l.params = readControllerParams(f, cs, m);
    spec.laws.push_back(l);
  }

  // starts
  std::vector<Eigen::VectorXd> starts;
  {
    const Field sf = top["starts"];
    sf.allowOnly({"random", "grid", "ranges_deg", "exclude"});
    Eigen::MatrixXd ranges(n, 2);
    for (int k = 0; k < n; ++k) ranges.row(k) << -180, 180;
    if (sf.has("ranges_deg")) {
      const Field rf = sf["ranges_deg"];
      if (!rf.node().IsSequence() || static_cast<int>(rf.size()) != n) rf.fail("expected " + std::to_string(n) + " [min, max] pairs");
      for (int k = 0; k < n; ++k) {
        const Eigen::VectorXd r = rf.at(k).vector(2);
        if (!(r(0) <= r(1))) rf.at(k).fail("min must be <= max");
        ranges.row(k) = r.transpose();
      }
    }
    int ex_joint = -1;
    double ex_lo = 0, ex_hi = 180;
    if (sf.has("exclude")) {
      const Field ef = sf["exclude"];
      ef.allowOnly({"joint", "min_abs_deg", "max_abs_deg"});
      ex_joint = jointRef(ef["joint"], m);
      ex_lo = nonNegativeOr(ef, "min_abs_deg", 0);
      ex_hi = positiveOr(ef, "max_abs_deg", 180);
      if (!(ex_lo < ex_hi)) ef.fail("min_abs_deg must be < max_abs_deg");
    }
    auto keep = [&](const Eigen::VectorXd& th) {
      if (ex_joint < 0) return true;
      const double a = std::abs(std::remainder(th(ex_joint), 360.0));
      return a >= ex_lo && a <= ex_hi;
    };
    if (sf.has("random") == sf.has("grid")) sf.fail("give exactly one of 'random' or 'grid'");
    if (sf.has("random")) {
      const Field rf = sf["random"];
      rf.allowOnly({"count", "seed"});
      const long count = static_cast<long>(rf["count"].positive());
      std::mt19937_64 rng(static_cast<uint64_t>(nonNegativeOr(rf, "seed", 1)));
      std::uniform_real_distribution<double> u(0, 1);
      long tries = 0;
      while (static_cast<long>(starts.size()) < count) {
        Eigen::VectorXd th(n);
        for (int k = 0; k < n; ++k) th(k) = ranges(k, 0) + u(rng) * (ranges(k, 1) - ranges(k, 0));
        if (keep(th)) starts.push_back(th * kDeg);
        if (++tries > 1000 * count) sf["exclude"].fail("the exclusion rejects (almost) every random start");
      }
    } else {
      const Field gf = sf["grid"];
      gf.allowOnly({"steps"});
      const Eigen::VectorXd steps = gf["steps"].vector(n);
      std::vector<int> st(n);
      for (int k = 0; k < n; ++k) {
        if (steps(k) < 1 || steps(k) != std::floor(steps(k))) gf["steps"].fail("steps must be whole numbers >= 1");
        st[k] = static_cast<int>(steps(k));
      }
      std::vector<int> idx(n, 0);
      for (;;) {
        Eigen::VectorXd th(n);
        for (int k = 0; k < n; ++k)
          th(k) = st[k] == 1 ? 0.5 * (ranges(k, 0) + ranges(k, 1))
                             : ranges(k, 0) + idx[k] * (ranges(k, 1) - ranges(k, 0)) / (st[k] - 1);
        if (keep(th)) starts.push_back(th * kDeg);
        int k = n - 1;
        while (k >= 0 && ++idx[k] == st[k]) idx[k--] = 0;
        if (k < 0) break;
      }
    }
    if (starts.empty()) sf.fail("no start posture is left after the exclusion");
  }

  // targets, frame {A}: one target set, or a list of them
  std::vector<Eigen::Vector2d> targets;
  auto targetSet = [&](const Field& tf) {
    tf.allowOnly({"random", "grid"});
    if (tf.has("random") == tf.has("grid")) tf.fail("give exactly one of 'random' or 'grid'");
    if (tf.has("random")) {
      const Field rf = tf["random"];
      rf.allowOnly({"count", "seed", "region"});
      const long count = static_cast<long>(rf["count"].positive());
      const std::string region = rf.has("region") ? rf["region"].choice({"inside", "between", "outside", "any"}) : "inside";
      std::mt19937_64 rng(static_cast<uint64_t>(nonNegativeOr(rf, "seed", 2)));
      std::uniform_real_distribution<double> u(0, 1);
      const double R = std::max(spec.r_ex, 0.0), F = spec.reach;
      if (region == "inside" && !(R > 0)) rf["region"].fail("this robot has no accessible disc (R_ex <= 0)");
      for (long i = 0; i < count; ++i) {
        const double a = 2 * M_PI * u(rng), v = u(rng);
        double r;
        if (region == "inside") r = R * std::sqrt(v);
        else if (region == "between") r = std::sqrt(R * R + v * (F * F - R * R));
        else if (region == "outside") r = std::sqrt(F * F + v * (1.44 * F * F - F * F));
        else r = 1.2 * F * std::sqrt(v);
        targets.emplace_back(r * std::cos(a), r * std::sin(a));
      }
    } else {
      const Field gf = tf["grid"];
      gf.allowOnly({"x", "y"});
      const Eigen::VectorXd gx = gf["x"].vector(3), gy = gf["y"].vector(3);
      for (const auto* g : {&gx, &gy})
        if ((*g)(2) < 1 || (*g)(2) != std::floor((*g)(2)) || (*g)(0) > (*g)(1))
          gf.fail("x and y are [min, max, count] with min <= max and a whole count >= 1");
      const int nx = static_cast<int>(gx(2)), ny = static_cast<int>(gy(2));
      for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j)
          targets.emplace_back(nx == 1 ? gx(0) : gx(0) + i * (gx(1) - gx(0)) / (nx - 1),
                               ny == 1 ? gy(0) : gy(0) + j * (gy(1) - gy(0)) / (ny - 1));
    }
  };
  {
    const Field tf = top["targets"];
    if (tf.node().IsSequence()) {
      if (tf.size() == 0) tf.fail("expected at least one target set");
      for (size_t i = 0; i < tf.size(); ++i) targetSet(tf.at(i));
    } else {
      targetSet(tf);
    }
  }

  long id = 0;
  for (const auto& s : starts)
    for (const auto& t : targets)
      for (int l = 0; l < static_cast<int>(spec.laws.size()); ++l) {
        SweepCase c;
        c.id = id++;
        c.theta0 = s;
        c.target_A = t;
        c.law = l;
        c.region = classifyTarget(spec, t);
        sp.cases.push_back(std::move(c));
      }
  return sp;
}

SweepPlan loadSweep(const std::string& path) { return loadSweepString(readTextFile(path, "sweep"), path); }

std::vector<size_t> shardIndices(size_t total, int k, int n) {
  std::vector<size_t> v;
  for (size_t i = static_cast<size_t>(k - 1); i < total; i += static_cast<size_t>(n)) v.push_back(i);
  return v;
}

std::string sweepCsvHeader(const SweepPlan& plan) {
  std::string h = "case,law";
  for (int k = 0; k < plan.spec.model.nj(); ++k) h += ",start_" + plan.spec.model.jointName(k) + "_deg";
  h += ",target_A_x_m,target_A_y_m,region,outcome,final_error_m,time_to_tol_s,max_attitude_deg,min_sigma_m,steps,rhs_evals";
  for (int k = 0; k < plan.spec.model.nj(); ++k) h += ",final_" + plan.spec.model.jointName(k) + "_deg";
  return h;
}

std::string sweepCsvRow(const SweepPlan& plan, const SweepCase& c, const CaseResult& r) {
  std::string s = std::to_string(c.id) + "," + plan.spec.laws[static_cast<size_t>(c.law)].kind;
  for (int k = 0; k < c.theta0.size(); ++k) s += "," + num(c.theta0(k) / kDeg);
  s += "," + num(c.target_A(0)) + "," + num(c.target_A(1)) + "," + regionName(c.region) + "," + outcomeName(r.outcome);
  s += "," + num(r.final_error) + "," + (r.time_to_tol < 0 ? std::string("") : num(r.time_to_tol)) + "," +
       num(r.max_attitude_deg) + "," + num(r.min_sigma) + "," + std::to_string(r.steps) + "," + std::to_string(r.rhs_evals);
  for (int k = 0; k < c.theta0.size(); ++k)
    s += "," + (r.theta_final.size() == c.theta0.size() ? num(r.theta_final(k) / kDeg) : std::string(""));
  return s;
}

SweepRecord sweepRecord(const SweepPlan& plan, const SweepCase& c, const CaseResult& r) {
  // through the CSV text, so that a run and merged shards summarize identically
  SweepRecord rec;
  rec.id = c.id;
  rec.law = plan.spec.laws[static_cast<size_t>(c.law)].kind;
  rec.region = c.region;
  rec.outcome = r.outcome;
  rec.time_to_tol = r.time_to_tol < 0 ? -1 : std::stod(num(r.time_to_tol));
  rec.max_attitude_deg = std::stod(num(r.max_attitude_deg));
  return rec;
}

namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> v;
  std::string cur;
  for (char ch : line) {
    if (ch == ',') {
      v.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  v.push_back(cur);
  return v;
}

}  // namespace

SweepCsv readSweepCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw PlanError(path + ": cannot open sweep CSV (does it exist?)");
  SweepCsv out;
  if (!std::getline(in, out.header) || out.header.rfind("case,law,", 0) != 0)
    throw PlanError(path + ":1: not an rnsim sweep CSV (header must start with 'case,law,')");
  const std::vector<std::string> h = splitCsv(out.header);
  auto col = [&](const std::string& name) {
    for (size_t i = 0; i < h.size(); ++i)
      if (h[i] == name) return i;
    throw PlanError(path + ":1: sweep CSV has no column '" + name + "'");
  };
  const size_t c_region = col("region"), c_outcome = col("outcome"), c_time = col("time_to_tol_s"),
               c_att = col("max_attitude_deg");
  std::string line;
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    const std::vector<std::string> f = splitCsv(line);
    auto bad = [&](const std::string& what) { throw PlanError(path + ":" + std::to_string(lineno) + ": " + what); };
    if (f.size() != h.size()) bad("expected " + std::to_string(h.size()) + " fields, got " + std::to_string(f.size()));
    SweepRecord r;
    try {
      r.id = std::stol(f[0]);
      r.time_to_tol = f[c_time].empty() ? -1 : std::stod(f[c_time]);
      r.max_attitude_deg = std::stod(f[c_att]);
    } catch (const std::exception&) {
      bad("malformed number");
    }
    r.law = f[1];
    const std::string& reg = f[c_region];
    r.region = reg == "inside" ? Region::Inside : reg == "between" ? Region::Between : Region::OutsideReach;
    if (reg != "inside" && reg != "between" && reg != "outside") bad("unknown region '" + reg + "'");
    const std::string& oc = f[c_outcome];
    r.outcome = oc == "reached" ? Outcome::Reached : oc == "stalled" ? Outcome::Stalled : oc == "timeout" ? Outcome::TimedOut : Outcome::Failed;
    if (oc != "reached" && oc != "stalled" && oc != "timeout" && oc != "failed") bad("unknown outcome '" + oc + "'");
    out.lines.push_back(line);
    out.records.push_back(r);
  }
  return out;
}

SweepCsv mergeSweepCsvs(const std::vector<std::string>& paths, long expect_total) {
  if (paths.empty()) throw PlanError("sweep-merge: no shard files given");
  SweepCsv all;
  std::map<long, size_t> where;
  std::vector<std::pair<long, size_t>> order;
  for (const std::string& p : paths) {
    SweepCsv s = readSweepCsv(p);
    if (all.header.empty()) all.header = s.header;
    if (s.header != all.header) throw PlanError(p + ":1: header differs from " + paths.front() + " (another sweep?)");
    for (size_t i = 0; i < s.lines.size(); ++i) {
      const long id = s.records[i].id;
      if (where.count(id)) throw PlanError(p + ": case " + std::to_string(id) + " appears in more than one shard");
      where[id] = all.lines.size();
      all.lines.push_back(s.lines[i]);
      all.records.push_back(s.records[i]);
    }
  }
  std::vector<size_t> idx(all.lines.size());
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return all.records[a].id < all.records[b].id; });
  SweepCsv sorted;
  sorted.header = all.header;
  for (size_t i : idx) {
    sorted.lines.push_back(all.lines[i]);
    sorted.records.push_back(all.records[i]);
  }
  if (expect_total > 0) {
    if (static_cast<long>(sorted.records.size()) != expect_total)
      throw PlanError("sweep-merge: " + std::to_string(sorted.records.size()) + " cases in the shards, the sweep has " +
                      std::to_string(expect_total) + " (a shard is missing?)");
  }
  for (size_t i = 0; i < sorted.records.size(); ++i)
    if (expect_total > 0 && sorted.records[i].id != static_cast<long>(i))
      throw PlanError("sweep-merge: case " + std::to_string(i) + " is missing");
  return sorted;
}

}  // namespace rnsim
