// Floating bases (docs/benchmarks.md, "Floating bases"):
//   HD/<Policy>/kuka_freeflyer/m:<m>    robots/kuka_lwr.urdf on a free-flyer (nv 13, nq 14), link_7 held (m = 6)
//   HD/<Policy>/kuka_six_joints/m:<m>   the same arm behind six one-DoF joints (x, y, z, then rotations about
//                                       x, y, z: what KDL users are told to add), a fixed-base chain of 13
//   HD/<Policy>/biped_floating/m:<m>    robots/biped.urdf on a free-flyer (nv 19), both soles held (m = 12)
//   HD/<Policy>/biped_fixed/m:<m>       the same biped with its pelvis fixed (nv 13), the same sole task
//   ABA/<robot>                         m = 0 through aba()
// The target: the free-flyer costs no more than six one-DoF joints, kuka_freeflyer / kuka_six_joints ≤ 1.2.
// State pools: 16 random states; the arms' joints as bench_kuka's regular pool, base poses random with
// unit quaternions, base and joint velocities in [−1, 1], τ in [−5, 5] (zero on the free-flyer's six).
// Defaults as bench_kuka: 9 repetitions, randomly interleaved, medians.

#include <cstdio>
#include <deque>
#include <random>
#include <string>

#include "bench_rows.hpp"
#include "vereshchagin/io/urdf.hpp"

using namespace vbench;

namespace {

/// The arm behind six one-DoF joints from the world: prismatic x, y, z, then revolute x, y, z through
/// five massless links, so that the velocity is that of a free-flyer at its own frame's identity.
Model<double> onSixJoints(const Model<double>& arm) {
  ModelBuilder<double> b;
  const char* names[] = {"world", "six_px", "six_py", "six_pz", "six_rx", "six_ry"};
  for (const char* n : names) b.addLink(n);
  for (const auto& l : arm.linkDescriptions()) b.addLink(l);
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  for (int k = 0; k < 6; ++k)
    b.addJoint("six_" + std::to_string(k), k < 3 ? JointType::Prismatic : JointType::Continuous, names[k],
               k < 5 ? names[k + 1] : arm.rootLinkName(), Transform<double>(), axes[k % 3]);
  for (const auto& j : arm.jointDescriptions()) b.addJoint(j);
  return b.build();
}

/// States of a model whose first `base_q` entries of q (and `base_v` of q̇, τ) belong to its base: the
/// joints' part from `joint_states`, the base random (positions in [−1, 1], a random unit quaternion
/// when base_q = 7), τ zero on the base.
std::vector<State> withBase(const Model<double>& model, const std::vector<State>& joint_states, int base_q, int base_v,
                            std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<State> states;
  for (const State& j : joint_states) {
    State s{Eigen::VectorXd(model.nq()), Eigen::VectorXd(model.nv()), Eigen::VectorXd::Zero(model.nv()),
            Eigen::VectorXd::Zero(model.nv())};
    for (int k = 0; k < base_q; ++k) s.q[k] = unit(rng);
    if (base_q == 7) s.q.segment<4>(3).normalize();
    for (int k = 0; k < base_v; ++k) s.qd[k] = unit(rng);
    s.q.tail(j.q.size()) = j.q;
    s.qd.tail(j.qd.size()) = j.qd;
    s.tau.tail(j.tau.size()) = j.tau;
    states.push_back(s);
  }
  return states;
}

/// The biped's joints: within their limits (randomConfiguration of the fixed-base model), velocities in
/// [−1, 1], τ in [−5, 5].
std::vector<State> bipedJointStates(const Model<double>& fixed) {
  std::mt19937 rng(77u);
  std::vector<State> states;
  for (int k = 0; k < kStates; ++k) {
    const auto seed = 500u + 3u * static_cast<std::uint32_t>(k);
    states.push_back({randomConfiguration(fixed, rng), randomJointVector<double>(fixed.nv(), seed, 1.0),
                      randomJointVector<double>(fixed.nv(), seed + 1, 5.0), Eigen::VectorXd::Zero(fixed.nv())});
  }
  return states;
}

template <typename Policy>
void registerPolicyRows(const Robot* robot, const std::deque<AccelerationConstraints<double>>& tasks) {
  for (const auto& task : tasks)
    registerHybrid<Policy>(robot->name, robot, &task, "/m:" + std::to_string(rowCount(task)), 0);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string robots_dir = std::string(VERESHCHAGIN_SOURCE_DIR) + "/robots/";
  const Model<double> lwr = loadUrdfFile(robots_dir + "kuka_lwr.urdf");
  const Model<double> lwr_free = withRootJoint(lwr, RootJoint::FreeFlyer);
  const Model<double> lwr_six = onSixJoints(lwr);
  const Model<double> biped = loadUrdfFile(robots_dir + "biped.urdf");
  const Model<double> biped_free = withRootJoint(biped, RootJoint::FreeFlyer);
  const std::vector<State> arm = kukaStates(false), legs = bipedJointStates(biped);

  std::deque<Robot> robots;
  robots.push_back({"kuka_freeflyer", lwr_free, withBase(lwr_free, arm, 7, 6, 11u), {}});
  robots.push_back({"kuka_six_joints", lwr_six, withBase(lwr_six, arm, 6, 6, 11u), {}});
  robots.push_back({"biped_floating", biped_free, withBase(biped_free, legs, 7, 6, 13u), {}});
  robots.push_back({"biped_fixed", biped, legs, {}});

  std::deque<std::deque<AccelerationConstraints<double>>> tasks;
  for (const Robot& robot : robots) {
    tasks.emplace_back();
    auto& mine = tasks.back();
    mine.push_back({});
    if (robot.name.rfind("kuka", 0) == 0) {
      mine.push_back({alignedSet(robot.model.linkIndex("link_7"), 6)});
    } else {
      mine.push_back({alignedSet(robot.model.linkIndex("left_sole"), 6), alignedSet(robot.model.linkIndex("right_sole"), 6)});
    }
    registerPolicyRows<Svd<double>>(&robot, mine);
    registerPolicyRows<LdltRankOne<double>>(&robot, mine);
    registerPolicyRows<Rrqr<double>>(&robot, mine);
    benchmark::RegisterBenchmark(("ABA/" + robot.name).c_str(), abaRow, &robot);
    std::fprintf(stderr, "%s: nq %d, nv %d, %d links\n", robot.name.c_str(), robot.model.nq(), robot.model.nv(),
                 robot.model.linkCount());
  }

  return runWithDefaults(argc, argv,
                         {"--benchmark_min_time=0.1", "--benchmark_repetitions=9",
                          "--benchmark_enable_random_interleaving=true", "--benchmark_display_aggregates_only=true"});
}
