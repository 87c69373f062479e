// The Python module mrms (its compiled part, mrms._core): the metrics core and the Table I
// replay over NumPy arrays. Every function calls the library functions the command-line
// tools call (posture_metrics, reflected_mass, mrm_gradient, run_table1, ...): no second
// implementation, the same numbers as `mrm --json` and `collide`.
//
// Errors: InputError -> ValueError (same message), a file that cannot be read -> OSError
// (FileNotFoundError, IsADirectoryError, ...), OutputError -> OSError, MuJoCo's errors ->
// mrms.MujocoError (mujoco_errors.h); C++'s std::invalid_argument / std::domain_error ->
// ValueError (pybind11's own mapping). Nothing reaches MRMS_CHECK: every argument is
// checked here or by the library's own input checks first.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "sim/collide/experiment_config.h"
#include "sim/studies/unknowns.h"
#include "sim/collide/table1.h"
#include "sim/motion/motion_planner.h"
#include "sim/motion/motion_report.h"
#include "sim/python/batch_metrics.h"
#include "sim/python/mujoco_errors.h"
#include "src/common/data_path.h"
#include "src/common/errors.h"
#include "src/common/parallel_for.h"
#include "src/common/text_file.h"
#include "src/metrics/iso15066.h"
#include "src/metrics/reflected_mass.h"
#include "src/robot/mjcf_robot.h"
#include "src/robot/mrm_gradient.h"
#include "src/robot/posture_metrics.h"
#include "src/robot/self_motion.h"

namespace py = pybind11;

namespace mrms::python {
namespace {

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// A file the module cannot read: raised as OSError(errno, message, path), which Python
// turns into the matching subclass (FileNotFoundError, IsADirectoryError, PermissionError).
struct FileError {
  int errnum;
  std::string message, path;
};

// Threads of metrics_batch beyond which a request is a typo (no machine this runs on has
// that many cores; each thread allocates an mjData).
constexpr int kMaxThreads = 1024;

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// str or os.PathLike -> the path as text
std::string fspath(const py::object& path) {
  const std::string p =
      py::module_::import("os").attr("fsdecode")(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
  // the C file functions would stop at the NUL and open another file: refused as open() does
  if (p.find('\0') != std::string::npos) throw py::value_error("embedded null byte in path '" + std::string(p.c_str()) + "...'");
  return p;
}

void check_readable_file(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) throw FileError{ENOENT, what + " '" + path + "' does not exist", path};
  if (fs::is_directory(st)) throw FileError{EISDIR, what + " '" + path + "' is a directory, expected a file", path};
  if (::access(path.c_str(), R_OK) != 0) throw FileError{errno, what + " '" + path + "' cannot be read", path};
}

// The library's messages name the tools' flag; Python callers pass the keyword instead.
std::string python_spelling(std::string message) {
  static const std::pair<const char*, const char*> kSpellings[] = {
      {"--allow-outside-limits", "allow_outside_limits=True"},
      {"(--lock JOINT=VALUE,...; Python lock={...})", "(lock={JOINT: VALUE, ...})"},
      {"hand = false (--no-hand)", "hand=False"},
      {"(--drop-subtree BODY)", "(drop_subtree=[BODY])"},
      {"(--flange LINK)", "(flange=LINK)"},
      {"--tcp-offset x,y,z", "tcp_offset=(x, y, z)"},
      {"(--lock)", "(lock=)"},
  };
  for (const auto& [flag, keyword] : kSpellings)
    for (auto at = message.find(flag); at != std::string::npos; at = message.find(flag, at + std::strlen(keyword)))
      message.replace(at, std::strlen(flag), keyword);
  return message;
}

// MuJoCo's warnings of this thread as Python RuntimeWarnings (after the call, GIL held).
void reissue_warnings(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) {
    if (PyErr_WarnEx(PyExc_RuntimeWarning, ("mujoco warning: " + w).c_str(), 2) < 0) throw py::error_already_set();
  }
}

// The Python-side robot: the model, resolved points, and the workspace of single calls
// (used with the GIL held, so one is enough; metrics_batch makes its own per thread).
class PyRobot {
 public:
  explicit PyRobot(const RobotOptions& options)
      : robot_(std::make_unique<Robot>(options)), kin_(std::make_unique<RobotKinematics>(*robot_)) {}

  const Robot& robot() const { return *robot_; }

  // Resolved points by their spec; bounded so that many distinct specs cannot grow memory.
  const PointOfInterest& point(const std::string& spec) {
    if (auto it = points_.find(spec); it != points_.end()) return it->second;
    constexpr std::size_t kMaxCachedPoints = 64;
    if (points_.size() >= kMaxCachedPoints) points_.clear();
    try {
      return points_.emplace(spec, robot_->point(spec)).first->second;
    } catch (const InputError& e) {
      throw InputError(python_spelling(e.what()));
    }
  }

  // q as a posture of this robot: 1-D, dof finite values, inside the limits unless allowed.
  Eigen::VectorXd posture(const DoubleArray& a, bool allow_outside_limits) const {
    if (a.ndim() != 1) {
      throw InputError("q: expected a 1-D array of " + std::to_string(robot_->dof()) +
                       " joint values [rad or m], got an array of shape " + shape_text(a));
    }
    Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(a.data(), a.shape(0));
    try {
      robot_->check_posture(q, allow_outside_limits);
    } catch (const InputError& e) {
      throw InputError(python_spelling(e.what()));
    }
    return q;
  }

  // Runs f on the single-call workspace; after a MuJoCo error the workspace (whose mjData
  // may be left mid-computation) is replaced before the error is raised.
  template <class F>
  auto with_workspace(F&& f) {
    try {
      auto result = f(*kin_);
      reissue_warnings(take_mujoco_warnings());
      return result;
    } catch (const MujocoError&) {
      take_mujoco_warnings();
      kin_ = std::make_unique<RobotKinematics>(*robot_);
      throw;
    }
  }

 private:
  std::unique_ptr<Robot> robot_;
  std::unique_ptr<RobotKinematics> kin_;
  std::map<std::string, PointOfInterest> points_;
};

// The result of Robot.metrics: PostureMetrics, its arrays converted on access.
struct PyMetrics {
  PostureMetrics pm;
  std::string point;
};

// The result of Robot.metrics_batch: one array per metric, first axis the posture.
struct PyMetricsBatch {
  py::array_t<double> mrm_kg, principal_masses_kg, principal_axes, gim, manipulability, coupled_manipulability,
      position_m;
  py::array_t<std::int8_t> status;
  std::string point;
};

PyMetricsBatch metrics_batch(PyRobot& self, const DoubleArray& Q, const std::string& point, int threads,
                             bool allow_outside_limits, bool release_gil) {
  const Robot& robot = self.robot();
  const int n = robot.dof();
  if (Q.ndim() != 2 || Q.shape(1) != n) {
    throw InputError("Q: expected an array of shape (N, " + std::to_string(n) + ") (one posture per row, rad or m), got " +
                     shape_text(Q));
  }
  if (threads < 0 || threads > kMaxThreads) {
    throw InputError("threads: expected 0 (all cores) or a count in [1, " + std::to_string(kMaxThreads) + "], got " +
                     std::to_string(threads));
  }
  if (threads == 0) threads = hardware_threads();
  // a copy: another Python thread may change the robot's point cache while this one runs
  const PointOfInterest poi = self.point(point);
  const auto rows = static_cast<std::size_t>(Q.shape(0));
  const auto N = static_cast<py::ssize_t>(rows);
  PyMetricsBatch b;
  b.point = point;
  b.mrm_kg = py::array_t<double>(N);
  b.principal_masses_kg = py::array_t<double>({N, py::ssize_t{3}});
  b.principal_axes = py::array_t<double>({N, py::ssize_t{3}, py::ssize_t{3}});
  b.gim = py::array_t<double>(N);
  b.manipulability = py::array_t<double>(N);
  b.coupled_manipulability = py::array_t<double>(N);
  b.position_m = py::array_t<double>({N, py::ssize_t{3}});
  b.status = py::array_t<std::int8_t>(N);
  const BatchOutput out{b.mrm_kg.mutable_data(),         b.principal_masses_kg.mutable_data(),
                        b.principal_axes.mutable_data(), b.gim.mutable_data(),
                        b.manipulability.mutable_data(), b.coupled_manipulability.mutable_data(),
                        b.position_m.mutable_data(),     b.status.mutable_data()};
  const double* data = Q.data();
  auto run = [&] {
    // every row is checked before any is evaluated (a bad row 10^6 must not cost the rest)
    Eigen::VectorXd q(n);
    for (std::size_t k = 0; k < rows; ++k) {
      q = Eigen::Map<const Eigen::VectorXd>(data + k * static_cast<std::size_t>(n), n);
      try {
        robot.check_posture(q, allow_outside_limits);
      } catch (const InputError& e) {
        throw InputError("Q row " + std::to_string(k) + ": " + python_spelling(e.what()));
      }
    }
    return mrms::python::metrics_batch(robot, poi, data, rows, threads, out);
  };
  std::vector<std::string> warnings;
  if (release_gil) {
    py::gil_scoped_release release;
    warnings = run();
  } else {
    warnings = run();
  }
  reissue_warnings(warnings);
  return b;
}

const BodyRegion& region_of(const py::object& region) {
  if (py::isinstance<py::str>(region)) return iso15066_body_region(region.cast<std::string>());
  if (!py::isinstance<BodyRegion>(region)) throw py::type_error("region: expected a key such as 'chest' or an iso15066.BodyRegion");
  return region.cast<const BodyRegion&>();
}

py::object parse_json(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

std::string experiment_path(const py::object& experiment) {
  const std::string path = experiment.is_none() ? mrms::default_experiment_path() : fspath(experiment);
  check_readable_file(path, "experiment file");
  return path;
}

// Everything the replay computes, gathered without the GIL.
struct ReplayOutput {
  std::vector<collide::RowSpec> rows;
  std::vector<collide::ReplayResult> runs;
  std::string table_json;
  std::vector<std::string> summaries;
  std::vector<std::string> mujoco_warnings;
};

py::dict replay(const py::object& experiment, const std::string& scenario) {
  const std::string path = experiment_path(experiment);
  ReplayOutput o;
  {
    py::gil_scoped_release release;
    try {
      // what `collide --scenario S --experiment FILE` runs (collide_main.cc: run_compare)
      const collide::ExperimentConfig cfg = studies::load_experiment(path);
      const Robot robot(cfg.robot);
      o.rows = collide::scenario_rows(cfg, scenario);
      const collide::Table1 t = collide::run_table1(cfg, robot, o.rows, collide::RunOptions{}, &o.runs);
      o.table_json = collide::table1_json(t, cfg);
      for (std::size_t i = 0; i < o.runs.size(); ++i)
        o.summaries.push_back(collide::run_summary_json(o.runs[i], o.rows[i].name()));
    } catch (...) {
      take_mujoco_warnings();
      throw;
    }
    o.mujoco_warnings = take_mujoco_warnings();
  }
  reissue_warnings(o.mujoco_warnings);
  py::dict result;
  const py::object table = parse_json(o.table_json);
  result["table"] = table;
  result["rows"] = table["rows"];
  result["ratios"] = table["ratios_qmax_over_qmin"];
  py::list runs;
  for (std::size_t i = 0; i < o.runs.size(); ++i) {
    const collide::ReplayResult& r = o.runs[i];
    const auto n = static_cast<py::ssize_t>(r.series.size());
    // the columns of collide's run_*_series.csv, by their header names, at full precision
    const std::vector<std::pair<const char*, double collide::SeriesPoint::*>> columns = {
        {"time_s", &collide::SeriesPoint::t_s},
        {"penetration_m", &collide::SeriesPoint::delta_m},
        {"penetration_rate_mps", &collide::SeriesPoint::delta_dot_mps},
        {"cover_force_N", &collide::SeriesPoint::cover_force_N},
        {"sensor_force_N", &collide::SeriesPoint::sensor_force_N},
        {"sensor_filtered_N", &collide::SeriesPoint::sensor_filtered_N},
        {"striking_point_speed_mps", &collide::SeriesPoint::v_point_mps},
        {"plate_speed_mps", &collide::SeriesPoint::v_plate_mps},
        {"commanded_speed_mps", &collide::SeriesPoint::ref_v_mps}};
    py::dict series;
    for (const auto& [name, member] : columns) {
      py::array_t<double> a(n);
      double* p = a.mutable_data();
      for (py::ssize_t k = 0; k < n; ++k) p[k] = r.series[static_cast<std::size_t>(k)].*member;
      series[name] = a;
    }
    const auto m = static_cast<py::ssize_t>(r.samples_300hz.size());
    py::array_t<double> t300(m), f300(m);
    for (py::ssize_t k = 0; k < m; ++k) {
      t300.mutable_data()[k] = r.samples_300hz[static_cast<std::size_t>(k)].t_s;
      f300.mutable_data()[k] = r.samples_300hz[static_cast<std::size_t>(k)].force_N;
    }
    py::dict sensor;
    sensor["time_s"] = t300;
    sensor["sensor_force_300hz_N"] = f300;
    py::dict run;
    run["row"] = o.rows[i].name();
    run["summary"] = parse_json(o.summaries[i]);
    run["series"] = series;
    run["sensor_300hz"] = sensor;
    run["warnings"] = r.warnings;
    runs.append(run);
    for (const auto& w : r.warnings) {
      const std::string text = "collide: " + o.rows[i].name() + ": " + w;
      if (PyErr_WarnEx(PyExc_UserWarning, text.c_str(), 2) < 0) throw py::error_already_set();
    }
  }
  result["runs"] = runs;
  return result;
}

// A motion task planned by the three strategies: what `motion plan --task FILE` computes
// (motion_planner.h), nothing written; the per-sample tracks as arrays.
py::dict plan_motion(const py::object& task, const py::object& strategies, const py::object& region,
                     const py::object& mass, PyRobot* robot) {
  const std::string path = fspath(task);
  check_readable_file(path, "task file");
  motion::PlanOptions po;
  if (!strategies.is_none()) {
    po.strategies.clear();
    for (const py::handle h : strategies) {
      const std::string key = h.cast<std::string>();
      bool found = false;
      for (const motion::Strategy s : motion::kAllStrategies)
        if (key == motion::to_string(s)) po.strategies.push_back(s), found = true;
      if (!found) throw InputError("strategies: unknown strategy '" + key + "'; expected baseline, local, database");
    }
  }
  if (!region.is_none()) po.regions = region.cast<std::string>();
  if (!mass.is_none()) po.mass = motion::parse_mass_mode(mass.cast<std::string>(), "mass");
  std::unique_ptr<Robot> own;
  std::optional<motion::MotionPlan> plan;
  std::vector<std::string> warnings;
  {
    py::gil_scoped_release release;
    try {
      if (!robot) own = std::make_unique<Robot>(RobotOptions{});
      const motion::MotionTask t = motion::load_motion_task(path);
      plan.emplace(motion::plan_motion(robot ? robot->robot() : *own, t, po));
    } catch (...) {
      take_mujoco_warnings();
      throw;
    }
    warnings = take_mujoco_warnings();
  }
  reissue_warnings(warnings);
  const Robot& rb = robot ? robot->robot() : *own;
  const auto row_major = [](const Eigen::MatrixXd& m) {  // (samples, rows) from rows x samples
    py::array_t<double> a({m.cols(), m.rows()});
    double* p = a.mutable_data();
    for (Eigen::Index k = 0; k < m.cols(); ++k)
      for (Eigen::Index j = 0; j < m.rows(); ++j) p[k * m.rows() + j] = m(j, k);
    return a;
  };
  const auto vec = [](const std::vector<double>& v) {
    py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
  };
  py::dict out;
  out["task"] = plan->task.name;
  out["path_length_m"] = plan->path.length_m();
  out["points"] = plan->point_labels;
  std::vector<std::string> regions;
  for (const BodyRegion* r : plan->limits.regions) regions.emplace_back(r->key);
  out["regions"] = regions;
  out["mass"] = std::string(motion::to_string(plan->limits.mass));
  out["human_speed_mps"] = plan->limits.human_speed_mps;
  py::dict strategies_out;
  for (const motion::StrategyPlan& sp : plan->strategies) {
    py::dict d;
    d["ok"] = sp.ok();
    d["message"] = sp.failure();
    d["notes"] = sp.resolved.notes;
    if (sp.ok()) {
      const motion::TimedMotion& tm = sp.timed;
      d["cycle_time_s"] = tm.cycle_time_s();
      d["reduction_vs_baseline"] = motion::cycle_time_reduction(*plan, sp);
      d["mean_mrm_kg"] = sp.mean_mrm_kg;
      d["max_mrm_kg"] = sp.max_mrm_kg;
      d["mean_mass_kg"] = sp.mean_mass_kg;
      d["worst_margin_mps"] = sp.worst.margin_mps;
      d["t_s"] = vec(tm.t_s);
      d["s_m"] = vec(tm.s_m);
      d["sdot_mps"] = vec(tm.sd);
      d["q_rad"] = row_major(tm.q);
      d["qd_rad_s"] = row_major(tm.qd);
      d["qdd_rad_s2"] = row_major(tm.qdd);
      const auto per_point = [&](std::vector<double> motion::PointTrack::*member) {
        Eigen::MatrixXd m(static_cast<Eigen::Index>(tm.t_s.size()), static_cast<Eigen::Index>(tm.points.size()));
        for (size_t p = 0; p < tm.points.size(); ++p)
          for (size_t k = 0; k < tm.t_s.size(); ++k) m(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(p)) = (tm.points[p].*member)[k];
        return row_major(m.transpose());  // (samples, points)
      };
      d["speed_mps"] = per_point(&motion::PointTrack::speed_mps);
      d["limit_mps"] = per_point(&motion::PointTrack::limit_mps);
      d["mass_kg"] = per_point(&motion::PointTrack::mass_kg);
      d["m_u_kg"] = per_point(&motion::PointTrack::m_u_kg);
      d["mrm_kg"] = per_point(&motion::PointTrack::mrm_kg);
      std::vector<std::string> binding;
      for (const motion::SampleBinding& b : tm.binding) binding.push_back(motion::binding_label(b, plan->limits, rb, plan->point_labels));
      d["binding"] = binding;
    }
    strategies_out[motion::to_string(sp.strategy)] = d;
  }
  out["strategies"] = strategies_out;
  return out;
}

// The self-motion of posture q (Panda kinematics): what `cube enumerate` lists.
py::dict self_motion(PyRobot& self, const DoubleArray& q_in, int q7_samples) {
  const Robot& robot = self.robot();
  const Eigen::VectorXd q = self.posture(q_in, false);
  SelfMotionOptions options;
  options.q7_samples = q7_samples;
  const PandaSelfMotion sm(robot, options);  // InputError for another robot or a bad count
  const EndEffectorPose pose = self.with_workspace([&](RobotKinematics& kin) { return end_effector_pose(kin, q); });
  const std::vector<SelfMotionInterval> intervals = sm.intervals(pose);
  const std::vector<SelfMotionConfiguration> samples = sm.sample_intervals(pose);
  // the branch q lies on: the IK solution at q's own q7 that is q (round-off of the
  // closed-form IK, ~1e-12 rad, far below the 1e-9 rad at which roots are merged)
  int branch_of_q = -1;
  for (const SelfMotionConfiguration& c : sm.solve_at_q7(pose, q[6])) {
    if ((c.q - q).cwiseAbs().maxCoeff() < 1e-9) branch_of_q = c.branch;
  }
  const auto N = static_cast<py::ssize_t>(samples.size());
  py::array_t<double> Q({N, py::ssize_t{7}});
  py::array_t<int> branch(N), q7_index(N);
  for (py::ssize_t k = 0; k < N; ++k) {
    const SelfMotionConfiguration& c = samples[static_cast<std::size_t>(k)];
    for (int j = 0; j < 7; ++j) Q.mutable_data()[7 * k + j] = c.q[j];
    branch.mutable_data()[k] = c.branch;
    q7_index.mutable_data()[k] = c.q7_index;
  }
  py::list ivs;
  for (const SelfMotionInterval& iv : intervals) {
    py::dict d;
    d["branch"] = iv.branch;
    d["q7_lo_rad"] = iv.q7_lo_rad;
    d["q7_hi_rad"] = iv.q7_hi_rad;
    d["lo_end"] = to_string(iv.lo_end);
    d["hi_end"] = to_string(iv.hi_end);
    ivs.append(d);
  }
  py::dict r;
  r["q"] = Q;
  r["branch"] = branch;
  r["q7_index"] = q7_index;
  r["intervals"] = ivs;
  r["branch_of_q"] = branch_of_q;
  return r;
}

void register_errors(py::module_& m) {
  py::register_exception<MujocoError>(m, "MujocoError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const FileError& e) {
      const py::object path = py::reinterpret_steal<py::object>(PyUnicode_DecodeFSDefault(e.path.c_str()));
      const py::object error = py::handle(PyExc_OSError)(e.errnum, e.message, path);
      PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(error.ptr())), error.ptr());
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const OutputError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
}

void bind_metrics(py::module_& m) {
  py::class_<PyMetrics>(m, "Metrics",
                        "Reflected-mass metrics of one posture at one point (what `mrm --json` prints).\n\n"
                        "Frames: every vector is in the robot's base frame W. Where the posture is\n"
                        "singular (status 'singular') the unbounded values are +inf.")
      .def_property_readonly(
          "mrm_kg", [](const PyMetrics& r) { return r.pm.mrm_kg; }, "Mean reflected mass [kg] (+inf where singular).")
      .def_property_readonly(
          "principal_masses_kg", [](const PyMetrics& r) -> Eigen::Vector3d { return r.pm.principal.masses_kg; },
          "Principal masses m1 <= m2 <= m3 [kg], shape (3,) (eigenvalues of Lambda_v).")
      .def_property_readonly(
          "principal_axes", [](const PyMetrics& r) -> Eigen::Matrix3d { return r.pm.principal.axes; },
          "Principal axes, shape (3, 3): column i (principal_axes[:, i]) is the unit axis of\n"
          "principal_masses_kg[i], base frame.")
      .def_property_readonly(
          "gim", [](const PyMetrics& r) { return r.pm.gim_kg32; },
          "Generalized impact measure sqrt(det Lambda_v), eq. (6) [kg^1.5] (+inf where singular).")
      .def_property_readonly(
          "manipulability", [](const PyMetrics& r) { return r.pm.manipulability; },
          "Yoshikawa manipulability sqrt(det(J J^T)), eq. (14), of the 6 x n point Jacobian [m^3 / rad^3 mixed units].")
      .def_property_readonly(
          "coupled_manipulability", [](const PyMetrics& r) { return r.pm.coupled_manipulability; },
          "The paper's variant sqrt(det(J_v J_v^T - J_v J_w^T)), eq. (15), as a signed root.")
      .def_property_readonly(
          "status", [](const PyMetrics& r) { return std::string(to_string(r.pm.status)); },
          "'ok', 'near_singular' (principal-mass ratio above 1e6) or 'singular' (above 1e12).")
      .def_property_readonly(
          "mass_ratio", [](const PyMetrics& r) { return r.pm.principal.mass_ratio; },
          "Principal-mass ratio m3 / m1 (+inf where singular).")
      .def_property_readonly(
          "position_m", [](const PyMetrics& r) -> Eigen::Vector3d { return r.pm.p_W; },
          "The point's position in the base frame [m], shape (3,).")
      .def_property_readonly(
          "lambda_v_inv", [](const PyMetrics& r) -> Eigen::Matrix3d { return r.pm.Lambda_v_inv; },
          "Inverse translational operational-space inertia J_v M^-1 J_v^T [1/kg], shape (3, 3).")
      .def_readonly("point", &PyMetrics::point, "The point of interest as given (e.g. 'tcp').")
      .def("__repr__", [](const PyMetrics& r) {
        std::ostringstream s;
        s.precision(6);
        s << "mrms.Metrics(point='" << r.point << "', mrm_kg=" << r.pm.mrm_kg << ", principal_masses_kg=["
          << r.pm.principal.masses_kg[0] << ", " << r.pm.principal.masses_kg[1] << ", " << r.pm.principal.masses_kg[2]
          << "], gim=" << r.pm.gim_kg32 << ", status='" << to_string(r.pm.status) << "')";
        return s.str();
      });

  py::class_<PyMetricsBatch>(m, "MetricsBatch",
                             "Metrics of N postures (Robot.metrics_batch): the attributes of Metrics as\n"
                             "arrays whose first axis is the posture; status as int8 codes, names in\n"
                             "mrms.STATUS_NAMES (0 'ok', 1 'near_singular', 2 'singular').")
      .def_readonly("mrm_kg", &PyMetricsBatch::mrm_kg, "Mean reflected mass [kg], shape (N,).")
      .def_readonly("principal_masses_kg", &PyMetricsBatch::principal_masses_kg, "Principal masses [kg], shape (N, 3), ascending.")
      .def_readonly("principal_axes", &PyMetricsBatch::principal_axes,
                    "Principal axes, shape (N, 3, 3): principal_axes[k, :, i] is the axis of mass i of posture k.")
      .def_readonly("gim", &PyMetricsBatch::gim, "Generalized impact measure [kg^1.5], shape (N,).")
      .def_readonly("manipulability", &PyMetricsBatch::manipulability, "Manipulability, eq. (14), shape (N,).")
      .def_readonly("coupled_manipulability", &PyMetricsBatch::coupled_manipulability, "Eq. (15) signed root, shape (N,).")
      .def_readonly("position_m", &PyMetricsBatch::position_m, "The point in the base frame [m], shape (N, 3).")
      .def_readonly("status", &PyMetricsBatch::status, "Status codes, int8, shape (N,): index into mrms.STATUS_NAMES.")
      .def_readonly("point", &PyMetricsBatch::point, "The point of interest as given.")
      .def("__len__", [](const PyMetricsBatch& b) { return b.mrm_kg.shape(0); });
  m.attr("STATUS_NAMES") = py::make_tuple(to_string(MetricsStatus::kOk), to_string(MetricsStatus::kNearSingular),
                                          to_string(MetricsStatus::kSingular));
}

constexpr const char* kPointDoc =
    "point: 'tcp' (flange + the TCP offset), 'flange', a URDF link name, or 'LINK:x,y,z'\n"
    "    (offset in the link frame [m], each within +-10 m).\n";
constexpr const char* kAllowDoc = "allow_outside_limits: evaluate postures outside the joint limits (not beyond +-100).\n";

enum class RobotFormat { kUrdf, kMjcf };

// A robot from a file that must be of the given format: the C++ tools pick the route by the
// root element, Python names it, so a file of the other kind is refused with a pointer.
// The options both constructors share (Robot's own names; the tools' flags of the same meaning
// in sim/tools/tool_common.h)
struct PyRobotArgs {
  bool hand{true};
  double armature{0.0};
  std::optional<std::string> flange;
  std::optional<Eigen::Vector3d> tcp_offset;
  std::optional<std::map<std::string, double>> lock;
  std::optional<std::vector<std::string>> drop_subtree;
};

std::unique_ptr<PyRobot> make_robot(const std::string& path, RobotFormat format, const PyRobotArgs& a) {
  const bool want_mjcf = format == RobotFormat::kMjcf;
  check_readable_file(path, want_mjcf ? "MJCF file" : "URDF file");
  RobotOptions o;
  o.urdf_path = path;
  o.format = want_mjcf ? RobotFileFormat::kMjcf : RobotFileFormat::kUrdf;  // the file is read once, by Robot
  o.hand = a.hand;
  o.armature_kgm2 = a.armature;
  if (a.flange) o.flange_link = *a.flange;
  if (a.tcp_offset) o.tcp_offset_F = *a.tcp_offset;
  if (a.lock)
    for (const auto& [joint, value] : *a.lock) o.locked_joints.push_back({joint, value});
  if (a.drop_subtree) o.drop_subtrees = *a.drop_subtree;
  try {
    return std::make_unique<PyRobot>(o);
  } catch (const RobotFormatError& e) {
    throw InputError(std::string(e.what()) + (want_mjcf ? "; load a URDF with Robot.from_urdf" : "; load it with Robot.from_mjcf"));
  } catch (const InputError& e) {
    throw InputError(python_spelling(e.what()));
  }
}

constexpr const char* kRobotOptionsDoc =
    "hand: False drops the Franka Hand of the shipped Panda (the subtree of panda_hand); refused on\n"
    "    another robot: name the body in drop_subtree.\n"
    "drop_subtree: links (URDF) or bodies (MJCF) whose subtrees are removed, a list of names.\n"
    "lock: {joint: value} joints held rigid at a value [rad or m] (the model reduced as Pinocchio's\n"
    "    buildReducedModel does); q then gives the other joints, in order (joint_names).\n"
    "armature: rotor inertia ADDED to every joint's own [kg m^2], 0..1000 (default 0). A URDF's joints\n"
    "    have none; an MJCF file's keep their own (Menagerie: 0.1 on most): do not pass it again.\n"
    "    Robot.armature lists the effective value per joint.\n"
    "flange: flange link, body or site (frame F of the points 'flange' and 'tcp'); None: the shipped\n"
    "    Panda's panda_link8; another robot has none: name it for 'flange' and 'tcp'.\n"
    "tcp_offset: TCP in the flange frame (x, y, z) [m]; None: the shipped Panda's (0, 0, 0.1034);\n"
    "    another robot has none: give it for 'tcp' (or name a site or link as the point).\n\n";

void bind_robot(py::module_& m) {
  py::class_<PyRobot>(m, "Robot",
                      "A serial-arm robot (URDF or MJCF) in MuJoCo: the model the metrics are computed on.\n"
                      "Create it with Robot.from_urdf or Robot.from_mjcf. Single calls hold the GIL; metrics_batch releases it.")
      .def_static(
          "from_urdf",
          [](const py::object& path, bool hand, double armature, const std::optional<std::string>& flange,
             const std::optional<Eigen::Vector3d>& tcp_offset, const std::optional<std::map<std::string, double>>& lock,
             const std::optional<std::vector<std::string>>& drop_subtree) {
            const std::string p = path.is_none() ? default_panda_urdf_path() : fspath(path);
            return make_robot(p, RobotFormat::kUrdf, {hand, armature, flange, tcp_offset, lock, drop_subtree});
          },
          py::arg("path") = py::none(), py::arg("hand") = true, py::arg("armature") = 0.0,
          py::arg("flange") = py::none(), py::arg("tcp_offset") = py::none(), py::arg("lock") = py::none(),
          py::arg("drop_subtree") = py::none(),
          (std::string("Loads a robot from a URDF file (what `mrm --robot FILE.urdf` reads).\n\n"
                       "path: URDF file (str or path-like); None: the shipped Panda (models/panda/panda.urdf).\n") +
           kRobotOptionsDoc +
           "Raises OSError if the file cannot be read, ValueError for a bad model or option\n"
           "(an MJCF file, root <mujoco>, is refused: use Robot.from_mjcf).")
              .c_str())
      .def_static(
          "from_mjcf",
          [](const py::object& path, bool hand, double armature, const std::optional<std::string>& flange,
             const std::optional<Eigen::Vector3d>& tcp_offset, const std::optional<std::map<std::string, double>>& lock,
             const std::optional<std::vector<std::string>>& drop_subtree) {
            return make_robot(fspath(path), RobotFormat::kMjcf, {hand, armature, flange, tcp_offset, lock, drop_subtree});
          },
          py::arg("path"), py::arg("hand") = true, py::arg("armature") = 0.0, py::arg("flange") = py::none(),
          py::arg("tcp_offset") = py::none(), py::arg("lock") = py::none(), py::arg("drop_subtree") = py::none(),
          (std::string("Loads a robot from an MJCF file (what `mrm --robot FILE.xml` reads, e.g. a MuJoCo\n"
                       "Menagerie arm as published; `mrm --save-mjcf` writes the shipped Panda in this form).\n"
                       "The file is reduced to what MuJoCo 2.2.2 compiles for the metrics (what cannot change\n"
                       "them dropped and listed in one warning; what could and cannot be honoured refused,\n"
                       "naming line and attribute; no files are read) and compiled by MuJoCo; bodies and sites\n"
                       "are the links, its hinge and slide joints the joints. Effort limits are read from the\n"
                       "actuators on the joints and the joints' actuatorfrcrange.\n\n"
                       "path: MJCF file (str or path-like), root element <mujoco>.\n") +
           kRobotOptionsDoc +
           "Raises OSError if the file cannot be read, ValueError for a bad model or option\n"
           "(a file whose root is not <mujoco> is refused: use Robot.from_urdf).")
              .c_str())
      .def_property_readonly(
          "dof", [](const PyRobot& r) { return r.robot().dof(); }, "Number of joints (degrees of freedom).")
      .def_property_readonly(
          "joint_names",
          [](const PyRobot& r) {
            std::vector<std::string> names;
            for (const JointInfo& j : r.robot().joints()) names.push_back(j.name);
            return names;
          },
          "Joint names in the order of q.")
      .def_property_readonly(
          "joint_limits",
          [](const PyRobot& r) {
            const auto& joints = r.robot().joints();
            py::array_t<double> a({static_cast<py::ssize_t>(joints.size()), py::ssize_t{2}});
            for (std::size_t i = 0; i < joints.size(); ++i) {
              const double inf = std::numeric_limits<double>::infinity();
              a.mutable_data()[2 * i] = joints[i].limited ? joints[i].lower : -inf;
              a.mutable_data()[2 * i + 1] = joints[i].limited ? joints[i].upper : inf;
            }
            return a;
          },
          "Joint limits, shape (dof, 2): [lower, upper] per joint [rad or m]; +-inf for unlimited joints.")
      .def_property_readonly(
          "total_mass_kg", [](const PyRobot& r) { return r.robot().total_mass_kg(); }, "Mass of all kept links [kg].")
      .def_property_readonly(
          "file_kind", [](const PyRobot& r) { return std::string(r.robot().file_kind()); }, "'urdf' or 'mjcf'.")
      .def_property_readonly(
          "locked_joints",
          [](const PyRobot& r) {
            std::map<std::string, double> locked;
            for (const JointLock& l : r.robot().options().locked_joints) locked[l.joint] = l.value;
            return locked;
          },
          "The joints held rigid, {joint: value} [rad or m].")
      .def_property_readonly(
          "dropped_subtrees", [](const PyRobot& r) { return r.robot().dropped_subtrees(); },
          "The links or bodies whose subtrees were removed.")
      .def_property_readonly(
          "armature",
          [](const PyRobot& r) {
            const auto& joints = r.robot().joints();
            py::array_t<double> a(static_cast<py::ssize_t>(joints.size()));
            for (std::size_t i = 0; i < joints.size(); ++i) a.mutable_data()[i] = joints[i].armature_file + joints[i].armature_added;
            return a;
          },
          "Effective armature per joint, shape (dof,) [kg m^2, or kg on a slide]: the file's own plus the\n"
          "armature option's.")
      .def_property_readonly(
          "warnings", [](const PyRobot& r) { return r.robot().mjcf().warnings; },
          "What the loader dropped or noted (the one list of what was dropped, autolimits, couplings).")
      .def(
          "metrics",
          [](PyRobot& self, const DoubleArray& q_in, const std::string& point, bool allow) {
            const Eigen::VectorXd q = self.posture(q_in, allow);
            const PointOfInterest& poi = self.point(point);
            return self.with_workspace(
                [&](RobotKinematics& kin) { return PyMetrics{posture_metrics(kin, q, poi), point}; });
          },
          py::arg("q"), py::arg("point") = "tcp", py::arg("allow_outside_limits") = false,
          (std::string("Metrics of posture q at a point (what `mrm --q ... --point ... --json` prints).\n\n"
                       "q: joint values, shape (dof,) [rad, or m for prismatic joints].\n") +
           kPointDoc + kAllowDoc +
           "Returns a Metrics (mrm_kg [kg], principal_masses_kg [kg], principal_axes, gim [kg^1.5],\n"
           "manipulability, status). Raises ValueError for a bad q or point.")
              .c_str())
      .def(
          "reflected_mass",
          [](PyRobot& self, const DoubleArray& q_in, const DoubleArray& direction, const std::string& point,
             bool allow) {
            const Eigen::VectorXd q = self.posture(q_in, allow);
            if (direction.ndim() != 1 || direction.shape(0) != 3)
              throw InputError("direction: expected 3 components (x, y, z) in the base frame, got an array of shape " +
                               shape_text(direction));
            const Eigen::Vector3d u(direction.data()[0], direction.data()[1], direction.data()[2]);
            const PointOfInterest& poi = self.point(point);
            return self.with_workspace([&](RobotKinematics& kin) {
              return reflected_mass(posture_metrics(kin, q, poi).Lambda_v_inv, u);
            });
          },
          py::arg("q"), py::arg("direction"), py::arg("point") = "tcp", py::arg("allow_outside_limits") = false,
          (std::string("Reflected mass m_u = 1 / (u^T Lambda_v^-1 u) along a direction [kg], eq. (5)\n"
                       "(`mrm --direction ... --json`: reflected_mass_kg); +inf along a singular direction.\n\n"
                       "q: joint values, shape (dof,) [rad or m].\n"
                       "direction: (x, y, z) in the base frame, any finite non-zero length (normalised).\n") +
           kPointDoc + kAllowDoc)
              .c_str())
      .def(
          "mrm_gradient",
          [](PyRobot& self, const DoubleArray& q_in, const std::string& point, bool allow) -> py::object {
            const Eigen::VectorXd q = self.posture(q_in, allow);
            const PointOfInterest& poi = self.point(point);
            const MrmGradient g = self.with_workspace([&](RobotKinematics& kin) { return mrm_gradient(kin, q, poi); });
            if (g.dmrm_dq.size() == 0) return py::none();
            return py::cast(Eigen::VectorXd(g.dmrm_dq));
          },
          py::arg("q"), py::arg("point") = "tcp", py::arg("allow_outside_limits") = false,
          (std::string("Analytic gradient dMRM/dq, shape (dof,) [kg/rad, or kg/m for prismatic joints];\n"
                       "None at a singular posture (the MRM is unbounded there).\n\n"
                       "q: joint values, shape (dof,) [rad or m].\n") +
           kPointDoc + kAllowDoc)
              .c_str())
      .def(
          "metrics_batch",
          [](PyRobot& self, const DoubleArray& Q, const std::string& point, int threads, bool allow) {
            return metrics_batch(self, Q, point, threads, allow, true);
          },
          py::arg("Q"), py::arg("point") = "tcp", py::arg("threads") = 0, py::arg("allow_outside_limits") = false,
          (std::string("Metrics of N postures at once, without the GIL, on several threads.\n\n"
                       "Q: postures, shape (N, dof) [rad or m]; every row is checked before any is evaluated\n"
                       "    (ValueError naming the row).\n") +
           kPointDoc +
           "threads: 0 (default) uses every core; rows are split into contiguous blocks.\n" + kAllowDoc +
           "Returns a MetricsBatch of arrays (mrm_kg (N,) [kg], principal_masses_kg (N, 3) [kg],\n"
           "principal_axes (N, 3, 3), gim (N,) [kg^1.5], manipulability (N,), status (N,) int8).\n"
           "Each row is evaluated alone: the same bits as Robot.metrics, whatever the thread count.")
              .c_str())
      .def("self_motion", &self_motion, py::arg("q"), py::arg("q7_samples") = 72,
           "The self-motion manifold through posture q (Panda kinematics only): every posture inside\n"
           "the joint limits with q's TCP position and flange orientation (`cube enumerate`).\n\n"
           "q: a posture of the Panda, shape (7,) [rad], inside the joint limits.\n"
           "q7_samples: q7 grid over joint 7's range, both ends included (72: step 0.082 rad).\n"
           "Returns a dict: 'q' (M, 7) [rad] (per interval its lower end, the grid values inside,\n"
           "its upper end; ordered by IK branch, then q7), 'branch' (M,) IK branch 0..7,\n"
           "'q7_index' (M,) grid index (-1: an interval end), 'intervals' (list of dicts with\n"
           "branch, q7_lo_rad, q7_hi_rad, lo_end, hi_end), 'branch_of_q' (q's own branch).\n"
           "Raises ValueError for a robot that is not the Panda.");
}

void bind_iso15066(py::module_& m) {
  py::module_ iso = m.def_submodule("iso15066", "ISO/TS 15066:2016 Annex A body model (Tables A.2, A.3).");
  py::class_<BodyRegion>(iso, "BodyRegion", "A body region of ISO/TS 15066 Annex A (the standard's values).")
      .def_property_readonly(
          "key", [](const BodyRegion& r) { return std::string(r.key); }, "Short name, e.g. 'chest' (`mrm --region`).")
      .def_property_readonly(
          "name", [](const BodyRegion& r) { return std::string(r.name); }, "Name in the standard, e.g. 'Chest'.")
      .def_readonly("k_N_per_m", &BodyRegion::k_N_per_m, "Effective spring constant [N/m] (the table's N/mm x 1000).")
      .def_readonly("m_kg", &BodyRegion::m_kg, "Effective mass of the body region [kg].")
      .def_readonly("f_quasistatic_N", &BodyRegion::f_quasistatic_N, "Maximum permissible quasi-static force [N].")
      .def_property_readonly("f_transient_N", &BodyRegion::f_transient_N,
                             "Maximum permissible transient force: twice the quasi-static value [N].")
      .def_readonly("transient_permitted", &BodyRegion::transient_permitted,
                    "False for skull/forehead and face: no transient contact allowed.")
      .def("__repr__", [](const BodyRegion& r) { return "mrms.iso15066.BodyRegion('" + std::string(r.key) + "')"; });
  iso.def(
      "regions",
      [] {
        std::vector<const BodyRegion*> v;
        for (const BodyRegion& r : iso15066_body_regions()) v.push_back(&r);
        return v;
      },
      py::return_value_policy::reference, "All twelve body regions in the order of the standard's table.");
  iso.def(
      "region", [](const std::string& key) { return &iso15066_body_region(key); }, py::arg("key"),
      py::return_value_policy::reference, "The body region with this key; ValueError listing the keys if unknown.");
  m.def(
      "transient_speed_limit",
      [](const py::object& region, double m_robot_kg) -> std::optional<double> {
        const BodyRegion& r = region_of(region);
        if (!(m_robot_kg > 0.0)) {
          std::ostringstream s;
          s << "m_robot_kg: expected a robot mass > 0 kg (inf allowed), got " << m_robot_kg;
          throw InputError(s.str());
        }
        return transient_speed_limit_mps(r, m_robot_kg);
      },
      py::arg("region"), py::arg("m_robot_kg"),
      "ISO/TS 15066 transient speed limit v_max = F_max / sqrt(mu k) [m/s], mu = (1/m_H + 1/m_R)^-1,\n"
      "for a robot (reflected) mass m_robot_kg [kg] (> 0; inf allowed) striking a body region\n"
      "(a key such as 'chest' or an iso15066.BodyRegion). None where transient contact with the\n"
      "region is not permitted (skull/forehead, face). `mrm --region`: transient_speed_limit_mps.");
}

}  // namespace
}  // namespace mrms::python

PYBIND11_MODULE(_core, m) {
  using namespace mrms::python;
  m.doc() = "mrms: reflected-mass safety metrics (MRM, principal masses, GIM) and the Table I replay.";
  install_mujoco_python_handlers();
  register_errors(m);
  bind_metrics(m);
  bind_robot(m);
  bind_iso15066(m);
  m.def(
      "mrm_from_masses", &mrms::mrm_closed_form, py::arg("m1_kg"), py::arg("m2_kg"), py::arg("m3_kg"),
      "Mean reflected mass [kg] of principal masses m1, m2, m3 [kg] (finite, > 0; any order):\n"
      "sqrt(m1 m2 m3) R_F(m1, m2, m3), the closed form of eq. (12). ValueError otherwise.");
  m.def(
      "replay", &replay, py::arg("experiment") = py::none(), py::arg("scenario") = "I",
      "Replays the Table I collisions of a scenario (what `collide --scenario S --experiment FILE`\n"
      "computes; nothing is written). Releases the GIL while it simulates (seconds per row).\n\n"
      "experiment: experiment file (str or path-like); None: the shipped experiments/table1.yaml.\n"
      "scenario: 'I', 'II', ... or 'all'.\n"
      "Returns a dict: 'table' (collide's table1.json as a dict), 'rows' and 'ratios' (its rows\n"
      "and ratios_qmax_over_qmin; forces [N], masses [kg], speeds [m/s]), 'runs' (per row: 'row',\n"
      "'summary' (run_*.json), 'series' (the run_*_series.csv columns as arrays: time_s [s],\n"
      "penetration_m [m], penetration_rate_mps, cover_force_N, sensor_force_N, sensor_filtered_N [N],\n"
      "striking_point_speed_mps, plate_speed_mps, commanded_speed_mps [m/s]), 'sensor_300hz'\n"
      "(time_s, sensor_force_300hz_N), 'warnings').\n"
      "Raises OSError if the file cannot be read, ValueError for a bad file or scenario.");
  m.def(
      "plan_motion", &plan_motion, py::arg("task"), py::arg("strategies") = py::none(), py::arg("region") = py::none(),
      py::arg("mass") = py::none(), py::arg("robot") = nullptr,
      "Plans a motion task (what `motion plan --task FILE` computes; nothing is written): the\n"
      "baseline, local and database redundancy strategies, each time-scaled to the ISO/TS 15066\n"
      "speed limits and the joint limits. Releases the GIL while it plans.\n\n"
      "task: a task file (experiments/motions/*.yaml; str or path-like).\n"
      "strategies: names to plan (default all three); region: replaces the task's regions ('all',\n"
      "a key or keys joined by ','); mass: 'directional', 'mrm' or 'max'; robot: an mrms.Robot\n"
      "(default the shipped Panda).\n"
      "Returns a dict: 'task', 'path_length_m', 'points', 'regions', 'mass', 'human_speed_mps',\n"
      "'strategies' ({name: {'ok', 'message', 'notes', and when ok 'cycle_time_s' [s],\n"
      "'reduction_vs_baseline', 'mean_mrm_kg', 'max_mrm_kg', 'mean_mass_kg', 'worst_margin_mps',\n"
      "arrays 't_s', 's_m', 'sdot_mps' (N,), 'q_rad', 'qd_rad_s', 'qdd_rad_s2' (N, dof),\n"
      "'speed_mps', 'limit_mps', 'mass_kg', 'm_u_kg', 'mrm_kg' (N, points), 'binding' (N labels)}}).\n"
      "Raises OSError if the file cannot be read, ValueError for a bad task (naming the key).");
  m.def(
      "postures",
      [](const py::object& experiment) {
        return mrms::studies::load_experiment(experiment_path(experiment)).postures;
      },
      py::arg("experiment") = py::none(),
      "Named postures of an experiment file (its postures: section) as {name: array (dof,) [rad]};\n"
      "experiment None: the shipped experiments/table1.yaml.");

  py::module_ testing = m.def_submodule("_testing", "Hooks for the module's own tests; not part of the API.");
  testing.def(
      "metrics_batch_holding_gil",
      [](PyRobot& self, const DoubleArray& Q, const std::string& point) {
        return metrics_batch(self, Q, point, 1, false, false);
      },
      py::arg("robot"), py::arg("Q"), py::arg("point") = "tcp",
      "metrics_batch on one thread with the GIL held: the control of the GIL test.");
  testing.def(
      "raise_mujoco_error",
      [] {
        // a stack request MuJoCo refuses: mju_error from inside libmujoco's own frames
        const mrms::MjModelPtr model = mrms::load_model_from_xml("<mujoco><worldbody/></mujoco>");
        const mrms::MjDataPtr data = mrms::make_data(model.get());
        try {
          mj_stackAlloc(data.get(), data->nstack + 1);  // one more than the whole stack
        } catch (...) {
          take_mujoco_warnings();
          throw;
        }
      },
      "Makes MuJoCo report an error (raises mrms.MujocoError).");
  testing.def(
      "mujoco_warning",
      [](const std::string& text) {
        mju_warning(text.c_str());
        reissue_warnings(take_mujoco_warnings());
      },
      py::arg("text"), "Makes MuJoCo report a warning (issued as a Python RuntimeWarning).");
}
