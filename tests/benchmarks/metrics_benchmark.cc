// Speed of the metrics core, side by side in one run (compare ratios, not absolute times:
// the machine is shared):
//   - MRM from principal masses: closed form vs quadrature of eq. (12) at 1e-8 and 1e-12;
//   - the full posture pipeline from q (M, J, Lambda, eigen-decomposition, MRM, GIM,
//     manipulability) vs MuJoCo's own floor for it vs the same pipeline through orocos-KDL.
// The machine's speed drifts by up to ~35 % within minutes (shared host): use
//   taskset -c 1 ... --benchmark_enable_random_interleaving=true
// and read the pipeline/floor ratio of one run.
//
//   cmake -S . -B build -DMRMS_BUILD_BENCHMARKS=ON && cmake --build build -j2
//   build/bin/metrics_benchmark --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <random>

#include "src/metrics/reflected_mass.h"
#include "src/robot/mujoco_adapter.h"
#include "src/robot/posture_metrics.h"

#ifdef MRMS_HAVE_KDL
#include <fstream>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <sstream>
#endif

namespace {

// a fixed pool of principal-mass triples, log-uniform in [1e-2, 1e2] kg
const std::vector<Eigen::Vector3d>& mass_pool() {
  static const std::vector<Eigen::Vector3d> pool = [] {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> e(-2.0, 2.0);
    std::vector<Eigen::Vector3d> p(1024);
    for (auto& m : p) m = {std::pow(10.0, e(rng)), std::pow(10.0, e(rng)), std::pow(10.0, e(rng))};
    return p;
  }();
  return pool;
}

void BM_MrmClosedForm(benchmark::State& state) {
  const auto& pool = mass_pool();
  size_t i = 0;
  for (auto _ : state) {
    const Eigen::Vector3d& m = pool[i++ & 1023];
    benchmark::DoNotOptimize(mrms::mrm_closed_form(m[0], m[1], m[2]));
  }
}
BENCHMARK(BM_MrmClosedForm);

void BM_MrmQuadrature(benchmark::State& state) {
  const double tol = state.range(0) == 8 ? 1e-8 : 1e-12;
  const auto& pool = mass_pool();
  size_t i = 0;
  for (auto _ : state) {
    const Eigen::Vector3d& m = pool[i++ & 1023];
    benchmark::DoNotOptimize(mrms::mrm_quadrature(m[0], m[1], m[2], tol));
  }
  state.SetLabel(state.range(0) == 8 ? "rel_tol 1e-8" : "rel_tol 1e-12");
}
BENCHMARK(BM_MrmQuadrature)->Arg(8)->Arg(12)->Unit(benchmark::kMicrosecond);

// the pieces of the pipeline after MuJoCo, to see where the time goes
void BM_PrincipalMasses(benchmark::State& state) {
  const auto& pool = mass_pool();
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  std::vector<Eigen::Matrix3d> mats(1024);
  for (size_t k = 0; k < mats.size(); ++k) {
    const Eigen::Matrix3d R = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
    mats[k] = R * pool[k].cwiseInverse().asDiagonal() * R.transpose();
  }
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(mrms::principal_masses(mats[i++ & 1023]).masses_kg);
  state.SetLabel("Jacobi eigen-decomposition of Lambda_v_inv");
}
BENCHMARK(BM_PrincipalMasses);

const std::vector<Eigen::VectorXd>& posture_pool(const mrms::Robot& robot) {
  static const std::vector<Eigen::VectorXd> pool = [&] {
    std::mt19937_64 rng(7);
    std::vector<Eigen::VectorXd> p(256, Eigen::VectorXd(7));
    for (auto& q : p) {
      for (int j = 0; j < 7; ++j) {
        q[j] = std::uniform_real_distribution<double>(robot.joints()[j].lower, robot.joints()[j].upper)(rng);
      }
    }
    return p;
  }();
  return pool;
}

const mrms::Robot& panda() {
  static const mrms::Robot robot{mrms::RobotOptions{}};
  return robot;
}

void BM_PosturePipeline(benchmark::State& state) {
  const mrms::Robot& robot = panda();
  mrms::RobotKinematics kin(robot);
  const mrms::PointOfInterest tcp = robot.point("tcp");
  const auto& pool = posture_pool(robot);
  size_t i = 0;
  for (auto _ : state) {
    const mrms::PostureMetrics pm = mrms::posture_metrics(kin, pool[i++ & 255], tcp);
    benchmark::DoNotOptimize(pm.mrm_kg);
  }
  state.SetLabel("ours: M, J, Lambda, eigen, MRM, GIM, manipulability");
}
BENCHMARK(BM_PosturePipeline);

// MuJoCo's floor for the same information: positions, CRB inertia, its factorisation, the
// point Jacobian and M^-1 J^T (mj_jac at the TCP point in place of mj_jacSite: same work).
// Arg 0: on the model the pipeline evaluates (dynamics form: welded links merged, no
// geoms) - the like-for-like floor. Arg 1: on the scene form of the same robot (every link a
// body, with geoms), i.e. a model compiled straight from the URDF as in the first version.
void BM_MujocoFloor(benchmark::State& state) {
  const mrms::Robot& robot = panda();
  // the metrics model is compiled from the robot's own document (same bodies and ids)
  const mrms::MjModelPtr model = mrms::load_model_from_xml(
      state.range(0) == 1 ? mrms::standalone_mjcf(robot.mjcf()) : robot.mjcf_text());
  const mjModel* m = model.get();
  const mrms::MjDataPtr d = mrms::make_data(m);
  const mrms::PointOfInterest tcp = robot.point("tcp");
  // the TCP in the model's own body (the flange link itself in the scene form)
  const int body = state.range(0) == 1 ? mj_name2id(m, mjOBJ_BODY, tcp.link.c_str()) : tcp.body_id;
  const Eigen::Vector3d p_B = state.range(0) == 1 ? tcp.p_L : tcp.p_B;
  const auto& pool = posture_pool(robot);
  std::vector<mjtNum> jacp(3 * m->nv), x(3 * m->nv);
  size_t i = 0;
  for (auto _ : state) {
    const Eigen::VectorXd& q = pool[i++ & 255];
    for (int j = 0; j < m->nq; ++j) d->qpos[j] = q[j];
    mj_kinematics(m, d.get());
    mj_comPos(m, d.get());
    mj_crb(m, d.get());
    mj_factorM(m, d.get());
    mjtNum p[3];
    const mjtNum* xp = d->xpos + 3 * body;
    const mjtNum* R = d->xmat + 9 * body;
    for (int r = 0; r < 3; ++r) p[r] = xp[r] + R[3 * r] * p_B[0] + R[3 * r + 1] * p_B[1] + R[3 * r + 2] * p_B[2];
    mj_jac(m, d.get(), jacp.data(), nullptr, p, body);
    mj_solveM(m, d.get(), x.data(), jacp.data(), 3);
    benchmark::DoNotOptimize(x.data());
  }
  state.SetLabel(state.range(0) == 1 ? "MuJoCo floor, scene-form model (13 bodies, 16 geoms)"
                                     : "MuJoCo floor: kinematics, comPos, crb, factorM, jac, solveM");
}
BENCHMARK(BM_MujocoFloor)->Arg(0)->Arg(1);

#ifdef MRMS_HAVE_KDL
// The same pipeline through orocos-KDL (Debian build), fed from the same URDF.
void BM_KdlPipeline(benchmark::State& state) {
  const mrms::Robot& robot = panda();
  std::ifstream in(mrms::default_panda_urdf_path());
  std::stringstream ss;
  ss << in.rdbuf();
  KDL::Tree tree;
  kdl_parser::treeFromString(ss.str(), tree);
  KDL::Chain chain;
  tree.getChain("panda_link0", "panda_link8", chain);  // arm without the hand
  KDL::ChainDynParam dyn(chain, KDL::Vector(0, 0, -9.81));
  KDL::ChainJntToJacSolver jac_solver(chain);
  KDL::JntArray q(7);
  KDL::JntSpaceInertiaMatrix H(7);
  KDL::Jacobian J(7);
  const auto& pool = posture_pool(robot);
  const Eigen::Vector3d tcp_F(0, 0, 0.1034);
  size_t i = 0;
  for (auto _ : state) {
    q.data = pool[i++ & 255];
    dyn.JntToMass(q, H);
    jac_solver.JntToJac(q, J);
    KDL::Frame F;  // the reference point moves to the TCP: needs the flange rotation
    J.changeRefPoint(KDL::Vector(0, 0, 0));  // (rotation of tcp_F omitted: same work either way)
    const mrms::Matrix3Xd J_v = J.data.topRows(3);
    const mrms::Matrix3Xd J_w = J.data.bottomRows(3);
    const Eigen::Matrix3d A = mrms::lambda_v_inv(H.data, J_v);
    const mrms::PrincipalMasses p = mrms::principal_masses(A);
    benchmark::DoNotOptimize(mrms::mrm_closed_form(p.masses_kg[0], p.masses_kg[1], p.masses_kg[2]));
    benchmark::DoNotOptimize(mrms::manipulability(J_v, J_w));
    benchmark::DoNotOptimize(mrms::coupled_manipulability(J_v, J_w));
    (void)F;
    (void)tcp_F;
  }
  state.SetLabel("orocos-KDL: JntToMass, JntToJac, then the same metrics code");
}
BENCHMARK(BM_KdlPipeline);
#endif

}  // namespace

BENCHMARK_MAIN();
