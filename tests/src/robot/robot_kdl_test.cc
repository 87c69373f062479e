// MuJoCo's M(q) and point Jacobian against orocos-KDL, fed from the same URDF by
// kdl_parser: a second, independent dynamics library and URDF reader.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <random>
#include <sstream>

#include "src/robot/mujoco_adapter.h"
#include "src/robot/robot.h"

namespace mrms {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Case {
  const char* tip;                       // KDL chain tip
  std::vector<std::string> drop;         // links our model drops so that both hold the same bodies
};

TEST(RobotKdlTest, MassMatrixAndJacobianAgreeWithKdl) {
  KDL::Tree tree;
  ASSERT_TRUE(kdl_parser::treeFromString(read(default_panda_urdf_path()), tree));
  // a KDL chain holds the links from the root to its tip only: compare the arm without hand
  // (tip panda_link8), and the arm with hand and one finger (tip panda_leftfinger; our
  // model drops the other finger)
  for (const Case& c : {Case{"panda_link8", {"panda_hand"}}, Case{"panda_leftfinger", {"panda_rightfinger"}}}) {
    KDL::Chain chain;
    ASSERT_TRUE(tree.getChain("panda_link0", c.tip, chain));
    ASSERT_EQ(chain.getNrOfJoints(), 7u);
    KDL::ChainDynParam dyn(chain, KDL::Vector(0, 0, -9.81));
    KDL::ChainJntToJacSolver jac_solver(chain);

    // our model through the urdf_to_mjcf route, with the same links, in both forms: the
    // scene form (every link a body) and the dynamics form the metrics evaluate (welded
    // links merged into link 7, inertias combined by us)
    for (const MjcfForm form : {MjcfForm::kScene, MjcfForm::kDynamics}) {
      MjcfOptions mo;
      mo.drop_links = c.drop;
      mo.form = form;
      RobotMjcf mj = urdf_to_mjcf(read(default_panda_urdf_path()), mo);
      const MjModelPtr model = load_model_from_xml(standalone_mjcf(mj));
      const MjDataPtr data = make_data(model.get());
      const auto tip = std::find_if(mj.links.begin(), mj.links.end(), [&](const LinkFrame& f) { return f.link == c.tip; });
      ASSERT_NE(tip, mj.links.end());
      const int tip_body = mj_name2id(model.get(), mjOBJ_BODY, tip->body.c_str());
      ASSERT_GT(tip_body, 0);
      EXPECT_EQ(model->nbody, form == MjcfForm::kScene ? (c.drop[0] == "panda_hand" ? 10 : 12) : 8);

      std::mt19937_64 rng(13);
      for (int trial = 0; trial < 25; ++trial) {
        KDL::JntArray q(7);
        for (int i = 0; i < 7; ++i) {
          q(i) = std::uniform_real_distribution<double>(model->jnt_range[2 * i], model->jnt_range[2 * i + 1])(rng);
          data->qpos[i] = q(i);
        }
        mj_kinematics(model.get(), data.get());
        mj_comPos(model.get(), data.get());
        mj_crb(model.get(), data.get());
        Eigen::Matrix<double, 7, 7, Eigen::RowMajor> M;
        mj_fullM(model.get(), M.data(), data->qM);

        KDL::JntSpaceInertiaMatrix H(7);
        ASSERT_EQ(dyn.JntToMass(q, H), 0);
        // both are exact rigid-body sums in double precision (|M| ~ 1 kg m^2); what remains is
        // the representation of the inertias (see urdf_to_mjcf.cc: principal axes to 1e-16)
        EXPECT_LT((M - H.data).cwiseAbs().maxCoeff(), 1e-9) << c.tip << " trial " << trial << " form " << int(form);

        // Jacobian of the tip frame origin, world frame, both libraries
        KDL::Jacobian J(7);
        ASSERT_EQ(jac_solver.JntToJac(q, J), 0);
        Eigen::Matrix<double, 3, 7, Eigen::RowMajor> jacp, jacr;
        const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(data->xmat + 9 * tip_body);
        const Eigen::Vector3d p_tip = Eigen::Map<const Eigen::Vector3d>(data->xpos + 3 * tip_body) + R * tip->p_BL;
        mj_jac(model.get(), data.get(), jacp.data(), jacr.data(), p_tip.data(), tip_body);
        EXPECT_LT((jacp - J.data.topRows(3)).cwiseAbs().maxCoeff(), 1e-9);
        EXPECT_LT((jacr - J.data.bottomRows(3)).cwiseAbs().maxCoeff(), 1e-9);
      }
    }
  }
}

}  // namespace
}  // namespace mrms
